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
    // The status line shows live timings: the snapshot holds only what is stable.
    let status = harness.get_by_label_contains("adapter:").rect();
    harness.mask(egui::Rect::from_min_max(
        egui::pos2(0.0, status.min.y - 2.0),
        egui::pos2(1400.0, status.max.y + 2.0),
    ));
    harness.snapshot("stability_window");
}
