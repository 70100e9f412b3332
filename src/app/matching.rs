//! The "Match" controls: fit the Blinn-Phong exponent that best reproduces the Phong lobe, over
//! the plane-of-incidence falloff or over the floor pixels in view.

use eframe::egui;

use crate::analysis::matching::{self, Fit};
use crate::scene::Scene;

/// Pixel grid the floor-pixel fit samples (the camera's view at this size).
const PIXEL_FIT_SIZE: [u32; 2] = [160, 120];

/// The last fit and what it was computed for.
#[derive(Clone, Debug, Default)]
pub struct MatchState {
    /// The fit, with the fixed-ratio residuals (k = 2, 3, 4) for comparison.
    pub result: Option<MatchResult>,
}

/// A fit and its comparison with the rule-of-thumb ratios.
#[derive(Clone, Debug)]
pub struct MatchResult {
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
        over: "floor pixels",
        fit,
        phong_shininess: n,
        incidence_deg: matching::incidence_deg(scene),
        fixed,
    }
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
            let Some(result) = &state.result else {
                return;
            };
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
            if fit.blinn_phong_shininess.is_finite()
                && ui.button("Use the fitted exponent").clicked()
            {
                scene.material.link = false;
                scene.material.blinn_phong_shininess = fit.blinn_phong_shininess as f32;
            }
        });
}
