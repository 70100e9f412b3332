//! The difference of any two sides (`SideModel`s in the difference view): a model
//! file against the built-in model it copies is black, built-in Phong against Blinn-Phong
//! matches the difference view's image, two model files render, and nothing of it is built
//! until a difference is drawn.

use std::path::Path;

use specular_lab::gpu::FloorRenderer;
use specular_lab::gpu::floor::{CustomModel, SideModel, builtin_sides};
use specular_lab::model_file::{self, ModelFile};
use specular_lab::scene::{CLEAR_GREY, Scene, ViewMode};
use specular_lab::shading::Model;

use crate::common::{self, chapter_scene, gpu};

const W: u32 = 200;
const H: u32 = 150;

fn load(file: &str) -> ModelFile {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/models")
        .join(file);
    model_file::load_model_file(&path).expect("loads")
}

fn grey() -> u8 {
    (CLEAR_GREY * 255.0).round() as u8
}

/// Pixels off the background grey (the floor), and the largest channel among them.
fn floor_pixels(image: &image::RgbaImage) -> (usize, u8) {
    let g = grey();
    image
        .pixels()
        .filter(|p| p.0[..3] != [g, g, g])
        .fold((0, 0), |(n, m), p| (n + 1, m.max(p[0]).max(p[1]).max(p[2])))
}

/// The difference view of `a` (left) − `b` (right), always through the side images and the
/// compose pass (the built-in pair too, so that it can be held against floor.wgsl's own).
fn difference_result(
    renderer: &mut FloorRenderer,
    scene: &Scene,
    a: SideModel<'_>,
    b: SideModel<'_>,
) -> Result<image::RgbaImage, specular_lab::gpu::RenderError> {
    let mut scene = scene.clone();
    scene.view.mode = ViewMode::Difference;
    renderer.compose_every_difference = true;
    let image = renderer.render_image(gpu(), &scene, [a, b], W, H);
    renderer.compose_every_difference = false;
    image
}

fn difference(
    renderer: &mut FloorRenderer,
    scene: &Scene,
    a: SideModel<'_>,
    b: SideModel<'_>,
) -> image::RgbaImage {
    difference_result(renderer, scene, a, b).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_model_file_against_the_built_in_model_it_copies_is_black() {
    let mut renderer = FloorRenderer::new(gpu());
    for (file, model) in [
        ("phong.wgsl", Model::Phong),
        ("blinn-phong.wgsl", Model::BlinnPhong),
    ] {
        let model_file = load(file);
        for n in [1.0_f32, 8.0, 32.0, 128.0] {
            let mut scene = chapter_scene();
            scene.material.phong_shininess = n;
            scene.material.blinn_phong_shininess = n;
            let params = [f64::from(n)];
            let custom = SideModel::Custom(CustomModel {
                file: &model_file,
                params: &params,
                specular_scale: 1.0,
            });
            let image = difference(&mut renderer, &scene, custom, SideModel::Builtin(model));
            let (count, brightest) = floor_pixels(&image);
            // The floor covers most of the chapter's view; every one of its pixels is black
            // within 1 LSB (off the floor, the grey background).
            assert!(
                count > (W * H / 3) as usize,
                "{file} {n}: {count} floor pixels"
            );
            assert!(
                brightest <= 1,
                "{file} {n}: brightest floor pixel {brightest}"
            );
        }
    }
}

#[test]
fn built_in_phong_against_blinn_phong_matches_the_difference_view() {
    let mut renderer = FloorRenderer::new(gpu());
    let mut figures = Vec::new();
    for (marker, normalized, n) in [
        (false, false, 32.0_f32),
        (true, false, 8.0),
        (false, true, 128.0),
    ] {
        let mut scene = chapter_scene();
        scene.show_light_marker = marker;
        scene.material.normalized = normalized;
        scene.material.phong_shininess = n;
        scene.material.blinn_phong_shininess = n;
        scene.view.mode = ViewMode::Difference;
        let built_in = renderer
            .render_image(gpu(), &scene, builtin_sides(&scene), W, H)
            .expect("renders");
        let composed = difference(
            &mut renderer,
            &scene,
            SideModel::Builtin(Model::Phong),
            SideModel::Builtin(Model::BlinnPhong),
        );
        let worst = common::max_channel_difference(&built_in, &composed);
        figures.push(format!(
            "marker {marker}, normalized {normalized}, n {n}: {worst}"
        ));
        assert!(worst <= 1, "{}", figures.join("; "));
        // The map is not all black: the two lobes differ in this scene.
        assert!(floor_pixels(&composed).1 > 20);
    }
    println!(
        "built-in difference vs composed, max channel difference: {}",
        figures.join("; ")
    );
}

#[test]
fn two_model_files_and_one_file_at_two_values_render() {
    let mut renderer = FloorRenderer::new(gpu());
    let scene = chapter_scene();
    let ggx = load("ggx.wgsl");
    let beckmann = load("beckmann.wgsl");
    let (rough_a, rough_b) = ([0.3], [0.3]);
    let a = SideModel::Custom(CustomModel {
        file: &ggx,
        params: &rough_a,
        specular_scale: 1.0,
    });
    let b = SideModel::Custom(CustomModel {
        file: &beckmann,
        params: &rough_b,
        specular_scale: 1.0,
    });
    let image = difference(&mut renderer, &scene, a, b);
    let (count, brightest) = floor_pixels(&image);
    assert!(count > (W * H / 3) as usize && brightest > 0, "{brightest}");
    // The same file against itself at the same values: black; at other values: not.
    let same = difference(&mut renderer, &scene, a, a);
    assert_eq!(floor_pixels(&same).1, 0);
    let blinn = load("blinn-phong.wgsl");
    let (eight, big) = ([8.0], [128.0]);
    let image = difference(
        &mut renderer,
        &scene,
        SideModel::Custom(CustomModel {
            file: &blinn,
            params: &eight,
            specular_scale: 1.0,
        }),
        SideModel::Custom(CustomModel {
            file: &blinn,
            params: &big,
            specular_scale: 1.0,
        }),
    );
    // Blinn-Phong 8 is broader: orange (side A brighter) around the highlight.
    let orange = image
        .pixels()
        .filter(|p| p[0] > 2 * p[2] && p[0] > 40)
        .count();
    assert!(orange > 100, "{orange} orange pixels");
    // Custom against built-in, built-in against custom.
    let image = difference(&mut renderer, &scene, a, SideModel::Builtin(Model::Phong));
    assert!(floor_pixels(&image).1 > 0);
    let image = difference(
        &mut renderer,
        &scene,
        SideModel::Builtin(Model::BlinnPhong),
        a,
    );
    assert!(floor_pixels(&image).1 > 0);
    // A wrong number of values is an error, not a frame.
    let none: [f64; 0] = [];
    let wrong = SideModel::Custom(CustomModel {
        file: &ggx,
        params: &none,
        specular_scale: 1.0,
    });
    assert!(difference_result(&mut renderer, &scene, wrong, a).is_err());
}

#[test]
fn difference_pipelines_are_built_only_when_drawn() {
    let mut renderer = FloorRenderer::new(gpu());
    let mut scene = chapter_scene();
    renderer
        .render_image(gpu(), &scene, builtin_sides(&scene), W, H)
        .expect("renders");
    scene.view.mode = ViewMode::Difference;
    renderer
        .render_image(gpu(), &scene, builtin_sides(&scene), W, H)
        .expect("renders");
    let before = renderer.resources();
    assert_eq!(before.difference_pipelines, 0);
    assert_eq!(before.model_modules, 0);
    let ggx = load("ggx.wgsl");
    let (p1, p2) = ([0.2], [0.6]);
    for params in [&p1, &p2] {
        difference(
            &mut renderer,
            &scene,
            SideModel::Custom(CustomModel {
                file: &ggx,
                params,
                specular_scale: 1.0,
            }),
            SideModel::Builtin(Model::Phong),
        );
    }
    let after = renderer.resources();
    // GGX's side, Phong's side, the compose pass: new values are buffer writes.
    assert_eq!(after.difference_pipelines, 3);
    assert_eq!(after.model_modules, 1);
    assert_eq!(after.pipelines_built, before.pipelines_built);
}

#[test]
fn a_specular_scale_multiplies_the_model_files_side_of_the_difference() {
    // Phong − Blinn-Phong as files at a specular scale of 2 is the built-in difference at twice
    // the specular strength: the compose pass multiplies strength × (a − b), so the scale
    // must reach the side images. 1 LSB: the two differ only by f32 rounding.
    let mut renderer = FloorRenderer::new(gpu());
    let phong = load("phong.wgsl");
    let blinn = load("blinn-phong.wgsl");
    let mut scene = chapter_scene();
    scene.material.phong_shininess = 8.0;
    scene.material.blinn_phong_shininess = 8.0;
    let (n_phong, n_blinn) = ([8.0], [8.0]);
    let scaled = difference(
        &mut renderer,
        &scene,
        SideModel::Custom(CustomModel {
            file: &phong,
            params: &n_phong,
            specular_scale: 2.0,
        }),
        SideModel::Custom(CustomModel {
            file: &blinn,
            params: &n_blinn,
            specular_scale: 2.0,
        }),
    );
    let mut doubled = scene.clone();
    doubled.material.specular_strength *= 2.0;
    let (a, b) = (
        SideModel::Builtin(Model::Phong),
        SideModel::Builtin(Model::BlinnPhong),
    );
    let builtin = difference(&mut renderer, &doubled, a, b);
    let worst = common::max_channel_difference(&scaled, &builtin);
    assert!(worst <= 1, "{worst} of 255 apart");
    // And it is not the unscaled difference.
    let unscaled = difference(&mut renderer, &scene, a, b);
    assert!(common::max_channel_difference(&scaled, &unscaled) > 20);
}
