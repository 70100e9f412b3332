//! The side panel's controls driven as a user drives them, headless through `egui_kittest`.

use crate::common;

use eframe::egui;
use egui_kittest::kittest::Queryable as _;

const SIZE: egui::Vec2 = egui::vec2(1280.0, 800.0);

#[test]
fn the_shininess_slider_spans_the_panel_and_its_arrow_keys_step_a_tenth_of_a_decade() {
    let mut harness = common::app_harness(SIZE);
    harness.run();
    let slider = harness.get_by_role_and_label(egui::accesskit::Role::Slider, "Phong shininess");
    let rail = slider.rect();
    // The panel's content runs from its heading's left edge to the viewport beside it.
    let left = harness.get_by_label("specular-lab").rect().min.x;
    let right = harness.state().viewport().expect("a viewport").rect().min.x;
    assert!(
        rail.width() > 0.85 * (right - left),
        "the rail is {} points wide in a panel of {}",
        rail.width(),
        right - left
    );
    slider.focus();
    harness.run();
    let before = f64::from(harness.state().scene.material.phong_shininess);
    harness.key_press(egui::Key::ArrowRight);
    harness.run();
    let after = f64::from(harness.state().scene.material.phong_shininess);
    let decades = (after / before).log10();
    assert!(
        (decades - 0.1).abs() < 1e-4,
        "one arrow press moved {before} to {after}: {decades} decades"
    );
    harness.key_press(egui::Key::ArrowLeft);
    harness.run();
    let back = f64::from(harness.state().scene.material.phong_shininess);
    assert!((back - before).abs() < 1e-4 * before, "{before} → {back}");
}

#[test]
fn a_typed_light_position_beyond_the_slider_is_clamped_and_says_so() {
    let mut harness = common::app_harness(SIZE);
    harness.run();
    let field = harness.get_by_role_and_label(egui::accesskit::Role::SpinButton, "light y");
    field.focus();
    harness.run();
    for _ in 0..8 {
        harness.key_press(egui::Key::Backspace);
    }
    harness
        .get_by_role_and_label(egui::accesskit::Role::SpinButton, "light y")
        .type_text("-100");
    harness.key_press(egui::Key::Enter);
    harness.run();
    let y = harness.state().scene.light.position.y;
    assert!((y - -2.0).abs() < 1e-6, "light y is {y}");
    harness.get_by_label_contains("light y: -100 is outside -2…20; clamped to -2");
}
