//! What shades each side of a frame: a built-in model or a model file ([`SideModel`]), from the
//! scene's choices ([`scene_sides`]). Pure data, no GPU calls.

use super::CustomModel;
use crate::model_file::ModelFile;
use crate::scene::{ModelChoice, Scene, ViewMode};
use crate::shading::Model;

/// What shades one side of the view (the single view has one side, drawn in slot 0).
#[derive(Clone, Copy, Debug)]
pub enum SideModel<'a> {
    /// Phong or Blinn-Phong, by the built-in shader.
    Builtin(Model),
    /// A model file with its values.
    Custom(CustomModel<'a>),
}

/// The sides that show `scene` (left, right; the single view's twice), each model file given
/// by `files[i]` for `scene.model_files[i]` with its values in header order. A choice whose file
/// is not given (not loaded, or broken) shows the built-in model of its place instead: `model` in
/// single view, Phong on the left, Blinn-Phong on the right.
#[must_use]
pub fn scene_sides<'a>(
    scene: &Scene,
    files: &'a [Option<(ModelFile, Vec<f64>)>],
) -> [SideModel<'a>; 2] {
    let fallback = match scene.view.mode {
        ViewMode::Single => [scene.model; 2],
        _ => Model::ALL,
    };
    let choices = scene.side_choices();
    [0, 1].map(|side| match choices[side] {
        ModelChoice::Builtin(model) => SideModel::Builtin(model),
        ModelChoice::File(index) => match files.get(index) {
            Some(Some((file, params))) => SideModel::Custom(CustomModel { file, params }),
            _ => SideModel::Builtin(fallback[side]),
        },
    })
}

/// The sides of the older single-model call: `custom` (when given) in place of the scene's
/// built-in model, in single view or on that model's side of side by side and wipe.
#[must_use]
pub fn replacing_scene_model<'a>(
    scene: &Scene,
    custom: Option<CustomModel<'a>>,
) -> [SideModel<'a>; 2] {
    let models = match scene.view.mode {
        ViewMode::Single => [scene.model; 2],
        _ => Model::ALL,
    };
    models.map(|model| match custom {
        Some(c) if model == scene.model => SideModel::Custom(c),
        _ => SideModel::Builtin(model),
    })
}
