// lobe_eval.wgsl: a user's model file evaluated on a buffer of cases, for its plots and its
// check. The model's source is placed before this file; `/*PARAMS*/` becomes its parameters,
// read from the uniform block in the order its header declares them. Every name here starts
// with `specular_lab_`, which model files may not use, so nothing clashes.

struct specular_lab_Case {
    n: vec4<f32>,
    l: vec4<f32>,
    v: vec4<f32>,
}

struct specular_lab_Params {
    values: array<vec4<f32>, 2>,
}

@group(0) @binding(0) var<storage, read> specular_lab_cases: array<specular_lab_Case>;
@group(0) @binding(1) var<storage, read_write> specular_lab_values: array<f32>;
@group(0) @binding(2) var<uniform> specular_lab_params: specular_lab_Params;

// The unit vector along v, or zero when v is zero (as shading.wgsl's unit_or_zero).
fn specular_lab_unit(v: vec3<f32>) -> vec3<f32> {
    let m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    if (!(m > 0.0)) {
        return vec3<f32>(0.0);
    }
    let s = v / m;
    return s / sqrt(dot(s, s));
}

fn specular_lab_param(i: u32) -> f32 {
    return specular_lab_params.values[i / 4u][i % 4u];
}

@compute @workgroup_size(64)
fn specular_lab_eval(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if (i >= arrayLength(&specular_lab_cases)) {
        return;
    }
    let c = specular_lab_cases[i];
    let n = specular_lab_unit(c.n.xyz);
    let l = specular_lab_unit(c.l.xyz);
    let v = specular_lab_unit(c.v.xyz);
    let h = specular_lab_unit(l + v);
    specular_lab_values[i] = specular(n, l, v, h/*PARAMS*/);
}
