//! specular-lab: the app (no subcommand) and the headless CLI.

mod cli;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand, ValueEnum};
use cli::Failure;
use cli::args::parse_size;
use cli::render::RenderArgs;
use cli::scene::SceneCommand;
use specular_lab::export;
use specular_lab::gpu::{GpuContext, GpuError};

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
    /// Error against run time of every shading variant: report.md, report.csv, report.png.
    Report(cli::report::ReportArgs),
    /// Scene files: check one, list the presets.
    #[command(subcommand)]
    Scene(SceneCommand),
    /// GPU benchmarks: floor vs fill limit, specialized vs all-features, frame times, start-up,
    /// 4K export. Figures are ratios measured in one run.
    Bench(BenchArgs),
    /// Run the shading functions on the GPU for over a million cases and hold them against the
    /// f64 mirror. Exits 1 when any case breaks the contract.
    Stability(StabilityArgs),
}

#[derive(Clone, Copy, ValueEnum)]
enum BackendArg {
    Vulkan,
    Gl,
    Metal,
    Dx12,
}

#[derive(Args)]
struct StabilityArgs {
    /// The backend to probe (default: `WGPU_BACKEND`, else the best adapter).
    #[arg(long, value_enum)]
    backend: Option<BackendArg>,
    /// Also write the table as CSV.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Overwrite the CSV file if it exists.
    #[arg(long)]
    force: bool,
}

#[derive(Args)]
struct BenchArgs {
    /// Frame width.
    #[arg(long, default_value_t = 1920, value_parser = parse_size)]
    width: u32,
    /// Frame height.
    #[arg(long, default_value_t = 1080, value_parser = parse_size)]
    height: u32,
    /// Frames timed per case (after 5 warm-up frames).
    #[arg(long, default_value_t = 60)]
    frames: usize,
}

fn main() -> ExitCode {
    specular_lab::app::mark_process_start();
    env_logger_init();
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
        Some(Command::Render(args)) => cli::render::run(&args, headless_gpu),
        Some(Command::Scene(command)) => cli::scene::run(&command),
        Some(Command::Report(args)) => cli::report::run(&args, headless_gpu),
        Some(Command::Bench(args)) => bench(&args),
        Some(Command::Stability(args)) => stability(&args),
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

fn env_logger_init() {
    // Quiet by default: wgpu and naga log warnings that mean nothing to a user.
    log::set_max_level(log::LevelFilter::Error);
}

fn headless_gpu() -> Result<GpuContext, Failure> {
    headless_gpu_on(None)
}

fn headless_gpu_on(backends: Option<wgpu::Backends>) -> Result<GpuContext, Failure> {
    GpuContext::headless(backends).map_err(|e| match e {
        GpuError::UnknownBackend(_) => Failure::Usage(format!("WGPU_BACKEND: {e}")),
        other => Failure::Runtime(other.into()),
    })
}

fn bench(args: &BenchArgs) -> Result<(), Failure> {
    let gpu = headless_gpu()?;
    let max = gpu.max_texture_size();
    if args.width > max || args.height > max {
        return Err(Failure::Usage(format!(
            "--width/--height: {}×{} exceeds this adapter's largest texture ({max} px)",
            args.width, args.height
        )));
    }
    if args.frames == 0 {
        return Err(Failure::Usage("--frames: must be at least 1".to_owned()));
    }
    cli::bench::run(
        &gpu,
        &cli::bench::BenchOptions {
            width: args.width,
            height: args.height,
            frames: args.frames,
        },
    )
    .map_err(Failure::Runtime)
}

fn stability(args: &StabilityArgs) -> Result<(), Failure> {
    if let Some(path) = &args.csv {
        export::check_destination(path, args.force)
            .map_err(|e| Failure::Usage(format!("--csv: {e}")))?;
    }
    let backends = args.backend.map(|b| match b {
        BackendArg::Vulkan => wgpu::Backends::VULKAN,
        BackendArg::Gl => wgpu::Backends::GL,
        BackendArg::Metal => wgpu::Backends::METAL,
        BackendArg::Dx12 => wgpu::Backends::DX12,
    });
    let gpu = headless_gpu_on(backends)?;
    let passed = cli::stability::run(&gpu, args.csv.as_deref(), args.force)?;
    if passed {
        Ok(())
    } else {
        Err(Failure::Runtime(anyhow::anyhow!(
            "the GPU breaks the shading contract (see the table above)"
        )))
    }
}
