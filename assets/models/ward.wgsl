// @model Ward (isotropic)
// @normalized
// @param alpha 0.02..1 = 0.2 linear
//
// Ward's isotropic lobe: exp(-tan^2(theta_h) / alpha^2) / (4 pi alpha^2 sqrt(N.L N.V)).
// Ward published it as normalized; the 1 / sqrt(N.L N.V) grows without bound towards grazing,
// which the check's albedo against incidence shows.

const PI: f32 = 3.141592653589793;

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, alpha: f32) -> f32 {
    let nl = dot(n, l);
    let nv = dot(n, v);
    let nh = dot(n, h);
    if (nl <= 0.0 || nv <= 0.0 || nh <= 0.0) {
        return 0.0;
    }
    let c2 = nh * nh;
    let a2 = alpha * alpha;
    return exp((c2 - 1.0) / (c2 * a2)) / (4.0 * PI * a2 * sqrt(nl * nv));
}
