//! What can go wrong with a scene file, and where in the file it is.

use crate::export::ExportError;
use crate::scene::SceneError;

/// Where in a scene file a problem is: the file, the 1-based line and column, the dotted field.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    /// The file's name as the user gave it (or a description such as `shot.png[chunk]`).
    pub origin: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, counted in characters.
    pub column: usize,
    /// Dotted path of the field, e.g. `light.position.y`; empty where the problem lies outside
    /// any field (a broken table header at the top of the file, say).
    pub field: String,
}

impl std::fmt::Display for Location {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}:{}", self.origin, self.line, self.column)?;
        if !self.field.is_empty() {
            write!(f, ": {}", self.field)?;
        }
        Ok(())
    }
}

/// A scene file that could not be read, understood, accepted or written.
#[derive(Debug, thiserror::Error)]
pub enum SceneFileError {
    /// The file could not be read (missing, unreadable, a folder, too large).
    #[error("{origin}: cannot read the scene file: {reason}")]
    Read {
        /// The file.
        origin: String,
        /// The operating system's reason, or why the file was refused.
        reason: String,
    },
    /// The file is not UTF-8 text, as TOML must be.
    #[error(
        "{at}: not UTF-8 text (byte 0x{byte:02x}); a scene file is TOML, which is always UTF-8"
    )]
    NotUtf8 {
        /// Where the first byte that is not UTF-8 lies.
        at: Location,
        /// That byte.
        byte: u8,
    },
    /// The file is not valid TOML.
    #[error("{at}: invalid TOML: {problem}")]
    Syntax {
        /// Where the parser stopped, and the field it was reading if it knows.
        at: Location,
        /// The parser's account.
        problem: String,
    },
    /// A field the tool does not know, or a value of the wrong type.
    #[error("{at}: {problem}")]
    Field {
        /// Where the field or value is.
        at: Location,
        /// What is wrong and what is allowed.
        problem: String,
    },
    /// A value of the right type outside the accepted range ([`Scene::validate`]).
    #[error("{at}: {problem}")]
    Value {
        /// Where the value is (or the nearest enclosing table when the file leaves it out).
        at: Location,
        /// What is wrong and what is allowed.
        problem: String,
    },
    /// The scene to be written is not valid, so the file could not be read back.
    #[error("not saving an invalid scene: {0}")]
    Invalid(#[from] SceneError),
    /// The scene could not be expressed as TOML (a texture path that is not UTF-8, say).
    #[error("cannot write the scene as TOML: {reason}")]
    Serialize {
        /// The serializer's reason.
        reason: String,
    },
    /// Writing the file failed; nothing was left behind.
    #[error(transparent)]
    Save(#[from] ExportError),
}

impl SceneFileError {
    /// The place in the file the error points at, for errors that have one.
    #[must_use]
    pub fn location(&self) -> Option<&Location> {
        match self {
            Self::NotUtf8 { at, .. }
            | Self::Syntax { at, .. }
            | Self::Field { at, .. }
            | Self::Value { at, .. } => Some(at),
            _ => None,
        }
    }
}
