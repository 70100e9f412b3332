// @model Phong (model file)
// @param shininess 0.1..100000 = 8 log
//
// The chapter's Phong term as a model file, keeping the tool's shading contract: no highlight
// with the light or the viewer at or below the surface, none where the reflection points away
// from the viewer (the hard cut-off at 90 degrees), and c^n otherwise.

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) -> f32 {
    if (dot(n, l) <= 0.0 || dot(n, v) <= 0.0) {
        return 0.0;
    }
    let r = reflect(-l, n);
    let c = dot(r, v);
    if (c <= 0.0) {
        return 0.0;
    }
    return pow(min(c, 1.0), shininess);
}
