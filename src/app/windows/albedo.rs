//! The "Albedo" window: the directional albedo of each model the view shows against the light's
//! angle of incidence, 0° to 89° (`experiments::albedo_curve`, the model check's cubature: f64
//! for a built-in model, the viewport's GPU for a model file), with the line at 1; a lobe that
//! is a bare specular factor is labelled "factor taken as a BRDF". Computed on a background
//! thread only when the lobes' key changes; exported as PNG and CSV where the plots' exports go.

use std::time::{Duration, Instant};

use eframe::egui;
use egui_plot::{HLine, Line, Plot, PlotPoints};

use super::WindowEnv;
use crate::app::brdf_lobes::{LobeKey, ShownLobe, distinct_lobes, evaluate_lobes};
use crate::app::files::save_plot;
use crate::app::keyed_job::KeyedJob;
use crate::app::plot_legend::{LegendEntry, legend_row};
use crate::experiments::albedo_chart::albedo_chart;
use crate::experiments::albedo_curve::{
    ALBEDO_CAPTION, AlbedoCurve, albedo_curve, curve_incidences,
};
use crate::experiments::brdf_csv::albedo_csv;

/// The file stem of the window's exports.
pub const ALBEDO_EXPORT: &str = "specular-lab-albedo";
/// The id of the window's plot.
pub const ALBEDO_PLOT: &str = "albedo against incidence";
/// The step between incidences, degrees.
const STEP_DEG: f64 = 1.0;
/// The exported chart's size, pixels.
const EXPORT_SIZE: (u32, u32) = (800, 520);
/// The line at 1, as the legend names it.
const ALL_RETURNED: &str = "1: all the energy returned";

/// One lobe's curve as the window shows it.
#[derive(Clone, Debug)]
pub struct ShownCurve {
    /// The curve; its label names the lobe (and "factor taken as a BRDF" where so).
    pub curve: AlbedoCurve,
    /// Where its values come from: `f64 mirror` or `GPU f32`.
    pub source: &'static str,
    /// Its colour.
    pub color: egui::Color32,
}

impl ShownCurve {
    /// Its name in the legend: the label and the source.
    #[must_use]
    pub fn name(&self) -> String {
        format!("{} ({})", self.curve.label, self.source)
    }
}

/// A finished set of curves and how long they took.
#[derive(Clone, Debug)]
pub struct AlbedoResult {
    /// One curve per distinct shown lobe.
    pub curves: Vec<ShownCurve>,
    /// The background job's time.
    pub took: Duration,
}

/// An albedo job's outcome.
pub type AlbedoOutcome = Result<AlbedoResult, String>;

/// The window's state.
#[derive(Default)]
pub struct AlbedoWindow {
    /// Whether the window is shown.
    pub open: bool,
    job: KeyedJob<Vec<LobeKey>, AlbedoOutcome>,
}

fn compute(gpu: Option<&crate::gpu::GpuContext>, lobes: &[ShownLobe]) -> AlbedoOutcome {
    let start = Instant::now();
    let incidences = curve_incidences(STEP_DEG);
    let curves = evaluate_lobes(gpu, lobes, |lobe| {
        Ok((albedo_curve(lobe, &incidences)?, lobe.source()))
    })?
    .into_iter()
    .zip(lobes)
    .map(|((curve, source), shown)| ShownCurve {
        curve,
        source,
        color: shown.color,
    })
    .collect();
    Ok(AlbedoResult {
        curves,
        took: start.elapsed(),
    })
}

impl AlbedoWindow {
    /// The last finished result, if any.
    #[must_use]
    pub fn result(&self) -> Option<&AlbedoOutcome> {
        self.job.result()
    }

    /// The key of the last finished result, if any.
    #[must_use]
    pub fn result_key(&self) -> Option<&Vec<LobeKey>> {
        self.job.result_key()
    }

    /// Whether curves are being computed.
    #[must_use]
    pub fn is_running(&self) -> bool {
        self.job.is_running()
    }

    /// Shows the window if open, starting a job when the shown lobes changed; returns what an
    /// export said.
    pub fn show(&mut self, ui: &egui::Ui, env: &WindowEnv<'_>) -> Option<String> {
        if !self.open {
            return None;
        }
        let ctx = ui.ctx().clone();
        let lobes = distinct_lobes(env.scene, env.resolved);
        let key: Vec<LobeKey> = lobes.iter().map(ShownLobe::key).collect();
        if self.job.wants(&key) {
            let gpu = env.gpu.cloned();
            self.job
                .start(&ctx, key, move |_| compute(gpu.as_ref(), &lobes));
        }
        let mut open = self.open;
        let mut said = None;
        egui::Window::new("Albedo")
            .open(&mut open)
            .default_pos(env.viewport_rect.map_or(egui::pos2(360.0, 80.0), |r| {
                r.left_top() + egui::vec2(8.0, 48.0)
            }))
            .show(&ctx, |ui| {
                ui.label(ALBEDO_CAPTION);
                let result = self.job.result().and_then(|r| r.as_ref().ok());
                ui.horizontal(|ui| {
                    if self.job.is_running() {
                        ui.spinner();
                    }
                    if ui
                        .add_enabled(result.is_some(), egui::Button::new("Export PNG + CSV"))
                        .clicked()
                        && let Some(result) = result
                    {
                        said = Some(match export(env, result) {
                            Ok((png, csv)) => {
                                format!("saved {} and {}", png.display(), csv.display())
                            }
                            Err(e) => format!("albedo export failed: {e:#}"),
                        });
                    }
                });
                match self.job.result() {
                    None => {
                        ui.label("computing the albedo…");
                    }
                    Some(Err(e)) => {
                        ui.colored_label(egui::Color32::LIGHT_RED, e);
                    }
                    Some(Ok(result)) => plot(ui, result),
                }
            });
        self.open = open;
        said
    }
}

/// The legend above the plot, the curves and the line at 1.
fn plot(ui: &mut egui::Ui, result: &AlbedoResult) {
    let entries: Vec<LegendEntry> = result
        .curves
        .iter()
        .map(|c| LegendEntry::line(c.name(), c.color))
        .chain(std::iter::once(LegendEntry::line(
            ALL_RETURNED,
            egui::Color32::WHITE,
        )))
        .collect();
    legend_row(ui, &entries);
    Plot::new(ALBEDO_PLOT)
        .id(egui::Id::unique(ALBEDO_PLOT))
        .width(560.0)
        .height(320.0)
        .include_x(0.0)
        .include_x(90.0)
        .include_y(0.0)
        .include_y(1.1)
        .x_axis_label("angle of incidence (degrees from the normal)")
        // egui_plot's own spacing labels only 0 over a 90° axis this narrow.
        .x_grid_spacer(egui_plot::uniform_grid_spacer(|_| [10.0, 30.0, 90.0]))
        .y_axis_label("directional albedo")
        .show(ui, |plot| {
            plot.hline(HLine::new(ALL_RETURNED, 1.0).color(egui::Color32::WHITE));
            for shown in &result.curves {
                let points: Vec<[f64; 2]> = shown
                    .curve
                    .incidence_deg
                    .iter()
                    .zip(&shown.curve.estimates)
                    .filter(|(_, e)| e.value.is_finite())
                    .map(|(a, e)| [*a, e.value])
                    .collect();
                plot.line(
                    Line::new(shown.name(), PlotPoints::from(points))
                        .color(shown.color)
                        .width(2.5),
                );
            }
        });
    ui.weak(format!(
        "computed in {:.2} s; error bound up to {:.1e}",
        result.took.as_secs_f64(),
        result
            .curves
            .iter()
            .map(|c| c.curve.worst_error())
            .fold(0.0, f64::max)
    ));
}

/// The curves as one PNG chart and one CSV, under new names in the working folder.
fn export(
    env: &WindowEnv<'_>,
    result: &AlbedoResult,
) -> anyhow::Result<(std::path::PathBuf, std::path::PathBuf)> {
    let curves: Vec<(&AlbedoCurve, [u8; 3])> = result
        .curves
        .iter()
        .map(|c| (&c.curve, [c.color.r(), c.color.g(), c.color.b()]))
        .collect();
    let title: Vec<String> = result.curves.iter().map(ShownCurve::name).collect();
    let image = albedo_chart(&curves, &title.join(" | "), EXPORT_SIZE)?;
    let csv = albedo_csv(&curves.iter().map(|(c, _)| *c).collect::<Vec<_>>());
    save_plot(env.folder, ALBEDO_EXPORT, &image, &csv, env.scene)
}
