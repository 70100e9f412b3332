//! The "Stability" window: the GPU probe run on a background thread on the viewport's own
//! device, shown as a table (verdict coloured, header fixed while it scrolls) beside the chart of
//! error against shininess.

use eframe::egui;

use super::WindowEnv;
use crate::app::job::{Job, is_running};
use crate::experiments::stability::table::{
    COLUMN_NOTES, HEADER, STEP_NOTE, row_cells, step_marked,
};
use crate::experiments::stability::{
    ErrorCurve, StabilityReport, TOLERANCE, error_curves, run_stability,
};
use crate::gpu::GpuContext;
use crate::shading::SpecForm;

/// The probe's state: not run, running, or its result.
#[derive(Default)]
pub struct StabilityWindow {
    /// Whether the window is shown.
    pub open: bool,
    job: Option<Job<Result<StabilityReport, String>>>,
}

impl StabilityWindow {
    /// Starts the probe on a background thread; the UI stays live meanwhile.
    pub fn start(&mut self, gpu: &GpuContext, ctx: &egui::Context) {
        if is_running(self.job.as_ref()) {
            return;
        }
        let gpu = gpu.clone();
        self.job = Some(Job::spawn(ctx, move |_| {
            run_stability(&gpu).map_err(|e| e.to_string())
        }));
    }

    /// Shows `report` as if the probe had just produced it (for tests and screenshots that
    /// need a report independent of the adapter).
    pub fn set_report(&mut self, report: StabilityReport) {
        self.job = Some(Job::done(Ok(report)));
    }

    /// Shows the window if open.
    pub fn show(&mut self, ui: &egui::Ui, env: &WindowEnv<'_>) {
        if !self.open {
            return;
        }
        let (ctx, gpu) = (ui.ctx(), env.gpu);
        let running = is_running(self.job.as_ref());
        let mut open = self.open;
        egui::Window::new("Stability")
            .open(&mut open)
            .default_size([1100.0, 620.0])
            .show(ctx, |ui| {
                ui.label(
                    "Runs shading.wgsl on this GPU for over a million inputs (shininess 0 to 1e7, \
                     grazing, degenerate) and holds it against the f64 mirror.",
                );
                ui.horizontal(|ui| {
                    let run =
                        ui.add_enabled(gpu.is_some() && !running, egui::Button::new("Run probe"));
                    if run.clicked()
                        && let Some(gpu) = gpu
                    {
                        self.start(gpu, ctx);
                    }
                    if running {
                        ui.spinner();
                        ui.label("probing…");
                    }
                });
                if let Some(job) = &self.job {
                    job.with_result(|result| match result {
                        Ok(report) => show_report(ui, report),
                        Err(e) => {
                            ui.colored_label(egui::Color32::LIGHT_RED, e);
                        }
                    });
                }
            });
        self.open = open;
    }
}

/// The verdict, then the table and the chart side by side.
fn show_report(ui: &mut egui::Ui, report: &StabilityReport) {
    let failures = report.failures();
    if failures.is_empty() {
        ui.colored_label(
            egui::Color32::LIGHT_GREEN,
            format!(
                "PASS: {} cases on {}, the stable form within 1/1024 everywhere",
                report.total_cases, report.adapter
            ),
        );
    } else {
        ui.colored_label(
            egui::Color32::LIGHT_RED,
            format!("FAIL: {}", failures.join("; ")),
        );
    }
    ui.columns(2, |columns| {
        table(&mut columns[0], report);
        chart(&mut columns[1], report);
    });
}

fn table(ui: &mut egui::Ui, report: &StabilityReport) {
    use egui_extras::{Column, TableBuilder};
    egui::ScrollArea::horizontal().show(ui, |ui| {
        TableBuilder::new(ui)
            .striped(true)
            .max_scroll_height(440.0)
            .columns(Column::auto().at_least(40.0), HEADER.len())
            .header(20.0, |mut header| {
                for title in HEADER {
                    header.col(|ui| {
                        ui.strong(title);
                    });
                }
            })
            .body(|mut body| {
                for row in &report.rows {
                    let cells = row_cells(row);
                    // A row the contract holds the stable form to, and that breaks it, in red.
                    let broken = row.form == SpecForm::Stable && !row.failures().is_empty();
                    body.row(18.0, |mut table_row| {
                        for (column, cell) in cells.iter().enumerate() {
                            table_row.col(|ui| {
                                let text = egui::RichText::new(cell).monospace();
                                let text = if broken && column >= 5 {
                                    text.color(egui::Color32::LIGHT_RED)
                                } else {
                                    text
                                };
                                let cell = ui.label(text);
                                if column == 6 && step_marked(row) {
                                    cell.on_hover_text(STEP_NOTE);
                                }
                            });
                        }
                    });
                }
            });
    });
    ui.add_space(4.0);
    // At the body's size and wrapped: these lines say what the columns mean.
    for note in COLUMN_NOTES {
        ui.label(note);
    }
    if report.rows.iter().any(step_marked) {
        ui.label(STEP_NOTE);
    }
}

/// Max abs error against the shininess decade for each model and form (log10 plotted, as
/// `egui_plot` has no log axis), the 1/1024 tolerance across.
fn chart(ui: &mut egui::Ui, report: &StabilityReport) {
    use crate::app::plot_legend::{LegendEntry, legend_row};
    use crate::experiments::stability::chart::{curve_rgb, decade_axis_label};
    use egui_plot::{Line, Plot, PlotPoints, Points};
    let curves: Vec<ErrorCurve> = error_curves(report);
    let decades = crate::experiments::stability::decades().len();
    let colour_of = |curve: &ErrorCurve| {
        let [r, g, b] = curve_rgb(curve.model, curve.form);
        egui::Color32::from_rgb(r, g, b)
    };
    // The legend in a row above the chart: inside it, it covered the naive forms' points at
    // the small decades.
    let mut legend = vec![LegendEntry::line("tolerance 1/1024", egui::Color32::WHITE)];
    legend.extend(
        curves
            .iter()
            .map(|c| LegendEntry::marker(c.name(), colour_of(c), egui_plot::MarkerShape::Circle)),
    );
    legend_row(ui, &legend);
    Plot::new("stability chart")
        .height(420.0)
        .x_axis_label("shininess n (upper end of each decade)")
        .y_axis_label("max abs error (log scale)")
        // A label under every decade.
        .x_grid_spacer(egui_plot::uniform_grid_spacer(|_| [1.0, 5.0, 10.0]))
        .x_axis_formatter(|mark, _| {
            let i = mark.value.round();
            if (mark.value - i).abs() < 1e-9 && i >= 0.0 {
                decade_axis_label(i as usize)
            } else {
                String::new()
            }
        })
        .y_axis_formatter(|mark, _| {
            let k = mark.value.round();
            if (mark.value - k).abs() < 1e-9 {
                format!("1e{k}")
            } else {
                String::new()
            }
        })
        .show(ui, |plot| {
            plot.line(
                Line::new(
                    "tolerance 1/1024",
                    PlotPoints::from(vec![
                        [0.0, TOLERANCE.log10()],
                        [(decades - 1) as f64, TOLERANCE.log10()],
                    ]),
                )
                .color(egui::Color32::WHITE)
                .style(egui_plot::LineStyle::dashed_loose()),
            );
            for curve in &curves {
                let colour = colour_of(curve);
                let points: Vec<[f64; 2]> = curve
                    .points
                    .iter()
                    .map(|&(i, e)| [i as f64, e.log10()])
                    .collect();
                let width = if curve.form == SpecForm::Stable {
                    3.0
                } else {
                    1.5
                };
                plot.line(
                    Line::new(curve.name(), PlotPoints::from(points.clone()))
                        .color(colour)
                        .width(width),
                );
                plot.points(Points::new(curve.name(), points).color(colour).radius(3.0));
            }
        });
}
