//! The "Stability" window: the GPU probe's table, run on a background thread on the viewport's
//! own device.

use std::sync::{Arc, Mutex};

use eframe::egui;

use crate::gpu::GpuContext;
use crate::experiments::stability::run_stability;
use crate::experiments::stability::StabilityReport;

/// The probe's state: not run, running, or its result.
#[derive(Default)]
pub struct StabilityWindow {
    /// Whether the window is shown.
    pub open: bool,
    result: Arc<Mutex<Option<Result<StabilityReport, String>>>>,
    running: bool,
}

impl StabilityWindow {
    /// Starts the probe on a background thread; the UI stays live meanwhile.
    pub fn start(&mut self, gpu: &GpuContext, ctx: &egui::Context) {
        if self.running {
            return;
        }
        self.running = true;
        if let Ok(mut slot) = self.result.lock() {
            *slot = None;
        }
        let gpu = gpu.clone();
        let ctx = ctx.clone();
        let slot = Arc::clone(&self.result);
        std::thread::spawn(move || {
            let result = run_stability(&gpu).map_err(|e| e.to_string());
            if let Ok(mut slot) = slot.lock() {
                *slot = Some(result);
            }
            // A finished background job is a reason to draw.
            ctx.request_repaint();
        });
    }

    /// Shows the window if open.
    pub fn show(&mut self, ctx: &egui::Context, gpu: Option<&GpuContext>) {
        if !self.open {
            return;
        }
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
                    let run = ui.add_enabled(
                        gpu.is_some() && !self.running,
                        egui::Button::new("Run probe"),
                    );
                    if run.clicked()
                        && let Some(gpu) = gpu
                    {
                        self.start(gpu, ctx);
                    }
                    if self.running {
                        ui.spinner();
                        ui.label("probing…");
                    }
                });
                if let Ok(slot) = self.result.lock() {
                    if slot.is_some() {
                        self.running = false;
                    }
                    match slot.as_ref() {
                        Some(Ok(report)) => {
                            egui::ScrollArea::both().show(ui, |ui| {
                                ui.label(egui::RichText::new(report.to_table()).monospace());
                            });
                        }
                        Some(Err(e)) => {
                            ui.colored_label(egui::Color32::LIGHT_RED, e);
                        }
                        None => {}
                    }
                }
            });
        self.open = open;
    }
}
