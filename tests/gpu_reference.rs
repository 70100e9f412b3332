//! The GPU floor against the CPU f64 reference renderer.

use crate::common::{albedo_chain, channel_differences, chapter_scene, gpu, share_within};
use specular_lab::cpu::reference::render_reference;
use specular_lab::gpu::FloorRenderer;
use specular_lab::gpu::floor::builtin_sides;
use specular_lab::scene::{ColorMode, Scene};
use specular_lab::shading::Model;

const WIDTH: u32 = 800;
const HEIGHT: u32 = 600;

fn render_gpu(scene: &Scene) -> image::RgbaImage {
    let gpu = gpu();
    let mut renderer = FloorRenderer::new(gpu);
    renderer
        .render_image(gpu, scene, builtin_sides(scene), WIDTH, HEIGHT)
        .expect("render works")
}

fn with_model(scene: &Scene, model: Model) -> Scene {
    Scene {
        model,
        ..scene.clone()
    }
}

/// Signed per-channel difference image a − b of the RGB channels.
fn signed_difference(a: &image::RgbaImage, b: &image::RgbaImage) -> Vec<i16> {
    a.pixels()
        .zip(b.pixels())
        .flat_map(|(pa, pb)| (0..3).map(move |k| i16::from(pa[k]) - i16::from(pb[k])))
        .collect()
}

#[test]
fn phong_minus_blinn_phong_matches_the_reference_within_one_lsb() {
    let scene = chapter_scene();
    let chain = albedo_chain(&scene);
    let phong = with_model(&scene, Model::Phong);
    let blinn = with_model(&scene, Model::BlinnPhong);
    let gpu_diff = signed_difference(&render_gpu(&phong), &render_gpu(&blinn));
    let ref_phong = render_reference(&phong, chain.as_ref(), WIDTH, HEIGHT, 1);
    let ref_blinn = render_reference(&blinn, chain.as_ref(), WIDTH, HEIGHT, 1);
    let ref_diff = signed_difference(&ref_phong.to_rgba8(), &ref_blinn.to_rgba8());
    let mut within = 0usize;
    let mut total = 0usize;
    let mut worst = 0i16;
    for (i, &on_floor) in ref_phong.floor.iter().enumerate() {
        if !on_floor {
            continue;
        }
        for k in 0..3 {
            let d = (gpu_diff[3 * i + k] - ref_diff[3 * i + k]).abs();
            worst = worst.max(d);
            total += 1;
            within += usize::from(d <= 1);
        }
    }
    let share = within as f64 / total as f64;
    eprintln!(
        "Phong − Blinn-Phong: {:.4}% of {total} floor channel values within 1 LSB, worst {worst} LSB",
        100.0 * share
    );
    assert!(total > 100_000, "the floor covers most of the image");
    assert!(share >= 0.999, "only {:.4}% within 1 LSB", 100.0 * share);
}

// Full images differ from the reference only through texture filtering: the GPU's trilinear
// sampler picks its level of detail from 2×2-quad derivatives in reduced precision and filters
// with fixed-point weights (8 bits on lavapipe), while the reference filters in f64. That moves a
// filtered texel by a fraction of an LSB, and after lighting and rounding by up to 2 LSB on a few
// pixels; the lighting itself agrees to 1 LSB (the test above). Measured on lavapipe: all floor
// values within 2 LSB, mean 0.12–0.14 LSB. Hence the tolerance: 99.9% within 2 LSB and a mean
// below 0.3 LSB, which a wrong LOD (one level off moves the mean past 1 LSB) or a wrong colour
// transform would fail.
fn assert_full_image_matches(mode: ColorMode) {
    let scene = Scene {
        color_mode: mode,
        ..chapter_scene()
    };
    let chain = albedo_chain(&scene);
    for model in Model::ALL {
        let scene = with_model(&scene, model);
        let gpu_image = render_gpu(&scene);
        let reference = render_reference(&scene, chain.as_ref(), WIDTH, HEIGHT, 1);
        let diffs = channel_differences(&gpu_image, &reference.to_rgba8(), &reference.floor);
        let mean = diffs.iter().map(|&d| f64::from(d)).sum::<f64>() / diffs.len() as f64;
        let share = share_within(&diffs, 2);
        let worst = diffs.iter().max().copied().unwrap_or(0);
        eprintln!(
            "{} {}: {:.3}% within 2 LSB, mean {mean:.3} LSB, worst {worst} LSB",
            mode.name(),
            model.name(),
            100.0 * share
        );
        assert!(share >= 0.999, "{:.3}% within 2 LSB", 100.0 * share);
        assert!(mean < 0.3, "mean difference {mean:.3} LSB");
        // Off the floor both show the clear colour exactly.
        let off_floor: Vec<bool> = reference.floor.iter().map(|f| !f).collect();
        let background = channel_differences(&gpu_image, &reference.to_rgba8(), &off_floor);
        assert!(background.iter().all(|&d| d <= 1), "background differs");
    }
}

#[test]
fn legacy_full_image_matches_the_reference() {
    assert_full_image_matches(ColorMode::Legacy);
}

#[test]
fn srgb_full_image_matches_the_reference() {
    assert_full_image_matches(ColorMode::Srgb);
}
