//! What a new user tripped over in the first ten minutes (the trial of the "first ten minutes,
//! round two" issue), each held where the user met it, headless through `egui_kittest` at the
//! app's window size.

use crate::common;

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use specular_lab::app::SpecularApp;

const WINDOW: egui::Vec2 = egui::vec2(1400.0, 820.0);

fn wheel(harness: &mut Harness<'_, SpecularApp>, dy: f32) {
    harness.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, dy),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Unknown,
        modifiers: egui::Modifiers::NONE,
    });
    harness.run();
}

fn phong_rail(harness: &Harness<'_, SpecularApp>) -> egui::Rect {
    harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "Phong shininess")
        .rect()
}

/// Item 1: scrolling the side panel with the wheel over a rail moved the exponent (Blinn-Phong
/// 32 → 27.072 in the trial). A rail takes the wheel only once clicked.
#[test]
fn the_wheel_over_an_unclicked_rail_scrolls_the_panel_and_leaves_the_exponent() {
    let mut harness = common::app_harness(WINDOW);
    harness.run();
    // Open sections until the panel is taller than the window, so that it scrolls.
    for section in [
        "Scene file and export",
        "Material",
        "Match Blinn-Phong to Phong",
    ] {
        harness.get_by_label(section).click();
        harness.run();
    }
    let rail = phong_rail(&harness);
    let before = harness.state().scene.material.phong_shininess;
    harness.hover_at(rail.center());
    // Scroll the panel down (content moves up) in steps under egui's smoothing threshold.
    for _ in 0..6 {
        wheel(&mut harness, -7.0);
    }
    let after = harness.state().scene.material.phong_shininess;
    assert!(
        after.to_bits() == before.to_bits(),
        "the wheel moved the exponent {before} → {after}"
    );
    let scrolled = phong_rail(&harness);
    assert!(
        scrolled.top() < rail.top() - 20.0,
        "the panel did not scroll: the rail stayed at {rail:?} ({scrolled:?})"
    );
    // Clicked, the rail has focus: now the wheel over it steps the exponent, a tenth of a
    // decade per 50 points (one notch), and the panel stays put.
    harness.hover_at(scrolled.center());
    harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "Phong shininess")
        .click();
    harness.run();
    let clicked = f64::from(harness.state().scene.material.phong_shininess);
    let at = phong_rail(&harness);
    harness.hover_at(at.center());
    for _ in 0..5 {
        wheel(&mut harness, 5.0);
    }
    let stepped = f64::from(harness.state().scene.material.phong_shininess);
    let decades = (stepped / clicked).log10();
    // 25 points of wheel: half a notch, 0.05 decade (f32 storage: a relative 1e-6).
    assert!(
        (decades - 0.05).abs() < 1e-4,
        "25 points of wheel over the focused rail moved {clicked} to {stepped}: {decades} decades"
    );
    assert_eq!(
        phong_rail(&harness),
        at,
        "the panel scrolled with a focused rail"
    );
}
