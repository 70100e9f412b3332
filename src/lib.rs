//! specular-lab: explore Phong and Blinn-Phong specular lighting on the chapter's wooden floor.
//!
//! Data flows one way: a [`scene::Scene`] is the only input of the GPU floor renderer
//! ([`gpu::FloorRenderer`]), the CPU reference ([`cpu::reference`]), the curves of
//! [`analysis`] and the [`experiments`]; the app edits a scene and the CLI loads one.
//! ARCHITECTURE.md at the repository root maps the modules and their layers.

pub mod analysis;
pub mod app;
pub mod bounded_read;
pub mod cli;
pub mod cpu;
pub mod experiments;
pub mod export;
pub mod gpu;
pub mod invariants;
pub mod model_file;
pub mod scene;
pub mod scene_io;
pub mod shading;
pub mod texture;
