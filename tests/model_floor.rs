//! The floor shaded by a model file (`shaders/floor_model.wgsl`): the chapter's Phong and
//! Blinn-Phong as files (WGSL, GLSL and .brdf) render as the built-in models do, a file whose names clash with the
//! floor shader's renders, every shipped model shows its highlight, and pipelines are built
//! once per file content, never per parameter value.

use std::path::{Path, PathBuf};

use specular_lab::gpu::FloorRenderer;
use specular_lab::gpu::floor::{CustomModel, SideModel, builtin_sides, replacing_scene_model};
use specular_lab::model_file::{self, ModelFile};
use specular_lab::scene::{ColorMode, Scene, ViewMode};
use specular_lab::shading::Model;

use crate::common::{self, chapter_scene, gpu};

const W: u32 = 200;
const H: u32 = 150;

fn models_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models")
}

fn load(file: &str) -> ModelFile {
    model_file::load_model_file(&models_dir().join(file)).expect("loads")
}

fn render_custom(
    renderer: &mut FloorRenderer,
    scene: &Scene,
    file: &ModelFile,
    params: &[f64],
) -> image::RgbaImage {
    render_custom_scaled(renderer, scene, file, params, 1.0)
        .unwrap_or_else(|e| panic!("{}: {e}", file.origin))
}

/// The chapter's side of `scene` shaded by `file` at `params` and `specular_scale`.
fn render_custom_scaled(
    renderer: &mut FloorRenderer,
    scene: &Scene,
    file: &ModelFile,
    params: &[f64],
    specular_scale: f32,
) -> Result<image::RgbaImage, specular_lab::gpu::RenderError> {
    let custom = CustomModel {
        file,
        params,
        specular_scale,
    };
    renderer.render_image(
        gpu(),
        scene,
        replacing_scene_model(scene, Some(custom)),
        W,
        H,
    )
}

/// The honesty test: the chapter's scene, textured, in both colour modes, through the
/// model-file path and the built-in one, at most 1 of 255 apart in any channel.
#[test]
fn the_chapters_models_as_files_render_within_one_lsb_of_the_built_in_ones() {
    let mut renderer = FloorRenderer::new(gpu());
    let mut figures = Vec::new();
    for (file, model) in [
        ("phong.wgsl", Model::Phong),
        ("blinn-phong.wgsl", Model::BlinnPhong),
        ("phong.glsl", Model::Phong),
        ("blinn-phong.glsl", Model::BlinnPhong),
        ("phong.brdf", Model::Phong),
        ("blinn-phong.brdf", Model::BlinnPhong),
    ] {
        let model_file = load(file);
        for color_mode in [ColorMode::Legacy, ColorMode::Srgb] {
            let mut scene = chapter_scene();
            scene.model = model;
            scene.color_mode = color_mode;
            assert!(scene.floor.textured);
            let built_in = renderer
                .render_image(gpu(), &scene, builtin_sides(&scene), W, H)
                .expect("renders");
            let params = [f64::from(scene.shininess())];
            let custom = render_custom(&mut renderer, &scene, &model_file, &params);
            let worst = common::max_channel_difference(&built_in, &custom);
            figures.push(format!("{file} {}: {worst}", color_mode.name()));
            assert!(worst <= 1, "{file} in {}: {worst} LSB", color_mode.name());
        }
    }
    eprintln!("max LSB differences: {}", figures.join(", "));
}

/// A model whose helper names are the floor shader's own globals (`shade`, `combine`, `u`,
/// `CORNERS`, `light_terms`, `linear_to_srgb`) renders, and as the same lobe without them does.
#[test]
fn a_model_with_the_floor_shaders_names_renders() {
    let source = "// @model Clash\n// @param shininess 0.1..1000 = 8 log\n\
        const CORNERS: f32 = 0.0;\n\
        const u: f32 = 1.0;\n\
        struct FloorUniforms { x: f32 }\n\
        fn combine(a: f32, b: f32) -> f32 { return a * b; }\n\
        fn shade(c: f32, e: f32) -> f32 { return pow(min(c, 1.0), e); }\n\
        fn light_terms(x: f32) -> f32 { return x; }\n\
        fn linear_to_srgb(x: f32) -> f32 { return x; }\n\
        fn vs_floor() -> f32 { return CORNERS; }\n\
        fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) \
        -> f32 {\n\
            if (dot(n, l) <= 0.0 || dot(n, v) <= 0.0) { return vs_floor(); }\n\
            let c = light_terms(dot(reflect(-l, n), v));\n\
            if (c <= 0.0) { return 0.0; }\n\
            return combine(u, linear_to_srgb(shade(c, shininess)));\n\
        }\n";
    let clash = model_file::parse_model(source, "clash.wgsl").expect("a valid model file");
    let plain = load("phong.wgsl");
    let scene = chapter_scene();
    let mut renderer = FloorRenderer::new(gpu());
    let a = render_custom(&mut renderer, &scene, &clash, &[8.0]);
    let b = render_custom(&mut renderer, &scene, &plain, &[8.0]);
    assert_eq!(
        common::max_channel_difference(&a, &b),
        0,
        "the same lobe, the same image"
    );
    assert_eq!(renderer.resources().model_modules, 2);
}

/// Pipelines for a model file are built on first use and cached by its content hash: a new
/// parameter value is a uniform write; the same source from another file is the same shader.
#[test]
fn model_pipelines_are_built_once_per_content_not_per_value() {
    let scene = chapter_scene();
    let mut renderer = FloorRenderer::new(gpu());
    renderer
        .render_image(gpu(), &scene, builtin_sides(&scene), W, H)
        .expect("renders");
    assert_eq!(renderer.resources().pipelines_built, 1);
    let file = load("blinn-phong.wgsl");
    let low = render_custom(&mut renderer, &scene, &file, &[4.0]);
    let after_first = renderer.resources();
    assert_eq!(after_first.pipelines_built, 2, "{after_first:?}");
    assert_eq!(after_first.model_modules, 1);
    let high = render_custom(&mut renderer, &scene, &file, &[512.0]);
    assert!(
        common::max_channel_difference(&low, &high) > 10,
        "the parameter reaches the GPU"
    );
    let copy = model_file::parse_model(&file.source, "elsewhere/copy.wgsl").expect("parses");
    render_custom(&mut renderer, &scene, &copy, &[100.0]);
    let after = renderer.resources();
    assert_eq!(after.pipelines_built, 2, "{after:?}");
    assert_eq!(after.model_modules, 1);
    // The srgb mode is another specialization of the same shader.
    let srgb = Scene {
        color_mode: ColorMode::Srgb,
        ..scene.clone()
    };
    render_custom(&mut renderer, &srgb, &file, &[32.0]);
    let after = renderer.resources();
    assert_eq!(
        (after.pipelines_built, after.model_modules),
        (3, 1),
        "{after:?}"
    );
    eprintln!(
        "pipelines built: {} ({} model shader)",
        after.pipelines_built, after.model_modules
    );
    // Wrong number of values: an error naming the file, not a panic.
    let e = render_custom_scaled(&mut renderer, &scene, &file, &[], 1.0).expect_err("no values");
    assert!(e.to_string().contains("0 parameter values for 1"), "{e}");
}

/// Every shipped model renders on the floor and shows a highlight: its image differs from the
/// floor lit by ambient and diffuse only.
#[test]
fn every_shipped_model_renders_with_its_highlight() {
    let mut renderer = FloorRenderer::new(gpu());
    let mut scene = chapter_scene();
    scene.material.specular_strength = 0.0;
    let unlit = renderer
        .render_image(gpu(), &scene, builtin_sides(&scene), W, H)
        .expect("renders");
    scene.material.specular_strength = 0.3;
    let mut count = 0;
    for entry in std::fs::read_dir(models_dir()).expect("assets/models") {
        let path = entry.expect("entry").path();
        let file = model_file::load_model_file(&path).expect("loads");
        let image = render_custom(&mut renderer, &scene, &file, &file.default_params());
        let worst = common::max_channel_difference(&unlit, &image);
        eprintln!("{}: highlight up to {worst} of 255", path.display());
        assert!(worst >= 20, "{}: no highlight ({worst})", path.display());
        count += 1;
    }
    // Eight in WGSL, three in GLSL, three .brdf files.
    assert_eq!(count, 14);
}

/// Side by side, a model file takes the scene's model's side and the other side stays
/// built-in.
#[test]
fn side_by_side_puts_the_model_file_on_the_scenes_models_side() {
    let mut scene = chapter_scene();
    scene.view.mode = ViewMode::SideBySide;
    let mut renderer = FloorRenderer::new(gpu());
    let built_in = renderer
        .render_image(gpu(), &scene, builtin_sides(&scene), W, H)
        .expect("renders");
    let file = load("blinn-phong.wgsl");
    // Blinn-Phong at Phong's exponent on Phong's (left) side: the left changes, the right not.
    let custom = render_custom(&mut renderer, &scene, &file, &[8.0]);
    let half = |image: &image::RgbaImage, x: u32| {
        image::imageops::crop_imm(image, x, 0, W / 2, H).to_image()
    };
    assert!(common::max_channel_difference(&half(&built_in, 0), &half(&custom, 0)) > 10);
    assert_eq!(
        common::max_channel_difference(&half(&built_in, W / 2), &half(&custom, W / 2)),
        0
    );
}

/// `render --model-file F --param ...` as planned before the GPU starts: every bad input is
/// refused naming its flag (or the file's place), and good values reach the job.
#[test]
fn render_plans_model_files_and_refuses_bad_params_by_name() {
    use clap::Parser as _;
    use specular_lab::cli::render::plan;
    use specular_lab::cli::{Cli, Command, Failure};
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("x.png");
    let out = out.to_str().expect("utf-8");
    let ggx = models_dir().join("ggx.wgsl");
    let ggx = ggx.to_str().expect("utf-8");
    let bad_file = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/bad_models/unknown-identifier.wgsl")
        .display()
        .to_string();
    let planned = |extra: &[&str]| {
        let argv = ["specular-lab", "render", "--out", out]
            .into_iter()
            .chain(extra.iter().copied());
        let Some(Command::Render(args)) = Cli::try_parse_from(argv).expect("parses").command else {
            panic!("not render");
        };
        plan(&args)
    };
    let accepted = |extra: &[&str]| match planned(extra) {
        Ok(jobs) => jobs,
        Err(Failure::Usage(message)) => panic!("{extra:?}: {message}"),
        Err(Failure::Runtime(e)) => panic!("{extra:?}: runtime {e}"),
    };
    let refusal = |extra: &[&str]| match planned(extra) {
        Err(Failure::Usage(message)) => message,
        Err(Failure::Runtime(e)) => panic!("{extra:?}: runtime {e}"),
        Ok(_) => panic!("{extra:?}: accepted"),
    };
    let jobs = accepted(&["--model-file", ggx, "--param", "roughness=0.5"]);
    let model = jobs[0].model.as_ref().expect("the model");
    assert_eq!(model.params, [0.5]);
    assert_eq!(model.describe(), "GGX (Trowbridge-Reitz) roughness=0.5");
    let jobs = accepted(&["--model-file", ggx]);
    assert_eq!(jobs[0].model.as_ref().expect("the model").params, [0.25]);
    assert!(accepted(&[])[0].model.is_none());

    for (extra, wanted) in [
        (
            vec!["--model-file", ggx, "--param", "shininess=8"],
            "--param: unknown parameter 'shininess' of ",
        ),
        (
            vec!["--model-file", ggx, "--param", "shininess=8"],
            "; it declares: roughness",
        ),
        (
            vec!["--model-file", ggx, "--param", "roughness=rough"],
            "--param: roughness: expected a finite number, found 'rough'",
        ),
        (
            vec!["--model-file", ggx, "--param", "roughness=NaN"],
            "--param: roughness: expected a finite number, found 'NaN'",
        ),
        (
            vec!["--model-file", ggx, "--param", "roughness=2"],
            "--param: roughness = 2 lies outside its declared range 0.02..1",
        ),
        (
            vec!["--model-file", ggx, "--param", "roughness=-0.5"],
            "--param: roughness = -0.5 lies outside",
        ),
        (
            vec!["--model-file", ggx, "--param", "roughness"],
            "--param: expected NAME=VALUE, found 'roughness'",
        ),
        (
            vec![
                "--model-file",
                ggx,
                "--param",
                "roughness=0.3",
                "--param",
                "roughness=0.4",
            ],
            "--param: roughness is given twice",
        ),
        (
            vec!["--param", "roughness=0.3"],
            "--param: 'roughness=0.3' needs --model-file FILE.wgsl|.glsl|.brdf",
        ),
        (vec!["--model-file", &bad_file], "--model-file: "),
        (
            vec!["--model-file", &bad_file],
            "unknown-identifier.wgsl:6:20: unknown identifier 'nh'",
        ),
        (
            vec!["--model-file", "/no/such/model.wgsl"],
            "--model-file: /no/such/model.wgsl: cannot read the model file",
        ),
    ] {
        let message = refusal(&extra);
        assert!(message.contains(wanted), "{extra:?}: {message}");
        assert!(message.starts_with("--"), "{extra:?}: {message}");
    }
}

/// The real binary: a model file renders to a PNG (exit 0, its name in the summary line); a
/// bad parameter exits 2 and writes nothing.
#[test]
fn render_with_a_model_file_writes_the_png_or_exits_2() {
    let dir = tempfile::tempdir().expect("tempdir");
    let ggx = models_dir().join("ggx.wgsl");
    let ggx = ggx.to_str().expect("utf-8");
    let run = |extra: &[&str]| {
        let args: Vec<&str> = ["render", "--width", "64", "--height", "48"]
            .into_iter()
            .chain(extra.iter().copied())
            .collect();
        crate::common::cli_command(&args, dir.path())
            .output()
            .expect("runs")
    };
    let ok = run(&[
        "--model-file",
        ggx,
        "--param",
        "roughness=0.3",
        "--out",
        "ggx.png",
    ]);
    let stdout = String::from_utf8_lossy(&ok.stdout);
    assert_eq!(
        ok.status.code(),
        Some(0),
        "{stdout}{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    assert!(
        stdout.contains("GGX (Trowbridge-Reitz) roughness=0.3"),
        "{stdout}"
    );
    let image = image::open(dir.path().join("ggx.png")).expect("a PNG");
    assert_eq!((image.width(), image.height()), (64, 48));

    let bad = run(&[
        "--model-file",
        ggx,
        "--param",
        "alpha=0.3",
        "--out",
        "bad.png",
    ]);
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert_eq!(bad.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--param: unknown parameter 'alpha'"),
        "{stderr}"
    );
    assert!(!dir.path().join("bad.png").exists());
}

/// A scene file names its model file relative to itself, with parameter values; saving writes
/// it back relative; an exported PNG carries the source, so rendering that PNG again restores
/// the exact lobe with the file gone.
#[test]
fn scene_files_and_pngs_carry_the_model_file() {
    use specular_lab::scene::ModelFileRef;
    use specular_lab::scene_io::{png_scene, scene_file};
    let (dir, scene_path) = scene_with_model_file();
    let scenes = dir.path().join("scenes");
    // Read: the path is resolved against the scene file's folder; save writes it relative.
    let scene = scene_file::load_scene(&scene_path).expect("loads");
    let reference = scene.model_files.first().cloned().expect("the model file");
    assert_eq!(reference.path, scenes.join("lobe.wgsl"));
    assert_eq!(reference.params.get("roughness"), Some(&0.4));
    let (file, values) = model_file::resolve_scene_model(&reference, 0).expect("resolves");
    assert_eq!(
        (file.header.name.as_str(), values.clone()),
        ("GGX (Trowbridge-Reitz)", vec![0.4])
    );
    let saved = scenes.join("saved.toml");
    scene_file::save_scene(&saved, &scene, false).expect("saves");
    let text = std::fs::read_to_string(&saved).expect("reads");
    assert!(text.contains("path = \"lobe.wgsl\""), "{text}");
    assert_eq!(scene_file::load_scene(&saved).expect("loads again"), scene);
    // An old scene file (no model files) still reads, and writes no model_files table.
    let old = scene_file::parse_scene("model = \"phong\"\n", "old.toml").expect("reads");
    assert!(old.model_files.is_empty() && old.shown_model_file.is_none());
    assert!(
        !scene_file::to_toml(&old)
            .expect("toml")
            .contains("model_file")
    );

    // The PNG chunk carries the source: the lobe comes back from it alone.
    let carried = Scene {
        model_files: vec![model_file::scene_model_ref(&file, &reference.path, &values)],
        ..scene.clone()
    };
    let png =
        png_scene::encode_png_with_scene(&image::RgbaImage::new(4, 4), &carried).expect("encodes");
    let back = png_scene::read_scene_from_png(&png, "x.png").expect("reads");
    assert_eq!(back, carried);
    let gone = ModelFileRef {
        path: dir.path().join("no-such.wgsl"),
        ..back.model_files.first().cloned().expect("kept")
    };
    let (again, again_values) = model_file::resolve_scene_model(&gone, 0).expect("from the source");
    assert_eq!(again.content_hash, file.content_hash);
    assert_eq!(again_values, values);

    // Bad references name their field.
    for (name, value, wanted) in [
        ("alpha", 1.0, "model_files[0].params.alpha: "),
        (
            "roughness",
            3.0,
            "model_files[0].params.roughness: 3 lies outside",
        ),
    ] {
        let bad = ModelFileRef {
            params: [(name.to_owned(), value)].into_iter().collect(),
            ..reference.clone()
        };
        let e = model_file::resolve_scene_model(&bad, 0).expect_err(name);
        assert!(e.to_string().starts_with(wanted), "{e}");
    }
    let e = scene_file::parse_scene("[[model_files]]\npath = \"\"\n", "e.toml").expect_err("empty");
    assert!(
        e.to_string().contains("e.toml:2:8: model_files[0].path: "),
        "{e}"
    );
    let e = scene_file::parse_scene(
        "[[model_files]]\npath = \"m.wgsl\"\nparams = { n = \"x\" }\n",
        "k.toml",
    )
    .expect_err("not a number");
    assert!(e.to_string().contains("model_files[0].params"), "{e}");
}

/// A folder holding `scenes/s.toml`, which names `scenes/lobe.wgsl` (GGX) at roughness 0.4.
fn scene_with_model_file() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("tempdir");
    let scenes = dir.path().join("scenes");
    std::fs::create_dir(&scenes).expect("mkdir");
    std::fs::copy(models_dir().join("ggx.wgsl"), scenes.join("lobe.wgsl")).expect("copy");
    let scene_path = scenes.join("s.toml");
    std::fs::write(
        &scene_path,
        "shown_model_file = 0\n\n[[model_files]]\npath = \"lobe.wgsl\"\nparams = { roughness = 0.4 }\n",
    )
    .expect("write");

    (dir, scene_path)
}

/// Through the CLI: a scene file's model file renders from another folder, and the PNG it wrote
/// renders the same image again with the model file gone.
#[test]
fn render_restores_the_lobe_from_a_png_without_the_file() {
    let (dir, scene_path) = scene_with_model_file();
    let scenes = dir.path().join("scenes");
    let run = |args: &[&str]| {
        let args: Vec<&str> = ["render", "--width", "64", "--height", "48"]
            .into_iter()
            .chain(args.iter().copied())
            .collect();
        crate::common::cli_command(&args, dir.path())
            .output()
            .expect("runs")
    };
    let scene_arg = scene_path.to_str().expect("utf-8");
    let first = run(&["--scene", scene_arg, "--out", "a.png"]);
    let stdout = String::from_utf8_lossy(&first.stdout);
    assert_eq!(
        first.status.code(),
        Some(0),
        "{stdout}{}",
        String::from_utf8_lossy(&first.stderr)
    );
    assert!(
        stdout.contains("GGX (Trowbridge-Reitz) roughness=0.4"),
        "{stdout}"
    );
    std::fs::remove_file(scenes.join("lobe.wgsl")).expect("remove");
    let second = run(&["--scene", "a.png", "--out", "b.png"]);
    assert_eq!(
        second.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&second.stderr)
    );
    let a = image::open(dir.path().join("a.png")).expect("a").to_rgba8();
    let b = image::open(dir.path().join("b.png")).expect("b").to_rgba8();
    assert_eq!(a, b, "the PNG restored the exact lobe");
    let plain = run(&["--out", "plain.png"]);
    assert_eq!(plain.status.code(), Some(0));
    let plain = image::open(dir.path().join("plain.png"))
        .expect("plain")
        .to_rgba8();
    assert_ne!(a, plain, "the model file shaded the floor");
    // A scene whose model file is gone and not carried: exit 2 naming the field.
    let missing = run(&["--scene", scene_arg, "--out", "c.png"]);
    let stderr = String::from_utf8_lossy(&missing.stderr);
    assert_eq!(missing.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--scene: model_files[0].path: "),
        "{stderr}"
    );
}

/// Each hot-reload save of a model file is a new content hash, so a new shader: with
/// `retain_models` after each frame (as the viewport calls it with the loaded files), 200 saves
/// keep one model shader and its pipelines, in the single view and the difference view alike.
#[test]
fn two_hundred_saves_keep_the_caches_at_the_shown_model() {
    const SIZE: u32 = 32;
    let scene = chapter_scene();
    let difference = Scene {
        view: specular_lab::scene::View {
            mode: ViewMode::Difference,
            ..scene.view.clone()
        },
        ..scene.clone()
    };
    let mut renderer = FloorRenderer::new(gpu());
    let file = load("blinn-phong.wgsl");
    let params = [32.0];
    let mut hashes = std::collections::BTreeSet::new();
    for save in 0..200 {
        let source = format!("{}\n// save {save}\n", file.source);
        let saved = model_file::parse_model(&source, "mylobe.wgsl").expect("parses");
        hashes.insert(saved.content_hash);
        let custom = CustomModel {
            file: &saved,
            params: &params,
            specular_scale: 1.0,
        };
        let sides = replacing_scene_model(&scene, Some(custom));
        renderer
            .render_image(gpu(), &scene, sides, SIZE, SIZE)
            .expect("renders");
        if save % 10 == 0 {
            let sides = [SideModel::Custom(custom), SideModel::Builtin(Model::Phong)];
            renderer
                .render_image(gpu(), &difference, sides, SIZE, SIZE)
                .expect("renders the difference");
        }
        renderer.retain_models(&[saved.content_hash]);
        let kept = renderer.resources();
        let model_pipelines = kept
            .pipeline_keys
            .iter()
            .filter(|key| key.model.is_some())
            .count();
        assert_eq!(kept.model_modules, 1, "save {save}: {kept:?}");
        assert_eq!(model_pipelines, 1, "save {save}: {kept:?}");
        // The difference: the model's side, Phong's side, the compose pass.
        assert!(kept.difference_pipelines <= 3, "save {save}: {kept:?}");
    }
    assert_eq!(hashes.len(), 200, "every save is a new content hash");
}

/// The floor point at pixel centre (px + 0.5, py + 0.5) of a `W` × `H` image by hand, for the
/// chapter's camera: the eye at (0, 0, 3) looking along −z, 45° vertical field of view, on the
/// 20 m floor square at y = −0.5.
fn hand_floor_point(px: u32, py: u32) -> Option<glam::DVec3> {
    let tan = 22.5f64.to_radians().tan();
    let ndc_x = 2.0 * (f64::from(px) + 0.5) / f64::from(W) - 1.0;
    let ndc_y = 1.0 - 2.0 * (f64::from(py) + 0.5) / f64::from(H);
    let dir = glam::DVec3::new(ndc_x * tan * f64::from(W) / f64::from(H), ndc_y * tan, -1.0);
    let t = -0.5 / dir.y;
    let p = glam::DVec3::new(0.0, 0.0, 3.0) + t * dir;
    (t > 0.0 && p.x.abs() <= 10.0 && p.z.abs() <= 10.0).then_some(p)
}

/// The lobe is handed L as L and V as V: on a black floor each pixel is 0.3 · N·L (the light
/// at the origin, 0.5 above the floor) or 0.3 · N·V (the eye at (0, 0, 3), as high) by hand.
/// The chapter's lobes are symmetric in L and V, so only a lobe of one of them tells the two
/// apart (the two hand images differ by far more than the tolerance on most of the floor).
#[test]
fn a_lobe_of_l_alone_or_v_alone_renders_its_own_direction() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = black_floor_scene(dir.path());
    let light = scene.light.position.as_dvec3();
    let eye = scene.camera.position.as_dvec3();
    let mut renderer = FloorRenderer::new(gpu());
    for (direction, towards) in [('l', light), ('v', eye)] {
        let file = crate::common::one_direction_model(direction);
        let image = render_custom(&mut renderer, &scene, &file, &[]);
        let (mut floor, mut within) = (0_usize, 0_usize);
        for (px, py, pixel) in image.enumerate_pixels() {
            let Some(p) = hand_floor_point(px, py) else {
                continue;
            };
            let expected = 0.3 * glam::DVec3::Y.dot((towards - p).normalize()).max(0.0);
            floor += 1;
            within += usize::from((f64::from(pixel[0]) - 255.0 * expected).abs() <= 1.5);
        }
        // f32 shading and 8-bit rounding: within 1 LSB of the rounded value (1.5 of the exact
        // one) on at least 99.9 % of the floor, as the CLI's hand-computed renders.
        let share = within as f64 / floor as f64;
        assert!(floor > 1000, "{floor} floor pixels");
        assert!(
            share >= 0.999,
            "N·{direction}: {within} of {floor} floor pixels match by hand"
        );
    }
}

#[test]
fn a_specular_scale_renders_as_that_much_specular_strength() {
    // Phong's file at a specular scale of 0.5 is the built-in Phong at half the specular
    // strength, in both colour modes; 1 LSB as the chapter's models as files are.
    let mut renderer = FloorRenderer::new(gpu());
    let file = load("phong.wgsl");
    for color_mode in [ColorMode::Legacy, ColorMode::Srgb] {
        let mut scene = chapter_scene();
        scene.model = Model::Phong;
        scene.color_mode = color_mode;
        scene.material.specular_strength = 1.0;
        let params = [f64::from(scene.material.phong_shininess)];
        let scaled =
            render_custom_scaled(&mut renderer, &scene, &file, &params, 0.5).expect("renders");
        let mut half = scene.clone();
        half.material.specular_strength = 0.5;
        let builtin = renderer
            .render_image(gpu(), &half, builtin_sides(&half), W, H)
            .expect("renders");
        let worst = common::max_channel_difference(&scaled, &builtin);
        assert!(worst <= 1, "{color_mode:?}: {worst} of 255 apart");
        let full = render_custom(&mut renderer, &scene, &file, &params);
        assert!(common::max_channel_difference(&scaled, &full) > 10);
    }
}

/// The chapter's scene on a black texture in linear output: a pixel of the floor is its
/// specular light alone (ambient and diffuse times a black albedo are 0).
fn black_floor_scene(dir: &Path) -> Scene {
    let black = dir.join("black.png");
    image::RgbaImage::from_pixel(4, 4, image::Rgba([0, 0, 0, 255]))
        .save(&black)
        .expect("write the texture");
    let mut scene = chapter_scene();
    scene.floor.texture_path = Some(black);
    assert_eq!(scene.color_mode, ColorMode::Legacy, "linear output");
    scene
}

/// The chapter's Phong of exponent `n` by hand, in f64, with the tool's contract (nothing with
/// the light or the viewer at or below the surface, nothing past the cut-off).
fn hand_phong(n_vec: glam::DVec3, l: glam::DVec3, v: glam::DVec3, n: f64) -> f64 {
    let (nl, nv) = (n_vec.dot(l), n_vec.dot(v));
    let c = (2.0 * nl * n_vec - l).dot(v);
    if nl <= 0.0 || nv <= 0.0 || c <= 0.0 {
        0.0
    } else {
        c.min(1.0).powf(n)
    }
}

/// `@returns brdf`: the floor lights the same Phong lobe as strength · f · N·L, where the
/// default (a factor) is strength · f, each against the f64 formula at every floor pixel.
#[test]
fn a_brdf_model_is_lit_by_n_dot_l_and_a_factor_is_not() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = black_floor_scene(dir.path());
    let strength = f64::from(scene.material.specular_strength);
    let light = scene.light.position.as_dvec3();
    let eye = scene.camera.position.as_dvec3();
    let shininess = 8.0;
    let body = "// @param shininess 0.1..1000 = 8 log\n\
        fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, shininess: f32) \
        -> f32 {\n\
            if (dot(n, l) <= 0.0 || dot(n, v) <= 0.0) { return 0.0; }\n\
            let c = dot(reflect(-l, n), v);\n\
            if (c <= 0.0) { return 0.0; }\n\
            return pow(min(c, 1.0), shininess);\n\
        }\n";
    let mut renderer = FloorRenderer::new(gpu());
    let mut images = Vec::new();
    for (returns, brdf) in [("", false), ("// @returns brdf\n", true)] {
        let source = format!("// @model Phong\n{returns}{body}");
        let file = model_file::parse_model(&source, "phong-variant.wgsl").expect("valid");
        assert_eq!(file.header.returns == model_file::Returns::Brdf, brdf);
        let image = render_custom(&mut renderer, &scene, &file, &[shininess]);
        let (mut floor, mut within, mut lit) = (0_usize, 0_usize, 0_usize);
        for (px, py, pixel) in image.enumerate_pixels() {
            let Some(p) = hand_floor_point(px, py) else {
                continue;
            };
            let (l, v) = ((light - p).normalize(), (eye - p).normalize());
            let n_dot_l = glam::DVec3::Y.dot(l).max(0.0);
            let f = hand_phong(glam::DVec3::Y, l, v, shininess);
            let expected = strength * f * if brdf { n_dot_l } else { 1.0 };
            floor += 1;
            lit += usize::from(expected > 0.05);
            within += usize::from((f64::from(pixel[0]) - 255.0 * expected).abs() <= 1.5);
        }
        let share = within as f64 / floor as f64;
        assert!(lit > 500, "{lit} lit pixels: the highlight is in view");
        assert!(
            share >= 0.999,
            "brdf {brdf}: {within} of {floor} floor pixels match by hand"
        );
        images.push(image);
    }
    // The two differ where N·L is well below 1 (the light is 0.5 above the floor).
    assert!(common::max_channel_difference(&images[0], &images[1]) >= 20);
}

/// The parameter block carries 32 values (BRDF Explorer's Disney file needs 13 floats): a model
/// of 32 parameters returning a weighted sum of them gives that sum on the GPU evaluator, and
/// the floor lights a model returning the last one alone as strength · p31.
#[test]
fn thirty_two_parameters_reach_the_model() {
    use std::fmt::Write as _;

    use specular_lab::gpu::lobe_eval::{LobeCase, LobeEvaluator};
    let names: Vec<String> = (0..32).map(|i| format!("p{i}")).collect();
    let (mut header, mut arguments) = (String::new(), String::new());
    for name in &names {
        let _ = writeln!(header, "// @param {name} 0..100 = 1 linear");
        let _ = write!(arguments, ", {name}: f32");
    }
    let terms: Vec<String> = names
        .iter()
        .enumerate()
        .map(|(i, name)| format!("{name} * {}.0", i + 1))
        .collect();
    let model = |name: &str, value: &str| {
        let source = format!(
            "// @model {name}\n{header}fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, \
             h: vec3<f32>{arguments}) -> f32 {{\n    return {value};\n}}\n"
        );
        model_file::parse_model(&source, "many.wgsl").expect("valid")
    };
    let sum = model("Sum", &terms.join(" + "));
    let values: Vec<f32> = (0..32).map(|i| 0.25 * (32 - i) as f32).collect();
    let expected: f64 = values
        .iter()
        .enumerate()
        .map(|(i, v)| f64::from(*v) * (i + 1) as f64)
        .sum();
    let evaluator = LobeEvaluator::new(gpu(), &sum).expect("builds");
    let case = LobeCase::new([0.0, 0.0, 1.0], [0.0, 0.6, 0.8], [0.0, -0.6, 0.8]);
    let got = evaluator.evaluate(gpu(), &[case], &values).expect("runs");
    assert!(
        (f64::from(got[0]) - expected).abs() < 1e-3,
        "{got:?} vs {expected}"
    );

    let last = model("Last", "p31 * 0.01");
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = black_floor_scene(dir.path());
    let mut params = vec![0.0; 32];
    params[31] = 50.0;
    let image = render_custom(&mut FloorRenderer::new(gpu()), &scene, &last, &params);
    let wanted = 255.0 * f64::from(scene.material.specular_strength) * 0.5;
    let centre = image.get_pixel(W / 2, H - 1);
    assert!(
        (f64::from(centre[0]) - wanted).abs() <= 1.0,
        "{centre:?} vs {wanted}"
    );
}

/// The floor point at pixel centre (px + 0.5, py + 0.5) of a `W` × `H` image of `camera`, by
/// unprojecting the pixel through the camera's f64 matrix onto the floor plane y = −0.5.
fn floor_point_of(camera: &specular_lab::scene::Camera, px: f64, py: f64) -> Option<glam::DVec3> {
    let inverse = camera
        .view_projection_f64(f64::from(W) / f64::from(H))
        .inverse();
    let ndc_x = 2.0 * (px + 0.5) / f64::from(W) - 1.0;
    let ndc_y = 1.0 - 2.0 * (py + 0.5) / f64::from(H);
    let near = inverse.project_point3(glam::DVec3::new(ndc_x, ndc_y, 0.0));
    let far = inverse.project_point3(glam::DVec3::new(ndc_x, ndc_y, 1.0));
    let t = (-0.5 - near.y) / (far.y - near.y);
    let p = near + t * (far - near);
    (t > 0.0 && p.x.abs() <= 10.0 && p.z.abs() <= 10.0).then_some(p)
}

/// The highlight's second moments on the floor plane: each floor pixel's point (x, z) weighted
/// by its brightness and by the floor area it covers; the angle of the principal axis from +x in
/// degrees, and the ratio of the larger variance to the smaller.
fn highlight_axis(image: &image::RgbaImage, camera: &specular_lab::scene::Camera) -> (f64, f64) {
    let (mut sum, mut mx, mut mz) = (0.0, 0.0, 0.0);
    let mut points = Vec::new();
    for (px, py, pixel) in image.enumerate_pixels() {
        let (x, y) = (f64::from(px), f64::from(py));
        let (Some(p), Some(right), Some(below)) = (
            floor_point_of(camera, x, y),
            floor_point_of(camera, x + 1.0, y),
            floor_point_of(camera, x, y + 1.0),
        ) else {
            continue;
        };
        let area = (right - p).cross(below - p).length();
        let w = f64::from(pixel[0]) * area;
        sum += w;
        mx += w * p.x;
        mz += w * p.z;
        points.push((p, w));
    }
    let (mx, mz) = (mx / sum, mz / sum);
    let (mut cxx, mut czz, mut cxz) = (0.0, 0.0, 0.0);
    for (p, w) in points {
        cxx += w * (p.x - mx).powi(2);
        czz += w * (p.z - mz).powi(2);
        cxz += w * (p.x - mx) * (p.z - mz);
    }
    let angle = 0.5 * (2.0 * cxz).atan2(cxx - czz);
    let mean = 0.5 * (cxx + czz);
    let spread = (0.25 * (cxx - czz).powi(2) + cxz * cxz).sqrt();
    (angle.to_degrees(), (mean + spread) / (mean - spread))
}

/// Every model gets the tangent frame (+x, +z on the floor): the anisotropic Ward's highlight
/// stretches along the tangent whose roughness is the larger, so swapping its two roughnesses
/// turns the highlight's principal axis by 90°. Seen from above (a grazing view would stretch
/// every highlight towards the viewer), the light beside the eye.
#[test]
fn the_anisotropic_highlight_turns_by_90_degrees_when_its_roughnesses_swap() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut scene = black_floor_scene(dir.path());
    scene.camera.position = glam::Vec3::new(0.0, 1.5, 0.2);
    scene.camera.pitch_deg = -89.0;
    scene.light.position = glam::Vec3::new(0.0, 1.5, -0.2);
    // Dim enough that the peak does not clip at 255.
    scene.material.specular_strength = 0.05;
    let file = load("anisotropic-ward.wgsl");
    assert!(file.takes_frame, "its specular takes x and y");
    assert!(
        !load("phong.wgsl").takes_frame,
        "a file of four vectors is called with four"
    );
    let mut renderer = FloorRenderer::new(gpu());
    let mut axes = Vec::new();
    for params in [[0.2, 0.06], [0.06, 0.2]] {
        let image = render_custom(&mut renderer, &scene, &file, &params);
        // Nothing bright at the image's edges: the moments see the whole highlight.
        let peak = image.pixels().map(|p| p[0]).max().unwrap_or(0);
        let edge = image
            .enumerate_pixels()
            .filter(|(x, y, _)| *x == 0 || *y == 0 || *x == W - 1 || *y == H - 1)
            .map(|(_, _, p)| p[0])
            .max()
            .unwrap_or(0);
        assert!(
            (50..255).contains(&peak) && u32::from(edge) * 10 <= u32::from(peak),
            "peak {peak}, edge {edge}"
        );
        let (angle, ratio) = highlight_axis(&image, &scene.camera);
        eprintln!("alpha_x, alpha_y = {params:?}: axis {angle:.2}°, variance ratio {ratio:.2}");
        assert!(ratio > 1.5, "{params:?}: elongated ({ratio})");
        axes.push(angle);
    }
    // Along x (0°) when alpha_x is the larger, along z (±90°) when alpha_y is.
    assert!(axes[0].abs() < 3.0, "{axes:?}");
    assert!((axes[1].abs() - 90.0).abs() < 3.0, "{axes:?}");
}

/// An RGB model (its `specular` returns a `vec3`) shades the floor in colour, channel by channel,
/// while its evaluator (the plots, the fit, the check) gives its luminance, Rec. 709 weights.
#[test]
fn an_rgb_model_shades_in_colour_and_evaluates_to_its_luminance() {
    use specular_lab::gpu::lobe_eval::{LobeCase, LobeEvaluator};
    let rgb = [0.9, 0.5, 0.1];
    let source = format!(
        "// @model Coloured constant\n\
         fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>) -> vec3<f32> {{\n\
         \x20   return vec3<f32>({:?}, {:?}, {:?});\n}}\n",
        rgb[0], rgb[1], rgb[2]
    );
    let file = model_file::parse_model(&source, "coloured.wgsl").expect("valid");
    assert!(file.returns_rgb);
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = black_floor_scene(dir.path());
    let strength = f64::from(scene.material.specular_strength);
    let image = render_custom(&mut FloorRenderer::new(gpu()), &scene, &file, &[]);
    let pixel = image.get_pixel(W / 2, H - 1);
    for (channel, value) in rgb.iter().enumerate() {
        let wanted = 255.0 * strength * value;
        assert!(
            (f64::from(pixel[channel]) - wanted).abs() <= 1.0,
            "channel {channel}: {pixel:?} vs {wanted}"
        );
    }
    let evaluator = LobeEvaluator::new(gpu(), &file).expect("builds");
    let case = LobeCase::new([0.0, 0.0, 1.0], [0.0, 0.6, 0.8], [0.0, -0.6, 0.8]);
    let got = evaluator.evaluate(gpu(), &[case], &[]).expect("runs");
    let luminance = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
    assert!(
        (f64::from(got[0]) - luminance).abs() < 1e-6,
        "{got:?} vs {luminance}"
    );
}
