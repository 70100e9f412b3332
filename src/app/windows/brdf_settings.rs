//! The BRDF windows' settings as the app's storage keeps them across runs: which of the slice,
//! albedo and 3D lobe windows are open, the slice's φd, samples and colour scale, and the 3D
//! view's orbit. A value from storage is brought into the ranges the windows offer (a
//! hand-edited file may hold anything).

use super::albedo::AlbedoWindow;
use super::brdf_slice::{BrdfSliceWindow, MAX_WINDOW_SAMPLES, SliceSettings};
use super::lobe_3d::{Lobe3dWindow, LobeSettings};
use crate::analysis::slice::MIN_SLICE_SAMPLES;
use crate::experiments::lobe_view::LobeOrbit;

/// The storage key of the BRDF windows' settings.
pub const BRDF_WINDOWS_KEY: &str = "specular-lab.brdf-windows";

/// The BRDF windows' settings.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct BrdfWindowSettings {
    /// Whether the BRDF slice window is open.
    pub slice_open: bool,
    /// Its φd, samples and log flag.
    pub slice: SliceSettings,
    /// Whether the albedo window is open.
    pub albedo_open: bool,
    /// Whether the 3D lobe window is open.
    pub lobe_open: bool,
    /// Its orbit.
    pub lobe: LobeSettings,
}

impl BrdfWindowSettings {
    /// The windows' settings now.
    #[must_use]
    pub fn of(slice: &BrdfSliceWindow, albedo: &AlbedoWindow, lobe: &Lobe3dWindow) -> Self {
        Self {
            slice_open: slice.open,
            slice: slice.settings.clone(),
            albedo_open: albedo.open,
            lobe_open: lobe.open,
            lobe: lobe.settings.clone(),
        }
    }

    /// Sets the windows to these settings, each value brought into its window's range (a
    /// non-finite one back to its default).
    pub fn apply(
        &self,
        slice: &mut BrdfSliceWindow,
        albedo: &mut AlbedoWindow,
        lobe: &mut Lobe3dWindow,
    ) {
        let defaults = SliceSettings::default();
        slice.open = self.slice_open;
        slice.settings = SliceSettings {
            phi_d_deg: if self.slice.phi_d_deg.is_finite() {
                self.slice.phi_d_deg.clamp(0.0, 360.0)
            } else {
                defaults.phi_d_deg
            },
            samples: self
                .slice
                .samples
                .clamp(MIN_SLICE_SAMPLES, MAX_WINDOW_SAMPLES),
            log: self.slice.log,
        };
        albedo.open = self.albedo_open;
        lobe.open = self.lobe_open;
        let orbit = self.lobe.orbit;
        lobe.settings.orbit = if orbit.yaw_deg.is_finite() && orbit.pitch_deg.is_finite() {
            // A drag of nothing brings both angles into their ranges.
            orbit.dragged([0.0, 0.0])
        } else {
            LobeOrbit::default()
        };
    }
}
