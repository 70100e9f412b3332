//! The trial of issue 16, walked through as a user does it, through the UI only (clicks, drags,
//! keys, typing): every task of its list, each in at most the steps a user expects. A step is one
//! user action: a click, a drag, a key press, or typing one value into one field. Steps are
//! counted in the input the app receives ([`StepCounter`]), not by the test's helpers.
// Typed and fitted values are compared exactly where the UI must keep what was typed.
#![allow(clippy::float_cmp)]

use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::common;
use eframe::egui;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use specular_lab::app::SpecularApp;
use specular_lab::scene::model_colors::{file_rgb, model_rgb};
use specular_lab::scene::{Scene, ViewMode};
use specular_lab::shading::Model;

// Tall enough that the open file section, the match section and its plot fit on screen.
const SIZE: egui::Vec2 = egui::vec2(1400.0, 1500.0);

/// Counts the user's steps in every input the app's context receives: a primary-button press (a
/// click or the start of a drag), a key press while no text field has the keyboard (a shortcut),
/// and a text entry (typing one value: its select-all, delete and Enter go to the focused field
/// with it and are part of it).
struct StepCounter {
    steps: Arc<AtomicUsize>,
}

impl egui::Plugin for StepCounter {
    fn debug_name(&self) -> &'static str {
        "walkthrough step counter"
    }

    fn input_hook(&mut self, ctx: &egui::Context, input: &mut egui::RawInput) {
        // The keyboard's owner as of the last frame: where these events go.
        let typing = ctx.text_edit_focused();
        let steps = input
            .events
            .iter()
            .filter(|e| match e {
                egui::Event::PointerButton {
                    button: egui::PointerButton::Primary,
                    pressed: true,
                    ..
                }
                | egui::Event::Text(_) => true,
                egui::Event::Key { pressed: true, .. } => !typing,
                _ => false,
            })
            .count();
        self.steps.fetch_add(steps, Ordering::Relaxed);
    }
}

/// The app under the trial's hands, its steps counted by a [`StepCounter`].
struct Trial {
    harness: Harness<'static, SpecularApp>,
    steps: Arc<AtomicUsize>,
}

impl Trial {
    fn new(folder: &Path) -> Self {
        Self::at_size(folder, SIZE)
    }

    fn at_size(folder: &Path, size: egui::Vec2) -> Self {
        let mut harness = common::app_harness(size);
        // Where "Export to folder" writes: set up as a user's working folder is, not a step.
        harness.state_mut().screenshot_folder = folder.to_path_buf();
        harness.run();
        let steps = Arc::new(AtomicUsize::new(0));
        harness.ctx.add_plugin(StepCounter {
            steps: Arc::clone(&steps),
        });
        Self { harness, steps }
    }

    /// Steps frames for half a second: the undoer takes a scene that has rested 0.25 s as a
    /// step, and the viewport's copy-back lands a frame or two late.
    fn settle(&mut self) {
        for _ in 0..30 {
            self.harness.step();
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        self.harness.run();
    }

    /// Scrolls the widget named `label` into view (as a user scrolls to it: no step) and clicks
    /// it.
    fn click(&mut self, label: &str) {
        self.harness.get_by_label(label).scroll_to_me();
        self.harness.run();
        self.harness.get_by_label(label).click();
        self.harness.run();
    }

    /// The rect of the widget named `label` with `role`, scrolled into view first (no step).
    fn rect_of(&mut self, role: Role, label: &str) -> egui::Rect {
        self.harness
            .get_by_role_and_label(role, label)
            .scroll_to_me();
        self.harness.run();
        self.harness.get_by_role_and_label(role, label).rect()
    }

    /// As [`Self::click`], for a button that starts a background job: one frame after the
    /// click, not a settled app (its spinner keeps it repainting).
    fn click_starting(&mut self, label: &str) {
        self.harness.get_by_label(label).scroll_to_me();
        self.harness.run();
        self.harness.get_by_label(label).click();
        self.harness.step();
    }

    fn key(&mut self, key: egui::Key) {
        self.harness.key_press(key);
        self.harness.run();
    }

    /// Types `text` over the value of the field named `label` with `role`, then Enter.
    fn type_into(&mut self, role: Role, label: &str, text: &str) {
        self.harness
            .get_by_role_and_label(role, label)
            .scroll_to_me();
        self.harness.run();
        self.harness.get_by_role_and_label(role, label).focus();
        self.harness.run();
        self.harness
            .key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
        self.harness.key_press(egui::Key::Delete);
        self.harness
            .get_by_role_and_label(role, label)
            .type_text(text);
        self.harness.key_press(egui::Key::Enter);
        self.harness.run();
    }

    /// Presses at `from`, moves to `to` and releases: one drag.
    fn drag(&mut self, from: egui::Pos2, to: egui::Pos2) {
        self.harness.drag_at(from);
        self.harness.step();
        self.harness.drop_at(to);
        self.harness.run();
    }

    /// The steps the app received since the last call.
    fn task_done(&mut self) -> usize {
        self.steps.swap(0, Ordering::Relaxed)
    }

    fn scene(&self) -> &Scene {
        &self.harness.state().scene
    }
}

/// 1. Find the cut-off: the preset of Phong's cut-off, then side by side (key 2).
fn find_the_cut_off(trial: &mut Trial) {
    trial.click("Scene file and export");
    trial.click("Phong's hard cut-off at exponent 1");
    trial.key(egui::Key::Num2);
    assert_eq!(trial.scene().material.phong_shininess, 1.0);
    assert_eq!(trial.scene().view.mode, ViewMode::SideBySide);
}

/// 2. Match Blinn-Phong to Phong 16 and apply it.
fn match_and_apply(trial: &mut Trial) {
    trial.type_into(Role::SpinButton, "Phong shininess", "16");
    assert_eq!(trial.scene().material.phong_shininess, 16.0);
    trial.click("Match Blinn-Phong to Phong");
    trial.click("Match: plane of incidence");
    trial.click("Use the fitted exponent");
    let blinn = trial.scene().material.blinn_phong_shininess;
    // The README's figure: the plane-of-incidence fit of Phong 16 is Blinn-Phong 65.1 (4.07×);
    // the fit is deterministic, so its third figure is held.
    assert!((blinn - 65.1).abs() < 0.1, "fitted Blinn-Phong {blinn}");
}

/// 3. Move the light below the floor and read why the plots are empty: a press at the left end
///    of the light y slider (-2). The explanation shows at least `places` times.
fn light_below_the_floor(trial: &mut Trial, places: usize) {
    let slider = trial.rect_of(Role::Slider, "light y");
    let left = slider.left_center() + egui::vec2(1.0, 0.0);
    trial.drag(left, left);
    assert!(trial.scene().light.position.y < trial.scene().floor.height);
    let why = trial
        .harness
        .get_all_by_label_contains("The light is at or below the floor")
        .count();
    assert!(why >= places, "the explanation shows {why} times");
}

/// 4. Inspect a point and see it marked (side by side: in both halves).
fn inspect_a_point(trial: &mut Trial) {
    let rect = trial.harness.state().viewport().expect("viewport").rect();
    let at = rect.center() + egui::vec2(-0.25 * rect.width(), 0.3 * rect.height());
    trial.drag(at, at);
    assert!(
        trial.harness.state().inspector.point.is_some(),
        "a point picked"
    );
    let marks = common::viewport_marker_centres(trial.harness.output()).len();
    assert_eq!(marks, 2, "marks drawn");
}

/// 5. Export a labelled 1920×1080 side by side (labels are on by default), the halves' names
///    in the colours `label_rgb` (left, right).
fn export_labelled(trial: &mut Trial, folder: &Path, label_rgb: [[u8; 3]; 2]) {
    trial.type_into(Role::SpinButton, "Export size", "1920");
    trial.type_into(Role::SpinButton, "×", "1080");
    trial.click("Export to folder");
    let exported: Vec<_> = std::fs::read_dir(folder)
        .expect("folder")
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
        .collect();
    assert_eq!(exported.len(), 1, "{exported:?}");
    let image = image::open(&exported[0]).expect("png").into_rgba8();
    assert_eq!(image.dimensions(), (1920, 1080));
    // The divider: a black line down the middle (the clear colour is 0.1 grey, the floor is
    // lit wood: neither is black).
    assert!(
        (0..1080).all(|y| image.get_pixel(960, y).0 == [0, 0, 0, 255]),
        "no divider at the middle"
    );
    // Each half's name at its top left, in its model's colour.
    for ([r, g, b], x0) in [(label_rgb[0], 0), (label_rgb[1], 960)] {
        let inked = (0..108)
            .flat_map(|y| (x0..x0 + 400).map(move |x| (x, y)))
            .filter(|&(x, y)| image.get_pixel(x, y).0 == [r, g, b, 255])
            .count();
        assert!(inked > 50, "at x {x0}: {inked} label pixels in its colour");
    }
}

/// 7. Undo a slider change: drag light x, then Ctrl+Z.
fn undo_a_slider_change(trial: &mut Trial) {
    trial.settle();
    let x = trial.scene().light.position.x;
    let slider = trial.rect_of(Role::Slider, "light x");
    trial.drag(slider.center(), slider.center() + egui::vec2(40.0, 0.0));
    assert!(trial.scene().light.position.x > x);
    trial.settle();
    trial
        .harness
        .key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    trial.harness.run();
    assert_eq!(trial.scene().light.position.x, x, "undone");
}

#[test]
fn the_trials_task_list_works_in_the_steps_a_user_expects() {
    let folder = tempfile::tempdir().expect("tempdir");
    let mut trial = Trial::new(folder.path());
    // Each task with the most steps a user expects it to take.
    let mut report = Vec::new();
    find_the_cut_off(&mut trial);
    report.push(("find the cut-off", trial.task_done(), 3));
    match_and_apply(&mut trial);
    report.push((
        "match Blinn-Phong to Phong 16 and apply",
        trial.task_done(),
        4,
    ));
    // The viewport says it, and so do the floor profile and the polar plot.
    light_below_the_floor(&mut trial, 3);
    report.push(("light below the floor, read why", trial.task_done(), 1));
    trial.click("Reset");
    trial.task_done();
    trial.settle();
    inspect_a_point(&mut trial);
    report.push(("inspect a point and see it marked", trial.task_done(), 1));
    let chapter_pair = [model_rgb(Model::Phong), model_rgb(Model::BlinnPhong)];
    export_labelled(&mut trial, folder.path(), chapter_pair);
    report.push((
        "export a labelled 1920×1080 side by side",
        trial.task_done(),
        3,
    ));
    // 6. Save, reset, reopen (from the Recent list).
    let saved = folder.path().join("trial.toml");
    trial.type_into(Role::TextInput, "Path", &saved.display().to_string());
    trial.click("Save as");
    assert!(saved.is_file(), "saved");
    let before_reset = trial.scene().clone();
    report.push(("save", trial.task_done(), 2));
    trial.click("Reset scene");
    assert_eq!(trial.scene(), &Scene::default());
    report.push(("reset", trial.task_done(), 1));
    trial.click(&saved.display().to_string());
    // The reset scene differs from the open document: the Open asks before it drops that.
    trial.click("Open without saving");
    assert_eq!(trial.scene(), &before_reset, "reopened as saved");
    report.push(("reopen", trial.task_done(), 2));
    undo_a_slider_change(&mut trial);
    report.push(("undo a slider change", trial.task_done(), 2));
    for (task, steps, expected) in &report {
        eprintln!("{task}: {steps} steps (at most {expected})");
    }
    for (task, steps, expected) in report {
        assert!(
            steps <= expected,
            "{task}: {steps} steps, expected at most {expected}"
        );
    }
}

/// The texts of the last frame that show a number but are cut off: past the controls panel's
/// edge (past its content's margin) when they are in the panel, past the window's edge
/// otherwise. Read through the accessibility tree, as a screen reader finds them: every run of
/// text (a label's rows, the plots' legends) and every button, check box and radio button.
fn cut_numbers(harness: &Harness<'_, SpecularApp>) -> Vec<String> {
    // The panel's content ends at its frame's inner margin (8 points) and separator (1): past
    // that a text is clipped. (Its scroll bar floats over the content's last points, thin
    // until hovered, as egui's scroll bars do.)
    const MARGIN: f32 = 9.0;
    // The panel's resize handle runs down its edge, from the top to the status line.
    let panel = harness.get_by_label("Resize panel").rect();
    let window = harness.ctx.content_rect();
    harness
        .query_all_by(|node| {
            matches!(
                node.role(),
                Role::TextRun | Role::Button | Role::CheckBox | Role::RadioButton
            )
        })
        .filter_map(|node| {
            let ak = node.accesskit_node();
            // A text field's content scrolls inside the field: that is not a cut.
            if std::iter::successors(ak.parent(), egui_kittest::kittest::AccessKitNode::parent)
                .any(|p| p.role() == Role::TextInput)
            {
                return None;
            }
            let text = ak.label().or_else(|| ak.value())?;
            if !text.chars().any(|c| c.is_ascii_digit()) || ak.bounding_box().is_none() {
                return None;
            }
            let rect = node.rect();
            let in_panel = rect.min.x < panel.center().x && rect.center().y < panel.max.y;
            let limit = if in_panel {
                panel.center().x - MARGIN
            } else {
                window.max.x
            };
            (rect.max.x > limit + 0.5)
                .then(|| format!("{text:?} ends at x = {:.1}, past {limit:.1}", rect.max.x))
        })
        .collect()
}

/// Checks that no number is cut after `task`.
fn assert_no_cut_number(trial: &Trial, task: &str) {
    let cut = cut_numbers(&trial.harness);
    assert!(cut.is_empty(), "after {task}: {cut:#?}");
}

/// Loads the shipped GGX model file by typing its path and Enter.
fn load_a_model_file(trial: &mut Trial) {
    trial.click(&format!(
        "Model files (0 of {})",
        specular_lab::scene::MAX_MODEL_FILES
    ));
    let ggx = common::shipped_model("ggx.wgsl");
    trial.type_into(
        Role::TextInput,
        "WGSL, GLSL or .brdf file",
        &ggx.display().to_string(),
    );
    assert_eq!(trial.scene().model_files.len(), 1, "loaded");
}

/// Fits the GGX file's roughness to the scene's Blinn-Phong and uses it.
fn fit_the_model_file(trial: &mut Trial) {
    let n = trial.scene().material.blinn_phong_shininess;
    let button = format!("Fit roughness of GGX (Trowbridge-Reitz) to Blinn-Phong {n}");
    trial.click_starting(&button);
    let fit = common::finished_fit(&mut trial.harness);
    trial.click("Use");
    let used = trial.scene().model_files[0]
        .params
        .get("roughness")
        .copied();
    assert_eq!(used, Some(fit.fit.value));
}

/// Checks the model file in the Model check window.
fn check_the_model_file(trial: &mut Trial) {
    trial.click_starting("Check…");
    common::run_until(&mut trial.harness, "the model check", |app| {
        app.model_check.outcome().is_some()
    });
    // Read, then closed: at the smallest window it covers the panel.
    trial
        .harness
        .get_by_role_and_label(Role::Window, "Model check")
        .get_by_label("Close window")
        .click();
    trial.harness.run();
}

/// Shows the model file on the right of side by side.
fn compare_side_by_side(trial: &mut Trial) {
    trial.key(egui::Key::Num2);
    trial.click("Right");
    trial.click("GGX (Trowbridge-Reitz)");
    assert_eq!(
        trial.scene().view.right,
        specular_lab::scene::ModelChoice::File(0)
    );
}

/// The ten tasks of issue 27's trial at `size` (with the controls panel dragged to its
/// narrowest first, if `narrowest_panel`), a number cut by no label after any of them.
fn the_ten_tasks_at(size: egui::Vec2, narrowest_panel: bool) {
    let folder = tempfile::tempdir().expect("tempdir");
    let mut trial = Trial::at_size(folder.path(), size);
    if narrowest_panel {
        let edge = trial.harness.state().layout.controls_width;
        let y = 0.5 * size.y;
        common::drag(&mut trial.harness, egui::pos2(edge, y), egui::pos2(0.0, y));
        let width = trial.harness.state().layout.controls_width;
        assert!(width < edge, "the panel stayed {width} points wide");
        trial.task_done();
    }
    assert_no_cut_number(&trial, "the start");
    find_the_cut_off(&mut trial);
    assert_no_cut_number(&trial, "1. show the cut-off");
    match_and_apply(&mut trial);
    assert_no_cut_number(&trial, "2. match and apply");
    // In a narrow window the plots are a tab: the viewport says it.
    light_below_the_floor(&mut trial, 1);
    assert_no_cut_number(&trial, "3. the light below the floor");
    trial.click("Reset");
    trial.settle();
    inspect_a_point(&mut trial);
    assert_no_cut_number(&trial, "4. inspect a point");
    load_a_model_file(&mut trial);
    assert_no_cut_number(&trial, "5. load a model file");
    fit_the_model_file(&mut trial);
    assert_no_cut_number(&trial, "6. fit the model file");
    check_the_model_file(&mut trial);
    assert_no_cut_number(&trial, "7. check the model file");
    compare_side_by_side(&mut trial);
    assert_no_cut_number(&trial, "8. compare side by side");
    undo_a_slider_change(&mut trial);
    assert_no_cut_number(&trial, "9. undo a slider change");
    // Phong on the left, the model file on the right.
    let pair = [model_rgb(Model::Phong), file_rgb(0)];
    export_labelled(&mut trial, folder.path(), pair);
    assert_no_cut_number(&trial, "10. export a labelled side by side");
    // And the rest of the panel: the material opened, the wipe and difference views' sliders.
    trial.click("Material");
    assert_no_cut_number(&trial, "opening Material");
    for (key, view) in [(egui::Key::Num3, "wipe"), (egui::Key::Num4, "difference")] {
        trial.key(key);
        assert_no_cut_number(&trial, view);
    }
}

#[test]
fn the_ten_tasks_at_1400x820_cut_no_number() {
    the_ten_tasks_at(egui::vec2(1400.0, 820.0), false);
}

#[test]
fn the_ten_tasks_at_the_minimum_window_size_cut_no_number() {
    // The window's minimum (main.rs), with the controls panel dragged to its narrowest.
    the_ten_tasks_at(egui::vec2(900.0, 560.0), true);
}
