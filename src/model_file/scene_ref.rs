//! A scene's model file ([`ModelFileRef`]) made usable: its source read (or taken from the
//! scene, as an exported PNG carries it) and checked, its parameter values put in header order
//! and held to the declared ranges. Every error names the scene field it comes from.

use super::{ModelFile, load_model_file, parse_model};
use crate::scene::ModelFileRef;

/// A scene's model file that cannot be used: the field and what is wrong with it.
#[derive(Debug, thiserror::Error)]
#[error("{field}: {problem}")]
pub struct SceneModelError {
    /// The dotted scene field, `model_files[I].path` or `model_files[I].params.NAME`.
    pub field: String,
    /// What is wrong (for a bad file, its `file:line:col: ...`).
    pub problem: String,
}

/// Reads and checks the model file `model` (the scene's `model_files[index]`) names (from its `source` when the scene carries it,
/// so the file need not exist) and returns it with one value per declared parameter, in header
/// order: the scene's value, else the header's default.
///
/// # Errors
/// [`SceneModelError`] at `model_files[I].path` for a file that cannot be read or checked, at
/// `model_files[I].params.NAME` for a name the header does not declare or a value outside its
/// range.
pub fn resolve_scene_model(
    model: &ModelFileRef,
    index: usize,
) -> Result<(ModelFile, Vec<f64>), SceneModelError> {
    let origin = model.path.display().to_string();
    let file = match &model.source {
        Some(source) => parse_model(source, &origin),
        None => load_model_file(&model.path),
    }
    .map_err(|e| SceneModelError {
        field: format!("model_files[{index}].path"),
        problem: e.to_string(),
    })?;
    let mut values = file.default_params();
    for (name, value) in &model.params {
        let field = format!("model_files[{index}].params.{name}");
        let Some(index) = file.header.params.iter().position(|p| &p.name == name) else {
            let declared: Vec<&str> = file.header.params.iter().map(|p| p.name.as_str()).collect();
            return Err(SceneModelError {
                field,
                problem: format!(
                    "{origin} declares no parameter '{name}'; it declares: {}",
                    if declared.is_empty() {
                        "none".to_owned()
                    } else {
                        declared.join(", ")
                    }
                ),
            });
        };
        let decl = &file.header.params[index];
        if !(value.is_finite() && (decl.min..=decl.max).contains(value)) {
            return Err(SceneModelError {
                field,
                problem: format!(
                    "{value} lies outside the declared range {}..{} ({origin})",
                    decl.min, decl.max
                ),
            });
        }
        values[index] = *value;
    }
    Ok((file, values))
}

/// The reference a scene keeps for `file` at `values` (header order), with its source, so that
/// a PNG carrying the scene restores the exact lobe without the file.
#[must_use]
pub fn scene_model_ref(file: &ModelFile, path: &std::path::Path, values: &[f64]) -> ModelFileRef {
    ModelFileRef {
        path: path.to_path_buf(),
        params: file
            .header
            .params
            .iter()
            .zip(values)
            .map(|(decl, value)| (decl.name.clone(), *value))
            .collect(),
        source: Some(file.source.clone()),
        specular_scale: crate::scene::unit_specular_scale(),
    }
}
