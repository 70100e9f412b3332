//! The app driven headless by `egui_kittest` with its wgpu renderer (lavapipe on CI).

mod common;

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use specular_lab::app::SpecularApp;
use specular_lab::gpu::{FloorRenderer, GpuContext};
use specular_lab::scene::Scene;
use specular_lab::shading::Model;

fn harness() -> Harness<'static, SpecularApp> {
    Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(|cc| SpecularApp::with_scene(cc, Scene::default()))
}

fn viewport_image(harness: &mut Harness<'_, SpecularApp>) -> image::RgbaImage {
    harness
        .state_mut()
        .viewport
        .as_mut()
        .expect("a viewport")
        .read_image()
        .expect("readback")
}

#[test]
fn default_state_snapshot() {
    let mut harness = harness();
    harness.run();
    // The status line shows live timings: mask it so the snapshot holds only what is stable.
    let status = harness.get_by_label_contains("adapter:").rect();
    let full_width = egui::Rect::from_min_max(
        egui::pos2(0.0, status.min.y - 2.0),
        egui::pos2(1280.0, status.max.y + 2.0),
    );
    harness.mask(full_width);
    // The viewport, both plots' titles and the controls are all there.
    harness.get_by_label("Save screenshot");
    harness.get_by_label_contains("Angle α");
    harness.get_by_label_contains("centre line");
    assert!(
        harness
            .state()
            .viewport
            .as_ref()
            .is_some_and(|v| v.render_count() >= 1)
    );
    harness.snapshot("app_default");
}

#[test]
fn dragging_the_light_x_slider_changes_the_viewport() {
    let mut harness = harness();
    harness.run();
    let before = viewport_image(&mut harness);
    let x_before = harness.state().scene.light.position.x;
    let slider = harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "light x")
        .rect();
    harness.drag_at(slider.center());
    harness.step();
    harness.drop_at(slider.center() + egui::vec2(40.0, 0.0));
    harness.run();
    let x_after = harness.state().scene.light.position.x;
    assert!(x_after > x_before, "light x {x_before} → {x_after}");
    let after = viewport_image(&mut harness);
    let changed = before
        .pixels()
        .zip(after.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert!(changed > 1000, "only {changed} pixels changed");
}

#[test]
fn b_toggles_the_model() {
    let mut harness = harness();
    harness.run();
    assert_eq!(harness.state().scene.model, Model::Phong);
    let before = viewport_image(&mut harness);
    harness.key_press(egui::Key::B);
    harness.run();
    assert_eq!(harness.state().scene.model, Model::BlinnPhong);
    assert_ne!(before, viewport_image(&mut harness));
    harness.key_press(egui::Key::B);
    harness.run();
    assert_eq!(harness.state().scene.model, Model::Phong);
}

#[test]
fn screenshot_button_writes_the_same_image_as_a_headless_render() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness();
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    harness.run();
    harness.get_by_label("Save screenshot").click();
    harness.run();
    let path = dir.path().join("specular-lab-0001.png");
    let saved = image::open(&path).expect("screenshot written").into_rgba8();
    assert!(
        harness
            .state()
            .message
            .as_deref()
            .is_some_and(|m| m.contains("specular-lab-0001.png"))
    );
    // A second click never overwrites: it takes the next name.
    harness.get_by_label("Save screenshot").click();
    harness.run();
    assert!(dir.path().join("specular-lab-0002.png").exists());

    let scene = harness.state().scene.clone();
    let gpu = GpuContext::headless(None).expect("adapter");
    let mut renderer = FloorRenderer::new(&gpu);
    let headless = renderer
        .render_image(&gpu, &scene, saved.width(), saved.height())
        .expect("render");
    // The same renderer and scene on the same kind of adapter: pixel-exact.
    assert_eq!(saved.dimensions(), headless.dimensions());
    let differing = saved
        .pixels()
        .zip(headless.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(differing, 0, "{differing} pixels differ");
}

#[test]
fn ctrl_s_saves_a_screenshot() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness();
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    harness.run();
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    harness.run();
    assert!(dir.path().join("specular-lab-0001.png").exists());
}
