// @model Bad
// @param shininess 0.1..1000 = 8 log

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) -> f32 {
    let c = dot(n, h)
    return pow(max(c, 0.0), shininess);
}
