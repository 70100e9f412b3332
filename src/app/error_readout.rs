//! "Measure error" in the status line: the current view's RMSE against the 8×8-supersampled f64
//! reference at the view's size, computed in the background.

use eframe::egui;

use super::Viewport;
use super::job::{Job, is_running};
use crate::experiments::report::{full_image_error, reference_image};
use crate::scene::{Scene, ViewMode};

/// The readout's state: not measured, measuring, or the last figure.
#[derive(Default)]
pub struct ErrorReadout {
    job: Option<Job<String>>,
    // The scene the figure is of: once the scene is another, the figure goes.
    measured: Option<Scene>,
}

impl ErrorReadout {
    /// The button and the last figure, in the status line.
    pub fn show(&mut self, ui: &mut egui::Ui, viewport: Option<&mut Viewport>, scene: &Scene) {
        ui.separator();
        if self.measured.as_ref().is_some_and(|m| m != scene) {
            self.job = None;
            self.measured = None;
        }
        // The f64 reference has the built-in models only: a model file has no mirror.
        let single = scene.view.mode == ViewMode::Single && scene.shown_model_file.is_none();
        let running = is_running(self.job.as_ref());
        let button = ui
            .add_enabled(
                single && !running && viewport.is_some(),
                egui::Button::new("measure error"),
            )
            .on_disabled_hover_text("in single view, of a built-in model");
        if button.clicked()
            && let Some(viewport) = viewport
        {
            self.measured = Some(scene.clone());
            // The reference draws no light marker: measure the same view without it.
            let mut measured = scene.clone();
            measured.show_light_marker = false;
            let [w, h] = viewport.size();
            self.job = Some(
                match viewport.render_offscreen(&measured, &Vec::new(), w.max(1), h.max(1)) {
                    Ok(image) => Job::spawn(ui.ctx(), move |_| {
                        match reference_image(&measured, image.width(), image.height(), 8) {
                            Ok(reference) => {
                                let e = full_image_error(&image, &reference);
                                format!(
                                    "RMSE {:.3} LSB, max {:.1} against the 8×8 reference",
                                    e.rmse, e.max_abs
                                )
                            }
                            Err(e) => format!("cannot measure: {e}"),
                        }
                    }),
                    Err(e) => Job::done(format!("cannot measure: {e}")),
                },
            );
        }
        if is_running(self.job.as_ref()) {
            ui.spinner();
        } else if let Some(job) = &self.job {
            job.with_result(|text| ui.label(text));
        }
    }
}
