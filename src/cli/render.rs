//! `specular-lab render`: one scene to one PNG, or a batch of scenes into a folder. Every PNG
//! carries its scene in a text chunk.

use std::path::{Path, PathBuf};

use crate::export::{self, ExportError};
use crate::gpu::floor::{CustomModel, scene_sides};
use crate::gpu::{FloorRenderer, GpuContext};
use crate::model_file::{self, ModelFile};
use crate::scene::presets;
use crate::scene::{
    ColorMode, MAX_MODEL_FILES, ModelChoice as SceneChoice, ModelFileRef, Scene, ViewMode,
};
use crate::scene_io::png_scene;
use crate::scene_io::scene_source;
use crate::shading::Model;
use clap::{Args, ValueEnum};
use glam::Vec3;

use super::Failure;
use super::args::{parse_shininess, parse_size, parse_vec3};

/// A specular model on the command line.
#[derive(Clone, Copy, ValueEnum)]
pub enum ModelArg {
    /// Phong.
    Phong,
    /// Blinn-Phong.
    BlinnPhong,
}

impl From<ModelArg> for Model {
    fn from(model: ModelArg) -> Self {
        match model {
            ModelArg::Phong => Self::Phong,
            ModelArg::BlinnPhong => Self::BlinnPhong,
        }
    }
}

/// A colour mode on the command line.
#[derive(Clone, Copy, ValueEnum)]
pub enum GammaArg {
    /// As the chapter: lit texel values written unencoded.
    Legacy,
    /// Decode the texture, light in linear, encode the output.
    Srgb,
}

/// Flags of `render`.
#[derive(Args)]
pub struct RenderArgs {
    /// Output PNG file (one scene).
    #[arg(long, value_name = "FILE.png")]
    pub out: Option<PathBuf>,
    /// Output folder: each scene is written as `<name>.png` (several scenes).
    #[arg(long, value_name = "DIR")]
    pub out_dir: Option<PathBuf>,
    /// A scene file (.toml), a PNG exported by this tool, or a preset name; repeat for a batch.
    /// The other flags override what the scene says.
    #[arg(long, value_name = "FILE|PRESET")]
    pub scene: Vec<String>,
    /// Specular model (default: the scene's, Phong for the chapter).
    #[arg(long, value_enum)]
    pub model: Option<ModelArg>,
    /// A model file (WGSL or GLSL with a `// @model` header, or a .brdf file, see `model check`)
    /// shading the floor in place of the scene's model (in single view, or that model's side of side by side and
    /// wipe); it joins the scene's model files, at most 4.
    #[arg(long, value_name = "FILE.wgsl|.glsl|.brdf")]
    pub model_file: Option<PathBuf>,
    /// A parameter of the model file as NAME=VALUE, within its declared range; repeat for
    /// several (default: the header's defaults).
    #[arg(long = "param", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    pub params: Vec<String>,
    /// Exponent of the chosen model, in [0, 1e7] (default: the scene's; the chapter's 8 or 32).
    #[arg(long, value_name = "N", value_parser = parse_shininess, allow_negative_numbers = true)]
    pub shininess: Option<f32>,
    /// Light position.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub light: Option<Vec3>,
    /// Image width in pixels [default: 800].
    #[arg(long, value_parser = parse_size, allow_negative_numbers = true)]
    pub width: Option<u32>,
    /// Image height in pixels [default: 600].
    #[arg(long, value_parser = parse_size, allow_negative_numbers = true)]
    pub height: Option<u32>,
    /// Floor texture (PNG or JPEG) instead of the scene's (the embedded wood by default).
    #[arg(long, value_name = "PATH")]
    pub texture: Option<PathBuf>,
    /// Colour handling: legacy (as the chapter) or srgb (default: the scene's).
    #[arg(long, value_enum)]
    pub gamma: Option<GammaArg>,
    /// Overwrite output files that exist.
    #[arg(long)]
    pub force: bool,
    /// Leave out the light marker.
    #[arg(long)]
    pub no_marker: bool,
    /// Print this process's peak resident memory when done.
    #[arg(long)]
    pub print_peak_memory: bool,
}

/// Applies the flags that override a scene.
fn apply_overrides(scene: &mut Scene, args: &RenderArgs) {
    if let Some(model) = args.model {
        scene.model = model.into();
    }
    if let Some(n) = args.shininess {
        *scene.material.shininess_mut(scene.model) = n;
    }
    if let Some(light) = args.light {
        scene.light.position = light;
    }
    if let Some(gamma) = args.gamma {
        scene.color_mode = match gamma {
            GammaArg::Legacy => ColorMode::Legacy,
            GammaArg::Srgb => ColorMode::Srgb,
        };
    }
    if let Some(texture) = &args.texture {
        scene.floor.texture_path = Some(texture.clone());
        scene.floor.textured = true;
    }
    if args.no_marker {
        scene.show_light_marker = false;
    }
    scene.apply_link();
}

/// The name a batch gives a scene's output: the preset name or the file's stem.
fn output_name(arg: &str) -> String {
    if presets::preset(arg).is_some() && !Path::new(arg).exists() {
        return arg.to_owned();
    }
    Path::new(arg)
        .file_stem()
        .map_or_else(|| arg.to_owned(), |s| s.to_string_lossy().into_owned())
}

/// A model file and the values of its parameters, from `--model-file` and `--param`.
#[derive(Clone, Debug)]
pub struct ModelChoice {
    /// The file as named (on the command line or in the scene).
    pub path: PathBuf,
    /// The checked model file.
    pub file: ModelFile,
    /// One value per declared parameter, in header order, each within its range.
    pub params: Vec<f64>,
}

impl ModelChoice {
    /// What the renderer takes.
    #[must_use]
    pub fn as_custom(&self) -> CustomModel<'_> {
        CustomModel {
            file: &self.file,
            params: &self.params,
            specular_scale: 1.0,
        }
    }

    /// The model's name and its values, `GGX (Trowbridge-Reitz) roughness=0.25`.
    #[must_use]
    pub fn describe(&self) -> String {
        self.file.describe(&self.params)
    }
}

/// Loads `--model-file` and resolves each `--param NAME=VALUE` against its header.
///
/// # Errors
/// [`Failure::Usage`] naming `--model-file` (with the file's `file:line:col`) or `--param`.
pub fn model_choice(
    model_file: Option<&Path>,
    params: &[String],
) -> Result<Option<ModelChoice>, Failure> {
    let Some(path) = model_file else {
        return match params.first() {
            Some(first) => Err(Failure::Usage(format!(
                "--param: '{first}' needs --model-file FILE.wgsl|.glsl|.brdf, whose parameter it sets"
            ))),
            None => Ok(None),
        };
    };
    let file = model_file::load_model_file(path)
        .map_err(|e| Failure::Usage(format!("--model-file: {e}")))?;
    let mut values = file.default_params();
    let mut given = vec![false; values.len()];
    for param in params {
        let usage = |message: String| Failure::Usage(format!("--param: {message}"));
        let (name, text) = param
            .split_once('=')
            .ok_or_else(|| usage(format!("expected NAME=VALUE, found '{param}'")))?;
        let name = name.trim();
        let declared: Vec<&str> = file.header.params.iter().map(|p| p.name.as_str()).collect();
        let index = declared.iter().position(|d| *d == name).ok_or_else(|| {
            let list = if declared.is_empty() {
                "none".to_owned()
            } else {
                declared.join(", ")
            };
            usage(format!(
                "unknown parameter '{name}' of {}; it declares: {list}",
                file.origin
            ))
        })?;
        let decl = &file.header.params[index];
        let value: f64 = text
            .trim()
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| usage(format!("{name}: expected a finite number, found '{text}'")))?;
        if !(decl.min..=decl.max).contains(&value) {
            return Err(usage(format!(
                "{name} = {value} lies outside its declared range {}..{} ({})",
                decl.min, decl.max, file.origin
            )));
        }
        if given[index] {
            return Err(usage(format!("{name} is given twice")));
        }
        given[index] = true;
        values[index] = value;
    }
    Ok(Some(ModelChoice {
        path: path.to_path_buf(),
        file,
        params: values,
    }))
}

/// One scene to render and where it goes.
pub struct Job {
    /// The scene, with the flags' overrides applied and validated.
    pub scene: Scene,
    /// The PNG it is written to.
    pub out: PathBuf,
    /// The model file `--model-file` names, if any (it is also among `models`).
    pub model: Option<ModelChoice>,
    /// The scene's model files read and checked, `models[i]` for `scene.model_files[i]`, with
    /// their values in header order.
    pub models: SceneModels,
}

/// Resolves the scenes and outputs, checking everything before the GPU starts: nothing is
/// written on bad input.
///
/// # Errors
/// [`Failure::Usage`] naming the flag whose value is refused.
pub fn plan(args: &RenderArgs) -> Result<Vec<Job>, Failure> {
    let flag_model = model_choice(args.model_file.as_deref(), &args.params)?;
    let sources: Vec<Option<&str>> = if args.scene.is_empty() {
        vec![None]
    } else {
        args.scene.iter().map(|s| Some(s.as_str())).collect()
    };
    let outs: Vec<PathBuf> = match (&args.out, &args.out_dir) {
        (Some(_), Some(_)) => {
            return Err(Failure::Usage(
                "--out and --out-dir: give one of them, not both".to_owned(),
            ));
        }
        (Some(out), None) if sources.len() == 1 => vec![out.clone()],
        (Some(_), None) => {
            return Err(Failure::Usage(format!(
                "--out: {} scenes need --out-dir DIR, one file each",
                sources.len()
            )));
        }
        (None, Some(dir)) => {
            let mut names: Vec<String> = sources
                .iter()
                .map(|s| s.map_or_else(|| "chapter-default".to_owned(), output_name))
                .collect();
            // Two scenes with the same stem must not write over each other.
            for i in 0..names.len() {
                if names[..i].contains(&names[i]) {
                    names[i] = format!("{}-{}", names[i], i + 1);
                }
            }
            names.iter().map(|n| dir.join(format!("{n}.png"))).collect()
        }
        (None, None) => {
            return Err(Failure::Usage(
                "--out: missing; say where the PNG goes (or --out-dir DIR for a batch)".to_owned(),
            ));
        }
    };
    let mut jobs = Vec::with_capacity(sources.len());
    for (source, out) in sources.into_iter().zip(outs) {
        let mut scene = match source {
            Some(arg) => scene_source::resolve_scene_arg(arg)
                .map_err(|e| Failure::Usage(format!("--scene: {e}")))?,
            None => Scene::default(),
        };
        apply_overrides(&mut scene, args);
        scene
            .validate()
            .map_err(|e| Failure::Usage(e.to_string()))?;
        if let Some(path) = &scene.floor.texture_path
            && scene.floor.textured
        {
            crate::texture::load_texture_file(path).map_err(|e| {
                let flag = if args.texture.is_some() {
                    "--texture"
                } else {
                    "--scene"
                };
                Failure::Usage(format!("{flag}: {e}"))
            })?;
        }
        export::check_destination(&out, args.force).map_err(|e| {
            let flag = if args.out.is_some() {
                "--out"
            } else {
                "--out-dir"
            };
            Failure::Usage(format!("{flag}: {e}"))
        })?;
        let models = scene_models(&mut scene, flag_model.as_ref())?;
        let model = flag_model.clone();
        jobs.push(Job {
            scene,
            out,
            model,
            models,
        });
    }
    Ok(jobs)
}

/// Each of a scene's model files checked, with its values in header order.
pub type SceneModels = Vec<Option<(ModelFile, Vec<f64>)>>;

/// The scene's model files read and checked, `[i]` for `scene.model_files[i]`, with
/// `--model-file` (when given) joined to them and shown in the place of the scene's model; the
/// scene's references get their sources, so the PNG restores the exact lobes.
///
/// # Errors
/// [`Failure::Usage`] naming `--scene` (and the field) or `--model-file`.
fn scene_models(
    scene: &mut Scene,
    flag_model: Option<&ModelChoice>,
) -> Result<SceneModels, Failure> {
    // The scene's model files, each read and checked; `--model-file` joins them in the
    // place of the scene's model. The scene the PNG carries names each with its source, so
    // the PNG restores the exact lobes.
    let mut models = Vec::with_capacity(scene.model_files.len() + 1);
    for (index, reference) in scene.model_files.iter().enumerate() {
        let resolved = model_file::resolve_scene_model(reference, index)
            .map_err(|e| Failure::Usage(format!("--scene: {e}")))?;
        models.push((reference.path.clone(), resolved));
    }
    if let Some(choice) = flag_model {
        if models.len() >= MAX_MODEL_FILES {
            return Err(Failure::Usage(format!(
                "--model-file: the scene holds {MAX_MODEL_FILES} model files already, the \
                 most a scene shows"
            )));
        }
        let index = models.len();
        models.push((
            choice.path.clone(),
            (choice.file.clone(), choice.params.clone()),
        ));
        match scene.view.mode {
            ViewMode::Single => scene.shown_model_file = Some(index),
            ViewMode::SideBySide | ViewMode::Wipe if scene.model == Model::Phong => {
                scene.view.left = SceneChoice::File(index);
            }
            ViewMode::SideBySide | ViewMode::Wipe => {
                scene.view.right = SceneChoice::File(index);
            }
            ViewMode::Difference => {}
        }
    }
    // The scene's own files keep their specular scales (`--model-file`'s is 1).
    let scales: Vec<f64> = scene.model_files.iter().map(|r| r.specular_scale).collect();
    scene.model_files = models
        .iter()
        .zip(scales.into_iter().chain(std::iter::repeat(1.0)))
        .map(|((path, (file, params)), scale)| ModelFileRef {
            specular_scale: scale,
            ..model_file::scene_model_ref(file, path, params)
        })
        .collect();
    Ok(models
        .into_iter()
        .map(|(_, resolved)| Some(resolved))
        .collect())
}

/// Runs `render`.
///
/// # Errors
/// [`Failure::Usage`] for bad input (nothing written), [`Failure::Runtime`] for GPU failures.
pub fn run(
    args: &RenderArgs,
    gpu: impl FnOnce() -> Result<GpuContext, Failure>,
) -> Result<(), Failure> {
    let jobs = plan(args)?;
    let width = args.width.unwrap_or(800);
    let height = args.height.unwrap_or(600);
    let gpu = gpu()?;
    let max = gpu.max_texture_size();
    for (flag, value) in [("--width", width), ("--height", height)] {
        if value > max {
            return Err(Failure::Usage(format!(
                "{flag}: {value} exceeds this adapter's largest texture ({max} px); \
                 render smaller or on an adapter with larger textures"
            )));
        }
    }
    let mut renderer = FloorRenderer::new(&gpu);
    super::inject_test_fault(&gpu);
    for job in &jobs {
        super::check_gpu_faults(&gpu)?;
        let sides = scene_sides(&job.scene, &job.models);
        let rendered = renderer.render_image(&gpu, &job.scene, sides, width, height);
        // A lost device or a validation error is the cause of whatever failed after it, and
        // makes even an image that came back untrustworthy: report it and write nothing.
        super::check_gpu_faults(&gpu)?;
        let image =
            rendered.map_err(|e| Failure::Runtime(anyhow::anyhow!("rendering failed: {e}")))?;
        for warning in renderer.take_warnings() {
            eprintln!("warning: {warning}");
        }
        write_output(&job.out, &image, &job.scene, args.force)?;
        let model = describe_shown(job);
        println!(
            "wrote {} ({width}×{height}, {}, {}, {model}, adapter {})",
            job.out.display(),
            job.scene.view.mode.name(),
            job.scene.color_mode.name(),
            gpu.adapter_summary()
        );
    }
    if args.print_peak_memory
        && let Some(mib) = super::bench::peak_memory_mib()
    {
        println!("peak memory: {mib:.0} MiB");
    }
    Ok(())
}

/// The models a job shows, as its summary line names them: `Phong 8`, `GGX (Trowbridge-Reitz)
/// roughness=0.25`, or both of a pair, `Phong 8 | Blinn-Phong 32`.
fn describe_shown(job: &Job) -> String {
    let scene = &job.scene;
    let describe = |choice: SceneChoice| match choice {
        SceneChoice::Builtin(model) => {
            format!("{} {}", model.name(), scene.material.shininess(model))
        }
        SceneChoice::File(index) => match job.models.get(index) {
            Some(Some((file, params))) => file.describe(params),
            _ => format!("model_files[{index}]"),
        },
    };
    if scene.view.mode == ViewMode::Single {
        describe(scene.single_choice())
    } else {
        let [left, right] = scene.side_choices();
        format!("{} | {}", describe(left), describe(right))
    }
}

fn write_output(
    path: &Path,
    image: &image::RgbaImage,
    scene: &Scene,
    force: bool,
) -> Result<(), Failure> {
    let bytes = png_scene::encode_png_with_scene(image, scene)
        .map_err(|e| Failure::Runtime(anyhow::anyhow!("encoding {}: {e}", path.display())))?;
    export::write_atomic(path, &bytes, force).map_err(out_failure)
}

/// A failed write of `--out`: the destination's fault is bad input (exit 2), a failed write is
/// failed work (exit 1).
#[must_use]
pub fn out_failure(e: ExportError) -> Failure {
    match e {
        ExportError::Exists(_) | ExportError::NotAFile { .. } | ExportError::Folder { .. } => {
            Failure::Usage(format!("--out: {e}"))
        }
        ExportError::Write { .. } => Failure::Runtime(e.into()),
    }
}
