//! The plots' curves of the model files the view shows: angular falloff, floor profile and
//! polar lobe of each, evaluated on the viewport's GPU in f32 through
//! [`crate::analysis::model_curves`] (a user's code has no f64 mirror), named after the model
//! with " (GPU f32)".
//!
//! One [`LobeEvaluator`] is built per file content (a hot reload builds a new one) and each
//! curve is a background job ([`KeyedJob`]) under what it depends on (content, values, and the
//! scene inputs of that curve: none for the falloff, the light, camera, floor and strength for
//! the profile, the incidence for the polar lobe), so that a frame where none of them changed
//! does no GPU work, and a frame where one did never waits for the GPU: the curve's last result
//! stays shown until the new one is there.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, PoisonError};

use eframe::egui;

use super::choice_labels::{Resolved, file_color};
use super::keyed_job::KeyedJob;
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

/// The legend and hover name of a model file's curves: a BRDF's curves are f · N·L (what the
/// floor shows) and an RGB model's its luminance, and they say so: `Lambert + GGX (f · N·L,
/// luminance, Rec. 709; GPU f32)`.
#[must_use]
pub fn curve_name(file: &ModelFile) -> String {
    let lit = if file.header.returns == crate::model_file::Returns::Brdf {
        "f · N·L, "
    } else {
        ""
    };
    if file.returns_rgb {
        format!("{} ({lit}luminance, Rec. 709; GPU f32)", file.header.name)
    } else {
        format!("{} ({lit}GPU f32)", file.header.name)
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

/// The model files' evaluators, by content hash, shared with the background jobs that use them
/// (one pipeline per content, built on the first job that needs it).
type Evaluators = Arc<Mutex<HashMap<u64, Arc<Result<LobeEvaluator, String>>>>>;

/// The evaluator of `file` from `evaluators`, built on `gpu` if it is not there.
fn evaluator_for(
    evaluators: &Evaluators,
    gpu: &GpuContext,
    file: &ModelFile,
) -> Arc<Result<LobeEvaluator, String>> {
    let mut map = evaluators.lock().unwrap_or_else(PoisonError::into_inner);
    Arc::clone(
        map.entry(file.content_hash)
            .or_insert_with(|| Arc::new(LobeEvaluator::new(gpu, file).map_err(|e| e.to_string()))),
    )
}

/// One curve of `file` at `params`, evaluated by `curve` on its evaluator from `evaluators`.
fn evaluate<T>(
    evaluators: &Evaluators,
    gpu: &GpuContext,
    file: &ModelFile,
    params: &[f64],
    curve: impl FnOnce(ModelLobe<'_>) -> Result<T, String>,
) -> Result<T, String> {
    let evaluator = evaluator_for(evaluators, gpu, file);
    match evaluator.as_ref() {
        Ok(evaluator) => curve(ModelLobe { evaluator, params }),
        Err(e) => Err(e.clone()),
    }
}

/// What a curve's background job evaluates: the file at its values on the viewport's device.
struct CurveJob<'a> {
    ctx: &'a egui::Context,
    evaluators: &'a Evaluators,
    gpu: &'a GpuContext,
    file: &'a ModelFile,
    params: &'a [f64],
}

impl CurveJob<'_> {
    /// Starts `job` for `key` on a background thread: `curve` on the file's evaluator.
    fn start<K, T>(
        &self,
        job: &mut KeyedJob<K, Result<T, String>>,
        key: K,
        curve: impl FnOnce(&GpuContext, ModelLobe<'_>) -> Result<T, String> + Send + 'static,
    ) where
        K: Clone + PartialEq + Send + 'static,
        T: Clone + Send + 'static,
    {
        let (evaluators, gpu, file, params) = (
            Arc::clone(self.evaluators),
            self.gpu.clone(),
            self.file.clone(),
            self.params.to_vec(),
        );
        job.start(self.ctx, key, move |_| {
            evaluate(&evaluators, &gpu, &file, &params, |lobe| curve(&gpu, lobe))
        });
    }
}

/// The background jobs of one shown model file's three curves, each under the key of what it
/// depends on.
#[derive(Default)]
struct FileJobs {
    falloff: KeyedJob<LobeKey, Result<Curve, String>>,
    profile: KeyedJob<(LobeKey, ProfileInputs), Result<Curve, String>>,
    polar: KeyedJob<(LobeKey, u64), Result<Polar, String>>,
}

impl FileJobs {
    fn runs(&self) -> u64 {
        self.falloff.runs() + self.profile.runs() + self.polar.runs()
    }

    fn is_running(&self) -> bool {
        self.falloff.is_running() || self.profile.is_running() || self.polar.is_running()
    }

    /// Starts a job for each curve whose inputs differ from its last job's.
    fn start_changed(
        &mut self,
        job: &CurveJob<'_>,
        scene: &Scene,
        profile_inputs: &ProfileInputs,
        incidence: f64,
        lit: bool,
    ) {
        let key: LobeKey = (
            job.file.content_hash,
            job.params.iter().map(|p| p.to_bits()).collect(),
        );
        if self.falloff.wants(&key) {
            job.start(&mut self.falloff, key.clone(), |gpu, lobe| {
                model_angular_falloff(gpu, lobe, PLOT_POINTS).map_err(|e| e.to_string())
            });
        }
        let profile_key = (key.clone(), profile_inputs.clone());
        if self.profile.wants(&profile_key) {
            let scene = scene.clone();
            job.start(&mut self.profile, profile_key, move |gpu, lobe| {
                model_floor_profile(gpu, lobe, &scene, PLOT_POINTS).map_err(|e| e.to_string())
            });
        }
        let polar_key = (key, incidence.to_bits());
        if lit && self.polar.wants(&polar_key) {
            job.start(&mut self.polar, polar_key, move |gpu, lobe| {
                model_polar_lobe(gpu, lobe, incidence, PLOT_POINTS).map_err(|e| e.to_string())
            });
        }
    }

    /// The last results of the file `scene.model_files[index]` (`file`), as the plots draw them.
    fn curves(&self, scene: &Scene, index: usize, file: &ModelFile, lit: bool) -> FileCurves {
        let hash = file.content_hash;
        let falloff = kept(&self.falloff, hash, |k| k.0).unwrap_or(Ok(Curve::default()));
        let profile = kept(&self.profile, hash, |k| k.0.0).unwrap_or(Ok(Curve::default()));
        let polar = if lit {
            kept(&self.polar, hash, |k| k.0.0).unwrap_or(Ok(Vec::new()))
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
        // The floor profile is what the floor shows: the file's specular scale (a fit's "also
        // match the peak") applies; the falloff and polar lobes are the model's own.
        let scale = scene
            .model_files
            .get(index)
            .map_or(1.0, |r| r.specular_scale);
        let mut profile = profile.unwrap_or_default();
        for point in &mut profile.points {
            point[1] *= scale;
        }
        FileCurves {
            index,
            name: curve_name(file),
            color: file_color(index),
            falloff: falloff.unwrap_or_default(),
            profile,
            polar: polar.unwrap_or_default(),
            error,
        }
    }
}

/// The last finished result of `job` if it was computed for the file content `hash` (a newer
/// one may be running for other values: the last stays shown meanwhile); none for another
/// content.
fn kept<K: Clone + PartialEq + Send + 'static, T: Clone + Send + 'static>(
    job: &KeyedJob<K, Result<T, String>>,
    hash: u64,
    content_of: impl Fn(&K) -> u64,
) -> Option<Result<T, String>> {
    match (job.result_key(), job.result()) {
        (Some(key), Some(result)) if content_of(key) == hash => Some(result.clone()),
        _ => None,
    }
}

/// The model files' evaluators and curves, kept between frames and computed in the
/// background: a frame starts a job only for a curve whose inputs changed, and shows each
/// curve's last result meanwhile, so the UI thread never waits for the GPU.
#[derive(Default)]
pub struct ModelCurves {
    evaluators: Evaluators,
    /// The jobs of each shown model file, by its index in the scene.
    files: HashMap<usize, FileJobs>,
    /// Jobs started for files no longer shown (their runs still count).
    dropped_runs: u64,
}

impl ModelCurves {
    /// How many curves were evaluated on the GPU so far (a frame with nothing changed adds
    /// none).
    #[must_use]
    pub fn evaluations(&self) -> u64 {
        self.dropped_runs + self.files.values().map(FileJobs::runs).sum::<u64>()
    }

    /// Whether a curve is being evaluated in the background.
    #[must_use]
    pub fn is_running(&self) -> bool {
        self.files.values().any(FileJobs::is_running)
    }

    /// The curves of every model file `scene` shows (its single view's, or its left and right
    /// pair's), from `models`: each curve's last result, and a background job on `gpu` for a
    /// curve whose inputs changed (`ctx` repaints when it is done). Jobs and evaluators of files
    /// no longer shown are dropped.
    pub fn shown(
        &mut self,
        ctx: &egui::Context,
        gpu: &GpuContext,
        scene: &Scene,
        models: &Resolved,
    ) -> Vec<FileCurves> {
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
        self.evaluators
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .retain(|hash, _| hashes.contains(hash));
        let indices: Vec<usize> = shown.iter().map(|(i, _, _)| *i).collect();
        let gone: u64 = self
            .files
            .iter()
            .filter(|(i, _)| !indices.contains(i))
            .map(|(_, jobs)| jobs.runs())
            .sum();
        self.dropped_runs += gone;
        self.files.retain(|i, _| indices.contains(i));
        let profile_inputs = ProfileInputs::of(scene);
        let incidence = incidence_deg(scene);
        let mut curves = Vec::new();
        // The polar lobe exists only for a light above the horizon.
        let lit = incidence.is_finite() && incidence < 90.0;
        for (index, file, params) in shown {
            let jobs = self.files.entry(index).or_default();
            let job = CurveJob {
                ctx,
                evaluators: &self.evaluators,
                gpu,
                file,
                params,
            };
            jobs.start_changed(&job, scene, &profile_inputs, incidence, lit);
            curves.push(jobs.curves(scene, index, file, lit));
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
