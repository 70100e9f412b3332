//! Writing images safely: atomically (temporary file + rename) and never over an existing file
//! unless asked.

use std::io::Write as _;
use std::path::{Path, PathBuf};

/// A write that did not happen. Nothing was left behind.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    /// The destination exists and overwriting was not allowed.
    #[error("'{0}' already exists (pass --force to overwrite)")]
    Exists(PathBuf),
    /// Something other than a regular file is at the destination: never replaced, even with
    /// `--force`.
    #[error("'{path}' is {kind}, not a regular file: not replacing it")]
    NotAFile {
        /// The destination.
        path: PathBuf,
        /// What is there ("a directory", "a FIFO", ...).
        kind: &'static str,
    },
    /// The destination folder is missing or not writable.
    #[error("cannot write into '{folder}': {reason}")]
    Folder {
        /// The folder.
        folder: PathBuf,
        /// The operating system's reason.
        reason: String,
    },
    /// Encoding or writing the image failed.
    #[error("writing '{path}' failed: {reason}")]
    Write {
        /// The destination.
        path: PathBuf,
        /// What failed.
        reason: String,
    },
}

fn folder_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Checks, before any work, that `path` could be written: its folder exists and is a folder,
/// nothing but a regular file is there, and (unless `overwrite`) not even that.
///
/// # Errors
/// [`ExportError::Exists`], [`ExportError::NotAFile`] or [`ExportError::Folder`].
pub fn check_destination(path: &Path, overwrite: bool) -> Result<(), ExportError> {
    let folder = folder_of(path);
    match std::fs::metadata(&folder) {
        Ok(meta) if meta.is_dir() => {}
        Ok(_) => {
            return Err(ExportError::Folder {
                folder,
                reason: "not a folder".to_owned(),
            });
        }
        Err(e) => {
            return Err(ExportError::Folder {
                folder,
                reason: e.to_string(),
            });
        }
    }
    match std::fs::metadata(path) {
        Ok(meta) if !meta.is_file() => Err(ExportError::NotAFile {
            path: path.to_path_buf(),
            kind: crate::bounded_read::kind_name(meta.file_type()),
        }),
        Ok(_) if !overwrite => Err(ExportError::Exists(path.to_path_buf())),
        _ => Ok(()),
    }
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so that a
/// reader never sees a partial file and a failure leaves nothing. Without `overwrite` an
/// existing file is never replaced, even one created meanwhile.
///
/// # Errors
/// [`ExportError`] saying what failed; the temporary file is removed.
pub fn write_atomic(path: &Path, bytes: &[u8], overwrite: bool) -> Result<(), ExportError> {
    check_destination(path, overwrite)?;
    let folder = folder_of(path);
    let write_error = |reason: String| ExportError::Write {
        path: path.to_path_buf(),
        reason,
    };
    let mut builder = tempfile::Builder::new();
    builder.prefix(".specular-lab-").suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        // The file becomes the user's, not a secret: 0o666 lets the kernel apply the umask as
        // for any file the user creates (tempfile's own 0o600 would hide it from the group).
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut file = builder
        .tempfile_in(&folder)
        .map_err(|e| ExportError::Folder {
            folder: folder.clone(),
            reason: e.to_string(),
        })?;
    file.write_all(bytes)
        .and_then(|()| file.as_file().sync_all())
        .map_err(|e| write_error(e.to_string()))?;
    if overwrite {
        file.persist(path)
            .map_err(|e| write_error(e.error.to_string()))?;
    } else {
        file.persist_noclobber(path).map_err(|e| {
            if e.error.kind() == std::io::ErrorKind::AlreadyExists {
                ExportError::Exists(path.to_path_buf())
            } else {
                write_error(e.error.to_string())
            }
        })?;
    }
    Ok(())
}

/// Encodes `image` as PNG in memory.
///
/// # Errors
/// [`ExportError::Write`] if encoding fails.
pub fn encode_png(image: &image::RgbaImage, path: &Path) -> Result<Vec<u8>, ExportError> {
    let mut bytes = Vec::new();
    image::DynamicImage::ImageRgba8(image.clone())
        .write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .map_err(|e| ExportError::Write {
            path: path.to_path_buf(),
            reason: e.to_string(),
        })?;
    Ok(bytes)
}

/// Writes `image` as a PNG at `path`, atomically.
///
/// # Errors
/// As [`write_atomic`].
pub fn write_png(
    path: &Path,
    image: &image::RgbaImage,
    overwrite: bool,
) -> Result<(), ExportError> {
    check_destination(path, overwrite)?;
    let bytes = encode_png(image, path)?;
    write_atomic(path, &bytes, overwrite)
}

/// Writes `bytes` into `folder` as `<stem>-NNNN.<extension>` with the first free number, never
/// overwriting; returns the path written.
///
/// # Errors
/// As [`write_atomic`], or when 10 000 names are taken.
pub fn write_new_name(
    folder: &Path,
    stem: &str,
    extension: &str,
    bytes: &[u8],
) -> Result<PathBuf, ExportError> {
    for index in 1..10_000 {
        let path = folder.join(format!("{stem}-{index:04}.{extension}"));
        if path.exists() {
            continue;
        }
        match write_atomic(&path, bytes, false) {
            Ok(()) => return Ok(path),
            // Taken between the check and the rename: try the next name.
            Err(ExportError::Exists(_)) => {}
            Err(e) => return Err(e),
        }
    }
    Err(ExportError::Write {
        path: folder.join(stem),
        reason: "no free file name left".to_owned(),
    })
}
