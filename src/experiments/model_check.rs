//! The sanity check of a user's model file, run on the GPU: over the hard cases of the stability
//! probe (light or viewer below the surface, grazing, L = V, L = -V, zero vectors, nearly
//! degenerate pairs) and a grid over the whole sphere, at each parameter's range ends and default,
//! it counts NaN/Inf and negative values and values above the model's bound, measures
//! reciprocity, integrates the directional albedo against incidence, and tells whether the
//! falloff in the plane of incidence decreases away from its peak.
//!
//! Convention: the directional albedo at light direction L is the integral over the hemisphere
//! of f(L, V) (N.V) dV. A model that says `@returns brdf` gives f itself (the floor lights it
//! f · N·L, so this is the share of the light it sends back); a specular factor (`@returns
//! factor`, the default) is taken as a BRDF there, as the chapter's normalized lobes are, and
//! the report says so. A normalized model must keep it at or below 1.

use std::fmt::Write as _;

use glam::DVec3;

use super::albedo_quadrature::{self, directional_albedo};
use crate::gpu::GpuContext;
use crate::gpu::lobe_eval::{LobeCase, LobeEvalError, LobeEvaluator};
use crate::model_file::{ModelFile, Returns};

/// Light elevations (degrees from the normal) of the albedo column.
pub const ALBEDO_INCIDENCES: [f64; 6] = [0.0, 30.0, 60.0, 75.0, 85.0, 89.0];
/// An albedo above 1 by more than this counts as an energy gain (the cubature's error bound,
/// [`albedo_quadrature::target_error`], is 50 times smaller where it is resolved).
pub const ENERGY_TOLERANCE: f64 = 0.01;
/// How many breaking inputs a row keeps, to show.
const EXAMPLES: usize = 3;

/// One parameter setting and what the check found there.
#[derive(Clone, Debug)]
pub struct CheckRow {
    /// The parameters' values, in header order.
    pub params: Vec<f64>,
    /// What the setting is: "default", "roughness min", ...
    pub label: String,
    /// Cases evaluated (hard cases and their swapped twins).
    pub cases: usize,
    /// Values that are NaN or infinite.
    pub non_finite: usize,
    /// Values below 0.
    pub negative: usize,
    /// Values above the model's bound (None without a bound).
    pub above_bound: Option<usize>,
    /// The largest |f(L, V) - f(V, L)| over finite pairs.
    pub reciprocity: f64,
    /// Directional albedo at each of [`ALBEDO_INCIDENCES`].
    pub albedo: Vec<f64>,
    /// The error bound of each albedo, from the adaptive cubature ([`albedo_quadrature`]).
    pub albedo_error: Vec<f64>,
    /// Whether the cubature met its error target at every incidence.
    pub albedo_resolved: bool,
    /// Whether the falloff in the plane of incidence decreases away from its peak, or where
    /// it rises again (viewer angle, degrees).
    pub falloff_rises_at: Option<f64>,
    /// A few inputs that gave NaN/Inf or a negative value, in words.
    pub examples: Vec<String>,
}

impl CheckRow {
    /// Whether this setting breaks the hard rules (NaN/Inf or negative values).
    #[must_use]
    pub fn broken(&self) -> bool {
        self.non_finite > 0 || self.negative > 0
    }
}

/// The check of one model file.
#[derive(Clone, Debug)]
pub struct ModelCheck {
    /// The model's name.
    pub name: String,
    /// Whether it claims energy conservation.
    pub normalized: bool,
    /// What its function returns: a BRDF's albedo is its own, a factor's is the factor taken
    /// as a BRDF.
    pub returns: Returns,
    /// Whether it returns RGB: every value here is its luminance (Rec. 709).
    pub returns_rgb: bool,
    /// The bound its values are held to.
    pub bound: Option<f64>,
    /// The parameter names, for the table's first column.
    pub param_names: Vec<String>,
    /// One row per setting.
    pub rows: Vec<CheckRow>,
}

impl ModelCheck {
    /// Whether any setting gave NaN/Inf or negative values.
    #[must_use]
    pub fn broken(&self) -> bool {
        self.rows.iter().any(CheckRow::broken)
    }

    /// The settings whose albedo exceeds 1 (a normalized model only).
    #[must_use]
    pub fn energy_gains(&self) -> Vec<&CheckRow> {
        if !self.normalized {
            return Vec::new();
        }
        self.rows
            .iter()
            .filter(|row| row.albedo.iter().any(|a| *a > 1.0 + ENERGY_TOLERANCE))
            .collect()
    }

    /// What its albedo column is, in words: a BRDF's own, or a factor taken as a BRDF.
    #[must_use]
    pub fn albedo_meaning(&self) -> &'static str {
        match self.returns {
            Returns::Brdf => {
                "Returns a BRDF (`@returns brdf`): the albedo is the integral of f (N.V)."
            }
            Returns::Factor => {
                "Returns a specular factor (`@returns factor`): the albedo is the factor taken as \
                 a BRDF, the integral of factor (N.V)."
            }
        }
    }

    /// For a model that returns RGB, that every value is its luminance; None otherwise.
    #[must_use]
    pub fn luminance_note(&self) -> Option<&'static str> {
        self.returns_rgb.then_some(
            "It returns RGB: every value here is its luminance (Rec. 709: 0.2126 R + 0.7152 G + \
             0.0722 B).",
        )
    }

    /// The report as Markdown: a table, then the findings in words.
    #[must_use]
    pub fn to_markdown(&self) -> String {
        let mut out = String::new();
        let bound = self
            .bound
            .map_or("none stated".to_owned(), |b| format!("{b}"));
        let _ = writeln!(
            out,
            "# {}: {}, bound {bound}\n",
            self.name,
            if self.normalized {
                "normalized"
            } else {
                "not normalized"
            }
        );
        let _ = writeln!(out, "{}\n", self.albedo_meaning());
        if let Some(note) = self.luminance_note() {
            let _ = writeln!(out, "{note}\n");
        }
        let incidences: Vec<String> = ALBEDO_INCIDENCES.iter().map(|a| format!("{a}°")).collect();
        let _ = writeln!(
            out,
            "| setting | cases | NaN/Inf | negative | above bound | reciprocity max abs | albedo at {} | falloff |",
            incidences.join(" / ")
        );
        let _ = writeln!(out, "|---|---:|---:|---:|---:|---:|---|---|");
        for row in &self.rows {
            let albedo: Vec<String> = row.albedo.iter().map(|a| format!("{a:.3}")).collect();
            let _ = writeln!(
                out,
                "| {} | {} | {} | {} | {} | {:.2e} | {}{} | {} |",
                row.label,
                row.cases,
                row.non_finite,
                row.negative,
                row.above_bound.map_or("—".to_owned(), |n| n.to_string()),
                row.reciprocity,
                albedo.join(" / "),
                under_resolved(row),
                row.falloff_rises_at
                    .map_or("decreases".to_owned(), |at| format!(
                        "rises again at {at:.1}°"
                    )),
            );
        }
        out.push('\n');
        for row in &self.rows {
            for example in &row.examples {
                let _ = writeln!(out, "- {}: {example}", row.label);
            }
        }
        for row in self.energy_gains() {
            let worst = row.albedo.iter().copied().fold(0.0, f64::max);
            let _ = writeln!(
                out,
                "- {}: energy gain: albedo up to {worst:.3} for a model that says it is normalized",
                row.label
            );
        }
        let verdict = if self.broken() {
            "NaN/Inf or negative values found"
        } else {
            "clean: no NaN/Inf, no negative values"
        };
        let _ = writeln!(out, "\nVerdict: {verdict}.");
        out
    }
}

/// Runs the check of `model` on `gpu`.
///
/// # Errors
/// [`LobeEvalError`] when the model cannot be built or run.
pub fn check_model(gpu: &GpuContext, model: &ModelFile) -> Result<ModelCheck, LobeEvalError> {
    let evaluator = LobeEvaluator::new(gpu, model)?;
    let hard = hard_cases();
    let swapped: Vec<LobeCase> = hard
        .iter()
        .map(|c| LobeCase {
            n: c.case.n,
            l: c.case.v,
            v: c.case.l,
        })
        .collect();
    let mut all: Vec<LobeCase> = hard.iter().map(|c| c.case).collect();
    all.extend(swapped);
    let plane = plane_cases();
    let bound = model.bound();
    let mut rows = Vec::new();
    for (label, params) in settings(model) {
        let gpu_params: Vec<f32> = params.iter().map(|p| *p as f32).collect();
        let values = evaluator.evaluate(gpu, &all, &gpu_params)?;
        let (forward, backward) = values.split_at(hard.len());
        let mut row = CheckRow {
            params: params.clone(),
            label,
            cases: values.len(),
            non_finite: values.iter().filter(|v| !v.is_finite()).count(),
            negative: values.iter().filter(|v| **v < 0.0).count(),
            above_bound: bound.map(|b| {
                values
                    .iter()
                    .filter(|v| v.is_finite() && f64::from(**v) > b)
                    .count()
            }),
            reciprocity: forward
                .iter()
                .zip(backward)
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .map(|(a, b)| f64::from((a - b).abs()))
                .fold(0.0, f64::max),
            albedo: Vec::new(),
            albedo_error: Vec::new(),
            albedo_resolved: true,
            falloff_rises_at: None,
            examples: Vec::new(),
        };
        for (case, value) in hard.iter().zip(forward) {
            if row.examples.len() == EXAMPLES {
                break;
            }
            if !value.is_finite() || *value < 0.0 {
                row.examples.push(format!("{} gives {value}", case.what));
            }
        }
        let estimates = directional_albedo(&ALBEDO_INCIDENCES, |pairs| {
            let cases: Vec<LobeCase> = pairs
                .iter()
                .map(|[l, v]| LobeCase::new(to_f32(DVec3::Z), to_f32(*l), to_f32(*v)))
                .collect();
            let values = evaluator.evaluate(gpu, &cases, &gpu_params)?;
            Ok(values.into_iter().map(f64::from).collect())
        })?;
        row.albedo = estimates.iter().map(|e| e.value).collect();
        row.albedo_error = estimates.iter().map(|e| e.error).collect();
        row.albedo_resolved = estimates
            .iter()
            .all(albedo_quadrature::AlbedoEstimate::resolved);
        let plane_values = evaluator.evaluate(gpu, &plane.cases, &gpu_params)?;
        row.falloff_rises_at = rises_after_peak(&plane.view_angles, &plane_values);
        rows.push(row);
    }
    Ok(ModelCheck {
        name: model.header.name.clone(),
        normalized: model.header.normalized,
        returns: model.header.returns,
        returns_rgb: model.returns_rgb,
        bound,
        param_names: model.header.params.iter().map(|p| p.name.clone()).collect(),
        rows,
    })
}

/// The under-resolved mark of a row's albedo, with the largest error bound, or nothing.
#[must_use]
pub fn under_resolved(row: &CheckRow) -> String {
    if row.albedo_resolved {
        return String::new();
    }
    let worst = row.albedo_error.iter().copied().fold(0.0, f64::max);
    format!(" (under-resolved: error up to ±{worst:.1e})")
}

/// The default, then each parameter at its min and at its max (the others at their default).
fn settings(model: &ModelFile) -> Vec<(String, Vec<f64>)> {
    let defaults = model.default_params();
    let shown = |values: &[f64]| {
        model
            .header
            .params
            .iter()
            .zip(values)
            .map(|(p, v)| format!("{} = {v}", p.name))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut out = vec![(format!("default ({})", shown(&defaults)), defaults.clone())];
    for (i, param) in model.header.params.iter().enumerate() {
        for (end, value) in [("min", param.min), ("max", param.max)] {
            let mut values = defaults.clone();
            values[i] = value;
            out.push((format!("{} {end} ({})", param.name, shown(&values)), values));
        }
    }
    out
}

/// A hard case and what it is, in words.
struct HardCase {
    case: LobeCase,
    what: String,
}

/// The direction at `theta` degrees from +Z and azimuth `phi` degrees.
fn direction(theta: f64, phi: f64) -> DVec3 {
    let (t, p) = (theta.to_radians(), phi.to_radians());
    DVec3::new(t.sin() * p.cos(), t.sin() * p.sin(), t.cos())
}

fn to_f32(v: DVec3) -> [f32; 3] {
    v.as_vec3().to_array()
}

/// The hard cases: a grid of L and V over the whole sphere (10° steps, 8 azimuths), grazing
/// angles either side of 90°, L = V, L = -V and pairs within 1e-6 of those, zero vectors, a
/// tilted normal.
fn hard_cases() -> Vec<HardCase> {
    let mut directions = vec![(0.0, 0.0), (180.0, 0.0)];
    for t in (1..18)
        .map(|k| f64::from(k) * 10.0)
        .chain([89.9, 90.0, 90.1])
    {
        for p in (0..8).map(|k| f64::from(k) * 45.0) {
            directions.push((t, p));
        }
    }
    let n = DVec3::Z;
    let mut cases = Vec::new();
    let mut push = |n: DVec3, l: DVec3, v: DVec3, what: String| {
        cases.push(HardCase {
            case: LobeCase::new(to_f32(n), to_f32(l), to_f32(v)),
            what,
        });
    };
    for &(tl, pl) in &directions {
        for &(tv, pv) in &directions {
            push(
                n,
                direction(tl, pl),
                direction(tv, pv),
                format!("L at {tl}° (azimuth {pl}°), V at {tv}° (azimuth {pv}°)"),
            );
        }
    }
    for &(t, p) in &directions {
        let d = direction(t, p);
        let nudge = DVec3::new(1e-6, -1e-6, 1e-6);
        push(n, d, d, format!("L = V at {t}°"));
        push(n, d, -d, format!("L = -V at {t}°"));
        push(n, d, d + nudge, format!("L within 1e-6 of V at {t}°"));
        push(n, d, -d + nudge, format!("L within 1e-6 of -V at {t}°"));
        push(n, DVec3::ZERO, d, format!("L = 0, V at {t}°"));
        push(n, d, DVec3::ZERO, format!("L at {t}°, V = 0"));
        push(
            DVec3::new(0.3, -0.2, 0.9),
            d,
            direction(30.0, 90.0),
            format!("tilted normal, L at {t}°"),
        );
    }
    cases
}

/// The plane of incidence at a light 30° from the normal: the viewer swept from -90° to 90°.
struct PlaneSweep {
    cases: Vec<LobeCase>,
    view_angles: Vec<f64>,
}

fn plane_cases() -> PlaneSweep {
    let l = direction(30.0, 0.0);
    let view_angles: Vec<f64> = (0..=1800).map(|i| f64::from(i) / 10.0 - 90.0).collect();
    let cases = view_angles
        .iter()
        .map(|&a| {
            // Negative angles lie on the light's side of the normal.
            let v = direction(a.abs(), if a < 0.0 { 0.0 } else { 180.0 });
            LobeCase::new(to_f32(DVec3::Z), to_f32(l), to_f32(v))
        })
        .collect();
    PlaneSweep { cases, view_angles }
}

/// Where the falloff rises again after falling from its peak (beyond a relative 1e-4 of the
/// peak, above f32 noise), or None when it decreases away from the peak on both sides. A NaN
/// counts as a rise: the falloff is not a falloff there.
fn rises_after_peak(angles: &[f64], values: &[f32]) -> Option<f64> {
    if let Some(i) = values.iter().position(|v| !v.is_finite()) {
        return Some(angles[i]);
    }
    let (peak, peak_value) = values
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, v)| (i, f64::from(*v)))?;
    let slack = 1e-4 * peak_value.abs();
    let rises = |range: &mut dyn Iterator<Item = usize>| {
        let mut lowest = peak_value;
        for i in range {
            let value = f64::from(values[i]);
            if value > lowest + slack {
                return Some(angles[i]);
            }
            lowest = lowest.min(value);
        }
        None
    };
    rises(&mut (peak + 1..values.len())).or_else(|| rises(&mut (0..peak).rev()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_falloff_that_rises_again_is_found_where_it_rises() {
        let angles = [0.0, 1.0, 2.0, 3.0, 4.0];
        assert_eq!(rises_after_peak(&angles, &[0.1, 0.5, 1.0, 0.5, 0.2]), None);
        assert_eq!(
            rises_after_peak(&angles, &[0.1, 0.5, 1.0, 0.2, 0.4]),
            Some(4.0)
        );
        assert_eq!(
            rises_after_peak(&angles, &[0.3, 0.1, 1.0, 0.5, 0.2]),
            Some(0.0)
        );
        assert_eq!(
            rises_after_peak(&angles, &[0.0, f32::NAN, 1.0, 0.5, 0.2]),
            Some(1.0)
        );
    }

    #[test]
    fn the_hard_cases_hold_the_named_degenerate_pairs() {
        let cases = hard_cases();
        let has = |what: &str| cases.iter().any(|c| c.what.starts_with(what));
        for what in [
            "L = V at",
            "L = -V at",
            "L = 0,",
            "tilted normal",
            "L at 90.1°",
        ] {
            assert!(has(what), "{what}");
        }
        assert!(cases.len() > 20_000);
    }
}
