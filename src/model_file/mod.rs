//! Model files: a user's specular lobe written in WGSL or GLSL, beside Phong and Blinn-Phong.
//!
//! A model file is WGSL (`.wgsl`) or GLSL (`.glsl`, [`language`]) with a header of `// @` lines
//! ([`header`]) and one function,
//!
//! ```text
//! fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, PARAMS: f32...) -> f32
//! float specular(vec3 n, vec3 l, vec3 v, vec3 h, float PARAMS...)
//! ```
//!
//! called with unit vectors towards the normal, the light and the viewer, `h` =
//! normalize(l + v) (zero where l = -v), and the declared parameters in their order; a function
//! with two more vectors `x`, `y` after `h` gets the tangent frame (`shared/vectors.wgsl`: +x and
//! +z on the floor), told by its argument count ([`rules::takes_frame`]). A BRDF Explorer
//! `.brdf` file ([`brdf`]) is read into the same model. It is called
//! for every point, the light or the viewer below the surface included: returning 0 there is the
//! model's own job, as in an engine. It may call built-ins and its own helper functions; it may
//! not declare bindings, entry points, pipeline overrides or loops (a loop that never ends would
//! hang the GPU), which [`rules`] refuses by inspecting naga's IR. A WGSL file is checked as
//! written ([`wgsl`]); a GLSL file is translated to WGSL by naga ([`glsl`]), and the tool's
//! shaders are built of that WGSL.
//!
//! Every error names the user's file, line and column: `mylobe.wgsl:14:9: ...`.

use std::fmt::Write as _;
use std::hash::{Hash as _, Hasher as _};
use std::path::Path;

use crate::bounded_read::read_bounded;

pub mod brdf;
pub mod brdf_glsl;
pub mod brdf_param;
pub mod defined_use;
pub mod glsl;
pub mod header;
pub mod language;
pub mod naga_messages;
pub mod rules;
pub mod scene_ref;
pub mod wgsl;

pub use header::{Header, MAX_PARAMS, ParamDecl, ParamKind, ParamScale, Returns};
pub use language::{MODEL_EXTENSIONS, ModelLanguage, is_model_path};
pub use scene_ref::{SceneModelError, resolve_scene_model, scene_model_ref};

/// The largest model file read, in bytes: a lobe is a few dozen lines.
pub const MAX_MODEL_FILE_BYTES: u64 = 256 << 10;

/// The name of the function a model file defines.
pub const ENTRY_FUNCTION: &str = "specular";

/// Identifiers starting with this are the tool's own, in the shaders a model is built into.
pub const RESERVED_PREFIX: &str = "specular_lab_";

/// A place in a model file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Place {
    /// The file as the user named it.
    pub origin: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
}

impl std::fmt::Display for Place {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}:{}", self.origin, self.line, self.column)
    }
}

/// A model file that could not be read or used.
#[derive(Debug, thiserror::Error)]
pub enum ModelFileError {
    /// The file could not be read (missing, not a regular file, too large).
    #[error("{origin}: cannot read the model file: {reason}")]
    Read {
        /// The file.
        origin: String,
        /// Why.
        reason: String,
    },
    /// The file is not UTF-8 text, as a model file must be.
    #[error("{at}: not UTF-8 text (byte 0x{byte:02x}); model files are UTF-8")]
    NotUtf8 {
        /// Where the first byte that is not UTF-8 lies.
        at: Place,
        /// That byte.
        byte: u8,
    },
    /// A bad `// @` header line.
    #[error("{at}: {message}")]
    Header {
        /// Where.
        at: Place,
        /// What is wrong and what is expected.
        message: String,
    },
    /// The WGSL does not parse, does not validate, or breaks a rule of model files.
    #[error("{at}: {message}")]
    Wgsl {
        /// Where.
        at: Place,
        /// What is wrong, in one line.
        message: String,
    },
    /// A `.brdf` file's container is wrong: not `analytic`, a bad parameter line, a block left
    /// open.
    #[error("{at}: {message}")]
    Brdf {
        /// Where.
        at: Place,
        /// What is wrong and what is expected.
        message: String,
    },
    /// The GLSL does not parse, does not validate, breaks a rule of model files, or naga cannot
    /// translate it to WGSL.
    #[error("{at}: {message}")]
    Glsl {
        /// Where, in the user's file.
        at: Place,
        /// What is wrong, in one line.
        message: String,
    },
}

impl ModelFileError {
    /// Where in the file the error lies, for errors that point into it.
    #[must_use]
    pub fn place(&self) -> Option<&Place> {
        match self {
            Self::NotUtf8 { at, .. }
            | Self::Header { at, .. }
            | Self::Wgsl { at, .. }
            | Self::Brdf { at, .. }
            | Self::Glsl { at, .. } => Some(at),
            Self::Read { .. } => None,
        }
    }
}

/// A checked model file.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelFile {
    /// The file as the user named it.
    pub origin: String,
    /// What its header says.
    pub header: Header,
    /// The language it is written in.
    pub language: ModelLanguage,
    /// Its source, as read (in its language): what scenes and exported PNGs carry.
    pub source: String,
    /// The WGSL the tool's shaders are built of: the source itself for a WGSL file, naga's
    /// translation for a GLSL one.
    pub wgsl: String,
    /// A hash of the language and the source: pipelines built from it are cached by this.
    pub content_hash: u64,
    /// Whether its `specular` takes the tangent frame `x`, `y` after `h` (files written before
    /// the frame came take four vectors, and are called so).
    pub takes_frame: bool,
    /// Whether its `specular` returns RGB (a `vec3`): the floor shows the colour, the plots, the
    /// fit and the check its luminance (Rec. 709, [`brdf_glsl::LUMINANCE`]).
    pub returns_rgb: bool,
}

impl ModelFile {
    /// The model's name and its values (`params`, in header order), `GGX (Trowbridge-Reitz)
    /// roughness=0.25`: how the CLI's summaries and the app's BRDF views name it.
    #[must_use]
    pub fn describe(&self, params: &[f64]) -> String {
        let mut text = self.header.name.clone();
        for (decl, value) in self.header.params.iter().zip(params) {
            // Writing into a String cannot fail.
            let _ = write!(text, " {}={value}", decl.name);
        }
        text
    }

    /// What its values are in the plots, the fit and the check: "" for one value, or
    /// "luminance (Rec. 709) of " for an RGB model.
    #[must_use]
    pub fn value_meaning(&self) -> &'static str {
        if self.returns_rgb {
            "luminance (Rec. 709) of "
        } else {
            ""
        }
    }

    /// The parameters' default values, in order.
    #[must_use]
    pub fn default_params(&self) -> Vec<f64> {
        self.header.params.iter().map(|p| p.default).collect()
    }

    /// The largest value the model claims to return: its `@bound`, else 1 for a specular
    /// factor that is not normalized and none for a normalized one or a BRDF (whose peak grows
    /// without limit as it narrows).
    #[must_use]
    pub fn bound(&self) -> Option<f64> {
        self.header.bound.or(if self.header.value_is_brdf() {
            None
        } else {
            Some(1.0)
        })
    }
}

/// Reads and checks the model file at `path`.
///
/// # Errors
/// [`ModelFileError::Read`] when the file cannot be read, and those of [`parse_model_bytes`].
pub fn load_model_file(path: &Path) -> Result<ModelFile, ModelFileError> {
    let origin = path.display().to_string();
    let bytes = read_bounded(path, MAX_MODEL_FILE_BYTES).map_err(|e| ModelFileError::Read {
        origin: origin.clone(),
        reason: e.to_string(),
    })?;
    parse_model_bytes(&bytes, &origin)
}

/// Checks the bytes of a model file; `origin` names it in errors.
///
/// # Errors
/// [`ModelFileError::NotUtf8`], and those of [`parse_model`].
pub fn parse_model_bytes(bytes: &[u8], origin: &str) -> Result<ModelFile, ModelFileError> {
    match std::str::from_utf8(bytes) {
        Ok(source) => parse_model(source, origin),
        Err(e) => {
            let valid = e.valid_up_to();
            let prefix = String::from_utf8_lossy(&bytes[..valid]);
            let line = prefix.matches('\n').count() + 1;
            let column = prefix.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
            Err(ModelFileError::NotUtf8 {
                at: Place {
                    origin: origin.to_owned(),
                    line,
                    column,
                },
                byte: bytes[valid],
            })
        }
    }
}

/// Checks a model file's source: its header, then its WGSL or GLSL, or a `.brdf` file's
/// container and shader ([`brdf`]), as `origin`'s extension says ([`ModelLanguage::of_origin`]).
///
/// # Errors
/// [`ModelFileError::Header`], [`ModelFileError::Wgsl`], [`ModelFileError::Brdf`] or
/// [`ModelFileError::Glsl`], at their place in the file.
pub fn parse_model(source: &str, origin: &str) -> Result<ModelFile, ModelFileError> {
    let language = ModelLanguage::of_origin(origin);
    let (header, wgsl) = match language {
        ModelLanguage::Wgsl => {
            let header = header::parse_header(source, origin)?;
            wgsl::check_wgsl(source, origin, &header)?;
            (header, source.to_owned())
        }
        ModelLanguage::Glsl => {
            let header = header::parse_header(source, origin)?;
            let wgsl = glsl::translate_glsl(source, origin, &header)?;
            (header, wgsl)
        }
        ModelLanguage::Brdf => brdf::parse_brdf(source, origin)?,
    };
    // The WGSL the shaders are built of, parsed once more: whether its `specular` takes the
    // frame (it parsed and validated above; a failure here would be the tool's own).
    let translated = wgpu::naga::front::wgsl::parse_str(&wgsl).ok();
    let takes_frame = translated
        .as_ref()
        .is_some_and(|module| rules::takes_frame(module, &header));
    let returns_rgb = translated.as_ref().is_some_and(rules::returns_rgb);
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    language.hash(&mut hasher);
    source.hash(&mut hasher);
    Ok(ModelFile {
        origin: origin.to_owned(),
        header,
        language,
        source: source.to_owned(),
        wgsl,
        content_hash: hasher.finish(),
        takes_frame,
        returns_rgb,
    })
}
