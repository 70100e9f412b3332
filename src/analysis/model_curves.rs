//! The plots' curves for a model file: angular falloff, floor profile and polar lobe, the same
//! curve types as the built-in models' ([`super::falloff`], [`super::profile`], [`super::polar`])
//! but evaluated on the GPU in f32 through a [`LobeEvaluator`], one dispatch per curve. There is
//! no f64 mirror of a user's code: the plots label these "GPU f32".
//!
//! Each curve comes in two forms: `*_at` evaluates the model at given sample positions (the
//! built-in curve's own, for comparing the two point by point), the other picks positions
//! itself. A user's lobe has no known width, so those spread half their budget evenly and half
//! geometrically around the peak direction (0.001° to the whole domain), which resolves a lobe
//! as narrow as a Phong exponent of about 1e6.
//!
//! The geometry is the built-in curves' wherever the built-in curve is a function of real
//! vectors (profile, polar). The built-in angular falloff is a function of α alone (the angle
//! between V and the mirror direction R, from 0 to 180°); a model file needs vectors, and the
//! one path on which the chapter's two lobes are exactly their α functions at every α in
//! [0°, 180°] with both L and V above the surface is retro-reflection: L = V at α/2 from the
//! normal (then V·R = cos α and N·H = cos(α/2)). The falloff of a model file is taken on it.
//!
//! The three curves show a model as the floor shows it, per unit of light: a specular factor
//! as it is, a BRDF (`@returns brdf`, every .brdf file) times N·L, so that a lobe written
//! either way is drawn on the built-in models' scale. The BRDF views take f itself
//! ([`ModelLobe::pair_values`]).

use glam::DVec3;

use super::falloff::{Curve, MAX_POINTS, MIN_POINTS, STEP_GAP_DEG};
use super::polar::{clamp_incidence, plane_direction};
use super::profile::profile_line;
use crate::gpu::GpuContext;
use crate::gpu::lobe_eval::{LobeCase, LobeEvalError, LobeEvaluator};
use crate::model_file::Returns;
use crate::scene::Scene;

/// The smallest angular offset from the peak that the geometric share of samples reaches, in
/// degrees.
const FINEST_DEG: f64 = 1e-3;

/// A model file's lobe as the plots evaluate it: its compiled evaluator and its parameter
/// values (in header order).
#[derive(Clone, Copy)]
pub struct ModelLobe<'a> {
    /// The model file's compute pipeline.
    pub evaluator: &'a LobeEvaluator,
    /// One value per declared parameter, in header order.
    pub params: &'a [f64],
}

impl ModelLobe<'_> {
    /// The model's values at `cases`, one dispatch (per million cases), as f64.
    fn values(&self, gpu: &GpuContext, cases: &[LobeCase]) -> Result<Vec<f64>, LobeEvalError> {
        let params: Vec<f32> = self.params.iter().map(|p| *p as f32).collect();
        Ok(self
            .evaluator
            .evaluate(gpu, cases, &params)?
            .into_iter()
            .map(f64::from)
            .collect())
    }

    /// The model's values as the floor shows them at the (N, L, V) `geometry` (L need not be
    /// unit): the value times N·L for a BRDF, the value itself for a factor.
    fn shown_values(
        &self,
        gpu: &GpuContext,
        geometry: &[(DVec3, DVec3, DVec3)],
    ) -> Result<Vec<f64>, LobeEvalError> {
        let cases: Vec<LobeCase> = geometry.iter().map(|(n, l, v)| case(*n, *l, *v)).collect();
        let values = self.values(gpu, &cases)?;
        if self.evaluator.returns == Returns::Factor {
            return Ok(values);
        }
        Ok(values
            .into_iter()
            .zip(geometry)
            .map(|(f, (n, l, _))| f * n.dot(l.normalize_or_zero()).max(0.0))
            .collect())
    }

    /// The model's values at (L, V) pairs about the normal N = +Z, one dispatch (per million
    /// pairs), as f64: the form the BRDF views ([`super::brdf_lobe`]) evaluate in.
    ///
    /// # Errors
    /// [`LobeEvalError`] when the device fails.
    pub fn pair_values(
        &self,
        gpu: &GpuContext,
        pairs: &[[DVec3; 2]],
    ) -> Result<Vec<f64>, LobeEvalError> {
        let cases: Vec<LobeCase> = pairs.iter().map(|[l, v]| case(DVec3::Z, *l, *v)).collect();
        self.values(gpu, &cases)
    }
}

fn case(n: DVec3, l: DVec3, v: DVec3) -> LobeCase {
    LobeCase::new(
        n.as_vec3().to_array(),
        l.as_vec3().to_array(),
        v.as_vec3().to_array(),
    )
}

/// Offsets from 0 to `extent`, geometric from [`FINEST_DEG`] (0 included), `count` of them.
fn geometric(extent: f64, count: usize) -> impl Iterator<Item = f64> {
    let (lo, hi) = (FINEST_DEG.ln(), extent.max(FINEST_DEG).ln());
    let last = count.saturating_sub(2).max(1);
    std::iter::once(0.0).chain((0..count.saturating_sub(1)).map(move |i| {
        if i == last {
            extent
        } else {
            (lo + (hi - lo) * (i as f64 / last as f64)).exp()
        }
    }))
}

/// Sorted, finite, without duplicates.
fn tidy(mut xs: Vec<f64>) -> Vec<f64> {
    xs.retain(|x| x.is_finite());
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    xs
}

/// The model's angular falloff at the angles `alphas_deg` (each clamped to [0°, 180°]): the
/// value with L = V at α/2 from the normal (see the module docs), as a [`Curve`] with x = α.
///
/// # Errors
/// [`LobeEvalError`] when the evaluation fails (wrong parameter count, the device).
pub fn model_falloff_at(
    gpu: &GpuContext,
    lobe: ModelLobe<'_>,
    alphas_deg: &[f64],
) -> Result<Curve, LobeEvalError> {
    let geometry: Vec<_> = alphas_deg
        .iter()
        .map(|a| {
            let l = plane_direction(-0.5 * a.clamp(0.0, 180.0));
            (DVec3::Y, l, l)
        })
        .collect();
    let values = lobe.shown_values(gpu, &geometry)?;
    Ok(Curve {
        points: alphas_deg
            .iter()
            .zip(values)
            .map(|(a, y)| [a.clamp(0.0, 180.0), y])
            .collect(),
    })
}

/// The model's angular falloff from α = 0° to 180° with at most `max_points` points (clamped
/// to [[`MIN_POINTS`], [`MAX_POINTS`]]): half spread evenly, half geometrically from the peak
/// direction α = 0, plus 90° and 180° and the points [`STEP_GAP_DEG`] before them (where the
/// chapter's lobes and many others cut off).
///
/// # Errors
/// As [`model_falloff_at`].
pub fn model_angular_falloff(
    gpu: &GpuContext,
    lobe: ModelLobe<'_>,
    max_points: usize,
) -> Result<Curve, LobeEvalError> {
    let budget = max_points.clamp(MIN_POINTS, MAX_POINTS) - 4;
    let even = budget / 2;
    let mut alphas: Vec<f64> = super::numeric::linspace(0.0, 180.0, even)
        .chain(geometric(180.0, budget - even))
        .collect();
    alphas.extend([90.0 - STEP_GAP_DEG, 90.0, 180.0 - STEP_GAP_DEG, 180.0]);
    model_falloff_at(gpu, lobe, &tidy(alphas))
}

/// The model's floor profile at the signed distances `positions` along the line of
/// [`super::profile::floor_profile`]: `specular_strength` × the model's value with N = +y,
/// L = light − p and V = camera − p, as `floor_model.wgsl` shades the floor. Empty where the
/// line misses the floor.
///
/// # Errors
/// As [`model_falloff_at`].
pub fn model_profile_at(
    gpu: &GpuContext,
    lobe: ModelLobe<'_>,
    scene: &Scene,
    positions: &[f64],
) -> Result<Curve, LobeEvalError> {
    let Some((foot, dir, _)) = profile_line(scene) else {
        return Ok(Curve::default());
    };
    let light = scene.light.position.as_dvec3();
    let eye = scene.camera.position.as_dvec3();
    let geometry: Vec<_> = positions
        .iter()
        .map(|s| {
            let p = foot + dir * *s;
            (DVec3::Y, light - p, eye - p)
        })
        .collect();
    let strength = f64::from(scene.material.specular_strength);
    let values = lobe.shown_values(gpu, &geometry)?;
    Ok(Curve {
        points: positions
            .iter()
            .zip(values)
            .map(|(s, y)| [*s, strength * y])
            .collect(),
    })
}

/// The model's floor profile with at most `samples` points (clamped to [[`MIN_POINTS`],
/// [`MAX_POINTS`]]): half spread evenly over the line inside the floor, half geometrically on
/// both sides of the mirror point (where the segment from the light to the eye's reflection in
/// the floor meets it, projected onto the line), where the chapter's lobes and every
/// microfacet lobe peak. Empty where the line misses the floor.
///
/// # Errors
/// As [`model_falloff_at`].
pub fn model_floor_profile(
    gpu: &GpuContext,
    lobe: ModelLobe<'_>,
    scene: &Scene,
    samples: usize,
) -> Result<Curve, LobeEvalError> {
    let Some((foot, dir, (s0, s1))) = profile_line(scene) else {
        return Ok(Curve::default());
    };
    let budget = samples.clamp(MIN_POINTS, MAX_POINTS);
    let even = budget / 2;
    let mut positions: Vec<f64> = super::numeric::linspace(s0, s1, even).collect();
    let light = scene.light.position.as_dvec3();
    let eye = scene.camera.position.as_dvec3();
    let h = foot.y;
    let reflected = DVec3::new(eye.x, 2.0 * h - eye.y, eye.z);
    if light.y > h && eye.y > h {
        let t = (light.y - h) / (light.y - reflected.y);
        let mirror = (light + (reflected - light) * t - foot).dot(dir);
        if (s0..=s1).contains(&mirror) {
            let side = (budget - even) / 2;
            let extent = s1 - s0;
            for d in geometric(extent, side) {
                positions.push(mirror - d);
                positions.push(mirror + d);
            }
            positions.push(mirror);
        }
    }
    positions.retain(|s| (s0..=s1).contains(s));
    let positions = tidy(positions);
    model_profile_at(gpu, lobe, scene, &positions)
}

/// The model's polar lobe at the outgoing angles `angles_deg` (φ from the normal, positive on
/// the mirror side) for a light at `incidence_deg` from the normal: the points r(φ)·(sin φ,
/// cos φ), r the model's value with N = +y, L at −θi, V at φ, as
/// [`super::polar::polar_lobe`] draws the built-in lobes. Empty for a NaN incidence.
///
/// # Errors
/// As [`model_falloff_at`].
pub fn model_polar_at(
    gpu: &GpuContext,
    lobe: ModelLobe<'_>,
    incidence_deg: f64,
    angles_deg: &[f64],
) -> Result<Vec<[f64; 2]>, LobeEvalError> {
    let Some(incidence) = clamp_incidence(incidence_deg) else {
        return Ok(Vec::new());
    };
    let l = plane_direction(-incidence);
    let views: Vec<DVec3> = angles_deg
        .iter()
        .map(|phi| plane_direction(phi.clamp(-90.0, 90.0)))
        .collect();
    let geometry: Vec<_> = views.iter().map(|v| (DVec3::Y, l, *v)).collect();
    let values = lobe.shown_values(gpu, &geometry)?;
    Ok(views
        .iter()
        .zip(values)
        .map(|(v, r)| [r * v.x, r * v.y])
        .collect())
}

/// The model's polar lobe with at most `points` points (clamped to [[`MIN_POINTS`],
/// [`MAX_POINTS`]]): half spread evenly over φ in [−90°, 90°], half geometrically on both
/// sides of the mirror direction φ = θi, plus the horizon (±90° and [`STEP_GAP_DEG`] inside)
/// and Phong's cut-off φ = θi − 90°. Empty for a NaN incidence.
///
/// # Errors
/// As [`model_falloff_at`].
pub fn model_polar_lobe(
    gpu: &GpuContext,
    lobe: ModelLobe<'_>,
    incidence_deg: f64,
    points: usize,
) -> Result<Vec<[f64; 2]>, LobeEvalError> {
    let Some(incidence) = clamp_incidence(incidence_deg) else {
        return Ok(Vec::new());
    };
    let budget = points.clamp(MIN_POINTS, MAX_POINTS) - 6;
    let even = budget / 2;
    let mut angles: Vec<f64> = super::numeric::linspace(-90.0, 90.0, even).collect();
    for d in geometric(180.0, (budget - even) / 2) {
        angles.push(incidence - d);
        angles.push(incidence + d);
    }
    angles.extend([
        -90.0,
        -90.0 + STEP_GAP_DEG,
        90.0 - STEP_GAP_DEG,
        90.0,
        incidence - 90.0,
        incidence - 90.0 + STEP_GAP_DEG,
    ]);
    angles.retain(|phi| (-90.0..=90.0).contains(phi));
    model_polar_at(gpu, lobe, incidence, &tidy(angles))
}
