//! Match and the model check on a BRDF Explorer .brdf file in the app, as a user meets them:
//! blinn-phong.brdf fitted to the scene's Blinn-Phong gives back that exponent (lit by N·L, the
//! file is the built-in lobe) with its result line and Use; checked, the window says it returns
//! a BRDF and its albedo figures are the integral of f (N·V) computed here in f64.

// Use sets the fitted value itself: compared exactly on purpose.
#![allow(clippy::float_cmp)]

use eframe::egui;
use egui_kittest::kittest::Queryable as _;
use specular_lab::shading::Model;

use crate::common;

// Tall enough that the opened Match section, its result and Use are on screen.
const SIZE: egui::Vec2 = egui::vec2(1280.0, 1400.0);

#[test]
fn match_fits_blinn_phong_brdf_back_to_the_scenes_exponent_and_use_sets_it() {
    use specular_lab::experiments::model_fit;
    let mut harness = common::app_harness(SIZE);
    harness.run();
    common::load_model_typed(&mut harness, &common::shipped_model("blinn-phong.brdf"));
    // The fit's target follows the scene's Blinn-Phong exponent: one away from the file's 32.
    let exponent = 100.0;
    harness.state_mut().scene.material.blinn_phong_shininess = exponent as f32;
    harness.get_by_label("Match Blinn-Phong to Phong").click();
    harness.run();
    harness
        .get_by_label("Fit shininess of blinn-phong.brdf to Blinn-Phong 100")
        .click();
    let result = common::finished_fit(&mut harness);
    let value = result.fit.value;
    println!(
        "blinn-phong.brdf fitted to Blinn-Phong {exponent}: shininess {value:.6}, rms {:.3e}, \
         in {:.2} s",
        result.fit.rms,
        result.took.as_secs_f64()
    );
    // f · N·L of the file is (N·H)^n: the built-in lobe itself, so the fit gives its exponent.
    assert!(
        (value - exponent).abs() <= 1e-3 * exponent,
        "shininess {value} fitted to Blinn-Phong {exponent}"
    );
    assert!(result.fit.rms <= 1e-4, "{:?}", result.fit);
    // The same as `model fit` through the library on the same device.
    let app = harness.state();
    let gpu = app.viewport().expect("a viewport").gpu();
    let (file, _) = app.models.resolved()[0].clone().expect("read");
    let incidence = specular_lab::analysis::matching::incidence_deg(&app.scene);
    let direct =
        model_fit::fit_param(gpu, &file, 0, Model::BlinnPhong, exponent, incidence).expect("fit");
    assert!(
        (direct.value - value).abs() <= 1e-9,
        "{direct:?} vs {:?}",
        result.fit
    );
    // The result line says it; Use sets it.
    harness.get_by_label_contains(&format!(
        "shininess of blinn-phong.brdf = {value:.4} matches Blinn-Phong 100 over plane of \
         incidence, incidence {incidence:.1}°"
    ));
    harness.get_by_label("Use").scroll_to_me();
    harness.run();
    harness.get_by_label("Use").click();
    harness.run();
    assert_eq!(
        harness.state().scene.model_files[0].params["shininess"],
        value
    );
}

/// blinn-phong.brdf's directional albedo at light elevation `theta` (degrees) and exponent
/// `n`, integrated here in f64 by the midpoint rule: the integral over the viewer's hemisphere
/// of f (N·V), with f = (N·H)^n / N·L as the file defines it.
fn blinn_phong_brdf_albedo(theta: f64, n: f64) -> f64 {
    use glam::DVec3;
    use std::f64::consts::{FRAC_PI_2, PI};
    let l = DVec3::new(theta.to_radians().sin(), 0.0, theta.to_radians().cos());
    let (rings, sectors) = (600, 1200);
    let (d_theta, d_phi) = (FRAC_PI_2 / f64::from(rings), 2.0 * PI / f64::from(sectors));
    let mut sum = 0.0;
    for i in 0..rings {
        let t = (f64::from(i) + 0.5) * d_theta;
        for j in 0..sectors {
            let p = (f64::from(j) + 0.5) * d_phi;
            let v = DVec3::new(t.sin() * p.cos(), t.sin() * p.sin(), t.cos());
            let c = (l + v).normalize().z.max(0.0);
            let f = c.min(1.0).powf(n) / l.z.max(1e-7);
            sum += f * v.z * t.sin() * d_theta * d_phi;
        }
    }
    sum
}

#[test]
fn the_model_check_of_a_brdf_file_says_brdf_and_its_albedo_is_the_integral_of_f() {
    use specular_lab::experiments::model_check::ALBEDO_INCIDENCES;
    let mut harness = common::app_harness(SIZE);
    harness.run();
    common::load_model_typed(&mut harness, &common::shipped_model("blinn-phong.brdf"));
    let (verdict, took) = common::check_first_model_file(&mut harness);
    println!(
        "blinn-phong.brdf checked in {:.2} s: {verdict}",
        took.as_secs_f64()
    );
    assert!(verdict.starts_with("Verdict: clean"), "{verdict}");
    harness
        .get_by_label("Returns a BRDF (`@returns brdf`): the albedo is the integral of f (N.V).");
    assert!(
        harness
            .query_by_label_contains("factor taken as a BRDF")
            .is_none(),
        "a .brdf file is a BRDF, not a factor"
    );
    // The default row's albedo cell, on the row of its label: one figure per incidence.
    let row = harness.get_by_label("default (shininess = 32)").rect();
    let cell = harness
        .query_all_by_label_contains(" / ")
        .find(|n| n.rect().y_range().intersects(row.y_range()) && n.rect().left() > row.left())
        .expect("the default row's albedo cell");
    let text = cell.value().unwrap_or_default();
    println!("the default row's albedo: {text}");
    let shown: Vec<f64> = text
        .split(" / ")
        .map(|a| {
            a.split_whitespace()
                .next()
                .unwrap_or(a)
                .parse()
                .expect("a figure")
        })
        .collect();
    assert_eq!(shown.len(), ALBEDO_INCIDENCES.len(), "{text}");
    for (&theta, &figure) in ALBEDO_INCIDENCES.iter().zip(&shown) {
        let expected = blinn_phong_brdf_albedo(theta, 32.0);
        println!("albedo at {theta}°: shown {figure:.3}, integrated here {expected:.4}");
        // Shown to three decimals; the check's cubature is held to 2e-4.
        assert!(
            (figure - expected).abs() <= 1.5e-3,
            "albedo at {theta}°: shown {figure}, integrated here {expected}"
        );
    }
}
