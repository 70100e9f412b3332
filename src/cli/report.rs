//! `specular-lab report`: error against run time for every shading variant, as report.md,
//! report.csv, report.png and report.svg.

use std::path::PathBuf;

use crate::experiments::report::{
    ChartFiles, error_time_chart, error_time_chart_svg, write_report_files,
};
use crate::experiments::report::{ReportOptions, run_report};
use crate::gpu::GpuContext;
use crate::scene_io::scene_source;
use clap::Args;

use super::Failure;
use super::args::parse_size;

/// Flags of `report`.
#[derive(Args)]
pub struct ReportArgs {
    /// The scene: a file (.toml or exported .png) or a preset name [default: the chapter's].
    #[arg(long, value_name = "FILE|PRESET")]
    pub scene: Option<String>,
    /// Image width.
    #[arg(long, default_value_t = 1920, value_parser = parse_size)]
    pub width: u32,
    /// Image height.
    #[arg(long, default_value_t = 1080, value_parser = parse_size)]
    pub height: u32,
    /// Frames timed per variant, over 5 interleaved rounds (each round after a warm-up frame).
    #[arg(long, default_value_t = 30)]
    pub frames: usize,
    /// Output folder for report.md, report.csv, report.png and report.svg.
    #[arg(long, default_value = "report")]
    pub out: PathBuf,
    /// Overwrite report files that exist.
    #[arg(long)]
    pub force: bool,
}

/// Runs `report`.
///
/// # Errors
/// [`Failure::Usage`] for bad input, [`Failure::Runtime`] when the GPU work fails.
pub fn run(
    args: &ReportArgs,
    gpu: impl FnOnce() -> Result<GpuContext, Failure>,
) -> Result<(), Failure> {
    let scene = match &args.scene {
        Some(arg) => scene_source::resolve_scene_arg(arg)
            .map_err(|e| Failure::Usage(format!("--scene: {e}")))?,
        None => crate::scene::Scene::default(),
    };
    if args.frames < 30 {
        return Err(Failure::Usage(format!(
            "--frames: at least 30 frames give a median and spread worth reporting, found {}",
            args.frames
        )));
    }
    for name in ["report.md", "report.csv", "report.png", "report.svg"] {
        crate::export::check_destination(&args.out.join(name), args.force).or_else(|e| {
            match e {
                // A missing folder is created.
                crate::export::ExportError::Folder { .. } if !args.out.exists() => Ok(()),
                other => Err(Failure::Usage(format!("--out: {other}"))),
            }
        })?;
    }
    let gpu = gpu()?;
    let options = ReportOptions {
        width: args.width,
        height: args.height,
        frames: args.frames,
        ..ReportOptions::default()
    };
    let progress = super::progress::Progress::new();
    let report = run_report(&gpu, &scene, &options, |fraction, stage| {
        progress.stage(fraction, stage);
    })
    .map_err(|e| Failure::Runtime(e.into()))?;
    drop(progress);
    let (chart, _) = error_time_chart(&report, 900, 600).map_err(|e| Failure::Runtime(e.into()))?;
    let png = crate::export::encode_png(&chart, &args.out.join("report.png"))
        .map_err(|e| Failure::Runtime(e.into()))?;
    let svg = error_time_chart_svg(&report, 900, 600).map_err(|e| Failure::Runtime(e.into()))?;
    let chart = ChartFiles { png, svg };
    let written = write_report_files(&args.out, &report, Some(&chart), args.force)
        .map_err(|e| Failure::Runtime(e.into()))?;
    println!("{}", report.to_markdown());
    for path in written {
        println!("wrote {}", path.display());
    }
    Ok(())
}
