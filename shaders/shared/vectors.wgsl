// shared/vectors.wgsl: unit vectors, for every shader that normalizes (shading.wgsl, the model
// files' floor and evaluator). Every name here starts with `specular_lab_`, which model files may
// not use, so it can sit beside any user's code.

// The unit vector along v, or zero when v is zero. Dividing by the largest component first keeps
// dot(v, v) away from overflow and underflow for any finite length (1e-30 or 1e30 alike); a
// rounding error in the length only rescales the vector, which the 1 - c = |a - b|^2 / 2 form
// of shading.wgsl turns into a harmless relative error.
fn specular_lab_unit_or_zero(v: vec3<f32>) -> vec3<f32> {
    let m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    if (!(m > 0.0)) {
        return vec3<f32>(0.0);
    }
    let s = v / m;
    return s / sqrt(dot(s, s));
}
