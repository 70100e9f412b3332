//! The command line: its parser, the subcommands (each owning its arguments) and what they
//! share: the failure kinds and the headless GPU. It lives in the library, not the binary, so
//! that the fuzz targets and the tests reach the very checks a user's arguments go through;
//! `src/main.rs` only calls [`main`].

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::gpu::{GpuContext, GpuError};
use render::RenderArgs;
use scene::SceneCommand;

pub mod args;
pub mod bench;
pub mod drag_bench;
pub mod model;
pub mod plot;
pub mod progress;
pub mod render;
pub mod report;
pub mod scene;
pub mod stability;
pub mod xvfb;

/// How a command failed: bad input (exit 2, one line naming the flag) or a runtime failure
/// (exit 1).
pub enum Failure {
    /// Bad input: nothing was done.
    Usage(String),
    /// The work failed.
    Runtime(anyhow::Error),
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        Self::Runtime(e)
    }
}

/// The environment variable of the CLI's fault test hook: `lose-device` destroys the device,
/// `validation-error` makes one uncaught validation error, both right before the first render.
pub const TEST_GPU_FAULT_VAR: &str = "SPECULAR_LAB_TEST_GPU_FAULT";

/// Injects the fault `SPECULAR_LAB_TEST_GPU_FAULT` names, if any: how the tests check that a lost
/// device or a validation error ends a command with one line and exit 1.
pub fn inject_test_fault(gpu: &GpuContext) {
    match std::env::var(TEST_GPU_FAULT_VAR).as_deref() {
        Ok("lose-device") => gpu.device.destroy(),
        Ok("validation-error") => {
            // MAP_READ may only go with COPY_DST: wgpu refuses this buffer.
            let _ = gpu.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("test fault"),
                size: 4,
                usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::STORAGE,
                mapped_at_creation: false,
            });
        }
        _ => {}
    }
}

/// A fault the device reported, as the command's failure (exit 1).
///
/// # Errors
/// [`Failure::Runtime`] naming the fault.
pub fn check_gpu_faults(gpu: &GpuContext) -> Result<(), Failure> {
    match gpu.fault() {
        Some(fault) => Err(Failure::Runtime(anyhow::anyhow!("{fault}"))),
        None => Ok(()),
    }
}

/// The headless GPU on the backends of `WGPU_BACKEND` (a bad value is a usage error).
///
/// # Errors
/// [`Failure::Usage`] for a bad `WGPU_BACKEND`, [`Failure::Runtime`] without an adapter.
pub fn headless_gpu() -> Result<GpuContext, Failure> {
    headless_gpu_on(None)
}

/// The headless GPU on `backends` (None: `WGPU_BACKEND`, else every backend).
///
/// # Errors
/// As [`headless_gpu`].
pub fn headless_gpu_on(backends: Option<wgpu::Backends>) -> Result<GpuContext, Failure> {
    GpuContext::headless(backends).map_err(|e| match e {
        GpuError::UnknownBackend(_) => Failure::Usage(format!("WGPU_BACKEND: {e}")),
        other => Failure::Runtime(other.into()),
    })
}

/// Explore Phong and Blinn-Phong specular lighting on the `LearnOpenGL` wooden floor.
#[derive(Parser)]
#[command(version, about)]
pub struct Cli {
    #[command(subcommand)]
    /// The subcommand; none runs the app.
    pub command: Option<Command>,
}

/// The subcommands of `specular-lab`.
#[derive(Subcommand)]
pub enum Command {
    /// Render scenes headless (no window, no display needed) to PNGs that carry their scene.
    Render(RenderArgs),
    /// Error against run time of every shading variant: report.md, report.csv, report.png and
    /// report.svg.
    Report(report::ReportArgs),
    /// Scene files: check one, list the presets.
    #[command(subcommand)]
    Scene(SceneCommand),
    /// Model files (your own lobe in WGSL or GLSL, or a BRDF Explorer .brdf file): check one on
    /// the GPU.
    #[command(subcommand)]
    Model(model::ModelCommand),
    /// The BRDF views headless: the θh/θd image slice or the albedo against incidence of a
    /// built-in model or a model file, as a PNG chart or a CSV.
    #[command(subcommand)]
    Plot(plot::PlotCommand),
    /// GPU benchmarks: floor vs fill limit, specialized vs all-features, frame times, start-up,
    /// 4K export. Figures are ratios measured in one run.
    Bench(bench::BenchArgs),
    /// Run the shading functions on the GPU for over a million cases and hold them against the
    /// f64 mirror. Exits 1 when any case breaks the contract.
    Stability(stability::StabilityArgs),
    /// The drag benchmark's baseline: a plain eframe window of the app's size (started by
    /// `bench`).
    #[command(hide = true)]
    BenchEmptyWindow,
}

/// The command line: parses it, runs the app or the subcommand, and turns the outcome into the
/// exit code (0 done, 1 failed work, 2 bad input).
#[must_use]
pub fn main() -> ExitCode {
    crate::app::mark_process_start();
    init_logging();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            if e.use_stderr() {
                // clap's first line names the flag and the problem; the usage block after it
                // is noise for a one-line error.
                let rendered = e.render().to_string();
                eprintln!(
                    "{}",
                    rendered.lines().next().unwrap_or("error: bad arguments")
                );
                return ExitCode::from(2);
            }
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
    };
    let result = match cli.command {
        None => crate::app::run_native().map_err(Failure::Runtime),
        Some(Command::Render(args)) => render::run(&args, headless_gpu),
        Some(Command::Scene(command)) => scene::run(&command),
        Some(Command::Model(command)) => model::run(&command),
        Some(Command::Plot(command)) => plot::run(&command),
        Some(Command::Report(args)) => report::run(&args, headless_gpu),
        Some(Command::Bench(args)) => bench::run(&args),
        Some(Command::Stability(args)) => stability::run(&args),
        Some(Command::BenchEmptyWindow) => crate::app::run_empty_window().map_err(Failure::Runtime),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Usage(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
        Err(Failure::Runtime(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}

/// The log filter without `RUST_LOG`: warnings and errors of this tool and of wgpu, errors only
/// from everything else (winit, naga). One exception: looking for adapters probes EGL, and on a
/// machine where that probe fails (no GL driver for the display) wgpu logs it as an error even
/// when another adapter is found; `RUST_LOG=wgpu_hal=info` shows it.
pub const DEFAULT_LOG_FILTER: &str =
    "error,specular_lab=warn,wgpu=warn,wgpu_core=warn,wgpu_hal=warn,wgpu_hal::gles::egl=off";

fn init_logging() {
    // `RUST_LOG` replaces the default filter, e.g. `RUST_LOG=info` shows wgpu's adapter lines.
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or(DEFAULT_LOG_FILTER))
        .format_timestamp(None)
        .init();
}
