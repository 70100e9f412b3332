//! Screenshots of the app made by the app itself (kittest's wgpu renderer), for the before and
//! after notes of an issue: with `SPECULAR_LAB_SHOTS` naming a folder, the test writes
//! `inspector.png` (a picked floor point) and `legends.png` (the plots and the Report window on
//! a fixed 800×600 report, tests/data/report-800x600.csv) there. Without the variable it only checks that both render.

use crate::common;
use eframe::egui;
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
    let rect = harness.state().viewport.as_ref().expect("viewport").rect();
    // A floor point in the lower half of the view, right of the middle, where the highlight is.
    let at = rect.center() + egui::vec2(0.12 * rect.width(), 0.3 * rect.height());
    harness.hover_at(at);
    harness.drag_at(at);
    harness.drop_at(at);
    harness.run();
    assert!(
        harness.state().inspector.point.is_some(),
        "the click picked a point"
    );
    let image = harness.render().expect("renders");
    save(&image, "inspector.png");
    harness.state_mut().report.show_report(fixed_report());
    harness.run();
    let image = harness.render().expect("renders");
    save(&image, "legends.png");
}
