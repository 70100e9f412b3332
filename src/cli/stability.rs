//! `specular-lab stability`: the GPU probe against the f64 mirror, as a table.

use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};

use specular_lab::experiments::stability::run_stability_with_progress;
use specular_lab::gpu::GpuContext;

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
    /// Overwrite the CSV file if it exists.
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
        specular_lab::export::check_destination(path, args.force)
            .map_err(|e| Failure::Usage(format!("--csv: {e}")))?;
    }
    let backends = args.backend.map(|b| match b {
        BackendArg::Vulkan => wgpu::Backends::VULKAN,
        BackendArg::Gl => wgpu::Backends::GL,
        BackendArg::Metal => wgpu::Backends::METAL,
        BackendArg::Dx12 => wgpu::Backends::DX12,
    });
    let gpu = super::headless_gpu_on(backends)?;
    let passed = probe(&gpu, args.csv.as_deref(), args.force)?;
    if passed {
        Ok(())
    } else {
        Err(Failure::Runtime(anyhow::anyhow!(
            "the GPU breaks the shading contract (see the table above)"
        )))
    }
}

/// Prints the report, writes the CSV if asked, and says whether the contract holds.
///
/// # Errors
/// When the probe or the CSV write fails.
fn probe(gpu: &GpuContext, csv: Option<&Path>, overwrite: bool) -> anyhow::Result<bool> {
    let progress = super::progress::Progress::new();
    let report =
        run_stability_with_progress(gpu, |fraction, stage| progress.stage(fraction, stage))?;
    drop(progress);
    println!("{}", report.to_table());
    if let Some(path) = csv {
        specular_lab::export::write_atomic(path, report.to_csv().as_bytes(), overwrite)?;
        println!("wrote {}", path.display());
    }
    Ok(report.passed())
}
