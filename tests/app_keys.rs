//! Keys, undo and the panel as a user meets them: shortcuts read through egui's
//! `consume_shortcut`, camera keys that leave chords alone, view modes that are no undo steps,
//! a side panel of fixed width, Reset scene's word in the status line, labelled exports.

// Undo restores exact values: compared exactly on purpose.
#![allow(clippy::float_cmp)]

use crate::common;
use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use specular_lab::app::SpecularApp;
use specular_lab::scene::ViewMode;

fn harness() -> Harness<'static, SpecularApp> {
    let mut harness = common::app_harness(egui::vec2(1280.0, 800.0));
    harness.run();
    harness
}

fn key(key: egui::Key, pressed: bool, modifiers: egui::Modifiers) -> egui::Event {
    egui::Event::Key {
        key,
        pressed,
        modifiers,
        repeat: false,
        physical_key: None,
    }
}

#[test]
fn ctrl_s_does_not_move_the_camera() {
    let dir = tempfile::tempdir().expect("tempdir");
    let document = dir.path().join("scene.toml");
    let mut harness = harness();
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    common::open_document(&mut harness, &document);
    harness.state_mut().scene.light.position.x = 0.5;
    let camera = harness.state().scene.camera.clone();
    // Ctrl held down, then S held with it for several frames, as a hand does.
    harness.event(egui::Event::ModifiersChanged(egui::Modifiers::COMMAND));
    harness.event(key(egui::Key::S, true, egui::Modifiers::COMMAND));
    for _ in 0..10 {
        harness.step();
    }
    harness.event(key(egui::Key::S, false, egui::Modifiers::COMMAND));
    harness.event(egui::Event::ModifiersChanged(egui::Modifiers::NONE));
    harness.run();
    assert_eq!(
        specular_lab::scene_io::scene_file::load_scene(&document).expect("reads"),
        harness.state().scene,
        "Ctrl+S saved the open scene file"
    );
    assert_eq!(
        harness.state().scene.camera,
        camera,
        "Ctrl+S moved the camera"
    );
    // S alone still flies.
    harness.event(key(egui::Key::S, true, egui::Modifiers::NONE));
    for _ in 0..5 {
        harness.step();
    }
    harness.event(key(egui::Key::S, false, egui::Modifiers::NONE));
    harness.run();
    assert_ne!(harness.state().scene.camera, camera, "S flies back");
}

/// Ctrl+`k` as one frame's events: Ctrl down, `k` down and up, Ctrl up (kittest's own
/// `key_press_modifiers` spreads them over frames). The key events carry Ctrl; the frame's
/// modifier state at its end does not.
fn quick_chord(harness: &mut Harness<'_, SpecularApp>, k: egui::Key) {
    let events = &mut harness.input_mut().events;
    events.push(egui::Event::ModifiersChanged(egui::Modifiers::COMMAND));
    events.push(key(k, true, egui::Modifiers::COMMAND));
    events.push(key(k, false, egui::Modifiers::COMMAND));
    events.push(egui::Event::ModifiersChanged(egui::Modifiers::NONE));
}

#[test]
fn a_quick_ctrl_z_is_not_missed() {
    let mut harness = harness();
    common::settle(&mut harness);
    harness.state_mut().scene.light.position.x = 1.0;
    common::settle(&mut harness);
    quick_chord(&mut harness, egui::Key::Z);
    harness.step();
    let x = harness.state().scene.light.position.x;
    assert_eq!(x, 0.0, "the chord undid the change");
    // Ctrl+Y redoes, quick as well.
    quick_chord(&mut harness, egui::Key::Y);
    harness.step();
    let x = harness.state().scene.light.position.x;
    assert_eq!(x, 1.0, "Ctrl+Y redid it");
}

#[test]
fn a_view_mode_change_is_no_undo_step() {
    let mut harness = harness();
    common::settle(&mut harness);
    harness.state_mut().scene.light.position.x = 1.0;
    common::settle(&mut harness);
    harness.key_press(egui::Key::Num2);
    common::settle(&mut harness);
    assert_eq!(harness.state().scene.view.mode, ViewMode::SideBySide);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.step();
    let scene = &harness.state().scene;
    assert_eq!(
        scene.light.position.x, 0.0,
        "the first undo undoes the slider"
    );
    assert_eq!(scene.view.mode, ViewMode::SideBySide, "and keeps the view");
}

#[test]
fn expanding_panel_sections_leaves_the_viewport_as_it_is() {
    let mut harness = harness();
    let before = harness.state().viewport().expect("viewport").rect();
    for section in [
        "Material",
        "Scene file and export",
        "Match Blinn-Phong to Phong",
    ] {
        harness.get_by_label(section).click();
        harness.run();
        let after = harness.state().viewport().expect("viewport").rect();
        assert_eq!(after, before, "opening {section} changed the viewport");
    }
}

#[test]
fn reset_scene_says_it_can_be_undone() {
    let mut harness = harness();
    harness.state_mut().scene.light.position.x = 1.0;
    harness.run();
    harness.get_by_label("Reset scene").click();
    harness.run();
    let message = harness.state().message.clone().unwrap_or_default();
    assert!(message.contains("Ctrl+Z"), "{message}");
    assert!(
        harness
            .query_by_label_contains("Ctrl+Z undoes it")
            .is_some()
    );
}

#[test]
fn side_by_side_and_wipe_exports_carry_labels_and_the_divider_unless_turned_off() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness();
    let (w, h) = (480u32, 270u32);
    for mode in [ViewMode::SideBySide, ViewMode::Wipe] {
        let app = harness.state_mut();
        app.scene.view.mode = mode;
        assert!(app.files.export_labels, "on by default");
        let labelled = dir.path().join(format!("{mode:?}-labelled.png"));
        let plain_path = dir.path().join(format!("{mode:?}-plain.png"));
        app.export_image(w, h, Some(&labelled)).expect("export");
        app.files.export_labels = false;
        app.export_image(w, h, Some(&plain_path)).expect("export");
        app.files.export_labels = true;
        let scene = app.scene.clone();
        let render = app
            .viewport_mut()
            .expect("viewport")
            .render_offscreen(&scene, &Vec::new(), w, h)
            .expect("render");
        let labelled = image::open(&labelled).expect("png").into_rgba8();
        let plain = image::open(&plain_path).expect("png").into_rgba8();
        assert!(
            plain == render,
            "{mode:?}: the option off gives the plain render"
        );
        let changed = |x0: u32, x1: u32, y0: u32, y1: u32| {
            (y0..y1)
                .flat_map(|y| (x0..x1).map(move |x| (x, y)))
                .filter(|&(x, y)| labelled.get_pixel(x, y) != render.get_pixel(x, y))
                .count()
        };
        // Phong's name at the top left, Blinn-Phong's right of the divider (side by side) or
        // at the top right (wipe).
        assert!(changed(0, w / 3, 0, h / 8) > 50, "{mode:?}: no Phong label");
        assert!(
            changed(w / 2, w, 0, h / 8) > 50,
            "{mode:?}: no Blinn-Phong label"
        );
        // The divider: a full-height line.
        let x = match mode {
            ViewMode::SideBySide => w / 2,
            _ => specular_lab::scene::wipe_divider(scene.view.wipe_position, w),
        };
        assert!(changed(x.saturating_sub(1), x + 1, h / 4, h) >= (3 * h / 4) as usize / 2);
        // Elsewhere the pixels are the render's.
        assert_eq!(changed(w / 8, w / 3, h / 2, h), 0, "{mode:?}");
    }
}
