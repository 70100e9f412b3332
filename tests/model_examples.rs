//! The shipped anisotropic and RGB examples against their formulas written out here in f64, at
//! 1000 random (L, V) pairs above the surface, within 1e-4 relative where the value is above
//! 1e-3: the anisotropic Ward in the fixed frame about N = +Z (X = +x, Y = −y), the gold Fresnel
//! as the luminance (Rec. 709) of its RGB.

use std::f64::consts::PI;

use glam::DVec3;
use specular_lab::gpu::lobe_eval::{LobeCase, LobeEvaluator};
use specular_lab::model_file::{self, ModelFile};

use crate::common;

/// The model's GPU values at `cases` with `params`, against `formula` at `pairs`; how many were
/// compared.
fn compare(
    file: &ModelFile,
    params: &[f64],
    pairs: &[[DVec3; 2]],
    cases: &[LobeCase],
    formula: impl Fn(DVec3, DVec3) -> f64,
) -> usize {
    let evaluator = LobeEvaluator::new(common::gpu(), file).expect("builds");
    let values: Vec<f32> = params.iter().map(|p| *p as f32).collect();
    let got = evaluator
        .evaluate(common::gpu(), cases, &values)
        .expect("runs");
    let mut compared = 0;
    for ([l, v], got) in pairs.iter().zip(got) {
        let want = formula(*l, *v);
        if want > 1e-3 {
            let relative = (f64::from(got) - want).abs() / want;
            assert!(
                relative < 1e-4,
                "{} L {l} V {v} {params:?}: {got} vs {want}",
                file.origin
            );
            compared += 1;
        }
    }
    compared
}

#[test]
fn anisotropic_ward_matches_its_formula_in_the_fixed_frame() {
    let file = model_file::load_model_file(&common::shipped_model("anisotropic-ward.wgsl"))
        .expect("loads");
    let (pairs, cases) = common::random_pairs_above(1000);
    // The frame about N = +Z: X = +x, Y = −y (shared/vectors.wgsl's rule).
    let (x, y) = (DVec3::X, DVec3::NEG_Y);
    let mut compared = 0;
    for (ax, ay) in [(0.1, 0.3), (0.4, 0.07)] {
        compared += compare(&file, &[ax, ay], &pairs, &cases, |l, v| {
            let h = (l + v).normalize();
            let exponent = -((h.dot(x) / ax).powi(2) + (h.dot(y) / ay).powi(2)) / (h.z * h.z);
            exponent.exp() / (4.0 * PI * ax * ay * (l.z * v.z).sqrt())
        });
    }
    assert!(compared > 300, "{compared} values compared");
}

#[test]
fn gold_fresnel_is_the_luminance_of_its_rgb() {
    let file =
        model_file::load_model_file(&common::shipped_model("gold-fresnel.glsl")).expect("loads");
    assert!(file.returns_rgb);
    let (pairs, cases) = common::random_pairs_above(1000);
    let f0 = [1.0, 0.71, 0.29];
    let weights = [0.2126, 0.7152, 0.0722];
    let mut compared = 0;
    for shininess in [8.0, 64.0] {
        compared += compare(&file, &[shininess], &pairs, &cases, |l, v| {
            let h = (l + v).normalize();
            let fresnel = (1.0 - l.dot(h).clamp(0.0, 1.0)).powi(5);
            let lobe = h.z.min(1.0).powf(shininess);
            f0.iter()
                .zip(weights)
                .map(|(f, w)| w * (f + (1.0 - f) * fresnel) * lobe)
                .sum()
        });
    }
    assert!(compared > 300, "{compared} values compared");
}
