//! The comparison view modes: each is the same `FloorRenderer` and `Scene`, composed per mode.

use crate::common::{chapter_scene, gpu};
use egui_kittest::kittest::Queryable as _;
use glam::DVec3;
use specular_lab::cpu::reference::{DifferenceStats, specular_difference};
use specular_lab::gpu::FloorRenderer;
use specular_lab::gpu::floor::builtin_sides;
use specular_lab::scene::{Scene, ViewMode};
use specular_lab::shading::Model;

const W: u32 = 640;
const H: u32 = 400;

fn scene_in(mode: ViewMode) -> Scene {
    let mut scene = chapter_scene();
    scene.view.mode = mode;
    // The light marker belongs to the image in every mode: keep it, it must line up too.
    scene.show_light_marker = true;
    scene
}

fn single(scene: &Scene, model: Model) -> Scene {
    let mut s = scene.clone();
    s.view.mode = ViewMode::Single;
    s.model = model;
    s
}

fn render(renderer: &mut FloorRenderer, scene: &Scene, w: u32, h: u32) -> image::RgbaImage {
    renderer
        .render_image(gpu(), scene, builtin_sides(scene), w, h)
        .expect("render")
}

/// Pixels of `b` that differ from `a`'s columns starting at `ax`, and the largest channel
/// difference.
fn compare_columns(a: &image::RgbaImage, ax: u32, b: &image::RgbaImage) -> (usize, u8) {
    let mut differing = 0;
    let mut worst = 0;
    for y in 0..b.height() {
        for x in 0..b.width() {
            let (pa, pb) = (a.get_pixel(ax + x, y), b.get_pixel(x, y));
            if pa != pb {
                differing += 1;
                worst = (0..4).map(|k| pa[k].abs_diff(pb[k])).fold(worst, u8::max);
            }
        }
    }
    (differing, worst)
}

#[test]
fn side_by_side_halves_equal_single_renders_of_the_same_size() {
    let mut renderer = FloorRenderer::new(gpu());
    let scene = scene_in(ViewMode::SideBySide);
    let both = render(&mut renderer, &scene, W, H);
    let left_w = W / 2;
    let phong = render(&mut renderer, &single(&scene, Model::Phong), left_w, H);
    let blinn = render(
        &mut renderer,
        &single(&scene, Model::BlinnPhong),
        W - left_w,
        H,
    );
    // Same pipeline, same camera at the same aspect, the viewport offset by whole pixels: the
    // rasterizer samples the same positions. The left half (offset 0) is pixel-exact. The right
    // half's offset moves the origin of lavapipe's attribute interpolation, which rounds the
    // interpolated uv in its last bit and now and then moves a filtered texel across a rounding
    // boundary: measured 15 of 128 000 pixels off by exactly 1 LSB. Hence: at most 1 LSB, on at
    // most 0.1% of the pixels.
    let (left_differing, _) = compare_columns(&both, 0, &phong);
    assert_eq!(left_differing, 0);
    let (right_differing, worst) = compare_columns(&both, left_w, &blinn);
    eprintln!("side by side: right half {right_differing} pixels differ, worst {worst} LSB");
    assert!(worst <= 1, "worst {worst} LSB");
    assert!(right_differing * 1000 <= (blinn.width() * H) as usize);
}

#[test]
fn wipe_shows_phong_left_of_the_divider_and_blinn_phong_right_of_it() {
    let mut renderer = FloorRenderer::new(gpu());
    let phong = render(&mut renderer, &single(&chapter_scene(), Model::Phong), W, H);
    let blinn = render(
        &mut renderer,
        &single(&chapter_scene(), Model::BlinnPhong),
        W,
        H,
    );
    // The first Blinn-Phong column, by hand: the divider sits at position × width, rounded to
    // the nearest column (0.123 · 640 = 78.72 → 79; f32's 0.3 is 192.000 008 → 192).
    for (position, divider) in [
        (0.0, 0),
        (0.123, 79),
        (0.25, 160),
        (0.3, 192),
        (0.5, 320),
        (0.8, 512),
        (1.0, W),
    ] {
        let mut scene = scene_in(ViewMode::Wipe);
        scene.show_light_marker = false;
        scene.view.wipe_position = position;
        let wiped = render(&mut renderer, &scene, W, H);
        for y in (0..H).step_by(7) {
            for x in 0..W {
                let expected = if x < divider { &phong } else { &blinn };
                assert_eq!(
                    wiped.get_pixel(x, y),
                    expected.get_pixel(x, y),
                    "position {position}, pixel ({x}, {y}), divider {divider}"
                );
            }
        }
        // A divider one column off must show: the two models differ in both columns beside it
        // on some of the rows checked.
        for x in [divider.saturating_sub(1), divider.min(W - 1)] {
            let distinct = (0..H)
                .step_by(7)
                .filter(|&y| phong.get_pixel(x, y) != blinn.get_pixel(x, y))
                .count();
            assert!(distinct > 0, "position {position}: column {x} cannot tell");
        }
    }
}

/// The chapter camera's floor point at pixel centre (px + 0.5, py + 0.5) of a `W` × `H`
/// target, by hand: a pinhole at the eye looking along −z with the scene's vertical field of
/// view, its ray met with the floor plane and kept on the floor's square.
fn hand_floor_point(scene: &Scene, px: u32, py: u32) -> Option<DVec3> {
    assert_eq!((scene.camera.yaw_deg, scene.camera.pitch_deg), (-90.0, 0.0));
    let eye = scene.camera.position.as_dvec3();
    let tan = (0.5 * f64::from(scene.camera.fov_y_deg)).to_radians().tan();
    let ndc_x = 2.0 * (f64::from(px) + 0.5) / f64::from(W) - 1.0;
    let ndc_y = 1.0 - 2.0 * (f64::from(py) + 0.5) / f64::from(H);
    let dir = DVec3::new(ndc_x * tan * f64::from(W) / f64::from(H), ndc_y * tan, -1.0);
    let t = (f64::from(scene.floor.height) - eye.y) / dir.y;
    let p = eye + t * dir;
    let half = 0.5 * f64::from(scene.floor.size);
    (t > 0.0 && p.x.abs() <= half && p.z.abs() <= half).then_some(p)
}

/// Phong − Blinn-Phong at floor point `p` by the chapter's formulas: strength · max(V·R, 0)^8
/// with R = 2(N·L)N − L against strength · max(N·H, 0)^32 with H = normalize(L + V).
fn hand_difference(scene: &Scene, p: DVec3) -> f64 {
    let n = DVec3::Y;
    let l = (scene.light.position.as_dvec3() - p).normalize();
    let v = (scene.camera.position.as_dvec3() - p).normalize();
    let m = &scene.material;
    let phong = v
        .dot(2.0 * n.dot(l) * n - l)
        .max(0.0)
        .powf(f64::from(m.phong_shininess));
    let blinn = n
        .dot((l + v).normalize())
        .max(0.0)
        .powf(f64::from(m.blinn_phong_shininess));
    f64::from(m.specular_strength) * (phong - blinn)
}

#[test]
fn difference_view_matches_the_hand_computed_difference_and_its_numbers() {
    let mut scene = scene_in(ViewMode::Difference);
    scene.show_light_marker = false;
    scene.view.difference_scale = 0.05;
    assert!(!scene.material.normalized);
    assert_eq!(
        (
            scene.material.phong_shininess,
            scene.material.blinn_phong_shininess
        ),
        (8.0, 32.0)
    );
    let mut renderer = FloorRenderer::new(gpu());
    let heat = render(&mut renderer, &scene, W, H);

    // The numbers shown: the reference's difference statistics.
    let stats = specular_difference(&scene, W, H);
    // The legend's colours, as the README's screenshot shows them: Phong orange where Phong is
    // brighter, Blinn-Phong blue where it is, black where they agree, full colour at ±scale.
    let orange = [235.0, 140.0, 45.0];
    let blue = [70.0, 150.0, 240.0];
    let scale = f64::from(scene.view.difference_scale);
    let mut max_abs = 0.0f64;
    let mut within = 0usize;
    let mut floor = 0usize;
    let mut signs = [0usize; 2];
    for py in 0..H {
        for px in 0..W {
            let Some(p) = hand_floor_point(&scene, px, py) else {
                continue;
            };
            floor += 1;
            let d = hand_difference(&scene, p);
            max_abs = max_abs.max(d.abs());
            let t = (d / scale).clamp(-1.0, 1.0);
            let (colour, weight) = if t >= 0.0 { (orange, t) } else { (blue, -t) };
            if t.abs() > 0.5 {
                signs[usize::from(t < 0.0)] += 1;
            }
            let pixel = heat.get_pixel(px, py);
            // 1 LSB: the GPU evaluates the lobes in f32 and rounds to 8 bits.
            let ok = (0..3).all(|k| {
                let expected = (colour[k] * weight).round();
                (f64::from(pixel[k]) - expected).abs() <= 1.0
            });
            within += usize::from(ok);
        }
    }
    eprintln!(
        "difference: max |Δ| {:.6} (stats {:.6}), {floor} floor pixels, {:.4}% within 1 LSB, \
         {} clearly orange, {} clearly blue",
        max_abs,
        stats.max_abs,
        100.0 * within as f64 / floor as f64,
        signs[0],
        signs[1]
    );
    assert_eq!(stats.pixels, floor);
    // Two f64 evaluations of the same formulas: ~1e-15 apart.
    assert!((stats.max_abs - max_abs).abs() < 1e-9);
    assert!(max_abs > 0.01, "the chapter's models differ visibly");
    // Phong is clearly brighter on a large part of the floor: a heat map that drew nothing, or
    // drew those pixels blue, fails. (In the chapter's scene Blinn-Phong is nowhere brighter by
    // half the scale, so the blue side is checked only through `ok`.)
    assert!(signs[0] > 10_000, "{signs:?}");
    // The rest, as for the other GPU-against-f64 checks: f32 rounding puts a handful of pixels
    // on the other side of an 8-bit rounding boundary.
    assert!(within as f64 >= 0.999 * floor as f64);
}

#[test]
fn switching_view_modes_builds_each_pipeline_once() {
    let mut renderer = FloorRenderer::new(gpu());
    let modes = ViewMode::ALL;
    for mode in modes {
        render(&mut renderer, &scene_in(mode), 96, 64);
    }
    let first = renderer.resources();
    for _ in 0..2 {
        for mode in modes {
            render(&mut renderer, &scene_in(mode), 96, 64);
        }
    }
    let again = renderer.resources();
    assert_eq!(first.pipelines_built, again.pipelines_built);
    assert_eq!(first.pipeline_keys.len(), first.pipelines_built);
    // Phong, Blinn-Phong (textured) and the heat map (untextured).
    assert_eq!(first.pipelines_built, 3, "{:?}", first.pipeline_keys);
}

/// The difference figures shown and whether they are for the app's scene.
fn figures(app: &specular_lab::app::SpecularApp) -> Option<(DifferenceStats, bool)> {
    app.viewport()
        .and_then(|v| v.difference_figures(&app.scene))
}

/// The app in the difference view at 1280×800, once its first figures are in.
fn difference_view_with_figures() -> egui_kittest::Harness<'static, specular_lab::app::SpecularApp>
{
    let mut harness = crate::common::app_harness(eframe::egui::vec2(1280.0, 800.0));
    harness.state_mut().scene.view.mode = ViewMode::Difference;
    harness.step();
    crate::common::run_until(&mut harness, "the difference figures", |app| {
        figures(app).is_some_and(|(_, current)| current)
    });
    harness
}

/// The difference view's figures come from a background job, never from the frame that
/// shows them: the first frame has none, they arrive equal to the f64 reference at the view's
/// own size, and a moved light marks them as out of date until the new ones are in.
#[test]
fn the_difference_figures_are_computed_in_the_background_and_marked_while_out_of_date() {
    let mut harness = difference_view_with_figures();
    let [w, h] = harness.state().viewport().expect("viewport").full_size();
    let expected = specular_difference(&harness.state().scene, w, h);
    let (stats, current) = figures(harness.state()).expect("figures");
    assert!(current);
    assert_eq!(stats, expected);
    // A moved light: the figures shown are the old ones, marked, until the new ones are in.
    harness.state_mut().scene.light.position.x += 0.5;
    let (old, current) = figures(harness.state()).expect("figures");
    assert_eq!(old, expected);
    assert!(!current, "figures of the old light must be marked");
    crate::common::run_until(&mut harness, "the new difference figures", |app| {
        figures(app).is_some_and(|(_, current)| current)
    });
    let moved = specular_difference(&harness.state().scene, w, h);
    assert_eq!(figures(harness.state()).expect("figures").0, moved);
    assert_ne!(moved, expected);
}

/// A drag in the difference view starts no difference-figure job (the f64 reference would take
/// the cores the drag's frames need): the figures shown are marked out of date until the
/// release, and the release computes the drag's last scene.
#[test]
fn a_drag_in_the_difference_view_defers_its_figures_to_the_release() {
    let mut harness = difference_view_with_figures();
    let runs = |h: &egui_kittest::Harness<'_, specular_lab::app::SpecularApp>| {
        h.state().viewport().expect("viewport").difference_runs()
    };
    let before = runs(&harness);
    let x_before = harness.state().scene.light.position.x;
    // Drag the light's x slider by hand, holding the button over several frames.
    let rail = harness
        .get_by_role_and_label(eframe::egui::accesskit::Role::Slider, "light x")
        .rect();
    let from = eframe::egui::pos2(rail.left() + 20.0, rail.center().y);
    harness.hover_at(from);
    harness.step();
    harness.drag_at(from);
    harness.step();
    for i in 1..=6u8 {
        harness.hover_at(from + eframe::egui::vec2(8.0 * f32::from(i), 0.0));
        harness.step();
        assert_eq!(
            runs(&harness),
            before,
            "a job started during the drag (frame {i})"
        );
    }
    let moved = harness.state().scene.light.position.x;
    assert!(
        moved > x_before,
        "the drag moved the light: {x_before} → {moved}"
    );
    let (_, current) = figures(harness.state()).expect("figures");
    assert!(
        !current,
        "the figures of the light before the drag must be marked"
    );
    harness.drop_at(from + eframe::egui::vec2(48.0, 0.0));
    crate::common::run_until(
        &mut harness,
        "the figures of the drag's last scene",
        |app| figures(app).is_some_and(|(_, current)| current),
    );
    assert_eq!(
        runs(&harness),
        before + 1,
        "one job, for the scene the drag ended on"
    );
}

/// The view's image is opaque in every mode, so the central panel's background need not be
/// painted under it (`app::central_fill`): every pixel's alpha is 255.
#[test]
fn the_views_image_is_opaque_in_every_mode() {
    for mode in ViewMode::ALL {
        let mut harness = crate::common::app_harness(eframe::egui::vec2(1000.0, 640.0));
        harness.state_mut().scene.view.mode = mode;
        crate::common::run_until(&mut harness, "a rendered view", |app| {
            app.viewport().is_some_and(|v| v.render_count() > 0)
        });
        harness.run();
        let image = harness
            .state_mut()
            .viewport_mut()
            .expect("viewport")
            .read_image()
            .expect("the view's image");
        let translucent = image.pixels().filter(|p| p.0[3] != 255).count();
        assert_eq!(translucent, 0, "{mode:?}: {translucent} pixels not opaque");
    }
}
