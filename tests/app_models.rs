//! Model files in the app: loading by typed path and by drop, the picker, the parameters'
//! sliders, four at most, errors naming `file:line:col`, scenes that keep them, pairs in side by
//! side, hot reload of a file changed on disk, a shown file's GPU curves in the plots, and the
//! difference view of a model file against a built-in model.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use specular_lab::app::SpecularApp;
use specular_lab::scene::{ModelChoice, ViewMode};
use specular_lab::shading::Model;

use crate::common;

/// A lobe with one parameter, its value scaled by `gain`.
fn lobe(gain: f32) -> String {
    format!(
        "// @model Test lobe\n\
         // @param shininess 1..512 = 16 log\n\
         fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) -> f32 {{\n    \
             return {gain:.1} * pow(max(dot(n, h), 0.0), shininess);\n\
         }}\n"
    )
}

fn write_lobe(dir: &Path, name: &str, gain: f32) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, lobe(gain)).expect("write the model file");
    path
}

/// The app tall enough that the whole controls panel is in sight.
fn harness() -> Harness<'static, SpecularApp> {
    common::app_harness(egui::vec2(1400.0, 1500.0))
}

#[test]
fn a_typed_model_file_joins_the_picker_and_its_slider_changes_the_view() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = write_lobe(dir.path(), "lobe.wgsl", 1.0);
    let mut harness = harness();
    let before = common::settled_frame(&mut harness);
    common::load_model_typed(&mut harness, &path);
    let scene = &harness.state().scene;
    assert_eq!(scene.model_files.len(), 1);
    assert_eq!(scene.shown_model_file, Some(0));
    // The picker names it by its @model line, and its parameter is a slider.
    harness.get_by_label("Test lobe");
    assert!(
        harness
            .query_all_by_label_contains("Test lobe: shininess")
            .next()
            .is_some()
    );
    let custom = common::settled_frame(&mut harness);
    assert_ne!(before, custom, "the model file shades the floor");
    // The slider's value lives in the scene; a new value shows in the viewport.
    common::set_first_file_param(&mut harness, "shininess", 200.0);
    let sharper = common::settled_frame(&mut harness);
    assert_ne!(custom, sharper, "the parameter changes the view");
    // Back to a built-in model: the slider goes (no shown model uses it).
    harness
        .query_all_by_label("Phong")
        .next()
        .expect("the picker's Phong")
        .click();
    harness.run();
    assert!(
        harness
            .query_by_label_contains("Test lobe: shininess")
            .is_none()
    );
}

#[test]
fn a_dropped_model_file_loads_and_a_fifth_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness();
    let first = write_lobe(dir.path(), "a.wgsl", 1.0);
    common::drop_first_model_file(&mut harness, &first);
    for name in ["b.wgsl", "c.wgsl", "d.wgsl"] {
        common::load_model_typed(&mut harness, &write_lobe(dir.path(), name, 1.0));
    }
    assert_eq!(harness.state().scene.model_files.len(), 4);
    common::load_model_typed(&mut harness, &write_lobe(dir.path(), "e.wgsl", 1.0));
    assert_eq!(
        harness.state().scene.model_files.len(),
        4,
        "a fifth is refused"
    );
    let message = harness.state().message.clone().unwrap_or_default();
    assert!(message.contains("at most 4"), "{message}");
    // Each can be removed.
    harness
        .query_all_by_label("Remove")
        .next()
        .expect("a Remove button")
        .click();
    harness.run();
    assert_eq!(harness.state().scene.model_files.len(), 3);
}

#[test]
fn a_bad_model_file_is_refused_with_its_place() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("bad.wgsl");
    std::fs::write(
        &path,
        "// @model Bad\nfn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>) -> f32 {\n    return nh;\n}\n",
    )
    .expect("write");
    let mut harness = harness();
    common::load_model_typed(&mut harness, &path);
    assert!(harness.state().scene.model_files.is_empty());
    let message = harness.state().message.clone().unwrap_or_default();
    let place = format!("{}:3:12:", path.display());
    assert!(message.contains(&place), "{message}");
    assert!(harness.query_all_by_label_contains(&place).next().is_some());
}

#[test]
fn a_saved_scene_reopens_with_its_model_files_and_values() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = write_lobe(dir.path(), "lobe.wgsl", 1.0);
    let mut harness = harness();
    common::load_model_typed(&mut harness, &path);
    {
        let scene = &mut harness.state_mut().scene;
        scene.model_files[0]
            .params
            .insert("shininess".to_owned(), 77.0);
    }
    let saved = harness.state().scene.clone();
    let file = dir.path().join("s.toml");
    let app = harness.state_mut();
    app.files.save(&file, &saved, false).expect("saves");
    let text = std::fs::read_to_string(&file).expect("reads");
    assert!(text.contains("path = \"lobe.wgsl\""), "{text}");
    let mut fresh = self::harness();
    let app = fresh.state_mut();
    app.files
        .open(&file.display().to_string(), &mut app.scene)
        .expect("opens");
    fresh.run();
    let reopened = &fresh.state().scene;
    assert_eq!(reopened.model_files.len(), 1);
    assert_eq!(reopened.model_files[0].params.get("shininess"), Some(&77.0));
    assert_eq!(reopened.shown_model_file, Some(0));
    fresh.get_by_label("Test lobe");
}

#[test]
fn side_by_side_shows_the_chosen_pair() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = write_lobe(dir.path(), "lobe.wgsl", 3.0);
    let mut harness = harness();
    harness.state_mut().scene.view.mode = ViewMode::SideBySide;
    let default_pair = common::settled_frame(&mut harness);
    common::load_model_typed(&mut harness, &path);
    // Loaded in side by side, it shows on the right.
    assert_eq!(harness.state().scene.view.right, ModelChoice::File(0));
    // The left: picked in its list.
    harness.get_by_label("Left").click();
    harness.run();
    harness.get_by_label("Test lobe").click();
    harness.run();
    let view = harness.state().scene.view.clone();
    assert_eq!(view.left, ModelChoice::File(0));
    // Right back to Blinn-Phong, then the left half differs from Phong's, the right is the same.
    harness.state_mut().scene.view.right = ModelChoice::Builtin(Model::BlinnPhong);
    let pair = common::settled_frame(&mut harness);
    let half = pair.width() / 2;
    let differs = |x0: u32, x1: u32| {
        (x0..x1).any(|x| {
            (0..pair.height()).any(|y| pair.get_pixel(x, y) != default_pair.get_pixel(x, y))
        })
    };
    assert!(differs(0, half), "the left shows the model file");
    assert!(
        !differs(half + 2, pair.width()),
        "the right is still Blinn-Phong"
    );
}

#[test]
fn a_saved_change_reloads_within_half_a_second_and_a_broken_save_keeps_the_last_good() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = write_lobe(dir.path(), "lobe.wgsl", 1.0);
    // A small window: each step's UI render is part of the figure.
    let mut harness = common::app_harness(egui::vec2(900.0, 600.0));
    let app = harness.state_mut();
    app.models.add(&path, &mut app.scene).expect("loads");
    let before = common::settled_frame(&mut harness);
    // An editor's save: the new text written beside it and renamed over it.
    let saved = Instant::now();
    let temporary = dir.path().join(".lobe.wgsl.swp");
    std::fs::write(&temporary, lobe(4.0)).expect("write");
    std::fs::rename(&temporary, &path).expect("rename");
    let (latency, steps) = common::until_viewport_changes(&mut harness, &before, saved);
    println!(
        "model file reload: viewport changed {:.0} ms after the save ({steps} frames)",
        latency.as_secs_f64() * 1000.0
    );
    assert!(latency < Duration::from_millis(500), "{latency:?}");
    let good = common::settled_frame(&mut harness);
    // A broken save: the message names the place, the last good version stays on screen.
    std::fs::write(&path, "// @model Test lobe\nfn specular( -> f32 {}\n").expect("write");
    let error = common::until_model_error(&mut harness, 0);
    assert!(error.contains("lobe.wgsl:2:"), "{error}");
    assert_eq!(
        harness
            .state()
            .models
            .error(0)
            .map(|e| e.contains("lobe.wgsl:2:")),
        Some(true)
    );
    assert_eq!(
        common::settled_frame(&mut harness),
        good,
        "the last good version stays"
    );
}

#[test]
fn a_shown_model_file_is_plotted_from_the_gpu_on_the_built_in_curve() {
    let mut harness = harness();
    common::load_model_typed(&mut harness, &common::shipped_model("phong.wgsl"));
    let curves = common::settled_model_curves(&mut harness);
    let name = "Phong (model file) (GPU f32)";
    // Its legend row in each of the three plots.
    assert_eq!(harness.query_all_by_label(name).count(), 3);
    let app = harness.state_mut();
    assert_eq!(app.scene.shown_model_file, Some(0));
    let scene = app.scene.clone();
    let viewport = app.gpu.viewport.as_mut().expect("a viewport");
    let evaluations = viewport.model_curve_evaluations();
    // The plots' own curves, kept: asking again does no GPU work.
    let again = common::settled_model_curves(&mut harness);
    assert_eq!(again, curves);
    let viewport = harness.state().viewport().expect("a viewport");
    assert_eq!(viewport.model_curve_evaluations(), evaluations);
    let [file] = curves.as_slice() else {
        panic!("one shown model file's curves: {curves:?}");
    };
    assert_eq!(file.name, name);
    assert!(file.error.is_none(), "{:?}", file.error);
    let n = scene.model_files[0].params["shininess"];
    assert!(file.falloff.points.len() > 1000);
    let worst = file
        .falloff
        .points
        .iter()
        .map(|&[alpha, y]| {
            let builtin = specular_lab::analysis::falloff::angular_value(
                Model::Phong,
                alpha,
                n,
                scene.material.normalized,
            );
            (y - builtin).abs()
        })
        .fold(0.0, f64::max);
    println!("plotted phong.wgsl falloff vs built-in Phong (n {n}): max |Δ| = {worst:.3e}");
    assert!(worst <= 1.0 / 1024.0, "max deviation {worst}");
    assert!(!file.profile.points.is_empty() && !file.polar.is_empty());
    // Frames with nothing changed evaluate nothing.
    for _ in 0..3 {
        harness.step();
    }
    let viewport = harness.state().viewport().expect("a viewport");
    assert_eq!(viewport.model_curve_evaluations(), evaluations);
}

#[test]
fn the_difference_of_phong_wgsl_and_built_in_phong_is_black_on_the_floor() {
    let mut harness = harness();
    common::load_model_typed(&mut harness, &common::shipped_model("phong.wgsl"));
    common::show_file_against_builtin_phong(&mut harness);
    let image = common::settled_frame(&mut harness);
    let floor = common::floor_brightness(&image);
    let brightest = floor.iter().copied().max().unwrap_or(0);
    println!(
        "difference phong.wgsl − built-in Phong: {} floor pixels, brightest {brightest}",
        floor.len()
    );
    assert!(
        floor.len() > image.pixels().len() / 4,
        "{} floor pixels",
        floor.len()
    );
    assert!(brightest <= 1, "brightest floor pixel {brightest}");
    // An export of the view (the same renderer, offscreen) is the same heat map.
    let app = harness.state_mut();
    let scene = app.scene.clone();
    let export = app
        .gpu
        .viewport
        .as_mut()
        .expect("a viewport")
        .render_offscreen(&scene, app.models.resolved(), 200, 150)
        .expect("an export");
    let exported = common::floor_brightness(&export)
        .into_iter()
        .max()
        .unwrap_or(0);
    assert!(exported <= 1, "brightest exported floor pixel {exported}");
    // The built-in pair stays on its own path: Phong against Blinn-Phong is not black.
    harness.state_mut().scene.view.right = ModelChoice::Builtin(Model::BlinnPhong);
    harness.state_mut().scene.view.left = ModelChoice::Builtin(Model::Phong);
    let image = common::settled_frame(&mut harness);
    let brightest = common::floor_brightness(&image)
        .into_iter()
        .max()
        .unwrap_or(0);
    assert!(brightest > 1, "built-in pair's brightest {brightest}");
}

/// The plotted curves of the shown model files, once their background jobs are done (kept:
/// reading them evaluates nothing).
fn plotted(harness: &mut Harness<'_, SpecularApp>) -> Vec<specular_lab::app::FileCurves> {
    common::settled_model_curves(harness)
}

#[test]
fn a_saved_change_replots_the_file_and_its_slider_replots_it() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = write_lobe(dir.path(), "lobe.wgsl", 1.0);
    let mut harness = common::app_harness(egui::vec2(900.0, 600.0));
    let app = harness.state_mut();
    app.models.add(&path, &mut app.scene).expect("loads");
    for _ in 0..3 {
        harness.step();
    }
    let peak = |curves: &[specular_lab::app::FileCurves]| curves[0].falloff.points[0][1];
    let before = plotted(&mut harness);
    assert_eq!(before[0].name, "Test lobe (GPU f32)");
    assert!((peak(&before) - 1.0).abs() < 1e-6, "{}", peak(&before));
    let temporary = dir.path().join(".lobe.wgsl.swp");
    std::fs::write(&temporary, lobe(4.0)).expect("write");
    std::fs::rename(&temporary, &path).expect("rename");
    let start = Instant::now();
    while (peak(&plotted(&mut harness)) - 4.0).abs() > 1e-5 {
        harness.step();
        assert!(
            start.elapsed() < Duration::from_secs(5),
            "the plot never showed the change"
        );
    }
    // A value changed by its slider: the curves follow; the falloff at α = 0 stays the gain,
    // a point off the peak falls.
    let off_peak = |curves: &[specular_lab::app::FileCurves]| {
        let c = &curves[0].falloff.points;
        c[c.len() / 4][1]
    };
    let wide = off_peak(&plotted(&mut harness));
    harness.state_mut().scene.model_files[0]
        .params
        .insert("shininess".into(), 256.0);
    harness.step();
    let narrow = off_peak(&plotted(&mut harness));
    assert!(narrow < wide, "n 16 {wide} vs n 256 {narrow}");
}

#[test]
fn the_check_window_flags_unsafe_phong_with_nan_and_passes_phong() {
    let assets = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models");
    let mut harness = harness();
    harness.run();
    common::load_model_typed(&mut harness, &assets.join("unsafe-phong.wgsl"));
    let (verdict, took) = common::check_first_model_file(&mut harness);
    eprintln!(
        "unsafe-phong checked in {:.2} s: {verdict}",
        took.as_secs_f64()
    );
    assert!(verdict.starts_with("Verdict: NaN/Inf in "), "{verdict}");
    harness.get_by_label(&verdict);
    // The breaking inputs are named, and the table has its header.
    assert!(
        harness
            .query_all_by_label_contains("breaks at ")
            .next()
            .is_some()
    );
    harness.get_by_label("reciprocity");
    // The second file is loaded with the window closed, as its close button leaves it.
    harness.state_mut().model_check.open = false;
    harness.state_mut().scene.remove_model_file(0);
    harness.run();
    common::load_model_typed(&mut harness, &assets.join("phong.wgsl"));
    let (verdict, took) = common::check_first_model_file(&mut harness);
    eprintln!("phong checked in {:.2} s: {verdict}", took.as_secs_f64());
    assert!(verdict.starts_with("Verdict: clean"), "{verdict}");
    harness.get_by_label(&verdict);
    assert!(harness.query_by_label_contains("breaks at ").is_none());
}

#[test]
fn moving_the_light_replots_a_shown_model_file_with_no_wait_on_the_ui_thread_in_any_view() {
    use specular_lab::gpu::GpuContext;
    let mut harness = harness();
    common::load_model_typed(&mut harness, &common::shipped_model("phong.wgsl"));
    let before = common::settled_model_curves(&mut harness);
    let evaluations = harness
        .state()
        .viewport()
        .expect("a viewport")
        .model_curve_evaluations();
    // The app runs on this thread: every wait it made would be counted here.
    let waits = GpuContext::blocking_waits_on_this_thread();
    for _ in 0..5 {
        harness.state_mut().scene.light.position.x += 0.5;
        harness.step();
    }
    assert_eq!(
        GpuContext::blocking_waits_on_this_thread(),
        waits,
        "the UI thread waited for the GPU while the light moved"
    );
    // In every view mode, the file on the side it shows on: no wait either.
    for mode in specular_lab::scene::ViewMode::ALL {
        harness.state_mut().scene.view.mode = mode;
        harness.state_mut().scene.view.right = specular_lab::scene::ModelChoice::File(0);
        for _ in 0..3 {
            harness.state_mut().scene.light.position.z += 0.25;
            harness.step();
        }
        assert_eq!(
            GpuContext::blocking_waits_on_this_thread(),
            waits,
            "the UI thread waited for the GPU in the {mode:?} view"
        );
    }
    harness.state_mut().scene.view.mode = specular_lab::scene::ViewMode::Single;
    harness.state_mut().scene.light.position.z = 0.0;
    let after = common::settled_model_curves(&mut harness);
    let viewport = harness.state().viewport().expect("a viewport");
    assert!(viewport.model_curve_evaluations() > evaluations);
    // The profile follows the light; the falloff does not depend on it and was not redone.
    assert_ne!(after[0].profile, before[0].profile);
    assert_eq!(after[0].falloff, before[0].falloff);
}
