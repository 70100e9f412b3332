// shared/model_params.wgsl: a model file's parameter values, for its floor (floor_model.wgsl) and
// its evaluator (lobe_eval.wgsl). Each of those declares the binding `specular_lab_params` of
// this struct where its layout puts it. Prefixed with `specular_lab_`, which model files may not
// use.

// The values in header order (at most 32, src/model_file/header.rs's MAX_PARAMS), four to a
// vec4 (a uniform array's stride is 16 bytes: no padding between them).
struct specular_lab_Params {
    values: array<vec4<f32>, 8>,
}

fn specular_lab_param(i: u32) -> f32 {
    return specular_lab_params.values[i / 4u][i % 4u];
}
