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

// The fixed tangent frame round the unit normal n that a model's x and y are: y =
// normalize(cross(a, n)), x = cross(n, y), with a = +x unless n lies within 2.6 degrees of the x
// axis, then +y. On the floor (n = +y) that is x = +x, y = +z; about n = +z (the check and the
// plots) x = +x, y = -y. Zero for a zero n.
struct specular_lab_Frame {
    x: vec3<f32>,
    y: vec3<f32>,
}

fn specular_lab_tangent_frame(n: vec3<f32>) -> specular_lab_Frame {
    var a = vec3<f32>(1.0, 0.0, 0.0);
    if (abs(n.x) >= 0.999) {
        a = vec3<f32>(0.0, 1.0, 0.0);
    }
    let y = specular_lab_unit_or_zero(cross(a, n));
    return specular_lab_Frame(cross(n, y), y);
}
