// shared/srgb.wgsl: the sRGB transfer, for the floors (built-in and model files). Prefixed with
// `specular_lab_`, which model files may not use.

// IEC 61966-2-1 encoding, the same function as shading::linear_to_srgb.
fn specular_lab_linear_to_srgb(c: vec3<f32>) -> vec3<f32> {
    let x = clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
    let low = 12.92 * x;
    let high = 1.055 * pow(x, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, x <= vec3<f32>(0.0031308));
}
