//! What shades each side of a frame ([`SideModel`]: a built-in model or a model file with its
//! values), made from the scene's choices ([`scene_sides`]) or the chapter's fixed pair
//! ([`builtin_sides`]). Pure data, no GPU calls.

use crate::model_file::ModelFile;
use crate::scene::{ModelChoice, Scene, ViewMode};
use crate::shading::Model;

/// A model file with its parameter values (in header order): what shades a side in place of a
/// built-in model.
#[derive(Clone, Copy, Debug)]
pub struct CustomModel<'a> {
    /// The checked model file.
    pub file: &'a ModelFile,
    /// One value per declared parameter, in header order.
    pub params: &'a [f64],
    /// What the floor multiplies its specular value by ([`crate::scene::ModelFileRef`]'s
    /// `specular_scale`; 1 for the model as its file defines it).
    pub specular_scale: f32,
}

/// What shades one side of the view: the left (slot 0) and the right (slot 1) of side by side,
/// wipe and the difference view (left − right); the single view has one side, drawn in slot 0.
#[derive(Clone, Copy, Debug)]
pub enum SideModel<'a> {
    /// Phong or Blinn-Phong, by the built-in shader, at the scene's exponent for it and its
    /// normalization flag.
    Builtin(Model),
    /// A model file with its values.
    Custom(CustomModel<'a>),
}

impl SideModel<'_> {
    /// What the floor multiplies this side's specular value by: a model file's
    /// `specular_scale`, 1 for a built-in model.
    #[must_use]
    pub fn specular_scale(&self) -> f32 {
        match self {
            Self::Builtin(_) => 1.0,
            Self::Custom(c) => c.specular_scale,
        }
    }
}

/// The built-in model of each place: `model` (twice) in single view, Phong on the left and
/// Blinn-Phong on the right otherwise.
fn place_models(scene: &Scene) -> [Model; 2] {
    match scene.view.mode {
        ViewMode::Single => [scene.model; 2],
        _ => Model::ALL,
    }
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
    let fallback = place_models(scene);
    let choices = scene.side_choices();
    [0, 1].map(|side| match choices[side] {
        ModelChoice::Builtin(model) => SideModel::Builtin(model),
        ModelChoice::File(index) => match files.get(index) {
            Some(Some((file, params))) => SideModel::Custom(CustomModel {
                file,
                params,
                // The scene's scale of this file, in the f32 the uniforms take.
                #[allow(clippy::cast_possible_truncation)]
                specular_scale: scene
                    .model_files
                    .get(index)
                    .map_or(1.0, |r| r.specular_scale as f32),
            }),
            _ => SideModel::Builtin(fallback[side]),
        },
    })
}

/// The chapter's sides, whatever `view.left` and `view.right` say: the scene's `model` in single
/// view, Phong | Blinn-Phong in the others. What the report, `bench` and most tests render.
#[must_use]
pub fn builtin_sides(scene: &Scene) -> [SideModel<'static>; 2] {
    place_models(scene).map(SideModel::Builtin)
}

/// The chapter's sides with `custom` (when given) in place of the scene's built-in `model`: in
/// single view, or on that model's side of side by side, wipe and the difference view.
#[must_use]
pub fn replacing_scene_model<'a>(
    scene: &Scene,
    custom: Option<CustomModel<'a>>,
) -> [SideModel<'a>; 2] {
    place_models(scene).map(|model| match custom {
        Some(c) if model == scene.model => SideModel::Custom(c),
        _ => SideModel::Builtin(model),
    })
}

/// Whether `sides` are the built-in Phong (left) and Blinn-Phong (right), which the difference
/// view draws with floor.wgsl's own heat map (`SHADE = 2`) in one pass.
#[must_use]
pub fn builtin_pair(sides: [SideModel<'_>; 2]) -> bool {
    matches!(
        sides,
        [
            SideModel::Builtin(Model::Phong),
            SideModel::Builtin(Model::BlinnPhong)
        ]
    )
}
