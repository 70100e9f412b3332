//! Screenshots of the first ten minutes' items 1 to 5 (issue 27), made by the app itself
//! (kittest's wgpu renderer): with `SPECULAR_LAB_SHOTS` naming a folder the test writes
//! `wheel-over-the-rails.png`, `long-texts-in-the-panel.png`, `picker-with-a-long-model-name.png` (and `-opened`),
//! `matched-ggx-beside-blinn-phong.png` and `window-at-900x600.png` there; docs/shots/ keeps them
//! as `NAME-before.png` (the code the issue was filed on) and `NAME-after.png`. Without the
//! variable they only check that all render.
//!
//! The test drives the app only through what every version of it has (clicks on labels, the
//! wheel, the model files' typed path, fields of the scene), so that the same file makes the
//! "before" shots on the old code and the "after" shots on this one.

use crate::common;
use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use specular_lab::app::SpecularApp;

fn save(image: &image::RgbaImage, name: &str) {
    if let Some(folder) = std::env::var_os("SPECULAR_LAB_SHOTS") {
        let path = std::path::Path::new(&folder).join(name);
        image.save(&path).expect("screenshot written");
        eprintln!("wrote {}", path.display());
    }
}

/// The left `width` points of `image` (1 pixel per point): the controls panel.
fn save_left(image: &image::RgbaImage, width: u32, name: &str) {
    let part = image::imageops::crop_imm(image, 0, 0, width, image.height()).to_image();
    save(&part, name);
}

/// Steps frames for about a second, so that the viewport's copy of the last change and the
/// background jobs' results are in the shot.
fn settle(harness: &mut Harness<'_, SpecularApp>) {
    for _ in 0..50 {
        harness.step();
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    harness.run();
}

/// Scrolls the widget `label` into view and clicks it.
fn click(harness: &mut Harness<'_, SpecularApp>, label: &str) {
    harness.get_by_label(label).scroll_to_me();
    harness.run();
    harness.get_by_label(label).click();
    harness.run();
}

/// Loads the shipped model file `file` by its typed path and Load, opening the section first.
fn load_model(harness: &mut Harness<'_, SpecularApp>, file: &str) {
    if harness.query_by_label("Load").is_none() {
        harness
            .get_by_label_contains("Model files (")
            .scroll_to_me();
        harness.run();
        harness.get_by_label_contains("Model files (").click();
        harness.run();
    }
    harness.state_mut().models.path_text = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/models")
        .join(file)
        .display()
        .to_string();
    click(harness, "Load");
}

/// Clicks the button `label` that starts a background job and steps until the job is done (at
/// most a minute of frames).
fn click_and_wait(harness: &mut Harness<'_, SpecularApp>, label: &str) {
    harness.get_by_label(label).scroll_to_me();
    harness.run();
    harness.get_by_label(label).click();
    for _ in 0..3000 {
        harness.step();
        std::thread::sleep(std::time::Duration::from_millis(20));
        if !harness.state().matching.model.is_running() {
            break;
        }
    }
    settle(harness);
}

#[test]
fn screenshots_of_the_first_ten_minutes_items_one_to_five() {
    let size = egui::vec2(1400.0, 820.0);
    // Item 1: three wheel notches over the Phong rail.
    let mut harness = common::app_harness(size);
    harness.run();
    let rail = harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "Phong shininess")
        .rect();
    harness.hover_at(rail.center());
    harness.run();
    for _ in 0..3 {
        harness.event(egui::Event::MouseWheel {
            unit: egui::MouseWheelUnit::Line,
            delta: egui::vec2(0.0, -1.0),
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Unknown,
            modifiers: egui::Modifiers::NONE,
        });
        harness.step();
    }
    settle(&mut harness);
    eprintln!(
        "after the wheel: Phong {}",
        harness.state().scene.material.phong_shininess
    );
    let image = harness.render().expect("renders");
    save_left(&image, 420, "wheel-over-the-rails.png");

    // Item 2: a model file's fit, its result in the panel.
    let mut harness = common::app_harness(size);
    harness.run();
    load_model(&mut harness, "ggx.wgsl");
    click(&mut harness, "Match Blinn-Phong to Phong");
    click_and_wait(
        &mut harness,
        "Fit roughness of GGX (Trowbridge-Reitz) to Blinn-Phong 32",
    );
    harness
        .get_by_label_contains("residual (peak-normalized)")
        .scroll_to_me();
    settle(&mut harness);
    let image = harness.render().expect("renders");
    save_left(&image, 420, "long-texts-in-the-panel.png");

    // Item 4: the fitted GGX beside Blinn-Phong 32 (its peak matched where the app offers it).
    if harness.query_by_label("also match the peak").is_some() {
        click(&mut harness, "also match the peak");
        click_and_wait(
            &mut harness,
            "Fit roughness of GGX (Trowbridge-Reitz) to Blinn-Phong 32",
        );
    }
    click(&mut harness, "Use");
    harness.key_press(egui::Key::Num2);
    harness.run();
    harness.state_mut().scene.view.left =
        specular_lab::scene::ModelChoice::Builtin(specular_lab::shading::Model::BlinnPhong);
    harness.state_mut().scene.view.right = specular_lab::scene::ModelChoice::File(0);
    settle(&mut harness);
    let image = harness.render().expect("renders");
    save(&image, "matched-ggx-beside-blinn-phong.png");

    // Item 5: the window at 900×600.
    let mut harness = common::app_harness(egui::vec2(900.0, 600.0));
    harness.run();
    settle(&mut harness);
    let image = harness.render().expect("renders");
    save(&image, "window-at-900x600.png");
    // Item 3: the Right picker with a long model name, opened.
    let mut harness = common::app_harness(size);
    harness.run();
    harness.key_press(egui::Key::Num2);
    harness.run();
    load_model(&mut harness, "unsafe-phong.wgsl");
    harness.get_by_label("Right").scroll_to_me();
    settle(&mut harness);
    let image = harness.render().expect("renders");
    save_left(&image, 420, "picker-with-a-long-model-name.png");
    // Opened. (On the code the issue was filed on, egui's tessellator met NaN here in a debug
    // build: the list never opened.)
    harness.get_by_label("Right").click();
    settle(&mut harness);
    let image = harness.render().expect("renders");
    save_left(&image, 420, "picker-with-a-long-model-name-opened.png");
}
