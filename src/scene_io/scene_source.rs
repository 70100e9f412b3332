//! Where a scene comes from when a user names one: a TOML scene file, a PNG that carries its
//! scene, or a preset by name; and the shipped preset files.

use std::path::Path;

use crate::bounded_read::read_head;
use crate::scene::Scene;
use crate::scene::presets::{Preset, preset_names, preset_scene};
use crate::scene_io::png_scene::{self, PngSceneError};
use crate::scene_io::scene_file::{self, SceneFileError};

/// A scene that could not be had from a user's argument. Each variant names the file or name.
#[derive(Debug, thiserror::Error)]
pub enum SceneSourceError {
    /// A TOML scene file that could not be read or is invalid (also a PNG's invalid scene).
    #[error(transparent)]
    File(#[from] SceneFileError),
    /// A PNG whose scene could not be read (not a PNG, corrupt, or without a scene chunk).
    #[error(transparent)]
    Png(Box<PngSceneError>),
    /// An argument that is neither an existing file nor a preset name.
    #[error("'{arg}' is neither a scene file (.toml or .png) nor a preset; presets: {presets}")]
    Unknown {
        /// The argument as given.
        arg: String,
        /// The preset names, comma separated.
        presets: String,
    },
}

impl From<PngSceneError> for SceneSourceError {
    fn from(e: PngSceneError) -> Self {
        match e {
            // A scene error inside a PNG already names the PNG and its chunk: pass it on as is.
            PngSceneError::Scene(inner) => Self::File(inner),
            other => Self::Png(Box::new(other)),
        }
    }
}

/// The text of `assets/scenes/<name>.toml`: the preset's title and description as comments,
/// then its scene.
///
/// # Errors
/// As [`scene_file::to_toml`], and [`SceneSourceError::Unknown`] for a preset without a scene
/// (which a test rules out for [`crate::scene::presets::PRESETS`]).
pub fn preset_file_text(preset: &Preset) -> Result<String, SceneSourceError> {
    let scene = preset_scene(preset.name).ok_or_else(|| SceneSourceError::Unknown {
        arg: preset.name.to_owned(),
        presets: preset_names(),
    })?;
    let mut text = format!("# {}: {}\n#\n", preset.name, preset.title);
    for line in wrap(preset.description, 96) {
        text.push_str("# ");
        text.push_str(&line);
        text.push('\n');
    }
    text.push_str(
        "#\n# Made from src/scene/presets.rs (SPECULAR_LAB_WRITE_PRESETS=1 cargo test \
         --test scene_files); do not edit.\n\n",
    );
    text.push_str(&scene_file::to_toml(&scene)?);
    Ok(text)
}

/// The scene named by a command-line argument: the file at `arg` if it exists (a PNG, by its
/// signature or extension, for the scene it carries; anything else as TOML), else the preset
/// called `arg`.
///
/// # Errors
/// The errors of [`scene_file::load_scene`] or of
/// [`png_scene::load_scene_from_png`] for a file, and [`SceneSourceError::Unknown`] when
/// `arg` is neither a file nor a preset.
pub fn resolve_scene_arg(arg: &str) -> Result<Scene, SceneSourceError> {
    let path = Path::new(arg);
    if path.exists() {
        return if is_png(path) {
            Ok(png_scene::load_scene_from_png(path)?)
        } else {
            Ok(scene_file::load_scene(path)?)
        };
    }
    if let Some(scene) = preset_scene(arg) {
        return Ok(scene);
    }
    let looks_like_a_file = arg.contains(std::path::MAIN_SEPARATOR)
        || path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("toml") || e.eq_ignore_ascii_case("png"));
    if looks_like_a_file {
        // Name the missing file with the operating system's reason.
        return Ok(scene_file::load_scene(path)?);
    }
    Err(SceneSourceError::Unknown {
        arg: arg.to_owned(),
        presets: preset_names(),
    })
}

/// Whether the file at `path` is to be read as a PNG: by extension, or by its first bytes.
fn is_png(path: &Path) -> bool {
    let by_name = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    by_name || read_head(path, 8).is_some_and(|head| png_scene::looks_like_png(&head))
}

/// `text` broken into lines of at most `width` characters at spaces.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::presets::PRESETS;

    #[test]
    fn unknown_names_list_the_presets() {
        let e = resolve_scene_arg("no-such-thing").expect_err("unknown");
        let msg = e.to_string();
        assert!(
            msg.contains("no-such-thing") && msg.contains("phong8-vs-blinn32"),
            "{msg}"
        );
        let e = resolve_scene_arg("missing/scene.toml").expect_err("missing");
        assert!(
            matches!(e, SceneSourceError::File(SceneFileError::Read { .. })),
            "{e}"
        );
    }

    #[test]
    fn wrapping_keeps_every_word() {
        let text = PRESETS[1].description;
        let lines = wrap(text, 96);
        assert!(lines.iter().all(|l| l.chars().count() <= 96));
        assert_eq!(
            lines.join(" "),
            text.split_whitespace().collect::<Vec<_>>().join(" ")
        );
    }
}
