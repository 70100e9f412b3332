//! The "Stability" window: the GPU probe's table, run on a background thread on the viewport's
//! own device.

use eframe::egui;

use super::WindowEnv;
use crate::app::job::{Job, is_running};
use crate::experiments::stability::{StabilityReport, run_stability};
use crate::gpu::GpuContext;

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
            .default_size([760.0, 520.0])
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
                        Ok(report) => {
                            egui::ScrollArea::both().show(ui, |ui| {
                                ui.label(egui::RichText::new(report.to_table()).monospace());
                            });
                        }
                        Err(e) => {
                            ui.colored_label(egui::Color32::LIGHT_RED, e);
                        }
                    });
                }
            });
        self.open = open;
    }
}
