// @model Bad
// @param shininess 0.1..1000 = 8 log

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) -> vec4<f32> {
    return vec4<f32>(pow(max(dot(n, h), 0.0), shininess));
}
