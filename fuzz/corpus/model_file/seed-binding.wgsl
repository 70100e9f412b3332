// @model Bad
// @param shininess 0.1..1000 = 8 log

@group(0) @binding(0) var<uniform> strength: f32;

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) -> f32 {
    return strength * pow(max(dot(n, h), 0.0), shininess);
}
