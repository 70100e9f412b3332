//! The Match fits of a scene, with no UI: the Blinn-Phong exponent that best reproduces the
//! scene's Phong lobe over the plane of incidence ([`match_angular`]) or over the floor pixels
//! its camera sees ([`match_pixels`]), each beside the rule-of-thumb ratios 2, 3 and 4, and
//! what the fit was computed from ([`FitInputs`]), so that a changed scene marks it stale.

use super::matching::{self, Fit};
use crate::scene::{Camera, Floor, Light, Scene};
use crate::shading::{self, Model};

/// Pixel grid the floor-pixel fits sample (the camera's view at this size).
pub const PIXEL_FIT_SIZE: [u32; 2] = [160, 120];

/// Where a fit compares the lobes: the exponent fit here, and a model file's parameter fit
/// (`experiments::model_fit`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FitOver {
    /// The plane of incidence at the scene's incidence angle ([`match_angular`],
    /// `model_fit::fit_param`).
    #[default]
    Plane,
    /// The floor pixels the camera sees ([`match_pixels`], `model_fit::fit_param_floor`).
    FloorPixels,
}

impl FitOver {
    /// The words the section uses.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Plane => "plane of incidence",
            Self::FloorPixels => "floor pixels",
        }
    }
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
    /// Where the lobes were compared.
    pub over: FitOver,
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
        over: FitOver::Plane,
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
        .map(|&(normal, l, v)| shading::light_terms(normal, l, v, Model::Phong, n, false).specular)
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
        over: FitOver::FloorPixels,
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
