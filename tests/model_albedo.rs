//! The model check's albedo against a reference computed here by a different rule: for every
//! shipped model at every setting the check runs (default, each parameter's min and max, so GGX
//! from roughness 0.02 to 1), at every incidence, the check's figure lies within 0.5 % of the
//! reference, or the check says it is under-resolved and its error bound holds the reference.
//!
//! The reference integrates the same GPU values over the half vector H instead of V: θh = (π/2)
//! u³ (cells crowd towards the normal, where a reflection lobe's H sits, whatever its width), a
//! midpoint product rule in (u, φh), V = 2 (L.H) H - L with dV = 4 (L.H) dH. The check's rule is
//! an adaptive Gauss–Legendre cubature over V round the mirror direction: nothing is shared but
//! the lobe.

use std::f64::consts::PI;
use std::path::Path;

use glam::DVec3;
use specular_lab::experiments::model_check::{ALBEDO_INCIDENCES, check_model};
use specular_lab::gpu::lobe_eval::{LobeCase, LobeEvaluator};
use specular_lab::model_file::{self, ModelFile};

/// The reference's cases at one incidence: each evaluated (L, V) pair with its weight (f times
/// the weight, summed, is the albedo).
struct HalfVectorRule {
    cases: Vec<LobeCase>,
    weights: Vec<f64>,
}

impl HalfVectorRule {
    fn new(incidence: f64, u_cells: usize, phi_cells: usize) -> Self {
        let (sin, cos) = incidence.to_radians().sin_cos();
        let l = DVec3::new(sin, 0.0, cos);
        let mut cases = Vec::new();
        let mut weights = Vec::new();
        let du = 1.0 / u_cells as f64;
        let dphi = 2.0 * PI / phi_cells as f64;
        for i in 0..u_cells {
            let u = (i as f64 + 0.5) * du;
            let theta = 0.5 * PI * u.powi(3);
            let dtheta_du = 1.5 * PI * u * u;
            for j in 0..phi_cells {
                let phi = (j as f64 + 0.5) * dphi;
                let h = DVec3::new(
                    theta.sin() * phi.cos(),
                    theta.sin() * phi.sin(),
                    theta.cos(),
                );
                let lh = l.dot(h);
                let v = 2.0 * lh * h - l;
                if lh <= 0.0 || v.z <= 0.0 {
                    continue;
                }
                cases.push(LobeCase::new(
                    [0.0, 0.0, 1.0],
                    l.as_vec3().to_array(),
                    v.as_vec3().to_array(),
                ));
                weights.push(v.z * 4.0 * lh * theta.sin() * dtheta_du * du * dphi);
            }
        }
        Self { cases, weights }
    }

    fn albedo(&self, evaluator: &LobeEvaluator, params: &[f64]) -> f64 {
        let params: Vec<f32> = params.iter().map(|p| *p as f32).collect();
        let values = evaluator
            .evaluate(crate::common::gpu(), &self.cases, &params)
            .expect("evaluates");
        values
            .iter()
            .zip(&self.weights)
            .map(|(f, w)| f64::from(*f) * w)
            .sum()
    }
}

/// The settings the check runs, in its order: the default, then each parameter's min and max.
fn settings(model: &ModelFile) -> Vec<Vec<f64>> {
    let defaults = model.default_params();
    let mut out = vec![defaults.clone()];
    for (i, param) in model.header.params.iter().enumerate() {
        for value in [param.min, param.max] {
            let mut values = defaults.clone();
            values[i] = value;
            out.push(values);
        }
    }
    out
}

#[test]
fn every_shipped_models_albedo_matches_a_half_vector_reference_or_says_it_is_under_resolved() {
    let gpu = crate::common::gpu();
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models");
    let mut models: Vec<ModelFile> = std::fs::read_dir(&folder)
        .expect("assets/models")
        .map(|entry| model_file::load_model_file(&entry.expect("entry").path()).expect("loads"))
        .collect();
    models.sort_by(|a, b| a.origin.cmp(&b.origin));
    let checks: Vec<_> = models
        .iter()
        .map(|m| check_model(gpu, m).expect("checks"))
        .collect();
    let evaluators: Vec<_> = models
        .iter()
        .map(|m| LobeEvaluator::new(gpu, m).expect("builds"))
        .collect();
    let mut compared = 0;
    let mut under_resolved = Vec::new();
    for (k, incidence) in ALBEDO_INCIDENCES.iter().enumerate() {
        // Two resolutions: their difference is the reference's own error (a midpoint rule's
        // error falls 4-fold per halving, so the finer one's is a third of it).
        let coarse = HalfVectorRule::new(*incidence, 1024, 512);
        let fine = HalfVectorRule::new(*incidence, 2048, 1024);
        for ((model, check), evaluator) in models.iter().zip(&checks).zip(&evaluators) {
            for (row, params) in check.rows.iter().zip(settings(model)) {
                assert_eq!(row.params, params, "{}", model.origin);
                let reference = fine.albedo(evaluator, &params);
                let reference_error = (reference - coarse.albedo(evaluator, &params)).abs();
                let (value, bound) = (row.albedo[k], row.albedo_error[k]);
                let place = format!(
                    "{} {} at {incidence}°: check {value} ± {bound:.1e}, reference {reference} ± {reference_error:.1e}",
                    model.origin, row.label
                );
                if reference.is_nan() {
                    assert!(value.is_nan(), "{place}");
                    continue;
                }
                assert!(
                    reference_error <= 1e-3 * reference.abs().max(0.05),
                    "the reference is not converged: {place}"
                );
                let resolved = bound <= 5e-4 * value.abs().max(1.0);
                if resolved {
                    assert!(
                        (value - reference).abs() <= (0.005 * reference.abs()).max(5e-4),
                        "off by more than 0.5 %: {place}"
                    );
                } else {
                    assert!(!row.albedo_resolved, "the row must say so: {place}");
                    under_resolved.push(place.clone());
                }
                // Resolved or not, the bound holds the reference (with the reference's own
                // error).
                assert!(
                    (value - reference).abs() <= bound + reference_error + 1e-6,
                    "the bound does not hold: {place}"
                );
                compared += 1;
            }
        }
    }
    eprintln!("{compared} albedo figures compared; under-resolved: {under_resolved:#?}");
    assert!(
        compared >= 7 * 3 * ALBEDO_INCIDENCES.len() - 3 * 5,
        "{compared}"
    );
    // GGX at the smallest roughness is the lobe the fixed grid could not see: it must be
    // resolved now, at every incidence.
    let ggx = models
        .iter()
        .position(|m| m.origin.ends_with("ggx.wgsl"))
        .expect("ggx.wgsl");
    assert!(
        checks[ggx].rows.iter().all(|row| row.albedo_resolved),
        "{}",
        checks[ggx].to_markdown()
    );
}

/// `@returns brdf`: a Lambertian BRDF, 1/π above the surface, sends back all the light: its
/// albedo is 1 at every incidence (∫ (1/π) N·V dV = 1), and the report says the albedo is the
/// BRDF's own; the same value as a factor is reported as a factor taken as a BRDF.
#[test]
fn a_brdf_models_albedo_is_its_own_and_a_factor_is_taken_as_a_brdf() {
    let body = "fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>) -> f32 {\n\
        if (dot(n, l) <= 0.0 || dot(n, v) <= 0.0) { return 0.0; }\n\
        return 0.3183098861837907;\n}\n";
    for (returns, meaning) in [
        ("// @returns brdf\n", "Returns a BRDF (`@returns brdf`)"),
        ("", "the albedo is the factor taken as a BRDF"),
    ] {
        let source = format!("// @model Lambert\n// @bound 1\n{returns}{body}");
        let file = model_file::parse_model(&source, "lambert.wgsl").expect("valid");
        let check = check_model(crate::common::gpu(), &file).expect("runs");
        for (incidence, albedo) in ALBEDO_INCIDENCES.iter().zip(&check.rows[0].albedo) {
            assert!((albedo - 1.0).abs() < 1e-3, "{incidence}°: {albedo}");
        }
        let report = check.to_markdown();
        assert!(report.contains(meaning), "{report}");
    }
}
