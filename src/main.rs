//! specular-lab: the app (no subcommand) and the headless CLI. This file parses the command
//! line and dispatches; each subcommand in `cli/` owns its arguments and its work.

mod cli;

use std::process::ExitCode;

use clap::{Parser, Subcommand};
use cli::Failure;
use cli::render::RenderArgs;
use cli::scene::SceneCommand;

/// Explore Phong and Blinn-Phong specular lighting on the `LearnOpenGL` wooden floor.
#[derive(Parser)]
#[command(version, about)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Render scenes headless (no window, no display needed) to PNGs that carry their scene.
    Render(RenderArgs),
    /// Error against run time of every shading variant: report.md, report.csv, report.png and
    /// report.svg.
    Report(cli::report::ReportArgs),
    /// Scene files: check one, list the presets.
    #[command(subcommand)]
    Scene(SceneCommand),
    /// GPU benchmarks: floor vs fill limit, specialized vs all-features, frame times, start-up,
    /// 4K export. Figures are ratios measured in one run.
    Bench(cli::bench::BenchArgs),
    /// Run the shading functions on the GPU for over a million cases and hold them against the
    /// f64 mirror. Exits 1 when any case breaks the contract.
    Stability(cli::stability::StabilityArgs),
}

fn main() -> ExitCode {
    specular_lab::app::mark_process_start();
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
        None => specular_lab::app::run_native().map_err(Failure::Runtime),
        Some(Command::Render(args)) => cli::render::run(&args, cli::headless_gpu),
        Some(Command::Scene(command)) => cli::scene::run(&command),
        Some(Command::Report(args)) => cli::report::run(&args, cli::headless_gpu),
        Some(Command::Bench(args)) => cli::bench::run(&args),
        Some(Command::Stability(args)) => cli::stability::run(&args),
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
const DEFAULT_LOG_FILTER: &str =
    "error,specular_lab=warn,wgpu=warn,wgpu_core=warn,wgpu_hal=warn,wgpu_hal::gles::egl=off";

fn init_logging() {
    // `RUST_LOG` replaces the default filter, e.g. `RUST_LOG=info` shows wgpu's adapter lines.
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or(DEFAULT_LOG_FILTER))
        .format_timestamp(None)
        .init();
}
