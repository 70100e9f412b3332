//! GLSL model files in the app, as a user meets them: typed into the Model files section, it
//! joins the picker, shades the floor, its slider changes the view, it is plotted from the GPU
//! and reloads on save (a broken save named in the GLSL file); dropped on the window, the GLSL
//! Phong loads, and its difference from built-in Phong is black on the floor.

use std::time::Instant;

use eframe::egui;
use egui_kittest::kittest::Queryable as _;

use crate::common;

/// A GLSL lobe with one parameter, its value scaled by `gain`.
fn lobe(gain: f32) -> String {
    format!(
        "// @model GLSL lobe\n\
         // @param shininess 1..512 = 16 log\n\
         float specular(vec3 n, vec3 l, vec3 v, vec3 h, float shininess) {{\n    \
             return {gain:.1} * pow(max(dot(n, h), 0.0), shininess);\n\
         }}\n"
    )
}

#[test]
fn a_typed_glsl_model_file_shades_plots_and_reloads() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("lobe.glsl");
    std::fs::write(&path, lobe(1.0)).expect("write");
    let mut harness = common::app_harness(egui::vec2(1400.0, 1500.0));
    let before = common::settled_frame(&mut harness);
    common::load_model_typed(&mut harness, &path);
    assert_eq!(harness.state().scene.model_files.len(), 1);
    assert_eq!(harness.state().scene.shown_model_file, Some(0));
    harness.get_by_label("GLSL lobe");
    assert!(
        harness
            .query_all_by_label_contains("GLSL lobe: shininess")
            .next()
            .is_some()
    );
    let custom = common::settled_frame(&mut harness);
    assert_ne!(before, custom, "the GLSL file shades the floor");
    // Its legend row in each of the three plots: its curves came from the GPU.
    assert_eq!(harness.query_all_by_label("GLSL lobe (GPU f32)").count(), 3);
    common::set_first_file_param(&mut harness, "shininess", 200.0);
    let sharper = common::settled_frame(&mut harness);
    assert_ne!(custom, sharper, "the parameter changes the view");

    // An editor's save (written beside it, renamed over it) reloads it.
    let temporary = dir.path().join(".lobe.glsl.swp");
    std::fs::write(&temporary, lobe(4.0)).expect("write");
    std::fs::rename(&temporary, &path).expect("rename");
    let (latency, _) = common::until_viewport_changes(&mut harness, &sharper, Instant::now());
    println!(
        "GLSL model file reload: viewport changed {:.0} ms after the save",
        latency.as_secs_f64() * 1000.0
    );
    let good = common::settled_frame(&mut harness);
    // A broken save: named at its place in the GLSL file; the last good version stays.
    std::fs::write(
        &path,
        "// @model GLSL lobe\n// @param shininess 1..512 = 16 log\n\
         float specular(vec3 n, vec3 l, vec3 v, vec3 h, float shininess) {\n    \
         return pow(max(nh, 0.0), shininess);\n}\n",
    )
    .expect("write");
    let error = common::until_model_error(&mut harness, 0);
    assert!(
        error.contains("lobe.glsl:4:20: unknown identifier 'nh'"),
        "{error}"
    );
    assert_eq!(
        common::settled_frame(&mut harness),
        good,
        "the last good version stays"
    );
}

#[test]
fn a_dropped_glsl_phong_loads_and_its_difference_from_built_in_phong_is_black() {
    let (floor, brightest, pixels) = common::dropped_phong_twin_difference("phong.glsl");
    assert!(floor.len() > pixels / 4);
    assert!(brightest <= 1, "brightest floor pixel {brightest}");
}
