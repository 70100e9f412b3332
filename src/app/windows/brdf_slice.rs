//! The "BRDF slice" window: f(θh, θd) at one φd (90° unless chosen) of each side the view shows
//! as a false-colour image with its colour bar (`experiments::slice_chart`'s colour map), a pair
//! with its signed difference (left − right) in the difference view's heat map, the inspected
//! floor point marked at its own (θh, θd), and the hovered sample's values. The slices are
//! computed on a background thread (a model file on the viewport's GPU), only when their
//! inputs' key changes; exports go where the plots' do, as PNG and CSV.

use std::time::{Duration, Instant};

use eframe::egui;
use egui_plot::{Plot, PlotImage, PlotPoint, Points};

use super::WindowEnv;
use crate::analysis::half_diff::half_diff;
use crate::analysis::inspector::Inspection;
use crate::analysis::lobe_surface::floor_to_z_up;
use crate::analysis::slice::{
    DEFAULT_PHI_D_DEG, DIFFERENCE_TITLE, DIFFERENCE_VALUE_NAME, MIN_SLICE_SAMPLES, Slice, slice,
    slice_caption, slice_difference,
};
use crate::app::brdf_lobes::{LobeKey, ShownLobe, evaluate_lobes, side_lobes};
use crate::app::files::save_plot;
use crate::app::keyed_job::KeyedJob;
use crate::experiments::brdf_csv::slice_csv;
use crate::experiments::slice_chart::{ColourScale, SlicePanel, slice_chart};

/// The file stem of the window's exports.
pub const SLICE_EXPORT: &str = "specular-lab-slice";
/// The most samples per axis the window offers.
pub const MAX_WINDOW_SAMPLES: usize = 1024;
/// The size of one exported panel, pixels.
const EXPORT_PANEL: (u32, u32) = (760, 640);
/// The side of a shown panel's image, points.
const PANEL_SIDE: f32 = 260.0;

/// The window's own settings.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct SliceSettings {
    /// φd, degrees in [0, 360].
    pub phi_d_deg: f64,
    /// Samples along each axis.
    pub samples: usize,
    /// Colours on a log scale (the difference stays linear: it is signed).
    pub log: bool,
}

impl Default for SliceSettings {
    fn default() -> Self {
        Self {
            phi_d_deg: DEFAULT_PHI_D_DEG,
            samples: MIN_SLICE_SAMPLES,
            log: false,
        }
    }
}

/// What a slice job's result depends on: the lobes, φd's bits, the samples.
pub type SliceKey = (Vec<LobeKey>, u64, usize);

/// One panel's slice as the window shows it.
#[derive(Clone, Debug)]
pub struct ShownSlice {
    /// Its name: the lobe's name and source, or `difference: left − right`.
    pub title: String,
    /// What its values are (`f (1/sr)`, `specular factor`, `left − right`).
    pub value_name: &'static str,
    /// The colour of its title.
    pub color: egui::Color32,
    /// The values.
    pub slice: Slice,
    /// Whether it is the signed difference.
    pub difference: bool,
}

/// A finished set of slices and how long they took.
#[derive(Clone, Debug)]
pub struct SliceResult {
    /// One panel per side, then the difference of a pair.
    pub panels: Vec<ShownSlice>,
    /// The background job's time.
    pub took: Duration,
}

/// A slice job's outcome.
pub type SliceOutcome = Result<SliceResult, String>;

/// The window's state.
#[derive(Default)]
pub struct BrdfSliceWindow {
    /// Whether the window is shown.
    pub open: bool,
    /// φd, samples, log.
    pub settings: SliceSettings,
    job: KeyedJob<SliceKey, SliceOutcome>,
    /// The panels' textures, for the result key and the log flag they were painted for.
    textures: Option<(SliceKey, bool, Vec<egui::TextureHandle>)>,
    /// The (θh, θd) under the pointer, degrees.
    hovered: Option<[f64; 2]>,
}

/// The id of panel `index`'s plot (its memory holds the plot's frame, for tests).
#[must_use]
pub fn slice_plot_id(index: usize) -> egui::Id {
    egui::Id::unique("brdf slice").with(index)
}

/// The slices of `lobes` on the grid `settings` names, and a pair's difference.
fn compute(
    gpu: Option<&crate::gpu::GpuContext>,
    lobes: &[ShownLobe],
    settings: &SliceSettings,
) -> SliceOutcome {
    let start = Instant::now();
    let mut panels = evaluate_lobes(gpu, lobes, |lobe| {
        Ok((
            slice(lobe, settings.samples, settings.phi_d_deg)?,
            format!("{} ({})", lobe.name(), lobe.source()),
            lobe.value_name(),
        ))
    })?
    .into_iter()
    .zip(lobes)
    .map(|((slice, title, value_name), shown)| ShownSlice {
        title,
        value_name,
        color: shown.color,
        slice,
        difference: false,
    })
    .collect::<Vec<_>>();
    if let [a, b] = panels.as_slice() {
        let slice = slice_difference(&a.slice, &b.slice).map_err(|e| e.to_string())?;
        panels.push(ShownSlice {
            title: DIFFERENCE_TITLE.to_owned(),
            value_name: DIFFERENCE_VALUE_NAME,
            color: egui::Color32::LIGHT_GRAY,
            slice,
            difference: true,
        });
    }
    Ok(SliceResult {
        panels,
        took: start.elapsed(),
    })
}

/// A panel's colour scale: the difference's signed one, or the slice's own (log when asked).
fn scale_of(panel: &ShownSlice, log: bool) -> ColourScale {
    if panel.difference {
        ColourScale::difference(&panel.slice)
    } else {
        ColourScale::of(&panel.slice, log)
    }
}

/// The slice as an egui image, θd = 90° at the top.
fn slice_image(slice: &Slice, scale: ColourScale) -> egui::ColorImage {
    let n = slice.samples;
    let pixels = (0..n)
        .flat_map(|y| (0..n).map(move |x| (x, n - 1 - y)))
        .map(|(h, d)| {
            let [r, g, b] = scale.rgb(slice.value(h, d));
            egui::Color32::from_rgb(r, g, b)
        })
        .collect();
    egui::ColorImage::new([n, n], pixels)
}

/// The colour bar as an egui image, 1 × 256, the top of the scale at the top.
fn bar_image(scale: ColourScale) -> egui::ColorImage {
    const STEPS: usize = 256;
    let pixels = (0..STEPS)
        .map(|i| {
            let [r, g, b] = scale.bar_rgb(1.0 - i as f64 / (STEPS - 1) as f64);
            egui::Color32::from_rgb(r, g, b)
        })
        .collect();
    egui::ColorImage::new([1, STEPS], pixels)
}

/// The inspected point's (θh, θd) in degrees, when both L and V are above the floor.
#[must_use]
pub fn inspected_angles(inspection: &Inspection) -> Option<[f64; 2]> {
    let (l, v) = (floor_to_z_up(inspection.l), floor_to_z_up(inspection.v));
    if l.z <= 0.0 || v.z <= 0.0 {
        return None;
    }
    let angles = half_diff(l, v)?;
    Some([angles.theta_h.to_degrees(), angles.theta_d.to_degrees()])
}

/// The readout of the samples at (θh, θd): the angles and every panel's value there.
#[must_use]
pub fn readout(panels: &[ShownSlice], [theta_h, theta_d]: [f64; 2]) -> String {
    let values: Vec<String> = panels
        .iter()
        .map(|p| {
            let n = p.slice.samples;
            let cell = |deg: f64| ((deg / 90.0 * n as f64).floor().max(0.0) as usize).min(n - 1);
            format!(
                "{} {:.4e}",
                p.title,
                p.slice.value(cell(theta_h), cell(theta_d))
            )
        })
        .collect();
    format!("θh {theta_h:.1}°, θd {theta_d:.1}°: {}", values.join(" · "))
}

impl BrdfSliceWindow {
    /// The last finished result, if any.
    #[must_use]
    pub fn result(&self) -> Option<&SliceOutcome> {
        self.job.result()
    }

    /// The key of the last finished result, if any.
    #[must_use]
    pub fn result_key(&self) -> Option<&SliceKey> {
        self.job.result_key()
    }

    /// Whether slices are being computed.
    #[must_use]
    pub fn is_running(&self) -> bool {
        self.job.is_running()
    }

    /// How many slice jobs ran so far.
    #[must_use]
    pub fn runs(&self) -> u64 {
        self.job.runs()
    }

    /// Shows the window if open, starting a job when its inputs changed; returns what an
    /// export said.
    pub fn show(&mut self, ui: &egui::Ui, env: &WindowEnv<'_>) -> Option<String> {
        if !self.open {
            return None;
        }
        let ctx = ui.ctx().clone();
        let lobes = side_lobes(env.scene, env.resolved);
        let key: SliceKey = (
            lobes.iter().map(ShownLobe::key).collect(),
            self.settings.phi_d_deg.to_bits(),
            self.settings.samples,
        );
        if self.job.wants(&key) {
            let gpu = env.gpu.cloned();
            let settings = self.settings.clone();
            self.job
                .start(&ctx, key, move |_| compute(gpu.as_ref(), &lobes, &settings));
        }
        let inspected = env.inspection.as_ref().and_then(inspected_angles);
        let mut open = self.open;
        let mut said = None;
        egui::Window::new("BRDF slice")
            .open(&mut open)
            .default_pos(env.viewport_rect.map_or(egui::pos2(360.0, 40.0), |r| {
                r.left_top() + egui::vec2(8.0, 8.0)
            }))
            .show(&ctx, |ui| {
                ui.label(slice_caption(self.settings.phi_d_deg));
                said = self.controls(ui, env);
                self.panels(ui, inspected);
            });
        self.open = open;
        said
    }

    /// φd, samples, log, export; returns what an export said.
    fn controls(&mut self, ui: &mut egui::Ui, env: &WindowEnv<'_>) -> Option<String> {
        let mut said = None;
        ui.horizontal(|ui| {
            ui.add(
                egui::DragValue::new(&mut self.settings.phi_d_deg)
                    .range(0.0..=360.0)
                    .speed(1.0)
                    .prefix("φd ")
                    .suffix("°"),
            );
            ui.add(
                egui::DragValue::new(&mut self.settings.samples)
                    .range(MIN_SLICE_SAMPLES..=MAX_WINDOW_SAMPLES)
                    .speed(4.0)
                    .suffix(" samples per axis"),
            );
            ui.checkbox(&mut self.settings.log, "log colours");
            if self.job.is_running() {
                ui.spinner();
            }
            let result = self.job.result().and_then(|r| r.as_ref().ok());
            if ui
                .add_enabled(result.is_some(), egui::Button::new("Export PNG + CSV"))
                .clicked()
                && let Some(result) = result
            {
                said = Some(match export(env, result, self.settings.log) {
                    Ok((png, csv)) => format!("saved {} and {}", png.display(), csv.display()),
                    Err(e) => format!("slice export failed: {e:#}"),
                });
            }
        });
        said
    }

    /// Each panel with its colour bar, then the hovered samples' readout.
    fn panels(&mut self, ui: &mut egui::Ui, inspected: Option<[f64; 2]>) {
        let Some(outcome) = self.job.result() else {
            ui.horizontal(|ui| {
                ui.spinner();
                ui.label("computing the slice…");
            });
            return;
        };
        let result = match outcome {
            Ok(result) => result.clone(),
            Err(e) => {
                ui.colored_label(egui::Color32::LIGHT_RED, e);
                return;
            }
        };
        let key = self.job.result_key().cloned();
        let log = self.settings.log;
        let stale = self
            .textures
            .as_ref()
            .is_none_or(|(k, l, _)| Some(k) != key.as_ref() || *l != log);
        if stale && let Some(key) = key {
            let textures = result
                .panels
                .iter()
                .enumerate()
                .flat_map(|(i, panel)| {
                    let scale = scale_of(panel, log);
                    let options = egui::TextureOptions::NEAREST;
                    [
                        ui.ctx().load_texture(
                            format!("brdf slice {i}"),
                            slice_image(&panel.slice, scale),
                            options,
                        ),
                        ui.ctx().load_texture(
                            format!("brdf slice bar {i}"),
                            bar_image(scale),
                            egui::TextureOptions::LINEAR,
                        ),
                    ]
                })
                .collect();
            self.textures = Some((key, log, textures));
        }
        let Some((_, _, textures)) = &self.textures else {
            return;
        };
        let mut hovered = None;
        ui.horizontal(|ui| {
            for (i, (panel, pair)) in result.panels.iter().zip(textures.chunks(2)).enumerate() {
                let [image, bar] = pair else { continue };
                ui.vertical(|ui| {
                    ui.colored_label(panel.color, &panel.title);
                    ui.horizontal(|ui| {
                        if let Some(at) = slice_plot(ui, i, image, inspected) {
                            hovered = Some(at);
                        }
                        colour_bar(ui, i, bar, scale_of(panel, log), panel.value_name);
                    });
                });
            }
        });
        if hovered.is_some() {
            self.hovered = hovered;
        }
        match self.hovered {
            Some(at) => ui.label(readout(&result.panels, at)),
            None => ui.label("hover a slice to read θh, θd and the values there"),
        };
        if let Some([h, d]) = inspected {
            ui.label(format!(
                "white diamond: the inspected floor point, θh {h:.1}°, θd {d:.1}° (at its own φd)"
            ));
        }
        ui.weak(format!("computed in {:.2} s", result.took.as_secs_f64()));
    }
}

/// A plot `width` wide and a panel high that keeps its bounds: a map of fixed axes, no grid,
/// nothing to drag or zoom.
fn fixed_plot<'a>(id_salt: impl egui::AsIdSalt, width: f32) -> Plot<'a> {
    Plot::new(id_salt)
        .width(width)
        .height(PANEL_SIDE)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .show_grid(false)
}

/// One panel's image over θh × θd with the inspected point; returns the hovered (θh, θd).
fn slice_plot(
    ui: &mut egui::Ui,
    index: usize,
    image: &egui::TextureHandle,
    inspected: Option<[f64; 2]>,
) -> Option<[f64; 2]> {
    fixed_plot(("brdf slice", index), PANEL_SIDE)
        .id(slice_plot_id(index))
        .data_aspect(1.0)
        .include_x(0.0)
        .include_x(90.0)
        .include_y(0.0)
        .include_y(90.0)
        .x_axis_label("θh (degrees)")
        // egui_plot's own spacing labels only 0 over a 90° axis this narrow.
        .x_grid_spacer(egui_plot::uniform_grid_spacer(|_| [10.0, 30.0, 90.0]))
        .y_axis_label("θd (degrees)")
        .label_formatter(|hover| {
            let (egui_plot::HoverPosition::NearDataPoint { position, .. }
            | egui_plot::HoverPosition::Elsewhere { position }) = hover;
            Some(format!("θh {:.1}°\nθd {:.1}°", position.x, position.y))
        })
        .show(ui, |plot| {
            plot.image(PlotImage::new(
                "slice",
                image.id(),
                PlotPoint::new(45.0, 45.0),
                [90.0, 90.0],
            ));
            if let Some([h, d]) = inspected {
                plot.points(
                    Points::new("inspected point", vec![[h, d]])
                        .color(egui::Color32::WHITE)
                        .radius(5.0)
                        .shape(egui_plot::MarkerShape::Diamond),
                );
            }
            let inside = |p: &PlotPoint| (0.0..=90.0).contains(&p.x) && (0.0..=90.0).contains(&p.y);
            plot.pointer_coordinate()
                .filter(|p| plot.response().hovered() && inside(p))
                .map(|p| [p.x, p.y])
        })
        .inner
}

/// The colour bar of `scale`, its axis labelled as the PNG's.
fn colour_bar(
    ui: &mut egui::Ui,
    index: usize,
    bar: &egui::TextureHandle,
    scale: ColourScale,
    value_name: &str,
) {
    let (lo, hi) = scale.axis();
    fixed_plot(("brdf slice bar", index), 72.0)
        .show_x(false)
        .show_y(false)
        .show_axes([false, true])
        .include_x(0.0)
        .include_x(1.0)
        .include_y(lo)
        .include_y(hi)
        .y_axis_label(value_name)
        .y_axis_formatter(move |mark, _| scale.label(mark.value))
        .show(ui, |plot| {
            plot.image(PlotImage::new(
                "colour bar",
                bar.id(),
                PlotPoint::new(0.5, f64::midpoint(lo, hi)),
                [1.0, (hi - lo) as f32],
            ));
        });
}

/// The panels as one PNG chart and one CSV, under new names in the working folder.
fn export(
    env: &WindowEnv<'_>,
    result: &SliceResult,
    log: bool,
) -> anyhow::Result<(std::path::PathBuf, std::path::PathBuf)> {
    let panels: Vec<SlicePanel<'_>> = result
        .panels
        .iter()
        .map(|p| SlicePanel {
            slice: &p.slice,
            title: &p.title,
            value_name: p.value_name,
            scale: scale_of(p, log),
        })
        .collect();
    let title: Vec<&str> = result
        .panels
        .iter()
        .filter(|p| !p.difference)
        .map(|p| p.title.as_str())
        .collect();
    let count = u32::try_from(panels.len()).unwrap_or(1).max(1);
    let image = slice_chart(
        &panels,
        &title.join(" | "),
        (EXPORT_PANEL.0 * count, EXPORT_PANEL.1),
    )?;
    let columns: Vec<(&str, &Slice)> = if let [only] = result.panels.as_slice() {
        vec![("value", &only.slice)]
    } else {
        result
            .panels
            .iter()
            .map(|p| (p.title.as_str(), &p.slice))
            .collect()
    };
    save_plot(
        env.folder,
        SLICE_EXPORT,
        &image,
        &slice_csv(&columns),
        env.scene,
    )
}
