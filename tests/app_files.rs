//! Scenes and exports in the app: open, save, save-as with confirmation, drag-and-drop of an
//! exported PNG, export at a resolution independent of the window, undo and redo, persistence,
//! (the soak is in soak.rs, a process of its own).

// Undo restores exact values: compared exactly on purpose.
#![allow(clippy::float_cmp)]

use crate::common;

use std::path::{Path, PathBuf};

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use specular_lab::app::SpecularApp;
use specular_lab::scene::Scene;
use specular_lab::scene_io::png_scene;

fn harness(size: egui::Vec2) -> Harness<'static, SpecularApp> {
    common::app_harness(size)
}

#[test]
fn save_as_then_open_restores_the_scene_and_never_overwrites_unasked() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("mine.toml");
    let mut harness = harness(egui::vec2(1280.0, 800.0));
    harness.run();
    let scene = common::a_changed_scene();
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
    // The overwritten file now holds the scene being edited, the change included: not merely
    // something other than before.
    let mut edited = scene.clone();
    edited.light.position.x = -3.0;
    let written = std::fs::read_to_string(dir.path().join("keep.toml")).expect("r");
    assert_eq!(
        specular_lab::scene_io::scene_file::parse_scene(&written, "keep.toml").expect("parses"),
        edited,
        "{written}"
    );
    // Opening the first file brings back its scene exactly.
    harness.state_mut().scene = Scene::default();
    harness.state_mut().files.path_text = path.display().to_string();
    harness.get_by_label("Open").click();
    harness.run();
    // The scene differs from the open document (keep.toml): the Open asks first.
    harness.get_by_label("Open without saving").click();
    harness.run();
    assert_eq!(harness.state().scene, scene);
    assert!(harness.state().files.recent.contains(&path));
}

#[test]
fn dropping_an_exported_png_restores_its_scene() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness(egui::vec2(1280.0, 800.0));
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    let scene = common::a_changed_scene();
    harness.state_mut().scene = scene.clone();
    harness.run();
    let shot = harness.state_mut().save_screenshot().expect("screenshot");
    assert_eq!(png_scene::load_scene_from_png(&shot).expect("chunk"), scene);
    harness.state_mut().scene = Scene::default();
    harness.run();
    common::drop_file(&mut harness, &shot);
    assert_eq!(harness.state().scene, scene);
}

#[test]
fn dropping_a_toml_scene_file_opens_it_as_the_document() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("dropped.toml");
    let scene = common::a_changed_scene();
    specular_lab::scene_io::scene_file::save_scene(&path, &scene, false).expect("written");
    let mut harness = harness(egui::vec2(1280.0, 800.0));
    harness.run();
    assert_eq!(harness.state().scene, Scene::default());
    common::drop_file(&mut harness, &path);
    assert_eq!(harness.state().scene, scene, "the dropped file's scene");
    let files = &harness.state().files;
    assert!(files.recent.contains(&path), "{:?}", files.recent);
    // A dropped .toml becomes the open document, as an opened one does: Save writes it.
    assert_eq!(files.current.as_deref(), Some(path.as_path()));
    let message = harness.state().message.clone().unwrap_or_default();
    assert!(message.contains("dropped.toml"), "{message}");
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
        .export_image(3840, 2160, None)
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
        .export_image(100_000, 100, None)
        .expect_err("too large");
    assert!(error.to_string().contains("exceeds"), "{error}");
    let after: Vec<_> = std::fs::read_dir(dir.path()).expect("dir").collect();
    assert_eq!(before.len(), after.len());
}

#[test]
fn an_export_at_a_size_unlike_the_window_has_the_pixels_of_a_cli_render_of_its_scene() {
    // The app's export renders offscreen at the asked size (here 2:1 from a 4:3 window, so a
    // scaled or cropped copy of the viewport would differ); the CLI, given the exported PNG as
    // its scene, renders the same scene at the same size on the same adapter. The two go through
    // the same renderer, so they must agree exactly: any difference is a different scene, size
    // or camera aspect.
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness(egui::vec2(800.0, 600.0));
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    harness.state_mut().scene.light.position.x = 0.7;
    harness.run();
    let exported = harness
        .state_mut()
        .export_image(1000, 500, Some(&dir.path().join("app.png")))
        .expect("export");
    let output = common::cli_command(
        &[
            "render",
            "--scene",
            &exported.display().to_string(),
            "--width",
            "1000",
            "--height",
            "500",
            "--out",
            "cli.png",
        ],
        dir.path(),
    )
    .output()
    .expect("runs");
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let app = image::open(&exported).expect("app png").into_rgba8();
    let cli = image::open(dir.path().join("cli.png"))
        .expect("cli png")
        .into_rgba8();
    assert_eq!(app.dimensions(), (1000, 500));
    assert_eq!(cli.dimensions(), (1000, 500));
    let differing = app
        .pixels()
        .zip(cli.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(
        differing, 0,
        "{differing} pixels differ from the CLI render"
    );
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

#[test]
fn the_session_is_persisted() {
    let mut harness = harness(egui::vec2(1280.0, 800.0));
    harness.run();
    let scene = common::a_changed_scene();
    harness.state_mut().scene = scene.clone();
    harness.state_mut().files.recent = vec![PathBuf::from("/somewhere/a.toml")];
    let mut storage = common::MemoryStorage::default();
    eframe::App::save(harness.state_mut(), &mut storage);
    let restored: Scene = eframe::get_value(&storage, "specular-lab.scene").expect("scene saved");
    assert_eq!(restored, scene);
    let files: specular_lab::app::FileState =
        eframe::get_value(&storage, "specular-lab.files").expect("files saved");
    assert_eq!(files.recent, [PathBuf::from("/somewhere/a.toml")]);
}

#[test]
fn the_brdf_windows_settings_survive_a_save_and_restore() {
    use specular_lab::app::{BRDF_WINDOWS_KEY, BrdfWindowSettings, SliceSettings};
    use specular_lab::experiments::lobe_view::LobeOrbit;
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("app.ron");
    let mut harness = harness(egui::vec2(1280.0, 800.0));
    harness.run();
    let app = harness.state_mut();
    app.brdf_slice.open = true;
    app.brdf_slice.settings = SliceSettings {
        phi_d_deg: 45.0,
        samples: 300,
        log: true,
    };
    app.albedo.open = false;
    app.lobe_3d.open = true;
    app.lobe_3d.settings.orbit = LobeOrbit {
        yaw_deg: 123.0,
        pitch_deg: 40.0,
    };
    let mut storage = common::MemoryStorage::default();
    eframe::App::save(harness.state_mut(), &mut storage);
    drop(harness);

    let harness = started_on(&storage, &file);
    let app = harness.state();
    assert!(app.brdf_slice.open && !app.albedo.open && app.lobe_3d.open);
    assert_eq!(app.brdf_slice.settings.phi_d_deg, 45.0);
    assert_eq!(app.brdf_slice.settings.samples, 300);
    assert!(app.brdf_slice.settings.log);
    assert_eq!(
        app.lobe_3d.settings.orbit,
        LobeOrbit {
            yaw_deg: 123.0,
            pitch_deg: 40.0
        }
    );
    drop(harness);

    // A session saved before these settings existed: the windows closed, on their defaults.
    storage.0.remove(BRDF_WINDOWS_KEY);
    let harness = started_on(&storage, &file);
    let app = harness.state();
    assert!(!app.brdf_slice.open && !app.lobe_3d.open);
    assert_eq!(app.brdf_slice.settings, SliceSettings::default());
    assert_eq!(app.lobe_3d.settings.orbit, LobeOrbit::default());
    drop(harness);

    // Values out of range (a hand-edited file) come back inside the windows' ranges.
    let mut wild = BrdfWindowSettings::default();
    wild.slice.samples = 1 << 30;
    wild.slice.phi_d_deg = 720.0;
    wild.lobe.orbit.pitch_deg = 200.0;
    eframe::set_value(&mut storage, BRDF_WINDOWS_KEY, &wild);
    let harness = started_on(&storage, &file);
    let app = harness.state();
    assert_eq!(app.brdf_slice.settings.samples, 1024);
    assert_eq!(app.brdf_slice.settings.phi_d_deg, 360.0);
    assert_eq!(app.lobe_3d.settings.orbit.pitch_deg, 89.0);
}

#[test]
fn after_a_failed_open_save_writes_the_open_document_named_in_sight() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mine = dir.path().join("myscene.toml");
    let nope = dir.path().join("nope.toml");
    let mut harness = harness(egui::vec2(1280.0, 800.0));
    harness.run();
    harness
        .state_mut()
        .files
        .save(&mine, &Scene::default(), false)
        .expect("saved");
    harness.get_by_label("Scene file and export").click();
    harness.run();
    // Open myscene.toml, then try a file that does not exist.
    harness.state_mut().files.path_text = mine.display().to_string();
    harness.get_by_label("Open").click();
    harness.run();
    harness.state_mut().files.path_text = nope.display().to_string();
    harness.get_by_label("Open").click();
    harness.run();
    let message = harness.state().message.clone().unwrap_or_default();
    assert!(
        message.contains("still open") && message.contains("myscene.toml"),
        "{message}"
    );
    // The file section and the title bar name the document Save writes, not the path field.
    harness.get_by_label(&format!("Document: {}", mine.display()));
    assert_eq!(
        harness.state().window_title(),
        "myscene.toml — specular-lab"
    );
    harness.state_mut().scene.light.position.x = -3.0;
    harness.get_by_label("Save").click();
    harness.run();
    assert!(!nope.exists(), "Save wrote the path field's file");
    let saved = specular_lab::scene_io::scene_file::load_scene(&mine).expect("loads");
    assert_eq!(saved.light.position.x, -3.0);
}

/// The app started on `storage`, as eframe read it from `file`, after one frame.
fn started_on(storage: &common::MemoryStorage, file: &Path) -> Harness<'static, SpecularApp> {
    let storage: &dyn eframe::Storage = storage;
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(|cc| SpecularApp::with_storage(cc, Some(storage), Some(file)));
    // A few frames, not "until settled": restored BRDF windows start their jobs, whose
    // spinners repaint until they are done, longer than `run`'s steps on a loaded machine.
    harness.run_steps(4);
    harness
}

/// A storage holding a saved session of `scene`.
fn saved_session(scene: &Scene) -> common::MemoryStorage {
    let mut harness = harness(egui::vec2(1280.0, 800.0));
    harness.run();
    harness.state_mut().scene = scene.clone();
    let mut storage = common::MemoryStorage::default();
    eframe::App::save(harness.state_mut(), &mut storage);
    storage
}

#[test]
fn a_truncated_saved_scene_starts_on_defaults_says_so_and_is_kept() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("app.ron");
    std::fs::write(&file, "{}").expect("write");
    let mut storage = saved_session(&common::a_changed_scene());

    // A good value comes back, with no notice.
    let harness = started_on(&storage, &file);
    assert_eq!(harness.state().scene, common::a_changed_scene());
    assert_eq!(harness.state().message, None);
    drop(harness);

    // Cut in half, as a crash during eframe's write leaves it.
    let text = storage.0["specular-lab.scene"].clone();
    let truncated = text[..text.len() / 2].to_owned();
    storage
        .0
        .insert("specular-lab.scene".to_owned(), truncated.clone());
    let harness = started_on(&storage, &file);
    assert_eq!(harness.state().scene, Scene::default());
    let message = harness.state().message.clone().expect("a notice");
    let kept = dir.path().join("app.ron.specular-lab.scene.bad");
    assert!(
        message.contains("saved scene could not be read")
            && message.contains("started on the defaults")
            && message.contains(&kept.display().to_string()),
        "{message}"
    );
    // The status line shows it, and the bad value is kept byte for byte.
    harness.get_by_label(&message);
    assert_eq!(std::fs::read_to_string(&kept).expect("kept"), truncated);
}

#[test]
fn an_unreadable_storage_file_starts_on_defaults_says_so_and_is_kept() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("app.ron");
    // A file eframe could not parse: it hands the app an empty storage.
    let bytes = b"{\"specular-lab.scene\":\"(camera:(posit";
    std::fs::write(&file, bytes).expect("write");
    let harness = started_on(&common::MemoryStorage::default(), &file);
    assert_eq!(harness.state().scene, Scene::default());
    let message = harness.state().message.clone().expect("a notice");
    let kept = dir.path().join("app.ron.bad");
    assert!(
        message.contains(&format!(
            "saved state in {} could not be read",
            file.display()
        )) && message.contains(&kept.display().to_string()),
        "{message}"
    );
    harness.get_by_label(&message);
    assert_eq!(std::fs::read(&kept).expect("kept"), bytes);
    drop(harness);

    // A readable file without a scene (a first start) is no problem and keeps nothing.
    std::fs::remove_file(&kept).expect("remove");
    std::fs::write(&file, "{\"other\":\"1\"}").expect("write");
    let harness = started_on(&common::MemoryStorage::default(), &file);
    assert_eq!(harness.state().message, None);
    assert!(!kept.exists());
}

/// A FIFO at `path` with a writer that opens it after `after`: a reader that opened it anyway
/// then gets end-of-file instead of hanging the test forever. A reader that refuses it never
/// meets the writer, which stays blocked until the test process ends.
#[cfg(unix)]
fn fifo_with_late_writer(path: &Path, after: std::time::Duration) {
    let made = std::process::Command::new("mkfifo")
        .arg(path)
        .status()
        .expect("mkfifo");
    assert!(made.success(), "mkfifo failed");
    let path = path.to_path_buf();
    std::thread::spawn(move || {
        std::thread::sleep(after);
        drop(std::fs::OpenOptions::new().write(true).open(path));
    });
}

/// Drops `path` on the app; the status line's message and how long the frames took.
fn drop_on(harness: &mut Harness<'_, SpecularApp>, path: &Path) -> (String, std::time::Duration) {
    let start = std::time::Instant::now();
    common::drop_file(harness, path);
    let took = start.elapsed();
    let message = harness.state().message.clone().expect("a message");
    harness.get_by_label(&message);
    (message, took)
}

#[cfg(unix)]
#[test]
fn hostile_dropped_or_typed_files_are_refused_in_the_status_line_at_once() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness(egui::vec2(1280.0, 800.0));
    harness.run();
    let fast = std::time::Duration::from_secs(1);

    // A FIFO dropped as a scene: refused by kind, without opening it.
    let fifo = dir.path().join("scene.toml");
    fifo_with_late_writer(&fifo, std::time::Duration::from_secs(5));
    let (message, took) = drop_on(&mut harness, &fifo);
    assert!(
        message.contains(&fifo.display().to_string()) && message.contains("(a FIFO)"),
        "{message}"
    );
    assert!(took < fast, "took {took:?}");
    assert_eq!(harness.state().scene, Scene::default());

    // A scene whose texture is a FIFO: the scene opens, the texture is refused by kind.
    let texture = dir.path().join("wood.png");
    fifo_with_late_writer(&texture, std::time::Duration::from_secs(5));
    let mut scene = common::a_changed_scene();
    scene.floor.textured = true;
    scene.floor.texture_path = Some(texture.clone());
    let scene_path = dir.path().join("textured.toml");
    specular_lab::scene_io::scene_file::save_scene(&scene_path, &scene, false).expect("saved");
    let (message, took) = drop_on(&mut harness, &scene_path);
    assert!(
        message.contains(&texture.display().to_string()) && message.contains("(a FIFO)"),
        "{message}"
    );
    assert!(took < fast, "took {took:?}");

    // /dev/zero typed into the path field and opened: refused by kind, not read for a MiB.
    harness.state_mut().scene = Scene::default();
    harness.state_mut().files.path_text = "/dev/zero".to_owned();
    harness.get_by_label("Scene file and export").click();
    harness.run();
    let start = std::time::Instant::now();
    harness.get_by_label("Open").click();
    harness.run();
    // The scene differs from the open document (the dropped scene): the Open asks first.
    harness.get_by_label("Open without saving").click();
    harness.run();
    let took = start.elapsed();
    let message = harness.state().message.clone().expect("a message");
    assert!(
        message.contains("/dev/zero") && message.contains("(a character device)"),
        "{message}"
    );
    assert!(took < fast, "took {took:?}");
    assert_eq!(harness.state().scene, Scene::default());
}

/// The commands the app sent to its window in the last frame.
fn window_commands(harness: &Harness<'_, SpecularApp>) -> Vec<egui::ViewportCommand> {
    harness
        .output()
        .viewport_output
        .get(&egui::ViewportId::ROOT)
        .map(|v| v.commands.clone())
        .unwrap_or_default()
}

/// Asks the window to close, as the window manager's close button does.
fn request_close(harness: &mut Harness<'_, SpecularApp>) {
    harness
        .input_mut()
        .viewports
        .entry(egui::ViewportId::ROOT)
        .or_default()
        .events
        .push(egui::ViewportEvent::Close);
    harness.step();
}

#[test]
fn an_edit_marks_the_title_and_closing_with_it_asks_first() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("edited.toml");
    let mut harness = harness(egui::vec2(1280.0, 800.0));
    harness.run();
    let saved = harness.state().scene.clone();
    harness
        .state_mut()
        .files
        .save(&file, &saved, false)
        .expect("saved");
    harness.run();
    assert_eq!(harness.state().window_title(), "edited.toml — specular-lab");
    // A clean document closes at once.
    request_close(&mut harness);
    assert!(!harness.state().close_prompt);
    assert!(!window_commands(&harness).contains(&egui::ViewportCommand::CancelClose));

    harness.state_mut().scene.light.position.x = 1.5;
    harness.run();
    assert_eq!(
        harness.state().window_title(),
        "edited.toml * — specular-lab"
    );
    // Undoing the edit by hand makes the document clean again.
    harness.state_mut().scene.light.position.x = saved.light.position.x;
    harness.run();
    assert_eq!(harness.state().window_title(), "edited.toml — specular-lab");

    harness.state_mut().scene.light.position.x = 1.5;
    harness.run();
    request_close(&mut harness);
    assert!(
        harness.state().close_prompt,
        "no prompt on a close with changes"
    );
    assert!(window_commands(&harness).contains(&egui::ViewportCommand::CancelClose));
    harness.run();
    harness.get_by_label_contains("has changes that are not saved");
    // Cancel keeps the window and the edit.
    harness.get_by_label("Cancel").click();
    harness.run();
    assert!(!harness.state().close_prompt);
    assert_eq!(harness.state().scene.light.position.x, 1.5);
    // Save and close writes the edit, then closes.
    request_close(&mut harness);
    harness.run();
    harness.get_by_label("Save and close").click();
    harness.step();
    assert!(window_commands(&harness).contains(&egui::ViewportCommand::Close));
    let on_disk = specular_lab::scene_io::scene_file::load_scene(&file).expect("loads");
    assert_eq!(on_disk.light.position.x, 1.5);
    assert_eq!(harness.state().window_title(), "edited.toml — specular-lab");
}

/// The column names of a CSV being read.
fn csv_header(reader: &mut csv::Reader<&[u8]>) -> Vec<String> {
    reader
        .headers()
        .expect("header")
        .iter()
        .map(str::to_owned)
        .collect()
}

/// The plot export read back as a user's spreadsheet would: every row of the angular CSV holds
/// the chapter's two lobes at its angle, computed here from their formulas (Phong cos^8 α up to
/// its 90° cut-off, Blinn-Phong cos^32(α/2), the half vector lying half-way in the plane).
#[test]
fn the_plot_csv_parses_back_to_the_chapters_formulas() {
    let (angular, profile) = specular_lab::app::plot_csv(&Scene::default());
    let mut reader = csv::Reader::from_reader(angular.as_bytes());
    let header = csv_header(&mut reader);
    assert_eq!(header, ["angle_deg", "phong", "blinn_phong"]);
    let mut last = f64::NEG_INFINITY;
    let mut rows = 0;
    for record in reader.records() {
        let record = record.expect("a row");
        let value = |i: usize| -> f64 { record[i].parse().expect("a number") };
        let (angle, phong, blinn) = (value(0), value(1), value(2));
        assert!(angle > last, "angles increase: {angle} after {last}");
        last = angle;
        let a = angle.to_radians();
        let expected_phong = if angle < 90.0 { a.cos().powi(8) } else { 0.0 };
        let expected_blinn = (a / 2.0).cos().powi(32);
        assert!(
            (phong - expected_phong).abs() < 1e-12,
            "{angle}°: Phong {phong}"
        );
        assert!(
            (blinn - expected_blinn).abs() < 1e-12,
            "{angle}°: Blinn-Phong {blinn}"
        );
        rows += 1;
    }
    assert!(rows > 100 && last >= 179.0, "{rows} rows up to {last}°");
    // The profile: each row's two values at the floor point s along the centre line (through the
    // light's foot point, along the camera's view flattened onto the floor), from the chapter's
    // formulas: strength · max(R·V, 0)^8 and strength · max(N·H, 0)^32, N = +y.
    let scene = Scene::default();
    let light = scene.light.position.as_dvec3();
    let eye = scene.camera.position.as_dvec3();
    let height = f64::from(scene.floor.height);
    let front = scene.camera.front_f64();
    let dir = glam::DVec3::new(front.x, 0.0, front.z).normalize();
    let foot = glam::DVec3::new(light.x, height, light.z);
    let strength = f64::from(scene.material.specular_strength);
    let half = 0.5 * f64::from(scene.floor.size);
    let mut reader = csv::Reader::from_reader(profile.as_bytes());
    let header = csv_header(&mut reader);
    assert_eq!(header, ["position", "phong", "blinn_phong"]);
    let (mut last, mut rows, mut brightest) = (f64::NEG_INFINITY, 0, 0.0_f64);
    for record in reader.records() {
        let record = record.expect("a row");
        let value = |i: usize| -> f64 { record[i].parse().expect("a number") };
        let (s, phong, blinn) = (value(0), value(1), value(2));
        assert!(s > last, "positions increase: {s} after {last}");
        last = s;
        let p = foot + s * dir;
        // On the floor (a hair beyond its edge for the rounding of the clipped ends).
        assert!(
            p.x.abs() <= half + 1e-9 && p.z.abs() <= half + 1e-9,
            "{p} off the floor"
        );
        let (l, v, n) = (
            (light - p).normalize(),
            (eye - p).normalize(),
            glam::DVec3::Y,
        );
        let r = 2.0 * n.dot(l) * n - l;
        let expected_phong = strength * r.dot(v).max(0.0).powi(8);
        let expected_blinn = strength * n.dot((l + v).normalize()).max(0.0).powi(32);
        // The app computes 1 − c by a stabler route (‖a − b‖²/2): the same value to rounding.
        assert!(
            (phong - expected_phong).abs() < 1e-9,
            "s = {s}: Phong {phong}, by hand {expected_phong}"
        );
        assert!(
            (blinn - expected_blinn).abs() < 1e-9,
            "s = {s}: Blinn-Phong {blinn}, by hand {expected_blinn}"
        );
        brightest = brightest.max(phong);
        rows += 1;
    }
    assert!(rows > 100, "{rows} profile rows");
    // The highlight is on the line: the rows reach the lobe's top, not only its tail.
    assert!(brightest > 0.5 * strength, "Phong peaks at {brightest}");
}

/// A saved session comes back whole: the scene with its view, the recent files and the plot
/// options, each as they were (saving alone is checked by `the_session_is_persisted`).
#[test]
fn a_saved_session_is_restored_scene_view_recent_files_and_plot_options() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("app.ron");
    std::fs::write(&file, "{}").expect("write");
    let mut harness = harness(egui::vec2(1280.0, 800.0));
    harness.run();
    let scene = common::a_changed_scene();
    harness.state_mut().scene = scene.clone();
    let recent = vec![
        PathBuf::from("/somewhere/a.toml"),
        PathBuf::from("/elsewhere/b.png"),
    ];
    harness.state_mut().files.recent = recent.clone();
    harness.state_mut().plots.log_y = true;
    let mut storage = common::MemoryStorage::default();
    eframe::App::save(harness.state_mut(), &mut storage);
    drop(harness);
    let restored = started_on(&storage, &file);
    let app = restored.state();
    assert_eq!(app.scene, scene);
    assert_eq!(app.scene.view.mode, specular_lab::scene::ViewMode::Wipe);
    assert_eq!(app.files.recent, recent);
    assert!(app.plots.log_y);
    assert_eq!(
        app.message, None,
        "a good session restores without a notice"
    );
}
