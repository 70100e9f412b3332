//! The "Report" window: the error-against-run-time report for the current scene, run on a
//! background thread with a progress bar, shown as a table and a log-log plot; any measured
//! variant can be shown in the viewport.

use eframe::egui;
use egui_plot::{Line, Plot, PlotPoints, Points};

use super::WindowEnv;
use crate::app::job::{Job, is_running};
use crate::app::log_axis::{log_grid_marks, log_tick_label};
use crate::app::plot_legend::{LegendEntry, legend_row};
use crate::experiments::report::{
    ERROR_AXIS_TITLE, Marker, RMSE_TIE_LSB, Report, ReportOptions, VariantSpec, palette_colour,
    pareto_front, run_report, time_axis_title, variants, verdict,
};
use crate::gpu::GpuContext;
use crate::scene::Scene;

/// Size the in-app report renders at: small enough to finish in seconds on a CPU rasterizer.
const APP_REPORT_SIZE: [u32; 2] = [480, 270];
/// The table's height before its rows scroll (its header stays).
const TABLE_HEIGHT: f32 = 200.0;
/// The id of the Report window's plot (its memory holds the plot's frame, for tests).
pub const REPORT_PLOT: &str = "report plot";

/// The report window's state.
#[derive(Default)]
pub struct ReportWindow {
    /// Whether the window is shown.
    pub open: bool,
    job: Option<Job<Result<Report, String>>>,
    /// The variant the viewport shows (None: the shipped rendering, the viewport's own).
    pub shown_variant: Option<VariantSpec>,
}

impl ReportWindow {
    /// Opens the window on a finished `report` (one read back from report.csv, or a test's), as
    /// if its run had just ended.
    pub fn show_report(&mut self, report: Report) {
        self.job = Some(Job::done(Ok(report)));
        self.open = true;
    }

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
                        // The headline first: the front, the shipped variant's place, naive
                        // pow's stability failure, before anyone scrolls the table.
                        ui.label(egui::RichText::new(verdict(&report.variants)).strong());
                        self.show_variant_picker(ui, report);
                        report_plot(ui, report);
                        report_table(ui, report);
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
            for spec in specs
                .iter()
                .filter(|s| report.variants.iter().any(|v| v.name == s.name))
            {
                // Supersampling is an offline resolve: the live view shows the others.
                if spec.supersample > 1 {
                    continue;
                }
                // The shipped variant is the viewport's own rendering: one choice, "None".
                let choice = (!spec.is_shipped()).then(|| spec.clone());
                let selected = self.shown_variant == choice;
                if ui.selectable_label(selected, &spec.name).clicked() {
                    self.shown_variant = choice;
                }
            }
        });
    }
}

/// The report's table, as the CLI's report.md has it (its main columns), its header fixed
/// while the rows scroll.
fn report_table(ui: &mut egui::Ui, report: &Report) {
    use egui_extras::{Column, TableBuilder};
    const HEADER: [&str; 11] = [
        "variant",
        "ms median",
        "ms quartiles",
        "ms min–max",
        "wall clock ms",
        "RMSE",
        "max",
        "PSNR dB",
        "% > 1 LSB",
        "spec RMSE",
        "Pareto",
    ];
    let front = pareto_front(&report.variants);
    egui::ScrollArea::horizontal().show(ui, |ui| {
        TableBuilder::new(ui)
            .id_salt("report table")
            .striped(true)
            .max_scroll_height(TABLE_HEIGHT)
            .columns(Column::auto().at_least(40.0), HEADER.len())
            .header(20.0, |mut header| {
                for title in HEADER {
                    header.col(|ui| {
                        ui.strong(title);
                    });
                }
            })
            .body(|mut body| {
                for (i, v) in report.variants.iter().enumerate() {
                    let cells = [
                        v.name.clone(),
                        format!("{:.3}", v.timing.median_ms),
                        format!("{:.3}–{:.3}", v.timing.q1_ms, v.timing.q3_ms),
                        format!("{:.3}–{:.3}", v.timing.min_ms, v.timing.max_ms),
                        format!("{:.3}", v.timing.wall_median_ms),
                        format!("{:.3}", v.full.rmse),
                        format!("{:.1}", v.full.max_abs),
                        format!("{:.2}", v.full.psnr_db),
                        format!("{:.2}", 100.0 * v.full.share_over_1_lsb),
                        format!("{:.3}", v.specular.rmse),
                        if front.contains(&i) { "yes" } else { "" }.to_owned(),
                    ];
                    body.row(18.0, |mut row| {
                        for cell in cells {
                            row.col(|ui| {
                                ui.label(cell);
                            });
                        }
                    });
                }
            });
    });
    let method = report
        .variants
        .first()
        .map_or("", |v| v.timing.method.as_str());
    ui.label(format!(
        "adapter: {}; ms columns: {method}, wall clock (submit to idle) beside it; Pareto: \
         differences within the noise are ties (RMSE within {RMSE_TIE_LSB} LSB, the \
         reference's own uncertainty; time quartiles that overlap, over interleaved rounds)",
        report.adapter
    ));
}

/// Error against time on log-log axes (log10 plotted, as `egui_plot` has no log axis, with a
/// mark at every 1–9 × 10^k and labels at 1, 2 and 5 × 10^k), each variant a point in the
/// colour and marker report.png gives it, the Pareto front a line, the legend above the plot,
/// outside the data.
fn report_plot(ui: &mut egui::Ui, report: &Report) {
    let point = |i: usize| {
        let v = &report.variants[i];
        [
            v.timing.median_ms.max(1e-6).log10(),
            v.full.rmse.max(1e-3).log10(),
        ]
    };
    let shape = |i: usize| match Marker::of(i) {
        Marker::Disc => egui_plot::MarkerShape::Circle,
        Marker::Triangle => egui_plot::MarkerShape::Up,
        Marker::Square => egui_plot::MarkerShape::Square,
        Marker::Diamond => egui_plot::MarkerShape::Diamond,
        Marker::Cross => egui_plot::MarkerShape::Cross,
    };
    let colour = |i: usize| {
        let [r, g, b] = palette_colour(i);
        egui::Color32::from_rgb(r, g, b)
    };
    let mut legend: Vec<LegendEntry> = report
        .variants
        .iter()
        .enumerate()
        .map(|(i, v)| LegendEntry::marker(v.name.clone(), colour(i), shape(i)))
        .collect();
    legend.push(LegendEntry::line("Pareto front", egui::Color32::WHITE));
    legend_row(ui, &legend);
    let label =
        |mark: egui_plot::GridMark, _range: &std::ops::RangeInclusive<f64>| log_tick_label(mark);
    Plot::new(REPORT_PLOT)
        .id(egui::Id::unique(REPORT_PLOT))
        .height(260.0)
        .x_axis_label(time_axis_title(report))
        .y_axis_label(ERROR_AXIS_TITLE)
        .x_axis_formatter(label)
        .y_axis_formatter(label)
        .x_grid_spacer(|input| log_grid_marks(&input))
        .y_grid_spacer(|input| log_grid_marks(&input))
        .show(ui, |plot| {
            for (i, v) in report.variants.iter().enumerate() {
                plot.points(
                    Points::new(v.name.clone(), vec![point(i)])
                        .radius(5.0)
                        .shape(shape(i))
                        .filled(true)
                        .color(colour(i)),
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
