//! The Match section in the app: what each fit means, and a result marked stale once its inputs
//! change; the link Blinn-Phong = k × Phong.

// Exponents set exactly (8, 4 × 8) are compared exactly on purpose.
#![allow(clippy::float_cmp)]

use crate::common;

use eframe::egui;
use egui_kittest::kittest::Queryable as _;

// Tall enough that the opened section, its result and its plot are all on screen.
const SIZE: egui::Vec2 = egui::vec2(1280.0, 1400.0);

#[test]
fn a_fit_is_marked_stale_when_the_light_moves_or_the_scene_resets() {
    let mut harness = common::app_harness(SIZE);
    harness.run();
    harness.get_by_label("Match Blinn-Phong to Phong").click();
    harness.run();
    // Each fit says in one line what it measures.
    harness.get_by_label_contains("Plane of incidence: the lobe's shape");
    harness.get_by_label_contains("Floor pixels: the highlight this camera");
    harness.get_by_label("Match: plane of incidence").click();
    harness.run();
    assert!(
        harness
            .query_by_label_contains("over plane of incidence")
            .is_some()
    );
    assert!(harness.query_by_label_contains("Stale").is_none());
    // Applying the fit changes only its output: the result stays current.
    harness.get_by_label("Use the fitted exponent").click();
    harness.run();
    assert!(harness.query_by_label_contains("Stale").is_none());
    harness.state_mut().scene.light.position.x = 1.5;
    harness.run();
    harness.get_by_label_contains("Stale");
    // Matching again makes it current; resetting the scene makes it stale again.
    harness.get_by_label("Match: plane of incidence").click();
    harness.run();
    assert!(harness.query_by_label_contains("Stale").is_none());
    harness.get_by_label("Reset scene").click();
    harness.run();
    harness.get_by_label_contains("Stale");
}

/// Opens the Match section and presses `button`; the fitted Blinn-Phong exponent.
fn press_match(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
    button: &str,
) -> f64 {
    harness.get_by_label("Match Blinn-Phong to Phong").click();
    harness.run();
    harness.get_by_label(button).click();
    harness.run();
    harness
        .state()
        .matching
        .result
        .as_ref()
        .expect("pressing Match gave a result")
        .fit
        .blinn_phong_shininess
}

#[test]
fn match_on_the_chapters_scene_gives_the_quoted_exponents_and_using_one_sets_the_scene() {
    // The figures src/analysis/matching.rs's docs quote for the chapter's scene (Phong 8, the
    // camera 0.5 above the floor looking horizontally): the plane-of-incidence fit m = 33.2,
    // the floor-pixel fit m = 5.54. Tolerance: half a unit of the last quoted digit, so that a
    // fit that moved a quoted figure fails; the search converges far finer than that.
    for (button, quoted, tolerance) in [
        ("Match: plane of incidence", 33.2, 0.05),
        ("Match: floor pixels", 5.54, 0.005),
    ] {
        let mut harness = common::app_harness(SIZE);
        harness.run();
        let m = press_match(&mut harness, button);
        assert!(
            (m - quoted).abs() <= tolerance,
            "{button}: m = {m} where the docs quote {quoted}"
        );
        // The result line shows that exponent and its ratio to Phong's 8.
        harness.get_by_label_contains(&format!("Blinn-Phong {m:.3} = {:.3} × Phong 8", m / 8.0));
        harness.get_by_label("Use the fitted exponent").click();
        harness.run();
        let material = &harness.state().scene.material;
        // Applied as f32: within one f32 rounding of the f64 fit.
        assert!(
            (f64::from(material.blinn_phong_shininess) - m).abs() <= 1e-6 * m,
            "{button}: the scene's Blinn-Phong exponent is {} after using the fit {m}",
            material.blinn_phong_shininess
        );
        assert_eq!(
            material.phong_shininess, 8.0,
            "{button}: Phong is left alone"
        );
    }
}

#[test]
fn the_link_keeps_blinn_phong_at_k_times_phong_while_phongs_rail_moves() {
    let mut harness = common::app_harness(egui::vec2(1280.0, 800.0));
    // Both models on screen, so that both exponents and the link are shown.
    harness.state_mut().scene.view.mode = specular_lab::scene::ViewMode::SideBySide;
    harness.run();
    harness.get_by_label("link: Blinn-Phong =").click();
    harness.run();
    let material = &harness.state().scene.material;
    assert!(material.link, "the checkbox turned the link on");
    let k = material.link_ratio;
    assert_eq!(k, 4.0, "the default ratio");
    // Linking alone applies the ratio to the current Phong exponent (8).
    assert_eq!(material.blinn_phong_shininess, 32.0);
    // Two arrow presses on Phong's rail: 8 × 10^0.2.
    harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "Phong shininess")
        .focus();
    harness.run();
    for _ in 0..2 {
        harness.key_press(egui::Key::ArrowRight);
        harness.run();
    }
    let material = &harness.state().scene.material;
    let phong = f64::from(material.phong_shininess);
    let expected_phong = 8.0 * 10f64.powf(0.2);
    // The rail steps in f64 and stores f32: a relative 1e-6 is a few f32 ulps.
    assert!(
        (phong / expected_phong - 1.0).abs() < 1e-6,
        "Phong moved to {phong}, expected {expected_phong}"
    );
    let blinn = f64::from(material.blinn_phong_shininess);
    assert!(
        (blinn / (4.0 * phong) - 1.0).abs() < 1e-6,
        "Blinn-Phong {blinn} where the link keeps 4 × {phong}"
    );
    // Unlinked, Phong's rail moves Phong alone.
    harness.get_by_label("link: Blinn-Phong =").click();
    harness.run();
    harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "Phong shininess")
        .focus();
    harness.run();
    harness.key_press(egui::Key::ArrowLeft);
    harness.run();
    let material = &harness.state().scene.material;
    assert!(!material.link);
    assert_eq!(
        f64::from(material.blinn_phong_shininess),
        blinn,
        "unlinked, Blinn-Phong stays"
    );
    assert!(f64::from(material.phong_shininess) < phong);
}

#[test]
fn a_model_files_parameter_is_fitted_in_the_background_as_fit_param_fits_it_and_use_sets_it() {
    use specular_lab::experiments::model_fit;
    use specular_lab::shading::Model;
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models/ggx.wgsl");
    let mut harness = common::app_harness(SIZE);
    harness.run();
    common::load_model_typed(&mut harness, &path);
    harness.get_by_label("Match Blinn-Phong to Phong").click();
    harness.run();
    // The defaults: Blinn-Phong 32 over the plane of incidence.
    let state = &harness.state().matching.model;
    assert_eq!((state.target, state.exponent), (Model::BlinnPhong, 32.0));
    harness
        .get_by_label("Fit roughness of GGX (Trowbridge-Reitz) to Blinn-Phong 32")
        .click();
    let result = common::finished_fit(&mut harness);
    eprintln!(
        "app fit: roughness {:.6} rms {:.3e} max {:.3e} in {:.2} s",
        result.fit.value,
        result.fit.rms,
        result.fit.max,
        result.took.as_secs_f64()
    );
    // The same as fit_param called directly on the same device.
    let app = harness.state();
    let gpu = app.viewport().expect("a viewport").gpu();
    let (file, _) = app.models.resolved()[0].clone().expect("ggx read");
    let incidence = specular_lab::analysis::matching::incidence_deg(&app.scene);
    let direct =
        model_fit::fit_param(gpu, &file, 0, Model::BlinnPhong, 32.0, incidence).expect("fit");
    assert!(
        (direct.value - result.fit.value).abs() <= 1e-9,
        "{direct:?} vs {:?}",
        result.fit
    );
    harness.get_by_label_contains("roughness of GGX (Trowbridge-Reitz) = ");
    harness.get_by_label_contains("residual (peak-normalized): RMS ");
    harness.get_by_label("Use").scroll_to_me();
    harness.run();
    harness.get_by_label("Use").click();
    harness.run();
    assert_eq!(
        harness.state().scene.model_files[0].params["roughness"],
        result.fit.value
    );
    // Over the floor pixels: the same as fit_param_floor at the section's 160×120.
    harness.state_mut().matching.model.over = specular_lab::app::FitOver::FloorPixels;
    harness.run();
    harness
        .get_by_label("Fit roughness of GGX (Trowbridge-Reitz) to Blinn-Phong 32")
        .click();
    let floor = common::finished_fit(&mut harness);
    eprintln!(
        "app floor fit: roughness {:.6} rms {:.3e} max {:.3e} in {:.2} s",
        floor.fit.value,
        floor.fit.rms,
        floor.fit.max,
        floor.took.as_secs_f64()
    );
    let app = harness.state();
    let gpu = app.viewport().expect("a viewport").gpu();
    let direct = model_fit::fit_param_floor(
        gpu,
        &file,
        0,
        Model::BlinnPhong,
        32.0,
        &app.scene,
        (160, 120),
    )
    .expect("floor fit");
    assert!(
        (direct.value - floor.fit.value).abs() <= 1e-9,
        "{direct:?} vs {:?}",
        floor.fit
    );
}

/// The app's model-file fit over the floor pixels, held to a figure found apart from it: the
/// Blinn-Phong model file fitted to the chapter's Phong 8 over the floor pixels of the section's
/// 160×120 view gives the m = 5.54 that `analysis::matching` quotes for the built-in pixel fit.
#[test]
fn the_apps_floor_pixel_fit_of_blinn_phong_to_phong_8_gives_the_quoted_exponent() {
    use specular_lab::shading::Model;
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models/blinn-phong.wgsl");
    let mut harness = common::app_harness(SIZE);
    harness.run();
    common::load_model_typed(&mut harness, &path);
    harness.get_by_label("Match Blinn-Phong to Phong").click();
    harness.run();
    let state = &mut harness.state_mut().matching.model;
    state.target = Model::Phong;
    state.exponent = 8.0;
    state.over = specular_lab::app::FitOver::FloorPixels;
    harness.run();
    harness
        .get_by_label("Fit shininess of Blinn-Phong (model file) to Phong 8")
        .click();
    let result = common::finished_fit(&mut harness);
    // 5.54 is quoted to two decimals; this fit's peak-normalized weights move it by far less
    // than 0.01 (5.539).
    assert!(
        (result.fit.value - 5.54).abs() <= 0.01,
        "the app's floor fit {:?}",
        result.fit
    );
}

/// GGX's value, as assets/models/ggx.wgsl defines it, written out here in f64.
fn ggx(n: glam::DVec3, l: glam::DVec3, v: glam::DVec3, roughness: f64) -> f64 {
    let h = (l + v).normalize();
    let (nl, nv, nh) = (n.dot(l), n.dot(v), n.dot(h));
    if nl <= 0.0 || nv <= 0.0 || nh <= 0.0 {
        return 0.0;
    }
    let a2 = roughness.powi(4);
    let g1 = |c: f64| 2.0 * c / (c + (a2 + (1.0 - a2) * c * c).sqrt());
    let t = nh * nh * (a2 - 1.0) + 1.0;
    a2 / (std::f64::consts::PI * t * t) * g1(nl) * g1(nv) / (4.0 * nl * nv)
}

#[test]
fn also_matching_the_peak_sets_the_specular_scale_that_makes_the_fitted_lobe_peak_at_the_targets() {
    use glam::DVec3;
    let mut harness = common::app_harness(SIZE);
    harness.run();
    common::load_model_typed(&mut harness, &common::shipped_model("ggx.wgsl"));
    harness.get_by_label("Match Blinn-Phong to Phong").click();
    harness.run();
    harness.get_by_label("also match the peak").click();
    harness.run();
    harness
        .get_by_label("Fit roughness of GGX (Trowbridge-Reitz) to Blinn-Phong 32")
        .click();
    let result = common::finished_fit(&mut harness);
    let roughness = result.fit.value;
    // The peaks over the plane of incidence, on a grid of 0.01° of this test's own: Blinn-Phong
    // 32 peaks at 1 at the mirror direction; GGX wherever its in-plane maximum is.
    let theta = result.incidence_deg.to_radians();
    let l = DVec3::new(theta.sin(), 0.0, theta.cos());
    let ggx_peak = (0..=18_000)
        .map(|i| {
            let a = (f64::from(i) / 100.0 - 90.0).to_radians();
            ggx(DVec3::Z, l, DVec3::new(-a.sin(), 0.0, a.cos()), roughness)
        })
        .fold(0.0, f64::max);
    let expected = 1.0 / ggx_peak;
    let scale = result.fit.peak_scale;
    eprintln!("roughness {roughness:.4}: GGX peaks {ggx_peak:.4}, scale {scale:.5}");
    // f32 on the GPU against f64 here, and two grids 0.1° and 0.01° apart: 1e-3 relative.
    assert!(
        (scale - expected).abs() <= 1e-3 * expected,
        "peak scale {scale}, expected {expected}"
    );
    harness.get_by_label_contains("peak matched by a specular scale of ×");
    harness.get_by_label("Use").scroll_to_me();
    harness.run();
    harness.get_by_label("Use").click();
    harness.run();
    let reference = &harness.state().scene.model_files[0];
    assert_eq!(reference.params["roughness"], roughness);
    assert_eq!(reference.specular_scale, scale);
    // The floor profile plot shows what the floor shows: the scaled lobe; the falloff plot the
    // model's own.
    let profile_peak = |harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>| {
        let curves = common::settled_model_curves(harness);
        let peak = |points: &[[f64; 2]]| points.iter().map(|p| p[1]).fold(0.0, f64::max);
        (
            peak(&curves[0].profile.points),
            peak(&curves[0].falloff.points),
        )
    };
    let (scaled_profile, scaled_falloff) = profile_peak(&mut harness);
    // The panel says the floor is scaled, and ×1 takes it back.
    harness.get_by_label_contains("specular ×");
    harness.get_by_label("×1").scroll_to_me();
    harness.run();
    harness.get_by_label("×1").click();
    harness.run();
    assert_eq!(harness.state().scene.model_files[0].specular_scale, 1.0);
    let (profile, falloff) = profile_peak(&mut harness);
    assert!(
        (scaled_profile - scale * profile).abs() <= 1e-12 * profile,
        "{scaled_profile} against {scale} × {profile}"
    );
    assert_eq!(scaled_falloff, falloff);
}
