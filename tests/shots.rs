//! Screenshots of the app made by the app itself (kittest's wgpu renderer), for the before and
//! after notes of a change: with `SPECULAR_LAB_SHOTS` naming a folder, the tests write
//! `inspector.png` (a picked floor point), `plot-and-report-legends.png` (the plots and the
//! Report window on a fixed 800×600 report, tests/data/report-800x600.csv),
//! `falloff-plot-at-phong-0.5.png` (the plots at Phong 0.5), `shininess-rail.png` (the controls)
//! and `light-below-the-floor.png` (the light below the floor) there; docs/shots/ keeps them as
//! `NAME-before.png` and `NAME-after.png`. Without the variable they only check that all render.

use crate::common;
use eframe::egui;
use egui_kittest::kittest::Queryable as _;
use specular_lab::experiments::report::Report;

/// The Report window's report: a finished 800×600 report of this machine, read back from its
/// CSV (tests/data/report-800x600.csv, a copy kept apart from docs/report/ so that remaking the
/// docs cannot move what the tests expect).
pub fn fixed_report() -> Report {
    let csv = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/report-800x600.csv"
    ))
    .expect("tests/data/report-800x600.csv");
    Report {
        title: "tests/data/report-800x600.csv".to_owned(),
        adapter: "llvmpipe (tests/data)".to_owned(),
        width: 800,
        height: 600,
        variants: Report::from_csv(&csv).expect("parses"),
        ..Report::default()
    }
}

/// The app at 1280×800 showing [`fixed_report`] in its Report window.
pub fn harness_on_the_fixed_report()
-> egui_kittest::Harness<'static, specular_lab::app::SpecularApp> {
    let mut harness = common::app_harness(egui::vec2(1280.0, 800.0));
    harness.run();
    harness.state_mut().report.show_report(fixed_report());
    harness.run();
    harness
}

fn save(image: &image::RgbaImage, name: &str) {
    if let Some(folder) = std::env::var_os("SPECULAR_LAB_SHOTS") {
        let path = std::path::Path::new(&folder).join(name);
        image.save(&path).expect("screenshot written");
        eprintln!("wrote {}", path.display());
    }
}

#[test]
fn screenshots_of_the_inspector_and_the_legends() {
    let mut harness = common::app_harness(egui::vec2(1280.0, 800.0));
    harness.run();
    let rect = harness.state().viewport().expect("viewport").rect();
    // A floor point in the lower half of the view, right of the middle, where the highlight is.
    let at = rect.center() + egui::vec2(0.12 * rect.width(), 0.3 * rect.height());
    harness.hover_at(at);
    harness.drag_at(at);
    harness.drop_at(at);
    harness.run();
    let p = harness
        .state()
        .inspector
        .point
        .expect("the click picked a point");
    // What the shot is for: the inspector names the picked point and its angles, and the
    // viewport marks it with one white disc.
    harness.get_by_label(&format!("point ({:.3}, {:.3}, {:.3})", p.x, p.y, p.z));
    harness.get_by_label_contains("α (V to R) =");
    let discs = common::viewport_marker_centres(harness.output()).len();
    assert_eq!(discs, 1, "the picked point's marker");
    let image = harness.render().expect("renders");
    save(&image, "inspector.png");
    let report = fixed_report();
    assert!(!report.variants.is_empty(), "the fixed report has variants");
    harness.state_mut().report.show_report(report.clone());
    harness.run();
    // The legends' shot: every variant of the report is named in the window.
    for v in &report.variants {
        assert!(
            harness.get_all_by_label(&v.name).next().is_some(),
            "{} is not shown",
            v.name
        );
    }
    let image = harness.render().expect("renders");
    save(&image, "plot-and-report-legends.png");
}

/// Steps frames for about a second: the viewport copies each frame back without waiting, and
/// kittest's `run` does not wait for the repaint the copy asks for, so a shot taken at once can
/// show the frame before the last change.
fn settle(harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>) {
    for _ in 0..50 {
        harness.step();
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    harness.run();
}

/// Saves the part of `image` between x = `from` and `to` (in points at 1 pixel per point).
fn save_columns(image: &image::RgbaImage, from: u32, to: u32, name: &str) {
    let part = image::imageops::crop_imm(image, from, 0, to - from, image.height()).to_image();
    save(&part, name);
}

#[test]
fn screenshots_of_the_cut_off_the_shininess_rail_and_a_light_below_the_floor() {
    // Only the scene is set, through fields every version of the app has, so that the same test
    // makes the "before" shots on the old code and the "after" shots on this one.
    let mut harness = common::app_harness(egui::vec2(1280.0, 800.0));
    harness.run();
    // Item 1: Phong at exponent 0.5, where the lobe is cut off at 90°: the angular plot.
    harness.state_mut().scene.material.phong_shininess = 0.5;
    settle(&mut harness);
    let image = harness.render().expect("renders");
    let (near, beyond) = phong_heights(&harness, &image);
    let frame = common::plot_frame(&harness.ctx, specular_lab::app::ANGULAR_PLOT);
    // What the shot is for: the step at 90°. Just before it cos^0.5 α is still 0.3 to 0.6 of the
    // plot's 0–1 range (more than a fifth of the frame's height above the zero line); beyond it
    // the curve is the zero line alone (at most 6 points: the line is 3.5 points wide).
    assert!(
        near > 0.2 * frame.height(),
        "the curve reaches {near} points above the zero line before 90° in a {frame:?} frame"
    );
    assert!(
        beyond <= 6.0,
        "the curve is {beyond} points tall beyond 90°"
    );
    harness.get_by_label("Phong cut-off (90°)");
    save_columns(&image, 900, 1280, "falloff-plot-at-phong-0.5.png");
    // Item 3: the shininess control, in the controls panel.
    harness.state_mut().scene.material.phong_shininess = 16.0;
    settle(&mut harness);
    let image = harness.render().expect("renders");
    save_columns(&image, 0, 300, "shininess-rail.png");
    // Item 7: the light below the floor (the floor lies at y = -0.5).
    harness.state_mut().scene.light.position.y = -1.5;
    settle(&mut harness);
    // What the shot is for: the profile plot, the polar plot and the viewport each say why
    // nothing is lit.
    let explanations = harness
        .get_all_by_label_contains("The light is at or below the floor")
        .count();
    assert_eq!(explanations, 3, "{explanations} explanations");
    let image = harness.render().expect("renders");
    save(&image, "light-below-the-floor.png");
}

/// The Phong curve's height in the angular plot, in points above its zero line: the tallest
/// over α from 70° to 85° (before the cut-off) and over 100° to 170° (beyond it), read from the
/// Phong orange pixels of `image` in the plot's frame. α maps to x across the frame from 0° to
/// 180° (the plot includes both ends; its small margins move these columns by a few degrees).
fn phong_heights(
    harness: &egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
    image: &image::RgbaImage,
) -> (f32, f32) {
    let frame = common::plot_frame(&harness.ctx, specular_lab::app::ANGULAR_PLOT);
    let ppp = harness.ctx.pixels_per_point();
    let [r, g, b] =
        specular_lab::scene::model_colors::model_rgb(specular_lab::shading::Model::Phong);
    let orange = |x: u32, y: u32| {
        let p = image.get_pixel(x, y);
        p[0].abs_diff(r) <= 40 && p[1].abs_diff(g) <= 40 && p[2].abs_diff(b) <= 40
    };
    let px = |v: f32| (v * ppp).round() as u32;
    let column = |alpha: f32| px(frame.left() + alpha / 180.0 * frame.width());
    // The frame alone: the legend lies above it.
    let rows = || px(frame.top())..px(frame.bottom());
    let orange_rows = |from: f32, to: f32| -> Vec<u32> {
        (column(from)..column(to))
            .flat_map(|x| rows().filter(move |&y| orange(x, y)))
            .collect()
    };
    let before = orange_rows(70.0, 85.0);
    let after = orange_rows(100.0, 170.0);
    let zero = after.iter().copied().max().unwrap_or(0);
    let top = |rows: &[u32]| rows.iter().copied().min().unwrap_or(zero);
    let height = |rows: &[u32]| (zero - top(rows)) as f32 / ppp;
    (height(&before), height(&after))
}
