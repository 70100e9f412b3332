// lobe_eval.wgsl: a user's model file evaluated on a buffer of cases, for its plots and its
// check. The model's source is placed before this file, then shared/vectors.wgsl,
// shared/model_params.wgsl and shared/compute.wgsl (src/gpu/shader_source.rs); `/*FRAME*/`
// becomes the fixed tangent frame round n (shared/vectors.wgsl) for a model whose function takes
// one, `/*PARAMS*/` its parameters, read from the uniform block in the order its header declares
// them; `specular_lab_value` (written by the composition) is its value, or its RGB's luminance.
// Every name here starts with `specular_lab_`, which model files may not use, so nothing
// clashes.

struct specular_lab_Case {
    n: vec4<f32>,
    l: vec4<f32>,
    v: vec4<f32>,
}

@group(0) @binding(0) var<storage, read> specular_lab_cases: array<specular_lab_Case>;
@group(0) @binding(1) var<storage, read_write> specular_lab_values: array<f32>;
@group(0) @binding(2) var<uniform> specular_lab_params: specular_lab_Params;

@compute @workgroup_size(specular_lab_COMPUTE_WORKGROUP)
fn specular_lab_eval(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if (i >= arrayLength(&specular_lab_cases)) {
        return;
    }
    let c = specular_lab_cases[i];
    let n = specular_lab_unit_or_zero(c.n.xyz);
    let l = specular_lab_unit_or_zero(c.l.xyz);
    let v = specular_lab_unit_or_zero(c.v.xyz);
    let h = specular_lab_unit_or_zero(l + v);
    let frame = specular_lab_tangent_frame(n);
    specular_lab_values[i] = specular_lab_value(specular(n, l, v, h/*FRAME*//*PARAMS*/));
}
