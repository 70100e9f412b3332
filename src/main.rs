//! specular-lab: the app (no subcommand) and the headless CLI.

mod cli;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Context as _;
use clap::{Args, Parser, Subcommand, ValueEnum};
use glam::Vec3;
use specular_lab::export;
use specular_lab::gpu::{FloorRenderer, GpuContext, GpuError};
use specular_lab::scene::{ColorMode, Scene};
use specular_lab::shading::{Model, validate_shininess};

/// Explore Phong and Blinn-Phong specular lighting on the `LearnOpenGL` wooden floor.
#[derive(Parser)]
#[command(version, about)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Render a scene headless (no window, no display needed) to a PNG.
    Render(RenderArgs),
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

#[derive(Clone, Copy, ValueEnum)]
enum ModelArg {
    Phong,
    BlinnPhong,
}

#[derive(Clone, Copy, ValueEnum)]
enum GammaArg {
    Legacy,
    Srgb,
}

#[derive(Args)]
struct RenderArgs {
    /// Output PNG file.
    #[arg(long, value_name = "FILE.png")]
    out: PathBuf,
    /// Specular model.
    #[arg(long, value_enum, default_value = "phong")]
    model: ModelArg,
    /// Exponent of the chosen model, in [0, 1e7] (default: the chapter's, 8 or 32).
    #[arg(long, value_name = "N", value_parser = parse_shininess, allow_negative_numbers = true)]
    shininess: Option<f32>,
    /// Light position.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    light: Option<Vec3>,
    /// Image width in pixels.
    #[arg(long, default_value_t = 800, value_parser = parse_size, allow_negative_numbers = true)]
    width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 600, value_parser = parse_size, allow_negative_numbers = true)]
    height: u32,
    /// Floor texture (PNG or JPEG) instead of the embedded wood.
    #[arg(long, value_name = "PATH")]
    texture: Option<PathBuf>,
    /// Colour handling: legacy (as the chapter) or srgb.
    #[arg(long, value_enum, default_value = "legacy")]
    gamma: GammaArg,
    /// Overwrite the output file if it exists.
    #[arg(long)]
    force: bool,
    /// Leave out the light marker.
    #[arg(long)]
    no_marker: bool,
    /// Print this process's peak resident memory when done.
    #[arg(long)]
    print_peak_memory: bool,
}

fn parse_shininess(text: &str) -> Result<f32, String> {
    let value: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("expected a number, found '{text}'"))?;
    validate_shininess(value)
        .map(|n| n as f32)
        .map_err(|e| e.to_string())
}

fn parse_vec3(text: &str) -> Result<Vec3, String> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != 3 {
        return Err(format!("expected X,Y,Z, found '{text}'"));
    }
    let mut v = [0.0f32; 3];
    for (slot, part) in v.iter_mut().zip(parts) {
        let value: f32 = part
            .trim()
            .parse()
            .map_err(|_| format!("expected a number, found '{part}'"))?;
        if !value.is_finite() || value.abs() > specular_lab::scene::MAX_COORDINATE {
            return Err(format!(
                "expected finite coordinates within ±{}, found {value}",
                specular_lab::scene::MAX_COORDINATE
            ));
        }
        *slot = value;
    }
    Ok(Vec3::from_array(v))
}

fn parse_size(text: &str) -> Result<u32, String> {
    let value: u32 = text
        .trim()
        .parse()
        .map_err(|_| format!("expected a whole number of pixels, found '{text}'"))?;
    if value == 0 {
        return Err("must be at least 1".to_owned());
    }
    Ok(value)
}

/// How a command failed: bad input (exit 2, one line naming the flag) or a runtime failure
/// (exit 1).
enum Failure {
    Usage(String),
    Runtime(anyhow::Error),
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        Self::Runtime(e)
    }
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
        Some(Command::Render(args)) => render(&args),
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

fn scene_from_args(args: &RenderArgs) -> Scene {
    let mut scene = Scene {
        model: match args.model {
            ModelArg::Phong => Model::Phong,
            ModelArg::BlinnPhong => Model::BlinnPhong,
        },
        ..Scene::default()
    };
    if let Some(n) = args.shininess {
        *scene.material.shininess_mut(scene.model) = n;
    }
    if let Some(light) = args.light {
        scene.light.position = light;
    }
    scene.color_mode = match args.gamma {
        GammaArg::Legacy => ColorMode::Legacy,
        GammaArg::Srgb => ColorMode::Srgb,
    };
    scene.floor.texture_path.clone_from(&args.texture);
    scene.show_light_marker = !args.no_marker;
    scene
}

fn render(args: &RenderArgs) -> Result<(), Failure> {
    let scene = scene_from_args(args);
    scene
        .validate()
        .map_err(|e| Failure::Usage(e.to_string()))?;
    // Check every input before the GPU starts: nothing is written on bad input.
    export::check_destination(&args.out, args.force)
        .map_err(|e| Failure::Usage(format!("--out: {e}")))?;
    if let Some(path) = &args.texture {
        specular_lab::assets::load_texture_file(path)
            .map_err(|e| Failure::Usage(format!("--texture: {e}")))?;
    }
    let gpu = headless_gpu()?;
    let max = gpu.max_texture_size();
    for (flag, value) in [("--width", args.width), ("--height", args.height)] {
        if value > max {
            return Err(Failure::Usage(format!(
                "{flag}: {value} exceeds this adapter's largest texture ({max} px)"
            )));
        }
    }
    let mut renderer = FloorRenderer::new(&gpu);
    let image = renderer
        .render_image(&gpu, &scene, args.width, args.height)
        .context("rendering failed")?;
    for warning in renderer.take_warnings() {
        eprintln!("warning: {warning}");
    }
    write_output(&args.out, &image, args.force)?;
    if args.print_peak_memory
        && let Some(mib) = cli::bench::peak_memory_mib()
    {
        println!("peak memory: {mib:.0} MiB");
    }
    println!(
        "wrote {} ({}×{}, {}, {} {}, adapter {})",
        args.out.display(),
        args.width,
        args.height,
        scene.color_mode.name(),
        scene.model.name(),
        scene.shininess(),
        gpu.adapter_summary()
    );
    Ok(())
}

fn write_output(path: &Path, image: &image::RgbaImage, force: bool) -> Result<(), Failure> {
    export::write_png(path, image, force).map_err(|e| match e {
        export::ExportError::Exists(_) | export::ExportError::Folder { .. } => {
            Failure::Usage(format!("--out: {e}"))
        }
        export::ExportError::Write { .. } => Failure::Runtime(e.into()),
    })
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
