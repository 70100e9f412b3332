//! `specular-lab stability`: the GPU probe against the f64 mirror, as a table.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use crate::experiments::stability::{
    run_stability_with_progress, stability_chart, stability_chart_svg,
};
use crate::gpu::GpuContext;

use super::Failure;

/// A backend the probe can be run on.
#[derive(Clone, Copy, ValueEnum)]
pub enum BackendArg {
    /// Vulkan (lavapipe without a GPU).
    Vulkan,
    /// OpenGL / GLES (llvmpipe without a GPU).
    Gl,
    /// Metal.
    Metal,
    /// Direct3D 12.
    Dx12,
}

/// The arguments of `stability`.
#[derive(Args)]
pub struct StabilityArgs {
    /// The backend to probe (default: `WGPU_BACKEND`, else the best adapter).
    #[arg(long, value_enum)]
    pub backend: Option<BackendArg>,
    /// Also write the table as CSV.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Also write the chart of error against shininess as stability.png and stability.svg
    /// into this folder (created if missing).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Overwrite the CSV or chart files if they exist.
    #[arg(long)]
    pub force: bool,
}

/// Checks the arguments, runs the probe and fails when the GPU breaks the contract.
///
/// # Errors
/// [`Failure::Usage`] for an unusable `--csv` target, [`Failure::Runtime`] when the probe fails
/// or the contract is broken.
pub fn run(args: &StabilityArgs) -> Result<(), Failure> {
    if let Some(path) = &args.csv {
        crate::export::check_destination(path, args.force)
            .map_err(|e| Failure::Usage(format!("--csv: {e}")))?;
    }
    if let Some(dir) = &args.plot {
        for name in CHART_FILES {
            crate::export::check_destination(&dir.join(name), args.force).or_else(|e| {
                match e {
                    // A missing folder is created.
                    crate::export::ExportError::Folder { .. } if !dir.exists() => Ok(()),
                    other => Err(Failure::Usage(format!("--plot: {other}"))),
                }
            })?;
        }
    }
    let backends = args.backend.map(|b| match b {
        BackendArg::Vulkan => wgpu::Backends::VULKAN,
        BackendArg::Gl => wgpu::Backends::GL,
        BackendArg::Metal => wgpu::Backends::METAL,
        BackendArg::Dx12 => wgpu::Backends::DX12,
    });
    let gpu = super::headless_gpu_on(backends)?;
    let passed = probe(&gpu, args)?;
    if passed {
        Ok(())
    } else {
        Err(Failure::Runtime(anyhow::anyhow!(
            "the GPU breaks the shading contract (see the table above)"
        )))
    }
}

/// The chart's files inside `--plot`'s folder.
const CHART_FILES: [&str; 2] = ["stability.png", "stability.svg"];

/// Prints the report, writes the CSV and the chart if asked, and says whether the contract holds.
///
/// # Errors
/// When the probe, the chart or a write fails.
fn probe(gpu: &GpuContext, args: &StabilityArgs) -> anyhow::Result<bool> {
    let progress = super::progress::Progress::new();
    let report =
        run_stability_with_progress(gpu, |fraction, stage| progress.stage(fraction, stage))?;
    drop(progress);
    println!("{}", report.to_table());
    if let Some(path) = &args.csv {
        crate::export::write_atomic(path, report.to_csv().as_bytes(), args.force)?;
        println!("wrote {}", path.display());
    }
    if let Some(dir) = &args.plot {
        std::fs::create_dir_all(dir)
            .map_err(|e| anyhow::anyhow!("cannot create the folder '{}': {e}", dir.display()))?;
        let png_path = dir.join(CHART_FILES[0]);
        let png = crate::export::encode_png(&stability_chart(&report, 900, 560)?, &png_path)?;
        crate::export::write_atomic(&png_path, &png, args.force)?;
        let svg_path = dir.join(CHART_FILES[1]);
        let svg = stability_chart_svg(&report, 900, 560)?;
        crate::export::write_atomic(&svg_path, svg.as_bytes(), args.force)?;
        println!("wrote {} and {}", png_path.display(), svg_path.display());
    }
    Ok(report.passed())
}
