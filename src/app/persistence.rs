//! The app's saved state and what happens when it cannot be read. eframe keeps it as RON in one
//! file and, when that file or a value in it does not parse, quietly starts empty and writes over
//! it at the next save. Here the app says so once and keeps the unreadable bytes beside the file
//! (`.bad`), so a user loses nothing without being told.

use std::path::{Path, PathBuf};

use crate::bounded_read::read_bounded;
use crate::export;
use crate::scene::Scene;

/// The app id eframe's storage folder is named after.
pub const APP_ID: &str = "specular-lab";

/// The storage key of the persisted scene.
pub const SCENE_KEY: &str = "specular-lab.scene";

/// The largest storage file inspected: far more than the app ever writes (a few KiB).
const MAX_STORAGE_FILE_BYTES: u64 = 16 << 20;

/// The file eframe keeps the app's state in: `app.ron` in [`eframe::storage_dir`] of
/// [`APP_ID`] (on Linux `$XDG_DATA_HOME/specular-lab/app.ron`, by default under
/// `~/.local/share`). None where the system has no such folder.
#[must_use]
pub fn storage_file() -> Option<PathBuf> {
    eframe::storage_dir(APP_ID).map(|folder| folder.join("app.ron"))
}

/// Where unreadable content of `storage_file` is kept: the file itself as `app.ron.bad`, one
/// value of it as `app.ron.<key>.bad`. A later copy of the same kind replaces an earlier one.
#[must_use]
pub fn bad_copy_path(storage_file: &Path, key: Option<&str>) -> PathBuf {
    let mut name = storage_file
        .file_name()
        .map(std::ffi::OsStr::to_os_string)
        .unwrap_or_default();
    if let Some(key) = key {
        name.push(format!(".{key}"));
    }
    name.push(".bad");
    storage_file.with_file_name(name)
}

/// The scene restored from `storage`, and a notice for the status line when the saved state
/// could not be read: then the scene is the default and the unreadable bytes are kept beside
/// `storage_file`.
#[must_use]
pub fn restore_scene(
    storage: Option<&dyn eframe::Storage>,
    storage_file: Option<&Path>,
) -> (Scene, Option<String>) {
    let Some(storage) = storage else {
        return (Scene::default(), None);
    };
    if let Some(text) = storage.get_string(SCENE_KEY) {
        return match decode_scene(&text) {
            Ok(scene) => (scene, None),
            Err(reason) => {
                let kept = storage_file.map(|file| keep(file, Some(SCENE_KEY), text.as_bytes()));
                (Scene::default(), Some(notice("scene", &reason, kept)))
            }
        };
    }
    // No scene at all: a first start, or a storage file eframe could not parse (it then starts
    // empty and would overwrite the file at the next save).
    let unreadable = storage_file.and_then(|file| {
        let bytes = read_bounded(file, MAX_STORAGE_FILE_BYTES).ok()?;
        let reason = unreadable_storage(&bytes)?;
        Some((file, bytes, reason))
    });
    match unreadable {
        Some((file, bytes, reason)) => {
            let kept = keep(file, None, &bytes);
            let what = format!("state in {}", file.display());
            (Scene::default(), Some(notice(&what, &reason, Some(kept))))
        }
        None => (Scene::default(), None),
    }
}

/// A saved scene, or why it is unusable.
fn decode_scene(text: &str) -> Result<Scene, String> {
    let scene: Scene = ron::from_str(text).map_err(|e| e.to_string())?;
    scene.validate().map_err(|e| e.to_string())?;
    Ok(scene)
}

/// Why `bytes` is not a storage file eframe can read; None when it is one.
fn unreadable_storage(bytes: &[u8]) -> Option<String> {
    let text = match std::str::from_utf8(bytes) {
        Ok(text) => text,
        Err(e) => return Some(format!("not UTF-8: {e}")),
    };
    match ron::from_str::<std::collections::HashMap<String, String>>(text) {
        Ok(_) => None,
        Err(e) => Some(e.to_string()),
    }
}

/// Writes `bytes` to the `.bad` copy beside `file`; its path, or why it could not be written.
fn keep(file: &Path, key: Option<&str>, bytes: &[u8]) -> Result<PathBuf, String> {
    let path = bad_copy_path(file, key);
    export::write_atomic(&path, bytes, true)
        .map(|()| path)
        .map_err(|e| e.to_string())
}

fn notice(what: &str, reason: &str, kept: Option<Result<PathBuf, String>>) -> String {
    let kept = match kept {
        Some(Ok(path)) => format!("; kept it as {}", path.display()),
        Some(Err(e)) => format!("; could not keep a copy: {e}"),
        None => String::new(),
    };
    format!("the saved {what} could not be read ({reason}): started on the defaults{kept}")
}
