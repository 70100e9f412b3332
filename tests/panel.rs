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

/// The controls panel's right edge, where the viewport's room begins, in the last frame.
fn controls_edge(harness: &egui_kittest::Harness<'_, specular_lab::app::SpecularApp>) -> f32 {
    harness.state().layout.controls_width
}

#[test]
fn the_controls_panel_is_resized_by_its_edge_within_a_range_and_the_camera_stays() {
    let mut harness = common::app_harness(SIZE);
    harness.run();
    let camera = harness.state().scene.camera.clone();
    let edge = controls_edge(&harness);
    let viewport = harness.state().viewport().expect("a viewport").rect();
    let y = viewport.center().y;
    common::drag(
        &mut harness,
        egui::pos2(edge, y),
        egui::pos2(edge + 100.0, y),
    );
    let wider = controls_edge(&harness);
    assert!(
        (wider - (edge + 100.0)).abs() <= 2.0,
        "a 100-point drag of the edge took the panel from {edge} to {wider} points"
    );
    let moved = harness.state().viewport().expect("a viewport").rect();
    assert!(
        (moved.min.x - (viewport.min.x + 100.0)).abs() <= 2.0,
        "the viewport's left edge went from {} to {}",
        viewport.min.x,
        moved.min.x
    );
    assert_eq!(
        harness.state().scene.camera,
        camera,
        "dragging the panel's edge orbited the camera"
    );
    // Far to the left, the panel stops at its minimum; far right, at a third of the window.
    common::drag(&mut harness, egui::pos2(wider, y), egui::pos2(20.0, y));
    let narrowest = controls_edge(&harness);
    assert!(
        (narrowest - 240.0).abs() <= 1.0,
        "dragged far left the panel is {narrowest} points"
    );
    common::drag(
        &mut harness,
        egui::pos2(narrowest, y),
        egui::pos2(SIZE.x - 20.0, y),
    );
    let widest = controls_edge(&harness);
    assert!(
        (widest - SIZE.x / 3.0).abs() <= 1.0,
        "dragged far right the panel is {widest} points in a {}-point window",
        SIZE.x
    );
    assert_eq!(harness.state().scene.camera, camera);
}

#[test]
fn the_controls_panels_width_is_remembered_across_runs() {
    let mut harness = common::app_harness(SIZE);
    harness.run();
    let edge = controls_edge(&harness);
    let y = SIZE.y / 2.0;
    common::drag(
        &mut harness,
        egui::pos2(edge, y),
        egui::pos2(edge + 60.0, y),
    );
    let dragged = controls_edge(&harness);
    assert!((dragged - edge - 60.0).abs() <= 2.0, "{edge} → {dragged}");
    let mut storage = common::MemoryStorage::default();
    eframe::App::save(harness.state_mut(), &mut storage);

    let storage: &dyn eframe::Storage = &storage;
    let mut restarted = egui_kittest::Harness::builder()
        .with_size(SIZE)
        .wgpu_setup(common::app_wgpu_setup())
        .build_eframe(|cc| specular_lab::app::SpecularApp::with_storage(cc, Some(storage), None));
    restarted.run();
    let restored = controls_edge(&restarted);
    assert!(
        (restored - dragged).abs() <= 0.5,
        "dragged to {dragged} points, restarted at {restored}"
    );
    // The viewport starts where the restored panel ends.
    let viewport = restarted.state().viewport().expect("a viewport").rect();
    assert!(viewport.min.x > restored && viewport.min.x < restored + 20.0);
}
