// @model Blinn-Phong (model file)
// @param shininess 0.1..100000 = 32 log
//
// The chapter's Blinn-Phong term as a model file: the halfway vector h = normalize(l + v)
// against the normal, with the tool's contract (nothing with the light or the viewer at or
// below the surface).

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) -> f32 {
    if (dot(n, l) <= 0.0 || dot(n, v) <= 0.0) {
        return 0.0;
    }
    let c = dot(n, h);
    if (c <= 0.0) {
        return 0.0;
    }
    return pow(min(c, 1.0), shininess);
}
