//! `specular-lab plot slice|albedo`: the BRDF views headless, as a PNG chart or a CSV table:
//! the θh/θd image slice at one φd (or the signed difference of two lobes' slices, with
//! `--minus-…`), and the directional albedo against incidence, of a built-in model (f64
//! mirror) or a model file (GPU).

use std::path::PathBuf;

use clap::{Args, Subcommand};

use super::Failure;
use super::args::{parse_shininess, parse_size};
use super::render::{ModelArg, model_choice, out_failure};
use crate::analysis::brdf_lobe::BrdfLobe;
use crate::analysis::model_curves::ModelLobe;
use crate::analysis::slice::{
    DEFAULT_PHI_D_DEG, DIFFERENCE_TITLE, DIFFERENCE_VALUE_NAME, MIN_SLICE_SAMPLES, Slice, slice,
    slice_difference,
};
use crate::experiments::albedo_chart::albedo_chart;
use crate::experiments::albedo_curve::{albedo_curve, curve_incidences};
use crate::experiments::brdf_csv::{albedo_csv, slice_csv};
use crate::experiments::plot_style::too_small;
use crate::experiments::report::palette_colour;
use crate::experiments::slice_chart::{ColourScale, SlicePanel, slice_chart};
use crate::export;
use crate::gpu::lobe_eval::{LobeEvalError, LobeEvaluator};
use crate::scene::Scene;
use crate::shading::Model;

/// The most samples along each axis of a slice.
const MAX_SLICE_SAMPLES: usize = 4096;

/// The BRDF views.
#[derive(Subcommand)]
pub enum PlotCommand {
    /// The image slice: the lobe over the half angle θh (across) and the difference angle θd
    /// (up), 0° to 90° each, at one φd: a false-colour PNG with a colour bar, or a CSV with
    /// a row per sample (θh, θd, φd in degrees, value).
    Slice(SliceArgs),
    /// The directional albedo against the angle of incidence, 0° to 89°: a PNG with the line
    /// at 1, or a CSV with a row per incidence (degrees, albedo, error bound, resolved).
    Albedo(AlbedoArgs),
}

/// The lobe a view shows: a built-in model or a model file.
#[derive(Args)]
pub struct LobeArgs {
    /// A built-in specular model (f64 mirror).
    #[arg(long, value_enum, conflicts_with = "model_file")]
    pub model: Option<ModelArg>,
    /// Exponent of the built-in model, in [0, 1e7] (default: the chapter's 8 or 32).
    #[arg(long, value_name = "N", value_parser = parse_shininess,
          allow_negative_numbers = true, conflicts_with = "model_file")]
    pub shininess: Option<f32>,
    /// Scale the built-in lobe to a BRDF (`(n + 2)/2π` for Phong; Blinn-Phong's factor
    /// returns all energy at normal incidence) instead of the chapter's bare factor.
    #[arg(long, conflicts_with = "model_file")]
    pub normalized: bool,
    /// A model file (WGSL or GLSL with a `// @model` header, or a BRDF Explorer .brdf file),
    /// evaluated on the GPU.
    #[arg(long, value_name = "FILE.wgsl|.glsl|.brdf")]
    pub model_file: Option<PathBuf>,
    /// A parameter of the model file as NAME=VALUE, within its declared range; repeat for
    /// several (default: the header's defaults).
    #[arg(long = "param", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    pub params: Vec<String>,
}

/// The lobe subtracted from `--model`/`--model-file`'s in a difference slice: the same flags,
/// each named `--minus-…`.
#[derive(Args)]
pub struct MinusLobeArgs {
    /// Plot the signed difference (the first lobe's slice minus this built-in model's),
    /// beside both slices, in the difference view's heat map.
    #[arg(
        long,
        value_enum,
        value_name = "MODEL",
        conflicts_with = "minus_model_file"
    )]
    pub minus_model: Option<ModelArg>,
    /// Exponent of the subtracted built-in model (default: the chapter's 8 or 32).
    #[arg(long, value_name = "N", value_parser = parse_shininess,
          allow_negative_numbers = true, conflicts_with = "minus_model_file")]
    pub minus_shininess: Option<f32>,
    /// The subtracted built-in lobe scaled to a BRDF.
    #[arg(long, conflicts_with = "minus_model_file")]
    pub minus_normalized: bool,
    /// Plot the signed difference with this model file's slice subtracted.
    #[arg(long, value_name = "FILE.wgsl|.glsl|.brdf")]
    pub minus_model_file: Option<PathBuf>,
    /// A parameter of the subtracted model file as NAME=VALUE; repeat for several.
    #[arg(
        long = "minus-param",
        value_name = "NAME=VALUE",
        allow_hyphen_values = true
    )]
    pub minus_params: Vec<String>,
}

impl MinusLobeArgs {
    /// The subtracted lobe's flags as a lobe's, when any is given.
    fn lobe(&self) -> Option<LobeArgs> {
        let given = self.minus_model.is_some()
            || self.minus_shininess.is_some()
            || self.minus_normalized
            || self.minus_model_file.is_some()
            || !self.minus_params.is_empty();
        given.then(|| LobeArgs {
            model: self.minus_model,
            shininess: self.minus_shininess,
            normalized: self.minus_normalized,
            model_file: self.minus_model_file.clone(),
            params: self.minus_params.clone(),
        })
    }
}

/// Where a view goes.
#[derive(Args)]
pub struct OutArgs {
    /// Output file: a chart (.png) or the values (.csv).
    #[arg(long, value_name = "FILE.png|FILE.csv")]
    pub out: PathBuf,
    /// Chart width in pixels (PNG).
    #[arg(long, value_parser = parse_size, allow_negative_numbers = true)]
    pub width: Option<u32>,
    /// Chart height in pixels (PNG).
    #[arg(long, value_parser = parse_size, allow_negative_numbers = true)]
    pub height: Option<u32>,
    /// Overwrite the output file if it exists.
    #[arg(long)]
    pub force: bool,
}

/// Flags of `plot slice`.
#[derive(Args)]
pub struct SliceArgs {
    /// The lobe.
    #[command(flatten)]
    pub lobe: LobeArgs,
    /// φd, the light's azimuth round the half vector, degrees in [0, 360].
    #[arg(long, value_name = "DEG", default_value_t = DEFAULT_PHI_D_DEG,
          value_parser = parse_phi_d, allow_negative_numbers = true)]
    pub phi_d: f64,
    /// Samples along each axis, in [256, 4096].
    #[arg(long, value_name = "N", default_value_t = MIN_SLICE_SAMPLES,
          value_parser = parse_samples, allow_negative_numbers = true)]
    pub samples: usize,
    /// Colours on a log scale (four decades below the largest value).
    #[arg(long)]
    pub log: bool,
    /// The lobe subtracted, for a difference slice.
    #[command(flatten)]
    pub minus: MinusLobeArgs,
    /// The output.
    #[command(flatten)]
    pub out: OutArgs,
}

/// Flags of `plot albedo`.
#[derive(Args)]
pub struct AlbedoArgs {
    /// The lobe.
    #[command(flatten)]
    pub lobe: LobeArgs,
    /// Step between incidences, degrees in [0.1, 89].
    #[arg(long, value_name = "DEG", default_value_t = 1.0, value_parser = parse_step,
          allow_negative_numbers = true)]
    pub step: f64,
    /// The output.
    #[command(flatten)]
    pub out: OutArgs,
}

/// A finite number of degrees in `range`.
fn parse_degrees(text: &str, range: std::ops::RangeInclusive<f64>) -> Result<f64, String> {
    let value: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("expected a number of degrees, found '{text}'"))?;
    if range.contains(&value) {
        Ok(value)
    } else {
        Err(format!(
            "expected an angle in [{}, {}] degrees, found {value}",
            range.start(),
            range.end()
        ))
    }
}

fn parse_phi_d(text: &str) -> Result<f64, String> {
    parse_degrees(text, 0.0..=360.0)
}

fn parse_step(text: &str) -> Result<f64, String> {
    parse_degrees(text, 0.1..=89.0)
}

fn parse_samples(text: &str) -> Result<usize, String> {
    let value: usize = text
        .trim()
        .parse()
        .map_err(|_| format!("expected a whole number, found '{text}'"))?;
    if (MIN_SLICE_SAMPLES..=MAX_SLICE_SAMPLES).contains(&value) {
        Ok(value)
    } else {
        Err(format!(
            "expected {MIN_SLICE_SAMPLES} to {MAX_SLICE_SAMPLES} samples, found {value}"
        ))
    }
}

/// What `--out` is written as.
#[derive(Clone, Copy, PartialEq, Eq)]
enum OutKind {
    Png,
    Csv,
}

/// The output's kind and the chart's size, checked before any work.
///
/// # Errors
/// [`Failure::Usage`] naming `--out`, `--width` or `--height`.
fn plan_out(out: &OutArgs, default_size: (u32, u32)) -> Result<(OutKind, (u32, u32)), Failure> {
    let extension = out
        .out
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let kind = match extension.as_deref() {
        Some("png") => OutKind::Png,
        Some("csv") => OutKind::Csv,
        _ => {
            return Err(Failure::Usage(format!(
                "--out: expected FILE.png or FILE.csv, found '{}'",
                out.out.display()
            )));
        }
    };
    export::check_destination(&out.out, out.force).map_err(out_failure)?;
    let size = (
        out.width.unwrap_or(default_size.0),
        out.height.unwrap_or(default_size.1),
    );
    if kind == OutKind::Png
        && let Some(why) = too_small(size.0, size.1)
    {
        return Err(Failure::Usage(format!("--width/--height: {why}")));
    }
    Ok((kind, size))
}

/// Builds the lobe `args` name and runs `work` on it: a built-in model at once, a model file on
/// the headless GPU (its faults are the command's failure).
///
/// # Errors
/// [`Failure::Usage`] for a bad model file or parameter, [`Failure::Runtime`] when the GPU
/// fails.
fn with_lobe<T>(
    args: &LobeArgs,
    work: impl FnOnce(&BrdfLobe<'_>) -> Result<T, LobeEvalError>,
) -> Result<T, Failure> {
    let runtime = |e: LobeEvalError| Failure::Runtime(e.into());
    let Some(choice) = model_choice(args.model_file.as_deref(), &args.params)? else {
        // Checked here, not by clap: its "required" error names the flag on a second line,
        // and the CLI prints one.
        let model = Model::from(args.model.ok_or_else(|| {
            Failure::Usage(
                "--model: missing; give --model phong|blinn-phong or --model-file FILE.wgsl|.glsl|.brdf"
                    .to_owned(),
            )
        })?);
        let shininess = args
            .shininess
            .unwrap_or_else(|| Scene::default().material.shininess(model));
        return work(&BrdfLobe::Builtin {
            model,
            shininess: f64::from(shininess),
            normalized: args.normalized,
        })
        .map_err(runtime);
    };
    let gpu = super::headless_gpu()?;
    let evaluator = LobeEvaluator::new(&gpu, &choice.file).map_err(runtime)?;
    let name = choice.describe();
    let lobe = BrdfLobe::File {
        gpu: &gpu,
        lobe: ModelLobe {
            evaluator: &evaluator,
            params: &choice.params,
        },
        name: &name,
        normalized: choice.file.header.value_is_brdf(),
    };
    let result = work(&lobe);
    super::check_gpu_faults(&gpu)?;
    result.map_err(runtime)
}

/// Runs a plot command.
///
/// # Errors
/// [`Failure::Usage`] for bad input (nothing written), [`Failure::Runtime`] for failed work.
pub fn run(command: &PlotCommand) -> Result<(), Failure> {
    match command {
        PlotCommand::Slice(args) => run_slice(args),
        PlotCommand::Albedo(args) => run_albedo(args),
    }
}

/// One lobe's slice on the grid `args` names, with its title and what its values are.
///
/// # Errors
/// As [`with_lobe`].
fn lobe_slice(lobe: &LobeArgs, args: &SliceArgs) -> Result<(Slice, String, &'static str), Failure> {
    with_lobe(lobe, |lobe| {
        let slice = slice(lobe, args.samples, args.phi_d)?;
        let title = format!("{} ({})", lobe.name(), lobe.source());
        Ok((slice, title, lobe.value_name()))
    })
}

/// `failure` with every flag it names as the subtracted lobe's: `--model` as `--minus-model`.
fn as_minus(failure: Failure) -> Failure {
    match failure {
        Failure::Usage(message) => Failure::Usage(message.replace("--", "--minus-")),
        other @ Failure::Runtime(_) => other,
    }
}

fn run_slice(args: &SliceArgs) -> Result<(), Failure> {
    let minus = args.minus.lobe();
    let panels = if minus.is_some() { 3 } else { 1 };
    let (kind, size) = plan_out(&args.out, (760 * panels, 640))?;
    let mut slices = vec![lobe_slice(&args.lobe, args)?];
    if let Some(minus) = &minus {
        slices.push(lobe_slice(minus, args).map_err(as_minus)?);
        let difference =
            slice_difference(&slices[0].0, &slices[1].0).map_err(|e| Failure::Runtime(e.into()))?;
        slices.push((
            difference,
            DIFFERENCE_TITLE.to_owned(),
            DIFFERENCE_VALUE_NAME,
        ));
    }
    let title = slices
        .iter()
        .take(2)
        .map(|(_, title, _)| title.as_str())
        .collect::<Vec<_>>()
        .join(" | ");
    let bytes = match kind {
        OutKind::Png => {
            let chart: Vec<SlicePanel<'_>> = slices
                .iter()
                .enumerate()
                .map(|(i, (slice, title, value_name))| SlicePanel {
                    slice,
                    title,
                    value_name,
                    scale: if i == 2 {
                        ColourScale::difference(slice)
                    } else {
                        ColourScale::of(slice, args.log)
                    },
                })
                .collect();
            let image =
                slice_chart(&chart, &title, size).map_err(|e| Failure::Runtime(e.into()))?;
            export::encode_png(&image, &args.out.out).map_err(out_failure)?
        }
        OutKind::Csv => {
            let columns: Vec<(&str, &Slice)> = if let [(only, _, _)] = slices.as_slice() {
                vec![("value", only)]
            } else {
                slices.iter().map(|(s, t, _)| (t.as_str(), s)).collect()
            };
            slice_csv(&columns).into_bytes()
        }
    };
    export::write_atomic(&args.out.out, &bytes, args.out.force).map_err(out_failure)?;
    let shown = slices.last().map_or(&slices[0].0, |(s, _, _)| s);
    println!(
        "wrote {} ({n}×{n} slice{} at φd = {}°, {title}, values {:.4e} to {:.4e})",
        args.out.out.display(),
        if minus.is_some() {
            "s and their difference"
        } else {
            ""
        },
        shown.phi_d_deg,
        shown.min,
        shown.max,
        n = shown.samples,
    );
    Ok(())
}

fn run_albedo(args: &AlbedoArgs) -> Result<(), Failure> {
    let (kind, size) = plan_out(&args.out, (800, 520))?;
    let incidences = curve_incidences(args.step);
    let (curve, source) = with_lobe(&args.lobe, |lobe| {
        Ok((albedo_curve(lobe, &incidences)?, lobe.source()))
    })?;
    let bytes = match kind {
        OutKind::Png => {
            let title = format!("{} ({source})", curve.label);
            let image = albedo_chart(&[(&curve, palette_colour(0))], &title, size)
                .map_err(|e| Failure::Runtime(e.into()))?;
            export::encode_png(&image, &args.out.out).map_err(out_failure)?
        }
        OutKind::Csv => albedo_csv(&[&curve]).into_bytes(),
    };
    export::write_atomic(&args.out.out, &bytes, args.out.force).map_err(out_failure)?;
    println!(
        "wrote {} (albedo at {} incidences, {} ({source}), error bound up to {:.1e})",
        args.out.out.display(),
        curve.incidence_deg.len(),
        curve.label,
        curve.worst_error()
    );
    Ok(())
}
