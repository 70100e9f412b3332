//! Undo and redo across kinds of edit: several steps in order, a key press, an Open and a
//! dropped scene file each one step, and redo lost once a new edit follows an undo.

// Undo restores exact values: compared exactly on purpose.
#![allow(clippy::float_cmp)]

use crate::common::{self, settle};
use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use specular_lab::app::SpecularApp;
use specular_lab::scene::Scene;
use specular_lab::shading::Model;

fn harness() -> Harness<'static, SpecularApp> {
    let mut harness = common::app_harness(egui::vec2(1280.0, 800.0));
    harness.run();
    // Let the undoer take the starting scene.
    settle(&mut harness);
    harness
}

fn undo(harness: &mut Harness<'_, SpecularApp>) {
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.step();
}

fn redo(harness: &mut Harness<'_, SpecularApp>) {
    harness.key_press_modifiers(
        egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
        egui::Key::Z,
    );
    harness.step();
}

/// A scene file unlike the default in light, exponent and model, with the default view (a
/// view mode is no undo step, so a file that changed it would not come back whole).
fn written_scene(dir: &std::path::Path) -> (std::path::PathBuf, Scene) {
    let mut scene = common::a_changed_scene();
    scene.view = Scene::default().view;
    let path = dir.join("changed.toml");
    specular_lab::scene_io::scene_file::save_scene(&path, &scene, false).expect("written");
    (path, scene)
}

#[test]
fn three_edits_are_undone_newest_first_and_redone_oldest_first() {
    let mut harness = harness();
    let mut states = vec![harness.state().scene.clone()];
    let edits: [fn(&mut Scene); 3] = [
        |s| s.light.position.x = 1.0,
        |s| s.material.phong_shininess = 16.0,
        |s| s.light.position.z = -2.0,
    ];
    for edit in edits {
        edit(&mut harness.state_mut().scene);
        settle(&mut harness);
        states.push(harness.state().scene.clone());
    }
    for expected in states[..3].iter().rev() {
        undo(&mut harness);
        assert_eq!(&harness.state().scene, expected);
    }
    // Nothing older: one more undo leaves the starting scene.
    undo(&mut harness);
    assert_eq!(harness.state().scene, states[0]);
    for expected in &states[1..] {
        redo(&mut harness);
        assert_eq!(&harness.state().scene, expected);
    }
}

#[test]
fn the_b_key_is_one_undo_step() {
    let mut harness = harness();
    assert_eq!(harness.state().scene.model, Model::Phong);
    harness.key_press(egui::Key::B);
    settle(&mut harness);
    assert_eq!(harness.state().scene.model, Model::BlinnPhong);
    undo(&mut harness);
    assert_eq!(harness.state().scene, Scene::default(), "Ctrl+Z undid B");
    redo(&mut harness);
    assert_eq!(harness.state().scene.model, Model::BlinnPhong, "redo did B");
}

#[test]
fn an_opened_scene_file_is_one_undo_step() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (path, scene) = written_scene(dir.path());
    let mut harness = harness();
    harness.get_by_label("Scene file and export").click();
    harness.run();
    harness.state_mut().files.path_text = path.display().to_string();
    harness.get_by_label("Open").click();
    settle(&mut harness);
    assert_eq!(harness.state().scene, scene, "Open loaded the file");
    undo(&mut harness);
    assert_eq!(harness.state().scene, Scene::default(), "Ctrl+Z undid Open");
    redo(&mut harness);
    assert_eq!(harness.state().scene, scene, "redo opened it again");
}

#[test]
fn a_dropped_scene_file_is_one_undo_step() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (path, scene) = written_scene(dir.path());
    let mut harness = harness();
    common::drop_file(&mut harness, &path);
    settle(&mut harness);
    assert_eq!(harness.state().scene, scene, "the drop loaded the file");
    undo(&mut harness);
    assert_eq!(
        harness.state().scene,
        Scene::default(),
        "Ctrl+Z undid the drop"
    );
}

#[test]
fn a_new_edit_after_an_undo_drops_the_redo() {
    let mut harness = harness();
    harness.state_mut().scene.light.position.x = 1.0;
    settle(&mut harness);
    harness.state_mut().scene.light.position.x = 2.0;
    settle(&mut harness);
    undo(&mut harness);
    assert_eq!(harness.state().scene.light.position.x, 1.0);
    // A new edit where the undone one was: x = 2 is no longer ahead.
    harness.state_mut().scene.light.position.z = 3.0;
    settle(&mut harness);
    let edited = harness.state().scene.clone();
    redo(&mut harness);
    assert_eq!(
        harness.state().scene,
        edited,
        "redo brought back an edit that a newer one replaced"
    );
    // The new edit itself is undone back to x = 1.
    undo(&mut harness);
    let scene = &harness.state().scene;
    assert_eq!((scene.light.position.x, scene.light.position.z), (1.0, 0.0));
}
