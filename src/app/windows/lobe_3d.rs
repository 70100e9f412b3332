//! The "BRDF lobe 3D" window: for the light direction L at the inspected floor point (else at
//! the scene's mirror point, where the highlight is centred), each shown model's surface
//! r(ω) = f(L, ω) over the hemisphere, scaled to its largest value and coloured by value, with
//! the arrows of N, L and the mirror direction R; one view per side of the view (a pair side by
//! side), orbited together by a mouse drag. The values and the triangles are computed on a
//! background thread (a model file on the viewport's GPU) only when the lobes or L change; each
//! view is drawn by a [`LobeMeshRenderer`] on that GPU only when its mesh, the orbit or its
//! size changes, and copied back without waiting. Exports go where the plots' do, PNG and CSV.

use std::time::{Duration, Instant};

use eframe::egui;

use super::WindowEnv;
use crate::analysis::lobe_surface::{
    LobeLight, LobeSurface, lobe_caption, lobe_light, lobe_surface,
};
use crate::app::brdf_lobes::{LobeKey, ShownLobe, evaluate_lobes, side_lobes};
use crate::app::files::save_plot;
use crate::app::keyed_job::KeyedJob;
use crate::experiments::brdf_csv::lobe_csv;
use crate::experiments::lobe_view::{
    ARROW_LEGEND, LobeOrbit, LobePanel, largest_note, lobe_chart, lobe_mesh,
};
use crate::gpu::lobe_mesh::{LobeMesh, LobeMeshRenderer};
use crate::gpu::{GpuContext, Readback};

/// The file stem of the window's exports.
pub const LOBE_EXPORT: &str = "specular-lab-lobe-3d";
/// The window's title.
pub const LOBE_WINDOW: &str = "BRDF lobe 3D";
/// What the window says when the light is not above the floor.
pub const NO_LIGHT: &str = "the light is not above the floor: no lobe to show";
/// What a view's accessible label starts with; the lobe's title follows.
pub const LOBE_VIEW_PREFIX: &str = "3D view of ";
/// The side of one view, points.
const VIEW_SIDE: f32 = 300.0;
/// The width of the window's contents: two views side by side.
const WINDOW_WIDTH: f32 = 2.0 * (VIEW_SIDE + 8.0);

/// The window's own settings.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct LobeSettings {
    /// The camera round the lobes (one for both views of a pair).
    pub orbit: LobeOrbit,
}

/// What a lobe job's result depends on: the lobes and L's bits.
pub type LobeViewKey = (Vec<LobeKey>, [u64; 3]);

/// One side's lobe as the window shows it.
#[derive(Clone, Debug)]
pub struct ShownSurface {
    /// Its name: the lobe's name and source.
    pub title: String,
    /// What its values are (`f (1/sr)`, `specular factor`).
    pub value_name: &'static str,
    /// The colour of its title.
    pub color: egui::Color32,
    /// Its values over the hemisphere.
    pub surface: LobeSurface,
    /// Its triangles.
    pub mesh: LobeMesh,
}

/// A finished set of lobes and how long they took.
#[derive(Clone, Debug)]
pub struct LobeResult {
    /// One per side of the view.
    pub panels: Vec<ShownSurface>,
    /// The light they are for.
    pub light: LobeLight,
    /// The background job's time.
    pub took: Duration,
}

/// A lobe job's outcome.
pub type LobeOutcome = Result<LobeResult, String>;

/// What one frame of a view shows: the result's key, the orbit and the size in pixels.
type FrameKey = (LobeViewKey, LobeOrbit, [u32; 2]);

/// One view on the GPU: its renderer, the frame on its way back, the frame shown.
struct View {
    // The device it draws on: a view on a device since replaced (after a fault) is rebuilt.
    device: wgpu::Device,
    renderer: LobeMeshRenderer,
    // What the renderer holds and last drew: the result's key, the orbit and the size.
    uploaded: Option<LobeViewKey>,
    drawn: Option<FrameKey>,
    // The copy of the last frame drawn, until it is back.
    readback: Option<(Readback, FrameKey)>,
    // The frame shown, and what it shows.
    shown: Option<(egui::TextureHandle, image::RgbaImage, FrameKey)>,
}

/// The window's state.
#[derive(Default)]
pub struct Lobe3dWindow {
    /// Whether the window is shown.
    pub open: bool,
    /// The orbit.
    pub settings: LobeSettings,
    job: KeyedJob<LobeViewKey, LobeOutcome>,
    views: Vec<View>,
}

/// The surfaces of `lobes` for `light`, and their meshes.
fn compute(gpu: Option<&GpuContext>, lobes: &[ShownLobe], light: LobeLight) -> LobeOutcome {
    let start = Instant::now();
    let panels = evaluate_lobes(gpu, lobes, |lobe| {
        Ok((
            lobe_surface(lobe, light.l)?,
            format!("{} ({})", lobe.name(), lobe.source()),
            lobe.value_name(),
        ))
    })?
    .into_iter()
    .zip(lobes)
    .map(|((surface, title, value_name), shown)| ShownSurface {
        title,
        value_name,
        color: shown.color,
        mesh: lobe_mesh(&surface),
        surface,
    })
    .collect();
    Ok(LobeResult {
        panels,
        light,
        took: start.elapsed(),
    })
}

impl Lobe3dWindow {
    /// The last finished result, if any.
    #[must_use]
    pub fn result(&self) -> Option<&LobeOutcome> {
        self.job.result()
    }

    /// The key of the last finished result, if any.
    #[must_use]
    pub fn result_key(&self) -> Option<&LobeViewKey> {
        self.job.result_key()
    }

    /// Whether lobes are being computed.
    #[must_use]
    pub fn is_running(&self) -> bool {
        self.job.is_running()
    }

    /// How many lobe jobs ran so far.
    #[must_use]
    pub fn runs(&self) -> u64 {
        self.job.runs()
    }

    /// The frames shown, one per view, when every view shows the last result at the current
    /// orbit.
    #[must_use]
    pub fn frames(&self) -> Option<Vec<&image::RgbaImage>> {
        let key = self.job.result_key()?;
        let count = self
            .job
            .result()
            .and_then(|r| r.as_ref().ok())
            .map(|r| r.panels.len())?;
        let frames: Vec<&image::RgbaImage> = self
            .views
            .iter()
            .filter_map(|v| v.shown.as_ref())
            .filter(|(_, _, (k, orbit, _))| k == key && *orbit == self.settings.orbit)
            .map(|(_, image, _)| image)
            .collect();
        (count > 0 && frames.len() == count && self.views.len() == count).then_some(frames)
    }

    /// Shows the window if open, starting a job when the lobes or the light changed; returns
    /// what an export said.
    pub fn show(&mut self, ui: &egui::Ui, env: &WindowEnv<'_>) -> Option<String> {
        if !self.open {
            return None;
        }
        let ctx = ui.ctx().clone();
        let light = lobe_light(env.scene, env.inspection.as_ref());
        let lobes = side_lobes(env.scene, env.resolved);
        if let Some(light) = light {
            let key: LobeViewKey = (
                lobes.iter().map(ShownLobe::key).collect(),
                light.l.to_array().map(f64::to_bits),
            );
            if self.job.wants(&key) {
                let gpu = env.gpu.cloned();
                self.job
                    .start(&ctx, key, move |_| compute(gpu.as_ref(), &lobes, light));
            }
        }
        let mut open = self.open;
        let mut said = None;
        egui::Window::new(LOBE_WINDOW)
            .open(&mut open)
            .default_pos(env.viewport_rect.map_or(egui::pos2(360.0, 120.0), |r| {
                r.left_top() + egui::vec2(8.0, 88.0)
            }))
            .resizable(false)
            .show(&ctx, |ui| {
                // One width whatever is running or shown, the caption wrapped to it.
                ui.set_width(WINDOW_WIDTH);
                match light {
                    None => {
                        ui.label(NO_LIGHT);
                    }
                    Some(light) => {
                        ui.label(lobe_caption(&light));
                        ui.label(ARROW_LEGEND);
                        said = self.controls(ui, env);
                        self.views(ui, env.gpu);
                    }
                }
            });
        self.open = open;
        said
    }

    /// The spinner and the export; returns what an export said.
    fn controls(&self, ui: &mut egui::Ui, env: &WindowEnv<'_>) -> Option<String> {
        let mut said = None;
        ui.horizontal(|ui| {
            if self.job.is_running() {
                ui.spinner();
            }
            let result = self.job.result().and_then(|r| r.as_ref().ok());
            let frames = self.frames();
            if ui
                .add_enabled(
                    result.is_some() && frames.is_some(),
                    egui::Button::new("Export PNG + CSV"),
                )
                .clicked()
                && let (Some(result), Some(frames)) = (result, frames)
            {
                said = Some(match export(env, result, &frames) {
                    Ok((png, csv)) => format!("saved {} and {}", png.display(), csv.display()),
                    Err(e) => format!("lobe export failed: {e:#}"),
                });
            }
        });
        said
    }

    /// Each side's view with its name over it; a drag on either orbits both.
    fn views(&mut self, ui: &mut egui::Ui, gpu: Option<&GpuContext>) {
        let Some(outcome) = self.job.result() else {
            ui.horizontal(|ui| {
                ui.spinner();
                ui.label("computing the lobe…");
            });
            return;
        };
        let result = match outcome {
            // Borrowed, not copied: the meshes are large, and the views below are another field.
            Ok(result) => result,
            Err(e) => {
                ui.colored_label(egui::Color32::LIGHT_RED, e);
                return;
            }
        };
        let Some(gpu) = gpu else {
            ui.label("no GPU to draw the lobe on");
            return;
        };
        let Some(key) = self.job.result_key() else {
            return;
        };
        self.views.retain(|v| v.device == gpu.device);
        self.views.truncate(result.panels.len());
        while self.views.len() < result.panels.len() {
            self.views.push(View {
                device: gpu.device.clone(),
                renderer: LobeMeshRenderer::new(gpu, 1, 1),
                uploaded: None,
                drawn: None,
                readback: None,
                shown: None,
            });
        }
        // The copies come back on a poll; this one returns at once.
        let _ = gpu.device.poll(wgpu::PollType::Poll);
        let ppp = ui.ctx().pixels_per_point();
        let pixels = [((VIEW_SIDE * ppp).round() as u32).max(1); 2];
        let mut orbit = self.settings.orbit;
        ui.horizontal(|ui| {
            for (panel, view) in result.panels.iter().zip(&mut self.views) {
                ui.vertical(|ui| {
                    ui.colored_label(
                        panel.color,
                        format!(
                            "{}, {}",
                            panel.title,
                            largest_note(&panel.surface, panel.value_name)
                        ),
                    );
                    let (rect, response) = ui
                        .allocate_exact_size(egui::vec2(VIEW_SIDE, VIEW_SIDE), egui::Sense::drag());
                    response.widget_info(|| {
                        egui::WidgetInfo::labeled(
                            egui::Role::Image,
                            true,
                            format!("{LOBE_VIEW_PREFIX}{}", panel.title),
                        )
                    });
                    if response.dragged() {
                        let d = response.drag_delta();
                        orbit = orbit.dragged([d.x, d.y]);
                    }
                    view.draw(ui.ctx(), gpu, panel, (key.clone(), orbit, pixels));
                    match &view.shown {
                        Some((texture, _, _)) => {
                            let uv = egui::Rect::from_min_max(
                                egui::pos2(0.0, 0.0),
                                egui::pos2(1.0, 1.0),
                            );
                            ui.painter()
                                .image(texture.id(), rect, uv, egui::Color32::WHITE);
                        }
                        None => {
                            ui.painter()
                                .rect_filled(rect, 0.0, egui::Color32::from_gray(30));
                        }
                    }
                });
            }
        });
        self.settings.orbit = orbit;
        ui.weak(format!(
            "computed in {:.2} s; drag a view to orbit",
            result.took.as_secs_f64()
        ));
    }
}

impl View {
    /// Takes a frame that came back, and draws `panel` again when the mesh, the orbit or the
    /// size (in `wanted`) changed and no copy is still on its way. Never waits.
    fn draw(
        &mut self,
        ctx: &egui::Context,
        gpu: &GpuContext,
        panel: &ShownSurface,
        wanted: FrameKey,
    ) {
        if let Some((readback, _)) = &self.readback
            && let Some(taken) = readback.try_take()
            && let Some((_, what)) = self.readback.take()
        {
            match taken {
                Ok(image) => {
                    let size = [image.width() as usize, image.height() as usize];
                    let frame = egui::ColorImage::from_rgba_unmultiplied(size, image.as_raw());
                    let options = egui::TextureOptions::LINEAR;
                    let texture = match self.shown.take() {
                        Some((mut texture, _, _)) => {
                            texture.set(frame, options);
                            texture
                        }
                        None => ctx.load_texture("brdf lobe 3d", frame, options),
                    };
                    self.shown = Some((texture, image, what));
                }
                Err(e) => log::warn!("lobe view frame lost: {e}"),
            }
        }
        if self.readback.is_none() && self.drawn.as_ref() != Some(&wanted) {
            let (key, orbit, [w, h]) = &wanted;
            if self.uploaded.as_ref() != Some(key) {
                self.renderer.update(gpu, &panel.mesh);
                self.uploaded = Some(key.clone());
            }
            self.renderer.resize(gpu, *w, *h);
            let aspect = *w as f32 / (*h).max(1) as f32;
            self.renderer
                .render(gpu, orbit.view_proj(aspect), orbit.eye());
            self.readback = Some((self.renderer.target().start_readback(gpu), wanted.clone()));
            self.drawn = Some(wanted);
        }
        if self.readback.is_some() {
            ctx.request_repaint_after(Duration::from_millis(5));
        }
    }
}

/// The views as one labelled PNG and the values as one CSV, under new names in the working
/// folder.
fn export(
    env: &WindowEnv<'_>,
    result: &LobeResult,
    frames: &[&image::RgbaImage],
) -> anyhow::Result<(std::path::PathBuf, std::path::PathBuf)> {
    let notes: Vec<String> = result
        .panels
        .iter()
        .map(|p| largest_note(&p.surface, p.value_name))
        .collect();
    let panels: Vec<LobePanel<'_>> = result
        .panels
        .iter()
        .zip(frames)
        .zip(&notes)
        .map(|((p, image), note)| LobePanel {
            image,
            title: &p.title,
            note,
            colour: [p.color.r(), p.color.g(), p.color.b()],
        })
        .collect();
    let title: Vec<&str> = result.panels.iter().map(|p| p.title.as_str()).collect();
    let image = lobe_chart(&panels, &title.join(" | "), &lobe_caption(&result.light))?;
    let columns: Vec<(&str, &LobeSurface)> = if let [only] = result.panels.as_slice() {
        vec![("value", &only.surface)]
    } else {
        result
            .panels
            .iter()
            .map(|p| (p.title.as_str(), &p.surface))
            .collect()
    };
    save_plot(
        env.folder,
        LOBE_EXPORT,
        &image,
        &lobe_csv(&columns),
        env.scene,
    )
}
