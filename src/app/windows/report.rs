//! The "Report" window: the error-against-run-time report for the current scene, run on a
//! background thread with a progress bar, shown as a table and a log-log plot; any measured
//! variant can be shown in the viewport.

use eframe::egui;
use egui_plot::{Legend, Line, Plot, PlotPoints, Points};

use super::WindowEnv;
use crate::app::job::{Job, is_running};
use crate::experiments::plot_style::decade_label;
use crate::experiments::report::{
    ERROR_AXIS_TITLE, Marker, Report, ReportOptions, VariantSpec, palette_colour, pareto_front,
    run_report, time_axis_title, variants,
};
use crate::gpu::GpuContext;
use crate::scene::Scene;

/// Size the in-app report renders at: small enough to finish in seconds on a CPU rasterizer.
const APP_REPORT_SIZE: [u32; 2] = [480, 270];

/// The report window's state.
#[derive(Default)]
pub struct ReportWindow {
    /// Whether the window is shown.
    pub open: bool,
    job: Option<Job<Result<Report, String>>>,
    /// The variant the viewport shows (None: the shipped per-pixel rendering).
    pub shown_variant: Option<VariantSpec>,
}

impl ReportWindow {
    fn start(&mut self, gpu: &GpuContext, scene: &Scene, ctx: &egui::Context) {
        if is_running(self.job.as_ref()) {
            return;
        }
        let (gpu, scene) = (gpu.clone(), scene.clone());
        self.job = Some(Job::spawn(ctx, move |progress| {
            let options = ReportOptions {
                width: APP_REPORT_SIZE[0],
                height: APP_REPORT_SIZE[1],
                ..ReportOptions::default()
            };
            run_report(&gpu, &scene, &options, |f, stage| progress.report(f, stage))
                .map_err(|e| e.to_string())
        }));
    }

    /// Shows the window if open.
    pub fn show(&mut self, ui: &egui::Ui, env: &WindowEnv<'_>) {
        if !self.open {
            return;
        }
        let (ctx, gpu, scene) = (ui.ctx(), env.gpu, env.scene);
        let mut open = self.open;
        egui::Window::new("Report")
            .open(&mut open)
            .default_size([820.0, 560.0])
            .show(ctx, |ui| {
                ui.label(format!(
                    "Error against run time of every shading variant for the current scene, at \
                     {}×{} against an 8×8-supersampled f64 reference (the CLI's `report` runs \
                     1920×1080).",
                    APP_REPORT_SIZE[0], APP_REPORT_SIZE[1]
                ));
                let running = is_running(self.job.as_ref());
                ui.horizontal(|ui| {
                    let run =
                        ui.add_enabled(gpu.is_some() && !running, egui::Button::new("Run report"));
                    if run.clicked()
                        && let Some(gpu) = gpu
                    {
                        self.start(gpu, scene, ctx);
                    }
                });
                let Some(job) = self.job.take() else {
                    return;
                };
                if !job.is_done() {
                    let progress = job.progress();
                    ui.add(egui::ProgressBar::new(progress.fraction).text(progress.stage));
                }
                job.with_result(|result| match result {
                    Ok(report) => {
                        self.show_variant_picker(ui, report);
                        report_plot(ui, report);
                        egui::ScrollArea::both().max_height(220.0).show(ui, |ui| {
                            report_table(ui, report);
                        });
                    }
                    Err(e) => {
                        ui.colored_label(egui::Color32::LIGHT_RED, e);
                    }
                });
                self.job = Some(job);
            });
        self.open = open;
    }

    fn show_variant_picker(&mut self, ui: &mut egui::Ui, report: &Report) {
        let specs = variants();
        ui.horizontal_wrapped(|ui| {
            ui.label("Show in the viewport:");
            if ui
                .selectable_label(self.shown_variant.is_none(), "shipped")
                .clicked()
            {
                self.shown_variant = None;
            }
            for spec in specs
                .iter()
                .filter(|s| report.variants.iter().any(|v| v.name == s.name))
            {
                // Supersampling is an offline resolve: the live view shows the others.
                if spec.supersample > 1 {
                    continue;
                }
                let selected = self.shown_variant.as_ref() == Some(spec);
                if ui.selectable_label(selected, &spec.name).clicked() {
                    self.shown_variant = Some(spec.clone());
                }
            }
        });
    }
}

/// The report's table, as the CLI's report.md has it (its main columns).
fn report_table(ui: &mut egui::Ui, report: &Report) {
    let front = pareto_front(&report.variants);
    egui::Grid::new("report table")
        .striped(true)
        .show(ui, |ui| {
            for title in [
                "variant",
                "ms median",
                "ms min–max",
                "wall clock ms",
                "RMSE",
                "max",
                "PSNR dB",
                "% > 1 LSB",
                "spec RMSE",
                "Pareto",
            ] {
                ui.strong(title);
            }
            ui.end_row();
            for (i, v) in report.variants.iter().enumerate() {
                ui.label(&v.name);
                ui.label(format!("{:.3}", v.timing.median_ms));
                ui.label(format!("{:.3}–{:.3}", v.timing.min_ms, v.timing.max_ms));
                ui.label(format!("{:.3}", v.timing.wall_median_ms));
                ui.label(format!("{:.3}", v.full.rmse));
                ui.label(format!("{:.1}", v.full.max_abs));
                ui.label(format!("{:.2}", v.full.psnr_db));
                ui.label(format!("{:.2}", 100.0 * v.full.share_over_1_lsb));
                ui.label(format!("{:.3}", v.specular.rmse));
                ui.label(if front.contains(&i) { "yes" } else { "" });
                ui.end_row();
            }
        });
    let method = report
        .variants
        .first()
        .map_or("", |v| v.timing.method.as_str());
    ui.label(format!(
        "adapter: {}; ms columns: {method}, wall clock (submit to idle) beside it",
        report.adapter
    ));
}

/// Error against time on log-log axes (log10 plotted, as `egui_plot` has no log axis, with the
/// decades labelled as values), each variant a point in the colour and marker report.png gives
/// it, the Pareto front a line, the legend outside the data's corner.
fn report_plot(ui: &mut egui::Ui, report: &Report) {
    let point = |i: usize| {
        let v = &report.variants[i];
        [
            v.timing.median_ms.max(1e-6).log10(),
            v.full.rmse.max(1e-3).log10(),
        ]
    };
    let decade = |mark: egui_plot::GridMark, _range: &std::ops::RangeInclusive<f64>| {
        // Only whole decades get a label: 10^k read as a value, as report.png writes it.
        let k = mark.value.round();
        if (mark.value - k).abs() < 1e-9 {
            decade_label(10f64.powf(k))
        } else {
            String::new()
        }
    };
    Plot::new("report plot")
        .height(260.0)
        .legend(Legend::default().position(egui_plot::Corner::LeftBottom))
        .x_axis_label(time_axis_title(report))
        .y_axis_label(ERROR_AXIS_TITLE)
        .x_axis_formatter(decade)
        .y_axis_formatter(decade)
        .x_grid_spacer(egui_plot::log_grid_spacer(10))
        .y_grid_spacer(egui_plot::log_grid_spacer(10))
        .show(ui, |plot| {
            for (i, v) in report.variants.iter().enumerate() {
                let [r, g, b] = palette_colour(i);
                let shape = match Marker::of(i) {
                    Marker::Disc => egui_plot::MarkerShape::Circle,
                    Marker::Triangle => egui_plot::MarkerShape::Up,
                    Marker::Square => egui_plot::MarkerShape::Square,
                    Marker::Diamond => egui_plot::MarkerShape::Diamond,
                    Marker::Cross => egui_plot::MarkerShape::Cross,
                };
                plot.points(
                    Points::new(v.name.clone(), vec![point(i)])
                        .radius(5.0)
                        .shape(shape)
                        .filled(true)
                        .color(egui::Color32::from_rgb(r, g, b)),
                );
            }
            let front: Vec<[f64; 2]> = pareto_front(&report.variants)
                .into_iter()
                .map(point)
                .collect();
            plot.line(
                Line::new("Pareto front", PlotPoints::from(front)).color(egui::Color32::WHITE),
            );
        });
}
