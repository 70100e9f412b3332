// @model Phong, unsafe (for the check to find)
// @param shininess 0.1..100000 = 8 log
//
// Phong as it is often first written: pow of an unclamped cosine, no test of the light or the
// viewer against the surface. pow(x, n) of a negative x is undefined in WGSL (NaN on most GPUs),
// so past the 90 degree cut-off and with the light below the floor this returns garbage; run
// `specular-lab model check` on it to see where.

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) -> f32 {
    let r = reflect(-l, n);
    return pow(dot(r, v), shininess);
}
