//! The plots' curves of the model files the view shows: angular falloff, floor profile and
//! polar lobe of each, evaluated on the viewport's GPU in f32 through
//! [`crate::analysis::model_curves`] (a user's code has no f64 mirror), named after the model
//! with " (GPU f32)".
//!
//! One [`LobeEvaluator`] is built per file content (a hot reload builds a new one) and each
//! curve is kept under what it depends on (content, values, and the scene inputs of that curve:
//! none for the falloff, the light, camera, floor and strength for the profile, the incidence
//! for the polar lobe), so that a frame where none of them changed does no GPU work.

use std::collections::HashMap;

use eframe::egui;

use super::choice_labels::{Resolved, file_color};
use crate::analysis::PLOT_POINTS;
use crate::analysis::falloff::Curve;
use crate::analysis::matching::incidence_deg;
use crate::analysis::model_curves::{
    ModelLobe, model_angular_falloff, model_floor_profile, model_polar_lobe,
};
use crate::gpu::GpuContext;
use crate::gpu::lobe_eval::LobeEvaluator;
use crate::model_file::ModelFile;
use crate::scene::{ModelChoice, Scene};

/// The curves of one shown model file, as the plots draw them.
#[derive(Clone, Debug, PartialEq)]
pub struct FileCurves {
    /// The file's index in the scene's `model_files`.
    pub index: usize,
    /// The curves' name in legends and hover text: the `@model` name and " (GPU f32)"
    /// ([`curve_name`]).
    pub name: String,
    /// The file's colour.
    pub color: egui::Color32,
    /// The angular falloff, x = α in degrees (empty when it failed).
    pub falloff: Curve,
    /// The floor profile along the built-in profile's line (empty when it failed or the line
    /// misses the floor).
    pub profile: Curve,
    /// The polar lobe's points (empty when it failed or the light is at or below the horizon).
    pub polar: Vec<[f64; 2]>,
    /// Why a curve could not be evaluated, if one could not.
    pub error: Option<String>,
}

/// The legend and hover name of a model file's curves; an RGB model's curves are its luminance
/// and say so: `Lambert + GGX (luminance, Rec. 709; GPU f32)`.
#[must_use]
pub fn curve_name(file: &ModelFile) -> String {
    if file.returns_rgb {
        format!("{} (luminance, Rec. 709; GPU f32)", file.header.name)
    } else {
        format!("{} (GPU f32)", file.header.name)
    }
}

/// A model file's content and values, as the curves' keys hold them.
type LobeKey = (u64, Vec<u64>);

/// What a model file's floor profile depends on besides the lobe: the light, the camera (its
/// line's direction), the floor and the strength, each float by its bits (so that every change
/// is a new key, and equal inputs one key).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
struct ProfileInputs {
    light: [u32; 3],
    camera: [u32; 8],
    floor: [u32; 2],
    specular_strength: u32,
}

impl ProfileInputs {
    fn of(scene: &Scene) -> Self {
        let c = &scene.camera;
        Self {
            light: scene.light.position.to_array().map(f32::to_bits),
            camera: [
                c.position.x,
                c.position.y,
                c.position.z,
                c.yaw_deg,
                c.pitch_deg,
                c.fov_y_deg,
                c.near,
                c.far,
            ]
            .map(f32::to_bits),
            floor: [scene.floor.height, scene.floor.size].map(f32::to_bits),
            specular_strength: scene.material.specular_strength.to_bits(),
        }
    }
}

/// A polar lobe's points.
type Polar = Vec<[f64; 2]>;

/// The model files' evaluators and curves, kept between frames.
#[derive(Default)]
pub struct ModelCurves {
    evaluators: HashMap<u64, Result<LobeEvaluator, String>>,
    falloff: HashMap<LobeKey, Result<Curve, String>>,
    profile: HashMap<(LobeKey, ProfileInputs), Result<Curve, String>>,
    polar: HashMap<(LobeKey, u64), Result<Polar, String>>,
    evaluations: u64,
}

impl ModelCurves {
    /// How many curves were evaluated on the GPU so far (a frame with nothing changed adds
    /// none).
    #[must_use]
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// The curves of every model file `scene` shows (its single view's, or its left and right
    /// pair's), from `models`, evaluated on `gpu` where not kept from an earlier frame. Curves
    /// and evaluators no longer shown are dropped.
    pub fn shown(&mut self, gpu: &GpuContext, scene: &Scene, models: &Resolved) -> Vec<FileCurves> {
        let shown: Vec<(usize, &ModelFile, &[f64])> = scene
            .choices_shown()
            .into_iter()
            .filter_map(|choice| match choice {
                ModelChoice::File(index) => models
                    .get(index)
                    .and_then(Option::as_ref)
                    .map(|(file, params)| (index, file, params.as_slice())),
                ModelChoice::Builtin(_) => None,
            })
            .collect();
        let hashes: Vec<u64> = shown.iter().map(|(_, f, _)| f.content_hash).collect();
        self.evaluators.retain(|hash, _| hashes.contains(hash));
        self.falloff.retain(|(hash, _), _| hashes.contains(hash));
        self.profile
            .retain(|((hash, _), _), _| hashes.contains(hash));
        self.polar.retain(|((hash, _), _), _| hashes.contains(hash));
        let profile_inputs = ProfileInputs::of(scene);
        let incidence = incidence_deg(scene);
        let mut curves = Vec::new();
        for (index, file, params) in shown {
            let key: LobeKey = (
                file.content_hash,
                params.iter().map(|p| p.to_bits()).collect(),
            );
            let evaluator = self
                .evaluators
                .entry(file.content_hash)
                .or_insert_with(|| LobeEvaluator::new(gpu, file).map_err(|e| e.to_string()));
            let Ok(evaluator) = evaluator else {
                curves.push(FileCurves {
                    index,
                    name: curve_name(file),
                    color: file_color(index),
                    falloff: Curve::default(),
                    profile: Curve::default(),
                    polar: Vec::new(),
                    error: evaluator.as_ref().err().cloned(),
                });
                continue;
            };
            let lobe = ModelLobe { evaluator, params };
            let falloff = self
                .falloff
                .entry(key.clone())
                .or_insert_with(|| {
                    self.evaluations += 1;
                    model_angular_falloff(gpu, lobe, PLOT_POINTS).map_err(|e| e.to_string())
                })
                .clone();
            let profile = self
                .profile
                .entry((key.clone(), profile_inputs.clone()))
                .or_insert_with(|| {
                    self.evaluations += 1;
                    model_floor_profile(gpu, lobe, scene, PLOT_POINTS).map_err(|e| e.to_string())
                })
                .clone();
            let polar = if incidence.is_finite() && incidence < 90.0 {
                self.polar
                    .entry((key, incidence.to_bits()))
                    .or_insert_with(|| {
                        self.evaluations += 1;
                        model_polar_lobe(gpu, lobe, incidence, PLOT_POINTS)
                            .map_err(|e| e.to_string())
                    })
                    .clone()
            } else {
                Ok(Vec::new())
            };
            let error = [
                falloff.as_ref().err(),
                profile.as_ref().err(),
                polar.as_ref().err(),
            ]
            .into_iter()
            .flatten()
            .next()
            .cloned();
            curves.push(FileCurves {
                index,
                name: curve_name(file),
                color: file_color(index),
                falloff: falloff.unwrap_or_default(),
                profile: profile.unwrap_or_default(),
                polar: polar.unwrap_or_default(),
                error,
            });
        }
        curves
    }
}

/// The value of `curve` at `x`, linear between its points (None outside them).
#[must_use]
pub fn value_at(curve: &Curve, x: f64) -> Option<f64> {
    let points = &curve.points;
    // The first point past x, and the one before it (at or before x).
    let i = points.partition_point(|p| p[0] <= x);
    match (i.checked_sub(1).and_then(|j| points.get(j)), points.get(i)) {
        (Some(a), Some(b)) => {
            let t = (x - a[0]) / (b[0] - a[0]);
            Some(a[1] + t * (b[1] - a[1]))
        }
        // At the last point itself.
        (Some(a), None) if a[0] >= x => Some(a[1]),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_rgb_models_curves_say_they_are_its_luminance() {
        let body = "fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>) -> ";
        let grey = crate::model_file::parse_model(
            &format!("// @model Grey\n{body}f32 {{ return 1.0; }}\n"),
            "grey.wgsl",
        )
        .expect("valid");
        let rgb = crate::model_file::parse_model(
            &format!("// @model Tinted\n{body}vec3<f32> {{ return vec3<f32>(1.0, 0.5, 0.0); }}\n"),
            "tinted.wgsl",
        )
        .expect("valid");
        assert_eq!(curve_name(&grey), "Grey (GPU f32)");
        assert_eq!(curve_name(&rgb), "Tinted (luminance, Rec. 709; GPU f32)");
    }

    #[test]
    fn value_at_interpolates_between_points() {
        let curve = Curve {
            points: vec![[0.0, 1.0], [2.0, 3.0], [4.0, 3.0]],
        };
        assert_eq!(value_at(&curve, 1.0), Some(2.0));
        assert_eq!(value_at(&curve, 0.0), Some(1.0));
        assert_eq!(value_at(&curve, 4.0), Some(3.0));
        assert_eq!(value_at(&curve, 5.0), None);
        assert_eq!(value_at(&curve, -1.0), None);
    }
}
