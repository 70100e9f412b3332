//! The "Match" controls: fit the Blinn-Phong exponent that best reproduces the Phong lobe, over
//! the plane-of-incidence falloff or over the floor pixels in view. Each fit says what it
//! measures, a result whose inputs changed is marked stale, and the fitted lobe is drawn against
//! Phong's so that the residual is seen, not only read.

use eframe::egui;
use egui_plot::{Legend, Line, Plot, PlotPoints};

use crate::analysis::falloff;
use crate::analysis::matching::{self, Fit};
use crate::scene::{Camera, Floor, Light, Scene};
use crate::shading::Model;

use super::model_color;

/// What the plane-of-incidence fit measures, in one line.
const ANGULAR_MEANING: &str =
    "Plane of incidence: the lobe's shape in the plane of L and R, the same for every camera.";
/// What the floor-pixel fit measures, in one line.
const PIXELS_MEANING: &str =
    "Floor pixels: the highlight this camera's pixels show, directions out of that plane too.";
/// Points per curve of the residual plot.
const CURVE_POINTS: usize = 400;

/// Pixel grid the floor-pixel fit samples (the camera's view at this size).
const PIXEL_FIT_SIZE: [u32; 2] = [160, 120];

/// The last fit and what it was computed for.
#[derive(Clone, Debug, Default)]
pub struct MatchState {
    /// The fit, with the fixed-ratio residuals (k = 2, 3, 4) for comparison.
    pub result: Option<MatchResult>,
}

/// The parts of the scene a fit depends on. The Blinn-Phong exponent is not one of them: it is
/// what the fit proposes, so applying the result leaves it current.
#[derive(Clone, Debug, PartialEq)]
pub struct FitInputs {
    /// The light, which sets the incidence and the highlight.
    pub light: Light,
    /// The camera, whose pixels the floor-pixel fit samples and which sets the mirror point.
    pub camera: Camera,
    /// The floor, whose plane and square the pixels lie on.
    pub floor: Floor,
    /// The Phong exponent matched.
    pub phong_shininess: f32,
}

impl FitInputs {
    /// The inputs as `scene` has them now.
    #[must_use]
    pub fn of(scene: &Scene) -> Self {
        Self {
            light: scene.light.clone(),
            camera: scene.camera.clone(),
            floor: scene.floor.clone(),
            phong_shininess: scene.material.phong_shininess,
        }
    }
}

/// A fit and its comparison with the rule-of-thumb ratios.
#[derive(Clone, Debug)]
pub struct MatchResult {
    /// What the fit was computed from.
    pub inputs: FitInputs,
    /// "plane of incidence" or "floor pixels".
    pub over: &'static str,
    /// The fit.
    pub fit: Fit,
    /// The Phong exponent it matched.
    pub phong_shininess: f64,
    /// The light's incidence angle used (degrees).
    pub incidence_deg: f64,
    /// (k, rms, max) at the fixed ratios 2, 3, 4.
    pub fixed: Vec<(f64, f64, f64)>,
}

/// Fits over the plane-of-incidence falloff at the scene's incidence angle.
#[must_use]
pub fn match_angular(scene: &Scene) -> MatchResult {
    let n = f64::from(scene.material.phong_shininess);
    let incidence = matching::incidence_deg(scene);
    let fit = matching::fit_angular(n, incidence);
    let fixed = [2.0, 3.0, 4.0]
        .into_iter()
        .map(|k| {
            let (rms, max) = matching::residual_at_ratio(n, incidence, k);
            (k, rms, max)
        })
        .collect();
    MatchResult {
        inputs: FitInputs::of(scene),
        over: "plane of incidence",
        fit,
        phong_shininess: n,
        incidence_deg: incidence,
        fixed,
    }
}

/// Fits over the floor pixels the camera sees.
#[must_use]
pub fn match_pixels(scene: &Scene) -> MatchResult {
    let n = f64::from(scene.material.phong_shininess);
    let [w, h] = PIXEL_FIT_SIZE;
    let fit = matching::fit_scene_pixels(scene, w, h);
    let configs = matching::floor_configs(scene, w, h, 1);
    let phong: Vec<f64> = configs
        .iter()
        .map(|&(normal, l, v)| {
            crate::shading::light_terms(normal, l, v, crate::shading::Model::Phong, n, false)
                .specular
        })
        .collect();
    let fixed = [2.0, 3.0, 4.0]
        .into_iter()
        .map(|k| {
            let (rms, max) = matching::pixel_residual(&phong, &configs, k * n);
            (k, rms, max)
        })
        .collect();
    MatchResult {
        inputs: FitInputs::of(scene),
        over: "floor pixels",
        fit,
        phong_shininess: n,
        incidence_deg: matching::incidence_deg(scene),
        fixed,
    }
}

impl MatchResult {
    /// Whether `scene` differs from what the fit was computed from (light, camera, floor, Phong
    /// exponent; a scene reset changes them too).
    #[must_use]
    pub fn is_stale(&self, scene: &Scene) -> bool {
        self.inputs != FitInputs::of(scene)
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
                plot.line(
                    Line::new(
                        format!("{} {n:.3}", model.name()),
                        PlotPoints::from(curve.points),
                    )
                    .color(model_color(model))
                    .allow_band(false),
                );
            }
        });
}

/// Shows the match controls and the last result; may set the Blinn-Phong exponent.
pub fn show(ui: &mut egui::Ui, scene: &mut Scene, state: &mut MatchState) {
    egui::CollapsingHeader::new("Match Blinn-Phong to Phong")
        .default_open(false)
        .show(ui, |ui| {
            ui.horizontal(|ui| {
                if ui
                    .button("Match: plane of incidence")
                    .on_hover_text("Least squares over the falloff in the plane of incidence")
                    .clicked()
                {
                    state.result = Some(match_angular(scene));
                }
                if ui
                    .button("Match: floor pixels")
                    .on_hover_text("Least squares over the floor pixels in view")
                    .clicked()
                {
                    state.result = Some(match_pixels(scene));
                }
            });
            ui.label(ANGULAR_MEANING);
            ui.label(PIXELS_MEANING);
            let Some(result) = &state.result else {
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
                result.over,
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
            ui.label(
                "In-plane lobes, Phong against the fitted Blinn-Phong (the gap is the residual):",
            );
            residual_plot(ui, result);
            if fit.blinn_phong_shininess.is_finite()
                && ui
                    .add_enabled(!stale, egui::Button::new("Use the fitted exponent"))
                    .clicked()
            {
                scene.material.link = false;
                scene.material.blinn_phong_shininess = fit.blinn_phong_shininess as f32;
            }
        });
}
