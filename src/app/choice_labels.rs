//! How a model choice is named and coloured wherever it shows (the viewport's labels, the
//! pickers, the plots' legends, exports): a built-in model by its name in its colour, a model
//! file by its `@model` name in the colour of its place; and [`Resolved`], the scene's model
//! files as checked, which the names come from.

use eframe::egui;

use super::model_color;
use crate::model_file::ModelFile;
use crate::scene::model_colors::file_rgb;
use crate::scene::{ModelChoice, Scene};

/// The colour of a model file's labels and sliders.
#[must_use]
pub fn file_color(index: usize) -> egui::Color32 {
    let [r, g, b] = file_rgb(index);
    egui::Color32::from_rgb(r, g, b)
}

/// A model file checked and its values in header order, `resolved[i]` for the scene's
/// `model_files[i]`; None where no good version was ever read.
pub type Resolved = Vec<Option<(ModelFile, Vec<f64>)>>;

/// The name and colour of what shades a side: a built-in model, or a model file by its
/// `@model` name (its index while none was read).
#[must_use]
pub fn choice_label(choice: ModelChoice, resolved: &Resolved) -> (String, egui::Color32) {
    match choice {
        ModelChoice::Builtin(model) => (model.name().to_owned(), model_color(model)),
        ModelChoice::File(index) => {
            let name = resolved.get(index).and_then(Option::as_ref).map_or_else(
                || format!("model file {}", index + 1),
                |(file, _)| {
                    // Two files with one `@model` name are told apart by their file names.
                    let same_name = resolved.iter().enumerate().any(|(other, loaded)| {
                        other != index
                            && loaded
                                .as_ref()
                                .is_some_and(|(o, _)| o.header.name == file.header.name)
                    });
                    if same_name {
                        let file_name = std::path::Path::new(&file.origin).file_name().map_or_else(
                            || file.origin.clone(),
                            |n| n.to_string_lossy().into_owned(),
                        );
                        format!("{} — {file_name}", file.header.name)
                    } else {
                        file.header.name.clone()
                    }
                },
            );
            (name, file_color(index))
        }
    }
}

/// Every choice a side can show: the built-in models, then each model file loaded.
#[must_use]
pub fn all_choices(scene: &Scene) -> Vec<ModelChoice> {
    crate::shading::Model::ALL
        .into_iter()
        .map(ModelChoice::Builtin)
        .chain((0..scene.model_files.len()).map(ModelChoice::File))
        .collect()
}
