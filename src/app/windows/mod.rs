//! The app's floating windows. Each is a struct with one `show(ui, env)`: it draws itself (when
//! open) over the root `ui` and reads the scene and the GPU from [`WindowEnv`].
//!
//! - [`inspector::InspectorWindow`]: the picked floor point's vectors, angles and values.
//! - [`stability::StabilityWindow`]: the stability probe, run in the background.
//! - [`report::ReportWindow`]: the error-against-run-time report, run in the background.
//! - [`model_check::ModelCheckWindow`]: the check of a loaded model file, run in the background.
//! - [`brdf_slice::BrdfSliceWindow`]: the θh/θd image slice of the shown models, in the
//!   background.
//! - [`albedo::AlbedoWindow`]: the shown models' albedo against incidence, in the background.
//! - [`brdf_settings::BrdfWindowSettings`]: the BRDF windows' settings as they persist.
//! - [`lobe_3d::Lobe3dWindow`]: the shown models' lobes in 3D for the current light, computed
//!   in the background and drawn on the GPU.

pub mod albedo;
pub mod brdf_settings;
pub mod brdf_slice;
pub mod inspector;
pub mod lobe_3d;
pub mod model_check;
pub mod report;
pub mod stability;

use std::path::Path;

use super::choice_labels::Resolved;
use crate::analysis::inspector::Inspection;
use crate::gpu::GpuContext;
use crate::scene::Scene;

/// What every window reads: the scene, its model files, the inspected point, the working
/// folder and the viewport's GPU (None without one).
pub struct WindowEnv<'a> {
    /// The scene being edited.
    pub scene: &'a Scene,
    /// The scene's model files, checked.
    pub resolved: &'a Resolved,
    /// The inspected floor point, taken apart, if one is picked.
    pub inspection: Option<Inspection>,
    /// Where exports go.
    pub folder: &'a Path,
    /// The viewport's GPU, shared by background jobs.
    pub gpu: Option<&'a GpuContext>,
    /// Where the viewport is on screen (None without one): windows open beside it.
    pub viewport_rect: Option<eframe::egui::Rect>,
}
