//! The lobe in 3D: for one light direction L, the values f(L, ω) of a lobe over the hemisphere
//! of directions ω about the normal N = +Z, on a grid of polar angle θ (0° to 90°) and azimuth
//! φ (0° to 360°), the surface r(ω) = f(L, ω) / max f drawn from them; and which L the views
//! use: the inspected floor point's, else the one at the scene's mirror point (where the
//! highlight is centred, as the polar plot takes it).

use glam::DVec3;

use super::brdf_lobe::BrdfLobe;
use super::inspector::Inspection;
use super::matching::mirror_point;
use crate::gpu::lobe_eval::LobeEvalError;
use crate::scene::Scene;

/// Rows of the grid from θ = 0° to 90° (steps of 1°).
pub const THETA_STEPS: usize = 90;
/// Columns of the grid round φ (steps of 2°).
pub const PHI_STEPS: usize = 180;

/// A direction of the floor's frame (normal +y) in the lobe's frame (normal +z): a rotation
/// about x, the one the BRDF views share.
#[must_use]
pub fn floor_to_z_up(d: DVec3) -> DVec3 {
    DVec3::new(d.x, -d.z, d.y)
}

/// The mirror direction R of L about N = +Z: 2(N·L)N − L.
#[must_use]
pub fn mirror_direction(l: DVec3) -> DVec3 {
    2.0 * l.z * DVec3::Z - l
}

/// The unit direction at polar angle θ and azimuth φ (degrees) about +Z.
#[must_use]
pub fn direction(theta_deg: f64, phi_deg: f64) -> DVec3 {
    let (sin_t, cos_t) = theta_deg.to_radians().sin_cos();
    let (sin_p, cos_p) = phi_deg.to_radians().sin_cos();
    DVec3::new(sin_t * cos_p, sin_t * sin_p, cos_t)
}

/// The polar angle θ and azimuth φ in [0°, 360°) of `d` about +Z, degrees.
#[must_use]
pub fn angles_deg(d: DVec3) -> [f64; 2] {
    [
        d.x.hypot(d.y).atan2(d.z).to_degrees(),
        d.y.atan2(d.x).to_degrees().rem_euclid(360.0),
    ]
}

/// Where the views' light direction comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightAt {
    /// The inspected floor point.
    Inspected,
    /// The scene's mirror point, where the highlight is centred.
    MirrorPoint,
}

/// The light direction the 3D lobe is drawn for, in the lobe's frame (unit, above the floor).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LobeLight {
    /// L, unit, z > 0.
    pub l: DVec3,
    /// Which floor point it is seen from.
    pub at: LightAt,
}

/// The light direction at the inspected point when one is picked and the light is above the
/// floor there, else at the scene's mirror point; None when the light is not above the floor.
#[must_use]
pub fn lobe_light(scene: &Scene, inspection: Option<&Inspection>) -> Option<LobeLight> {
    if let Some(inspection) = inspection {
        let l = floor_to_z_up(inspection.l);
        return (l.z > 0.0).then_some(LobeLight {
            l,
            at: LightAt::Inspected,
        });
    }
    let p = mirror_point(scene)?;
    let l = floor_to_z_up(scene.light.position.as_dvec3() - p).try_normalize()?;
    (l.z > 0.0).then_some(LobeLight {
        l,
        at: LightAt::MirrorPoint,
    })
}

/// The one line above the 3D view: what it shows and at which L.
#[must_use]
pub fn lobe_caption(light: &LobeLight) -> String {
    let [theta, phi] = angles_deg(light.l);
    let at = match light.at {
        LightAt::Inspected => "the inspected point",
        LightAt::MirrorPoint => "the mirror point",
    };
    format!(
        "r(ω) = f(L, ω) over the hemisphere, radius scaled to the lobe's largest value; \
         L at θ {theta:.1}°, φ {phi:.1}° (from {at})"
    )
}

/// The values of a lobe over the hemisphere for one L.
#[derive(Clone, Debug, PartialEq)]
pub struct LobeSurface {
    /// L, unit, in the lobe's frame.
    pub light: DVec3,
    /// θ of each row, degrees, 0° to 90°.
    pub theta_deg: Vec<f64>,
    /// φ of each column, degrees, from 0° (360° is column 0 again).
    pub phi_deg: Vec<f64>,
    /// f(L, ω) at (row r, column c) at `values[r * phi_deg.len() + c]`.
    pub values: Vec<f64>,
    /// The largest finite value (0 when nothing is above 0).
    pub max: f64,
}

impl LobeSurface {
    /// The direction of (row, column).
    #[must_use]
    pub fn direction(&self, row: usize, column: usize) -> DVec3 {
        direction(self.theta_deg[row], self.phi_deg[column])
    }

    /// f at (row, column).
    #[must_use]
    pub fn value(&self, row: usize, column: usize) -> f64 {
        self.values[row * self.phi_deg.len() + column]
    }

    /// The surface's radius at (row, column): the value over the largest, in [0, 1] (a value
    /// a broken model gives, NaN or below 0, is 0; +∞ is 1); 0 where nothing is above 0.
    #[must_use]
    pub fn radius(&self, row: usize, column: usize) -> f64 {
        if self.max > 0.0 {
            let r = self.value(row, column) / self.max;
            if r.is_nan() { 0.0 } else { r.clamp(0.0, 1.0) }
        } else {
            0.0
        }
    }

    /// The point of the surface at (row, column): its direction times its radius.
    #[must_use]
    pub fn point(&self, row: usize, column: usize) -> DVec3 {
        self.direction(row, column) * self.radius(row, column)
    }

    /// The (row, column) of the largest radius (the first of equals).
    #[must_use]
    pub fn peak(&self) -> (usize, usize) {
        let columns = self.phi_deg.len();
        let index = self
            .values
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |(bi, bv), (i, v)| {
                if *v > bv { (i, *v) } else { (bi, bv) }
            })
            .0;
        (index / columns.max(1), index % columns.max(1))
    }
}

/// The grid's rows' θ: `THETA_STEPS + 1` values from 0° to 90°.
#[must_use]
pub fn theta_axis() -> Vec<f64> {
    (0..=THETA_STEPS)
        .map(|i| 90.0 * i as f64 / THETA_STEPS as f64)
        .collect()
}

/// The grid's columns' φ: `PHI_STEPS` values from 0°, 360° left out (it is 0°).
#[must_use]
pub fn phi_axis() -> Vec<f64> {
    (0..PHI_STEPS)
        .map(|i| 360.0 * i as f64 / PHI_STEPS as f64)
        .collect()
}

/// The largest finite value of `values`, at least 0.
#[must_use]
pub fn finite_max(values: &[f64]) -> f64 {
    values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
}

/// The values of `lobe` for light `l` (unit, lobe frame) at every direction of the grid (one
/// batch: one dispatch for a model file).
///
/// # Errors
/// [`LobeEvalError`] when a model file's evaluation fails.
pub fn lobe_surface(lobe: &BrdfLobe<'_>, l: DVec3) -> Result<LobeSurface, LobeEvalError> {
    let theta_deg = theta_axis();
    let phi_deg = phi_axis();
    let pairs: Vec<[DVec3; 2]> = theta_deg
        .iter()
        .flat_map(|t| phi_deg.iter().map(move |p| [l, direction(*t, *p)]))
        .collect();
    let values = lobe.values(&pairs)?;
    let max = finite_max(&values);
    Ok(LobeSurface {
        light: l,
        theta_deg,
        phi_deg,
        values,
        max,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn directions_and_angles_round_trip() {
        for (theta, phi) in [(0.0, 0.0), (30.0, 45.0), (89.0, 300.0), (60.0, 180.0)] {
            let d = direction(theta, phi);
            assert!((d.length() - 1.0).abs() < 1e-12);
            let [t, p] = angles_deg(d);
            assert!((t - theta).abs() < 1e-9, "{theta} {t}");
            if theta > 0.0 {
                assert!((p - phi).abs() < 1e-9, "{phi} {p}");
            }
        }
    }

    #[test]
    fn the_chapter_light_is_seen_from_the_mirror_point() {
        let scene = Scene::default();
        let light = lobe_light(&scene, None).expect("above the floor");
        assert_eq!(light.at, LightAt::MirrorPoint);
        let [theta, _] = angles_deg(light.l);
        assert!((theta - 3f64.atan().to_degrees()).abs() < 1e-9, "{theta}");
        let mut below = scene;
        below.light.position.y = below.floor.height - 1.0;
        assert_eq!(lobe_light(&below, None), None);
    }
}
