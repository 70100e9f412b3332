//! The drag benchmark's probe (`bench` section 6). The benchmark starts the app, or the empty
//! baseline window, with `SPECULAR_LAB_DRAG_PROBE` set (to a scene file for the app): the app
//! opens that scene, and once its view has shown frames it prints where its draggable controls
//! are, in the window's pixels, so that the benchmark can drag them with a real pointer and
//! watch their pixels from outside the process. Afterwards it prints one line per frame with
//! what that frame cost inside the process, for the benchmark's "where the time goes" table.
//! Without the variable every call here returns at once.

use std::io::Write as _;
use std::sync::OnceLock;

use eframe::egui;

/// The environment variable that turns the probe on; for the app, its value is the scene file
/// to open.
pub const DRAG_PROBE_VAR: &str = "SPECULAR_LAB_DRAG_PROBE";

/// Frames shown after the first one before the controls are printed: the panels' layout
/// settles over the first frames (a scroll area's content size, wrapped rows).
const SETTLE_FRAMES: u32 = 5;

/// Whether the probe is on in this process.
#[must_use]
pub fn enabled() -> bool {
    static ON: OnceLock<bool> = OnceLock::new();
    *ON.get_or_init(|| std::env::var_os(DRAG_PROBE_VAR).is_some())
}

/// The scene file the probe asks the app to open, if any.
#[must_use]
pub fn scene_file() -> Option<String> {
    std::env::var(DRAG_PROBE_VAR).ok().filter(|s| !s.is_empty())
}

// This frame's controls, by name, in points; the first control of a name wins.
#[derive(Clone, Default)]
struct NotedControls {
    pass: u64,
    controls: Vec<(String, egui::Rect)>,
}

fn controls_id() -> egui::Id {
    egui::Id::unique("specular-lab.drag-probe")
}

/// Notes where the control `name` is this frame (the first one of that name wins), when the
/// probe is on. `name` is built only then.
pub fn note(ctx: &egui::Context, name: impl FnOnce() -> String, rect: egui::Rect) {
    if !enabled() {
        return;
    }
    let pass = ctx.cumulative_pass_nr();
    let name = name();
    ctx.data_mut(|d| {
        let noted = d.get_temp_mut_or_default::<NotedControls>(controls_id());
        if noted.pass != pass {
            *noted = NotedControls {
                pass,
                controls: Vec::new(),
            };
        }
        if !noted.controls.iter().any(|(n, _)| *n == name) {
            noted.controls.push((name, rect));
        }
    });
}

/// What one frame cost inside the process, printed per frame once the controls are.
#[derive(Clone, Copy, Debug, Default)]
pub struct FrameCost {
    /// CPU time of the frame's UI code (layout, plots, input), in ms.
    pub ui_ms: f64,
    /// Whether the viewport submitted a render this frame.
    pub rendered: bool,
    /// The newest viewport GPU time that has come back, in ms.
    pub viewport_gpu_ms: Option<f64>,
    /// The viewport's render size this frame, in pixels.
    pub viewport_pixels: [u32; 2],
}

/// The probe's own state: frames counted until the controls are printed.
#[derive(Default)]
pub struct DragProbe {
    ready_frames: u32,
    printed: bool,
}

impl DragProbe {
    /// Called at the end of each frame: once `ready` (the view has shown a frame) has held for
    /// a few frames, prints the window's place on the screen and every noted control as
    /// `control NAME X Y W H` (pixels from the window's top left), then `probe ready`; on later
    /// frames prints `frame T_MS UI_MS RENDERED GPU_MS W H`, `T_MS` since the process started.
    pub fn end_frame(&mut self, ctx: &egui::Context, ready: bool, cost: FrameCost) {
        if !enabled() || !ready {
            return;
        }
        let mut out = std::io::stdout().lock();
        if self.printed {
            let t = super::PROCESS_START
                .get()
                .map_or(0.0, |s| s.elapsed().as_secs_f64() * 1000.0);
            let _ = writeln!(
                out,
                "frame {t:.1} {:.3} {} {:.3} {} {}",
                cost.ui_ms,
                u8::from(cost.rendered),
                cost.viewport_gpu_ms.unwrap_or(f64::NAN),
                cost.viewport_pixels[0],
                cost.viewport_pixels[1],
            );
            let _ = out.flush();
            return;
        }
        self.ready_frames += 1;
        // Keep frames coming until the controls are printed: nothing else may ask for one.
        ctx.request_repaint();
        if self.ready_frames < SETTLE_FRAMES {
            return;
        }
        self.printed = true;
        let ppp = ctx.pixels_per_point();
        let noted = ctx.data(|d| d.get_temp::<NotedControls>(controls_id()));
        for (name, rect) in noted.map(|n| n.controls).unwrap_or_default() {
            let _ = writeln!(
                out,
                "control {} {:.0} {:.0} {:.0} {:.0}",
                name.replace(' ', "-"),
                rect.min.x * ppp,
                rect.min.y * ppp,
                rect.width() * ppp,
                rect.height() * ppp
            );
        }
        let _ = writeln!(out, "probe ready");
        let _ = out.flush();
    }
}
