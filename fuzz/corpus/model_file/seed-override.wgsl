// @model Bad
// @param shininess 0.1..1000 = 8 log

override strength: f32 = 1.0;

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) -> f32 {
    return strength * pow(max(dot(n, h), 0.0), shininess);
}
