// @model Blinn-Phong, energy-normalized
// @normalized
// @param shininess 0.1..100000 = 32 log
//
// Blinn-Phong scaled so that its lobe reflects all the light at normal incidence:
// (n + 2)(n + 4) / (8 pi (2^(-n/2) + n)) * (N.H)^n, the tool's own normalization.

const PI: f32 = 3.141592653589793;

fn normalization(shininess: f32) -> f32 {
    return (shininess + 2.0) * (shininess + 4.0) / (8.0 * PI * (exp2(-0.5 * shininess) + shininess));
}

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) -> f32 {
    if (dot(n, l) <= 0.0 || dot(n, v) <= 0.0) {
        return 0.0;
    }
    let c = dot(n, h);
    if (c <= 0.0) {
        return 0.0;
    }
    return normalization(shininess) * pow(min(c, 1.0), shininess);
}
