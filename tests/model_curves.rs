//! The plots' curves of a model file, evaluated on the GPU (`analysis::model_curves`): the
//! chapter's Phong and Blinn-Phong as files (WGSL and GLSL) lie within 1/1024 of the f64 mirror's curves at
//! every point (the custom path is honest), and a GGX lobe peaks at the mirror direction and
//! falls off. The deviations are printed (`--nocapture`).

use std::path::Path;

use specular_lab::analysis::falloff::{angular_falloff, angular_value};
use specular_lab::analysis::model_curves::{
    ModelLobe, model_angular_falloff, model_falloff_at, model_floor_profile, model_polar_at,
    model_polar_lobe, model_profile_at,
};
use specular_lab::analysis::polar::{plane_direction, polar_angles, polar_lobe};
use specular_lab::analysis::profile::{floor_profile, profile_value};
use specular_lab::gpu::lobe_eval::LobeEvaluator;
use specular_lab::model_file::{self, ModelFile};
use specular_lab::shading::{self, Model};

use crate::common::{chapter_scene, gpu};

const EXPONENTS: [f64; 4] = [1.0, 8.0, 32.0, 128.0];
const TOLERANCE: f64 = 1.0 / 1024.0;

fn load(file: &str) -> ModelFile {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/models")
        .join(file);
    model_file::load_model_file(&path).expect("loads")
}

fn worst(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(p, q)| {
            assert!(p[1].is_finite() && q[1].is_finite());
            (p[0] - q[0]).abs().max((p[1] - q[1]).abs())
        })
        .fold(0.0, f64::max)
}

#[test]
fn the_chapters_models_as_files_plot_within_1_1024_of_the_f64_mirror() {
    let mut report = Vec::new();
    for (file, model) in [
        ("phong.wgsl", Model::Phong),
        ("blinn-phong.wgsl", Model::BlinnPhong),
        ("phong.glsl", Model::Phong),
        ("blinn-phong.glsl", Model::BlinnPhong),
    ] {
        let model_file = load(file);
        let evaluator = LobeEvaluator::new(gpu(), &model_file).expect("builds");
        let (mut falloff, mut profile, mut polar) = (0.0_f64, 0.0_f64, 0.0_f64);
        for n in EXPONENTS {
            let params = [n];
            let lobe = ModelLobe {
                evaluator: &evaluator,
                params: &params,
            };
            // Falloff: at the built-in curve's own points, and at the model curve's.
            let builtin = angular_falloff(model, n, false, 2000);
            let alphas: Vec<f64> = builtin.points.iter().map(|p| p[0]).collect();
            let gpu_curve = model_falloff_at(gpu(), lobe, &alphas).expect("falloff");
            falloff = falloff.max(worst(&gpu_curve.points, &builtin.points));
            let own = model_angular_falloff(gpu(), lobe, 2000).expect("falloff");
            assert!(own.points.len() <= 2000 && own.points.windows(2).all(|w| w[0][0] < w[1][0]));
            let mirror: Vec<[f64; 2]> = own
                .points
                .iter()
                .map(|p| [p[0], angular_value(model, p[0], n, false)])
                .collect();
            falloff = falloff.max(worst(&own.points, &mirror));

            // Floor profile of the chapter's scene.
            let mut scene = chapter_scene();
            scene.material.normalized = false;
            scene.material.phong_shininess = n as f32;
            scene.material.blinn_phong_shininess = n as f32;
            let builtin = floor_profile(&scene, model, 2000);
            assert!(!builtin.points.is_empty());
            let positions: Vec<f64> = builtin.points.iter().map(|p| p[0]).collect();
            let gpu_curve = model_profile_at(gpu(), lobe, &scene, &positions).expect("profile");
            profile = profile.max(worst(&gpu_curve.points, &builtin.points));
            let own = model_floor_profile(gpu(), lobe, &scene, 2000).expect("profile");
            assert!(own.points.len() <= 2000 && own.points.windows(2).all(|w| w[0][0] < w[1][0]));
            let mirror: Vec<[f64; 2]> = own
                .points
                .iter()
                .map(|p| [p[0], profile_value(&scene, model, p[0])])
                .collect();
            profile = profile.max(worst(&own.points, &mirror));

            // Polar lobes at several incidences.
            for incidence in [0.0, 30.0, 60.0, 85.0] {
                let builtin = polar_lobe(model, n, false, incidence, 2000);
                let angles = polar_angles(model, n, incidence, 2000);
                let gpu_lobe = model_polar_at(gpu(), lobe, incidence, &angles).expect("polar");
                polar = polar.max(worst(&gpu_lobe, &builtin));
                let own = model_polar_lobe(gpu(), lobe, incidence, 2000).expect("polar");
                assert!(own.len() <= 2000);
                let l = plane_direction(-incidence);
                for p in &own {
                    let r = p[0].hypot(p[1]);
                    if r > 0.0 {
                        let v = plane_direction(p[0].atan2(p[1]).to_degrees());
                        let want =
                            shading::light_terms(glam::DVec3::Y, l, v, model, n, false).specular;
                        polar = polar.max((r - want).abs());
                    }
                }
            }
        }
        report.push(format!(
            "{file}: max |GPU f32 - f64 mirror| falloff {falloff:.2e}, profile {profile:.2e}, \
             polar {polar:.2e} (exponents {EXPONENTS:?})"
        ));
        assert!(
            falloff <= TOLERANCE && profile <= TOLERANCE && polar <= TOLERANCE,
            "{}",
            report.join("\n")
        );
    }
    println!("{}", report.join("\n"));
}

#[test]
fn a_ggx_lobe_peaks_at_the_mirror_direction_and_falls_off() {
    let ggx = load("ggx.wgsl");
    let evaluator = LobeEvaluator::new(gpu(), &ggx).expect("builds");
    for roughness in [0.25, 0.5] {
        let params = [roughness];
        let lobe = ModelLobe {
            evaluator: &evaluator,
            params: &params,
        };
        // Falloff: largest at α = 0, a small fraction of it at 90°.
        let curve = model_angular_falloff(gpu(), lobe, 1000).expect("falloff");
        let peak = curve
            .points
            .iter()
            .copied()
            .fold([f64::NAN, f64::NEG_INFINITY], |a, b| {
                if b[1] > a[1] { b } else { a }
            });
        assert!(
            peak[0] < 0.5,
            "roughness {roughness}: falloff peaks at {peak:?}"
        );
        let at = |alpha: f64| {
            curve
                .points
                .iter()
                .find(|p| p[0] >= alpha)
                .map_or(f64::NAN, |p| p[1])
        };
        assert!(at(10.0) < peak[1] && at(30.0) < at(10.0) && at(60.0) < at(30.0));
        assert!(at(90.0) < 0.05 * peak[1], "{} vs {}", at(90.0), peak[1]);

        // Polar: the largest radius within half a degree of the mirror direction, falling
        // away on both sides.
        for incidence in [20.0, 45.0] {
            let lobe_points = model_polar_lobe(gpu(), lobe, incidence, 2000).expect("polar");
            let (phi, r) = lobe_points
                .iter()
                .map(|p| (p[0].atan2(p[1]).to_degrees(), p[0].hypot(p[1])))
                .fold(
                    (f64::NAN, f64::NEG_INFINITY),
                    |a, b| if b.1 > a.1 { b } else { a },
                );
            // A rough microfacet lobe peaks a little beyond the mirror direction (the
            // off-specular peak of 1 / (N.L N.V)): on the mirror direction at roughness 0.25,
            // within a few degrees past it at 0.5 (4.2° at 45° incidence).
            let (before, after) = if roughness < 0.3 {
                (0.5, 0.5)
            } else {
                (0.1, 8.0)
            };
            assert!(
                phi > incidence - before && phi < incidence + after,
                "roughness {roughness}, incidence {incidence}: peak at {phi}"
            );
            let radius_at = |deg: f64| {
                let p = model_polar_at(gpu(), lobe, incidence, &[deg]).expect("polar")[0];
                p[0].hypot(p[1])
            };
            for d in [10.0, 20.0] {
                assert!(radius_at(incidence + d) < r && radius_at(incidence - d) < r);
                assert!(radius_at(incidence - d - 10.0) < radius_at(incidence - d));
            }
        }
    }
}

/// The plots hand a lobe L as L and V as V: a lobe of L alone or of V alone plots its own
/// direction's cosine, by hand. The floor profile is strength · N·L or N·V at each floor point
/// of the centre line (through the light's foot point along the camera's view flattened onto
/// the floor); the polar lobe at incidence θi is the circle of radius cos θi (N·L: L is fixed)
/// or r = cos φ (N·V). The chapter's lobes are symmetric in L and V and cannot tell.
#[test]
fn a_lobe_of_l_alone_or_v_alone_plots_its_own_direction() {
    let scene = chapter_scene();
    let light = scene.light.position.as_dvec3();
    let eye = scene.camera.position.as_dvec3();
    let front = scene.camera.front_f64();
    let dir = glam::DVec3::new(front.x, 0.0, front.z).normalize();
    let foot = glam::DVec3::new(light.x, f64::from(scene.floor.height), light.z);
    let strength = f64::from(scene.material.specular_strength);
    for direction in ['l', 'v'] {
        let file = crate::common::one_direction_model(direction);
        let evaluator = LobeEvaluator::new(gpu(), &file).expect("builds");
        let lobe = ModelLobe {
            evaluator: &evaluator,
            params: &[],
        };
        let towards = if direction == 'l' { light } else { eye };
        let profile = model_floor_profile(gpu(), lobe, &scene, 500).expect("profile");
        assert!(profile.points.len() > 100, "{direction}: a profile");
        let mut worst = 0.0_f64;
        for [s, y] in &profile.points {
            let p = foot + *s * dir;
            let want = strength * glam::DVec3::Y.dot((towards - p).normalize()).max(0.0);
            worst = worst.max((y - want).abs());
        }
        // f32 on the GPU against f64 here: the stability contract's 1/1024.
        assert!(
            worst <= TOLERANCE,
            "N·{direction} profile: {worst:e} from the hand value"
        );
        for incidence in [30.0_f64, 60.0] {
            let points = model_polar_lobe(gpu(), lobe, incidence, 500).expect("polar");
            let mut worst = 0.0_f64;
            for p in &points {
                let r = p[0].hypot(p[1]);
                let phi = p[0].atan2(p[1]);
                // A point at the origin has no direction: N·V there is 0 at the horizon.
                let want = match direction {
                    'l' => incidence.to_radians().cos(),
                    _ if r == 0.0 => 0.0,
                    _ => phi.cos().max(0.0),
                };
                worst = worst.max((r - want).abs());
            }
            assert!(
                worst <= TOLERANCE,
                "N·{direction} polar at {incidence}°: {worst:e} from the hand value"
            );
        }
    }
}
