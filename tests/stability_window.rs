//! The Stability window as a user reads it: the verdict, the table with a fixed header, and
//! the chart of error against shininess, for a report that is the same on every machine (the
//! CPU twin's, not an adapter's).

use eframe::egui;
use egui_kittest::kittest::Queryable as _;
use specular_lab::experiments::stability::{
    STABILITY_SEED, analyze, cpu_twin_outputs, stability_cases,
};

use crate::common;

#[test]
fn the_stability_window_shows_a_table_and_the_error_chart() {
    let set = stability_cases(STABILITY_SEED);
    let outputs = cpu_twin_outputs(&set.cases);
    let report = analyze("CPU twin", &set, &outputs);
    assert!(report.passed(), "the CPU twin keeps the contract");

    let mut harness = common::app_harness(egui::vec2(1400.0, 900.0));
    harness.state_mut().stability.open = true;
    harness.state_mut().stability.set_report(report.clone());
    harness.run();
    harness.get_by_label_contains("PASS:");
    // Every column title once, as the table's header.
    for title in [
        "model",
        "form",
        "shininess",
        "max abs err",
        "backward",
        "monotonic",
    ] {
        harness.get_by_label(title);
    }
    // Rows are cells, not one block of monospace text: a cell of the first row stands alone.
    let first = specular_lab::experiments::stability::table::row_cells(&report.rows[0]);
    assert!(
        harness.query_all_by_label(&first[2]).count() >= 1,
        "{first:?}"
    );
    // The chart's legend names the tolerance and each model in each form.
    harness.get_by_label_contains("tolerance 1/1024");
    for name in [
        "Phong, stable",
        "Blinn-Phong, stable",
        "Phong, naive",
        "Blinn-Phong, naive",
    ] {
        assert!(
            harness.query_all_by_label(name).count() >= 1,
            "{name} missing from the chart's legend"
        );
    }
    // The column notes, at the body's size, and where a stable row shows the step's 1.000e0
    // over all cases, the line that explains it.
    let notes = specular_lab::experiments::stability::table::COLUMN_NOTES;
    let body_height = harness.get_by_label("monotonic").rect().height();
    for note in notes {
        let height = harness.get_by_label(note).rect().height();
        assert!(
            height >= body_height - 1.0,
            "{note}: {height} against {body_height}"
        );
    }
    let mut stepped = report.clone();
    let phong_zero = stepped
        .rows
        .iter_mut()
        .find(|r| {
            r.model == specular_lab::shading::Model::Phong
                && r.form == specular_lab::shading::SpecForm::Stable
        })
        .expect("a stable Phong row");
    phong_zero.max_abs_all = 1.0;
    harness.state_mut().stability.set_report(stepped);
    harness.run();
    harness.get_by_label(specular_lab::experiments::stability::table::STEP_NOTE);
    let marked = harness.query_all_by_label_contains("†").count();
    assert!(marked >= 1, "{marked} marked cells");
    // Without such a row, no such line.
    let mut smooth = report.clone();
    for row in &mut smooth.rows {
        row.max_abs_all = row.max_abs_all.min(row.max_abs);
    }
    harness.state_mut().stability.set_report(smooth);
    harness.run();
    assert!(
        harness
            .query_by_label(specular_lab::experiments::stability::table::STEP_NOTE)
            .is_none()
    );
    harness.state_mut().stability.set_report(report.clone());
    harness.run();
    // The status line shows live timings: the snapshot holds only what is stable.
    let status = harness.get_by_label_contains("adapter:").rect();
    harness.mask(egui::Rect::from_min_max(
        egui::pos2(0.0, status.min.y - 2.0),
        egui::pos2(1400.0, status.max.y + 2.0),
    ));
    harness.snapshot("stability_window");
}
