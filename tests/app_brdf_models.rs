//! BRDF Explorer `.brdf` files in the app, as a user meets them: typed into the Model files
//! section, the Lambert + GGX joins the picker and shades the floor, the section says it is a
//! BRDF, its bool is a checkbox and its colour a colour picker, each changing the view, and it
//! reloads on save; dropped on the window, phong.brdf loads, and its difference from built-in
//! Phong is black on the floor.

use std::time::Instant;

use eframe::egui;
use egui_kittest::kittest::Queryable as _;

use crate::common;

#[test]
fn a_typed_brdf_file_shades_with_its_checkbox_and_colour_and_reloads() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("lambert-ggx.brdf");
    let shipped =
        std::fs::read_to_string(common::shipped_model("lambert-ggx.brdf")).expect("reads");
    std::fs::write(&path, &shipped).expect("write");
    let mut harness = common::app_harness(egui::vec2(1400.0, 1500.0));
    let before = common::settled_frame(&mut harness);
    common::load_model_typed(&mut harness, &path);
    assert_eq!(harness.state().scene.shown_model_file, Some(0));
    harness.get_by_label("BRDF Explorer .brdf · returns a BRDF (the floor adds f · N·L · light)");
    assert!(
        harness
            .query_all_by_label("lambert-ggx.brdf: roughness")
            .next()
            .is_some(),
        "a slider per float"
    );
    harness.get_by_label("lambert-ggx.brdf: diffuse_color");
    let lit = common::settled_frame(&mut harness);
    assert_ne!(before, lit, "the .brdf file shades the floor");

    // The bool is a checkbox: unticked, the Lambertian base goes.
    harness.get_by_label("lambert-ggx.brdf: diffuse").click();
    harness.run();
    let params = |h: &egui_kittest::Harness<'_, specular_lab::app::SpecularApp>, name: &str| {
        h.state().scene.model_files[0].params.get(name).copied()
    };
    assert_eq!(params(&harness, "diffuse"), Some(0.0));
    let unticked = common::settled_frame(&mut harness);
    assert_ne!(lit, unticked, "the checkbox changes the view");

    // The colour's channels are parameters: a darker green darkens the base.
    harness.get_by_label("lambert-ggx.brdf: diffuse").click();
    harness.run();
    common::set_first_file_param(&mut harness, "diffuse_color_g", 0.0);
    let darker = common::settled_frame(&mut harness);
    assert_ne!(lit, darker, "the colour changes the view");

    // An editor's save reloads it; a broken one is named in the .brdf file.
    std::fs::write(
        &path,
        shipped.replace("base + vec3(specular)", "base + vec3(4.0 * specular)"),
    )
    .expect("write");
    let (latency, _) = common::until_viewport_changes(&mut harness, &darker, Instant::now());
    println!(
        ".brdf reload: viewport changed {:.0} ms after the save",
        latency.as_secs_f64() * 1000.0
    );
    std::fs::write(
        &path,
        shipped.replace("bool diffuse 1", "bool diffuse maybe"),
    )
    .expect("write");
    let error = common::until_model_error(&mut harness, 0);
    assert!(
        error.contains("lambert-ggx.brdf:11:14: 'diffuse': a bool's default is 0 or 1"),
        "{error}"
    );
}

#[test]
fn a_dropped_phong_brdf_loads_and_its_difference_from_built_in_phong_is_black() {
    let (floor, brightest, pixels) = common::dropped_phong_twin_difference("phong.brdf");
    assert!(floor.len() > pixels / 4);
    assert!(brightest <= 1, "brightest floor pixel {brightest}");
}
