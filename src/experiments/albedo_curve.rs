//! The directional albedo of a lobe against the light's angle of incidence, 0° to 89°, by the
//! model check's adaptive cubature ([`super::albedo_quadrature`]): f64 for a built-in model,
//! the GPU for a model file. The lobe's value is taken as a BRDF; for a lobe that is a bare
//! specular factor (the chapter's un-normalized Phong and Blinn-Phong, a model file whose
//! header does not say `normalized`), the curve's label says so.

use super::albedo_quadrature::{AlbedoEstimate, directional_albedo};
use crate::analysis::brdf_lobe::BrdfLobe;
use crate::gpu::lobe_eval::LobeEvalError;

/// What a lobe that is a specular factor is labelled with.
pub const FACTOR_AS_BRDF: &str = "factor taken as a BRDF";

/// The one line that says what an albedo curve shows.
pub const ALBEDO_CAPTION: &str = "Directional albedo: the energy the lobe returns (∫ f (N·V) dV) \
                                  against the light's angle from the normal; 1 returns all of it";

/// The albedo of one lobe at each incidence.
#[derive(Clone, Debug, PartialEq)]
pub struct AlbedoCurve {
    /// The lobe's name, with [`FACTOR_AS_BRDF`] when it is a factor.
    pub label: String,
    /// The light's angles from the normal, degrees.
    pub incidence_deg: Vec<f64>,
    /// The estimate (value and error bound) at each.
    pub estimates: Vec<AlbedoEstimate>,
}

impl AlbedoCurve {
    /// The largest error bound of the curve.
    #[must_use]
    pub fn worst_error(&self) -> f64 {
        self.estimates.iter().map(|e| e.error).fold(0.0, f64::max)
    }
}

/// The incidences of the curve: 0° to 89° in steps of `step_deg`, 89° always included.
#[must_use]
pub fn curve_incidences(step_deg: f64) -> Vec<f64> {
    let steps = (89.0 / step_deg).floor() as usize;
    let mut out: Vec<f64> = (0..=steps).map(|i| i as f64 * step_deg).collect();
    if out.last().is_some_and(|last| *last < 89.0) {
        out.push(89.0);
    }
    out
}

/// The label of `lobe`'s curve: its name, and [`FACTOR_AS_BRDF`] unless it is a BRDF.
#[must_use]
pub fn albedo_label(lobe: &BrdfLobe<'_>) -> String {
    if lobe.is_brdf() {
        lobe.name()
    } else {
        format!("{}, {FACTOR_AS_BRDF}", lobe.name())
    }
}

/// The albedo of `lobe` at each of `incidences` (degrees), every incidence refined together (one
/// batch, one GPU dispatch for a file, per refinement round).
///
/// # Errors
/// [`LobeEvalError`] when a model file's evaluation fails on the device.
pub fn albedo_curve(lobe: &BrdfLobe<'_>, incidences: &[f64]) -> Result<AlbedoCurve, LobeEvalError> {
    let estimates = directional_albedo(incidences, |pairs| lobe.values(pairs))?;
    Ok(AlbedoCurve {
        label: albedo_label(lobe),
        incidence_deg: incidences.to_vec(),
        estimates,
    })
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use super::*;
    use crate::shading::Model;

    #[test]
    fn normalized_blinn_phong_returns_all_its_energy_at_normal_incidence() {
        for n in [1.0, 8.0, 32.0, 256.0] {
            // Worked here, not taken from `shading`: at normal incidence the half vector is
            // θ/2 from N, so the factor's albedo is ∫ cos^n(θ/2) cos θ dω. With u = cos(θ/2),
            // cos θ = 2u² − 1 and dω = 2π d(cos θ) = 8π u du, over u from 1/√2 to 1:
            // 8π [2 (1 − 2^(−(n+4)/2)) / (n + 4) − (1 − 2^(−(n+2)/2)) / (n + 2)].
            let integral = 8.0
                * PI
                * (2.0 * (1.0 - (-(n + 4.0) / 2.0_f64).exp2()) / (n + 4.0)
                    - (1.0 - (-(n + 2.0) / 2.0_f64).exp2()) / (n + 2.0));
            let lobe = BrdfLobe::Builtin {
                model: Model::BlinnPhong,
                shininess: n,
                normalized: true,
            };
            let curve = albedo_curve(&lobe, &[0.0]).expect("f64");
            let estimate = curve.estimates[0];
            assert!(estimate.resolved(), "n {n}: {estimate:?}");
            assert!(
                (estimate.value - 1.0).abs() <= estimate.error.max(1e-9),
                "n {n}: {estimate:?} (integral {integral})"
            );
            // The bare factor integrates to the closed form itself, and says it is a factor.
            let factor = BrdfLobe::Builtin {
                model: Model::BlinnPhong,
                shininess: n,
                normalized: false,
            };
            let curve = albedo_curve(&factor, &[0.0]).expect("f64");
            let estimate = curve.estimates[0];
            assert!(
                (estimate.value - integral).abs() <= estimate.error.max(1e-9),
                "n {n}: {estimate:?} against {integral}"
            );
            assert!(curve.label.ends_with(FACTOR_AS_BRDF), "{}", curve.label);
        }
    }

    #[test]
    fn the_incidences_run_from_0_to_89() {
        let all = curve_incidences(1.0);
        assert_eq!(all.len(), 90);
        assert!(all[0].abs() < f64::EPSILON && (all[89] - 89.0).abs() < f64::EPSILON);
        let coarse = curve_incidences(10.0);
        assert_eq!(coarse.last().copied(), Some(89.0));
        assert_eq!(coarse.len(), 10);
    }
}
