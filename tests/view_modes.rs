//! The comparison view modes: each is the same `FloorRenderer` and `Scene`, composed per mode.

use crate::common::{chapter_scene, gpu};
use specular_lab::cpu::reference::{quantize, render_reference, specular_difference};
use specular_lab::gpu::FloorRenderer;
use specular_lab::scene::model_colors::difference_color;
use specular_lab::scene::wipe_divider;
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
    renderer.render_image(gpu(), scene, w, h).expect("render")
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
    for position in [0.0, 0.25, 0.5, 0.8, 1.0] {
        let mut scene = scene_in(ViewMode::Wipe);
        scene.show_light_marker = false;
        scene.view.wipe_position = position;
        let wiped = render(&mut renderer, &scene, W, H);
        let divider = wipe_divider(position, W);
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
    }
}

#[test]
fn difference_view_matches_the_reference_and_its_numbers() {
    let mut scene = scene_in(ViewMode::Difference);
    scene.show_light_marker = false;
    scene.view.difference_scale = 0.05;
    let mut renderer = FloorRenderer::new(gpu());
    let heat = render(&mut renderer, &scene, W, H);

    // The numbers shown: from the reference's difference statistics…
    let stats = specular_difference(&scene, W, H);
    // …cross-checked against two independent reference renders' specular buffers.
    let phong = render_reference(&single(&scene, Model::Phong), None, W, H, 1);
    let blinn = render_reference(&single(&scene, Model::BlinnPhong), None, W, H, 1);
    let mut max_abs = 0.0f64;
    let mut within = 0usize;
    let mut floor = 0usize;
    for (i, &on_floor) in phong.floor.iter().enumerate() {
        if !on_floor {
            continue;
        }
        floor += 1;
        let d = phong.specular[i] - blinn.specular[i];
        max_abs = max_abs.max(d.abs());
        let expected = difference_color(d / f64::from(scene.view.difference_scale));
        let pixel = heat.get_pixel(i as u32 % W, i as u32 / W);
        let ok = (0..3).all(|k| pixel[k].abs_diff(quantize(expected[k])) <= 1);
        within += usize::from(ok);
    }
    eprintln!(
        "difference: max |Δ| {:.6} (stats {:.6}), {floor} floor pixels, {:.4}% within 1 LSB",
        max_abs,
        stats.max_abs,
        100.0 * within as f64 / floor as f64
    );
    assert_eq!(stats.pixels, floor);
    assert!((stats.max_abs - max_abs).abs() < 1e-12);
    assert!(max_abs > 0.01, "the chapter's models differ visibly");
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
