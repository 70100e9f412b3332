//! What each scene builds on the GPU: pipelines by key, and only the resources it needs.

// Each scene is the default with one thing changed: say which, field by field.
#![allow(clippy::field_reassign_with_default)]

use crate::common::gpu;
use specular_lab::gpu::FloorRenderer;
use specular_lab::gpu::floor::builtin_sides;
use specular_lab::gpu::floor::{PipelineKey, RenderVariant, ResourceReport, Shade};
use specular_lab::scene::{ColorMode, Scene, ViewMode};
use specular_lab::shading::Model;

fn resources_of(scenes: &[Scene]) -> ResourceReport {
    let mut renderer = FloorRenderer::new(gpu());
    for scene in scenes {
        renderer
            .render_image(gpu(), scene, builtin_sides(scene), 64, 48)
            .expect("render");
    }
    renderer.resources()
}

fn key(shade: Shade, textured: bool) -> PipelineKey {
    PipelineKey {
        shade,
        textured,
        srgb: false,
        normalized: false,
        variant: RenderVariant::default(),
        model: None,
    }
}

#[test]
fn the_chapter_scene_builds_one_textured_phong_pipeline() {
    let r = resources_of(&[Scene::default()]);
    eprintln!("chapter: {r:?}");
    assert_eq!(r.pipeline_keys, [key(Shade::Phong, true)]);
    assert_eq!(r.albedo_texture, Some((1024, 1024, 11)));
    assert!(r.sampler);
    assert_eq!(r.uniform_slots, 1);
    assert!(r.marker);
}

#[test]
fn an_untextured_blinn_phong_floor_binds_no_texture_and_builds_no_marker() {
    let mut scene = Scene::default();
    scene.model = Model::BlinnPhong;
    scene.floor.textured = false;
    scene.show_light_marker = false;
    let r = resources_of(&[scene]);
    eprintln!("untextured Blinn-Phong: {r:?}");
    assert_eq!(r.pipeline_keys, [key(Shade::BlinnPhong, false)]);
    assert_eq!(r.albedo_texture, None);
    assert!(!r.sampler);
    assert!(!r.marker);
    assert_eq!(r.uniform_slots, 1);
}

#[test]
fn side_by_side_builds_both_models_and_two_slots_in_one_target() {
    let mut scene = Scene::default();
    scene.view.mode = ViewMode::SideBySide;
    let r = resources_of(&[scene]);
    eprintln!("side by side: {r:?}");
    assert_eq!(
        r.pipeline_keys,
        [key(Shade::Phong, true), key(Shade::BlinnPhong, true)]
    );
    assert_eq!(r.uniform_slots, 2);
}

#[test]
fn the_difference_view_needs_no_texture_at_all() {
    let mut scene = Scene::default();
    scene.view.mode = ViewMode::Difference;
    let r = resources_of(&[scene]);
    eprintln!("difference: {r:?}");
    assert_eq!(r.pipeline_keys, [key(Shade::Difference, false)]);
    assert_eq!(r.albedo_texture, None);
    assert!(!r.sampler);
}

#[test]
fn each_key_is_built_once_however_often_scenes_return() {
    let mut srgb = Scene::default();
    srgb.color_mode = ColorMode::Srgb;
    let mut normalized = Scene::default();
    normalized.material.normalized = true;
    let scenes = [
        Scene::default(),
        srgb.clone(),
        normalized.clone(),
        Scene::default(),
        srgb,
        normalized,
    ];
    let r = resources_of(&scenes);
    eprintln!("three keys, six renders: {r:?}");
    assert_eq!(r.pipelines_built, 3);
    assert_eq!(r.pipeline_keys.len(), 3);
    assert!(r.pipeline_keys.iter().any(|k| k.srgb));
    assert!(r.pipeline_keys.iter().any(|k| k.normalized));
}
