//! `specular-lab model check FILE`: a user's model file checked on the GPU.

use std::path::PathBuf;

use clap::Subcommand;

use super::Failure;
use crate::experiments::{model_check, model_fit};
use crate::model_file;
use crate::scene::Scene;
use crate::scene_io::scene_source;
use crate::shading::Model;

/// Model file commands.
#[derive(Subcommand)]
pub enum ModelCommand {
    /// Check a model file (WGSL or GLSL with a `// @model` header, or a BRDF Explorer .brdf file)
    /// on the GPU: NaN/Inf and negative values over hard cases, values above its bound, reciprocity, directional albedo against
    /// incidence and the falloff's shape, at each parameter's range ends and default. Exits 0
    /// when clean, 1 when NaN/Inf or negative values are found, 2 for a bad file.
    Check {
        /// The model file.
        #[arg(value_name = "FILE.wgsl|.glsl|.brdf")]
        file: PathBuf,
    },
    /// Fit one parameter of a model file so that its lobe best matches Phong or Blinn-Phong at
    /// an exponent in the plane of incidence or over the floor pixels of a scene's camera
    /// (shapes: both scaled to a peak of 1), e.g. the GGX roughness that matches Blinn-Phong 32.
    Fit {
        /// The model file.
        #[arg(value_name = "FILE.wgsl|.glsl|.brdf")]
        file: PathBuf,
        /// The lobe to match: `phong:N` or `blinn-phong:N`.
        #[arg(long, value_name = "MODEL:N", value_parser = parse_target)]
        to: (Model, f64),
        /// The parameter to fit (default: the first one).
        #[arg(long, value_name = "NAME")]
        param: Option<String>,
        /// Angle of the light from the normal, degrees, in [0, 89] (with `--over plane`).
        #[arg(long, value_name = "DEG", default_value_t = 30.0, value_parser = parse_incidence)]
        incidence: f64,
        /// Where the lobes are compared: the plane of incidence, or the floor pixels that the
        /// scene's camera sees.
        #[arg(long, value_enum, default_value_t = FitOver::Plane)]
        over: FitOver,
        /// The scene whose floor pixels are fitted (FILE.toml, PNG or preset name; with
        /// `--over floor-pixels`) [default: the chapter's].
        #[arg(long, value_name = "SOURCE")]
        scene: Option<String>,
        /// Width of the view whose floor pixels are fitted.
        #[arg(long, value_name = "PX", default_value_t = 320, value_parser = super::args::parse_size)]
        width: u32,
        /// Height of the view whose floor pixels are fitted.
        #[arg(long, value_name = "PX", default_value_t = 240, value_parser = super::args::parse_size)]
        height: u32,
    },
}

/// Where `model fit` compares the lobes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FitOver {
    /// The plane of incidence, the light at `--incidence` from the normal.
    Plane,
    /// The floor pixels of the scene's camera.
    FloorPixels,
}

/// `phong:N` or `blinn-phong:N`.
fn parse_target(text: &str) -> Result<(Model, f64), String> {
    let (name, exponent) = text
        .split_once(':')
        .ok_or_else(|| format!("expected phong:N or blinn-phong:N, found '{text}'"))?;
    let model = match name {
        "phong" => Model::Phong,
        "blinn-phong" => Model::BlinnPhong,
        other => {
            return Err(format!(
                "unknown model '{other}': expected phong or blinn-phong"
            ));
        }
    };
    let n = super::args::parse_shininess(exponent)?;
    Ok((model, f64::from(n)))
}

/// An angle in [0, 89] degrees.
fn parse_incidence(text: &str) -> Result<f64, String> {
    let value: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("expected a number of degrees, found '{text}'"))?;
    if (0.0..=89.0).contains(&value) {
        Ok(value)
    } else {
        Err(format!(
            "expected an angle in [0, 89] degrees, found {value}"
        ))
    }
}

/// Runs a model command.
///
/// # Errors
/// [`Failure::Usage`] for a bad file (its `file:line:col`), [`Failure::Runtime`] when the GPU
/// fails or the model gives NaN/Inf or negative values.
pub fn run(command: &ModelCommand) -> Result<(), Failure> {
    match command {
        ModelCommand::Check { file } => {
            let model =
                model_file::load_model_file(file).map_err(|e| Failure::Usage(e.to_string()))?;
            let gpu = super::headless_gpu()?;
            let check =
                model_check::check_model(&gpu, &model).map_err(|e| Failure::Runtime(e.into()))?;
            super::check_gpu_faults(&gpu)?;
            println!("{}", file.display());
            print!("{}", check.to_markdown());
            println!("(adapter {}, GPU f32 values)", gpu.adapter_summary());
            if check.broken() {
                return Err(Failure::Runtime(anyhow::anyhow!(
                    "{}: NaN/Inf or negative values (see the table)",
                    file.display()
                )));
            }
            Ok(())
        }
        ModelCommand::Fit { .. } => run_fit(command),
    }
}

/// `model fit`.
fn run_fit(command: &ModelCommand) -> Result<(), Failure> {
    let ModelCommand::Fit {
        file,
        to: (target, exponent),
        param,
        incidence,
        over,
        scene,
        width,
        height,
    } = command
    else {
        return Ok(());
    };
    if *over == FitOver::Plane && scene.is_some() {
        return Err(Failure::Usage(
            "--scene: only with --over floor-pixels".to_owned(),
        ));
    }
    let scene = match scene {
        Some(arg) => scene_source::resolve_scene_arg(arg)
            .map_err(|e| Failure::Usage(format!("--scene: {e}")))?,
        None => Scene::default(),
    };
    let model = model_file::load_model_file(file).map_err(|e| Failure::Usage(e.to_string()))?;
    let names: Vec<&str> = model
        .header
        .params
        .iter()
        .map(|p| p.name.as_str())
        .collect();
    let index = match param {
        Some(name) => names.iter().position(|n| n == name).ok_or_else(|| {
            Failure::Usage(format!(
                "--param: '{name}' is not a parameter of {} (it has: {})",
                file.display(),
                names.join(", ")
            ))
        })?,
        None if names.is_empty() => {
            return Err(Failure::Usage(format!(
                "{}: the model has no parameter to fit",
                file.display()
            )));
        }
        None => 0,
    };
    let gpu = super::headless_gpu()?;
    let (fit, place) = match over {
        FitOver::Plane => (
            model_fit::fit_param(&gpu, &model, index, *target, *exponent, *incidence),
            format!("in the plane of incidence at {incidence}°"),
        ),
        FitOver::FloorPixels => (
            model_fit::fit_param_floor(
                &gpu,
                &model,
                index,
                *target,
                *exponent,
                &scene,
                (*width, *height),
            ),
            format!("over the floor pixels of the scene's camera at {width}×{height}"),
        ),
    };
    let fit = fit.map_err(|e| Failure::Runtime(e.into()))?;
    super::check_gpu_faults(&gpu)?;
    println!(
        "{} {} = {:.4} matches {} {exponent} {place} \
             (rms of the peak-normalized residual {:.2e}{}; GPU f32 for the {}model, f64 \
             mirror for {})",
        model.header.name,
        fit.name,
        fit.value,
        target.name(),
        fit.rms,
        if fit.at_range_end {
            ", at the end of its range"
        } else {
            ""
        },
        model.value_meaning(),
        target.name()
    );
    if fit.peak_scale.is_finite() {
        // What the app's "also match the peak" sets: the pair then looks alike on the floor.
        println!(
            "peak: a specular scale of ×{:.4} makes it peak as bright as {} {exponent} \
             (a scene's model_files[].specular_scale)",
            fit.peak_scale,
            target.name()
        );
    }
    Ok(())
}
