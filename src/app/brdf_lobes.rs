//! The lobes the BRDF views (the slice and albedo windows) show, taken from the scene as plain
//! owned data ([`ShownLobe`]) so that a background job can evaluate them: each side of the view
//! as the viewport shades it ([`scene_sides`]: a model file that is not loaded shows its place's
//! built-in model), with a key of everything its values depend on ([`LobeKey`]).

use eframe::egui;

use super::choice_labels::{Resolved, file_color};
use super::model_color;
use crate::analysis::brdf_lobe::BrdfLobe;
use crate::analysis::model_curves::ModelLobe;
use crate::gpu::GpuContext;
use crate::gpu::floor::sides::{SideModel, scene_sides};
use crate::gpu::lobe_eval::{LobeEvalError, LobeEvaluator};
use crate::model_file::ModelFile;
use crate::scene::{ModelChoice, Scene, ViewMode};
use crate::shading::Model;

/// What a lobe's values depend on, floats by their bits: a built-in model's exponent and
/// normalization, a model file's content and values.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum LobeKey {
    /// A built-in model, its exponent's bits and whether it is normalized.
    Builtin(Model, u64, bool),
    /// A model file's content hash and its values' bits.
    File(u64, Vec<u64>),
}

/// A lobe as a background job takes it.
#[derive(Clone, Debug)]
pub enum OwnedLobe {
    /// A built-in model (f64 mirror).
    Builtin {
        /// Phong or Blinn-Phong.
        model: Model,
        /// The scene's exponent for it.
        shininess: f64,
        /// The scene's normalization flag.
        normalized: bool,
    },
    /// A model file with its values in header order (GPU f32).
    File {
        /// The checked file.
        file: ModelFile,
        /// One value per parameter.
        params: Vec<f64>,
    },
}

/// One side's lobe and the colour its labels and curves take.
#[derive(Clone, Debug)]
pub struct ShownLobe {
    /// The lobe.
    pub lobe: OwnedLobe,
    /// Its colour (Phong orange, Blinn-Phong blue, a model file's place colour).
    pub color: egui::Color32,
}

impl ShownLobe {
    /// The key of its values.
    #[must_use]
    pub fn key(&self) -> LobeKey {
        match &self.lobe {
            OwnedLobe::Builtin {
                model,
                shininess,
                normalized,
            } => LobeKey::Builtin(*model, shininess.to_bits(), *normalized),
            OwnedLobe::File { file, params } => LobeKey::File(
                file.content_hash,
                params.iter().map(|p| p.to_bits()).collect(),
            ),
        }
    }
}

/// The lobes of the view's sides: one in single view, the left and the right otherwise (both,
/// even where they are the same model: their difference is then 0).
#[must_use]
pub fn side_lobes(scene: &Scene, resolved: &Resolved) -> Vec<ShownLobe> {
    let sides = scene_sides(scene, resolved);
    let choices = scene.side_choices();
    let count = if scene.view.mode == ViewMode::Single {
        1
    } else {
        2
    };
    sides
        .iter()
        .zip(choices)
        .take(count)
        .map(|(side, choice)| match side {
            SideModel::Builtin(model) => ShownLobe {
                lobe: OwnedLobe::Builtin {
                    model: *model,
                    shininess: f64::from(scene.material.shininess(*model)),
                    normalized: scene.material.normalized,
                },
                color: model_color(*model),
            },
            SideModel::Custom(custom) => ShownLobe {
                lobe: OwnedLobe::File {
                    file: custom.file.clone(),
                    params: custom.params.to_vec(),
                },
                color: match choice {
                    ModelChoice::File(index) => file_color(index),
                    ModelChoice::Builtin(model) => model_color(model),
                },
            },
        })
        .collect()
}

/// The lobes the view shows, each once (a pair of one model is one lobe).
#[must_use]
pub fn distinct_lobes(scene: &Scene, resolved: &Resolved) -> Vec<ShownLobe> {
    let mut lobes = side_lobes(scene, resolved);
    let keys: Vec<LobeKey> = lobes.iter().map(ShownLobe::key).collect();
    let mut index = 0;
    lobes.retain(|_| {
        index += 1;
        !keys[..index - 1].contains(&keys[index - 1])
    });
    lobes
}

/// `work` on each of `lobes` in turn, a model file on `gpu` (its evaluator built for the
/// job), in order; the first failure as text.
///
/// # Errors
/// No GPU for a model file, its pipeline not built, or its evaluation failed.
pub fn evaluate_lobes<T>(
    gpu: Option<&GpuContext>,
    lobes: &[ShownLobe],
    mut work: impl FnMut(&BrdfLobe<'_>) -> Result<T, LobeEvalError>,
) -> Result<Vec<T>, String> {
    lobes
        .iter()
        .map(|shown| match &shown.lobe {
            OwnedLobe::Builtin {
                model,
                shininess,
                normalized,
            } => work(&BrdfLobe::Builtin {
                model: *model,
                shininess: *shininess,
                normalized: *normalized,
            })
            .map_err(|e| e.to_string()),
            OwnedLobe::File { file, params } => {
                let gpu = gpu.ok_or("no GPU: a model file is evaluated on the GPU")?;
                let evaluator = LobeEvaluator::new(gpu, file).map_err(|e| e.to_string())?;
                let name = file.describe(params);
                work(&BrdfLobe::File {
                    gpu,
                    lobe: ModelLobe {
                        evaluator: &evaluator,
                        params,
                    },
                    name: &name,
                    normalized: file.header.value_is_brdf(),
                })
                .map_err(|e| e.to_string())
            }
        })
        .collect()
}
