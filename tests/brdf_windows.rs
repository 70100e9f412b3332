//! The BRDF slice and Albedo windows as a user meets them: opened from the panel's window
//! buttons, each says what it shows, computes in the background and follows the shininess, the
//! slice reads θh/θd under the pointer and a model's difference with itself is 0, and each
//! exports a PNG and a CSV into the working folder.

use std::path::Path;

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use specular_lab::analysis::slice::slice_caption;
use specular_lab::app::SpecularApp;
use specular_lab::experiments::albedo_curve::{ALBEDO_CAPTION, FACTOR_AS_BRDF};
use specular_lab::scene::{ModelChoice, ViewMode};
use specular_lab::shading::Model;

use crate::common;

fn harness() -> Harness<'static, SpecularApp> {
    common::app_harness(egui::vec2(1400.0, 900.0))
}

/// The slice window's panels' values, once its job is done.
fn slice_values(app: &SpecularApp) -> Vec<Vec<f64>> {
    let result = app
        .brdf_slice
        .result()
        .expect("a result")
        .as_ref()
        .expect("computed");
    result
        .panels
        .iter()
        .map(|p| p.slice.values.clone())
        .collect()
}

fn slice_done(app: &SpecularApp) -> bool {
    !app.brdf_slice.is_running() && app.brdf_slice.result().is_some()
}

#[test]
fn the_slice_window_opens_follows_the_shininess_and_reads_the_hovered_sample() {
    let mut harness = harness();
    harness.run();
    harness.get_by_label("BRDF slice…").click();
    harness.step();
    harness.step();
    assert!(harness.state().brdf_slice.open);
    common::run_until(&mut harness, "the slice", slice_done);
    harness.get_by_label(&slice_caption(90.0));
    let took = harness
        .state()
        .brdf_slice
        .result()
        .and_then(|r| r.as_ref().ok())
        .map(|r| r.took)
        .expect("computed");
    eprintln!(
        "256×256 slice of Phong (f64 mirror) in the background: {:.3} s",
        took.as_secs_f64()
    );
    let before_key = harness.state().brdf_slice.result_key().cloned();
    let before = slice_values(harness.state());
    // An unchanged frame starts nothing.
    let runs = harness.state().brdf_slice.runs();
    for _ in 0..3 {
        harness.step();
    }
    assert_eq!(harness.state().brdf_slice.runs(), runs, "nothing changed");

    harness.state_mut().scene.material.phong_shininess = 64.0;
    common::run_until(&mut harness, "the new slice", |app| {
        slice_done(app) && app.brdf_slice.result_key() != before_key.as_ref()
    });
    let after = slice_values(harness.state());
    assert_ne!(before, after, "a new exponent, new values");

    // The pointer over the middle of the image reads θh ≈ θd ≈ 45°, and each value there.
    let frame = *egui_plot::PlotMemory::load(&harness.ctx, specular_lab::app::slice_plot_id(0))
        .expect("the slice was shown")
        .transform()
        .frame();
    harness.hover_at(frame.center());
    harness.run();
    let readout = harness
        .query_all_by_label_contains("θh 4")
        .filter_map(|n| n.accesskit_node().value())
        .find(|l| l.contains("θd 4") && l.contains("Phong 64"))
        .expect("the readout of the hovered sample");
    assert!(readout.starts_with("θh 4"), "{readout}");
    // At θh = θd = 45°, φd = 90°, Phong's R·V is sin² θd + cos² θd cos 2θh = 1/2.
    assert!(readout.contains("e-20"), "0.5^64 ≈ 5.4e-20: {readout}");
    common::mask_live_text(&mut harness);
    harness.snapshot("brdf_slice_window");
}

#[test]
fn a_difference_slice_of_a_model_with_itself_is_zero() {
    let mut harness = harness();
    let app = harness.state_mut();
    app.scene.view.mode = ViewMode::Difference;
    app.scene.view.left = ModelChoice::Builtin(Model::Phong);
    app.scene.view.right = ModelChoice::Builtin(Model::Phong);
    app.brdf_slice.open = true;
    harness.step();
    common::run_until(&mut harness, "the slices", slice_done);
    let values = slice_values(harness.state());
    assert_eq!(values.len(), 3, "left, right and their difference");
    assert!(values[0].iter().any(|v| *v > 0.5), "the lobe is there");
    assert!(
        values[2].iter().all(|v| v.abs() < f64::EPSILON),
        "left − left is 0"
    );
    // Phong | Blinn-Phong differ.
    harness.state_mut().scene.view.right = ModelChoice::Builtin(Model::BlinnPhong);
    common::run_until(&mut harness, "the pair", |app| {
        slice_done(app)
            && app
                .brdf_slice
                .result()
                .and_then(|r| r.as_ref().ok())
                .is_some_and(|r| r.panels[1].title.starts_with("Blinn-Phong"))
    });
    let values = slice_values(harness.state());
    assert!(values[2].iter().any(|v| v.abs() > 0.1));
    harness.get_by_label("difference: left − right");
    // A picked floor point is marked at its own θh, the inspector's angle between N and H.
    let height = f64::from(harness.state().scene.floor.height);
    harness.state_mut().inspector.point = Some(glam::DVec3::new(0.5, height, 1.0));
    harness.run();
    let inspection = harness
        .state()
        .inspector
        .inspection(&harness.state().scene)
        .expect("inspected");
    let marked = format!(
        "the inspected floor point, θh {:.1}°",
        inspection.theta_h_deg
    );
    assert!(
        harness
            .query_all_by_label_contains(&marked)
            .next()
            .is_some(),
        "{marked}"
    );
    common::mask_live_text(&mut harness);
    harness.snapshot("brdf_slice_difference");
}

#[test]
fn a_model_file_slices_on_the_gpu_in_the_background() {
    let mut harness = harness();
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models/phong.wgsl");
    let app = harness.state_mut();
    app.models.add(&path, &mut app.scene).expect("loads");
    app.scene.shown_model_file = Some(0);
    app.brdf_slice.open = true;
    harness.step();
    common::run_until(&mut harness, "the file's slice", slice_done);
    let result = harness
        .state()
        .brdf_slice
        .result()
        .cloned()
        .expect("a result")
        .expect("computed");
    eprintln!(
        "256×256 slice of phong.wgsl (GPU f32) in the background: {:.3} s",
        result.took.as_secs_f64()
    );
    assert!(
        result.panels[0].title.contains("GPU f32"),
        "{}",
        result.panels[0].title
    );
    assert!(result.panels[0].slice.max > 0.9);
}

fn albedo_done(app: &SpecularApp) -> bool {
    !app.albedo.is_running() && app.albedo.result().is_some()
}

#[test]
fn the_albedo_window_opens_labels_a_factor_and_follows_the_shininess() {
    let mut harness = harness();
    harness.run();
    harness.get_by_label("Albedo…").click();
    harness.step();
    harness.step();
    assert!(harness.state().albedo.open);
    common::run_until(&mut harness, "the albedo", albedo_done);
    harness.get_by_label(ALBEDO_CAPTION);
    let curve = |app: &SpecularApp| {
        app.albedo
            .result()
            .expect("a result")
            .as_ref()
            .expect("computed")
            .curves[0]
            .curve
            .clone()
    };
    let before = curve(harness.state());
    assert!(before.label.ends_with(FACTOR_AS_BRDF), "{}", before.label);
    assert!(
        harness
            .query_all_by_label_contains(FACTOR_AS_BRDF)
            .next()
            .is_some(),
        "the legend says so"
    );
    harness.get_by_label("1: all the energy returned");
    let took = harness
        .state()
        .albedo
        .result()
        .and_then(|r| r.as_ref().ok())
        .map(|r| r.took)
        .expect("computed");
    eprintln!(
        "albedo 0°–89° of Phong (f64 mirror): {:.3} s",
        took.as_secs_f64()
    );
    let before_key = harness.state().albedo.result_key().cloned();
    harness.state_mut().scene.material.phong_shininess = 64.0;
    common::run_until(&mut harness, "the new albedo", |app| {
        albedo_done(app) && app.albedo.result_key() != before_key.as_ref()
    });
    let after = curve(harness.state());
    assert!(
        after.estimates[0].value < before.estimates[0].value,
        "a narrower factor returns less: {} then {}",
        before.estimates[0].value,
        after.estimates[0].value
    );
    common::mask_live_text(&mut harness);
    harness.snapshot("albedo_window");
}

/// The files in `folder` whose names start with `stem`.
fn exported(folder: &Path, stem: &str) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(folder)
        .expect("read the folder")
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|n| n.starts_with(stem))
        .collect();
    names.sort();
    names
}

#[test]
fn each_window_exports_a_png_and_a_csv() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness();
    let app = harness.state_mut();
    app.screenshot_folder = dir.path().to_path_buf();
    app.scene.view.mode = ViewMode::SideBySide;
    app.brdf_slice.open = true;
    app.albedo.open = true;
    harness.step();
    common::run_until(&mut harness, "both views", |app| {
        slice_done(app) && albedo_done(app)
    });
    // One window at a time: they may overlap.
    harness.state_mut().albedo.open = false;
    harness.run();
    harness.get_by_label("Export PNG + CSV").click();
    harness.run();
    harness.state_mut().brdf_slice.open = false;
    harness.state_mut().albedo.open = true;
    harness.run();
    harness.get_by_label("Export PNG + CSV").click();
    harness.run();
    for stem in [
        specular_lab::app::SLICE_EXPORT,
        specular_lab::app::ALBEDO_EXPORT,
    ] {
        let names = exported(dir.path(), stem);
        assert_eq!(names.len(), 2, "{stem}: {names:?}");
        let has = |n: &&String, ext: &str| Path::new(n.as_str()).extension() == Some(ext.as_ref());
        let png = names.iter().find(|n| has(n, "png")).expect("a PNG");
        let csv = names.iter().find(|n| has(n, "csv")).expect("a CSV");
        let image = image::open(dir.path().join(png)).expect("decodes");
        assert!(image.width() >= 480 && image.height() >= 320);
        let text = std::fs::read_to_string(dir.path().join(csv)).expect("reads");
        let header = text.lines().next().expect("a header");
        eprintln!("{csv}: {header}");
        if stem == specular_lab::app::SLICE_EXPORT {
            assert!(
                header.starts_with("theta_h_deg,theta_d_deg,phi_d_deg,"),
                "{header}"
            );
            // Phong, Blinn-Phong and their difference, a row per sample.
            assert_eq!(header.split(',').count(), 6, "{header}");
            assert_eq!(text.lines().count(), 1 + 256 * 256);
        } else {
            // The labels hold a comma: quoted.
            assert!(
                header.starts_with("incidence_deg,\"albedo (Phong 8, factor taken as a BRDF)\""),
                "{header}"
            );
            assert_eq!(text.lines().count(), 1 + 90);
        }
    }
    let status = harness.state().message.clone().unwrap_or_default();
    assert!(status.starts_with("saved "), "{status}");
}
