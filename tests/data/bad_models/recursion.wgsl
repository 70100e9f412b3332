// @model Bad
// @param shininess 0.1..1000 = 8 log

fn halve(x: f32) -> f32 {
    return halve(x * 0.5);
}

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) -> f32 {
    return halve(pow(max(dot(n, h), 0.0), shininess));
}
