//! What every section of the side panel reads and reports through ([`PanelEnv`]), and the one
//! shape they share ([`PanelSection`]), as the floating windows share `windows::WindowEnv`: a
//! section edits the scene, says what it did in the status line, opens a file dialog (whose
//! answer the app routes by its purpose, in one place) or asks the app for work that is the
//! app's ([`PanelRequest`]).

use std::path::Path;

use eframe::egui;

use super::choice_labels::Resolved;
use super::dialogs::FileDialogs;
use super::gpu_slot::GpuSlot;
use crate::scene::Scene;

/// Work a panel section asks of the app, done after the panel, in the same frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PanelRequest {
    /// Save the viewport as a new PNG in the working folder.
    Screenshot,
    /// Render the scene offscreen at this size and save it under a new name in the working
    /// folder.
    ExportToFolder([u32; 2]),
    /// Open the model check of `scene.model_files[index]`.
    CheckModel(usize),
    /// Open the Stability window.
    OpenStability,
    /// Open the Report window.
    OpenReport,
    /// Open the BRDF slice window.
    OpenBrdfSlice,
    /// Open the Albedo window.
    OpenAlbedo,
    /// Open the BRDF lobe 3D window.
    OpenLobe3d,
}

/// What every panel section reads and reports through.
pub struct PanelEnv<'a> {
    /// The scene the controls edit.
    pub scene: &'a mut Scene,
    /// The status line: what the last action said.
    pub status: &'a mut Option<String>,
    /// The app's file dialogs: a section opens one and shows its status; the app takes the
    /// answer.
    pub dialogs: &'a mut FileDialogs,
    /// The viewport and its GPU (for background work on the viewport's device).
    pub gpu: &'a GpuSlot,
    /// The scene's model files, checked (`models[i]` for `scene.model_files[i]`).
    pub models: &'a Resolved,
    /// The working folder: where screenshots and exports go, and where dialogs start.
    pub folder: &'a Path,
    /// What the sections asked of the app this frame, in order.
    pub requests: Vec<PanelRequest>,
}

impl PanelEnv<'_> {
    /// Says `message` in the status line.
    pub fn say(&mut self, message: impl Into<String>) {
        *self.status = Some(message.into());
    }
}

/// A section of the side panel: one `ui` that draws it and edits or reports through `env`.
pub trait PanelSection {
    /// Draws the section into `ui`.
    fn ui(&mut self, ui: &mut egui::Ui, env: &mut PanelEnv<'_>);
}
