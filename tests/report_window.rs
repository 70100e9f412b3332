//! The app's Report window on a finished report (the fixed one in tests/data/report-800x600.csv): one choice for the
//! shipped rendering, a table whose header stays while its rows scroll.

use eframe::egui;
use egui_kittest::kittest::Queryable as _;

#[test]
fn the_shipped_variant_is_one_choice_in_the_picker() {
    let mut harness = crate::shots::harness_on_the_fixed_report();
    assert!(
        harness.query_by_label("shipped").is_none(),
        "a \"shipped\" choice beside \"per-pixel (shipped)\""
    );
    harness
        .get_all_by_label("Gouraud 4×4")
        .next()
        .expect("offered")
        .click();
    harness.run();
    assert!(harness.state().report.shown_variant.is_some());
    // The picker's button comes first (the legend and the table name it too).
    harness
        .get_all_by_label("per-pixel (shipped)")
        .next()
        .expect("offered")
        .click();
    harness.run();
    assert_eq!(
        harness.state().report.shown_variant,
        None,
        "the shipped one is the viewport's own"
    );
}

#[test]
fn the_report_tables_header_stays_while_its_rows_scroll() {
    let mut harness = crate::shots::harness_on_the_fixed_report();
    let header = harness.get_by_label("spec RMSE").rect();
    // Gouraud 1×1's median, a cell of the table's second row.
    let row = harness.get_by_label("6.283").rect();
    harness.hover_at(row.center());
    harness.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, -60.0),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Unknown,
        modifiers: egui::Modifiers::NONE,
    });
    harness.run();
    let scrolled = harness.get_by_label("6.283").rect();
    assert!(
        scrolled.top() < row.top() - 10.0,
        "the rows scrolled: {row:?} → {scrolled:?}"
    );
    assert_eq!(
        harness.get_by_label("spec RMSE").rect(),
        header,
        "the header stayed"
    );
}

/// The Report window's headline (the first-ten-minutes trial's item 7): the Pareto front by
/// name and the shipped variant's place, above the table, so nobody has to scroll for them.
#[test]
fn the_report_window_opens_with_its_verdict() {
    let harness = crate::shots::harness_on_the_fixed_report();
    let verdict = harness.get_by_label_contains("Verdict: the Pareto front is ");
    let header = harness.get_by_label("spec RMSE").rect();
    assert!(
        verdict.rect().bottom() < header.top(),
        "the verdict is below the table"
    );
    // The same line names the shipped variant's place and why naive pow is not shipped.
    let place = harness.get_by_label_contains("The shipped per-pixel (shipped) ");
    let naive = harness.get_by_label_contains("Naive pow is not shipped");
    assert_eq!(place.rect(), verdict.rect());
    assert_eq!(naive.rect(), verdict.rect());
}
