//! The drag benchmark's probe (`bench` section 6). The benchmark starts the app, or the empty
//! baseline window, with `SPECULAR_LAB_DRAG_PROBE` set (to a scene file for the app): the app
//! opens that scene, and once its view has shown frames it prints where its draggable controls
//! are, in the window's pixels, so that the benchmark can drag them with a real pointer and
//! watch their pixels from outside the process. Afterwards it prints one line per frame with
//! what that frame cost inside the process (from an egui plugin that sees each frame's output),
//! for the benchmark's "where the time goes" table. With `SPECULAR_LAB_DRAG_PROBE_TESSELLATE`
//! set too, the plugin also tessellates each frame's shapes once more to count its vertices and
//! indices and time the tessellation: a cost of its own, so the benchmark asks for it only in a
//! run it does not time. Without the variables every call here returns at once.

use std::io::Write as _;
use std::sync::OnceLock;

use eframe::egui;

/// The environment variable that turns the probe on; for the app, its value is the scene file
/// to open.
pub const DRAG_PROBE_VAR: &str = "SPECULAR_LAB_DRAG_PROBE";

/// The variable that adds the tessellation counts to the per-frame lines.
pub const TESSELLATE_VAR: &str = "SPECULAR_LAB_DRAG_PROBE_TESSELLATE";

/// The variable that leaves parts of the window unpainted, for the benchmark's attribution of
/// a frame's cost: `plots`, `viewport-image`, or both, comma-separated.
pub const LEAVE_OUT_VAR: &str = "SPECULAR_LAB_DRAG_PROBE_LEAVE_OUT";

/// A part of the window the benchmark can leave out, to see what it costs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// The plots panel's contents (the panel stays, empty, so the layout does not move).
    Plots,
    /// The viewport's image (it is still rendered and uploaded, only not painted).
    ViewportImage,
}

impl Part {
    /// The part's name in [`LEAVE_OUT_VAR`].
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Plots => "plots",
            Self::ViewportImage => "viewport-image",
        }
    }
}

/// Whether the benchmark asked to leave `part` out (only ever with the probe on).
#[must_use]
pub fn left_out(part: Part) -> bool {
    static LEFT_OUT: OnceLock<Vec<String>> = OnceLock::new();
    enabled()
        && LEFT_OUT
            .get_or_init(|| {
                std::env::var(LEAVE_OUT_VAR)
                    .map(|v| v.split(',').map(|p| p.trim().to_owned()).collect())
                    .unwrap_or_default()
            })
            .iter()
            .any(|p| p == part.name())
}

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

fn cost_id() -> egui::Id {
    egui::Id::unique("specular-lab.drag-probe.cost")
}

/// Installs the per-frame plugin on `ctx`, when the probe is on.
pub fn install(ctx: &egui::Context) {
    if enabled() {
        ctx.add_plugin(OutputProbe {
            tessellate: std::env::var_os(TESSELLATE_VAR).is_some(),
            last: None,
        });
    }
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
#[derive(Clone, Copy, Debug, Default, PartialEq)]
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
    /// frames hands `cost` to the plugin, which prints `frame T_MS INTERVAL_MS UI_MS RENDERED
    /// GPU_MS W H UPLOAD_BYTES VERTICES INDICES TESSELLATE_MS` (`T_MS` since the process
    /// started; NaN for what was not measured).
    pub fn end_frame(&mut self, ctx: &egui::Context, ready: bool, cost: FrameCost) {
        if !enabled() || !ready {
            return;
        }
        if self.printed {
            // The plugin prints it with what it sees of the frame's output.
            ctx.data_mut(|d| d.insert_temp(cost_id(), cost));
            return;
        }
        self.ready_frames += 1;
        // Keep frames coming until the controls are printed: nothing else may ask for one.
        ctx.request_repaint();
        if self.ready_frames < SETTLE_FRAMES {
            return;
        }
        self.printed = true;
        let mut out = std::io::stdout().lock();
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

/// The egui plugin that prints each frame's line: the UI's figures (from [`DragProbe`]) with
/// the frame's interval, its texture uploads and, when asked for, its tessellation.
struct OutputProbe {
    tessellate: bool,
    last: Option<std::time::Instant>,
}

impl egui::Plugin for OutputProbe {
    fn debug_name(&self) -> &'static str {
        "specular-lab drag probe"
    }

    fn output_hook(&mut self, ctx: &egui::Context, output: &mut egui::FullOutput) {
        let now = std::time::Instant::now();
        let interval = self
            .last
            .replace(now)
            .map_or(f64::NAN, |last| (now - last).as_secs_f64() * 1000.0);
        let Some(cost) = ctx.data_mut(|d| d.remove_temp::<FrameCost>(cost_id())) else {
            return;
        };
        // Every texture this frame sends to the GPU, whole or in part: the viewport's frames,
        // the font atlas, the plots' images.
        let upload: usize = output
            .textures_delta
            .set
            .values()
            .flatten()
            .map(|delta| delta.image.width() * delta.image.height() * delta.image.bytes_per_pixel())
            .sum();
        let (mut vertices, mut indices, mut tessellate_ms) = (f64::NAN, f64::NAN, f64::NAN);
        if self.tessellate {
            let start = std::time::Instant::now();
            let primitives = ctx.tessellate(output.shapes.clone(), output.pixels_per_point);
            tessellate_ms = start.elapsed().as_secs_f64() * 1000.0;
            let (mut v, mut i) = (0_usize, 0_usize);
            for primitive in &primitives {
                if let egui::epaint::Primitive::Mesh(mesh) = &primitive.primitive {
                    v += mesh.vertices.len();
                    i += mesh.indices.len();
                }
            }
            (vertices, indices) = (v as f64, i as f64);
        }
        let t = super::PROCESS_START
            .get()
            .map_or(0.0, |s| s.elapsed().as_secs_f64() * 1000.0);
        let mut out = std::io::stdout().lock();
        let _ = writeln!(
            out,
            "frame {t:.1} {interval:.2} {:.3} {} {:.3} {} {} {upload} {vertices} {indices} \
             {tessellate_ms:.3}",
            cost.ui_ms,
            u8::from(cost.rendered),
            cost.viewport_gpu_ms.unwrap_or(f64::NAN),
            cost.viewport_pixels[0],
            cost.viewport_pixels[1],
        );
        let _ = out.flush();
    }
}
