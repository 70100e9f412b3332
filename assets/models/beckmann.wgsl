// @model Beckmann
// @normalized
// @param m 0.02..1 = 0.25 linear
//
// A microfacet specular: D * G / (4 N.L N.V) with the Beckmann distribution of slope RMS m,
// D = exp(-tan^2(theta_h) / m^2) / (pi m^2 cos^4(theta_h)), Walter et al.'s rational fit of
// the Smith masking-shadowing for Beckmann, and no Fresnel term. Against a Blinn-Phong exponent
// n the usual correspondence is m = sqrt(2 / (n + 2)): n = 32 gives m = 0.24.

const PI: f32 = 3.141592653589793;

fn smith_g1(m: f32, cosine: f32) -> f32 {
    let a = cosine / (m * sqrt(max(1.0 - cosine * cosine, 1e-12)));
    if (a >= 1.6) {
        return 1.0;
    }
    return (3.535 * a + 2.181 * a * a) / (1.0 + 2.276 * a + 2.577 * a * a);
}

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, m: f32) -> f32 {
    let nl = dot(n, l);
    let nv = dot(n, v);
    let nh = dot(n, h);
    if (nl <= 0.0 || nv <= 0.0 || nh <= 0.0) {
        return 0.0;
    }
    let c2 = nh * nh;
    // Far from the normal D is exp(-999) or less for every m up to 1: 0 in f32. Returning it
    // here keeps cos^4 from underflowing to 0 under it (0 / 0 = NaN with the light and the
    // viewer at grazing, where N.H is 1e-17), which `model check` found.
    if (c2 < 1e-3) {
        return 0.0;
    }
    let m2 = m * m;
    let d = exp((c2 - 1.0) / (c2 * m2)) / (PI * m2 * c2 * c2);
    let g = smith_g1(m, nl) * smith_g1(m, nv);
    return d * g / (4.0 * nl * nv);
}
