// @model Bad
// @param shininess 0.1..1000 = 8 log

fn specular_lab_helper(x: f32) -> f32 {
    return x;
}

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) -> f32 {
    return specular_lab_helper(0.0);
}
