//! The viewport: the floor rendered by [`FloorRenderer`] into an offscreen target at the panel's
//! pixel size, shown as a native egui texture, with orbit, zoom and WASD camera controls.

use std::sync::Arc;
use std::time::Instant;

use eframe::egui;
use eframe::egui_wgpu;

use crate::camera_control;
use crate::gpu::{FloorRenderer, GpuContext, RenderError, RenderTarget};
use crate::scene::Scene;

/// Degrees of orbit per point of mouse drag.
const ORBIT_DEG_PER_POINT: f32 = 0.3;
/// The chapter's camera speed, units per second.
const FLY_SPEED: f32 = 2.5;

/// Owns the renderer and target of the live view.
pub struct Viewport {
    gpu: GpuContext,
    egui_renderer: Arc<egui::mutex::RwLock<egui_wgpu::Renderer>>,
    renderer: FloorRenderer,
    target: Option<RenderTarget>,
    texture: Option<egui::TextureId>,
    rendered: Option<(Scene, [u32; 2])>,
    renders: u64,
    last_render_ms: f64,
    orbit_pivot: Option<glam::Vec3>,
}

impl Viewport {
    /// A viewport on eframe's device.
    #[must_use]
    pub fn new(
        gpu: GpuContext,
        egui_renderer: Arc<egui::mutex::RwLock<egui_wgpu::Renderer>>,
    ) -> Self {
        Self {
            renderer: FloorRenderer::new(&gpu),
            gpu,
            egui_renderer,
            target: None,
            texture: None,
            rendered: None,
            renders: 0,
            last_render_ms: 0.0,
            orbit_pivot: None,
        }
    }

    /// How many times the floor has been rendered (it renders only when something changed).
    #[must_use]
    pub fn render_count(&self) -> u64 {
        self.renders
    }

    /// CPU time of the last render call (encode and submit), in milliseconds.
    #[must_use]
    pub fn last_render_ms(&self) -> f64 {
        self.last_render_ms
    }

    /// The target size in pixels.
    #[must_use]
    pub fn size(&self) -> [u32; 2] {
        self.target
            .as_ref()
            .map_or([0, 0], |t| [t.width(), t.height()])
    }

    /// The GPU the viewport renders on.
    #[must_use]
    pub fn gpu(&self) -> &GpuContext {
        &self.gpu
    }

    /// Reads the last rendered frame back, exactly as shown.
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

    /// Shows the viewport in the rest of `ui`, applies camera input to `scene`, and re-renders
    /// if the scene or the size changed.
    ///
    /// # Errors
    /// [`RenderError`] when the scene's texture cannot be used.
    pub fn show(&mut self, ui: &mut egui::Ui, scene: &mut Scene) -> Result<(), RenderError> {
        let size = ui.available_size().max(egui::vec2(1.0, 1.0));
        let ppp = ui.ctx().pixels_per_point();
        let pixels = [
            ((size.x * ppp).round() as u32).max(1),
            ((size.y * ppp).round() as u32).max(1),
        ];
        let (rect, response) = ui.allocate_exact_size(size, egui::Sense::click_and_drag());
        self.handle_input(ui, &response, scene);
        self.ensure_target(pixels);
        let key = (scene.clone(), pixels);
        let mut result = Ok(());
        if self.rendered.as_ref() != Some(&key) {
            if let Some(target) = &self.target {
                let start = Instant::now();
                result = self.renderer.render(&self.gpu, scene, target).map(|_| ());
                self.last_render_ms = start.elapsed().as_secs_f64() * 1000.0;
                self.renders += 1;
            }
            self.rendered = Some(key);
        }
        if let Some(texture) = self.texture {
            let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
            ui.painter().image(texture, rect, uv, egui::Color32::WHITE);
        }
        result
    }

    fn ensure_target(&mut self, pixels: [u32; 2]) {
        if self.size() == pixels {
            return;
        }
        let target = RenderTarget::new(&self.gpu.device, pixels[0], pixels[1]);
        let mut egui_renderer = self.egui_renderer.write();
        match self.texture {
            Some(id) => egui_renderer.update_egui_texture_from_wgpu_texture(
                &self.gpu.device,
                &target.color_view,
                wgpu::FilterMode::Nearest,
                id,
            ),
            None => {
                self.texture = Some(egui_renderer.register_native_texture(
                    &self.gpu.device,
                    &target.color_view,
                    wgpu::FilterMode::Nearest,
                ));
            }
        }
        self.target = Some(target);
        self.rendered = None;
    }

    fn handle_input(&mut self, ui: &egui::Ui, response: &egui::Response, scene: &mut Scene) {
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
            let axis = |plus: egui::Key, minus: egui::Key| {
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
