// shared/compute.wgsl: what every compute shader shares (stability.wgsl, lobe_eval.wgsl).

// The workgroup size, set from src/gpu/mod.rs's COMPUTE_WORKGROUP when the pipeline is built,
// so that the dispatch and the shader cannot disagree.
override specular_lab_COMPUTE_WORKGROUP: u32 = 64u;
