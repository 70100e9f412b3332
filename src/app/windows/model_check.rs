//! The "Model check" window: [`check_model`] of one loaded model file, run on a background
//! thread on the viewport's device (the UI stays live), shown as a coloured verdict (clean,
//! NaN/Inf, negative outputs), the breaking inputs of a flagged model, and the table of every
//! parameter setting (header fixed while it scrolls), as `specular-lab model check` prints it.

use std::time::{Duration, Instant};

use eframe::egui;

use super::WindowEnv;
use crate::app::job::{Job, is_running};
use crate::experiments::model_check::{
    ALBEDO_INCIDENCES, CheckRow, ModelCheck, check_model, under_resolved,
};
use crate::gpu::GpuContext;
use crate::model_file::ModelFile;

/// A finished check and how long it took.
pub type CheckOutcome = Result<(ModelCheck, Duration), String>;

/// The check window's state: the model file asked for, and the job checking it.
#[derive(Default)]
pub struct ModelCheckWindow {
    /// Whether the window is shown.
    pub open: bool,
    /// The file to check once a GPU is at hand, with its label ("1. GGX").
    pending: Option<(String, ModelFile)>,
    /// The label of the file checked last.
    label: String,
    job: Option<Job<CheckOutcome>>,
}

impl ModelCheckWindow {
    /// Asks for a check of `file` (shown as `label`) and opens the window; the check starts on
    /// the next frame that has a GPU.
    pub fn request(&mut self, label: String, file: ModelFile) {
        self.pending = Some((label, file));
        self.open = true;
    }

    /// Starts checking `file` on a background thread (a running check is left to finish).
    pub fn start(&mut self, gpu: &GpuContext, ctx: &egui::Context, label: String, file: ModelFile) {
        if is_running(self.job.as_ref()) {
            self.pending = Some((label, file));
            return;
        }
        self.label = label;
        let gpu = gpu.clone();
        self.job = Some(Job::spawn(ctx, move |_| {
            let start = Instant::now();
            check_model(&gpu, &file)
                .map(|check| (check, start.elapsed()))
                .map_err(|e| e.to_string())
        }));
    }

    /// Whether a check is running.
    #[must_use]
    pub fn is_running(&self) -> bool {
        is_running(self.job.as_ref())
    }

    /// The last finished check and how long it took, if any.
    #[must_use]
    pub fn outcome(&self) -> Option<CheckOutcome> {
        self.job
            .as_ref()
            .and_then(|job| job.with_result(Clone::clone))
    }

    /// Shows the window if open (and starts a check asked for, once there is a GPU).
    pub fn show(&mut self, ui: &egui::Ui, env: &WindowEnv<'_>) {
        if !self.open {
            return;
        }
        let ctx = ui.ctx();
        if let Some(gpu) = env.gpu
            && !self.is_running()
            && let Some((label, file)) = self.pending.take()
        {
            self.start(gpu, ctx, label, file);
        }
        let running = self.is_running();
        let mut open = self.open;
        // Over the viewport, not over the controls whose Check… buttons open it.
        let at = env.viewport_rect.map_or(egui::pos2(360.0, 40.0), |r| {
            r.left_top() + egui::vec2(8.0, 8.0)
        });
        egui::Window::new("Model check")
            .open(&mut open)
            .default_pos(at)
            .default_size([980.0, 420.0])
            .show(ctx, |ui| {
                ui.label(
                    "Runs the model file on this GPU over the hard cases (below the surface, \
                     grazing, L = V, L = −V, zero vectors) and a sphere grid, at each parameter's \
                     range ends and default.",
                );
                if env.gpu.is_none() {
                    ui.colored_label(egui::Color32::LIGHT_RED, "no GPU: nothing to check on");
                }
                if running {
                    ui.horizontal(|ui| {
                        ui.spinner();
                        ui.label(format!("checking {}…", self.label));
                    });
                }
                if let Some(job) = &self.job {
                    job.with_result(|outcome| match outcome {
                        Ok((check, took)) => show_check(ui, &self.label, check, *took),
                        Err(e) => {
                            ui.colored_label(egui::Color32::LIGHT_RED, e);
                        }
                    });
                }
            });
        self.open = open;
    }
}

/// The verdict in words: clean, or what broke and where.
#[must_use]
pub fn verdict(check: &ModelCheck) -> String {
    let non_finite: usize = check.rows.iter().map(|r| r.non_finite).sum();
    let negative: usize = check.rows.iter().map(|r| r.negative).sum();
    let cases: usize = check.rows.iter().map(|r| r.cases).sum();
    let mut broken = Vec::new();
    if non_finite > 0 {
        broken.push(format!("NaN/Inf in {non_finite} of {cases} values"));
    }
    if negative > 0 {
        broken.push(format!("negative outputs in {negative} of {cases} values"));
    }
    if broken.is_empty() {
        "Verdict: clean (no NaN/Inf, no negative values)".to_owned()
    } else {
        format!("Verdict: {}", broken.join("; "))
    }
}

/// The verdict, the breaking inputs, the energy gains, then the table.
fn show_check(ui: &mut egui::Ui, label: &str, check: &ModelCheck, took: Duration) {
    let colour = if check.broken() {
        egui::Color32::LIGHT_RED
    } else {
        egui::Color32::LIGHT_GREEN
    };
    ui.colored_label(colour, egui::RichText::new(verdict(check)).strong());
    let bound = check
        .bound
        .map_or("none stated".to_owned(), |b| format!("{b}"));
    ui.label(format!(
        "{label}: {}, bound {bound}; checked in {:.2} s",
        if check.normalized {
            "normalized"
        } else {
            "not normalized"
        },
        took.as_secs_f64()
    ));
    // What the albedo column integrates, as `model check` says it: a BRDF's own, or a factor
    // taken as a BRDF.
    ui.label(check.albedo_meaning());
    if let Some(note) = check.luminance_note() {
        ui.label(note);
    }
    for row in &check.rows {
        for example in &row.examples {
            ui.colored_label(
                egui::Color32::LIGHT_RED,
                format!("breaks at {}: {example}", row.label),
            );
        }
    }
    for row in check.energy_gains() {
        let worst = row.albedo.iter().copied().fold(0.0, f64::max);
        ui.colored_label(
            egui::Color32::YELLOW,
            format!(
                "{}: energy gain: albedo up to {worst:.3} for a model that says it is normalized",
                row.label
            ),
        );
    }
    ui.add_space(4.0);
    table(ui, check);
}

/// The table's column titles.
fn header() -> Vec<String> {
    let incidences: Vec<String> = ALBEDO_INCIDENCES.iter().map(|a| format!("{a}°")).collect();
    vec![
        "setting".to_owned(),
        "cases".to_owned(),
        "NaN/Inf".to_owned(),
        "negative".to_owned(),
        "above bound".to_owned(),
        "reciprocity".to_owned(),
        format!("albedo at {}", incidences.join(" / ")),
        "falloff".to_owned(),
    ]
}

/// One row's cells, as `model check` prints them.
fn cells(row: &CheckRow) -> Vec<String> {
    let albedo: Vec<String> = row.albedo.iter().map(|a| format!("{a:.3}")).collect();
    vec![
        row.label.clone(),
        row.cases.to_string(),
        row.non_finite.to_string(),
        row.negative.to_string(),
        row.above_bound.map_or("—".to_owned(), |n| n.to_string()),
        format!("{:.2e}", row.reciprocity),
        format!("{}{}", albedo.join(" / "), under_resolved(row)),
        row.falloff_rises_at.map_or("decreases".to_owned(), |at| {
            format!("rises again at {at:.1}°")
        }),
    ]
}

fn table(ui: &mut egui::Ui, check: &ModelCheck) {
    use egui_extras::{Column, TableBuilder};
    let titles = header();
    egui::ScrollArea::horizontal().show(ui, |ui| {
        TableBuilder::new(ui)
            .striped(true)
            .max_scroll_height(260.0)
            .columns(Column::auto().at_least(40.0), titles.len())
            .header(20.0, |mut header| {
                for title in &titles {
                    header.col(|ui| {
                        ui.strong(title);
                    });
                }
            })
            .body(|mut body| {
                for row in &check.rows {
                    let broken = row.broken();
                    body.row(18.0, |mut table_row| {
                        for (column, cell) in cells(row).iter().enumerate() {
                            table_row.col(|ui| {
                                let text = egui::RichText::new(cell).monospace();
                                // A broken setting's counts in red.
                                let text = if broken && (2..=3).contains(&column) {
                                    text.color(egui::Color32::LIGHT_RED)
                                } else {
                                    text
                                };
                                ui.label(text);
                            });
                        }
                    });
                }
            });
    });
}
