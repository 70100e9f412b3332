//! Running the probe: on the GPU through [`StabilityPass`] ([`run_stability`]), or on the CPU
//! through the f32 twin of the WGSL for tests without a GPU ([`cpu_twin_outputs`]).

use rayon::prelude::*;

use super::{StabilityReport, analyze, stability_cases};
use crate::gpu::GpuContext;
use crate::gpu::stability::{StabilityCase, StabilityOutput, StabilityPass, StabilityPassError};
use crate::shading;

/// The seed of the probe's case set: fixed, so that every run checks the same cases.
pub const STABILITY_SEED: u64 = 0x5EED;

/// Runs the probe on `gpu` over the full case set and analyzes it against the f64 mirror.
///
/// # Errors
/// [`StabilityPassError`] when the GPU work fails.
pub fn run_stability(gpu: &GpuContext) -> Result<StabilityReport, StabilityPassError> {
    run_stability_with_progress(gpu, |_, _| {})
}

/// As [`run_stability`], telling `progress` each stage as it starts (a fraction in [0, 1] of
/// the whole and what is being done).
///
/// # Errors
/// [`StabilityPassError`] when the GPU work fails.
pub fn run_stability_with_progress(
    gpu: &GpuContext,
    mut progress: impl FnMut(f32, &str),
) -> Result<StabilityReport, StabilityPassError> {
    progress(0.0, "generating the cases");
    let set = stability_cases(STABILITY_SEED);
    progress(0.1, "running the cases on the GPU");
    let outputs = StabilityPass::new(gpu).run(gpu, &set.cases)?;
    progress(0.4, "holding the outputs against the f64 mirror");
    let report = analyze(&gpu.adapter_summary(), &set, &outputs);
    progress(1.0, "done");
    Ok(report)
}

/// Evaluates both forms on the CPU: [`shading::twin::light_terms`] (the f32 twin of the WGSL
/// stable form) and an f32 copy of the WGSL `naive_light_terms`; for tests without a GPU.
#[must_use]
pub fn cpu_twin_outputs(cases: &[StabilityCase]) -> Vec<StabilityOutput> {
    cases
        .par_iter()
        .map(|case| {
            let (normal, to_light, to_view) = case.vectors();
            let model = case.shading_model();
            let (d, s) = shading::twin::light_terms(
                normal,
                to_light,
                to_view,
                model,
                case.shininess,
                case.is_normalized(),
            );
            let (nd, ns) =
                shading::twin::naive_light_terms(normal, to_light, to_view, model, case.shininess);
            StabilityOutput {
                stable: [d, s],
                naive: [nd, ns],
            }
        })
        .collect()
}
