//! The plots of phong.brdf and blinn-phong.brdf as the app draws them (the curves the plots hand
//! to `egui_plot`, from `common::settled_model_curves`) against the built-in Phong and Blinn-Phong
//! curves of the f64 mirror, at several exponents and light positions: within 1/1024. The
//! deviations are printed (`--nocapture`).
//!
//! What a plotted value is: the plots draw a model as the floor shows it, so a BRDF (every
//! .brdf file) as f · N·L (`analysis::model_curves`). These two files return f = factor /
//! max(N·L, 1e-7), so the plotted value is the chapter's factor again. The test also divides
//! each plotted value by its N·L to hold that the plots did multiply (f alone is far off): the
//! falloff's L = V at α/2 from the normal (cos(α/2)), the polar lobe's L at the incidence θi
//! (cos θi), the profile's L from its floor point to the light.

use eframe::egui;
use glam::DVec3;
use specular_lab::analysis::falloff::angular_value;
use specular_lab::analysis::matching::incidence_deg;
use specular_lab::analysis::polar::{clamp_incidence, plane_direction};
use specular_lab::analysis::profile::{profile_line, profile_value};
use specular_lab::shading::{self, Model};

use crate::common;

const EXPONENTS: [f64; 4] = [1.0, 8.0, 32.0, 128.0];
const TOLERANCE: f64 = 1.0 / 1024.0;
/// The light where the chapter puts it, then higher and off to the side: three incidences.
const LIGHTS: [[f32; 3]; 3] = [[0.0, 0.0, 0.0], [0.0, 1.5, -1.0], [1.0, 3.0, -2.0]];

/// The largest |plotted − mirror| and |plotted / N·L − mirror| (f itself) over one curve's
/// points.
#[derive(Default)]
struct Worst {
    lit: f64,
    raw: f64,
}

impl Worst {
    fn add(&mut self, plotted: f64, n_dot_l: f64, mirror: f64) {
        assert!(plotted.is_finite(), "a plotted value {plotted}");
        self.lit = self.lit.max((plotted - mirror).abs());
        self.raw = self.raw.max((plotted / n_dot_l.max(1e-7) - mirror).abs());
    }
}

#[test]
fn brdf_phong_twins_plot_within_1_1024_of_the_mirror_as_the_floor_shows_them() {
    let mut report = Vec::new();
    for (file, model) in [
        ("phong.brdf", Model::Phong),
        ("blinn-phong.brdf", Model::BlinnPhong),
    ] {
        let mut harness = common::app_harness(egui::vec2(1400.0, 1500.0));
        common::load_model_typed(&mut harness, &common::shipped_model(file));
        let (mut falloff, mut profile, mut polar) =
            (Worst::default(), Worst::default(), Worst::default());
        let mut incidences = Vec::new();
        for light in LIGHTS {
            harness.state_mut().scene.light.position = glam::Vec3::from_array(light);
            harness.run();
            for n in EXPONENTS {
                common::set_first_file_param(&mut harness, "shininess", n);
                // A frame takes the new value into the checked files the curves are asked for.
                harness.run();
                let curves = common::settled_model_curves(&mut harness);
                let plotted = &curves[0];
                assert!(plotted.error.is_none(), "{:?}", plotted.error);
                // The mirror's scene: the built-in lobe at this exponent, as the file has it.
                let mut scene = harness.state().scene.clone();
                scene.material.normalized = false;
                scene.material.phong_shininess = n as f32;
                scene.material.blinn_phong_shininess = n as f32;

                assert!(!plotted.falloff.points.is_empty());
                for &[alpha, y] in &plotted.falloff.points {
                    let n_dot_l = plane_direction(-0.5 * alpha).y;
                    falloff.add(y, n_dot_l, angular_value(model, alpha, n, false));
                }

                let (foot, dir, _) =
                    profile_line(&scene).expect("the profile line meets the floor");
                assert!(!plotted.profile.points.is_empty());
                for &[s, y] in &plotted.profile.points {
                    let point = foot + dir * s;
                    let n_dot_l = (scene.light.position.as_dvec3() - point).normalize().y;
                    profile.add(y, n_dot_l, profile_value(&scene, model, s));
                }

                let incidence = clamp_incidence(incidence_deg(&scene)).expect("an incidence");
                if n == EXPONENTS[0] {
                    incidences.push(format!("{incidence:.1}°"));
                }
                let l = plane_direction(-incidence);
                let lit_points = plotted.polar.iter().filter(|p| p[0].hypot(p[1]) > 0.0);
                assert!(lit_points.clone().count() > plotted.polar.len() / 4);
                for p in lit_points {
                    let v = plane_direction(p[0].atan2(p[1]).to_degrees());
                    let want = shading::light_terms(DVec3::Y, l, v, model, n, false).specular;
                    polar.add(p[0].hypot(p[1]), l.y, want);
                }
            }
        }
        report.push(format!(
            "{file}: max |plotted (f · N·L) − f64 mirror| falloff {:.2e}, profile {:.2e}, polar \
             {:.2e}; f alone would be off by up to {:.2e}, {:.2e}, {:.2e} (exponents \
             {EXPONENTS:?}, incidences {})",
            falloff.lit,
            profile.lit,
            polar.lit,
            falloff.raw,
            profile.raw,
            polar.raw,
            incidences.join(", ")
        ));
        assert!(
            falloff.lit <= TOLERANCE && profile.lit <= TOLERANCE && polar.lit <= TOLERANCE,
            "{}",
            report.join("\n")
        );
        // The plots multiplied by N·L: f itself differs from the factor by far more than the
        // tolerance away from normal incidence.
        assert!(
            falloff.raw > 0.05 && polar.raw > 0.05,
            "{}",
            report.join("\n")
        );
    }
    println!("{}", report.join("\n"));
}
