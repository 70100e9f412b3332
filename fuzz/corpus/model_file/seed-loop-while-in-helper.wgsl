// @model Bad
// @param shininess 0.1..1000 = 8 log

fn helper(c: f32) -> f32 {
    var x = c;
    if (x > 0.5) {
        while (x > 0.5) {
            x = x * 0.5;
        }
    }
    return x;
}

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) -> f32 {
    return helper(dot(n, h));
}
