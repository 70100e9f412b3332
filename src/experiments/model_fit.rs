//! Match, generalised to model files: the value of one parameter of a model file whose lobe
//! best matches a built-in lobe (Phong or Blinn-Phong at an exponent) in the plane of
//! incidence, e.g. the GGX roughness that matches Blinn-Phong 32.
//!
//! The light sits at θi from the normal and the viewer sweeps the plane of incidence from −90°
//! to 90° in 0.1° steps, as in the exponent fit of [`crate::analysis::matching`]. A model
//! file's lobe is a BRDF with a peak of its own (GGX's grows as the roughness falls) while the
//! chapter's lobes peak at 1, so both are scaled to a peak of 1 over the sweep: the fit matches
//! shapes. The model's values are GPU f32 (there is no f64 mirror of a user's code), the target's
//! the f64 mirror. The parameter is scanned over its declared range (evenly in its scale) and
//! refined by golden-section search in the best cell.
//!
//! [`fit_param_floor`] fits over the floor pixels of a scene's camera instead: the same least
//! squares of peak-normalized lobes, at each pixel's (N, L, V), one dispatch per value tried.
//!
//! What is compared is what the floor shows: a model that returns a BRDF (`@returns brdf`, every
//! `.brdf` file) as f · N·L, a factor as it is; so a `.brdf` copy of a chapter's lobe fits back
//! its exponent with a peak scale of 1, over the plane and over the floor pixels alike.

use glam::DVec3;

use crate::analysis::matching::floor_configs;
use crate::analysis::numeric::golden_section;
use crate::gpu::GpuContext;
use crate::gpu::lobe_eval::{LobeCase, LobeEvalError, LobeEvaluator};
use crate::model_file::{ModelFile, ParamScale, Returns};
use crate::scene::Scene;
use crate::shading::{self, Model};

/// Parameter values scanned before the refinement.
const SCAN_POINTS: usize = 64;

/// A fitted parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamFit {
    /// The parameter's name.
    pub name: String,
    /// Its fitted value.
    pub value: f64,
    /// Root mean square of the peak-normalized residual over the sweep.
    pub rms: f64,
    /// The largest absolute peak-normalized residual at the fitted value.
    pub max: f64,
    /// Whether the best value lies at an end of the parameter's range (the model cannot get
    /// closer within its declared range).
    pub at_range_end: bool,
    /// The target's peak over the model's peak at the fitted value, over the same sweep: the
    /// specular scale that makes the fitted model peak as bright as the target ("also match
    /// the peak"). NaN where the model's peak is not above 0.
    pub peak_scale: f64,
}

/// Fits parameter `param` of `model` (the others at their default) to the built-in `target`
/// lobe at exponent `exponent`, for a light `incidence_deg` from the normal.
///
/// # Errors
/// [`LobeEvalError`] when the model cannot be built or run, or `param` is out of range.
pub fn fit_param(
    gpu: &GpuContext,
    model: &ModelFile,
    param: usize,
    target: Model,
    exponent: f64,
    incidence_deg: f64,
) -> Result<ParamFit, LobeEvalError> {
    let theta = incidence_deg.to_radians();
    let l = DVec3::new(theta.sin(), 0.0, theta.cos());
    let views: Vec<DVec3> = (0..=1800)
        .map(|i| {
            // Positive angles on the mirror side.
            let a = (f64::from(i) / 10.0 - 90.0).to_radians();
            DVec3::new(-a.sin(), 0.0, a.cos())
        })
        .collect();
    let configs: Vec<(DVec3, DVec3, DVec3)> = views.iter().map(|v| (DVec3::Z, l, *v)).collect();
    fit_over(gpu, model, param, target, exponent, &configs)
}

/// Fits parameter `param` of `model` (the others at their default) to the built-in `target`
/// lobe at exponent `exponent` over the floor pixels that `scene`'s camera sees through a
/// `width` × `height` target: the least squares of the two lobes, each scaled to a peak of 1
/// over those pixels, at each pixel's (N, L, V) (the reference renderer's rays through the
/// pixel centres, [`crate::analysis::matching::floor_configs`]). One GPU dispatch over every
/// pixel per parameter value tried. The scene's material (strength, exponents, normalization)
/// is not used: the target is `target` at `exponent`, unnormalized.
///
/// # Errors
/// [`LobeEvalError`] when the model cannot be built or run, `param` is out of range, or no
/// floor pixel is in view.
pub fn fit_param_floor(
    gpu: &GpuContext,
    model: &ModelFile,
    param: usize,
    target: Model,
    exponent: f64,
    scene: &Scene,
    (width, height): (u32, u32),
) -> Result<ParamFit, LobeEvalError> {
    let configs = floor_configs(scene, width, height, 1);
    if configs.is_empty() {
        return Err(LobeEvalError {
            model: model.origin.clone(),
            reason: format!("no floor pixel in view at {width}×{height}"),
        });
    }
    fit_over(gpu, model, param, target, exponent, &configs)
}

/// The fit of parameter `param` over the shading configurations `configs` (N, L, V).
fn fit_over(
    gpu: &GpuContext,
    model: &ModelFile,
    param: usize,
    target: Model,
    exponent: f64,
    configs: &[(DVec3, DVec3, DVec3)],
) -> Result<ParamFit, LobeEvalError> {
    let decl = model
        .header
        .params
        .get(param)
        .ok_or_else(|| LobeEvalError {
            model: model.origin.clone(),
            reason: format!("no parameter {param}"),
        })?;
    let evaluator = LobeEvaluator::new(gpu, model)?;
    let wanted: Vec<f64> = configs
        .iter()
        .map(|(n, l, v)| shading::light_terms(*n, *l, *v, target, exponent, false).specular)
        .collect();
    let wanted_peak = peak_of(&wanted);
    let wanted = peak_normalized(wanted);
    let lit = floor_weights(model, configs);
    let cases: Vec<LobeCase> = configs
        .iter()
        .map(|(n, l, v)| {
            LobeCase::new(
                n.as_vec3().to_array(),
                l.as_vec3().to_array(),
                v.as_vec3().to_array(),
            )
        })
        .collect();
    let defaults = model.default_params();
    // From the scan coordinate t in [0, 1] to the parameter's value, in its scale.
    let value_at = |t: f64| match decl.scale {
        ParamScale::Linear => decl.min + t * (decl.max - decl.min),
        ParamScale::Log => (decl.min.ln() + t * (decl.max.ln() - decl.min.ln())).exp(),
    };
    let failure = std::cell::RefCell::new(None);
    // (rms, max) of the residual at t, and the model's own peak there.
    let residual_at = |t: f64| {
        let mut params: Vec<f32> = defaults.iter().map(|p| *p as f32).collect();
        params[param] = value_at(t) as f32;
        match evaluator.evaluate(gpu, &cases, &params) {
            Ok(values) => {
                // What the floor shows of the model: a BRDF's f · N·L, a factor as it is (for a
                // BRDF the light's N·L varies over the floor's pixels, and the peak to match is
                // the floor's).
                let got: Vec<f64> = values
                    .iter()
                    .zip(&lit)
                    .map(|(v, w)| f64::from(*v) * w)
                    .collect();
                let peak = peak_of(&got);
                let got = peak_normalized(got);
                let sum: f64 = got.iter().zip(&wanted).map(|(a, b)| (a - b).powi(2)).sum();
                let max = got
                    .iter()
                    .zip(&wanted)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max);
                ((sum / got.len() as f64).sqrt(), max, peak)
            }
            Err(e) => {
                failure.borrow_mut().get_or_insert(e);
                (f64::INFINITY, f64::INFINITY, f64::NAN)
            }
        }
    };
    let rms_at = |t: f64| residual_at(t).0;
    let step = 1.0 / (SCAN_POINTS - 1) as f64;
    let scan: Vec<f64> = (0..SCAN_POINTS).map(|i| rms_at(i as f64 * step)).collect();
    if let Some(e) = failure.borrow_mut().take() {
        return Err(e);
    }
    let best = scan
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .map_or(0, |(i, _)| i);
    let centre = best as f64 * step;
    let (t, rms) = golden_section(
        &|t| rms_at(t),
        (centre - step).max(0.0),
        (centre + step).min(1.0),
    );
    if let Some(e) = failure.borrow_mut().take() {
        return Err(e);
    }
    // The scan's own ends are candidates too: golden-section search never evaluates them.
    let (t, rms) = if scan[best] < rms {
        (centre, scan[best])
    } else {
        (t, rms)
    };
    let (_, max, peak) = residual_at(t);
    if let Some(e) = failure.borrow_mut().take() {
        return Err(e);
    }
    Ok(ParamFit {
        name: decl.name.clone(),
        value: value_at(t),
        rms,
        max,
        at_range_end: t <= 1e-9 || t >= 1.0 - 1e-9,
        peak_scale: if peak > 0.0 {
            wanted_peak / peak
        } else {
            f64::NAN
        },
    })
}

/// What the floor multiplies `model`'s value by at each of `configs` (N, L, V; L and V need
/// not be unit): N·L for a model that returns a BRDF (`@returns brdf`), 1 for a factor.
fn floor_weights(model: &ModelFile, configs: &[(DVec3, DVec3, DVec3)]) -> Vec<f64> {
    configs
        .iter()
        .map(|(n, l, _)| {
            // The floor configurations carry L unnormalized (light − point).
            if model.header.returns == Returns::Brdf {
                n.dot(l.normalize_or_zero()).max(0.0)
            } else {
                1.0
            }
        })
        .collect()
}

/// The largest finite value of `values` (0 when there is none above 0).
fn peak_of(values: &[f64]) -> f64 {
    values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
}

/// `values` scaled to a largest value of 1 (all zero, or NaN where a value is not finite,
/// stays as it is).
fn peak_normalized(values: Vec<f64>) -> Vec<f64> {
    let peak = peak_of(&values);
    if peak > 0.0 {
        values.into_iter().map(|v| v / peak).collect()
    } else {
        values
    }
}
