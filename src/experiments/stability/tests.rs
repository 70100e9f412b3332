//! Tests of the case set, the analysis and the table, on the CPU twin's outputs.

use std::sync::OnceLock;
use std::time::Instant;

use glam::{DQuat, DVec3, Vec3};
use rayon::prelude::*;

use super::analysis::{lobe_factor, reference, reference_value, sample};
use super::cases::{SWEEP_LEN, SWEEPS_PER_ROW};
use super::*;
use crate::gpu::stability::{StabilityCase, StabilityOutput};
use crate::shading::{self, SpecForm};

const SEED: u64 = 0x5EED;

// One case set and its CPU outputs for all tests: building them twice would double the time.
fn fixture() -> &'static (CaseSet, Vec<StabilityOutput>) {
    static FIXTURE: OnceLock<(CaseSet, Vec<StabilityOutput>)> = OnceLock::new();
    FIXTURE.get_or_init(|| {
        let t = Instant::now();
        let set = stability_cases(SEED);
        eprintln!("stability_cases: {:?}", t.elapsed());
        let t = Instant::now();
        let outputs = cpu_twin_outputs(&set.cases);
        eprintln!("cpu_twin_outputs: {:?}", t.elapsed());
        (set, outputs)
    })
}

fn row<'a>(report: &'a StabilityReport, model: Model, form: SpecForm, label: &str) -> &'a Row {
    report
        .rows
        .iter()
        .find(|r| r.model == model && r.form == form && r.decade.label == label)
        .expect("row exists")
}

#[test]
fn layouts_match_the_wgsl_structs() {
    assert_eq!(std::mem::size_of::<StabilityCase>(), 64);
    assert_eq!(std::mem::align_of::<StabilityCase>(), 4);
    assert_eq!(std::mem::offset_of!(StabilityCase, to_light), 16);
    assert_eq!(std::mem::offset_of!(StabilityCase, shininess), 48);
    assert_eq!(std::mem::size_of::<StabilityOutput>(), 16);
}

#[test]
fn decades_cover_zero_to_1e7() {
    let all = decades();
    assert_eq!(all.len(), 16);
    assert_eq!(all[2].label, "(1e-7, 1e-6]");
    assert_eq!(all[15].label, "(1e6, 1e7]");
    for (n, want) in [
        (0.0, 0),
        (f32::MIN_POSITIVE, 1),
        (1e-7, 1),
        (1.01e-7, 2),
        (1.0, 8),
        (1.000_001, 9),
        (1e7, 15),
    ] {
        assert_eq!(decade_index(n), Some(want), "{n:e}");
        assert!(all[want].contains(n));
    }
    for bad in [-1e-9, 1.000_001e7, f32::NAN, f32::INFINITY] {
        assert_eq!(decade_index(bad), None, "{bad}");
    }
}

#[test]
fn case_set_is_large_deterministic_and_covers_every_bucket() {
    let (set, _) = fixture();
    assert!(set.cases.len() >= MIN_CASES, "{}", set.cases.len());
    assert_eq!(set.kinds.len(), set.cases.len());
    let again = stability_cases(SEED);
    assert!(again.cases == set.cases && again.sweeps == set.sweeps);
    assert_ne!(stability_cases(SEED + 1).cases[..100], set.cases[..100]);

    let mut seen = [[0usize; 16]; 2];
    for case in &set.cases {
        let d = decade_index(case.shininess).expect("valid shininess");
        seen[case.model as usize][d] += 1;
        assert!(case.model <= 1);
    }
    assert!(seen.iter().flatten().all(|&n| n >= 30_000), "{seen:?}");
    for model in Model::ALL {
        for (d, decade) in decades().iter().enumerate() {
            let sweeps: Vec<_> = set
                .sweeps
                .iter()
                .filter(|s| s.model == model && decade_index(s.shininess) == Some(d))
                .collect();
            assert_eq!(sweeps.len(), SWEEPS_PER_ROW, "{model:?} {}", decade.label);
            assert!(sweeps.iter().all(|s| s.range.len() == SWEEP_LEN));
        }
    }
    for kind in [
        CaseKind::Random,
        CaseKind::AngleEdge,
        CaseKind::Degenerate,
        CaseKind::Sweep,
    ] {
        assert!(set.kinds.contains(&kind), "{kind:?}");
    }
    let normalized = set.cases.iter().filter(|c| c.is_normalized()).count();
    let share = normalized as f64 / set.cases.len() as f64;
    assert!((0.03..0.07).contains(&share), "{share}");
}

fn twin_report() -> &'static StabilityReport {
    static REPORT: OnceLock<StabilityReport> = OnceLock::new();
    REPORT.get_or_init(|| {
        let (set, outputs) = fixture();
        let t = Instant::now();
        let report = analyze("CPU twin", set, outputs);
        eprintln!("analyze: {:?}", t.elapsed());
        println!("{}", report.to_table());
        report
    })
}

// The acceptance test: the twin of the WGSL passes, ill-conditioned cases held to the
// reference's range rather than to its value.
#[test]
fn cpu_twin_passes() {
    let report = twin_report();
    assert!(report.passed(), "{}", report.to_table());
    for r in report.rows.iter().filter(|r| r.form == SpecForm::Stable) {
        assert!(r.max_abs <= TOLERANCE && r.backward_errors == 0, "{r:?}");
    }
}

// The exemption must stay narrow: were many cases ill-conditioned, the gate would say
// little. Today 0.34 % are, at most 4.6 % of a row (Blinn-Phong at n > 1e6).
#[test]
fn ill_conditioned_cases_are_few() {
    let report = twin_report();
    let ill = report.ill_conditioned();
    assert!(ill > 0 && ill * 100 < report.total_cases, "{ill}");
    for r in report.rows.iter().filter(|r| r.form == SpecForm::Stable) {
        assert!(r.ill_conditioned * 10 < r.cases, "{r:?}");
    }
}

// The range's sampling starts from the very value `light_terms` gives.
#[test]
fn unperturbed_sample_is_the_reference() {
    let (set, _) = fixture();
    let mismatch = set.cases.par_iter().position_any(|case| {
        let factor = lobe_factor(case);
        let (normal, to_light, to_view) = case.vectors();
        let mut base = [0.0; 9];
        for (k, v) in [normal, to_light, to_view].into_iter().enumerate() {
            base[3 * k..3 * k + 3].copy_from_slice(&shading::unit_or_zero(v.as_dvec3()).to_array());
        }
        let want = reference_value(case, factor);
        let got = sample(case, factor, &base).terms;
        got[0].to_bits() != want[0].to_bits() || got[1].to_bits() != want[1].to_bits()
    });
    assert_eq!(mismatch, None);
}

// L and V in the plane of N at `deg` from it on opposite sides, in the axis frame and
// rotated: H = N, but |L̂ + V̂| = 2 cos(deg).
fn opposite_cases(deg: f64, model: Model, shininess: f32) -> Vec<StabilityCase> {
    let a = deg.to_radians();
    let (l, v) = (
        DVec3::new(a.sin(), a.cos(), 0.0),
        DVec3::new(-a.sin(), a.cos(), 0.0),
    );
    let q = DQuat::from_euler(glam::EulerRot::XYZ, 0.3, -1.1, 2.0);
    [DQuat::IDENTITY, q]
        .map(|q| {
            StabilityCase::new(
                (q * DVec3::Y).as_vec3(),
                (q * l).as_vec3(),
                (q * v).as_vec3(),
                model,
                shininess,
                false,
            )
        })
        .to_vec()
}

#[test]
fn grazing_opposite_blinn_phong_is_ill_conditioned() {
    let ill = opposite_cases(89.999, Model::BlinnPhong, 1e5);
    let fine = opposite_cases(45.0, Model::BlinnPhong, 1e5);
    for case in &ill {
        let r = reference(case);
        assert!(r.ill_conditioned(), "{case:?}: {r:?}");
        // The reference at the inputs is near the peak, yet a 2-ulp change turns H far
        // enough to lose much of the lobe.
        assert!(r.hi[1] > 0.99 && r.lo[1] < 0.9, "{r:?}");
    }
    for case in &fine {
        let r = reference(case);
        assert!(!r.ill_conditioned() && r.spread() < 1e-6, "{case:?}: {r:?}");
    }

    let mut set = CaseSet::default();
    set.cases.extend(ill.iter().chain(&fine));
    set.kinds = vec![CaseKind::Degenerate; set.cases.len()];
    let outputs = cpu_twin_outputs(&set.cases);
    let report = analyze("test", &set, &outputs);
    let r = row(&report, Model::BlinnPhong, SpecForm::Stable, "(1e4, 1e5]");
    assert_eq!(
        (r.cases, r.ill_conditioned, r.well_conditioned),
        (4, 2, 2),
        "{r:?}"
    );
    // The twin is held to the range on the ill-conditioned pair and to the tolerance on
    // the others.
    assert_eq!(r.backward_errors, 0, "{r:?}");
    assert!(r.max_abs <= TOLERANCE, "{r:?}");
}

#[test]
fn a_wrong_output_on_a_well_conditioned_case_fails() {
    let (set, outputs) = fixture();
    let (mut set, mut outputs) = (set.clone(), outputs.clone());
    let i = set
        .kinds
        .iter()
        .position(|&k| k == CaseKind::Random)
        .expect("random case");
    // Phong, n = 8, light at 30° incidence, viewer 20° from the mirror direction:
    // cos^8 20° ≈ 0.61.
    let (a, alpha) = (30f64.to_radians(), 20f64.to_radians());
    let l = DVec3::new(a.sin(), a.cos(), 0.0);
    let r = DVec3::new(-a.sin(), a.cos(), 0.0);
    let v = r * alpha.cos() + DVec3::Z * alpha.sin();
    let case = StabilityCase::new(Vec3::Y, l.as_vec3(), v.as_vec3(), Model::Phong, 8.0, false);
    assert!(!reference(&case).ill_conditioned());
    set.cases[i] = case;
    let mut out = cpu_twin_outputs(&[case])[0];
    out.stable[1] += 0.01;
    outputs[i] = out;

    let report = analyze("CPU twin", &set, &outputs);
    assert!(!report.passed());
    let r = row(&report, Model::Phong, SpecForm::Stable, "(1e0, 1e1]");
    assert!(r.max_abs > 0.009 && r.backward_errors == 1, "{r:?}");
    assert!(report.to_table().contains("FAIL"));
    let worst = worst_cases(&set, &outputs, 1);
    assert!(worst[0].starts_with(&format!("case {i} ")), "{worst:?}");
}

#[test]
fn worst_cases_are_well_conditioned_and_ranked() {
    let (set, outputs) = fixture();
    let lines = worst_cases(set, outputs, 5);
    assert_eq!(lines.len(), 5);
    let errs: Vec<f64> = lines
        .iter()
        .map(|l| {
            assert!(
                l.starts_with("case ") && l.contains("reference range"),
                "{l}"
            );
            l.rsplit("abs err ")
                .next()
                .expect("error")
                .parse()
                .expect("a number")
        })
        .collect();
    assert!(errs.windows(2).all(|w| w[0] >= w[1]), "{errs:?}");
    assert!(errs[0] <= TOLERANCE && errs[0] > 0.0, "{lines:?}");
    assert!(worst_cases(set, outputs, 0).is_empty());
}

#[test]
fn cpu_twin_keeps_the_contract_without_nan_and_monotonic() {
    let report = twin_report();
    assert!(report.total_cases >= MIN_CASES);
    assert!(
        report.contract_violations.is_empty(),
        "{:?}",
        report.contract_violations
    );
    for r in report.rows.iter().filter(|r| r.form == SpecForm::Stable) {
        assert!(
            r.cases > 0 && r.well_conditioned > 0 && r.nan_inf == 0 && r.monotonic,
            "{r:?}"
        );
    }
}

#[test]
fn naive_form_shows_the_gain() {
    let report = twin_report();
    for model in Model::ALL {
        for label in ["(1e5, 1e6]", "(1e6, 1e7]"] {
            let naive = row(report, model, SpecForm::NaivePow, label);
            assert!(
                naive.max_abs > 0.01 && naive.backward_errors > 0,
                "{naive:?}"
            );
        }
    }
}

#[test]
fn an_injected_nan_is_counted() {
    let (set, outputs) = fixture();
    let mut outputs = outputs.clone();
    let i = set
        .kinds
        .iter()
        .position(|&k| k == CaseKind::Random)
        .expect("random case");
    outputs[i].stable[1] = f32::NAN;
    let report = analyze("CPU twin", set, &outputs);
    let case = &set.cases[i];
    let label = &decades()[decade_index(case.shininess).expect("valid")].label;
    let r = row(&report, case.shading_model(), SpecForm::Stable, label);
    assert_eq!(r.nan_inf, 1);
    assert!(!report.passed());
    assert!(report.to_table().contains("FAIL"));
}

#[test]
fn a_wrong_contract_output_is_a_violation() {
    let (set, outputs) = fixture();
    let mut outputs = outputs.clone();
    let i = set
        .cases
        .iter()
        .position(|c| c.to_light[..3] == [0.0; 3])
        .expect("an L = 0 case");
    outputs[i].stable[1] = 0.5;
    let report = analyze("CPU twin", set, &outputs);
    assert!(!report.passed());
    assert!(
        report
            .contract_violations
            .iter()
            .any(|m| m.starts_with(&format!("case {i} ")) && m.contains("L = 0")),
        "{:?}",
        report.contract_violations
    );
}

#[test]
fn short_output_and_bad_shininess_are_reported() {
    let mut set = CaseSet::default();
    for n in [8.0, -1.0] {
        set.cases.push(StabilityCase::new(
            Vec3::Y,
            Vec3::Y,
            Vec3::Y,
            Model::Phong,
            n,
            false,
        ));
        set.kinds.push(CaseKind::Random);
    }
    let outputs = cpu_twin_outputs(&set.cases);
    let report = analyze("test", &set, &outputs[..1]);
    assert_eq!(report.total_cases, 1);
    assert!(report.contract_violations[0].contains("2 cases but 1 outputs"));
    let report = analyze("test", &set, &outputs);
    assert!(
        report
            .contract_violations
            .iter()
            .any(|m| m.contains("outside"))
    );
    assert!(!report.passed());
}

#[test]
fn non_monotonic_sweep_is_flagged() {
    let (set, outputs) = fixture();
    let mut outputs = outputs.clone();
    let sweep = &set.sweeps[set.sweeps.len() / 2];
    let i = sweep.range.start + 10;
    outputs[i].stable[1] = outputs[i - 1].stable[1] + 1e-6;
    let report = analyze("CPU twin", set, &outputs);
    let label = &decades()[decade_index(sweep.shininess).expect("valid")].label;
    assert!(!row(&report, sweep.model, SpecForm::Stable, label).monotonic);
}

#[test]
fn csv_has_a_line_per_row() {
    let (set, outputs) = fixture();
    let report = analyze("a \"quoted\", adapter", set, outputs);
    let csv = report.to_csv();
    assert_eq!(csv.lines().count(), report.rows.len() + 1);
    assert!(csv.contains("\"a \"\"quoted\"\", adapter\",Phong,stable,0,"));
    assert!(csv.contains(",\"(1e6, 1e7]\","));
}

#[test]
fn an_all_cases_error_beyond_the_tolerance_in_a_passing_stable_row_is_marked_and_explained() {
    use super::table::{STEP_MARK, STEP_NOTE, row_cells, step_marked};
    let report = twin_report();
    let mut stepped = row(report, Model::Phong, SpecForm::Stable, "0").clone();
    assert!(stepped.failures().is_empty(), "{stepped:?}");
    // As the GPU shows it: the cut-off's step from 1 to 0 in an ill-conditioned case.
    stepped.max_abs_all = 1.0;
    assert!(step_marked(&stepped));
    assert_eq!(row_cells(&stepped)[6], format!("1.000e0 {STEP_MARK}"));
    let mut quiet = stepped.clone();
    quiet.max_abs_all = TOLERANCE / 2.0;
    assert!(!step_marked(&quiet));
    assert!(!row_cells(&quiet)[6].contains(STEP_MARK));
    // A naive row is not excused: its gated figure fails on its own.
    let mut naive = stepped.clone();
    naive.form = SpecForm::NaivePow;
    assert!(!step_marked(&naive));
    // The table says why wherever a row is marked, and only then.
    let mut marked = report.clone();
    marked.rows = vec![stepped];
    assert!(marked.to_table().contains(STEP_NOTE));
    let mut unmarked = report.clone();
    unmarked.rows = vec![quiet];
    assert!(!unmarked.to_table().contains(STEP_NOTE));
}
