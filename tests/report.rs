//! The error-against-run-time report on CI's software rasterizer, at a small size.

use crate::common::gpu;
use specular_lab::experiments::report::{
    ChartFiles, Report, error_time_chart, error_time_chart_svg, write_report_files,
};
use specular_lab::experiments::report::{ReportOptions, reference_image, report_scene, run_report};
use specular_lab::scene::Scene;

const W: u32 = 96;
const H: u32 = 54;

fn rmse_of(report: &Report, name: &str) -> f64 {
    report
        .variants
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{name} missing"))
        .full
        .rmse
}

#[test]
fn the_report_is_consistent_and_its_files_parse_back() {
    let options = ReportOptions {
        width: W,
        height: H,
        frames: 3,
        reference_samples: 8,
    };
    let mut stages = Vec::new();
    let report = run_report(gpu(), &Scene::default(), &options, |f, stage| {
        stages.push((f, stage.to_owned()));
    })
    .expect("report runs");
    eprintln!("{}", report.to_markdown());
    assert_eq!(report.variants.len(), 11);
    assert!(
        stages.windows(2).all(|w| w[0].0 <= w[1].0),
        "progress only grows"
    );
    // Supersampling never increases the error against the supersampled reference (beyond the
    // noise of rounding each resolved pixel to 8 bits: 0.05 LSB).
    let (one, two, four) = (
        rmse_of(&report, "per-pixel (shipped)"),
        rmse_of(&report, "supersampled 2×2"),
        rmse_of(&report, "supersampled 4×4"),
    );
    assert!(
        two <= one + 0.05 && four <= two + 0.05,
        "1×: {one}, 2×2: {two}, 4×4: {four}"
    );
    // MSAA shades once per pixel: the shading error stays (it only smooths edges).
    let msaa = rmse_of(&report, "MSAA 4×");
    assert!(msaa > 0.8 * one, "MSAA {msaa} against per-pixel {one}");
    // Denser Gouraud meshes approach per-pixel shading.
    assert!(rmse_of(&report, "Gouraud 256×256") < rmse_of(&report, "Gouraud 1×1"));
    for v in &report.variants {
        assert!(v.timing.median_ms > 0.0 && v.timing.frames == 3, "{v:?}");
        assert!(
            v.full.rmse.is_finite() && v.specular.rmse.is_finite(),
            "{v:?}"
        );
    }

    let dir = tempfile::tempdir().expect("tempdir");
    let (chart, palette) = error_time_chart(&report, 900, 600).expect("chart");
    assert_eq!(palette.len(), report.variants.len());
    let png =
        specular_lab::export::encode_png(&chart, &dir.path().join("report.png")).expect("png");
    let svg = error_time_chart_svg(&report, 900, 600).expect("svg");
    // The real variants' names are in the SVG's text.
    for v in &report.variants {
        assert!(
            svg.contains(&v.name.replace('&', "&amp;")),
            "{} not in the SVG",
            v.name
        );
    }
    let chart = ChartFiles { png, svg };
    let written = write_report_files(dir.path(), &report, Some(&chart), false).expect("written");
    assert_eq!(written.len(), 4);
    let csv = std::fs::read_to_string(dir.path().join("report.csv")).expect("csv");
    let parsed = Report::from_csv(&csv).expect("parses back");
    assert_eq!(parsed, report.variants);
    let md = std::fs::read_to_string(dir.path().join("report.md")).expect("md");
    assert!(md.contains("Pareto front"));
    // Atomic and never over existing files: a second write without overwrite changes nothing.
    assert!(write_report_files(dir.path(), &report, Some(&chart), false).is_err());
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .expect("dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 4, "{names:?}");
}

#[test]
fn the_8x8_reference_is_within_a_quarter_of_an_lsb_of_16x16() {
    let scene = report_scene(&Scene::default());
    let r8 = reference_image(&scene, W, H, 8).expect("reference");
    let r16 = reference_image(&scene, W, H, 16).expect("reference");
    let mut sum = 0.0;
    for (a, b) in r8.color.iter().zip(&r16.color) {
        for k in 0..3 {
            let d = 255.0 * (a[k] - b[k]);
            sum += d * d;
        }
    }
    let rmse = (sum / (3 * r8.color.len()) as f64).sqrt();
    eprintln!("reference 8×8 against 16×16: RMSE {rmse:.4} LSB");
    // Measured 0.194 LSB at this size. The report separates variants at 0.05 LSB (see the
    // supersampling check above), so half an LSB would let the reference drift far past every
    // difference the report draws; 0.25 keeps it at what it is now. It is still above 0.05:
    // the 8×8 reference alone cannot rank variants closer than that (see issue 15).
    assert!(rmse < 0.25, "RMSE {rmse} LSB");
}
