//! The "Report" window: the error-against-run-time report for the current scene, run on a
//! background thread with a progress bar, shown as a table and a log-log plot; any measured
//! variant can be shown in the viewport.

use std::sync::{Arc, Mutex};

use eframe::egui;
use egui_plot::{Legend, Line, Plot, PlotPoints, Points};

use crate::experiments::report::{ReportOptions, VariantSpec, run_report, variants};
use crate::gpu::GpuContext;
use crate::experiments::report::{Report, pareto_front};
use crate::scene::Scene;

/// Size the in-app report renders at: small enough to finish in seconds on a CPU rasterizer.
const APP_REPORT_SIZE: [u32; 2] = [480, 270];

#[derive(Default)]
struct Shared {
    progress: f32,
    stage: String,
    result: Option<Result<Report, String>>,
}

/// The report window's state.
#[derive(Default)]
pub struct ReportWindow {
    /// Whether the window is shown.
    pub open: bool,
    shared: Arc<Mutex<Shared>>,
    running: bool,
    /// The variant the viewport shows (None: the shipped per-pixel rendering).
    pub shown_variant: Option<VariantSpec>,
}

impl ReportWindow {
    fn start(&mut self, gpu: &GpuContext, scene: &Scene, ctx: &egui::Context) {
        if self.running {
            return;
        }
        self.running = true;
        if let Ok(mut shared) = self.shared.lock() {
            *shared = Shared::default();
        }
        let (gpu, scene, ctx, shared) = (
            gpu.clone(),
            scene.clone(),
            ctx.clone(),
            Arc::clone(&self.shared),
        );
        std::thread::spawn(move || {
            let options = ReportOptions {
                width: APP_REPORT_SIZE[0],
                height: APP_REPORT_SIZE[1],
                ..ReportOptions::default()
            };
            let progress_ctx = ctx.clone();
            let progress_shared = Arc::clone(&shared);
            let result = run_report(&gpu, &scene, &options, move |f, stage| {
                if let Ok(mut s) = progress_shared.lock() {
                    s.progress = f;
                    stage.clone_into(&mut s.stage);
                }
                progress_ctx.request_repaint();
            })
            .map_err(|e| e.to_string());
            if let Ok(mut s) = shared.lock() {
                s.result = Some(result);
            }
            ctx.request_repaint();
        });
    }

    /// Shows the window if open.
    pub fn show(&mut self, ctx: &egui::Context, gpu: Option<&GpuContext>, scene: &Scene) {
        if !self.open {
            return;
        }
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
                ui.horizontal(|ui| {
                    let run = ui.add_enabled(
                        gpu.is_some() && !self.running,
                        egui::Button::new("Run report"),
                    );
                    if run.clicked()
                        && let Some(gpu) = gpu
                    {
                        self.start(gpu, scene, ctx);
                    }
                });
                let shared = Arc::clone(&self.shared);
                let Ok(shared) = shared.lock() else {
                    return;
                };
                if self.running {
                    if shared.result.is_some() {
                        self.running = false;
                    } else {
                        ui.add(egui::ProgressBar::new(shared.progress).text(shared.stage.clone()));
                    }
                }
                match &shared.result {
                    Some(Ok(report)) => {
                        self.show_variant_picker(ui, report);
                        report_plot(ui, report);
                        egui::ScrollArea::both().max_height(220.0).show(ui, |ui| {
                            report_table(ui, report);
                        });
                    }
                    Some(Err(e)) => {
                        ui.colored_label(egui::Color32::LIGHT_RED, e);
                    }
                    None => {}
                }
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
    ui.label(format!("adapter: {}; timing: {method}", report.adapter));
}

/// Error against time on log-log axes (log10 plotted, as `egui_plot` has no log axis), each
/// variant a point, the Pareto front a line.
fn report_plot(ui: &mut egui::Ui, report: &Report) {
    let point = |i: usize| {
        let v = &report.variants[i];
        [
            v.timing.median_ms.max(1e-6).log10(),
            v.full.rmse.max(1e-3).log10(),
        ]
    };
    Plot::new("report plot")
        .height(240.0)
        .legend(Legend::default())
        .x_axis_label("log₁₀ median ms")
        .y_axis_label("log₁₀ RMSE (8-bit units)")
        .show(ui, |plot| {
            for (i, v) in report.variants.iter().enumerate() {
                plot.points(Points::new(v.name.clone(), vec![point(i)]).radius(5.0));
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

/// "Measure error": the current view's RMSE against the 8×8-supersampled reference at the view's
/// size, computed on a background thread.
#[derive(Default)]
pub struct ErrorReadout {
    result: Arc<Mutex<Option<String>>>,
    running: bool,
}

impl ErrorReadout {
    /// The button and the last figure, in the status line.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        viewport: Option<&mut super::Viewport>,
        scene: &Scene,
    ) {
        ui.separator();
        let single = scene.view.mode == crate::scene::ViewMode::Single;
        let button = ui
            .add_enabled(
                single && !self.running && viewport.is_some(),
                egui::Button::new("measure error"),
            )
            .on_disabled_hover_text("in single view");
        if button.clicked()
            && let Some(viewport) = viewport
        {
            // The reference draws no light marker: measure the same view without it.
            let mut measured = scene.clone();
            measured.show_light_marker = false;
            let [w, h] = viewport.size();
            match viewport.render_offscreen(&measured, w.max(1), h.max(1)) {
                Ok(image) => {
                    self.running = true;
                    let (scene, slot, ctx) = (measured, Arc::clone(&self.result), ui.ctx().clone());
                    std::thread::spawn(move || {
                        let text = match crate::experiments::report::reference_image(
                            &scene,
                            image.width(),
                            image.height(),
                            8,
                        ) {
                            Ok(reference) => {
                                let e = crate::experiments::report::full_image_error(&image, &reference);
                                format!(
                                    "RMSE {:.3} LSB, max {:.1} against the 8×8 reference",
                                    e.rmse, e.max_abs
                                )
                            }
                            Err(e) => format!("cannot measure: {e}"),
                        };
                        if let Ok(mut slot) = slot.lock() {
                            *slot = Some(text);
                        }
                        ctx.request_repaint();
                    });
                }
                Err(e) => {
                    if let Ok(mut slot) = self.result.lock() {
                        *slot = Some(format!("cannot measure: {e}"));
                    }
                }
            }
        }
        if let Ok(slot) = self.result.lock() {
            if self.running && slot.is_some() {
                self.running = false;
            }
            if self.running {
                ui.spinner();
            } else if let Some(text) = slot.as_ref() {
                ui.label(text);
            }
        }
    }
}
