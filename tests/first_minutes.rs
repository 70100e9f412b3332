//! What a new user tripped over in the first ten minutes (the trial of the "first ten minutes,
//! round two" issue), each held where the user met it, headless through `egui_kittest` at the
//! app's window size.

use crate::common;

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use specular_lab::app::SpecularApp;
use specular_lab::scene::ModelChoice;

const WINDOW: egui::Vec2 = egui::vec2(1400.0, 820.0);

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
        common::wheel(&mut harness, -7.0);
    }
    harness.run();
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
        common::wheel(&mut harness, 5.0);
    }
    harness.run();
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

fn shipped(file: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/models")
        .join(file)
}

/// Types `path` into the model files' field and loads it with `Enter`, as a user does.
fn load_with_enter(harness: &mut Harness<'_, SpecularApp>, path: &std::path::Path) {
    if harness.query_by_label("Load").is_none() {
        harness.get_by_label_contains("Model files (").click();
        harness.run();
    }
    // The field keeps the last path typed: start from an empty one.
    harness.state_mut().models.path_text.clear();
    harness.run();
    let field =
        harness.get_by_role_and_label(egui::accesskit::Role::TextInput, "WGSL, GLSL or .brdf file");
    field.focus();
    harness.run();
    harness
        .get_by_role_and_label(egui::accesskit::Role::TextInput, "WGSL, GLSL or .brdf file")
        .type_text(&path.display().to_string());
    harness.run();
    harness.key_press(egui::Key::Enter);
    harness.run();
}

/// Item 8: Ctrl+S with a scene file open wrote a screenshot and left the scene unsaved. In a
/// document app Ctrl+S saves the document; the screenshot has a key of its own, F12.
#[test]
fn ctrl_s_saves_the_open_scene_file_and_f12_saves_the_screenshot() {
    let dir = tempfile::tempdir().expect("tempdir");
    let document = dir.path().join("myscene.toml");
    let mut harness = common::app_harness(WINDOW);
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    harness.run();
    common::open_document(&mut harness, &document);
    harness.state_mut().scene.light.position.x = 0.75;
    harness.run();
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    harness.run();
    let on_disk = specular_lab::scene_io::scene_file::load_scene(&document).expect("reads");
    assert_eq!(
        on_disk,
        harness.state().scene,
        "Ctrl+S did not save the open document"
    );
    let shot = dir.path().join("specular-lab-0001.png");
    assert!(!shot.exists(), "Ctrl+S wrote a screenshot");
    harness.key_press(egui::Key::F12);
    harness.run();
    assert!(shot.exists(), "F12 wrote no screenshot");
}

/// Item 8: without a document, Ctrl+S (like Ctrl+Shift+S) opens Save as: it names one.
#[test]
fn ctrl_s_without_a_document_and_ctrl_shift_s_open_save_as() {
    use specular_lab::app::{DialogPurpose, FileDialogs};
    let asked = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
    let mut harness = common::app_harness(WINDOW);
    let record = std::sync::Arc::clone(&asked);
    harness.state_mut().dialogs = FileDialogs::with_chooser(std::sync::Arc::new(move |request| {
        if let Ok(mut asked) = record.lock() {
            asked.push(request.purpose);
        }
        None
    }));
    harness.run();
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    for _ in 0..50 {
        harness.step();
        if !harness.state().dialogs.is_open() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    harness.key_press_modifiers(
        egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
        egui::Key::S,
    );
    for _ in 0..50 {
        harness.step();
        if !harness.state().dialogs.is_open() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let asked = asked.lock().expect("the chooser's record").clone();
    assert_eq!(
        asked,
        [DialogPurpose::SaveSceneAs, DialogPurpose::SaveSceneAs],
        "Ctrl+S and Ctrl+Shift+S"
    );
}

/// Item 8: the "Model (B)" buttons stayed in side by side, did nothing visible there and
/// still changed the saved model; so did B. Both act in the single view only.
#[test]
fn the_model_buttons_and_b_act_only_in_the_single_view() {
    let mut harness = common::app_harness(WINDOW);
    harness.run();
    assert!(harness.query_by_label("Model (B)").is_some());
    harness.state_mut().scene.view.mode = specular_lab::scene::ViewMode::SideBySide;
    harness.run();
    assert!(
        harness.query_by_label("Model (B)").is_none(),
        "the model buttons show in side by side"
    );
    let model = harness.state().scene.model;
    harness.key_press(egui::Key::B);
    harness.run();
    assert_eq!(
        harness.state().scene.model,
        model,
        "B changed a hidden model"
    );
    harness.state_mut().scene.view.mode = specular_lab::scene::ViewMode::Single;
    harness.run();
    harness.key_press(egui::Key::B);
    harness.run();
    assert_ne!(harness.state().scene.model, model, "B in the single view");
}

/// Item 8: Enter in the model path field did nothing; it loads, as Load does.
#[test]
fn enter_in_the_model_path_field_loads_the_file() {
    let mut harness = common::app_harness(WINDOW);
    harness.run();
    load_with_enter(&mut harness, &shipped("ggx.wgsl"));
    assert_eq!(
        harness.state().scene.model_files.len(),
        1,
        "Enter loaded nothing"
    );
    assert!(harness.state().models.resolved()[0].is_some());
}

/// Item 3: a long model name made the Left/Right picker tall ("Right" one letter a line), and
/// two files of one `@model` name could not be told apart.
#[test]
fn pickers_keep_one_line_for_a_long_name_and_tell_two_files_of_one_name_apart() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mine = dir.path().join("myggx.wgsl");
    std::fs::copy(shipped("ggx.wgsl"), &mine).expect("copied");
    let mut harness = common::app_harness(WINDOW);
    harness.run();
    load_with_enter(&mut harness, &shipped("unsafe-phong.wgsl"));
    load_with_enter(&mut harness, &shipped("ggx.wgsl"));
    load_with_enter(&mut harness, &mine);
    assert_eq!(harness.state().scene.model_files.len(), 3);
    {
        let scene = &mut harness.state_mut().scene;
        scene.view.mode = specular_lab::scene::ViewMode::SideBySide;
        scene.view.left = ModelChoice::File(0);
        scene.view.right = ModelChoice::File(2);
    }
    harness.run();
    let line = harness.get_by_label("Left").rect().height();
    let right = harness.get_by_label("Right").rect();
    assert!(
        right.height() <= line + 1.0,
        "the Right label is {} points tall, Left {line}",
        right.height()
    );
    let picker = harness
        .get_by_role_and_label(egui::accesskit::Role::ComboBox, "Left")
        .rect();
    assert!(
        picker.height() <= 2.0 * line,
        "the picker is {} points tall",
        picker.height()
    );
    // The two GGX files are named apart wherever a choice is named (pickers, the viewport's
    // labels, legends, exports), each by its file; a name used once stays as it is.
    let resolved = harness.state().models.resolved();
    let name = |index| specular_lab::app::choice_label(ModelChoice::File(index), resolved).0;
    assert_eq!(name(1), "GGX (Trowbridge-Reitz) — ggx.wgsl");
    assert_eq!(name(2), "GGX (Trowbridge-Reitz) — myggx.wgsl");
    assert_eq!(name(0), "Phong, unsafe (for the check to find)");
}

/// Item 8: Open over unsaved changes did not ask (close does). It asks the same way: save and
/// open, open without saving, or cancel.
#[test]
fn open_over_unsaved_changes_asks_first() {
    let dir = tempfile::tempdir().expect("tempdir");
    let document = dir.path().join("myscene.toml");
    let mut harness = common::app_harness(WINDOW);
    harness.run();
    common::open_document(&mut harness, &document);
    harness.state_mut().scene.light.position.x = 0.75;
    let edited = harness.state().scene.clone();
    harness.run();
    harness.get_by_label("Scene file and export").click();
    harness.run();
    let preset = "Phong's hard cut-off at exponent 1";
    harness.get_by_label(preset).click();
    harness.run();
    assert_eq!(harness.state().scene, edited, "the Open did not wait");
    harness.get_by_label(&format!(
        "{} has changes that are not saved.",
        document.display()
    ));
    harness.get_by_label("Open cutoff?");
    // Cancel keeps the edited scene and the document as it was.
    harness.get_by_label("Cancel").click();
    harness.run();
    assert_eq!(harness.state().scene, edited);
    assert!(harness.state().files.pending_open.is_none());
    // Save and open: the document gets the edit, then the preset opens.
    harness.get_by_label(preset).click();
    harness.run();
    harness.get_by_label("Save and open").click();
    harness.run();
    let on_disk = specular_lab::scene_io::scene_file::load_scene(&document).expect("reads");
    assert_eq!(on_disk, edited, "Save and open did not save");
    let cutoff = specular_lab::scene_io::scene_source::resolve_scene_arg("cutoff").expect("preset");
    assert_eq!(harness.state().scene, cutoff, "Save and open did not open");
}

fn test_lobe(gain: f32) -> String {
    format!(
        "// @model Test lobe\n\
         // @param shininess 1..512 = 16 log\n\
         fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) -> f32 {{\n    \
             return {gain:.1} * pow(max(dot(n, h), 0.0), shininess);\n\
         }}\n"
    )
}

/// Steps `harness` until `done` holds, for at most 5 s (a file watcher's news takes a moment).
fn step_until(
    harness: &mut Harness<'_, SpecularApp>,
    what: &str,
    done: impl Fn(&SpecularApp) -> bool,
) {
    let start = std::time::Instant::now();
    while !done(harness.state()) {
        harness.step();
        std::thread::sleep(std::time::Duration::from_millis(5));
        assert!(
            start.elapsed() < std::time::Duration::from_secs(5),
            "never: {what}"
        );
    }
}

/// Item 6: a model file fixed back to its last good content kept its red error, and the
/// status line kept "loaded model file …" while the file was broken.
#[test]
fn a_model_files_error_goes_when_the_file_is_fixed_back_and_the_status_line_follows() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("lobe.wgsl");
    std::fs::write(&path, test_lobe(1.0)).expect("write");
    let mut harness = common::app_harness(WINDOW);
    harness.run();
    load_with_enter(&mut harness, &path);
    assert!(harness.state().models.resolved()[0].is_some());
    std::fs::write(&path, "// @model Test lobe\nfn specular( -> f32 {}\n").expect("write");
    step_until(&mut harness, "the broken save shows", |app| {
        app.models.error(0).is_some()
    });
    harness.run();
    let status = harness.state().message.clone().unwrap_or_default();
    assert!(
        status.contains("lobe.wgsl:2:"),
        "the status line did not follow the broken save: {status}"
    );
    // Saved back exactly as it was (the last good version's content): the error goes, in the
    // section and in the status line.
    std::fs::write(&path, test_lobe(1.0)).expect("write");
    step_until(&mut harness, "the fixed file shows", |app| {
        app.models.error(0).is_none()
    });
    harness.run();
    let section = harness
        .state()
        .models
        .message()
        .unwrap_or_default()
        .to_owned();
    assert!(
        section.starts_with("reloaded") && !section.contains("lobe.wgsl:2:"),
        "the section still says {section}"
    );
    let status = harness.state().message.clone().unwrap_or_default();
    assert!(
        status.starts_with("reloaded"),
        "the status line still says {status}"
    );
}

/// Item 6: "No file chosen…" (the hint of a dialog that returned nothing) stayed after the
/// typed path loaded the file. (Item 2 on the way: Browse… was a sliver under the scroll bar,
/// out of reach; its row wraps now.)
#[test]
fn the_no_dialog_hint_goes_once_the_typed_path_loads() {
    use specular_lab::app::DialogPurpose;
    let mut harness = common::app_harness(WINDOW);
    harness.run();
    harness.get_by_label_contains("Model files (").click();
    harness.run();
    harness.get_by_label("Browse…").click();
    harness.step();
    step_until(&mut harness, "the dialog returned", |app| {
        !app.dialogs.is_open()
    });
    harness.run();
    assert!(harness.state().dialogs.shows_hint(DialogPurpose::ModelFile));
    load_with_enter(&mut harness, &shipped("ggx.wgsl"));
    assert_eq!(harness.state().scene.model_files.len(), 1);
    assert!(
        !harness.state().dialogs.shows_hint(DialogPurpose::ModelFile),
        "the hint outlived the load"
    );
}

/// Item 6: "clamped to 10000000" stayed after undo and after loading a preset: the note goes
/// once the value is another than the one it set.
#[test]
fn a_clamp_note_goes_when_the_value_changes_another_way() {
    let mut harness = common::app_harness(WINDOW);
    harness.run();
    let field = harness.get_by_role_and_label(egui::accesskit::Role::SpinButton, "Phong shininess");
    field.focus();
    harness.run();
    for _ in 0..8 {
        harness.key_press(egui::Key::Backspace);
    }
    harness
        .get_by_role_and_label(egui::accesskit::Role::SpinButton, "Phong shininess")
        .type_text("1e9");
    harness.key_press(egui::Key::Enter);
    harness.run();
    harness.get_by_label_contains("clamped to 10000000");
    // A preset (or an undo, or a reset) sets the exponent another way.
    harness.state_mut().scene = specular_lab::scene::Scene::default();
    harness.run();
    harness.run();
    assert!(
        harness.query_by_label_contains("clamped to").is_none(),
        "the clamp note outlived its value"
    );
}

/// Item 6: the status line kept the RMSE of the previous scene.
#[test]
fn the_measured_error_goes_when_the_scene_changes() {
    let mut harness = common::app_harness(WINDOW);
    harness.run();
    harness.get_by_label("measure error").click();
    let start = std::time::Instant::now();
    while harness.query_by_label_contains("RMSE ").is_none() {
        harness.step();
        std::thread::sleep(std::time::Duration::from_millis(20));
        assert!(
            // A loaded machine's full run shares its cores with the other tests: a bound for a
            // hang, not a timing.
            start.elapsed() < std::time::Duration::from_mins(5),
            "no figure"
        );
    }
    harness.state_mut().scene.light.position.x = 0.5;
    harness.run();
    assert!(
        harness.query_by_label_contains("RMSE ").is_none(),
        "the figure of the previous scene stayed"
    );
}

/// Item 5: a small window lost the viewport (at 900×600 a 270-point strip between the two
/// fixed panels). Below a width the plots become a tab beside the viewport, which keeps at
/// least half the window.
#[test]
fn a_small_window_keeps_half_for_the_viewport_and_the_plots_as_a_tab() {
    for size in [egui::vec2(900.0, 600.0), egui::vec2(640.0, 400.0)] {
        let mut harness = common::app_harness(size);
        harness.run();
        let view = harness.state().viewport().expect("a viewport").rect();
        assert!(
            view.width() >= 0.5 * size.x,
            "at {size:?} the viewport is {} points wide",
            view.width()
        );
        assert!(harness.query_by_label("Specular falloff").is_none());
        harness.get_by_label("Plots").click();
        harness.run();
        harness.get_by_label("Specular falloff");
        harness.get_by_label("Viewport").click();
        harness.run();
        assert!(harness.query_by_label("Specular falloff").is_none());
    }
    // The app's own window keeps the plots beside the viewport, with no tabs.
    let mut harness = common::app_harness(WINDOW);
    harness.run();
    harness.get_by_label("Specular falloff");
    assert!(harness.query_by_label("Plots").is_none());
}

/// Item 4: Match fitted to its own "n" field, not the scene's Blinn-Phong exponent, its result
/// did not say what it compared, and after the light moved no "Stale" showed.
#[test]
fn match_targets_the_scenes_exponent_says_what_it_compares_and_goes_stale() {
    // Tall enough that the Match section is in sight below the model files.
    let mut harness = common::app_harness(egui::vec2(1400.0, 1500.0));
    harness.run();
    load_with_enter(&mut harness, &shipped("ggx.wgsl"));
    harness.state_mut().scene.material.blinn_phong_shininess = 64.0;
    harness.get_by_label("Match Blinn-Phong to Phong").click();
    harness.run();
    let exponent = harness.state().matching.model.exponent;
    assert!(
        (exponent - 64.0).abs() < 1e-9,
        "the fit's target is {exponent}, not the scene's 64"
    );
    harness
        .get_by_label("Fit roughness of GGX (Trowbridge-Reitz) to Blinn-Phong 64")
        .click();
    common::finished_fit(&mut harness);
    harness.get_by_label_contains("(shapes compared, peaks scaled to 1)");
    harness.get_by_label_contains("incidence ");
    assert!(harness.query_by_label_contains("Stale:").is_none());
    harness.state_mut().scene.light.position.x = 1.0;
    harness.run();
    harness.get_by_label_contains("Stale: the light, camera or floor changed since this fit");
}
