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
/// chapter's camera, by hand (see [`hand_floor_point`]).
fn hand_picked_point(scene: &Scene, px: u32, py: u32) -> Option<DVec3> {
    hand_floor_point(scene, [W, H], [f64::from(px) + 0.5, f64::from(py) + 0.5])
}

/// The floor point seen at pixel coordinate `pixel` of a `size` view of the chapter's camera,
/// by hand: a pinhole at the eye looking along −z (yaw −90°, pitch 0) with the scene's vertical
/// field of view, its ray intersected with the plane y = floor height and kept if it lands on
/// the floor's square. Written out here, not taken from `reference::Rays`.
pub(crate) fn hand_floor_point(scene: &Scene, size: [u32; 2], pixel: [f64; 2]) -> Option<DVec3> {
    assert_eq!((scene.camera.yaw_deg, scene.camera.pitch_deg), (-90.0, 0.0));
    let [w, h] = size.map(f64::from);
    let eye = scene.camera.position.as_dvec3();
    let tan = (0.5 * f64::from(scene.camera.fov_y_deg)).to_radians().tan();
    let aspect = w / h;
    let ndc_x = 2.0 * pixel[0] / w - 1.0;
    let ndc_y = 1.0 - 2.0 * pixel[1] / h;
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
pub(crate) fn hand_specular(scene: &Scene, model: Model, p: DVec3) -> f64 {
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

#[test]
fn a_floor_point_projects_back_onto_its_pixel_centre() {
    use specular_lab::analysis::inspector::project_to_pixel;
    let scene = chapter_scene();
    let mut checked = 0;
    for (px, py) in [(100, 120), (30, 80), (180, 140), (5, 149)] {
        let Some(point) = hand_picked_point(&scene, px, py) else {
            continue;
        };
        checked += 1;
        let [x, y] = project_to_pixel(&scene, W, H, point).expect("in front of the eye");
        let (ex, ey) = (f64::from(px) + 0.5, f64::from(py) + 0.5);
        assert!(
            (x - ex).abs() < 1e-6 && (y - ey).abs() < 1e-6,
            "pixel ({px}, {py}): projected to ({x}, {y})"
        );
    }
    assert!(checked >= 3, "{checked} pixels on the floor");
    // Behind the eye there is no pixel.
    let behind = scene.camera.position.as_dvec3() + DVec3::new(0.0, 0.0, 1.0);
    assert!(project_to_pixel(&scene, W, H, behind).is_none());
}

mod in_the_app {
    use crate::common::{self, click_at};
    use eframe::egui;
    use egui_kittest::kittest::Queryable as _;
    use specular_lab::app::INSPECTOR_WINDOW;
    use specular_lab::scene::ViewMode;
    use specular_lab::shading::Model;

    /// The centres of the inspected point's discs drawn in the last frame.
    fn marker_centres(
        harness: &egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
    ) -> Vec<egui::Pos2> {
        crate::common::viewport_marker_centres(harness.output())
    }

    #[test]
    fn the_picked_point_is_marked_on_its_pixel_with_its_vectors() {
        let mut harness = common::app_harness(egui::vec2(1280.0, 800.0));
        harness.run();
        assert!(
            marker_centres(&harness).is_empty(),
            "nothing picked, nothing marked"
        );
        let rect = harness.state().viewport().expect("viewport").rect();
        let at = rect.center() + egui::vec2(0.12 * rect.width(), 0.3 * rect.height());
        click_at(&mut harness, at);
        assert!(
            harness.state().inspector.point.is_some(),
            "the click picked a point"
        );
        let centres = marker_centres(&harness);
        assert_eq!(centres.len(), 1, "{centres:?}");
        // The marker sits where the click was: the viewport keeps its rect from the click's
        // frame to the mark's (see the next test), so the projected point is the clicked pixel.
        // Within one point: the pick takes the pixel under the pointer, the pointer is anywhere
        // inside it.
        assert!(
            (centres[0] - at).length() <= 1.0,
            "marker at {:?}, clicked at {at:?}",
            centres[0]
        );
        // And the floor point under the marker's centre is the inspected one, to within what one
        // pixel spans there.
        let app = harness.state();
        let v = app.viewport().expect("viewport");
        let (size, r, ppp) = (v.size(), v.rect(), harness.ctx.pixels_per_point());
        let floor_at = |pos: egui::Pos2| {
            let d = (pos - r.min) * ppp;
            specular_lab::app::pick(&app.scene, size, [f64::from(d.x), f64::from(d.y)])
                .expect("the marker is on the floor")
        };
        let picked = app.inspector.point.expect("picked");
        let under = floor_at(centres[0]);
        let one_pixel = (floor_at(centres[0] + egui::vec2(1.0, 0.0)) - under)
            .length()
            .max((floor_at(centres[0] + egui::vec2(0.0, 1.0)) - under).length());
        let off = (under - picked).length() / one_pixel;
        eprintln!(
            "marker at {:?}: {off:.3} px from the picked point",
            centres[0]
        );
        assert!(off <= 1.0, "{off} px off");
        // N, L, R and H, labelled beside their arrows.
        let texts: Vec<String> = common::painted_texts(harness.output())
            .into_iter()
            .filter(|(r, _)| rect.contains(r.center()))
            .map(|(_, t)| t)
            .collect();
        for name in ["N", "L", "R", "H"] {
            assert!(
                texts.iter().any(|t| t == name),
                "{name} missing in {texts:?}"
            );
        }
        // Side by side marks it in both halves, each its own view of the same point.
        harness.state_mut().scene.view.mode = ViewMode::SideBySide;
        harness.run();
        let centres = marker_centres(&harness);
        assert_eq!(centres.len(), 2, "{centres:?}");
        assert!(centres[0].x < rect.center().x && centres[1].x > rect.center().x);
    }

    #[test]
    fn wipe_and_difference_pick_over_the_whole_view_and_show_both_models_values() {
        // Wipe and difference draw one view over the whole viewport (only side by side splits
        // it), so a click on either side of the divider picks the floor point of that pixel of
        // the full-width view, and the window reports both models there, whichever side the
        // click was on.
        for mode in [ViewMode::Wipe, ViewMode::Difference] {
            let mut harness = common::app_harness(egui::vec2(1280.0, 800.0));
            harness.state_mut().scene.view.mode = mode;
            harness.run();
            let rect = harness.state().viewport().expect("viewport").rect();
            for (side, dx) in [("left", -0.25), ("right", 0.25)] {
                let at = rect.center() + egui::vec2(dx * rect.width(), 0.3 * rect.height());
                click_at(&mut harness, at);
                let app = harness.state();
                let picked = app.inspector.point.expect("the click picked a point");
                let v = app.viewport().expect("viewport");
                let (size, r, ppp) = (v.size(), v.rect(), harness.ctx.pixels_per_point());
                let by_hand = |pos: egui::Pos2| {
                    let d = (pos - r.min) * ppp;
                    super::hand_floor_point(&app.scene, size, [f64::from(d.x), f64::from(d.y)])
                        .expect("on the floor")
                };
                let expected = by_hand(at);
                // Both are one ray–plane intersection through the same pointer position in
                // f64, measured in what one pixel spans on the floor there: they agree to
                // ~1e-12 px; 0.01 px leaves room for the f32 pointer positions. A half-width
                // view puts it ~40 pixels away.
                let one_pixel = (by_hand(at + egui::vec2(1.0, 0.0)) - expected)
                    .length()
                    .max((by_hand(at + egui::vec2(0.0, 1.0)) - expected).length());
                let off = (picked - expected).length() / one_pixel;
                eprintln!("{mode:?} {side}: picked {picked}, by hand {expected}: {off:.3} px");
                assert!(off <= 0.01, "{mode:?} {side}: {off} px off");
                for (model, name) in [(Model::Phong, "Phong"), (Model::BlinnPhong, "Blinn-Phong")] {
                    let value = super::hand_specular(&app.scene, model, picked);
                    let label = format!("{name} specular {value:.5}");
                    assert!(
                        harness.query_by_label(&label).is_some(),
                        "{mode:?} {side}: no \"{label}\" in the inspector"
                    );
                }
            }
        }
    }

    #[test]
    fn the_viewport_keeps_its_place_in_every_frame_of_a_pick() {
        // A point is picked in one frame and marked in the next: if the viewport's rect moved
        // between the two (a side panel's content wider than the panel for a frame), the mark
        // lands points away from the pixel that was clicked.
        let mut harness = common::app_harness(egui::vec2(1280.0, 800.0));
        harness.run();
        let rect_now = |h: &egui_kittest::Harness<'_, specular_lab::app::SpecularApp>| {
            h.state().viewport().expect("viewport").rect()
        };
        let first = rect_now(&harness);
        let at = first.center() + egui::vec2(0.12 * first.width(), 0.3 * first.height());
        let mut rects = vec![first];
        harness.hover_at(at);
        harness.step();
        rects.push(rect_now(&harness));
        harness.drag_at(at);
        harness.step();
        rects.push(rect_now(&harness));
        harness.drop_at(at);
        for _ in 0..6 {
            harness.step();
            rects.push(rect_now(&harness));
        }
        // Shift-hover inspects too; and the view modes change what the plots list.
        harness.state_mut().scene.view.mode = ViewMode::SideBySide;
        for _ in 0..3 {
            harness.step();
            rects.push(rect_now(&harness));
        }
        assert!(
            harness.state().inspector.point.is_some(),
            "the click picked a point"
        );
        eprintln!("{rects:?}");
        for (frame, r) in rects.iter().enumerate() {
            assert_eq!(
                *r, first,
                "frame {frame}: the viewport moved from {first:?}"
            );
        }
    }

    #[test]
    fn hovering_with_shift_held_inspects_the_point_under_the_pointer() {
        // Shift-hover inspects without a click, and follows the pointer: two hovers, two points,
        // each the floor point of its own pixel (by hand, as the click test above).
        let mut harness = common::app_harness(egui::vec2(1280.0, 800.0));
        harness.run();
        let rect = harness.state().viewport().expect("viewport").rect();
        harness.hover_at(rect.center() + egui::vec2(0.0, 0.3 * rect.height()));
        harness.run();
        assert!(
            harness.state().inspector.point.is_none(),
            "a hover without Shift inspects nothing"
        );
        let mut points = Vec::new();
        harness.event(egui::Event::ModifiersChanged(egui::Modifiers::SHIFT));
        for dx in [-0.2, 0.2] {
            let at = rect.center() + egui::vec2(dx * rect.width(), 0.3 * rect.height());
            harness.hover_at(at);
            harness.run();
            let app = harness.state();
            let picked = app.inspector.point.expect("Shift-hover picked a point");
            let v = app.viewport().expect("viewport");
            let d = (at - v.rect().min) * harness.ctx.pixels_per_point();
            let by_hand =
                super::hand_floor_point(&app.scene, v.size(), [f64::from(d.x), f64::from(d.y)])
                    .expect("on the floor");
            assert!(
                (picked - by_hand).length() < 1e-6,
                "picked {picked}, by hand {by_hand}"
            );
            points.push(picked);
        }
        assert!(
            points[0].x < points[1].x,
            "the inspection follows the pointer"
        );
    }

    #[test]
    fn the_inspector_window_opens_beside_the_viewport() {
        let mut harness = common::app_harness(egui::vec2(1280.0, 800.0));
        harness.run();
        let viewport = harness.state().viewport().expect("viewport").rect();
        click_at(
            &mut harness,
            viewport.center() + egui::vec2(0.0, 0.3 * viewport.height()),
        );
        let window = harness
            .ctx
            .memory(|m| m.area_rect(egui::Id::unique(INSPECTOR_WINDOW)))
            .expect("the inspector window is shown");
        eprintln!("viewport {viewport:?}, inspector {window:?}");
        assert!(
            !window.intersects(viewport),
            "{window:?} lies over the viewport {viewport:?}"
        );
        assert!(
            harness.ctx.content_rect().contains_rect(window),
            "{window:?} is off screen"
        );
    }
}
