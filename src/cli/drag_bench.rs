//! `bench` section 6: the interactive frame rate, measured from outside the app. On a virtual
//! display of its own, the benchmark starts the app (or the empty baseline window) with the
//! drag probe on, drags one control with a real pointer (xdotool, a move every 20 ms), and
//! counts each change of that control's pixels in the display's framebuffer as one presented
//! frame. The baseline runs in the same run, so "ours / empty" is a ratio of one run.

use std::io::{BufRead as _, BufReader};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, mpsc};
use std::time::{Duration, Instant};

use anyhow::Context as _;

use super::xvfb::{Framebuffer, PixelRect, VirtualDisplay};
use crate::app::drag_probe::{DRAG_PROBE_VAR, LEAVE_OUT_VAR, TESSELLATE_VAR};
use crate::gpu::timing::quantile;
use crate::scene::{ModelChoice, ModelFileRef, Scene, ViewMode};
use crate::shading::Model;

/// The virtual screen: room for the app's 1400×820 window.
const SCREEN: [u32; 2] = [1600, 1000];
/// How long a window gets to show its controls (a debug build's first frame is slow).
const READY_TIMEOUT: Duration = Duration::from_mins(2);
/// The pointer's pause over the control before it presses, in seconds: the hover's repaint is
/// not counted.
const HOVER_SECONDS: f64 = 0.3;
/// How often the framebuffer is looked at.
const SAMPLE_EVERY: Duration = Duration::from_millis(2);

/// The model file the model-parameter cases drag (the shipped GGX: one roughness slider).
const GGX_SOURCE: &str = include_str!("../../assets/models/ggx.wgsl");

/// What a case drags.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DragControl {
    /// The Phong shininess rail (log scale).
    ShininessRail,
    /// The light's x slider.
    LightX,
    /// An orbit drag in the viewport.
    Orbit,
    /// A model file's parameter slider (GGX roughness).
    ModelParameter,
    /// The empty window's first slider.
    Baseline,
}

impl DragControl {
    /// The control's name in case ids and the table.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::ShininessRail => "shininess rail",
            Self::LightX => "light x",
            Self::Orbit => "orbit",
            Self::ModelParameter => "model parameter",
            Self::Baseline => "empty window slider",
        }
    }

    /// The name the drag probe prints it under.
    fn probe_name(self) -> &'static str {
        match self {
            Self::ShininessRail => "Phong-shininess-rail",
            Self::LightX => "light-x",
            Self::Orbit => "viewport",
            Self::ModelParameter => "model-parameter",
            Self::Baseline => "baseline-slider",
        }
    }
}

/// One drag of the benchmark: a control in a view mode (the baseline has none).
#[derive(Clone, Copy, Debug)]
pub struct DragCase {
    /// What is dragged.
    pub control: DragControl,
    /// The app's view mode; None for the baseline window.
    pub view: Option<ViewMode>,
}

impl DragCase {
    /// The case's id, `VIEW/CONTROL` with dashes (`single/shininess-rail`), as `--drag-cases`
    /// takes it.
    #[must_use]
    pub fn id(self) -> String {
        let view = self.view.map_or("baseline", ViewMode::name);
        format!("{view}/{}", self.control.name()).replace(' ', "-")
    }
}

/// The app's cases: four controls in single, side-by-side and difference view.
#[must_use]
pub fn app_cases() -> Vec<DragCase> {
    let mut cases = Vec::new();
    for view in [ViewMode::Single, ViewMode::SideBySide, ViewMode::Difference] {
        for control in [
            DragControl::ShininessRail,
            DragControl::LightX,
            DragControl::Orbit,
            DragControl::ModelParameter,
        ] {
            cases.push(DragCase {
                control,
                view: Some(view),
            });
        }
    }
    cases
}

/// What one drag measured.
#[derive(Clone, Debug, Default)]
pub struct DragResult {
    /// Changes of the control's pixels during the drag: presented frames.
    pub presented: usize,
    /// The drag's length, from the press to the release, in seconds.
    pub seconds: f64,
    /// The gaps between presented frames, in ms, sorted.
    pub gaps_ms: Vec<f64>,
    /// Frames the app's UI ran during the drag (its probe's lines).
    pub ui_frames: usize,
    /// Viewport renders submitted during the drag.
    pub renders: usize,
    /// Medians over those frames, from the window's own lines.
    pub inside: InsideMedians,
    /// The median render size during the drag (pixels).
    pub render_pixels: Option<[u32; 2]>,
}

/// Medians over the frames a window ran during a drag, from its probe's lines (NaN where none
/// was measured: the tessellation outside a breakdown run, the viewport's GPU time without
/// renders).
#[derive(Clone, Copy, Debug, Default)]
pub struct InsideMedians {
    /// The time from one frame's output to the next, in ms.
    pub interval_ms: f64,
    /// The UI's CPU time, in ms.
    pub ui_ms: f64,
    /// The interval less the UI's time: egui's end of the pass, tessellation, the paint and
    /// the present (wall clock), in ms.
    pub rest_ms: f64,
    /// Bytes of texture uploads.
    pub upload_bytes: f64,
    /// Tessellated vertices (a breakdown run only).
    pub vertices: f64,
    /// Tessellated indices (a breakdown run only).
    pub indices: f64,
    /// The tessellation's CPU time, in ms (a breakdown run only).
    pub tessellate_ms: f64,
    /// The viewport's GPU time per render (timestamps), in ms.
    pub viewport_gpu_ms: f64,
}

/// The `q` quantile of `sorted`, NaN when it is empty.
fn quantile_or_nan(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        f64::NAN
    } else {
        quantile(sorted, q)
    }
}

/// The median of `values`, NaN when there are none.
fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    quantile_or_nan(&values, 0.5)
}

impl DragResult {
    /// Presented frames per second.
    #[must_use]
    pub fn frames_per_second(&self) -> f64 {
        self.presented as f64 / self.seconds.max(1e-9)
    }

    /// The median gap between presented frames, in ms (NaN with fewer than two frames).
    #[must_use]
    pub fn median_gap_ms(&self) -> f64 {
        self.gap_quantile(0.5)
    }

    /// The 90th percentile of the gaps, in ms.
    #[must_use]
    pub fn p90_gap_ms(&self) -> f64 {
        self.gap_quantile(0.9)
    }

    fn gap_quantile(&self, q: f64) -> f64 {
        quantile_or_nan(&self.gaps_ms, q)
    }
}

/// The scene a case opens: the chapter's scene in the case's view, Phong against Blinn-Phong,
/// or with the GGX model file (`ggx`) shown (single) or on the right (side by side, difference)
/// for the model-parameter case.
fn case_scene(case: DragCase, ggx: &Path) -> Scene {
    let mut scene = Scene::default();
    scene.view.mode = case.view.unwrap_or(ViewMode::Single);
    scene.model = Model::Phong;
    if case.control == DragControl::ModelParameter {
        scene.model_files.push(ModelFileRef {
            path: ggx.to_path_buf(),
            params: std::collections::BTreeMap::new(),
            source: None,
            specular_scale: 1.0,
        });
        if scene.view.mode == ViewMode::Single {
            scene.shown_model_file = Some(0);
        } else {
            scene.view.right = ModelChoice::File(0);
        }
    }
    scene
}

/// Whether the tools section 6 needs are on `PATH`: the names of those missing.
#[must_use]
pub fn missing_tools() -> Vec<&'static str> {
    ["Xvfb", "xdotool"]
        .into_iter()
        .filter(|tool| {
            !std::env::var_os("PATH")
                .is_some_and(|path| std::env::split_paths(&path).any(|d| d.join(tool).is_file()))
        })
        .collect()
}

/// How a window is probed beyond its timing: whether it tessellates each frame once more to
/// count it, and which parts it leaves unpainted (`plots`, `viewport-image`, comma-separated).
#[derive(Clone, Copy, Debug, Default)]
pub struct ProbeRun {
    /// Count and time the tessellation (a cost of its own: never in a timed run).
    pub tessellate: bool,
    /// The parts left out, as [`LEAVE_OUT_VAR`] takes them; empty for none.
    pub leave_out: &'static str,
}

/// A running window under test and what it prints.
struct Window {
    child: Child,
    lines: mpsc::Receiver<String>,
    spawned: Instant,
}

impl Window {
    fn start(
        exe: &Path,
        display: &str,
        case: DragCase,
        folder: &Path,
        probe: ProbeRun,
    ) -> anyhow::Result<Self> {
        let mut command = Command::new(exe);
        if probe.tessellate {
            command.env(TESSELLATE_VAR, "1");
        } else {
            command.env_remove(TESSELLATE_VAR);
        }
        command.env(LEAVE_OUT_VAR, probe.leave_out);
        command
            .env("DISPLAY", display)
            .env_remove("WAYLAND_DISPLAY")
            // A storage of its own: the user's saved layout and scene stay out of the figures
            // (and untouched).
            .env("XDG_DATA_HOME", folder.join("data"))
            .env("XDG_CONFIG_HOME", folder.join("config"))
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::null());
        if case.view.is_some() {
            let ggx = folder.join("ggx.wgsl");
            if case.control == DragControl::ModelParameter {
                std::fs::write(&ggx, GGX_SOURCE).context("writing the GGX model file")?;
            }
            let scene_path = folder.join(format!("{}.toml", case.id().replace('/', "-")));
            let text = crate::scene_io::scene_file::to_toml(&case_scene(case, &ggx))?;
            std::fs::write(&scene_path, text).context("writing the case's scene")?;
            command.env(DRAG_PROBE_VAR, &scene_path);
        } else {
            command.arg("bench-empty-window").env(DRAG_PROBE_VAR, "");
        }
        let spawned = Instant::now();
        let mut child = command.spawn().context("starting the window")?;
        let stdout = child.stdout.take().context("the window's output")?;
        let (send, lines) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if send.send(line).is_err() {
                    break;
                }
            }
        });
        Ok(Self {
            child,
            lines,
            spawned,
        })
    }

    /// The controls the probe printed, once it says it is ready.
    fn controls(&self) -> anyhow::Result<Vec<(String, PixelRect)>> {
        let deadline = Instant::now() + READY_TIMEOUT;
        let mut controls = Vec::new();
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            let line = self.lines.recv_timeout(left).map_err(|_| {
                anyhow::anyhow!(
                    "the window printed no `probe ready` within {} s",
                    READY_TIMEOUT.as_secs()
                )
            })?;
            if line == "probe ready" {
                return Ok(controls);
            }
            let fields: Vec<&str> = line.split_whitespace().collect();
            if let ["control", name, x, y, w, h] = fields[..] {
                let [x, y, width, height] =
                    [x, y, w, h].map(|v| v.parse::<f64>().unwrap_or(0.0).max(0.0) as u32);
                controls.push((
                    name.to_owned(),
                    PixelRect {
                        x,
                        y,
                        width,
                        height,
                    },
                ));
            }
        }
    }

    fn stop(mut self) -> Vec<String> {
        let _ = self.child.kill();
        let _ = self.child.wait();
        self.lines.try_iter().collect()
    }
}

/// The pointer's path: press at the start, out to the far point and back along a sine over
/// `seconds` with a move every 20 ms, then release; as one xdotool command line.
fn drag_arguments(from: [u32; 2], to: [u32; 2], seconds: f64) -> Vec<String> {
    let mut args: Vec<String> = vec![
        "mousemove".into(),
        from[0].to_string(),
        from[1].to_string(),
        "sleep".into(),
        HOVER_SECONDS.to_string(),
        "mousedown".into(),
        "1".into(),
    ];
    let moves = (seconds * 50.0).round().max(1.0) as u32;
    for i in 1..=moves {
        let t = (std::f64::consts::PI * f64::from(i) / f64::from(moves)).sin();
        let at = |a: u32, b: u32| (f64::from(a) + (f64::from(b) - f64::from(a)) * t).round();
        args.extend([
            "mousemove".into(),
            at(from[0], to[0]).to_string(),
            at(from[1], to[1]).to_string(),
            "sleep".into(),
            "0.02".into(),
        ]);
    }
    args.extend(["mouseup".into(), "1".into()]);
    args
}

/// Rows of the viewport watched: every fourth. An orbit moves the whole floor, so a change shows
/// in any of them, and a quarter of a large view is cheap to compare every 2 ms.
const VIEWPORT_ROW_STEP: u32 = 4;

/// Where a control is pressed and how far it is dragged: along a slider's rail (egui's rails
/// start at the control's left edge and are 100 points long), across the middle of the
/// viewport; and the part of the screen watched, with its row step: the control, or the
/// whole viewport (in the difference view most of it may stay black where a small patch
/// would show no change).
fn drag_geometry(control: DragControl, rect: PixelRect) -> ([u32; 2], [u32; 2], (PixelRect, u32)) {
    let y = rect.y + rect.height / 2;
    if control == DragControl::Orbit {
        let x = rect.x + rect.width / 2;
        return (
            [x.saturating_sub(150), y],
            [x + 150, y],
            (rect, VIEWPORT_ROW_STEP),
        );
    }
    let span = rect.width.min(100);
    (
        [rect.x + span / 10, y],
        [rect.x + span * 85 / 100, y],
        (rect, 1),
    )
}

/// Counts the changes of `watched` in `framebuffer` until `stop`, with their times.
fn count_changes(
    framebuffer: &Framebuffer,
    (watched, row_step): (PixelRect, u32),
    stop: &AtomicBool,
) -> std::io::Result<Vec<Instant>> {
    let (mut last, mut now) = (Vec::new(), Vec::new());
    framebuffer.read(watched, row_step, &mut last)?;
    let mut changes = Vec::new();
    while !stop.load(Ordering::Relaxed) {
        std::thread::sleep(SAMPLE_EVERY);
        framebuffer.read(watched, row_step, &mut now)?;
        if now != last {
            changes.push(Instant::now());
            std::mem::swap(&mut last, &mut now);
        }
    }
    Ok(changes)
}

/// Runs one case on `display`: starts the window, drags, counts, stops the window, probed as
/// `probe` says.
///
/// # Errors
/// When the window or the pointer cannot be run, or the control is not where the probe says.
pub fn run_case(
    exe: &Path,
    display: &VirtualDisplay,
    case: &DragCase,
    seconds: f64,
    probe: ProbeRun,
) -> anyhow::Result<DragResult> {
    let folder = tempfile::tempdir().context("creating the case's folder")?;
    let window = Window::start(exe, display.display(), *case, folder.path(), probe)?;
    let controls = match window.controls() {
        Ok(controls) => controls,
        Err(e) => {
            window.stop();
            return Err(e);
        }
    };
    let name = case.control.probe_name();
    let Some(&(_, rect)) = controls.iter().find(|(n, _)| n == name) else {
        window.stop();
        anyhow::bail!(
            "{}: the window showed no control {name:?} (it showed {:?})",
            case.id(),
            controls.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>()
        );
    };
    let (from, to, watched) = drag_geometry(case.control, rect);
    let framebuffer = display.framebuffer()?;
    let stop = Arc::new(AtomicBool::new(false));
    let (changes, pressed, released) = std::thread::scope(|scope| {
        let counter = scope.spawn(|| count_changes(&framebuffer, watched, &stop));
        let started = Instant::now();
        let status = Command::new("xdotool")
            .args(drag_arguments(from, to, seconds))
            .env("DISPLAY", display.display())
            .status();
        let released = Instant::now();
        stop.store(true, Ordering::Relaxed);
        let changes = counter.join();
        (
            (status, changes),
            started + Duration::from_secs_f64(HOVER_SECONDS),
            released,
        )
    });
    let spawned = window.spawned;
    let lines = window.stop();
    let (status, changes) = changes;
    let status = status.context("running xdotool")?;
    if !status.success() {
        anyhow::bail!("xdotool failed ({status})");
    }
    let changes = changes
        .map_err(|_| anyhow::anyhow!("the framebuffer counter panicked"))?
        .context("reading the framebuffer")?;
    let during: Vec<Instant> = changes.into_iter().filter(|t| *t >= pressed).collect();
    let mut gaps_ms: Vec<f64> = during
        .windows(2)
        .map(|w| (w[1] - w[0]).as_secs_f64() * 1000.0)
        .collect();
    gaps_ms.sort_by(f64::total_cmp);
    let mut result = DragResult {
        presented: during.len(),
        seconds: (released - pressed).as_secs_f64(),
        gaps_ms,
        ..DragResult::default()
    };
    // The probe's times count from the window's process start, which is within a few
    // milliseconds of its spawn.
    let ms_since_spawn = |t: Instant| (t - spawned).as_secs_f64() * 1000.0;
    inside_figures(
        &mut result,
        &lines,
        ms_since_spawn(pressed)..=ms_since_spawn(released),
    );
    Ok(result)
}

/// The probe's per-frame lines (`frame T INTERVAL UI RENDERED GPU W H UPLOAD VERTICES INDICES
/// TESSELLATE`) of the frames that ran within `during` (ms since the window started) into
/// `result`.
fn inside_figures(
    result: &mut DragResult,
    lines: &[String],
    during: std::ops::RangeInclusive<f64>,
) {
    let mut columns: [Vec<f64>; 7] = Default::default();
    let (mut gpu, mut sizes) = (Vec::new(), Vec::new());
    for line in lines {
        let Some(rest) = line.strip_prefix("frame ") else {
            continue;
        };
        let fields: Vec<f64> = rest
            .split_whitespace()
            .map(|f| f.parse().unwrap_or(f64::NAN))
            .collect();
        let [
            t,
            interval,
            ui_ms,
            rendered,
            gpu_ms,
            w,
            h,
            upload,
            vertices,
            indices,
            tessellate,
        ] = fields[..]
        else {
            continue;
        };
        if !during.contains(&t) {
            continue;
        }
        result.ui_frames += 1;
        let rest_ms = interval - ui_ms;
        for (column, value) in columns.iter_mut().zip([
            interval, ui_ms, rest_ms, upload, vertices, indices, tessellate,
        ]) {
            if value.is_finite() {
                column.push(value);
            }
        }
        if rendered > 0.5 {
            result.renders += 1;
            if gpu_ms.is_finite() {
                gpu.push(gpu_ms);
            }
            sizes.push([w as u32, h as u32]);
        }
    }
    let [
        interval_ms,
        ui_ms,
        rest_ms,
        upload_bytes,
        vertices,
        indices,
        tessellate_ms,
    ] = columns.map(median);
    result.inside = InsideMedians {
        interval_ms,
        ui_ms,
        rest_ms,
        upload_bytes,
        vertices,
        indices,
        tessellate_ms,
        viewport_gpu_ms: median(gpu),
    };
    sizes.sort_by_key(|[w, h]| u64::from(*w) * u64::from(*h));
    result.render_pixels = sizes.get(sizes.len() / 2).copied();
}

/// The options of section 6.
pub struct DragOptions {
    /// Each drag's length in seconds.
    pub seconds: f64,
    /// Case ids to run (`single/shininess-rail`); empty: all.
    pub cases: Vec<String>,
}

/// Runs section 6 and prints its table: the baseline window first and last, the app's cases
/// between (so a drift of the machine shows as two different baselines).
///
/// # Errors
/// When a case fails to run.
pub fn run_section(exe: &Path, options: &DragOptions) -> anyhow::Result<()> {
    let [sw, sh] = SCREEN;
    println!(
        "6. interactive frame rate, measured from outside the app: a pointer drag by xdotool \
         (a move every 20 ms, {} s out and back) on Xvfb {sw}×{sh} (-fbdir), window 1400×820; \
         each change of the dragged control's pixels in the framebuffer is one presented frame",
        options.seconds
    );
    let missing = missing_tools();
    if !missing.is_empty() {
        println!(
            "   skipped: {} not on PATH (apt-get install xvfb xdotool)",
            missing.join(" and ")
        );
        return Ok(());
    }
    let wanted: Vec<DragCase> = app_cases()
        .into_iter()
        .filter(|c| options.cases.is_empty() || options.cases.contains(&c.id()))
        .collect();
    let display = VirtualDisplay::start(sw, sh)?;
    let baseline = DragCase {
        control: DragControl::Baseline,
        view: None,
    };
    let first = run_case(
        exe,
        &display,
        &baseline,
        options.seconds,
        ProbeRun::default(),
    )?;
    let mut rows = Vec::new();
    for case in &wanted {
        rows.push((
            case.id(),
            run_case(exe, &display, case, options.seconds, ProbeRun::default())?,
        ));
    }
    let last = run_case(
        exe,
        &display,
        &baseline,
        options.seconds,
        ProbeRun::default(),
    )?;
    // The baseline's gap: the mean of its two runs' medians.
    let empty_gap = 0.5 * (first.median_gap_ms() + last.median_gap_ms());
    println!(
        "   | case | frames/s | median gap ms | p90 gap ms | ours / empty (median gap) | UI frames | \
         viewport renders |"
    );
    println!("   |---|---:|---:|---:|---:|---:|---:|");
    let print = |id: &str, r: &DragResult| {
        println!(
            "   | {id} | {:.2} | {:.0} | {:.0} | {:.2} | {} | {} |",
            r.frames_per_second(),
            r.median_gap_ms(),
            r.p90_gap_ms(),
            r.median_gap_ms() / empty_gap,
            r.ui_frames,
            r.renders,
        );
    };
    print("baseline/empty-window (first)", &first);
    for (id, result) in &rows {
        print(id, result);
    }
    print("baseline/empty-window (last)", &last);
    println!(
        "   ours / empty: a case's median gap over the mean of the two baseline runs' ({empty_gap:.0} \
         ms); target ≤ 1.25"
    );
    println!();
    breakdown(exe, &display, baseline, &wanted, options.seconds)?;
    println!();
    attribution(exe, &display, &wanted, options.seconds, empty_gap)
}

/// The drags again, each window also tessellating every frame once more to count it: where
/// each frame's time goes, inside the window.
fn breakdown(
    exe: &Path,
    display: &VirtualDisplay,
    baseline: DragCase,
    wanted: &[DragCase],
    seconds: f64,
) -> anyhow::Result<()> {
    // The same drags again, each window also tessellating every frame once more to count it:
    // its own cost, so these runs are not the ones timed above.
    println!(
        "   where the time goes, per frame (medians over the frames of a second run of each drag, \
         inside the window; the rest is the interval less the UI's CPU time: egui's end of pass, \
         tessellation, paint and present, wall clock)"
    );
    println!(
        "   | case | frame interval ms | UI CPU ms | rest ms | tessellated vertices | indices | \
         tessellation ms | uploads KiB | viewport GPU ms | render size |"
    );
    println!("   |---|---:|---:|---:|---:|---:|---:|---:|---:|---|");
    for case in std::iter::once(&baseline).chain(wanted) {
        let tessellate = ProbeRun {
            tessellate: true,
            leave_out: "",
        };
        let r = run_case(exe, display, case, seconds, tessellate)?;
        let size = r
            .render_pixels
            .map_or_else(|| "–".to_owned(), |[w, h]| format!("{w}×{h}"));
        let m = r.inside;
        let gpu = if m.viewport_gpu_ms.is_finite() {
            format!("{:.1}", m.viewport_gpu_ms)
        } else {
            "–".to_owned()
        };
        println!(
            "   | {} | {:.0} | {:.1} | {:.0} | {:.0} | {:.0} | {:.1} | {:.0} | {gpu} | {size} |",
            case.id(),
            m.interval_ms,
            m.ui_ms,
            m.rest_ms,
            m.vertices,
            m.indices,
            m.tessellate_ms,
            m.upload_bytes / 1024.0,
        );
    }
    Ok(())
}

/// The shininess-rail drags again with the plots, the viewport's image, or both left
/// unpainted: what each part costs the presented frame, measured from outside as above.
fn attribution(
    exe: &Path,
    display: &VirtualDisplay,
    wanted: &[DragCase],
    seconds: f64,
    empty_gap: f64,
) -> anyhow::Result<()> {
    let cases: Vec<&DragCase> = wanted
        .iter()
        .filter(|c| c.control == DragControl::ShininessRail)
        .collect();
    if cases.is_empty() {
        return Ok(());
    }
    println!(
        "   what each part costs: the shininess-rail drags with parts left unpainted (median gap \
         ms, and over the empty window's {empty_gap:.0} ms)"
    );
    let variants = ["", "plots", "viewport-image", "plots,viewport-image"];
    println!(
        "   | case | as shipped | without the plots | without the viewport image | without both |"
    );
    println!("   |---|---:|---:|---:|---:|");
    for case in cases {
        let mut cells = Vec::new();
        for leave_out in variants {
            let probe = ProbeRun {
                tessellate: false,
                leave_out,
            };
            let gap = run_case(exe, display, case, seconds, probe)?.median_gap_ms();
            cells.push(format!("{gap:.0} ({:.2})", gap / empty_gap));
        }
        println!("   | {} | {} |", case.id(), cells.join(" | "));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_drag_presses_at_its_start_turns_at_its_far_point_and_releases() {
        let args = drag_arguments([10, 20], [85, 20], 1.0);
        assert_eq!(
            args[..7],
            ["mousemove", "10", "20", "sleep", "0.3", "mousedown", "1"]
        );
        assert_eq!(args[args.len() - 2..], ["mouseup", "1"]);
        let moves: Vec<(u32, u32)> = args
            .windows(3)
            .filter(|w| w[0] == "mousemove")
            .map(|w| (w[1].parse().expect("x"), w[2].parse().expect("y")))
            .collect();
        // 50 moves a second, after the first placement; out and back along a sine.
        assert_eq!(moves.len(), 51);
        // It reaches the far point and turns there: out without a step back, then back.
        assert_eq!(moves.iter().map(|m| m.0).max(), Some(85));
        let turn = moves.iter().position(|m| m.0 == 85).expect("the far point");
        assert!(moves[..=turn].windows(2).all(|w| w[0].0 <= w[1].0));
        assert!(moves[turn..].windows(2).all(|w| w[0].0 >= w[1].0));
        assert_eq!(moves.last(), Some(&(10, 20)));
        assert!(
            moves
                .iter()
                .all(|&(x, y)| (10..=85).contains(&x) && y == 20)
        );
    }

    #[test]
    fn sliders_are_dragged_along_their_rail_and_the_viewport_across_its_middle() {
        let slider = PixelRect {
            x: 8,
            y: 100,
            width: 240,
            height: 18,
        };
        let (from, to, watched) = drag_geometry(DragControl::LightX, slider);
        // Within egui's 100-point rail at the control's left, at its middle height.
        assert_eq!((from, to, watched), ([18, 109], [93, 109], (slider, 1)));
        let view = PixelRect {
            x: 300,
            y: 0,
            width: 800,
            height: 600,
        };
        let (from, to, watched) = drag_geometry(DragControl::Orbit, view);
        assert_eq!((from, to), ([550, 300], [850, 300]));
        // The whole view, every fourth row.
        assert_eq!(watched, (view, VIEWPORT_ROW_STEP));
    }

    #[test]
    fn case_ids_are_unique_and_the_model_parameter_cases_show_the_file() {
        let cases = app_cases();
        let mut ids: Vec<String> = cases.iter().map(|c| c.id()).collect();
        assert_eq!(ids[0], "single/shininess-rail");
        ids.sort();
        ids.dedup();
        assert_eq!(ids.len(), 12);
        for case in cases
            .iter()
            .filter(|c| c.control == DragControl::ModelParameter)
        {
            let scene = case_scene(*case, Path::new("ggx.wgsl"));
            assert_eq!(scene.model_files.len(), 1);
            assert!(
                scene.choices_shown().contains(&ModelChoice::File(0)),
                "{}",
                case.id()
            );
        }
    }
}
