//! The shading contract on the GPU: the compute probe on both of CI's software rasterizers, and
//! rendered extreme scenes against the CPU reference.

use crate::common::{albedo_chain, channel_differences, chapter_scene, gpu, share_within};
use glam::Vec3;
use specular_lab::cpu::reference::render_reference;
use specular_lab::experiments::stability::MIN_CASES;
use specular_lab::experiments::stability::run_stability;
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
        let image = renderer.render_image(gpu(), &scene, w, h).expect("render");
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
