//! The "Match" controls: fit the Blinn-Phong exponent that best reproduces the Phong lobe, over
//! the plane-of-incidence falloff or over the floor pixels in view. Each fit says what it
//! measures, a result whose inputs changed is marked stale, and the fitted lobe is drawn against
//! Phong's so that the residual is seen, not only read.
//!
//! With a model file that has a parameter loaded, the section also fits that parameter to
//! Blinn-Phong (or Phong) at an exponent, over the plane of incidence or the floor pixels
//! ([`crate::experiments::model_fit`]), on a background thread on the viewport's device, and
//! "Use" sets the fitted value in the scene.

use std::time::{Duration, Instant};

use eframe::egui;
use egui_plot::{Legend, Line, Plot, PlotPoints};

pub use crate::analysis::scene_fit::FitOver;
use crate::analysis::scene_fit::{
    FitInputs, MatchResult, PIXEL_FIT_SIZE, match_angular, match_pixels,
};
use crate::analysis::{falloff, matching};
use crate::experiments::model_fit::{self, ParamFit};
use crate::gpu::GpuContext;
use crate::scene::Scene;
use crate::shading::Model;

use super::choice_labels::{Resolved, file_color};
use super::job::{Job, is_running};
use super::model_color;
use super::panel_env::{PanelEnv, PanelSection};

/// What the plane-of-incidence fit measures, in one line.
const ANGULAR_MEANING: &str =
    "Plane of incidence: the lobe's shape in the plane of L and R, the same for every camera.";
/// What the floor-pixel fit measures, in one line.
const PIXELS_MEANING: &str =
    "Floor pixels: the highlight this camera's pixels show, directions out of that plane too.";
/// Points per curve of the residual plot.
const CURVE_POINTS: usize = 400;

/// The last fit and what it was computed for.
#[derive(Default)]
pub struct MatchState {
    /// The fit, with the fixed-ratio residuals (k = 2, 3, 4) for comparison.
    pub result: Option<MatchResult>,
    /// The fit of a model file's parameter.
    pub model: ModelFitState,
}

/// A model file parameter's fit and what it was computed for.
#[derive(Clone, Debug)]
pub struct ModelFitResult {
    /// The model file's index in the scene.
    pub file: usize,
    /// The model's `@model` name.
    pub model_name: String,
    /// The fitted parameter, its value and residual.
    pub fit: ParamFit,
    /// The lobe matched and its exponent.
    pub target: (Model, f64),
    /// Where it was fitted.
    pub over: FitOver,
    /// The light's incidence angle (degrees), which the plane fit used.
    pub incidence_deg: f64,
    /// How long the fit took.
    pub took: Duration,
    /// What the fit was computed from (the light, camera and floor): once the scene differs,
    /// the result is stale.
    pub inputs: FitInputs,
    /// Whether "Use" also sets the model file's specular scale to the fit's peak scale.
    pub match_peak: bool,
}

/// The choices of the model-file fit and its job.
pub struct ModelFitState {
    /// The model file fitted, by its index in the scene.
    pub file: usize,
    /// The parameter fitted, by its index in the file's header.
    pub param: usize,
    /// The built-in lobe matched.
    pub target: Model,
    /// Its exponent: the scene's exponent of that model until edited here.
    pub exponent: f64,
    /// Whether the exponent was edited here (else it follows the scene's).
    pub exponent_edited: bool,
    /// Where the lobes are compared.
    pub over: FitOver,
    /// Also match the peak: "Use" sets the model file's specular scale so that the fitted lobe
    /// peaks as bright as the target on the floor, not only shaped like it.
    pub match_peak: bool,
    job: Option<Job<Result<ModelFitResult, String>>>,
}

impl Default for ModelFitState {
    fn default() -> Self {
        Self {
            file: 0,
            param: 0,
            target: Model::BlinnPhong,
            exponent: 32.0,
            exponent_edited: false,
            over: FitOver::Plane,
            match_peak: false,
            job: None,
        }
    }
}

impl ModelFitState {
    /// Whether a fit is running.
    #[must_use]
    pub fn is_running(&self) -> bool {
        is_running(self.job.as_ref())
    }

    /// The last finished fit (or why it failed), if any.
    #[must_use]
    pub fn result(&self) -> Option<Result<ModelFitResult, String>> {
        self.job
            .as_ref()
            .and_then(|job| job.with_result(Clone::clone))
    }

    /// Starts the fit of the chosen parameter of `resolved[self.file]` on a background thread
    /// (nothing while one runs or the file is not read).
    pub fn start(
        &mut self,
        ctx: &egui::Context,
        gpu: &GpuContext,
        scene: &Scene,
        resolved: &Resolved,
    ) {
        if self.is_running() {
            return;
        }
        let Some((file, _)) = resolved.get(self.file).and_then(Option::as_ref) else {
            return;
        };
        let (gpu, model, scene) = (gpu.clone(), file.clone(), scene.clone());
        let (index, param, target, exponent, over, match_peak) = (
            self.file,
            self.param,
            self.target,
            self.exponent,
            self.over,
            self.match_peak,
        );
        let incidence_deg = matching::incidence_deg(&scene);
        let inputs = FitInputs::of(&scene);
        self.job = Some(Job::spawn(ctx, move |_| {
            let start = Instant::now();
            let [w, h] = PIXEL_FIT_SIZE;
            let fit = match over {
                FitOver::Plane => {
                    model_fit::fit_param(&gpu, &model, param, target, exponent, incidence_deg)
                }
                FitOver::FloorPixels => model_fit::fit_param_floor(
                    &gpu,
                    &model,
                    param,
                    target,
                    exponent,
                    &scene,
                    (w, h),
                ),
            };
            fit.map(|fit| ModelFitResult {
                file: index,
                model_name: model.header.name.clone(),
                fit,
                target: (target, exponent),
                over,
                incidence_deg,
                took: start.elapsed(),
                inputs,
                match_peak,
            })
            .map_err(|e| e.to_string())
        }));
    }
}

/// An exponent as the panel writes it: the shortest text of its f32 value, the precision the
/// scene keeps (the scene's 65.08889 is not written 65.08889465332031).
fn exponent_text(n: f64) -> String {
    #[allow(clippy::cast_possible_truncation)]
    let n = n as f32;
    n.to_string()
}

/// The button's words: "Fit roughness of GGX to Blinn-Phong 32".
fn fit_label(state: &ModelFitState, resolved: &Resolved) -> Option<String> {
    let (file, _) = resolved.get(state.file).and_then(Option::as_ref)?;
    let param = file.header.params.get(state.param)?;
    Some(format!(
        "Fit {} of {} to {} {}",
        param.name,
        file.header.name,
        state.target.name(),
        exponent_text(state.exponent)
    ))
}

/// The model-file fit: the choices, the button, and the last result with its "Use".
fn model_fit_section(
    ui: &mut egui::Ui,
    scene: &mut Scene,
    state: &mut ModelFitState,
    gpu: Option<&GpuContext>,
    resolved: &Resolved,
) {
    let with_params: Vec<usize> = resolved
        .iter()
        .enumerate()
        .filter(|(_, r)| r.as_ref().is_some_and(|(f, _)| !f.header.params.is_empty()))
        .map(|(i, _)| i)
        .collect();
    let Some(&first) = with_params.first() else {
        return;
    };
    if !with_params.contains(&state.file) {
        state.file = first;
        state.param = 0;
    }
    ui.separator();
    ui.strong("Model files: fit a parameter to a built-in lobe");
    let name_of = |i: usize| {
        resolved
            .get(i)
            .and_then(Option::as_ref)
            .map_or_else(String::new, |(f, _)| f.header.name.clone())
    };
    egui::ComboBox::from_label("model file")
        .selected_text(egui::RichText::new(name_of(state.file)).color(file_color(state.file)))
        .show_ui(ui, |ui| {
            for &i in &with_params {
                if ui
                    .selectable_label(
                        state.file == i,
                        egui::RichText::new(name_of(i)).color(file_color(i)),
                    )
                    .clicked()
                {
                    state.file = i;
                    state.param = 0;
                }
            }
        });
    let params: Vec<String> = resolved
        .get(state.file)
        .and_then(Option::as_ref)
        .map(|(f, _)| f.header.params.iter().map(|p| p.name.clone()).collect())
        .unwrap_or_default();
    if state.param >= params.len() {
        state.param = 0;
    }
    ui.horizontal_wrapped(|ui| {
        if params.len() > 1 {
            egui::ComboBox::from_label("parameter")
                .selected_text(params[state.param].clone())
                .show_ui(ui, |ui| {
                    for (i, name) in params.iter().enumerate() {
                        ui.selectable_value(&mut state.param, i, name);
                    }
                });
        }
        egui::ComboBox::from_label("fitted to")
            .selected_text(state.target.name())
            .show_ui(ui, |ui| {
                for model in Model::ALL {
                    ui.selectable_value(&mut state.target, model, model.name());
                }
            });
        target_exponent(ui, scene, state);
    });
    ui.horizontal_wrapped(|ui| {
        ui.radio_value(&mut state.over, FitOver::Plane, "plane of incidence");
        ui.radio_value(&mut state.over, FitOver::FloorPixels, "floor pixels");
    });
    ui.checkbox(&mut state.match_peak, "also match the peak")
        .on_hover_text(
            "The fit compares shapes, each lobe scaled to a peak of 1. With this, Use also sets \
             the model file's specular scale so that it peaks as bright as the lobe it was \
             fitted to: the pair then looks alike on the floor.",
        );
    let running = state.is_running();
    if let Some(label) = fit_label(state, resolved) {
        let clicked = ui
            // Wrapped: the name and exponent stay whole in a narrow panel.
            .add_enabled(gpu.is_some() && !running, egui::Button::new(label).wrap())
            .on_hover_text(match state.over {
                FitOver::Plane => ANGULAR_MEANING,
                FitOver::FloorPixels => PIXELS_MEANING,
            })
            .clicked();
        if clicked && let Some(gpu) = gpu {
            state.start(ui.ctx(), gpu, scene, resolved);
        }
    }
    if running {
        ui.horizontal(|ui| {
            ui.spinner();
            ui.label("fitting on the GPU…");
        });
        return;
    }
    show_model_fit_result(ui, scene, state);
}

/// The exponent of the lobe matched: the scene's exponent of that model until edited here.
fn target_exponent(ui: &mut egui::Ui, scene: &Scene, state: &mut ModelFitState) {
    if !state.exponent_edited {
        state.exponent = f64::from(scene.material.shininess(state.target));
    }
    let edited = ui
        .add(
            egui::DragValue::new(&mut state.exponent)
                .range(1.0..=100_000.0)
                .speed(0.5)
                .prefix("n "),
        )
        .on_hover_text("The scene's exponent of that model until you set one here")
        .changed();
    state.exponent_edited |= edited;
}

/// The last model-file fit (or why it failed), marked stale once the scene moved on.
fn show_model_fit_result(ui: &mut egui::Ui, scene: &mut Scene, state: &ModelFitState) {
    match state.result() {
        None => {}
        Some(Err(e)) => {
            ui.colored_label(egui::Color32::LIGHT_RED, e);
        }
        Some(Ok(result)) => {
            if result.inputs != FitInputs::of(scene) {
                ui.colored_label(
                    egui::Color32::YELLOW,
                    "Stale: the light, camera or floor changed since this fit. Fit again.",
                );
            }
            show_model_fit(ui, scene, &result);
        }
    }
}

/// A model-file fit's value and residual, and "Use".
fn show_model_fit(ui: &mut egui::Ui, scene: &mut Scene, result: &ModelFitResult) {
    let fit = &result.fit;
    let (target, n) = result.target;
    let incidence = if result.over == FitOver::Plane {
        format!(", incidence {:.1}°", result.incidence_deg)
    } else {
        String::new()
    };
    ui.label(
        egui::RichText::new(format!(
            "{} of {} = {:.4} matches {} {} over {}{incidence} (shapes compared, peaks scaled \
             to 1)",
            fit.name,
            result.model_name,
            fit.value,
            target.name(),
            exponent_text(n),
            result.over.name(),
        ))
        .color(file_color(result.file)),
    );
    ui.label(format!(
        "residual (peak-normalized): RMS {:.3e}, max {:.3e}; fitted in {:.2} s",
        fit.rms,
        fit.max,
        result.took.as_secs_f64()
    ));
    if result.match_peak {
        ui.label(if fit.peak_scale.is_finite() {
            format!(
                "peak matched by a specular scale of ×{:.4} ({} peaks {:.4}× as bright as {} \
                 {} over {})",
                fit.peak_scale,
                result.model_name,
                1.0 / fit.peak_scale,
                target.name(),
                exponent_text(n),
                result.over.name(),
            )
        } else {
            format!(
                "peak not matched: {} returns no value above 0 over {}",
                result.model_name,
                result.over.name()
            )
        });
    }
    if fit.at_range_end {
        ui.colored_label(
            egui::Color32::YELLOW,
            "At an end of the declared range: the model gets no closer within it.",
        );
    }
    let loaded = scene.model_files.get_mut(result.file);
    if ui
        .add_enabled(loaded.is_some(), egui::Button::new("Use"))
        .on_hover_text(if result.match_peak && fit.peak_scale.is_finite() {
            format!(
                "Set {} to {:.4} and the specular scale to ×{:.4} in the scene",
                fit.name, fit.value, fit.peak_scale
            )
        } else {
            format!("Set {} to {:.4} in the scene", fit.name, fit.value)
        })
        .clicked()
        && let Some(reference) = loaded
    {
        reference.params.insert(fit.name.clone(), fit.value);
        if result.match_peak && fit.peak_scale.is_finite() {
            reference.specular_scale = fit.peak_scale;
        }
    }
}

/// Phong's lobe and the fitted Blinn-Phong lobe against α, as the falloff plot draws them: the
/// gap between the two is the residual.
fn residual_plot(ui: &mut egui::Ui, result: &MatchResult) {
    let lobes = [
        (Model::Phong, result.phong_shininess),
        (Model::BlinnPhong, result.fit.blinn_phong_shininess),
    ];
    Plot::new("match residual")
        .height(110.0)
        .legend(Legend::default().position(egui_plot::Corner::RightTop))
        .x_axis_label("α (degrees)")
        .include_x(0.0)
        .include_x(180.0)
        .include_y(0.0)
        .include_y(1.0)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .show(ui, |plot| {
            for (model, n) in lobes {
                let curve = falloff::angular_falloff(model, n, false, CURVE_POINTS);
                // In a narrow panel the curve has more points than the plot has pixel columns.
                let points = super::plots::at_plot_resolution(plot, curve.points);
                plot.line(
                    Line::new(format!("{} {n:.3}", model.name()), PlotPoints::from(points))
                        .color(model_color(model))
                        .allow_band(false),
                );
            }
        });
}

impl PanelSection for MatchState {
    /// Shows the match controls and the last results; may set the Blinn-Phong exponent or a
    /// model file's parameter. The model-file fits run on the viewport's GPU.
    fn ui(&mut self, ui: &mut egui::Ui, env: &mut PanelEnv<'_>) {
        egui::CollapsingHeader::new("Match Blinn-Phong to Phong")
            .default_open(false)
            .show(ui, |ui| {
                builtin_section(ui, env.scene, &mut self.result);
                model_fit_section(ui, env.scene, &mut self.model, env.gpu.gpu(), env.models);
            });
    }
}

/// The built-in fit: its buttons, and the last result with "Use the fitted exponent".
fn builtin_section(ui: &mut egui::Ui, scene: &mut Scene, state: &mut Option<MatchResult>) {
    // Wrapped: in a narrow panel the second button goes to the next row instead of widening
    // the panel's content (and every row under it) past the panel's edge.
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("Match: plane of incidence")
            .on_hover_text("Least squares over the falloff in the plane of incidence")
            .clicked()
        {
            *state = Some(match_angular(scene));
        }
        if ui
            .button("Match: floor pixels")
            .on_hover_text("Least squares over the floor pixels in view")
            .clicked()
        {
            *state = Some(match_pixels(scene));
        }
    });
    ui.label(ANGULAR_MEANING);
    ui.label(PIXELS_MEANING);
    let Some(result) = &*state else {
        return;
    };
    let stale = result.is_stale(scene);
    if stale {
        ui.colored_label(
            egui::Color32::YELLOW,
            "Stale: the light, camera, floor or Phong exponent changed since this fit. \
                     Match again.",
        );
    }
    let fit = &result.fit;
    ui.label(format!(
        "over {}: Blinn-Phong {:.3} = {:.3} × Phong {} (incidence {:.1}°)",
        result.over.name(),
        fit.blinn_phong_shininess,
        fit.blinn_phong_shininess / result.phong_shininess,
        result.phong_shininess,
        result.incidence_deg
    ));
    ui.label(format!(
        "residual: RMS {:.3e}, max {:.3e} ({} samples)",
        fit.rms, fit.max, fit.samples
    ));
    for (k, rms, max) in &result.fixed {
        ui.label(format!("  k = {k}: RMS {rms:.3e}, max {max:.3e}"));
    }
    ui.label("In-plane lobes, Phong against the fitted Blinn-Phong (the gap is the residual):");
    residual_plot(ui, result);
    if fit.blinn_phong_shininess.is_finite()
        && ui
            .add_enabled(!stale, egui::Button::new("Use the fitted exponent"))
            .clicked()
    {
        scene.material.link = false;
        scene.material.blinn_phong_shininess = fit.blinn_phong_shininess as f32;
    }
}
