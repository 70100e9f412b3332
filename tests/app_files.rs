//! Scenes and exports in the app: open, save, save-as with confirmation, drag-and-drop of an
//! exported PNG, export at a resolution independent of the window, undo and redo, persistence,
//! and a randomized soak.

// Undo restores exact values: compared exactly on purpose.
#![allow(clippy::float_cmp)]

use std::path::{Path, PathBuf};
use std::sync::Arc;

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use specular_lab::app::SpecularApp;
use specular_lab::png_scene;
use specular_lab::scene::{Scene, ViewMode};
use specular_lab::shading::Model;

fn harness(size: egui::Vec2) -> Harness<'static, SpecularApp> {
    Harness::builder()
        .with_size(size)
        .wgpu()
        .build_eframe(|cc| SpecularApp::with_scene(cc, Scene::default()))
}

fn a_changed_scene() -> Scene {
    let mut scene = Scene::default();
    scene.light.position = glam::Vec3::new(1.25, 0.75, -2.5);
    scene.material.phong_shininess = 3.5;
    scene.model = Model::BlinnPhong;
    scene.view.mode = ViewMode::Wipe;
    scene.view.wipe_position = 0.3;
    scene
}

/// A file dropped on the window, as the desktop hands it over.
#[derive(Debug)]
struct Dropped(PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.0
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

#[test]
fn save_as_then_open_restores_the_scene_and_never_overwrites_unasked() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("mine.toml");
    let mut harness = harness(egui::vec2(1280.0, 800.0));
    harness.run();
    let scene = a_changed_scene();
    harness.state_mut().scene = scene.clone();
    let message = harness
        .state_mut()
        .files
        .save(&path, &scene, false)
        .expect("saved");
    assert!(message.contains("mine.toml"));
    // Save as onto the existing file only asks.
    std::fs::write(dir.path().join("keep.toml"), "# mine").expect("write");
    harness.state_mut().files.path_text = dir.path().join("keep.toml").display().to_string();
    harness.state_mut().scene.light.position.x = -3.0;
    harness.get_by_label("Scene file and export").click();
    harness.run();
    harness.get_by_label("Save as").click();
    harness.run();
    assert_eq!(
        std::fs::read_to_string(dir.path().join("keep.toml")).expect("r"),
        "# mine"
    );
    harness.get_by_label("Overwrite").click();
    harness.run();
    assert_ne!(
        std::fs::read_to_string(dir.path().join("keep.toml")).expect("r"),
        "# mine"
    );
    // Opening the first file brings back its scene exactly.
    harness.state_mut().scene = Scene::default();
    harness.state_mut().files.path_text = path.display().to_string();
    harness.get_by_label("Open").click();
    harness.run();
    assert_eq!(harness.state().scene, scene);
    assert!(harness.state().files.recent.contains(&path));
}

#[test]
fn dropping_an_exported_png_restores_its_scene() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness(egui::vec2(1280.0, 800.0));
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    let scene = a_changed_scene();
    harness.state_mut().scene = scene.clone();
    harness.run();
    let shot = harness.state_mut().save_screenshot().expect("screenshot");
    assert_eq!(png_scene::load_scene_from_png(&shot).expect("chunk"), scene);
    harness.state_mut().scene = Scene::default();
    harness.run();
    harness
        .input_mut()
        .dropped_files
        .push(Arc::new(Dropped(shot.clone())));
    harness.run();
    assert_eq!(harness.state().scene, scene);
}

#[test]
fn export_renders_at_the_asked_size_not_the_window_size() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness(egui::vec2(800.0, 600.0));
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    harness.run();
    let start = std::time::Instant::now();
    let path = harness
        .state_mut()
        .export_image(3840, 2160)
        .expect("export");
    eprintln!(
        "4K export in the app: {:.2} s",
        start.elapsed().as_secs_f64()
    );
    let image = image::open(&path).expect("png");
    assert_eq!((image.width(), image.height()), (3840, 2160));
    assert_eq!(
        png_scene::load_scene_from_png(&path).expect("chunk"),
        harness.state().scene
    );
    // Beyond the adapter's largest texture: refused with a message, nothing written.
    let before: Vec<_> = std::fs::read_dir(dir.path()).expect("dir").collect();
    let error = harness
        .state_mut()
        .export_image(100_000, 100)
        .expect_err("too large");
    assert!(error.to_string().contains("exceeds"), "{error}");
    let after: Vec<_> = std::fs::read_dir(dir.path()).expect("dir").collect();
    assert_eq!(before.len(), after.len());
}

#[test]
fn one_slider_drag_is_one_undo_step() {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .with_step_dt(0.1)
        .wgpu()
        .build_eframe(|cc| SpecularApp::with_scene(cc, Scene::default()));
    harness.run();
    // Let the undoer take the starting state.
    for _ in 0..5 {
        harness.step();
    }
    let slider = harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "light x")
        .rect();
    harness.drag_at(slider.center());
    for k in 1..=10 {
        // Many frames of dragging, each changing the scene.
        harness.hover_at(slider.center() + egui::vec2(3.0 * k as f32, 0.0));
        harness.step();
    }
    harness.drop_at(slider.center() + egui::vec2(30.0, 0.0));
    for _ in 0..5 {
        harness.step();
    }
    let dragged = harness.state().scene.light.position.x;
    assert!(dragged > 0.0);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.step();
    assert_eq!(
        harness.state().scene.light.position.x,
        0.0,
        "one undo undoes the whole drag"
    );
    harness.key_press_modifiers(
        egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
        egui::Key::Z,
    );
    harness.step();
    assert_eq!(harness.state().scene.light.position.x, dragged);
}

#[derive(Default)]
struct MemoryStorage(std::collections::HashMap<String, String>);

impl eframe::Storage for MemoryStorage {
    fn get_string(&self, key: &str) -> Option<String> {
        self.0.get(key).cloned()
    }

    fn set_string(&mut self, key: &str, value: String) {
        self.0.insert(key.to_owned(), value);
    }

    fn remove_string(&mut self, key: &str) {
        self.0.remove(key);
    }

    fn flush(&mut self) {}
}

#[test]
fn the_session_is_persisted() {
    let mut harness = harness(egui::vec2(1280.0, 800.0));
    harness.run();
    let scene = a_changed_scene();
    harness.state_mut().scene = scene.clone();
    harness.state_mut().files.recent = vec![PathBuf::from("/somewhere/a.toml")];
    let mut storage = MemoryStorage::default();
    eframe::App::save(harness.state_mut(), &mut storage);
    let restored: Scene = eframe::get_value(&storage, "specular-lab.scene").expect("scene saved");
    assert_eq!(restored, scene);
    let files: specular_lab::app::FileState =
        eframe::get_value(&storage, "specular-lab.files").expect("files saved");
    assert_eq!(files.recent, [PathBuf::from("/somewhere/a.toml")]);
}

/// Current resident memory of this process, MiB.
fn rss_mib() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("proc");
    let line = status
        .lines()
        .find(|l| l.starts_with("VmRSS:"))
        .expect("VmRSS");
    line.split_whitespace()
        .nth(1)
        .and_then(|v| v.parse::<f64>().ok())
        .expect("a number")
        / 1024.0
}

#[test]
#[allow(clippy::too_many_lines)] // One scripted run: setup, the random steps, the verdict.
fn soak_ten_thousand_random_steps() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene_file = dir.path().join("soak.toml");
    specular_lab::scene_file::save_scene(&scene_file, &a_changed_scene(), false).expect("save");
    let mut harness = harness(egui::vec2(900.0, 560.0));
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    harness.run();
    // A small deterministic generator: the same steps on every run.
    let mut seed = 0x9E37_79B9_7F4A_7C15_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let sizes = [
        egui::vec2(900.0, 560.0),
        egui::vec2(1280.0, 800.0),
        egui::vec2(640.0, 400.0),
        // So narrow that the viewport gets 0×0 or 1×1 points.
        egui::vec2(560.0, 300.0),
        egui::vec2(1.0, 1.0),
    ];
    let keys = [
        egui::Key::B,
        egui::Key::Num1,
        egui::Key::Num2,
        egui::Key::Num3,
        egui::Key::Num4,
        egui::Key::W,
        egui::Key::A,
    ];
    let mut warm_rss = 0.0;
    let steps = 10_000;
    for step in 0..steps {
        let r = next();
        match r % 10 {
            0 => {
                let s = &mut harness.state_mut().scene;
                s.light.position.x = ((r >> 8) % 4000) as f32 / 100.0 - 20.0;
                s.light.position.y = ((r >> 20) % 2200) as f32 / 100.0 - 2.0;
            }
            1 => {
                // A typed shininess anywhere in the accepted range, 0 and 1e7 included.
                let e = ((r >> 8) % 15) as i32 - 7;
                let n = if r % 7 == 0 { 0.0 } else { 10f32.powi(e) };
                *harness
                    .state_mut()
                    .scene
                    .material
                    .shininess_mut(Model::ALL[(r >> 4) as usize % 2]) = n;
            }
            2 => harness.key_press(keys[(r >> 8) as usize % keys.len()]),
            3 => {
                harness.set_size(sizes[(r >> 8) as usize % sizes.len()]);
            }
            4 => {
                let arg = if r % 3 == 0 {
                    scene_file.display().to_string()
                } else {
                    [
                        "cutoff",
                        "shininess-0.5",
                        "phong8-vs-blinn32",
                        "chapter-default",
                    ][(r >> 8) as usize % 4]
                        .to_owned()
                };
                let app = harness.state_mut();
                let mut scene = app.scene.clone();
                app.files.open(&arg, &mut scene).expect("opens");
                app.scene = scene;
            }
            5 => {
                let s = &mut harness.state_mut().scene;
                s.view.wipe_position = ((r >> 8) % 1001) as f32 / 1000.0;
                s.material.normalized = r % 2 == 0;
                s.color_mode = specular_lab::scene::ColorMode::ALL[(r >> 12) as usize % 2];
            }
            6 => {
                let pos = egui::pos2(((r >> 8) % 900) as f32, ((r >> 20) % 560) as f32);
                harness.drag_at(pos);
                harness.step();
                harness.drop_at(pos + egui::vec2(((r >> 30) % 40) as f32 - 20.0, 5.0));
            }
            7 => harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z),
            _ => {}
        }
        harness.step();
        let scene = &harness.state().scene;
        assert!(
            scene.validate().is_ok(),
            "step {step}: {:?}",
            scene.validate()
        );
        // Warm-up: by then every window size has been seen, so every target size allocated.
        if step == 3000 {
            warm_rss = rss_mib();
        }
        if step % 1000 == 999 {
            eprintln!("soak: step {}: RSS {:.1} MiB", step + 1, rss_mib());
        }
    }
    let end_rss = rss_mib();
    let renders = harness
        .state()
        .viewport
        .as_ref()
        .expect("viewport")
        .render_count();
    eprintln!(
        "soak: {steps} steps, {renders} viewport renders, RSS {warm_rss:.1} MiB after warm-up, {end_rss:.1} MiB at the end"
    );
    assert!(
        end_rss - warm_rss < 64.0,
        "memory grew {:.1} MiB",
        end_rss - warm_rss
    );
}
