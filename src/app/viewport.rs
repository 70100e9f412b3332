//! The viewport: the floor rendered by [`FloorRenderer`] into an offscreen target at the panel's
//! pixel size, with orbit, zoom and WASD camera controls.
//!
//! Its frames reach the screen by one of two paths ([`ViewportPath`], held by [`ShownFrame`]).
//! `Readback`: on a device of its own, not egui's, each frame copied back without waiting and
//! shown as an egui texture; a fault of the viewport's device (a lost device, a validation
//! error) then leaves the window working, and the app replaces the viewport with one on a new
//! device, scene kept. The copy costs a few megabytes of transfer per changed frame, and a frame
//! or more of latency. `Native`: on eframe's device, into a texture egui paints in the same
//! frame, with no copy. Either way a frame that does not change is not rendered.

use std::sync::mpsc;
use std::time::Instant;

use eframe::egui;
use glam::DVec3;

use super::camera_control;
use super::choice_labels::{Resolved, choice_label};
use super::keyed_job::KeyedJob;
use super::model_plots::{FileCurves, ModelCurves};
use super::preview;
use super::shown_frame::{RoundTrip, ShownFrame};
use super::viewport_path::ViewportPath;
use super::windows::inspector;
use crate::analysis::inspector::{Inspection, pick_floor, project_to_pixel};
use crate::analysis::setup::LightSetup;
use crate::cpu::reference::{self, DifferenceStats};
use crate::gpu::floor::{RenderVariant, scene_sides};
use crate::gpu::timing::{PassTimer, TimingMethod};
use crate::gpu::{FloorRenderer, GpuContext, RenderError, RenderTarget};
use crate::scene::model_colors::difference_color;
use crate::scene::wipe_divider;
use crate::scene::{ModelChoice, Scene, ViewMode};
use crate::shading::Model;

/// Degrees of orbit per point of mouse drag.
const ORBIT_DEG_PER_POINT: f32 = 0.3;
/// The chapter's camera speed, units per second.
const FLY_SPEED: f32 = 2.5;
/// Renders submitted and not done after which the view waits for the GPU to catch up (showing
/// its last frame) instead of queueing more: it bounds the GPU's backlog and memory when the
/// UI produces frames faster than the GPU draws them.
const MAX_RENDERS_IN_FLIGHT: usize = 2;
/// How near the wipe divider (points) a drag must start to move it.
const WIPE_GRAB_POINTS: f32 = 8.0;

/// The outcome of a click in the viewport.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Pick {
    /// The floor point under the pointer.
    Floor(DVec3),
    /// The click missed the floor.
    Missed,
}

/// What a render's "done" callback sends: its wall clock (ms) and its size.
type RenderDone = (f64, [u32; 2]);

/// Owns the renderer and target of the live view.
pub struct Viewport {
    gpu: GpuContext,
    renderer: FloorRenderer,
    target: Option<RenderTarget>,
    // How the target's frames become what egui paints.
    shown: ShownFrame,
    // What the last render showed: the scene, the size, and each model file's content hash.
    rendered: Option<(Scene, [u32; 2], Vec<Option<u64>>)>,
    renders: u64,
    // The last render's GPU time from timestamps, once it has come back.
    last_gpu_ms: Option<f64>,
    // The last render's wall clock from submit to the GPU's "done" callback.
    last_wall_ms: Option<f64>,
    timer: PassTimer,
    // Each submitted render's wall clock and size, sent by its "done" callback.
    done: (mpsc::Sender<RenderDone>, mpsc::Receiver<RenderDone>),
    // The size of the last render whose "done" came back.
    last_done_pixels: [u32; 2],
    // Renders submitted and not yet done.
    in_flight: usize,
    orbit_pivot: Option<glam::Vec3>,
    dragging_divider: bool,
    picked: Option<Pick>,
    // The point under inspection, marked over the image.
    inspected: Option<Inspection>,
    rect: egui::Rect,
    // The difference view's figures from the f64 reference, computed in the background.
    difference: KeyedJob<(Scene, [u32; 2]), DifferenceStats>,
    // The plotted curves of the shown model files, evaluated on this device.
    curves: ModelCurves,
    // The view's own size in pixels; the target is smaller during a preview.
    full_pixels: [u32; 2],
    // The scale of the drag in progress, held for the whole drag; None: full size.
    preview: Option<f64>,
    // The last full-size render's GPU time over its pixels: what a preview's scale is chosen by.
    ms_per_pixel: Option<f64>,
}

impl Viewport {
    /// A viewport rendering on `gpu`, shown by `shown`'s path: a device of its own for
    /// [`ShownFrame::readback`], eframe's for [`ShownFrame::native`] (see the module's note).
    #[must_use]
    pub fn new(gpu: GpuContext, shown: ShownFrame) -> Self {
        Self {
            shown,
            renderer: FloorRenderer::new(&gpu),
            timer: PassTimer::new(&gpu),
            done: mpsc::channel(),
            in_flight: 0,
            gpu,
            target: None,
            rendered: None,
            renders: 0,
            last_gpu_ms: None,
            last_wall_ms: None,
            orbit_pivot: None,
            dragging_divider: false,
            picked: None,
            inspected: None,
            rect: egui::Rect::NOTHING,
            difference: KeyedJob::default(),
            curves: ModelCurves::default(),
            full_pixels: [0, 0],
            last_done_pixels: [0, 0],
            preview: None,
            ms_per_pixel: None,
        }
    }

    /// The plots' curves of the model files `scene` shows (from `models`): the last ones
    /// evaluated on this viewport's device, with a background job for each whose inputs changed
    /// (see [`ModelCurves`]; `ctx` repaints when one is done).
    pub fn model_curves(
        &mut self,
        ctx: &egui::Context,
        scene: &Scene,
        models: &Resolved,
    ) -> Vec<FileCurves> {
        self.curves.shown(ctx, &self.gpu, scene, models)
    }

    /// Whether a model file's curve is being evaluated in the background.
    #[must_use]
    pub fn model_curves_running(&self) -> bool {
        self.curves.is_running()
    }

    /// How many model-file curves were evaluated on the GPU so far.
    #[must_use]
    pub fn model_curve_evaluations(&self) -> u64 {
        self.curves.evaluations()
    }

    /// How the viewport's frames reach the screen.
    #[must_use]
    pub fn path(&self) -> ViewportPath {
        self.shown.path()
    }

    /// What copying frames back and uploading them has cost so far (nothing on the native
    /// path).
    #[must_use]
    pub fn round_trip(&self) -> RoundTrip {
        self.shown.round_trip()
    }

    /// How many times the floor has been rendered (it renders only when something changed).
    #[must_use]
    pub fn render_count(&self) -> u64 {
        self.renders
    }

    /// GPU time of the last render whose time has come back, in milliseconds (a frame or two
    /// after the render: nothing waits for it), measured by [`Self::timing_method`].
    #[must_use]
    pub fn last_render_ms(&self) -> Option<f64> {
        match self.timing_method() {
            TimingMethod::GpuTimestamps => self.last_gpu_ms,
            TimingMethod::WallClock => self.last_wall_ms,
        }
    }

    /// Wall clock of the last render whose "done" has come back, submit to done, in
    /// milliseconds: beside the GPU time it shows the overhead.
    #[must_use]
    pub fn last_wall_ms(&self) -> Option<f64> {
        self.last_wall_ms
    }

    /// How [`Self::last_render_ms`] is measured on this device.
    #[must_use]
    pub fn timing_method(&self) -> TimingMethod {
        self.timer.method()
    }

    /// The view's own size in pixels (the target's outside a preview).
    #[must_use]
    pub fn full_size(&self) -> [u32; 2] {
        self.full_pixels
    }

    /// The scale of the preview in progress (a drag is on and a full-size render would exceed
    /// its budget, see [`crate::app::preview`]), or None at full size.
    #[must_use]
    pub fn preview_scale(&self) -> Option<f64> {
        self.preview
    }

    /// The last full-size render's time over its pixels, in milliseconds: the cost a preview's
    /// scale is chosen by.
    #[must_use]
    pub fn ms_per_pixel(&self) -> Option<f64> {
        self.ms_per_pixel
    }

    /// The target size in pixels.
    #[must_use]
    pub fn size(&self) -> [u32; 2] {
        self.target
            .as_ref()
            .map_or([0, 0], |t| [t.width(), t.height()])
    }

    /// The point under inspection, marked in the view from the next frame on (None: no mark).
    pub fn set_inspected(&mut self, inspection: Option<Inspection>) {
        self.inspected = inspection;
    }

    /// What was picked since the last call, if anything.
    pub fn take_pick(&mut self) -> Option<Pick> {
        self.picked.take()
    }

    /// Renders `scene` offscreen at any size with the viewport's own renderer (its pipelines are
    /// reused), its model files from `models`, and reads it back.
    ///
    /// # Errors
    /// [`RenderError::TooLarge`] beyond the adapter's texture limit, or the render's error.
    pub fn render_offscreen(
        &mut self,
        scene: &Scene,
        models: &Resolved,
        width: u32,
        height: u32,
    ) -> Result<image::RgbaImage, RenderError> {
        let sides = scene_sides(scene, models);
        self.renderer
            .render_image(&self.gpu, scene, sides, width, height)
    }

    /// Shows a report variant instead of the shipped rendering (MSAA variants render into a
    /// multisampled target).
    pub fn set_variant(&mut self, variant: RenderVariant) {
        if self.renderer.variant != variant {
            self.renderer.variant = variant;
            self.rendered = None;
            // The target's sample count follows the variant.
            self.target = None;
        }
    }

    /// Where the viewport was last shown, in points.
    #[must_use]
    pub fn rect(&self) -> egui::Rect {
        self.rect
    }

    /// What the renderer has created on the GPU.
    #[must_use]
    pub fn resources(&self) -> crate::gpu::floor::ResourceReport {
        self.renderer.resources()
    }

    /// The GPU the viewport renders on.
    #[must_use]
    pub fn gpu(&self) -> &GpuContext {
        &self.gpu
    }

    /// Reads the last rendered frame back (the one shown: at once on the native path, once its
    /// copy is back on the readback path).
    ///
    /// # Errors
    /// When nothing was rendered yet or the readback failed.
    pub fn read_image(&mut self) -> anyhow::Result<image::RgbaImage> {
        let target = self
            .target
            .as_ref()
            .ok_or_else(|| anyhow::anyhow!("nothing rendered yet"))?;
        Ok(target.read_rgba(&self.gpu)?)
    }

    /// Shows the viewport in the rest of `ui`: its input edits `scene` (camera, wipe divider)
    /// and picks a floor point ([`Self::input`]), then the frame is rendered if the scene, the
    /// size or a shown model file (from `models`) changed ([`Self::render`]), then the image and
    /// what is drawn over it ([`Self::overlay`]). Only the model files the view shows are built
    /// into pipelines.
    ///
    /// # Errors
    /// [`RenderError`] when the scene's texture or a model file's shader cannot be used.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        scene: &mut Scene,
        models: &Resolved,
    ) -> Result<(), RenderError> {
        let area = self.input(ui, scene);
        self.full_pixels = area.pixels;
        let pixels = self.drag_pixels(ui.ctx(), area.pixels);
        let result = self.render(ui.ctx(), scene, models, pixels);
        self.overlay(ui, &area, scene, models);
        result
    }

    /// The size to render at this frame: a preview's while any widget is dragged and a
    /// full-size render would not fit its budget, else `full`. The scale is chosen when the
    /// drag starts and held until it ends; the frame it ends renders at full size again.
    fn drag_pixels(&mut self, ctx: &egui::Context, full: [u32; 2]) -> [u32; 2] {
        let dragging = ctx.dragged_id().is_some();
        if !dragging {
            self.preview = None;
            // Only a full-size render's time tells the cost of the next drag (a preview's may
            // still be on its way back after the drag).
            if let Some(ms) = self.last_render_ms()
                && self.last_done_pixels == full
                && self.in_flight == 0
            {
                self.ms_per_pixel = Some(ms / (f64::from(full[0]) * f64::from(full[1])).max(1.0));
            }
            return full;
        }
        if self.preview.is_none() {
            let frame_ms = f64::from(ctx.input(|i| i.stable_dt)) * 1000.0;
            let scale = preview::preview_scale(self.ms_per_pixel, full, frame_ms);
            self.preview = (scale < 1.0).then_some(scale);
        }
        self.preview
            .map_or(full, |scale| preview::preview_pixels(full, scale))
    }

    /// Takes the rest of `ui` for the view and applies its input: camera moves and the wipe
    /// divider edit `scene`, a click (or Shift-hover) picks the floor point under the pointer.
    fn input(&mut self, ui: &mut egui::Ui, scene: &mut Scene) -> ViewArea {
        let size = ui.available_size().max(egui::vec2(1.0, 1.0));
        let ppp = ui.ctx().pixels_per_point();
        let pixels = [
            ((size.x * ppp).round() as u32).max(1),
            ((size.y * ppp).round() as u32).max(1),
        ];
        let (rect, response) = ui.allocate_exact_size(size, egui::Sense::click_and_drag());
        self.rect = rect;
        self.handle_input(ui, &response, scene);
        // A click (or hovering with Shift held) inspects the floor point under the pointer.
        let shift_hover = response.hovered() && ui.input(|i| i.modifiers.shift);
        if (response.clicked() || shift_hover)
            && let Some(pos) = response.hover_pos().or(response.interact_pointer_pos())
        {
            let pixel = (pos - rect.min) * ppp;
            let point = pick(scene, pixels, [f64::from(pixel.x), f64::from(pixel.y)]);
            self.picked = Some(point.map_or(Pick::Missed, Pick::Floor));
        }
        ViewArea { rect, pixels }
    }

    /// Renders `scene` at `pixels` if it, the size or a shown model file changed since the last
    /// render, and takes what came back of earlier renders (times, frames). Nothing here waits
    /// for the GPU.
    fn render(
        &mut self,
        ctx: &egui::Context,
        scene: &Scene,
        models: &Resolved,
        pixels: [u32; 2],
    ) -> Result<(), RenderError> {
        self.ensure_target(pixels);
        let hashes: Vec<Option<u64>> = models
            .iter()
            .map(|m| m.as_ref().map(|(file, _)| file.content_hash))
            .collect();
        let key = (scene.clone(), pixels, hashes);
        let mut result = Ok(());
        if self.rendered.as_ref() != Some(&key) {
            // A model file saved again is a new shader: the earlier versions' go (only when
            // something changed, as the files are part of the key).
            self.renderer
                .retain_models(&key.2.iter().flatten().copied().collect::<Vec<_>>());
            if self.in_flight >= MAX_RENDERS_IN_FLIGHT {
                // The GPU is behind: keep showing the last frame and render the newest scene
                // once one is done, rather than queueing frames nobody will see.
                ctx.request_repaint_after(std::time::Duration::from_millis(2));
            } else {
                if let Some(target) = &self.target {
                    // Submit and return: the pass's time comes back through a buffer map and the
                    // done callback, collected on a later frame. Nothing here waits.
                    let submitted = Instant::now();
                    // A timer without timestamps records nothing: handing it over is free.
                    let sides = scene_sides(scene, models);
                    result = self
                        .renderer
                        .render(&self.gpu, scene, sides, target, Some(&mut self.timer))
                        .map(|_| ());
                    if result.is_ok() {
                        let frame = ctx.cumulative_frame_nr();
                        self.shown
                            .rendered(&self.gpu, target, self.full_pixels, frame);
                    }
                    let sender = self.done.0.clone();
                    let size = [target.width(), target.height()];
                    self.gpu.queue.on_submitted_work_done(move || {
                        let _ = sender.send((submitted.elapsed().as_secs_f64() * 1000.0, size));
                    });
                    self.in_flight += 1;
                    self.renders += 1;
                }
                self.rendered = Some(key);
            }
        }
        self.collect_times(ctx);
        self.shown.collect(ctx, self.full_pixels);
        result
    }

    /// The newest frame in `area`, and over it: the models' names and dividers, the difference
    /// legend, the inspected point, and why a dark view is dark.
    fn overlay(&mut self, ui: &mut egui::Ui, area: &ViewArea, scene: &Scene, models: &Resolved) {
        let rect = area.rect;
        if let Some(texture) = self.shown.texture_id()
            && !super::drag_probe::left_out(super::drag_probe::Part::ViewportImage)
        {
            let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
            ui.painter().image(texture, rect, uv, egui::Color32::WHITE);
        }
        self.paint_overlay(ui, rect, scene, models, area.pixels);
        if LightSetup::of(scene) == Some(LightSetup::BelowFloor) {
            // A dark view says why, over the view itself. Not selectable: a drag over the line
            // still orbits the camera.
            let line = egui::Rect::from_min_size(
                rect.left_top() + egui::vec2(8.0, 30.0),
                egui::vec2(rect.width() - 16.0, 20.0),
            );
            ui.put(
                line,
                egui::Label::new(
                    egui::RichText::new(LightSetup::BelowFloor.explanation())
                        .color(egui::Color32::YELLOW),
                )
                .selectable(false),
            );
        }
    }

    /// Takes the times of finished renders, without waiting; asks for another frame while one
    /// is still out.
    fn collect_times(&mut self, ctx: &egui::Context) {
        // The done callbacks and buffer maps run on a poll; this one returns at once.
        let _ = self.gpu.device.poll(wgpu::PollType::Poll);
        while let Ok((ms, pixels)) = self.done.1.try_recv() {
            self.in_flight = self.in_flight.saturating_sub(1);
            self.last_wall_ms = Some(ms);
            self.last_done_pixels = pixels;
        }
        while let Some(ms) = self.timer.poll(&self.gpu) {
            self.last_gpu_ms = Some(ms);
        }
        if self.in_flight > 0 || self.timer.pending() {
            // Look again shortly, without spinning: the GPU needs a few milliseconds.
            ctx.request_repaint_after(std::time::Duration::from_millis(10));
        }
    }

    /// The figures of the difference view from the f64 reference, for the current scene at the
    /// view's own size, and whether they are for it: they are computed on a background thread
    /// when the scene or size changes (one run at a time; a drag's many scenes start a run each
    /// time the last one is done), and the last figures stay shown, marked, meanwhile. Nothing
    /// here waits.
    pub fn difference_stats(
        &mut self,
        ctx: &egui::Context,
        scene: &Scene,
    ) -> Option<(DifferenceStats, bool)> {
        let key = (scene.clone(), self.full_pixels);
        // Not during a drag: the f64 reference takes both cores for a while, which a software
        // rasterizer needs for the frames of the drag itself (measured: 2.3× the empty
        // window's frame gap with it, 1.8× without). The last figures stay shown, marked as
        // out of date, and the drag's last scene is computed when it ends.
        if self.difference.wants(&key) && ctx.dragged_id().is_none() {
            let (scene, [w, h]) = key.clone();
            self.difference.start(ctx, key.clone(), move |_| {
                reference::specular_difference(&scene, w.max(1), h.max(1))
            });
        }
        self.difference_figures(scene)
    }

    /// Whether this frame painted the view's image over the whole of [`Self::rect`] (opaque:
    /// the floor renderer clears to an opaque sky).
    #[must_use]
    pub fn image_painted(&self) -> bool {
        self.shown.texture_id().is_some()
            && !super::drag_probe::left_out(super::drag_probe::Part::ViewportImage)
    }

    /// How many difference-figure jobs have started.
    #[must_use]
    pub fn difference_runs(&self) -> u64 {
        self.difference.runs()
    }

    /// The difference figures shown last, and whether they are for `scene` at the view's own
    /// size (None before the first have come back); [`Self::difference_stats`] starts them.
    #[must_use]
    pub fn difference_figures(&self, scene: &Scene) -> Option<(DifferenceStats, bool)> {
        let current = self
            .difference
            .result_key()
            .is_some_and(|(s, size)| s == scene && *size == self.full_pixels);
        self.difference.result().map(|stats| (*stats, current))
    }

    fn paint_overlay(
        &mut self,
        ui: &egui::Ui,
        rect: egui::Rect,
        scene: &Scene,
        models: &Resolved,
        pixels: [u32; 2],
    ) {
        let painter = ui.painter_at(rect);
        let font = egui::FontId::proportional(15.0);
        let [left, right] = scene.side_choices().map(|c| choice_label(c, models));
        let label = |pos: egui::Pos2, (name, color): &(String, egui::Color32)| {
            painter.text(
                pos + egui::vec2(8.0, 6.0),
                egui::Align2::LEFT_TOP,
                name,
                font.clone(),
                *color,
            );
        };
        // Pixel columns to points, as the renderer split them.
        let column_x = |column: u32| rect.left() + rect.width() * column as f32 / pixels[0] as f32;
        match scene.view.mode {
            ViewMode::Single => label(rect.left_top(), &left),
            ViewMode::SideBySide => {
                let x = column_x(pixels[0] / 2);
                label(rect.left_top(), &left);
                label(egui::pos2(x, rect.top()), &right);
                painter.vline(
                    x,
                    rect.y_range(),
                    egui::Stroke::new(1.0, egui::Color32::BLACK),
                );
            }
            ViewMode::Wipe => {
                let x = column_x(wipe_divider(scene.view.wipe_position, pixels[0]));
                label(rect.left_top(), &left);
                painter.text(
                    egui::pos2(rect.right() - 8.0, rect.top() + 6.0),
                    egui::Align2::RIGHT_TOP,
                    &right.0,
                    font.clone(),
                    right.1,
                );
                painter.vline(
                    x,
                    rect.y_range(),
                    egui::Stroke::new(2.0, egui::Color32::WHITE),
                );
                painter.circle_filled(egui::pos2(x, rect.center().y), 6.0, egui::Color32::WHITE);
            }
            ViewMode::Difference => {
                // The f64 reference has the built-in models only: a model file's pair has no
                // figures.
                let stats = if custom_difference(scene) {
                    DifferenceFigures::None
                } else {
                    self.difference_stats(ui.ctx(), scene)
                        .map_or(DifferenceFigures::Computing, |(stats, current)| {
                            DifferenceFigures::Shown(stats, current)
                        })
                };
                paint_difference_legend(
                    &painter,
                    rect,
                    scene.view.difference_scale,
                    [&left.0, &right.0],
                    &stats,
                );
            }
        }
        if let Some(inspection) = &self.inspected {
            paint_inspected(&painter, rect, scene, pixels, inspection);
        }
    }

    fn ensure_target(&mut self, pixels: [u32; 2]) {
        if self.size() == pixels {
            return;
        }
        let target = RenderTarget::with_samples(
            &self.gpu.device,
            pixels[0],
            pixels[1],
            self.renderer.variant.msaa,
        );
        self.target = Some(target);
        self.rendered = None;
    }

    fn handle_input(&mut self, ui: &egui::Ui, response: &egui::Response, scene: &mut Scene) {
        if response.drag_started() && scene.view.mode == ViewMode::Wipe {
            // A drag that starts on the divider moves it instead of the camera.
            let divider_x = response.rect.left() + response.rect.width() * scene.view.wipe_position;
            // Where the button went down, not where the pointer is once it counts as a drag.
            self.dragging_divider = ui
                .input(|i| i.pointer.press_origin())
                .is_some_and(|p| (p.x - divider_x).abs() <= WIPE_GRAB_POINTS);
        }
        if self.dragging_divider {
            if let Some(p) = response.interact_pointer_pos() {
                let t = (p.x - response.rect.left()) / response.rect.width().max(1.0);
                scene.view.wipe_position = t.clamp(0.0, 1.0);
            }
            if response.drag_stopped() || !response.dragged() {
                self.dragging_divider = false;
            }
            return;
        }
        let camera = &mut scene.camera;
        if response.drag_started() {
            self.orbit_pivot = Some(camera_control::pivot(camera, scene.floor.height));
        }
        if response.dragged() {
            let pivot = *self
                .orbit_pivot
                .get_or_insert_with(|| camera_control::pivot(camera, scene.floor.height));
            let delta = response.drag_delta();
            camera_control::orbit(
                camera,
                pivot,
                delta.x * ORBIT_DEG_PER_POINT,
                -delta.y * ORBIT_DEG_PER_POINT,
            );
        }
        if response.drag_stopped() {
            self.orbit_pivot = None;
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                let pivot = camera_control::pivot(camera, scene.floor.height);
                camera_control::zoom(camera, pivot, scroll / 50.0);
            }
        }
        if ui.ctx().egui_wants_keyboard_input() {
            return;
        }
        let (forward, right, dt) = ui.input(|i| {
            // A key held with Ctrl, Cmd or Alt is a shortcut (Ctrl+S saves), not a camera move.
            let m = i.modifiers;
            let chord = m.ctrl || m.command || m.mac_cmd || m.alt;
            let axis = |plus: egui::Key, minus: egui::Key| {
                if chord {
                    return 0.0;
                }
                f32::from(u8::from(i.key_down(plus))) - f32::from(u8::from(i.key_down(minus)))
            };
            (
                axis(egui::Key::W, egui::Key::S),
                axis(egui::Key::D, egui::Key::A),
                i.stable_dt.min(0.1),
            )
        });
        if forward != 0.0 || right != 0.0 {
            camera_control::fly(camera, forward, right, 0.0, dt, FLY_SPEED);
            // Keep flying while the key is held, even without other events.
            ui.ctx().request_repaint();
        }
    }
}

/// What the difference legend says in numbers.
enum DifferenceFigures {
    /// A pair the f64 reference cannot compute (a model file's).
    None,
    /// The first figures are on their way.
    Computing,
    /// The last figures, and whether they are for the scene shown.
    Shown(DifferenceStats, bool),
}

/// Whether `scene` is a difference view of another pair than the built-in Phong | Blinn-Phong.
fn custom_difference(scene: &Scene) -> bool {
    scene.view.mode == ViewMode::Difference
        && scene.side_choices() != Model::ALL.map(ModelChoice::Builtin)
}

/// The difference view's colour legend, its scale, the pair (`names`, left − right) and, for
/// the built-in pair, the max |difference| in numbers.
fn paint_difference_legend(
    painter: &egui::Painter,
    rect: egui::Rect,
    scale: f32,
    names: [&str; 2],
    stats: &DifferenceFigures,
) {
    let bar = egui::Rect::from_min_size(
        egui::pos2(rect.left() + 12.0, rect.bottom() - 44.0),
        egui::vec2((rect.width() - 24.0).clamp(40.0, 260.0), 12.0),
    );
    let steps = 64;
    for i in 0..steps {
        let t0 = i as f32 / steps as f32;
        let t1 = (i + 1) as f32 / steps as f32;
        let d = f64::from(t0 + t1 - 1.0);
        let c = difference_color(d).map(|v| (v * 255.0).round() as u8);
        let cell = egui::Rect::from_min_max(
            egui::pos2(egui::lerp(bar.x_range(), t0), bar.top()),
            egui::pos2(egui::lerp(bar.x_range(), t1), bar.bottom()),
        );
        painter.rect_filled(cell, 0.0, egui::Color32::from_rgb(c[0], c[1], c[2]));
    }
    let font = egui::FontId::proportional(12.0);
    let white = egui::Color32::WHITE;
    painter.text(
        bar.left_bottom(),
        egui::Align2::LEFT_TOP,
        // A model file's names are long: the scale's ends name the sides, the title the pair.
        if matches!(stats, DifferenceFigures::None) {
            format!("−{scale} (right brighter)")
        } else {
            format!("−{scale} ({} brighter)", names[1])
        },
        font.clone(),
        white,
    );
    painter.text(
        bar.right_bottom(),
        egui::Align2::RIGHT_TOP,
        if matches!(stats, DifferenceFigures::None) {
            format!("+{scale} (left)")
        } else {
            format!("+{scale} ({})", names[0])
        },
        font.clone(),
        white,
    );
    painter.text(
        bar.left_top() - egui::vec2(0.0, 4.0),
        egui::Align2::LEFT_BOTTOM,
        match stats {
            DifferenceFigures::None => format!(
                "left − right: {} − {} (specular, GPU f32)",
                names[0], names[1]
            ),
            DifferenceFigures::Computing => {
                format!("{} − {} (specular): computing…", names[0], names[1])
            }
            DifferenceFigures::Shown(stats, current) => format!(
                "{} − {} (specular): max |Δ| = {:.4} at pixel ({}, {}), RMS {:.4}{}",
                names[0],
                names[1],
                stats.max_abs,
                stats.at[0],
                stats.at[1],
                stats.rms,
                if *current { "" } else { " (updating…)" }
            ),
        },
        font,
        white,
    );
}

/// The inspected point marked in each view of the image (side by side: in both halves, each its
/// own view, split as the renderer and [`pick`] split them), with the renderer's camera.
fn paint_inspected(
    painter: &egui::Painter,
    rect: egui::Rect,
    scene: &Scene,
    pixels: [u32; 2],
    inspection: &Inspection,
) {
    let [w, h] = pixels;
    let views: Vec<(u32, u32)> = if scene.view.mode == ViewMode::SideBySide {
        vec![(0, w / 2), (w / 2, w - w / 2)]
    } else {
        vec![(0, w)]
    };
    // Pixels to points: the image fills the rect.
    let scale = egui::vec2(rect.width() / w as f32, rect.height() / h as f32);
    let eye = scene.camera.position.as_dvec3();
    for (offset, width) in views {
        let to_screen = |p: DVec3| {
            project_to_pixel(scene, width, h, p).map(|[x, y]| {
                rect.min + egui::vec2((f64::from(offset) + x) as f32 * scale.x, y as f32 * scale.y)
            })
        };
        inspector::paint_in_viewport(painter, inspection, eye, to_screen);
    }
}

/// Where the view is this frame: its rectangle in points and its size in pixels.
struct ViewArea {
    rect: egui::Rect,
    pixels: [u32; 2],
}

/// The floor point under pixel coordinate `pixel` of a viewport of `size` pixels, with the same
/// camera math the renderer uses in each view mode (side by side: each half is its own view).
#[must_use]
pub fn pick(scene: &Scene, size: [u32; 2], pixel: [f64; 2]) -> Option<DVec3> {
    let [w, h] = size;
    if scene.view.mode == ViewMode::SideBySide {
        let left = w / 2;
        if pixel[0] < f64::from(left) {
            pick_floor(scene, left, h, pixel)
        } else {
            pick_floor(scene, w - left, h, [pixel[0] - f64::from(left), pixel[1]])
        }
    } else {
        pick_floor(scene, w, h, pixel)
    }
}
