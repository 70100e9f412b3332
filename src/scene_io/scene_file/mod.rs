//! Scene files: a [`Scene`] as TOML, read back with errors that point into the file.
//!
//! A scene file holds the fields of [`Scene`] under their own names (`[camera]`, `[light]`,
//! `[floor]`, `[material]`, `[view]` and the top-level `model`, `color_mode`,
//! `show_light_marker`). A field the file leaves out takes the chapter's default; a field the
//! tool does not know is an error, so that a typo never passes silently. Every value is then
//! checked by [`Scene::validate`], never clamped.
//!
//! Every error names the file, the line and column (1-based) and the dotted field, and says what
//! is allowed:
//!
//! ```text
//! scenes/a.toml:3:5: light.position.y: expected a finite number in [-10000, 10000], found NaN
//! ```
//!
//! A relative `floor.texture_path` or `model_files[I].path` in a file loaded by [`load_scene`] names
//! a file beside the scene file, not one in the working folder; [`save_scene`] writes it back the
//! same way.

use std::path::{Path, PathBuf};

use toml::de::DeTable;

mod error;
mod locate;

pub use error::{Location, SceneFileError};
use locate::{Document, field_by_lines, line_column};

use crate::bounded_read::read_bounded;
use crate::scene::{Scene, SceneError};

/// The largest scene file read, in bytes: a scene is well under 2 KiB, so anything this big is
/// not one.
pub const MAX_SCENE_FILE_BYTES: u64 = 1 << 20;

/// Reads a scene from TOML `text`; `origin` names the text in errors (usually the file name).
///
/// Missing fields take the chapter's defaults; unknown fields, wrong types and values outside
/// the accepted ranges are errors. An empty text is the default scene. A relative
/// `floor.texture_path` is returned as written (see [`load_scene`] for file-relative paths).
///
/// # Errors
/// [`SceneFileError::Syntax`], [`SceneFileError::Field`] or [`SceneFileError::Value`], naming
/// `origin`, the line, the column and the field.
pub fn parse_scene(text: &str, origin: &str) -> Result<Scene, SceneFileError> {
    let doc = Document::new(text, origin);
    let root = match DeTable::parse(text) {
        Ok(root) => root,
        Err(e) => return Err(doc.syntax_error(&e)),
    };
    let scene: Scene = match toml::from_str(text) {
        Ok(scene) => scene,
        Err(e) => return Err(doc.field_error(root.get_ref(), &e)),
    };
    if let Err(e) = check_scene(&scene) {
        return Err(doc.value_error(root.get_ref(), &e));
    }
    Ok(scene)
}

/// [`Scene::validate`], and a texture path that is not empty: what every scene file must pass.
fn check_scene(scene: &Scene) -> Result<(), SceneError> {
    scene.validate()?;
    if let Some(path) = &scene.floor.texture_path
        && path.as_os_str().is_empty()
    {
        return Err(SceneError {
            field: "floor.texture_path".to_owned(),
            problem: "expected the path of a PNG or JPEG file, found an empty string \
                      (leave the field out to use the embedded wood)"
                .to_owned(),
        });
    }
    Ok(())
}

/// Reads the scene file at `path`. A relative `floor.texture_path` is resolved against the
/// scene file's folder.
///
/// # Errors
/// [`SceneFileError::Read`] when the file cannot be read (naming it and the operating system's
/// reason), [`SceneFileError::NotUtf8`], and the errors of [`parse_scene`].
pub fn load_scene(path: &Path) -> Result<Scene, SceneFileError> {
    let origin = path.display().to_string();
    let bytes = read_bounded(path, MAX_SCENE_FILE_BYTES).map_err(|e| SceneFileError::Read {
        origin: origin.clone(),
        reason: e.to_string(),
    })?;
    let mut scene = parse_scene_bytes(&bytes, &origin)?;
    resolve_texture_path(&mut scene, path);
    resolve_model_path(&mut scene, path);
    Ok(scene)
}

/// Reads a scene from the bytes of a scene file: [`parse_scene`] once they are known to be
/// UTF-8 text.
///
/// # Errors
/// [`SceneFileError::NotUtf8`] at the first byte that is not UTF-8, and the errors of
/// [`parse_scene`].
pub fn parse_scene_bytes(bytes: &[u8], origin: &str) -> Result<Scene, SceneFileError> {
    match std::str::from_utf8(bytes) {
        Ok(text) => parse_scene(text, origin),
        Err(e) => {
            let valid = e.valid_up_to();
            // The prefix up to `valid` is UTF-8 by definition; the fallback is never taken.
            let prefix = std::str::from_utf8(&bytes[..valid]).unwrap_or_default();
            let (line, column) = line_column(prefix, prefix.len());
            Err(SceneFileError::NotUtf8 {
                at: Location {
                    origin: origin.to_owned(),
                    line,
                    column,
                    field: field_by_lines(prefix, prefix.len()),
                },
                byte: bytes[valid],
            })
        }
    }
}

/// Makes a relative `floor.texture_path` relative to the folder of `scene_file` instead of the
/// working folder.
pub(crate) fn resolve_texture_path(scene: &mut Scene, scene_file: &Path) {
    if let Some(texture) = &mut scene.floor.texture_path
        && texture.is_relative()
        && let Some(folder) = scene_file.parent()
    {
        *texture = folder.join(&*texture);
    }
}

/// Makes each relative `model_files[I].path` relative to the folder of `scene_file`.
pub(crate) fn resolve_model_path(scene: &mut Scene, scene_file: &Path) {
    let Some(folder) = scene_file.parent() else {
        return;
    };
    for model in &mut scene.model_files {
        if model.path.is_relative() {
            model.path = folder.join(&model.path);
        }
    }
}

/// The scene as TOML text, every field written out (f32 values in their shortest form that
/// reads back to the same number).
///
/// # Errors
/// [`SceneFileError::Invalid`] if the scene fails [`Scene::validate`] or has an empty texture
/// path (such a file could not be read back), [`SceneFileError::Serialize`] if a texture path
/// is not UTF-8.
pub fn to_toml(scene: &Scene) -> Result<String, SceneFileError> {
    check_scene(scene)?;
    toml::to_string(scene).map_err(|e| SceneFileError::Serialize {
        reason: e.to_string(),
    })
}

/// Writes `scene` to `path` as TOML, atomically; an existing file is replaced only with
/// `overwrite`. A texture path is written relative to the scene file's folder when the texture
/// lies inside it, and absolute otherwise, so that [`load_scene`] finds the same file.
///
/// # Errors
/// As [`to_toml`], and [`SceneFileError::Save`] when the file cannot be written.
pub fn save_scene(path: &Path, scene: &Scene, overwrite: bool) -> Result<(), SceneFileError> {
    let mut scene = scene.clone();
    if let Some(texture) = &scene.floor.texture_path {
        scene.floor.texture_path = Some(texture_path_for_file(texture, path));
    }
    for model in &mut scene.model_files {
        model.path = texture_path_for_file(&model.path, path);
    }
    let text = to_toml(&scene)?;
    crate::export::write_atomic(path, text.as_bytes(), overwrite)?;
    Ok(())
}

/// `texture` (relative to the working folder, or absolute) as it should be written into the
/// scene file at `scene_file`.
fn texture_path_for_file(texture: &Path, scene_file: &Path) -> PathBuf {
    let folder = match scene_file.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let (Ok(texture_abs), Ok(folder_abs)) =
        (std::path::absolute(texture), std::path::absolute(folder))
    else {
        // No working folder to resolve against: keep the path as the user gave it.
        return texture.to_path_buf();
    };
    match texture_abs.strip_prefix(&folder_abs) {
        Ok(inside) if !inside.as_os_str().is_empty() => inside.to_path_buf(),
        _ => texture_abs,
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp)]

    use super::locate::{Schema, enum_choices, line_column};

    use super::*;

    fn error(text: &str) -> SceneFileError {
        parse_scene(text, "t.toml").expect_err("the text is refused")
    }

    fn located(text: &str) -> (Location, String) {
        let e = error(text);
        let at = e.location().cloned().expect("a located error");
        (at, e.to_string())
    }

    #[test]
    fn line_and_column_are_one_based_characters() {
        assert_eq!(line_column("", 0), (1, 1));
        assert_eq!(line_column("ab\ncd", 4), (2, 2));
        assert_eq!(line_column("é = 1", 2), (1, 2));
        assert_eq!(line_column("\u{feff}a = 1", 3), (1, 1));
        // Past the end, or inside a character: clamped to a boundary.
        assert_eq!(line_column("ab", 10), (1, 3));
        assert_eq!(line_column("é", 1), (1, 1));
    }

    #[test]
    fn empty_text_is_the_default_scene() {
        assert_eq!(parse_scene("", "t.toml").expect("valid"), Scene::default());
        assert_eq!(
            parse_scene("# nothing\n\n", "t.toml").expect("valid"),
            Scene::default()
        );
    }

    #[test]
    fn missing_fields_take_the_defaults() {
        let s = parse_scene("[light]\nposition = [1, 2.5, -3]\n", "t.toml").expect("valid");
        assert_eq!(s.light.position, glam::Vec3::new(1.0, 2.5, -3.0));
        assert_eq!(s.camera, Scene::default().camera);
    }

    #[test]
    fn nan_is_refused_at_its_component() {
        let (at, msg) = located("[light]\nposition = [0, nan, 1]\n");
        assert_eq!((at.line, at.column), (2, 16));
        assert_eq!(at.field, "light.position.y");
        assert_eq!(
            msg,
            "t.toml:2:16: light.position.y: expected a finite number in [-10000, 10000], found NaN"
        );
    }

    #[test]
    fn dotted_and_inline_keys_are_found() {
        let (at, _) = located("light.position = [0, 0, 1e9]\n");
        assert_eq!(
            (at.line, at.column, at.field.as_str()),
            (1, 25, "light.position.z")
        );
        let (at, _) = located("\n\ncamera = { fov_y_deg = 0 }\n");
        assert_eq!(
            (at.line, at.column, at.field.as_str()),
            (3, 24, "camera.fov_y_deg")
        );
    }

    #[test]
    fn a_default_that_becomes_invalid_says_so() {
        let (at, msg) = located("# far stays 100\n[camera]\nnear = 200\n");
        assert_eq!(at.field, "camera.far");
        // Points at the table that should hold the field.
        assert_eq!((at.line, at.column), (2, 1));
        assert!(msg.contains("not set in the file"), "{msg}");
    }

    #[test]
    fn overflow_to_infinity_is_explained() {
        let (at, msg) = located("[floor]\nsize = 1e300\n");
        assert_eq!(
            (at.line, at.column, at.field.as_str()),
            (2, 8, "floor.size")
        );
        assert!(
            msg.contains("found inf (1e300 is beyond the range"),
            "{msg}"
        );
    }

    #[test]
    fn wrong_types_name_the_field_and_the_expected_kind() {
        let (at, msg) = located("[camera]\nnear = \"x\"\n");
        assert_eq!(
            (at.line, at.column, at.field.as_str()),
            (2, 8, "camera.near")
        );
        assert!(
            msg.ends_with("expected a number, found a string \"x\""),
            "{msg}"
        );
        let (at, msg) = located("light = [0, 1, 2]\n");
        assert_eq!(at.field, "light");
        assert!(msg.contains("expected a table"), "{msg}");
        let (at, msg) = located("[[light]]\nposition = [0, 1, 2]\n");
        assert_eq!((at.line, at.field.as_str()), (1, "light"));
        assert!(msg.contains("found an array of tables"), "{msg}");
        let (at, msg) = located("[light]\nposition = [0, 1]\n");
        assert_eq!(at.field, "light.position");
        assert!(
            msg.contains("array of 3 numbers [x, y, z], found 2 values"),
            "{msg}"
        );
        let (at, msg) = located("[light]\nposition = [0, true, 1]\n");
        assert_eq!(at.field, "light.position.y");
        assert!(msg.contains("found a boolean true"), "{msg}");
        let (at, msg) = located("model = 1\n");
        assert_eq!(at.field, "model");
        assert!(
            msg.contains(r#"expected one of "phong", "blinn-phong", found a number 1"#),
            "{msg}"
        );
    }

    #[test]
    fn unknown_fields_and_variants_list_what_is_allowed() {
        let (at, msg) = located("[light]\nposition = [0, 1, 2]\ncolour = 3\n");
        assert_eq!(
            (at.line, at.column, at.field.as_str()),
            (3, 1, "light.colour")
        );
        assert!(
            msg.contains("unknown field `colour`, expected `position`"),
            "{msg}"
        );
        let (at, msg) = located("[view]\nmode = \"wide\"\n");
        assert_eq!((at.line, at.column, at.field.as_str()), (2, 8, "view.mode"));
        assert!(msg.contains("unknown variant `wide`"), "{msg}");
        let (_, msg) = located("[view]\nmodel = \"phong\"\n");
        assert!(
            msg.contains("put it above the first [table] header"),
            "{msg}"
        );
    }

    #[test]
    fn syntax_errors_name_the_field_being_read() {
        let (at, msg) = located("[light]\nposition = [1, 2, 3\n");
        assert_eq!(at.field, "light.position");
        assert_eq!(at.line, 2);
        assert!(msg.contains("invalid TOML: unclosed array"), "{msg}");
        let (at, _) = located("[camera]\nnear = 0.1\nfar = = 3\n");
        assert_eq!((at.line, at.field.as_str()), (3, "camera.far"));
        let (at, _) = located("[camera]\nnear = 0.1\n\n!\n");
        assert_eq!((at.line, at.field.as_str()), (4, "camera"));
        let (at, msg) = located("[light\n");
        assert_eq!((at.line, at.field.as_str()), (1, "light"));
        assert!(msg.contains("unclosed table"), "{msg}");
        let (at, _) = located("[camera]\nnear = 0.1\nnear = 0.2\n");
        assert_eq!(
            (at.line, at.column, at.field.as_str()),
            (3, 1, "camera.near")
        );
        let (at, _) = located("[light]\n[light]\n");
        assert_eq!((at.line, at.field.as_str()), (2, "light"));
        let (at, _) = located("model = phong\n");
        assert_eq!((at.line, at.column, at.field.as_str()), (1, 9, "model"));
    }

    #[test]
    fn fields_are_read_from_the_lines() {
        assert_eq!(field_by_lines("a = 1", 4), "a");
        assert_eq!(field_by_lines("[x.y] # c\nb.c = [", 15), "x.y.b.c");
        assert_eq!(field_by_lines("[[x]]\n\"q\" = 1\n", 9), "x.q");
        assert_eq!(field_by_lines("[x]\n  1, 2]\n", 6), "x");
        assert_eq!(field_by_lines("\u{feff}[x\n", 3), "x");
        assert_eq!(field_by_lines("", 0), "");
    }

    #[test]
    fn an_empty_texture_path_is_refused() {
        let (at, msg) = located("[floor]\ntexture_path = \"\"\n");
        assert_eq!((at.line, at.field.as_str()), (2, "floor.texture_path"));
        assert!(msg.contains("found an empty string"), "{msg}");
    }

    #[test]
    fn enum_choices_cover_every_string_field() {
        let schema = Schema::new();
        let root = schema
            .root
            .as_ref()
            .and_then(toml::Value::as_table)
            .expect("a table");
        let mut strings = Vec::new();
        for (key, value) in root {
            match value {
                toml::Value::String(_) => strings.push(key.clone()),
                toml::Value::Table(t) => {
                    for (k, v) in t {
                        if v.is_str() {
                            strings.push(format!("{key}.{k}"));
                        }
                    }
                }
                _ => {}
            }
        }
        strings.sort();
        assert_eq!(
            strings,
            [
                "color_mode",
                "floor.texture_path",
                "model",
                "view.left",
                "view.mode",
                "view.right"
            ]
        );
        for path in ["color_mode", "model", "view.mode"] {
            assert!(enum_choices(path).is_some_and(|c| c.len() >= 2), "{path}");
        }
    }

    #[test]
    fn texture_paths_are_written_relative_to_the_scene_file() {
        let dir = std::path::absolute("some/dir").expect("absolute");
        assert_eq!(
            texture_path_for_file(&dir.join("t.png"), &dir.join("a.toml")),
            PathBuf::from("t.png")
        );
        let elsewhere = std::path::absolute("other/t.png").expect("absolute");
        assert_eq!(
            texture_path_for_file(&elsewhere, &dir.join("a.toml")),
            elsewhere
        );
        // Relative to the working folder: made absolute unless it lies beside the file.
        assert_eq!(
            texture_path_for_file(Path::new("t.png"), Path::new("a.toml")),
            PathBuf::from("t.png")
        );
        assert!(texture_path_for_file(Path::new("t.png"), Path::new("sub/a.toml")).is_absolute());
    }
}
