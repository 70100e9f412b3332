//! The point inspector picks with the renderer's own camera math: a picked pixel's values are
//! the ones a hand calculation gives for that pixel, and the reference renderer's.

use crate::common::chapter_scene;
use glam::DVec3;
use specular_lab::analysis::inspector::inspect;
use specular_lab::app::pick;
use specular_lab::cpu::reference::render_reference;
use specular_lab::scene::{Scene, View, ViewMode};
use specular_lab::shading::Model;

const W: u32 = 200;
const H: u32 = 150;

/// The floor point seen at pixel centre (px + 0.5, py + 0.5) of a `W` × `H` view of the
/// chapter's camera, by hand: a pinhole at the eye looking along −z (yaw −90°, pitch 0) with the
/// scene's vertical field of view, its ray intersected with the plane y = floor height and kept
/// if it lands on the floor's square. Written out here, not taken from `reference::Rays`.
fn hand_picked_point(scene: &Scene, px: u32, py: u32) -> Option<DVec3> {
    assert_eq!((scene.camera.yaw_deg, scene.camera.pitch_deg), (-90.0, 0.0));
    let eye = scene.camera.position.as_dvec3();
    let tan = (0.5 * f64::from(scene.camera.fov_y_deg)).to_radians().tan();
    let aspect = f64::from(W) / f64::from(H);
    let ndc_x = 2.0 * (f64::from(px) + 0.5) / f64::from(W) - 1.0;
    let ndc_y = 1.0 - 2.0 * (f64::from(py) + 0.5) / f64::from(H);
    let dir = DVec3::new(ndc_x * tan * aspect, ndc_y * tan, -1.0);
    let t = (f64::from(scene.floor.height) - eye.y) / dir.y;
    let p = eye + t * dir;
    let half = 0.5 * f64::from(scene.floor.size);
    (t > 0.0 && p.x.abs() <= half && p.z.abs() <= half).then_some(p)
}

/// The chapter's specular term at floor point `p`, by its formulas: N = +y, L and V the unit
/// directions to the light and the eye, Phong max(V·R, 0)^n with R = 2(N·L)N − L, Blinn-Phong
/// max(N·H, 0)^n with H = normalize(L + V), each times the specular strength. The chapter's
/// scene has the light and the eye above the floor and no normalization.
fn hand_specular(scene: &Scene, model: Model, p: DVec3) -> f64 {
    assert!(!scene.material.normalized);
    let n = DVec3::Y;
    let l = (scene.light.position.as_dvec3() - p).normalize();
    let v = (scene.camera.position.as_dvec3() - p).normalize();
    let cosine = match model {
        Model::Phong => v.dot(2.0 * n.dot(l) * n - l),
        Model::BlinnPhong => n.dot((l + v).normalize()),
    };
    let shininess = f64::from(match model {
        Model::Phong => scene.material.phong_shininess,
        Model::BlinnPhong => scene.material.blinn_phong_shininess,
    });
    f64::from(scene.material.specular_strength) * cosine.max(0.0).powf(shininess)
}

#[test]
fn a_picked_pixel_has_the_hand_computed_values_of_that_pixel() {
    let mut checked = 0;
    let mut lit = 0;
    for model in Model::ALL {
        let scene = Scene {
            model,
            ..chapter_scene()
        };
        let reference = render_reference(&scene, None, W, H, 1);
        // The horizon is at row 75: (100, 76) just below it meets the plane about 60 m ahead,
        // beyond the floor's edge at z = −10, and must miss; the others land on the floor.
        for (px, py) in [(100, 120), (30, 80), (180, 140), (100, 76), (5, 149)] {
            let i = (py * W + px) as usize;
            let expected_point = hand_picked_point(&scene, px, py);
            // Pixel centres are at +0.5, as the rasterizer samples them.
            let point = pick(&scene, [W, H], [f64::from(px) + 0.5, f64::from(py) + 0.5]);
            assert_eq!(
                point.is_some(),
                expected_point.is_some(),
                "pixel ({px}, {py}): picked {point:?}, by hand {expected_point:?}"
            );
            assert_eq!(point.is_some(), reference.floor[i], "pixel ({px}, {py})");
            let (Some(point), Some(expected_point)) = (point, expected_point) else {
                continue;
            };
            // Both are one ray–plane intersection in f64 at a few metres: a few ulps apart.
            assert!(
                (point - expected_point).length() < 1e-9,
                "pixel ({px}, {py}): picked {point}, by hand {expected_point}"
            );
            let inspection = inspect(&scene, point);
            let value = match model {
                Model::Phong => inspection.phong,
                Model::BlinnPhong => inspection.blinn_phong,
            };
            let expected = hand_specular(&scene, model, expected_point);
            // powf(c, n) by hand against the program's exp(n · ln(1 − x)), both in f64 at
            // n ≤ 32: they agree to ~1e-14; 1e-9 is far below the 1/255 a user could see and far
            // above rounding.
            assert!(
                (value - expected).abs() < 1e-9,
                "{model:?} ({px}, {py}): inspector {value}, by hand {expected}"
            );
            assert!(
                (reference.specular[i] - expected).abs() < 1e-9,
                "{model:?} ({px}, {py}): reference {}, by hand {expected}",
                reference.specular[i]
            );
            checked += 1;
            lit += usize::from(expected > 0.01);
        }
    }
    assert!(checked >= 6, "only {checked} pixels were on the floor");
    // Values of zero everywhere would agree with any formula.
    assert!(
        lit >= 4,
        "only {lit} picked pixels carry a visible highlight"
    );
}

#[test]
fn side_by_side_picks_in_each_half_with_its_own_view() {
    let mut scene = chapter_scene();
    scene.view.mode = ViewMode::SideBySide;
    let half = Scene {
        view: View::default(),
        ..scene.clone()
    };
    // The same pixel of each half is the same floor point.
    let left = pick(&scene, [2 * W, H], [100.5, 120.5]).expect("on the floor");
    let right = pick(&scene, [2 * W, H], [f64::from(W) + 100.5, 120.5]).expect("on the floor");
    let single = pick(&half, [W, H], [100.5, 120.5]).expect("on the floor");
    assert!((left - single).length() < 1e-12 && (right - single).length() < 1e-12);
}
