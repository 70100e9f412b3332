//! File dialogs in the app. Where no xdg-desktop-portal answers (no session bus, as on CI) the
//! real rfd call returns nothing at once, the UI says so, and the typed paths still open, save,
//! export and texture; a dialog that is up never holds the UI; a chosen file is opened, saved,
//! exported or used as the texture.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use eframe::egui;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use specular_lab::app::{DialogPurpose, DialogRequest, FileDialogs, SpecularApp, native_chooser};
use specular_lab::scene::Scene;
use specular_lab::scene_io::{png_scene, scene_file, scene_source};

/// Set in the child process that runs the real dialog where no portal answers.
const CHILD: &str = "SPECULAR_LAB_TEST_NO_PORTAL_CHILD";
/// The child's test, as the test binary names it.
const CHILD_TEST: &str = "dialogs::the_real_dialog_without_a_portal_in_this_process";
/// Tall enough that the file section and the floor rows are laid out at once.
const SIZE: egui::Vec2 = egui::vec2(1280.0, 1400.0);
/// The embedded wood's source file: a texture that exists in every checkout.
const WOOD: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/wood.png");

fn harness() -> Harness<'static, SpecularApp> {
    let mut harness = common::app_harness(SIZE);
    harness.run();
    harness.get_by_label("Scene file and export").click();
    harness.run();
    harness
}

/// Types `text` into the text field labelled `label` (emptied first) and presses Enter.
fn type_into(harness: &mut Harness<'_, SpecularApp>, label: &str, text: &str) {
    harness
        .get_by_role_and_label(Role::TextInput, label)
        .focus();
    harness.run();
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    harness.key_press(egui::Key::Delete);
    harness
        .get_by_role_and_label(Role::TextInput, label)
        .type_text(text);
    harness.key_press(egui::Key::Enter);
    harness.run();
}

fn read_scene(path: &Path) -> Scene {
    let text = std::fs::read_to_string(path).expect("read");
    scene_file::parse_scene(&text, "saved").expect("parses")
}

/// Runs the child's test in a process of this test binary where no portal answers: `bus` as
/// the bus address (one that leads nowhere, or a bus with no portal on it; or none at all, with
/// an empty runtime folder so that libdbus finds no user bus there either), and no display (so
/// that rfd's zenity fallback cannot show a dialog either). Returns the child's output.
fn run_without_a_portal(bus: Option<&str>) -> String {
    let runtime = tempfile::tempdir().expect("tempdir");
    let mut command = Command::new(std::env::current_exe().expect("the test binary"));
    command
        .args([CHILD_TEST, "--exact", "--ignored", "--nocapture"])
        .env(CHILD, "1")
        .env("XDG_RUNTIME_DIR", runtime.path())
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY");
    match bus {
        Some(address) => command.env("DBUS_SESSION_BUS_ADDRESS", address),
        None => command.env_remove("DBUS_SESSION_BUS_ADDRESS"),
    };
    let output = command.output().expect("the child runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(output.status.success(), "{text}");
    // The filter matched the test: it ran, and did not merely pass by running nothing.
    assert!(text.contains("1 passed"), "{text}");
    text
}

/// A private session bus with no portal on it (a desktop without xdg-desktop-portal), where
/// `dbus-daemon` is installed; ended when dropped. It has no service folders, so that it cannot
/// start a portal installed on this machine either.
struct BusWithoutPortal {
    daemon: std::process::Child,
    address: String,
    _folder: tempfile::TempDir,
}

impl BusWithoutPortal {
    fn start() -> Option<Self> {
        use std::io::BufRead as _;
        let folder = tempfile::tempdir().ok()?;
        let config = folder.path().join("session.conf");
        let policy = r#"<allow send_destination="*" eavesdrop="true"/><allow eavesdrop="true"/><allow own="*"/>"#;
        let listen = format!("unix:dir={}", folder.path().display());
        std::fs::write(
            &config,
            format!(
                "<busconfig><type>session</type><listen>{listen}</listen><auth>EXTERNAL</auth>\
                 <policy context=\"default\">{policy}</policy></busconfig>"
            ),
        )
        .ok()?;
        let daemon = Command::new("dbus-daemon")
            .arg(format!("--config-file={}", config.display()))
            .args(["--nofork", "--print-address"])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::null())
            .spawn()
            .ok()?;
        // Ended on every way out from here (a daemon that prints no address included).
        let mut bus = Self {
            daemon,
            address: String::new(),
            _folder: folder,
        };
        let stdout = bus.daemon.stdout.take()?;
        std::io::BufReader::new(stdout)
            .read_line(&mut bus.address)
            .ok()?;
        bus.address = bus.address.trim().to_owned();
        (!bus.address.is_empty()).then_some(bus)
    }
}

impl Drop for BusWithoutPortal {
    fn drop(&mut self) {
        let _ = self.daemon.kill();
        let _ = self.daemon.wait();
    }
}

#[test]
fn without_a_portal_the_dialogs_return_at_once_and_the_typed_paths_work() {
    let bus = BusWithoutPortal::start();
    let mut addresses = vec![Some("unix:path=/nonexistent/specular-lab-test-bus"), None];
    match &bus {
        Some(bus) => addresses.push(Some(bus.address.as_str())),
        None => eprintln!("no dbus-daemon here: a bus without a portal is not tried"),
    }
    for address in addresses {
        let output = run_without_a_portal(address);
        for line in output.lines().filter(|l| l.contains("returned nothing in")) {
            eprintln!("bus {address:?}: {line}");
        }
    }
}

#[test]
#[ignore = "run by the test above, in a child process where no portal answers"]
fn the_real_dialog_without_a_portal_in_this_process() {
    if std::env::var_os(CHILD).is_none() {
        // Run by hand on a desktop it could show a real dialog and wait for a person.
        eprintln!("not in the child process: nothing to do");
        return;
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness();
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    // The real dialog, timed: the app's own chooser is rfd's.
    let (times, timed): (Sender<Duration>, Receiver<Duration>) = channel();
    harness.state_mut().dialogs = FileDialogs::with_chooser(Arc::new(move |request| {
        let start = Instant::now();
        let answer = native_chooser(request);
        let _ = times.send(start.elapsed());
        answer
    }));
    let took = |harness: &mut Harness<'_, SpecularApp>, button: &str| {
        harness.get_by_label(button).click();
        harness.step();
        let frames = common::until_dialog_answered(harness);
        let time = timed.recv().expect("the dialog ran");
        println!("{button} returned nothing in {time:?}; frames drawn meanwhile: {frames}");
        assert!(time < Duration::from_secs(5), "{button} took {time:?}");
    };

    // Open: nothing chosen, the hint names the typed way, which opens the file.
    let file = dir.path().join("a.toml");
    let scene = common::a_changed_scene();
    scene_file::save_scene(&file, &scene, false).expect("save");
    took(&mut harness, "Open…");
    harness.get_by_label_contains("no xdg-desktop-portal here");
    harness.get_by_label_contains("type the path and press Open");
    assert_eq!(harness.state().scene, Scene::default());
    type_into(&mut harness, "Path", &file.display().to_string());
    harness.get_by_label("Open").click();
    harness.run();
    assert_eq!(harness.state().scene, scene);

    // Save as: the typed path gets the scene being edited.
    took(&mut harness, "Save as…");
    harness.get_by_label_contains("type the path and press Save as");
    harness.state_mut().scene.light.position.x = 2.5;
    let saved = dir.path().join("b.toml");
    type_into(&mut harness, "Path", &saved.display().to_string());
    harness.get_by_label("Save as").click();
    harness.run();
    assert_eq!(read_scene(&saved), harness.state().scene);

    // Export: the folder export writes the scene at the asked size.
    harness.state_mut().files.export_size = [64, 48];
    took(&mut harness, "Export image…");
    harness.get_by_label_contains("Export to folder writes a new PNG");
    harness.get_by_label("Export to folder").click();
    harness.run();
    let png = dir.path().join("specular-lab-64x48-0001.png");
    let image = image::open(&png).expect("the exported PNG");
    assert_eq!((image.width(), image.height()), (64, 48));
    assert_eq!(
        png_scene::load_scene_from_png(&png).expect("chunk"),
        harness.state().scene
    );

    // Texture: the typed path becomes the floor's texture.
    took(&mut harness, "Choose…");
    harness.get_by_label_contains("type the texture's path into the field");
    type_into(&mut harness, "Texture", WOOD);
    assert_eq!(
        harness.state().scene.floor.texture_path,
        Some(PathBuf::from(WOOD))
    );
}

/// A chooser standing for a person at the dialog: each request is handed to the test, which
/// answers it when it likes.
struct Person {
    requests: Receiver<DialogRequest>,
    answers: Sender<Option<PathBuf>>,
}

fn with_a_person(harness: &mut Harness<'_, SpecularApp>) -> Person {
    let (request_tx, requests) = channel();
    let (answers, answer_rx) = channel::<Option<PathBuf>>();
    let answer_rx = Mutex::new(answer_rx);
    harness.state_mut().dialogs = FileDialogs::with_chooser(Arc::new(move |request| {
        request_tx.send(request.clone()).ok()?;
        answer_rx.lock().ok()?.recv().ok()?
    }));
    Person { requests, answers }
}

impl Person {
    /// Clicks `button`, checks the dialog is for `purpose` and answers it with `answer`.
    fn answer(
        &self,
        harness: &mut Harness<'_, SpecularApp>,
        button: &str,
        purpose: DialogPurpose,
        answer: Option<PathBuf>,
    ) -> DialogRequest {
        harness.get_by_label(button).click();
        harness.step();
        let request = self
            .requests
            .recv_timeout(Duration::from_secs(10))
            .expect("a dialog");
        assert_eq!(request.purpose, purpose);
        self.answers.send(answer).expect("answered");
        common::until_dialog_answered(harness);
        request
    }
}

#[test]
fn an_open_dialog_leaves_the_ui_live() {
    let mut harness = harness();
    let person = with_a_person(&mut harness);
    harness.get_by_label("Open…").click();
    harness.run();
    let request = person
        .requests
        .recv_timeout(Duration::from_secs(10))
        .expect("a dialog");
    assert_eq!(request.purpose, DialogPurpose::OpenScene);
    // While the person looks for a file, the app draws and takes input.
    assert!(harness.state().dialogs.is_open());
    harness.get_by_label("Waiting for the file dialog…");
    let model = harness.state().scene.model;
    harness.key_press(egui::Key::B);
    harness.run();
    assert_eq!(harness.state().scene.model, model.toggled());
    harness.state_mut().files.path_text = "cutoff".to_owned();
    harness.get_by_label("Open").click();
    harness.run();
    let cutoff = scene_source::resolve_scene_arg("cutoff").expect("a preset");
    assert_eq!(harness.state().scene, cutoff);
    // One dialog at a time: its buttons wait, or stop waiting for a dialog that never answers.
    let disabled = |harness: &Harness<'_, SpecularApp>| {
        harness
            .get_by_label("Save as…")
            .accesskit_node()
            .is_disabled()
    };
    assert!(disabled(&harness));
    harness.get_by_label("Stop waiting").click();
    harness.run();
    assert!(!disabled(&harness));
    assert!(!harness.state().dialogs.is_open());
    // That dialog's late answer is dropped.
    let scene = harness.state().scene.clone();
    person
        .answers
        .send(Some(PathBuf::from(WOOD)))
        .expect("answered");
    std::thread::sleep(Duration::from_millis(50));
    harness.run();
    assert_eq!(harness.state().scene, scene);
}

#[test]
fn a_chosen_file_is_opened_saved_exported_and_textured() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness();
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    let person = with_a_person(&mut harness);

    let file = dir.path().join("a.toml");
    let scene = common::a_changed_scene();
    scene_file::save_scene(&file, &scene, false).expect("save");
    person.answer(
        &mut harness,
        "Open…",
        DialogPurpose::OpenScene,
        Some(file.clone()),
    );
    assert_eq!(harness.state().scene, scene);
    assert_eq!(harness.state().files.current, Some(file.clone()));
    assert!(
        harness
            .query_by_label_contains("no xdg-desktop-portal here")
            .is_none()
    );

    // Save as onto an existing file: the dialog asked, so no second question.
    let keep = dir.path().join("keep.toml");
    std::fs::write(&keep, "# mine").expect("write");
    harness.state_mut().scene.light.position.x = -3.0;
    let request = person.answer(
        &mut harness,
        "Save as…",
        DialogPurpose::SaveSceneAs,
        Some(keep.clone()),
    );
    assert_eq!(request.file_name.as_deref(), Some("a.toml"));
    assert_eq!(request.folder.as_deref(), Some(dir.path()));
    assert_eq!(read_scene(&keep), harness.state().scene);
    assert_eq!(harness.state().files.current, Some(keep));

    harness.state_mut().files.export_size = [64, 48];
    let png = dir.path().join("chosen.png");
    let request = person.answer(
        &mut harness,
        "Export image…",
        DialogPurpose::ExportImage([64, 48]),
        Some(png.clone()),
    );
    assert_eq!(request.file_name.as_deref(), Some("specular-lab-64x48.png"));
    let image = image::open(&png).expect("the exported PNG");
    assert_eq!((image.width(), image.height()), (64, 48));
    assert_eq!(
        png_scene::load_scene_from_png(&png).expect("chunk"),
        harness.state().scene
    );

    person.answer(
        &mut harness,
        "Choose…",
        DialogPurpose::FloorTexture,
        Some(PathBuf::from(WOOD)),
    );
    assert_eq!(
        harness.state().scene.floor.texture_path,
        Some(PathBuf::from(WOOD))
    );

    // A cancel changes nothing and shows the hint.
    let before = harness.state().scene.clone();
    person.answer(&mut harness, "Open…", DialogPurpose::OpenScene, None);
    assert_eq!(harness.state().scene, before);
    harness.get_by_label_contains("type the path and press Open");
}
