//! The BRDF image slice: a lobe f(L, V) over Rusinkiewicz's half angle θh (across) and
//! difference angle θd (up), both over [0°, 90°], at one φd (90° unless chosen), as BRDF
//! Explorer and Burley's course notes print it; and the signed difference of two slices.
//!
//! Samples sit at the centres of an n × n grid of cells, so that no sample lies on the grid's
//! edges θh = 90° or θd = 90°, where L or V reaches the horizon for every φd. Where L or V lies
//! at or below the horizon (φd away from 90°: θh + θd > 90° at φd = 0) the slice holds 0, as
//! the shading contract gives, and the lobe is not evaluated there.

use glam::DVec3;

use super::brdf_lobe::BrdfLobe;
use super::half_diff::{HalfDiff, directions};
use crate::gpu::lobe_eval::LobeEvalError;

/// φd when none is chosen: BRDF Explorer's and Burley's slice.
pub const DEFAULT_PHI_D_DEG: f64 = 90.0;
/// The fewest samples along each axis the views use.
pub const MIN_SLICE_SAMPLES: usize = 256;
/// The title of a pair's signed difference, the panel right of the pair's two.
pub const DIFFERENCE_TITLE: &str = "difference: left − right";
/// What a signed difference's values are, as its colour bar names them.
pub const DIFFERENCE_VALUE_NAME: &str = "left − right";

/// Samples of f over the (θh, θd) square at one φd.
#[derive(Clone, Debug, PartialEq)]
pub struct Slice {
    /// Samples along each axis, n.
    pub samples: usize,
    /// φd, degrees.
    pub phi_d_deg: f64,
    /// θh of each column, degrees (cell centres over [0°, 90°]).
    pub theta_h_deg: Vec<f64>,
    /// θd of each row, degrees (the same centres).
    pub theta_d_deg: Vec<f64>,
    /// f at (θh column c, θd row r) at `values[r * samples + c]`.
    pub values: Vec<f64>,
    /// The smallest value.
    pub min: f64,
    /// The largest value.
    pub max: f64,
}

impl Slice {
    /// f at column `h` (θh) and row `d` (θd).
    #[must_use]
    pub fn value(&self, h: usize, d: usize) -> f64 {
        self.values[d * self.samples + h]
    }

    /// A slice of `values` on the grid of `samples` at `phi_d_deg`, its range taken.
    fn from_values(samples: usize, phi_d_deg: f64, values: Vec<f64>) -> Self {
        let axis = slice_axis(samples);
        let (min, max) = values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(*v), hi.max(*v))
            });
        Self {
            samples,
            phi_d_deg,
            theta_h_deg: axis.clone(),
            theta_d_deg: axis,
            values,
            min,
            max,
        }
    }
}

/// The one line that says what a slice at `phi_d_deg` shows.
#[must_use]
pub fn slice_caption(phi_d_deg: f64) -> String {
    format!(
        "f at φd = {phi_d_deg}°: θh (half vector from the normal) across, θd (light from the \
         half vector) up; 0 where L or V is below the horizon"
    )
}

/// Two slices that do not share a grid.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error(
    "the slices differ in their grid: {a_samples} samples at φd = {a_phi_d}° against \
     {b_samples} at φd = {b_phi_d}°"
)]
pub struct SliceMismatch {
    /// The first slice's samples per axis.
    pub a_samples: usize,
    /// The first slice's φd, degrees.
    pub a_phi_d: f64,
    /// The second slice's samples per axis.
    pub b_samples: usize,
    /// The second slice's φd, degrees.
    pub b_phi_d: f64,
}

/// The cell centres of `samples` cells over [0°, 90°], degrees.
#[must_use]
pub fn slice_axis(samples: usize) -> Vec<f64> {
    (0..samples)
        .map(|i| (i as f64 + 0.5) * 90.0 / samples as f64)
        .collect()
}

/// The (L, V) pair of every sample of the slice, row by row (θd), θh along each row.
#[must_use]
pub fn slice_pairs(samples: usize, phi_d_deg: f64) -> Vec<[DVec3; 2]> {
    let axis = slice_axis(samples);
    let phi_d = phi_d_deg.to_radians();
    axis.iter()
        .flat_map(|d| {
            axis.iter().map(move |h| {
                directions(HalfDiff {
                    theta_h: h.to_radians(),
                    theta_d: d.to_radians(),
                    phi_d,
                })
            })
        })
        .collect()
}

/// The slice of `lobe` on `samples` × `samples` cells at φd = `phi_d_deg`: every pair above
/// the horizon evaluated in one batch (one GPU dispatch for a model file), 0 for the rest.
///
/// # Errors
/// [`LobeEvalError`] when a model file's evaluation fails on the device.
pub fn slice(lobe: &BrdfLobe<'_>, samples: usize, phi_d_deg: f64) -> Result<Slice, LobeEvalError> {
    let pairs = slice_pairs(samples, phi_d_deg);
    let above = |[l, v]: &[DVec3; 2]| l.z > 0.0 && v.z > 0.0;
    let visible: Vec<[DVec3; 2]> = pairs.iter().copied().filter(above).collect();
    let mut found = lobe.values(&visible)?.into_iter();
    let values = pairs
        .iter()
        .map(|pair| {
            if above(pair) {
                found.next().unwrap_or(f64::NAN)
            } else {
                0.0
            }
        })
        .collect();
    Ok(Slice::from_values(samples, phi_d_deg, values))
}

/// The signed difference a − b, sample by sample.
///
/// # Errors
/// [`SliceMismatch`] when the slices differ in samples or φd.
pub fn slice_difference(a: &Slice, b: &Slice) -> Result<Slice, SliceMismatch> {
    if a.samples != b.samples || a.phi_d_deg.to_bits() != b.phi_d_deg.to_bits() {
        return Err(SliceMismatch {
            a_samples: a.samples,
            a_phi_d: a.phi_d_deg,
            b_samples: b.samples,
            b_phi_d: b.phi_d_deg,
        });
    }
    let values = a.values.iter().zip(&b.values).map(|(x, y)| x - y).collect();
    Ok(Slice::from_values(a.samples, a.phi_d_deg, values))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::half_diff::half_diff;
    use crate::shading::Model;

    const N: usize = MIN_SLICE_SAMPLES;

    fn builtin(model: Model, shininess: f64) -> BrdfLobe<'static> {
        BrdfLobe::Builtin {
            model,
            shininess,
            normalized: false,
        }
    }

    #[test]
    fn blinn_phong_depends_on_theta_h_alone_as_cos_theta_h_to_the_n() {
        // The half vector is H itself: N·H = cos θh at every θd.
        for n in [1.0, 8.0, 32.0, 500.0] {
            let s = slice(&builtin(Model::BlinnPhong, n), N, DEFAULT_PHI_D_DEG).expect("f64");
            for d in 0..N {
                for h in 0..N {
                    let expected = s.theta_h_deg[h].to_radians().cos().powf(n);
                    let got = s.value(h, d);
                    assert!((got - expected).abs() < 1e-12, "n {n} ({h}, {d}): {got}");
                }
            }
        }
    }

    #[test]
    fn phong_varies_with_theta_d_as_its_closed_form_says() {
        // At φd = 90°, L = (cos θd sin θh, sin θd, cos θd cos θh) and V = (cos θd sin θh,
        // −sin θd, cos θd cos θh); R = (−Lx, −Ly, Lz), so R·V = sin² θd + cos² θd cos 2θh.
        let n = 8.0;
        let s = slice(&builtin(Model::Phong, n), N, DEFAULT_PHI_D_DEG).expect("f64");
        for d in 0..N {
            for h in 0..N {
                let (th, td) = (s.theta_h_deg[h].to_radians(), s.theta_d_deg[d].to_radians());
                let c = td.sin().powi(2) + td.cos().powi(2) * (2.0 * th).cos();
                let expected = c.max(0.0).powf(n);
                assert!((s.value(h, d) - expected).abs() < 1e-9, "({h}, {d})");
            }
        }
        // Not a function of θh alone: down the column at θh ≈ 30° it runs from cos 60°^8
        // to nearly 1.
        let column: Vec<f64> = (0..N).map(|d| s.value(N / 3, d)).collect();
        let spread =
            column.iter().copied().fold(0.0, f64::max) - column.iter().copied().fold(1.0, f64::min);
        assert!(spread > 0.9, "{spread}");
    }

    #[test]
    fn the_slice_coordinates_map_back_to_their_pairs() {
        for phi_d_deg in [0.0, 37.0, 90.0, 180.0, 270.0] {
            let pairs = slice_pairs(N, phi_d_deg);
            let axis = slice_axis(N);
            for (i, [l, v]) in pairs.iter().enumerate() {
                let (th, td) = (axis[i % N].to_radians(), axis[i / N].to_radians());
                let pd = phi_d_deg.to_radians();
                // Built here from the definition: H at θh in the x–z plane, L at θd from H
                // towards the azimuth φd of H's frame, V its mirror about H.
                let h = DVec3::new(th.sin(), 0.0, th.cos());
                let x = DVec3::new(th.cos(), 0.0, -th.sin());
                let expected_l = td.cos() * h + td.sin() * (pd.cos() * x + pd.sin() * DVec3::Y);
                let expected_v = 2.0 * expected_l.dot(h) * h - expected_l;
                assert!((*l - expected_l).length() < 1e-12, "{phi_d_deg}° {i}");
                assert!((*v - expected_v).length() < 1e-12, "{phi_d_deg}° {i}");
                let back = half_diff(*l, *v).expect("a half vector");
                assert!(
                    (back.theta_h - th).abs() < 1e-9,
                    "{phi_d_deg}° {i}: {back:?}"
                );
                assert!(
                    (back.theta_d - td).abs() < 1e-9,
                    "{phi_d_deg}° {i}: {back:?}"
                );
                let turn = (back.phi_d - pd).rem_euclid(std::f64::consts::TAU);
                assert!(
                    turn.min(std::f64::consts::TAU - turn) < 1e-9,
                    "{i}: {back:?}"
                );
            }
        }
    }

    #[test]
    fn points_below_the_horizon_are_zero() {
        // At φd = 0, L is at θh + θd and V at θh − θd from the normal, in the x–z plane.
        let s = slice(&builtin(Model::BlinnPhong, 1.0), N, 0.0).expect("f64");
        for d in 0..N {
            for h in 0..N {
                let elevation = 90.0 - (s.theta_h_deg[h] + s.theta_d_deg[d]);
                if elevation.abs() < 1e-9 {
                    // On the horizon itself: cos 90° rounds to 6e-17 either way.
                    continue;
                }
                if elevation < 0.0 {
                    assert!(s.value(h, d).abs() < f64::EPSILON, "({h}, {d})");
                } else {
                    assert!(s.value(h, d) > 0.0, "({h}, {d})");
                }
            }
        }
    }

    #[test]
    fn a_slice_minus_itself_is_zero_and_the_grids_must_match() {
        let a = slice(&builtin(Model::Phong, 8.0), N, 90.0).expect("f64");
        let zero = slice_difference(&a, &a).expect("same grid");
        assert!(zero.values.iter().all(|v| v.abs() < f64::EPSILON));
        assert!(zero.min.abs() < f64::EPSILON && zero.max.abs() < f64::EPSILON);
        let b = slice(&builtin(Model::BlinnPhong, 8.0), N, 90.0).expect("f64");
        let diff = slice_difference(&a, &b).expect("same grid");
        assert!(
            diff.min < 0.0 && diff.max > 0.0,
            "{} {}",
            diff.min,
            diff.max
        );
        let other = slice(&builtin(Model::Phong, 8.0), N, 45.0).expect("f64");
        assert!(slice_difference(&a, &other).is_err());
    }
}
