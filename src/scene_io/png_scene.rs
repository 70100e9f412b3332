//! PNGs that carry their scene: every image the tool exports holds the scene that made it, as
//! TOML in an iTXt chunk, so that any render can be reproduced from the file alone.

use std::io::Cursor;
use std::path::Path;

use crate::bounded_read::read_bounded;
use crate::scene::Scene;
use crate::scene_io::scene_file::{self, SceneFileError};

/// Keyword of the text chunk that holds the scene.
pub const SCENE_KEYWORD: &str = "specular-lab:scene";

/// The largest PNG read for its scene, in bytes (a 16k × 16k RGBA render fits).
pub const MAX_PNG_BYTES: u64 = 1 << 30;

/// The eight bytes every PNG starts with.
const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];

/// A PNG that could not be written with its scene, or whose scene could not be read.
#[derive(Debug, thiserror::Error)]
pub enum PngSceneError {
    /// The file could not be read.
    #[error("{origin}: cannot read the PNG: {reason}")]
    Read {
        /// The file.
        origin: String,
        /// The operating system's reason.
        reason: String,
    },
    /// The bytes do not start with the PNG signature.
    #[error("{origin}: not a PNG (the file does not start with the PNG signature)")]
    NotPng {
        /// The file.
        origin: String,
    },
    /// The PNG is truncated or damaged.
    #[error("{origin}: corrupt PNG: {reason}")]
    Corrupt {
        /// The file.
        origin: String,
        /// The decoder's reason.
        reason: String,
    },
    /// A valid PNG without a scene.
    #[error(
        "{origin}: has no specular-lab scene chunk (a text chunk with keyword \
         '{SCENE_KEYWORD}'); only PNGs exported by specular-lab carry one"
    )]
    NoScene {
        /// The file.
        origin: String,
    },
    /// The scene chunk holds a scene that does not parse or validate. Its origin is
    /// `file.png[specular-lab:scene]`, its lines those of the chunk's text.
    #[error(transparent)]
    Scene(#[from] SceneFileError),
    /// The PNG could not be encoded.
    #[error("cannot encode the PNG: {reason}")]
    Encode {
        /// The encoder's reason.
        reason: String,
    },
}

/// Encodes `image` as an RGBA8 PNG whose iTXt chunk [`SCENE_KEYWORD`] holds `scene` as TOML
/// (written before the image data, so readers find it without decoding the pixels).
///
/// # Errors
/// [`PngSceneError::Scene`] if the scene cannot be written as TOML (it is invalid),
/// [`PngSceneError::Encode`] if encoding fails (an empty image, say).
pub fn encode_png_with_scene(
    image: &image::RgbaImage,
    scene: &Scene,
) -> Result<Vec<u8>, PngSceneError> {
    let text = scene_file::to_toml(scene)?;
    let encode = |e: png::EncodingError| PngSceneError::Encode {
        reason: e.to_string(),
    };
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, image.width(), image.height());
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    encoder
        .add_itxt_chunk(SCENE_KEYWORD.to_owned(), text)
        .map_err(encode)?;
    let mut writer = encoder.write_header().map_err(encode)?;
    writer.write_image_data(image.as_raw()).map_err(encode)?;
    writer.finish().map_err(encode)?;
    Ok(bytes)
}

/// Reads the scene that `bytes` (a whole PNG file) carries; `origin` names the file in errors.
///
/// The whole PNG is decoded, so a truncated or damaged file is reported as such even when its
/// scene chunk survived. The scene is looked for in iTXt, then tEXt, then zTXt chunks, before
/// or after the image data. A relative texture path is returned as written.
///
/// # Errors
/// [`PngSceneError::NotPng`], [`PngSceneError::Corrupt`], [`PngSceneError::NoScene`], or
/// [`PngSceneError::Scene`] with the errors of [`scene_file::parse_scene`] for the origin
/// `<origin>[specular-lab:scene]`.
pub fn read_scene_from_png(bytes: &[u8], origin: &str) -> Result<Scene, PngSceneError> {
    if !bytes.starts_with(&PNG_SIGNATURE) {
        return Err(PngSceneError::NotPng {
            origin: origin.to_owned(),
        });
    }
    let corrupt = |e: png::DecodingError| PngSceneError::Corrupt {
        origin: origin.to_owned(),
        reason: e.to_string(),
    };
    let mut decoder = png::Decoder::new(Cursor::new(bytes));
    decoder.set_ignore_text_chunk(false);
    let mut reader = decoder.read_info().map_err(corrupt)?;
    // Row by row: the memory needed is one row, whatever the image size.
    while reader.next_row().map_err(corrupt)?.is_some() {}
    reader.finish().map_err(corrupt)?;
    let info = reader.info();
    let text = if let Some(chunk) = info.utf8_text.iter().find(|c| c.keyword == SCENE_KEYWORD) {
        chunk.get_text().map_err(corrupt)?
    } else if let Some(chunk) = info
        .uncompressed_latin1_text
        .iter()
        .find(|c| c.keyword == SCENE_KEYWORD)
    {
        chunk.text.clone()
    } else if let Some(chunk) = info
        .compressed_latin1_text
        .iter()
        .find(|c| c.keyword == SCENE_KEYWORD)
    {
        chunk.get_text().map_err(corrupt)?
    } else {
        return Err(PngSceneError::NoScene {
            origin: origin.to_owned(),
        });
    };
    Ok(scene_file::parse_scene(
        &text,
        &format!("{origin}[{SCENE_KEYWORD}]"),
    )?)
}

/// Reads the scene carried by the PNG file at `path`. A relative texture path is resolved
/// against the PNG's folder.
///
/// # Errors
/// [`PngSceneError::Read`] when the file cannot be read, and those of [`read_scene_from_png`].
pub fn load_scene_from_png(path: &Path) -> Result<Scene, PngSceneError> {
    let origin = path.display().to_string();
    let bytes = read_bounded(path, MAX_PNG_BYTES).map_err(|e| PngSceneError::Read {
        origin: origin.clone(),
        reason: e.to_string(),
    })?;
    let mut scene = read_scene_from_png(&bytes, &origin)?;
    scene_file::resolve_texture_path(&mut scene, path);
    scene_file::resolve_model_path(&mut scene, path);
    Ok(scene)
}

/// Whether `bytes` start like a PNG file.
#[must_use]
pub fn looks_like_png(bytes: &[u8]) -> bool {
    bytes.starts_with(&PNG_SIGNATURE)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gradient(w: u32, h: u32) -> image::RgbaImage {
        image::RgbaImage::from_fn(w, h, |x, y| {
            image::Rgba([
                (x * 7) as u8,
                (y * 13) as u8,
                ((x + y) * 3) as u8,
                200 + (x % 50) as u8,
            ])
        })
    }

    #[test]
    fn scene_and_pixels_round_trip() {
        let mut scene = Scene::default();
        scene.light.position = glam::Vec3::new(0.25, 1.5, -2.0);
        scene.material.phong_shininess = 0.123_456_7;
        let image = gradient(37, 21);
        let bytes = encode_png_with_scene(&image, &scene).expect("encodes");
        assert_eq!(read_scene_from_png(&bytes, "x.png").expect("reads"), scene);
        let decoded = image::load_from_memory(&bytes)
            .expect("decodes")
            .into_rgba8();
        assert_eq!(decoded, image);
    }

    #[test]
    fn the_scene_chunk_comes_before_the_pixels() {
        let bytes = encode_png_with_scene(&gradient(4, 4), &Scene::default()).expect("encodes");
        let find = |tag: &[u8]| {
            bytes
                .windows(4)
                .position(|w| w == tag)
                .expect("chunk present")
        };
        assert!(find(b"iTXt") < find(b"IDAT"));
    }

    #[test]
    fn a_scene_after_the_pixels_or_in_text_chunks_is_found() {
        let image = gradient(3, 2);
        let text = scene_file::to_toml(&Scene {
            show_light_marker: false,
            ..Scene::default()
        })
        .expect("valid");
        for chunk in ["tEXt", "zTXt", "iTXt-after"] {
            let mut bytes = Vec::new();
            let mut encoder = png::Encoder::new(&mut bytes, 3, 2);
            encoder.set_color(png::ColorType::Rgba);
            match chunk {
                "tEXt" => encoder.add_text_chunk(SCENE_KEYWORD.to_owned(), text.clone()),
                "zTXt" => encoder.add_ztxt_chunk(SCENE_KEYWORD.to_owned(), text.clone()),
                _ => Ok(()),
            }
            .expect("chunk added");
            let mut writer = encoder.write_header().expect("header");
            writer.write_image_data(image.as_raw()).expect("pixels");
            if chunk == "iTXt-after" {
                writer
                    .write_text_chunk(&png::text_metadata::ITXtChunk::new(SCENE_KEYWORD, &text))
                    .expect("late chunk");
            }
            writer.finish().expect("finished");
            let scene = read_scene_from_png(&bytes, "x.png").expect(chunk);
            assert!(!scene.show_light_marker, "{chunk}");
        }
    }

    #[test]
    fn bad_pngs_are_named() {
        let e = read_scene_from_png(b"hello", "a.png").expect_err("not a PNG");
        assert!(matches!(e, PngSceneError::NotPng { .. }), "{e}");
        let bytes = encode_png_with_scene(&gradient(40, 40), &Scene::default()).expect("encodes");
        let e = read_scene_from_png(&bytes[..bytes.len() / 2], "cut.png").expect_err("truncated");
        assert!(e.to_string().starts_with("cut.png: corrupt PNG"), "{e}");
        let plain = crate::export::encode_png(&gradient(2, 2), Path::new("p.png")).expect("png");
        let e = read_scene_from_png(&plain, "p.png").expect_err("no scene");
        assert!(
            e.to_string().contains("has no specular-lab scene chunk"),
            "{e}"
        );
    }

    #[test]
    fn an_invalid_scene_is_not_encoded() {
        let mut scene = Scene::default();
        scene.camera.near = f32::NAN;
        let e = encode_png_with_scene(&gradient(2, 2), &scene).expect_err("refused");
        assert!(e.to_string().contains("camera.near"), "{e}");
    }
}
