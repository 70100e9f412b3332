// @model GGX (Trowbridge-Reitz)
// @normalized
// @param roughness 0.02..1 = 0.25 linear
//
// A microfacet specular: D * G / (4 N.L N.V) with the GGX (Trowbridge-Reitz) distribution D,
// the separable Smith masking-shadowing G for GGX, and no Fresnel term (a white mirror at every
// angle), so the lobe can only lose energy. alpha = roughness^2, the usual perceptual mapping.
// Against a Blinn-Phong exponent n the usual correspondence is alpha = sqrt(2 / (n + 2)),
// that is roughness = (2 / (n + 2))^(1/4): n = 32 gives roughness 0.49.

const PI: f32 = 3.141592653589793;

fn smith_g1(alpha2: f32, cosine: f32) -> f32 {
    return 2.0 * cosine / (cosine + sqrt(alpha2 + (1.0 - alpha2) * cosine * cosine));
}

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, roughness: f32) -> f32 {
    let nl = dot(n, l);
    let nv = dot(n, v);
    let nh = dot(n, h);
    if (nl <= 0.0 || nv <= 0.0 || nh <= 0.0) {
        return 0.0;
    }
    let alpha = roughness * roughness;
    let alpha2 = alpha * alpha;
    // 1 - N.H^2 as |N x H|^2: from N.H it cancels to nothing in f32 at small roughness (the
    // peak's t is alpha^2 = 1.6e-7 at roughness 0.02, three f32 steps below 1), which gave an
    // albedo of 1.70 there in `model check`.
    let across = cross(n, h);
    let t = dot(across, across) + nh * nh * alpha2;
    let d = alpha2 / (PI * t * t);
    let g = smith_g1(alpha2, nl) * smith_g1(alpha2, nv);
    return d * g / (4.0 * nl * nv);
}
