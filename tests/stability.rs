//! The shading contract on the GPU: the compute probe on both of CI's software rasterizers, and
//! rendered extreme scenes against the CPU reference.

use crate::common::{albedo_chain, channel_differences, chapter_scene, gpu, share_within};
use glam::Vec3;
use specular_lab::cpu::reference::render_reference;
use specular_lab::experiments::stability::MIN_CASES;
use specular_lab::experiments::stability::run_stability;
use specular_lab::gpu::floor::builtin_sides;
use specular_lab::gpu::{FloorRenderer, GpuContext};
use specular_lab::scene::Scene;
use specular_lab::shading::Model;

fn probe_on(backends: wgpu::Backends) {
    let gpu = GpuContext::headless(Some(backends)).unwrap_or_else(|e| panic!("{e}"));
    let report = run_stability(&gpu).expect("the probe runs");
    eprintln!("{}", report.to_table());
    assert!(
        report.total_cases >= 1_000_000 && report.total_cases >= MIN_CASES,
        "the probe ran on only {} cases",
        report.total_cases
    );
    assert!(
        report.passed(),
        "{} breaks the contract",
        gpu.adapter_summary()
    );
}

#[test]
fn probe_meets_the_contract_on_vulkan() {
    probe_on(wgpu::Backends::VULKAN);
}

#[test]
fn probe_meets_the_contract_on_gl() {
    probe_on(wgpu::Backends::GL);
}

/// Renders `scene` for both models on the GPU and the reference; the specular-bearing image
/// must agree within 1 LSB on at least 99.9% of floor channel values.
fn assert_extreme_scene(name: &str, scene: &Scene) {
    let chain = albedo_chain(scene);
    let (w, h) = (400, 300);
    let mut renderer = FloorRenderer::new(gpu());
    for model in Model::ALL {
        let scene = Scene {
            model,
            ..scene.clone()
        };
        scene.validate().expect("a valid extreme scene");
        let image = renderer
            .render_image(gpu(), &scene, builtin_sides(&scene), w, h)
            .expect("render");
        let reference = render_reference(&scene, chain.as_ref(), w, h, 1);
        let diffs = channel_differences(&image, &reference.to_rgba8(), &reference.floor);
        // Texture filtering alone may differ by up to 2 LSB (see gpu_reference.rs); to isolate
        // the lighting these scenes use an untextured floor.
        let share = share_within(&diffs, 1);
        eprintln!(
            "{name} {}: {:.4}% of {} floor values within 1 LSB",
            model.name(),
            100.0 * share,
            diffs.len()
        );
        assert!(!diffs.is_empty(), "{name}: the floor is in view");
        assert!(
            share >= 0.999,
            "{name} {}: {:.4}%",
            model.name(),
            100.0 * share
        );
    }
}

fn untextured() -> Scene {
    let mut scene = chapter_scene();
    scene.floor.textured = false;
    // Brighter specular so that errors in the lobe would show in 8 bits.
    scene.material.specular_strength = 1.0;
    scene.material.ambient = 0.0;
    scene
}

#[test]
fn shininess_zero_and_1e7_match_the_reference() {
    for n in [0.0, 1e7] {
        let mut scene = untextured();
        scene.material.phong_shininess = n;
        scene.material.blinn_phong_shininess = n;
        // Look down at the mirror point so the 1e7 highlight lands on a pixel centre's
        // neighbourhood.
        scene.camera.position = Vec3::new(0.0, 1.0, 1.0);
        scene.camera.pitch_deg = -45.0;
        assert_extreme_scene(&format!("shininess {n}"), &scene);
    }
}

#[test]
fn light_on_and_below_the_floor_match_the_reference() {
    for y in [-0.5, -0.8] {
        let mut scene = untextured();
        scene.light.position = Vec3::new(0.3, y, -1.0);
        assert_extreme_scene(&format!("light at y = {y}"), &scene);
    }
}

#[test]
fn camera_at_grazing_height_matches_the_reference() {
    let mut scene = untextured();
    scene.camera.position = Vec3::new(0.0, -0.499, 3.0);
    scene.light.position = Vec3::new(0.0, -0.3, -2.0);
    assert_extreme_scene("grazing camera", &scene);
}

/// The n = 1e7 highlight is narrower than a pixel (its lobe falls to 1/e within
/// sqrt(2/n) ≈ 4.5e-4 rad of the mirror direction, a pixel here spans 2.8e-3 rad): the share of
/// values within 1 LSB over the whole floor cannot see whether it is drawn. So aim the camera
/// at the mirror point, put that on the centre pixel of an odd-sized target, and check that
/// very pixel and its neighbours against values worked out by hand.
#[test]
fn the_1e7_highlight_is_the_centre_pixel_with_its_hand_computed_value() {
    let (w, h) = (401u32, 301u32);
    let mut scene = untextured();
    scene.material.phong_shininess = 1e7;
    scene.material.blinn_phong_shininess = 1e7;
    // Dim enough that diffuse + specular stays below 1: a clamped pixel would hide the value.
    scene.material.specular_strength = 0.4;
    // Light 0.5 above the floor at the origin, eye 1 above it at z = 3: the mirror point is a
    // third of the way from the light's foot to the eye's, (0, −0.5, 1). The eye looks at it
    // along (0, −1, −2): pitch −atan(1/2).
    scene.light.position = Vec3::new(0.0, 0.0, 0.0);
    scene.camera.position = Vec3::new(0.0, 0.5, 3.0);
    scene.camera.yaw_deg = -90.0;
    scene.camera.pitch_deg = -(0.5f64.atan().to_degrees()) as f32;
    // By hand at the mirror point: N·L = 0.5 / |(0, 0.5, −1)| = 1/√5 for the diffuse term, and
    // V·R = N·H = 1 there, so the lobe is 1 in both models (the centre ray misses the exact
    // mirror point only by the f32 rounding of the pitch, ~1e-7 rad: n·α²/2 < 1e-6).
    let diffuse = 1.0 / 5f64.sqrt();
    let strength = f64::from(scene.material.specular_strength);
    let peak = ((diffuse + strength) * 255.0).round();
    // Without the specular term the centre pixel reads the diffuse term alone.
    let off_peak = (diffuse * 255.0).round();
    assert!(peak < 255.0 && peak - off_peak > 50.0, "{peak} {off_peak}");
    let mut renderer = FloorRenderer::new(gpu());
    for model in Model::ALL {
        let scene = Scene {
            model,
            ..scene.clone()
        };
        scene.validate().expect("a valid scene");
        let image = renderer
            .render_image(gpu(), &scene, builtin_sides(&scene), w, h)
            .expect("render");
        let (cx, cy) = (w / 2, h / 2);
        let value = |x: u32, y: u32| f64::from(image.get_pixel(x, y)[0]);
        eprintln!(
            "{}: centre {} (by hand {peak})",
            model.name(),
            value(cx, cy)
        );
        // 1 LSB: f32 shading and 8-bit rounding; a lost or shifted highlight is ≥ 50 LSB off.
        assert!(
            (value(cx, cy) - peak).abs() <= 1.0,
            "{}: centre {} vs {peak}",
            model.name(),
            value(cx, cy)
        );
        // And it is the only pixel the specular term lights: against the same view without
        // specular, nothing else differs by more than rounding.
        let dark = Scene {
            material: specular_lab::scene::Material {
                specular_strength: 0.0,
                ..scene.material.clone()
            },
            ..scene.clone()
        };
        let unlit = renderer
            .render_image(gpu(), &dark, builtin_sides(&dark), w, h)
            .expect("render");
        let lit: Vec<(u32, u32)> = image
            .enumerate_pixels()
            .filter(|&(x, y, p)| p[0].abs_diff(unlit.get_pixel(x, y)[0]) > 1)
            .map(|(x, y, _)| (x, y))
            .collect();
        assert_eq!(lit, [(cx, cy)], "{}: the lit pixels", model.name());
        let centre_unlit = f64::from(unlit.get_pixel(cx, cy)[0]);
        assert!(
            (centre_unlit - off_peak).abs() <= 1.0,
            "{}: centre without specular {centre_unlit} vs {off_peak}",
            model.name()
        );
    }
}
