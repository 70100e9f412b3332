//! Scenes in and out of files: TOML scene files with errors that point at a line and column
//! ([`scene_file`]), PNGs that carry their scene in a text chunk ([`png_scene`], built on the
//! TOML form), and the scene a user names on the command line or in the app ([`scene_source`]:
//! a file, a PNG or a preset).
//!
//! Dependencies run one way: `png_scene` uses `scene_file`, `scene_source` uses both, and none
//! of them is used by [`crate::scene`].

pub mod png_scene;
pub mod scene_file;
pub mod scene_source;
