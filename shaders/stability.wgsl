// stability.wgsl: the stability probe. Evaluates shading.wgsl's functions (placed before it, with
// shared/vectors.wgsl and shared/compute.wgsl) on a buffer of inputs, so the stability report
// measures the very code the floor runs.

struct StabilityCase {
    normal: vec4<f32>,
    to_light: vec4<f32>,
    to_view: vec4<f32>,
    shininess: f32,
    model: u32,
    normalized: u32,
    _pad: u32,
}

struct StabilityOutput {
    stable: vec2<f32>,
    naive: vec2<f32>,
}

@group(0) @binding(0) var<storage, read> cases: array<StabilityCase>;
@group(0) @binding(1) var<storage, read_write> outputs: array<StabilityOutput>;

@compute @workgroup_size(specular_lab_COMPUTE_WORKGROUP)
fn probe(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if (i >= arrayLength(&cases)) {
        return;
    }
    let c = cases[i];
    let stable = light_terms(
        c.normal.xyz, c.to_light.xyz, c.to_view.xyz, c.model, c.shininess, c.normalized != 0u);
    let naive = naive_light_terms(c.normal.xyz, c.to_light.xyz, c.to_view.xyz, c.model, c.shininess);
    outputs[i] = StabilityOutput(
        vec2<f32>(stable.diffuse, stable.specular),
        vec2<f32>(naive.diffuse, naive.specular),
    );
}
