//! The floor's albedo image: the embedded wood, or a user's file.

use std::path::Path;

use crate::bounded_read::read_bounded;
use crate::scene::Floor;

/// The largest texture file read, in bytes.
pub const MAX_TEXTURE_FILE_BYTES: u64 = 256 << 20;

/// The largest side of a texture decoded, in pixels (larger ones are refused before decoding;
/// ones up to this but beyond the adapter's limit are downscaled after).
pub const MAX_TEXTURE_SIDE: u32 = 16_384;

/// The most memory the decoder may allocate for one texture, in bytes.
pub const MAX_DECODE_BYTES: u64 = 1 << 30;

/// `assets/wood.png`, drawn by `examples/gen_wood/` and embedded so the binary runs from any
/// folder with no files beside it.
pub const WOOD_PNG: &[u8] = include_bytes!("../../assets/wood.png");

/// A texture that could not be used. The message names the file.
#[derive(Debug, thiserror::Error)]
#[error("texture '{path}': {reason}")]
pub struct TextureError {
    /// The file, or `<embedded wood>`.
    pub path: String,
    /// What went wrong.
    pub reason: String,
}

/// Decodes the embedded wood texture.
///
/// # Errors
/// Only if the embedded file is corrupt, which a test rules out.
pub fn embedded_wood() -> Result<image::RgbaImage, TextureError> {
    image::load_from_memory_with_format(WOOD_PNG, image::ImageFormat::Png)
        .map(image::DynamicImage::into_rgba8)
        .map_err(|e| TextureError {
            path: "<embedded wood>".to_owned(),
            reason: e.to_string(),
        })
}

/// Reads a PNG or JPEG texture from `path`.
///
/// # Errors
/// [`TextureError`] naming the file when it is missing, unreadable, corrupt or empty.
pub fn load_texture_file(path: &Path) -> Result<image::RgbaImage, TextureError> {
    let origin = path.display().to_string();
    let bytes = read_bounded(path, MAX_TEXTURE_FILE_BYTES).map_err(|e| TextureError {
        path: origin.clone(),
        reason: e.to_string(),
    })?;
    decode_texture(&bytes, &origin)
}

/// Decodes the bytes of a PNG or JPEG texture file; `origin` names it in errors.
///
/// # Errors
/// [`TextureError`] naming `origin` when the bytes are no PNG or JPEG, declare a size beyond
/// [`MAX_TEXTURE_SIDE`] or [`MAX_DECODE_BYTES`], are corrupt, or hold an empty image.
pub fn decode_texture(bytes: &[u8], origin: &str) -> Result<image::RgbaImage, TextureError> {
    let fail = |reason: String| TextureError {
        path: origin.to_owned(),
        reason,
    };
    let format =
        image::guess_format(bytes).map_err(|_| fail("not a PNG or JPEG image".to_owned()))?;
    if !matches!(format, image::ImageFormat::Png | image::ImageFormat::Jpeg) {
        return Err(fail(format!(
            "{format:?} images are not supported; use PNG or JPEG"
        )));
    }
    let mut reader = image::ImageReader::with_format(std::io::Cursor::new(bytes), format);
    // The declared size is checked before any pixel is decoded: a few header bytes must not make
    // the decoder allocate gigabytes.
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_TEXTURE_SIDE);
    limits.max_image_height = Some(MAX_TEXTURE_SIDE);
    limits.max_alloc = Some(MAX_DECODE_BYTES);
    reader.limits(limits);
    let decoded = reader.decode().map_err(|e| match e {
        image::ImageError::Limits(_) => fail(format!(
            "declares a size beyond {MAX_TEXTURE_SIDE}×{MAX_TEXTURE_SIDE} pixels or \
             {MAX_DECODE_BYTES} bytes decoded; refused before decoding"
        )),
        other => fail(format!("cannot decode: {other}")),
    })?;
    if decoded.width() == 0 || decoded.height() == 0 {
        return Err(fail("the image is empty".to_owned()));
    }
    Ok(decoded.into_rgba8())
}

/// The albedo image of `floor`: its own file if it names one, else the embedded wood.
///
/// # Errors
/// [`TextureError`] from [`load_texture_file`].
pub fn load_albedo(floor: &Floor) -> Result<image::RgbaImage, TextureError> {
    match &floor.texture_path {
        Some(path) => load_texture_file(path),
        None => embedded_wood(),
    }
}

/// Halves `image` (keeping its aspect) until neither side exceeds `max_size`. Returns the image
/// and whether it had to shrink, so the caller can warn.
#[must_use]
pub fn fit_to_limit(image: image::RgbaImage, max_size: u32) -> (image::RgbaImage, bool) {
    let (w, h) = image.dimensions();
    if w <= max_size && h <= max_size {
        return (image, false);
    }
    let scale = f64::from(max_size) / f64::from(w.max(h));
    let nw = ((f64::from(w) * scale).floor() as u32).clamp(1, max_size);
    let nh = ((f64::from(h) * scale).floor() as u32).clamp(1, max_size);
    let resized = image::imageops::resize(&image, nw, nh, image::imageops::FilterType::Triangle);
    (resized, true)
}
