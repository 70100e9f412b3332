//! Shared helpers of the integration tests.
#![allow(dead_code)]

use std::sync::OnceLock;

use specular_lab::gpu::GpuContext;
use specular_lab::scene::Scene;
use specular_lab::texture::{ColorSpace, MipChain};

/// The headless GPU every test shares. A machine without an adapter fails the test: a GPU test
/// that skips itself asserts nothing.
pub fn gpu() -> &'static GpuContext {
    static GPU: OnceLock<GpuContext> = OnceLock::new();
    GPU.get_or_init(|| match GpuContext::headless(None) {
        Ok(gpu) => {
            eprintln!("adapter: {}", gpu.adapter_summary());
            gpu
        }
        Err(e) => panic!("{e}"),
    })
}

/// The chapter's scene without the light marker (the reference renderer draws none).
pub fn chapter_scene() -> Scene {
    Scene {
        show_light_marker: false,
        ..Scene::default()
    }
}

/// The floor's mip chain in the scene's colour space, as the GPU gets it.
pub fn albedo_chain(scene: &Scene) -> Option<MipChain> {
    scene.floor.textured.then(|| {
        let image = specular_lab::texture::load_albedo(&scene.floor).expect("texture loads");
        MipChain::new(&image, ColorSpace::of_mode(scene.color_mode))
    })
}

/// Per-channel absolute differences of two images' RGB over the pixels where `mask` is true.
pub fn channel_differences(a: &image::RgbaImage, b: &image::RgbaImage, mask: &[bool]) -> Vec<u8> {
    assert_eq!(a.dimensions(), b.dimensions());
    let mut out = Vec::new();
    for ((pa, pb), &m) in a.pixels().zip(b.pixels()).zip(mask) {
        if m {
            for k in 0..3 {
                out.push(pa[k].abs_diff(pb[k]));
            }
        }
    }
    out
}

/// The largest absolute difference of any RGB channel of any pixel of two images.
pub fn max_channel_difference(a: &image::RgbaImage, b: &image::RgbaImage) -> u8 {
    assert_eq!(a.dimensions(), b.dimensions());
    a.pixels()
        .zip(b.pixels())
        .flat_map(|(pa, pb)| (0..3).map(move |k| pa[k].abs_diff(pb[k])))
        .max()
        .unwrap_or(0)
}

/// Share of values at most `limit`.
pub fn share_within(values: &[u8], limit: u8) -> f64 {
    values.iter().filter(|&&v| v <= limit).count() as f64 / values.len().max(1) as f64
}

/// The app in a kittest harness of `size` points, on kittest's wgpu renderer (lavapipe on CI).
pub fn app_harness(
    size: eframe::egui::Vec2,
) -> egui_kittest::Harness<'static, specular_lab::app::SpecularApp> {
    app_harness_from(egui_kittest::Harness::builder().with_size(size))
}

/// [`app_harness`] with the viewport on `path` whatever the adapter (its GPU slot made again:
/// the environment variable is the process's, shared by every test thread).
pub fn app_harness_on_path(
    size: eframe::egui::Vec2,
    path: specular_lab::app::ViewportPath,
) -> egui_kittest::Harness<'static, specular_lab::app::SpecularApp> {
    app_harness_with(egui_kittest::Harness::builder().with_size(size), Some(path))
}

/// The app in a kittest harness from `builder` (its size and whatever else the test sets), on
/// kittest's wgpu renderer, as [`app_harness`] builds it.
pub fn app_harness_from(
    builder: egui_kittest::HarnessBuilder<specular_lab::app::SpecularApp>,
) -> egui_kittest::Harness<'static, specular_lab::app::SpecularApp> {
    app_harness_with(builder, None)
}

fn app_harness_with(
    builder: egui_kittest::HarnessBuilder<specular_lab::app::SpecularApp>,
    path: Option<specular_lab::app::ViewportPath>,
) -> egui_kittest::Harness<'static, specular_lab::app::SpecularApp> {
    builder
        .wgpu_setup(app_wgpu_setup())
        // A shown model file's three curves come from background jobs, each asking for a frame
        // when it is done: `run` may take a few frames more than kittest's 4 to settle.
        .with_max_steps(16)
        .build_eframe(|cc| {
            let mut app = specular_lab::app::SpecularApp::with_scene(cc, Scene::default());
            // A test never shows the desktop's file dialog (on a desktop it would wait for a
            // person): every dialog returns nothing, as it does where there is no portal.
            // tests/dialogs.rs runs the real one, in a process with no session bus.
            app.dialogs =
                specular_lab::app::FileDialogs::with_chooser(std::sync::Arc::new(|_| None));
            if let Some(path) = path {
                let state = cc
                    .wgpu_render_state
                    .as_ref()
                    .expect("kittest's wgpu renderer");
                app.gpu = specular_lab::app::GpuSlot::with_path(state, path);
            }
            app
        })
}

/// kittest's software-rasterizer setup with the device the app asks eframe for (timestamp
/// queries where the adapter offers them), so that the app under test times as it does for users.
pub fn app_wgpu_setup() -> eframe::egui_wgpu::WgpuSetup {
    specular_lab::app::with_app_device(egui_kittest::wgpu::default_wgpu_setup())
}

/// A scene that differs from the default in every section a file or a PNG must carry.
pub fn a_changed_scene() -> Scene {
    let mut scene = Scene::default();
    scene.light.position = glam::Vec3::new(1.25, 0.75, -2.5);
    scene.material.phong_shininess = 3.5;
    scene.model = specular_lab::shading::Model::BlinnPhong;
    scene.view.mode = specular_lab::scene::ViewMode::Wipe;
    scene.view.wipe_position = 0.3;
    scene
}

/// The CLI as a user starts it from `dir`, with no display at all (a headless command must not
/// need one); the caller adds arguments and environment.
pub fn cli_command(args: &[&str], dir: &std::path::Path) -> std::process::Command {
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_specular-lab"));
    command
        .args(args)
        .current_dir(dir)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY");
    command
}

/// Every shape of the last frame's output, nested lists flattened, with its clip rect.
pub fn frame_shapes(output: &eframe::egui::FullOutput) -> Vec<eframe::egui::Shape> {
    fn walk(shape: &eframe::egui::Shape, out: &mut Vec<eframe::egui::Shape>) {
        match shape {
            eframe::egui::Shape::Vec(shapes) => shapes.iter().for_each(|s| walk(s, out)),
            other => out.push(other.clone()),
        }
    }
    let mut out = Vec::new();
    for clipped in &output.shapes {
        walk(&clipped.shape, &mut out);
    }
    out
}

/// The texts painted in the last frame with their screen rects (tick labels and other painted
/// text that has no accessibility node).
pub fn painted_texts(output: &eframe::egui::FullOutput) -> Vec<(eframe::egui::Rect, String)> {
    frame_shapes(output)
        .into_iter()
        .filter_map(|s| match s {
            eframe::egui::Shape::Text(t) => {
                Some((t.visual_bounding_rect(), t.galley.text().to_owned()))
            }
            _ => None,
        })
        .collect()
}

/// The frame (the data area) of the plot with id `name` in its last frame.
pub fn plot_frame(ctx: &eframe::egui::Context, name: &str) -> eframe::egui::Rect {
    *egui_plot::PlotMemory::load(ctx, eframe::egui::Id::unique(name))
        .expect("the plot was shown")
        .transform()
        .frame()
}

/// Clicks the viewport at `at` (a press and release without motion: a pick) and lets the app
/// settle.
pub fn click_at(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
    at: eframe::egui::Pos2,
) {
    harness.hover_at(at);
    harness.drag_at(at);
    harness.drop_at(at);
    harness.run();
}

/// Steps ten seconds of frames at the harness's default 0.25 s a step, so that the undoer takes
/// the scene as a step (it waits for the scene to rest 0.25 s).
pub fn settle(harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>) {
    for _ in 0..40 {
        harness.step();
    }
}

/// A file dropped on the window, as the desktop hands it over.
#[derive(Debug)]
pub struct Dropped(pub std::path::PathBuf);

impl eframe::egui::DroppedFile for Dropped {
    fn path(&self) -> &std::path::Path {
        &self.0
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

/// Drops `path` on the window, as the desktop does, and lets the app take it.
pub fn drop_file(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
    path: &std::path::Path,
) {
    harness
        .input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(path.to_path_buf())));
    harness.run();
}

/// Drops the model file at `path` on the window and checks it loaded as the first model file,
/// not as a scene.
pub fn drop_first_model_file(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
    path: &std::path::Path,
) {
    drop_file(harness, path);
    assert_eq!(
        harness.state().scene.model_files.len(),
        1,
        "a drop loads it"
    );
    assert!(
        harness.state().files.current.is_none(),
        "not opened as a scene"
    );
}

/// One frame's wheel event of `dy` points over wherever the pointer is: under 8 points egui
/// applies it at once, unsmoothed.
pub fn wheel(harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>, dy: f32) {
    harness.event(eframe::egui::Event::MouseWheel {
        unit: eframe::egui::MouseWheelUnit::Point,
        delta: eframe::egui::vec2(0.0, dy),
        phase: eframe::egui::TouchPhase::Move,
        source: eframe::egui::MouseWheelSource::Unknown,
        modifiers: eframe::egui::Modifiers::NONE,
    });
    harness.step();
}

/// The centres of the white discs that mark the inspected point in the viewport, in the last
/// frame drawn.
pub fn viewport_marker_centres(output: &eframe::egui::FullOutput) -> Vec<eframe::egui::Pos2> {
    frame_shapes(output)
        .into_iter()
        .filter_map(|s| match s {
            eframe::egui::Shape::Circle(c)
                if c.radius == specular_lab::app::VIEWPORT_MARKER_RADIUS
                    && c.fill == eframe::egui::Color32::WHITE =>
            {
                Some(c.center)
            }
            _ => None,
        })
        .collect()
}

/// A model file of no parameters that reads one of its directions alone: `max(N·L, 0)` for
/// `'l'`, `max(N·V, 0)` for `'v'`. Its value says which vector reached the model.
pub fn one_direction_model(direction: char) -> specular_lab::model_file::ModelFile {
    let source = format!(
        "// @model N dot {direction}\n\
         fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>) -> f32 {{\n\
             return max(dot(n, {direction}), 0.0);\n\
         }}\n"
    );
    specular_lab::model_file::parse_model(&source, &format!("n-dot-{direction}.wgsl"))
        .expect("a valid model")
}

/// Loads the model file at `path` through the Model files section's typed path and Load, as a
/// user does (opening the section first if it is closed).
pub fn load_model_typed(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
    path: &std::path::Path,
) {
    use egui_kittest::kittest::Queryable as _;
    if harness.query_by_label("Load").is_none() {
        harness.get_by_label_contains("Model files (").click();
        harness.run();
    }
    harness.state_mut().models.path_text = path.display().to_string();
    harness.get_by_label("Load").click();
    harness.run();
}

/// Makes `path` the open document: the scene as it is now, saved there.
pub fn open_document(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
    path: &std::path::Path,
) {
    let scene = harness.state().scene.clone();
    harness
        .state_mut()
        .files
        .save(path, &scene, false)
        .expect("saved");
}

/// Steps the app until `done` holds (a background job finished; at most five minutes, `what`
/// named if not), then lets it settle.
pub fn run_until(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
    what: &str,
    done: impl Fn(&specular_lab::app::SpecularApp) -> bool,
) {
    use std::time::{Duration, Instant};
    let start = Instant::now();
    while !done(harness.state()) {
        assert!(
            start.elapsed() < Duration::from_mins(5),
            "{what} did not finish"
        );
        std::thread::sleep(Duration::from_millis(20));
        harness.step();
    }
    harness.run();
}

/// Steps the app until the model-file fit it started has finished (bounded); its result.
pub fn finished_fit(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
) -> specular_lab::app::ModelFitResult {
    harness.step();
    run_until(harness, "the fit", |app| !app.matching.model.is_running());
    harness
        .state()
        .matching
        .model
        .result()
        .expect("a result")
        .expect("the fit ran")
}

/// A model file shipped in assets/models.
pub fn shipped_model(file: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/models")
        .join(file)
}

/// The viewport's image three frames on (a render's copy comes back a frame or two after it).
pub fn settled_frame(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
) -> image::RgbaImage {
    for _ in 0..3 {
        harness.step();
    }
    harness
        .state_mut()
        .viewport_mut()
        .expect("a viewport")
        .read_image()
        .expect("a frame")
}

/// The brightest channel of each floor pixel of `image` (every pixel but the clear grey).
pub fn floor_brightness(image: &image::RgbaImage) -> Vec<u8> {
    let grey = (specular_lab::scene::CLEAR_GREY * 255.0).round() as u8;
    image
        .pixels()
        .filter(|p| p.0[..3] != [grey, grey, grey])
        .map(|p| p[0].max(p[1]).max(p[2]))
        .collect()
}

/// Shows the difference of the first model file against built-in Phong, both at shininess 8,
/// without the light marker: a file that is Phong makes the floor black.
pub fn show_file_against_builtin_phong(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
) {
    use specular_lab::scene::{ModelChoice, ViewMode};
    let scene = &mut harness.state_mut().scene;
    scene.view.mode = ViewMode::Difference;
    scene.view.left = ModelChoice::File(0);
    scene.view.right = ModelChoice::Builtin(specular_lab::shading::Model::Phong);
    scene.show_light_marker = false;
    scene.material.phong_shininess = 8.0;
    scene.model_files[0].params.insert("shininess".into(), 8.0);
}

/// Drops the shipped model `file` (a Phong twin) on a fresh window, checks it loads as a model
/// file (not as a scene), and shows its difference from built-in Phong: the floor pixels'
/// brightness, the brightest, and the image's pixel count.
pub fn dropped_phong_twin_difference(file: &str) -> (Vec<u8>, u8, usize) {
    let mut harness = app_harness(eframe::egui::vec2(1400.0, 1500.0));
    drop_first_model_file(&mut harness, &shipped_model(file));
    show_file_against_builtin_phong(&mut harness);
    let image = settled_frame(&mut harness);
    let floor = floor_brightness(&image);
    let brightest = floor.iter().copied().max().unwrap_or(0);
    println!(
        "difference {file} − built-in Phong: {} floor pixels, brightest {brightest}",
        floor.len()
    );
    let pixels = image.pixels().len();
    (floor, brightest, pixels)
}

/// Sets the first model file's parameter `name` to `value` in the scene, as its slider does.
pub fn set_first_file_param(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
    name: &str,
    value: f64,
) {
    harness
        .state_mut()
        .scene
        .model_files
        .first_mut()
        .expect("a model file is loaded")
        .params
        .insert(name.to_owned(), value);
}

/// Runs the binary with `args` in `dir` and waits for it.
pub fn specular_lab(args: &[&str], dir: &std::path::Path) -> std::process::Output {
    cli_command(args, dir).output().expect("the binary runs")
}

/// `render --model-file MODEL --param PARAM` of a 64 × 48 image into `out` in `dir`: its
/// standard output, after asserting it exited 0 and wrote a PNG of that size.
pub fn render_small_with_model(
    dir: &std::path::Path,
    model: &std::path::Path,
    param: &str,
    out: &str,
) -> String {
    let render = specular_lab(
        &[
            "render",
            "--width",
            "64",
            "--height",
            "48",
            "--model-file",
            model.to_str().expect("utf-8"),
            "--param",
            param,
            "--out",
            out,
        ],
        dir,
    );
    let stdout = String::from_utf8_lossy(&render.stdout).into_owned();
    assert_eq!(render.status.code(), Some(0), "{stdout}{}", stderr(&render));
    let image = image::open(dir.join(out)).expect("a PNG");
    assert_eq!((image.width(), image.height()), (64, 48));
    stdout
}

/// A run's standard error, as text.
pub fn stderr(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The names of the files in `dir`, sorted.
pub fn files_in(dir: &std::path::Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Steps until the viewport differs from `before` (failing after 5 s): the time since `since`
/// and the frames stepped.
pub fn until_viewport_changes(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
    before: &image::RgbaImage,
    since: std::time::Instant,
) -> (std::time::Duration, usize) {
    let mut steps = 0;
    loop {
        harness.step();
        steps += 1;
        let now = harness
            .state_mut()
            .viewport_mut()
            .expect("a viewport")
            .read_image()
            .expect("a frame");
        if &now != before {
            return (since.elapsed(), steps);
        }
        assert!(
            since.elapsed() < std::time::Duration::from_secs(5),
            "the viewport never showed the change"
        );
    }
}

/// Steps until model file `index` shows an error (failing after 5 s); the error.
pub fn until_model_error(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
    index: usize,
) -> String {
    let start = std::time::Instant::now();
    while harness.state().models.error(index).is_none() {
        harness.step();
        assert!(
            start.elapsed() < std::time::Duration::from_secs(5),
            "no error shown"
        );
    }
    harness
        .state()
        .models
        .error(index)
        .unwrap_or_default()
        .to_owned()
}

/// An `eframe::Storage` in memory: what eframe would write to its storage file.
#[derive(Default)]
pub struct MemoryStorage(pub std::collections::HashMap<String, String>);

impl eframe::Storage for MemoryStorage {
    fn get_string(&self, key: &str) -> Option<String> {
        self.0.get(key).cloned()
    }

    fn set_string(&mut self, key: &str, value: String) {
        self.0.insert(key.to_owned(), value);
    }

    fn remove_string(&mut self, key: &str) {
        self.0.remove(key);
    }

    fn flush(&mut self) {}
}

/// A pointer drag from `from` to `to` in four steps with the button held, one frame a step, as
/// a hand drags; then the app settles.
pub fn drag(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
    from: eframe::egui::Pos2,
    to: eframe::egui::Pos2,
) {
    harness.hover_at(from);
    harness.step();
    harness.drag_at(from);
    harness.step();
    for i in 1..=4u8 {
        harness.hover_at(from.lerp(to, f32::from(i) / 4.0));
        harness.step();
    }
    harness.drop_at(to);
    harness.run();
}

/// The plots' curves of the shown model files once their background jobs are done (asking for
/// them starts the jobs their inputs want, as the plots do each frame, shown or not; then the
/// app steps until none runs, at most a minute): what the plots draw from then on.
pub fn settled_model_curves(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
) -> Vec<specular_lab::app::FileCurves> {
    let start = std::time::Instant::now();
    loop {
        let ctx = harness.ctx.clone();
        let app = harness.state_mut();
        let (scene, resolved) = (app.scene.clone(), app.models.resolved().clone());
        let viewport = app.viewport_mut().expect("a viewport");
        let curves = viewport.model_curves(&ctx, &scene, &resolved);
        if !viewport.model_curves_running() {
            return curves;
        }
        assert!(
            start.elapsed() < std::time::Duration::from_mins(1),
            "the model files' curves did not finish"
        );
        std::thread::sleep(std::time::Duration::from_millis(10));
        harness.step();
    }
}

/// Masks what changes from run to run in a window's snapshot: the status line (the adapter)
/// and the "computed in" lines.
pub fn mask_live_text(harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>) {
    use egui_kittest::kittest::Queryable as _;
    let mut rects: Vec<eframe::egui::Rect> = harness
        .query_all_by_label_contains("computed in")
        .map(|n| n.rect())
        .collect();
    rects.extend(
        harness
            .query_all_by_label_contains("adapter:")
            .map(|n| n.rect()),
    );
    for rect in rects {
        harness.mask(eframe::egui::Rect::from_min_max(
            eframe::egui::pos2(0.0, rect.min.y - 2.0),
            eframe::egui::pos2(1400.0, rect.max.y + 2.0),
        ));
    }
}

/// Runs `check` on each of the chapter's models shipped as a file (phong.wgsl, blinn-phong.wgsl
/// and their GLSL twins) at each exponent of `exponents`: the file's name, the exponent, the
/// file's lobe on the GPU and the built-in model's from the f64 mirror (both bare factors).
pub fn for_each_shipped_lobe_pair(
    exponents: &[f64],
    mut check: impl FnMut(
        &str,
        f64,
        &specular_lab::analysis::brdf_lobe::BrdfLobe<'_>,
        &specular_lab::analysis::brdf_lobe::BrdfLobe<'_>,
    ),
) {
    use specular_lab::analysis::brdf_lobe::BrdfLobe;
    use specular_lab::shading::Model;
    for (file, model) in [
        ("phong.wgsl", Model::Phong),
        ("blinn-phong.wgsl", Model::BlinnPhong),
        ("phong.glsl", Model::Phong),
        ("blinn-phong.glsl", Model::BlinnPhong),
    ] {
        let model_file =
            specular_lab::model_file::load_model_file(&shipped_model(file)).expect("loads");
        let evaluator =
            specular_lab::gpu::lobe_eval::LobeEvaluator::new(gpu(), &model_file).expect("builds");
        for &n in exponents {
            let params = [n];
            let on_gpu = BrdfLobe::File {
                gpu: gpu(),
                lobe: specular_lab::analysis::model_curves::ModelLobe {
                    evaluator: &evaluator,
                    params: &params,
                },
                name: file,
                normalized: false,
            };
            let mirror = BrdfLobe::Builtin {
                model,
                shininess: n,
                normalized: false,
            };
            check(file, n, &on_gpu, &mirror);
        }
    }
}

/// The largest |a − b| over two equally long value lists (0 for none).
pub fn max_abs_difference(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "values of different grids");
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// `count` (L, V) pairs of unit vectors above the surface about N = +Z (elevations from about
/// 1° up, every azimuth), the same every run (a linear congruential generator), and the
/// evaluator's cases for them.
pub fn random_pairs_above(
    count: usize,
) -> (
    Vec<[glam::DVec3; 2]>,
    Vec<specular_lab::gpu::lobe_eval::LobeCase>,
) {
    let mut state = 0x2545_f491_u64;
    let mut next = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut above = || {
        let z = 0.02 + 0.98 * next();
        let r = (1.0 - z * z).sqrt();
        let phi = 2.0 * std::f64::consts::PI * next();
        glam::DVec3::new(r * phi.cos(), r * phi.sin(), z)
    };
    let pairs: Vec<[glam::DVec3; 2]> = (0..count).map(|_| [above(), above()]).collect();
    let cases = pairs
        .iter()
        .map(|[l, v]| {
            specular_lab::gpu::lobe_eval::LobeCase::new(
                [0.0, 0.0, 1.0],
                l.as_vec3().to_array(),
                v.as_vec3().to_array(),
            )
        })
        .collect();
    (pairs, cases)
}

/// Steps frames until the open file dialog's answer was taken (the UI keeps drawing meanwhile;
/// failing after 20 s); returns how many frames that took.
pub fn until_dialog_answered(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
) -> usize {
    use std::time::{Duration, Instant};
    let start = Instant::now();
    let mut frames = 0;
    while harness.state().dialogs.is_open() {
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "the dialog did not return"
        );
        harness.step();
        frames += 1;
        std::thread::sleep(Duration::from_millis(2));
    }
    // The answer brings new widgets (the hint, enabled buttons), each a repaint of its own:
    // more than one run's budget of steps.
    let _ = harness.run_ok();
    harness.run();
    frames
}

/// Presses the Check… button of the first model file and steps the app until the check window
/// shows a verdict (bounded); returns the verdict's text and how long the check took.
pub fn check_first_model_file(
    harness: &mut egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
) -> (String, std::time::Duration) {
    use egui_kittest::kittest::Queryable as _;
    use std::time::{Duration, Instant};
    harness.get_by_label("Check…").click();
    harness.step();
    assert!(harness.state().model_check.open, "Check… opens the window");
    let start = Instant::now();
    // The press starts the job in the same frame; a verdict shown before is the last file's.
    while harness.state().model_check.is_running()
        || harness.query_by_label_contains("Verdict: ").is_none()
    {
        let window = &harness.state().model_check;
        assert!(
            start.elapsed() < Duration::from_mins(2),
            "the check did not finish: running {}, open {}, outcome {}",
            window.is_running(),
            window.open,
            window.outcome().is_some()
        );
        std::thread::sleep(Duration::from_millis(50));
        harness.step();
    }
    harness.run();
    let outcome = harness.state().model_check.outcome().expect("an outcome");
    let (check, took) = outcome.expect("the check ran");
    (specular_lab::app::model_check_verdict(&check), took)
}

/// The sRGB encoding (IEC 61966-2-1), written out.
pub fn encode_srgb(c: f64) -> f64 {
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// The viewport's device (eframe's on the native path, its own on the readback path).
pub fn viewport_device(
    harness: &egui_kittest::Harness<'_, specular_lab::app::SpecularApp>,
) -> wgpu::Device {
    harness
        .state()
        .viewport()
        .expect("a viewport")
        .gpu()
        .device
        .clone()
}
