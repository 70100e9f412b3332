//! `specular-lab bench`: the GPU benchmarks, reported as ratios measured in one run.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use crate::gpu::fill::FillPass;
use crate::gpu::floor::builtin_sides;
use crate::gpu::timing::{FrameStats, FrameTimes, TimingMethod, time_passes};
use crate::gpu::{FloorRenderer, GpuContext, RenderTarget};
use crate::scene::Scene;
use crate::shading::Model;
use anyhow::Context as _;
use clap::Args;

use super::Failure;
use super::args::parse_size;

/// The arguments of `bench`.
#[derive(Args)]
pub struct BenchArgs {
    /// Frame width.
    #[arg(long, default_value_t = 1920, value_parser = parse_size)]
    pub width: u32,
    /// Frame height.
    #[arg(long, default_value_t = 1080, value_parser = parse_size)]
    pub height: u32,
    /// Frames timed per case (after 5 warm-up frames).
    #[arg(long, default_value_t = 60)]
    pub frames: usize,
    /// Interleaved rounds of the Phong against Blinn-Phong comparison.
    #[arg(long, default_value_t = 5)]
    pub rounds: usize,
    /// Each drag of section 6 (the interactive frame rate), in seconds; 0 skips the section.
    #[arg(long, default_value_t = 4.0, value_parser = parse_drag_seconds)]
    pub drag_seconds: f64,
    /// The drags of section 6 to run, comma-separated (`single/shininess-rail`,
    /// `side-by-side/orbit`, …); all when left out. The empty window always runs.
    #[arg(long, value_delimiter = ',', value_parser = parse_drag_case)]
    pub drag_cases: Vec<String>,
    /// Run section 6 alone (the drags need no headless GPU of the benchmark's own).
    #[arg(long)]
    pub drag_only: bool,
}

fn parse_drag_seconds(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(s) if s == 0.0 || (0.5..=60.0).contains(&s) => Ok(s),
        Ok(_) => Err("must be 0 (skip) or from 0.5 to 60 seconds".to_owned()),
        Err(e) => Err(format!("not a number: {e}")),
    }
}

fn parse_drag_case(text: &str) -> Result<String, String> {
    let ids: Vec<String> = super::drag_bench::app_cases()
        .into_iter()
        .map(super::drag_bench::DragCase::id)
        .collect();
    if ids.iter().any(|id| id == text) {
        Ok(text.to_owned())
    } else {
        Err(format!(
            "no drag case {text:?}; the cases: {}",
            ids.join(", ")
        ))
    }
}

/// Checks the arguments and runs the benchmarks on the headless GPU.
///
/// # Errors
/// [`Failure::Usage`] for a size beyond the adapter or zero frames, else as the benchmarks.
pub fn run(args: &BenchArgs) -> Result<(), Failure> {
    if args.drag_only {
        if args.drag_seconds == 0.0 {
            return Err(Failure::Usage(
                "--drag-only: section 6 does not run with --drag-seconds 0".to_owned(),
            ));
        }
        return drag_section(args).map_err(Failure::Runtime);
    }
    let gpu = super::headless_gpu()?;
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
    if args.rounds == 0 {
        return Err(Failure::Usage("--rounds: must be at least 1".to_owned()));
    }
    run_benchmarks(&gpu, args).map_err(Failure::Runtime)
}

fn time_scene(
    gpu: &GpuContext,
    renderer: &mut FloorRenderer,
    scene: &Scene,
    target: &RenderTarget,
    frames: usize,
) -> anyhow::Result<FrameTimes> {
    // Prepare once outside the timing (pipelines, texture, uniforms), as the app does before
    // its frames; each timed frame records the same pass.
    renderer.render(gpu, scene, builtin_sides(scene), target, None)?;
    Ok(time_passes(gpu, 5, frames, |encoder, timestamps| {
        renderer.record(encoder, scene, target, timestamps);
    }))
}

/// The ratio of two medians, by the figure both were measured with.
fn ratio(a: &FrameTimes, b: &FrameTimes) -> f64 {
    a.best().median_ms / b.best().median_ms
}

/// Phong against Blinn-Phong in interleaved rounds, textured and untextured: the chapter says
/// Blinn-Phong is cheaper because it needs no reflect.
fn phong_against_blinn_phong(
    gpu: &GpuContext,
    target: &RenderTarget,
    frames: usize,
    rounds: usize,
) -> anyhow::Result<()> {
    let (w, h) = (target.width(), target.height());
    println!("4. Phong vs Blinn-Phong at {w}×{h}, {rounds} interleaved rounds (chapter scene)");
    for textured in [true, false] {
        let scene = |model: Model| {
            let mut scene = Scene {
                show_light_marker: false,
                model,
                ..Scene::default()
            };
            scene.floor.textured = textured;
            scene
        };
        let (phong_scene, blinn_scene) = (scene(Model::Phong), scene(Model::BlinnPhong));
        let mut phong = FloorRenderer::new(gpu);
        let mut blinn = FloorRenderer::new(gpu);
        let mut ratios = Vec::with_capacity(rounds);
        let (mut phong_ms, mut blinn_ms) = (Vec::new(), Vec::new());
        for round in 0..rounds {
            // Alternate which goes first, so that a drift in clocks favours neither.
            let (p, b) = if round % 2 == 0 {
                let p = time_scene(gpu, &mut phong, &phong_scene, target, frames)?;
                (
                    p,
                    time_scene(gpu, &mut blinn, &blinn_scene, target, frames)?,
                )
            } else {
                let b = time_scene(gpu, &mut blinn, &blinn_scene, target, frames)?;
                (
                    time_scene(gpu, &mut phong, &phong_scene, target, frames)?,
                    b,
                )
            };
            ratios.push(ratio(&b, &p));
            phong_ms.push(p.best().median_ms);
            blinn_ms.push(b.best().median_ms);
        }
        let ratio_stats = FrameStats::from_samples(&mut ratios);
        let phong_stats = FrameStats::from_samples(&mut phong_ms);
        let blinn_stats = FrameStats::from_samples(&mut blinn_ms);
        println!(
            "   {}: Phong median of rounds {:.3} ms, Blinn-Phong {:.3} ms; ratio Blinn-Phong / \
             Phong {:.3} (rounds {:.3}–{:.3})",
            if textured { "textured" } else { "untextured" },
            phong_stats.median_ms,
            blinn_stats.median_ms,
            ratio_stats.median_ms,
            ratio_stats.min_ms,
            ratio_stats.max_ms
        );
    }
    println!();
    Ok(())
}

/// Peak resident memory of this process so far (Linux `VmHWM`), in MiB.
#[must_use]
pub fn peak_memory_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

/// Section 6: the drags of this binary's app and of the empty window.
fn drag_section(options: &BenchArgs) -> anyhow::Result<()> {
    let exe = std::env::current_exe().context("locating this binary")?;
    super::drag_bench::run_section(
        &exe,
        &super::drag_bench::DragOptions {
            seconds: options.drag_seconds,
            cases: options.drag_cases.clone(),
        },
    )
}

/// Runs the GPU benchmarks and prints their figures.
///
/// # Errors
/// When the GPU fails or a child process cannot be run.
#[allow(clippy::too_many_lines)] // One straight report, section by section.
pub fn run_benchmarks(gpu: &GpuContext, options: &BenchArgs) -> anyhow::Result<()> {
    let (w, h, frames) = (options.width, options.height, options.frames);
    println!("adapter: {}", gpu.adapter_summary());
    let method = TimingMethod::of(gpu);
    println!(
        "timing: {} ({}); {frames} frames per case after 5 warm-up frames; ratios use {}",
        method.name(),
        method.description(),
        method.name()
    );
    println!();

    let scene = Scene {
        show_light_marker: false,
        ..Scene::default()
    };
    let mut renderer = FloorRenderer::new(gpu);
    let target = RenderTarget::new(&gpu.device, w, h);

    // 1. The floor frame against the fill-rate limit.
    let fill = FillPass::new(gpu);
    let fill_stats = time_passes(gpu, 5, frames, |encoder, timestamps| {
        fill.record(encoder, &target, timestamps);
    });
    let floor_stats = time_scene(gpu, &mut renderer, &scene, &target, frames)?;
    println!("1. floor frame vs fill-limit pass at {w}×{h}");
    println!("   fill pass:   {fill_stats}");
    println!("   floor frame: {floor_stats}");
    println!(
        "   ratio floor / fill (medians): {:.3} (target ≤ 1.25)",
        ratio(&floor_stats, &fill_stats)
    );
    println!();

    // 2. Specialized pipeline against the all-features pipeline, same scene.
    let mut general = FloorRenderer::new(gpu);
    general.all_features = true;
    let general_stats = time_scene(gpu, &mut general, &scene, &target, frames)?;
    let saved = general_stats.best().median_ms - floor_stats.best().median_ms;
    println!("2. specialized vs all-features pipeline (chapter scene, Phong, textured)");
    println!("   specialized:  {floor_stats}");
    println!("   all-features: {general_stats}");
    println!(
        "   ratio specialized / all-features: {:.3}; saved {saved:.3} ms ({:.1} %)",
        ratio(&floor_stats, &general_stats),
        100.0 * saved / general_stats.best().median_ms
    );
    println!();

    // 3. The depth buffer the floor does not need (one plane; the marker is hidden
    // analytically), against the same frame drawn with one.
    let depth_target = RenderTarget::with_options(&gpu.device, w, h, 1, true);
    let mut with_depth = FloorRenderer::new(gpu);
    let depth_stats = time_scene(gpu, &mut with_depth, &scene, &depth_target, frames)?;
    println!("3. floor frame without vs with a depth buffer (what the chapter's demo draws with)");
    println!("   without: {floor_stats}");
    println!("   with:    {depth_stats}");
    println!(
        "   ratio without / with: {:.3}",
        ratio(&floor_stats, &depth_stats)
    );
    println!();

    phong_against_blinn_phong(gpu, &target, frames, options.rounds)?;

    // Frame times of the chapter's scene at the two sizes users ask about.
    println!("frame time of the chapter scene (Phong, textured), headless:");
    for (sw, sh) in [(800, 600), (1920, 1080)] {
        let t = RenderTarget::new(&gpu.device, sw, sh);
        let stats = time_scene(gpu, &mut renderer, &scene, &t, frames)?;
        println!("   {sw}×{sh}: {stats}");
    }
    println!();

    // 5. Start to first rendered frame, when a display is there to open a window on.
    println!("5. start to first rendered frame (this binary's app, one window)");
    if std::env::var_os("DISPLAY").is_some() || std::env::var_os("WAYLAND_DISPLAY").is_some() {
        let exe = std::env::current_exe().context("locating this binary")?;
        let mut times = Vec::new();
        for _ in 0..3 {
            let out = Command::new(&exe)
                .env("SPECULAR_LAB_EXIT_AFTER_FIRST_FRAME", "1")
                .output()
                .context("starting the app")?;
            let text = String::from_utf8_lossy(&out.stdout);
            if let Some(ms) = text
                .lines()
                .find_map(|l| l.strip_prefix("first frame after "))
                .and_then(|l| l.trim_end_matches(" ms").parse::<f64>().ok())
            {
                times.push(ms);
            }
        }
        let stats = FrameStats::from_samples(&mut times);
        println!(
            "   {} runs: median {:.0} ms (min {:.0}, max {:.0}) (target ≤ 1000 ms)",
            stats.frames, stats.median_ms, stats.min_ms, stats.max_ms
        );
    } else {
        println!("   skipped: no DISPLAY (run under Xvfb: xvfb-run -a specular-lab bench)");
    }
    println!();

    // 6. The interactive frame rate, from outside the app, against the empty window.
    if options.drag_seconds > 0.0 {
        drag_section(options)?;
    } else {
        println!("6. interactive frame rate: skipped (--drag-seconds 0)");
    }
    println!();

    // 7. A 4K export through the CLI, in a child process so its peak memory is its own.
    println!("7. 4K export (3840×2160 PNG through `render`)");
    let exe = std::env::current_exe().context("locating this binary")?;
    let dir = tempfile::tempdir().context("creating a temporary folder")?;
    let out_path = dir.path().join("4k.png");
    let start = Instant::now();
    let out = Command::new(&exe)
        .args([
            "render",
            "--width",
            "3840",
            "--height",
            "2160",
            "--print-peak-memory",
            "--out",
        ])
        .arg(&out_path)
        .output()
        .context("running the export")?;
    let elapsed = start.elapsed().as_secs_f64();
    if !out.status.success() {
        anyhow::bail!(
            "the 4K export failed: {}",
            String::from_utf8_lossy(&out.stderr).trim()
        );
    }
    let peak = String::from_utf8_lossy(&out.stdout)
        .lines()
        .find_map(|l| l.strip_prefix("peak memory: ").map(str::to_owned))
        .unwrap_or_else(|| "unknown".to_owned());
    println!(
        "   wall time {elapsed:.2} s (process start to file written), peak memory {peak}, file {} KiB",
        std::fs::metadata(Path::new(&out_path)).map_or(0, |m| m.len() / 1024)
    );
    Ok(())
}
