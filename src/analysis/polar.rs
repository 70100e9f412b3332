//! Polar plots of the two specular lobes in the plane of incidence, in the manner of a BRDF
//! explorer's polar plot: pure f64, no UI types.
//!
//! The plane of incidence holds the normal N and the light direction L. Directions in it are
//! given by their angle φ from the normal, positive on the mirror side: the light sits at
//! −θi, its mirror direction R at +θi, and the horizon at ±90°. A direction at φ is drawn as the
//! point (sin φ, cos φ) scaled by the lobe's value, so the normal points up (+y) and the mirror
//! side is +x.
//!
//! In this plane both models depend on α = φ − θi only: Phong's cosine is V·R = cos α and
//! Blinn-Phong's is N·H = cos(α/2), since the half vector sits at (φ − θi)/2 from the normal.
//! Both lobes therefore peak exactly at the mirror direction for every incidence (the
//! Blinn-Phong lobe only changes shape out of the plane); what the incidence changes is where the
//! horizon cuts the lobe off. The values come from [`shading::light_terms`] with real vectors,
//! so the contract's cut-offs apply: 0 at and below the horizon, and Phong's 0 from α = 90° on.

use glam::DVec3;

use super::falloff::{MAX_POINTS, MIN_POINTS, STEP_GAP_DEG};
use super::numeric::linspace;
use crate::shading::{self, Model};

// exp(−746) is 0 in f64: beyond the angle where n·(−ln c) reaches this the lobe is exactly 0,
// so the dense share of the points is spent inside it (as in `falloff`).
const NEGLIGIBLE_LOG: f64 = 746.0;

// The share of the points given to the part of the sweep where the lobe is not negligible, when
// that part is smaller than the whole sweep; the rest covers the sweep uniformly.
const PEAK_SHARE: f64 = 0.85;

/// The unit direction at `deg` degrees from the normal (+y) in the plane of incidence (the xy
/// plane), positive toward +x: (sin φ, cos φ, 0).
///
/// The cosine is taken as sin(90° − |φ|) so that it is exactly 0 at ±90° (the horizon, where the
/// contract's "viewer on the surface" cut-off must apply exactly) and exactly 1 at 0°.
#[must_use]
pub fn plane_direction(deg: f64) -> DVec3 {
    DVec3::new(
        deg.to_radians().sin(),
        (90.0 - deg.abs()).to_radians().sin(),
        0.0,
    )
}

/// The incidence as the polar plot and the angular fit use it: |θi| clamped to [0°, 90°] (the
/// sign of the incidence only mirrors the plot); None for NaN.
#[must_use]
pub fn clamp_incidence(incidence_deg: f64) -> Option<f64> {
    (!incidence_deg.is_nan()).then(|| incidence_deg.abs().min(90.0))
}

/// The unit vector of the mirror direction R for a light at `incidence_deg` from the normal, in
/// the polar plot's coordinates: (sin θi, cos θi).
///
/// The incidence is taken as |θi| clamped to [0°, 90°]; NaN gives NaN.
#[must_use]
pub fn mirror_direction(incidence_deg: f64) -> [f64; 2] {
    match clamp_incidence(incidence_deg) {
        Some(theta) => {
            let r = plane_direction(theta);
            [r.x, r.y]
        }
        None => [f64::NAN; 2],
    }
}

/// The angle α in degrees between V and R beyond which the lobe is exactly 0 in f64 (or the end
/// of its support, when it never gets there).
fn lobe_extent_deg(model: Model, shininess: f64) -> f64 {
    // n·(−ln(1 − x)) = 746 at x = −expm1(−746/n); n = 0 gives x = 1, the end of the support.
    let x = -(-NEGLIGIBLE_LOG / shininess).exp_m1();
    // 1 − cos θ = x at θ = 2·asin(√(x/2)), accurate for small x where acos(1 − x) is not.
    let theta = (2.0 * (0.5 * x.clamp(0.0, 1.0)).sqrt().asin()).to_degrees();
    match model {
        Model::Phong => theta.min(90.0),
        Model::BlinnPhong => (2.0 * theta).min(180.0),
    }
}

/// The outgoing angles φ (degrees, sorted, no duplicates) at which [`polar_lobe`] samples.
fn sample_angles(model: Model, shininess: f64, incidence: f64, budget: usize) -> Vec<f64> {
    // The points every plot needs: both ends of the sweep and the points just inside them (the
    // lobe steps down to 0 at the horizon), the mirror direction (the exact peak), and Phong's
    // cutoff α = 90° with the point just on its lit side.
    let mut required = vec![
        -90.0,
        -90.0 + STEP_GAP_DEG,
        incidence,
        90.0 - STEP_GAP_DEG,
        90.0,
    ];
    if model == Model::Phong {
        let cutoff = incidence - 90.0;
        required.push(cutoff);
        required.push(cutoff + STEP_GAP_DEG);
    }
    required.retain(|phi| (-90.0..=90.0).contains(phi));
    let body = budget - required.len();

    let extent = lobe_extent_deg(model, shininess);
    let (lo, hi) = (
        (incidence - extent).max(-90.0),
        (incidence + extent).min(90.0),
    );
    let mut angles: Vec<f64> = if lo <= -90.0 && hi >= 90.0 {
        linspace(-90.0, 90.0, body).collect()
    } else {
        // A narrow lobe: most points around the mirror direction, where it is not negligible,
        // the rest over the whole sweep so that the zero part is drawn too.
        let dense = ((body as f64 * PEAK_SHARE).round() as usize).clamp(2, body - 2);
        linspace(lo, hi, dense)
            .chain(linspace(-90.0, 90.0, body - dense))
            .collect()
    };
    angles.extend(required);
    angles.sort_by(f64::total_cmp);
    angles.dedup();
    angles
}

/// The outgoing angles φ in degrees (sorted, no duplicates) at which [`polar_lobe`] samples
/// `model` with these arguments: for evaluating another lobe at the very same directions (a
/// model file's, on the GPU). Empty where [`polar_lobe`] is.
#[must_use]
pub fn polar_angles(model: Model, shininess: f64, incidence_deg: f64, points: usize) -> Vec<f64> {
    let (Ok(n), Some(incidence)) = (
        shading::validate_shininess(shininess),
        clamp_incidence(incidence_deg),
    ) else {
        return Vec::new();
    };
    sample_angles(model, n, incidence, points.clamp(MIN_POINTS, MAX_POINTS))
}

/// The polar lobe of `model` in the plane of incidence for a light at `incidence_deg` from the
/// normal: the points r(φ)·(sin φ, cos φ) for outgoing directions φ from −90° to 90°, in order
/// of increasing φ.
///
/// φ is measured from the normal, positive on the mirror side (see the module docs); r(φ) is the
/// specular factor of [`shading::light_terms`] with N = +y, L at −θi and V at φ, times the
/// normalization factor when `normalized`. The points include:
/// - both ends φ = ±90°, where r is exactly 0 (the viewer on the surface), and points
///   [`STEP_GAP_DEG`] inside them, so the step down at the horizon is drawn radially;
/// - the mirror direction φ = θi, where r is the lobe's peak: exactly 1 (or
///   [`shading::normalization_factor`]) for both models;
/// - for Phong the cutoff φ = θi − 90° (V·R = 0, r = 0) and a point [`STEP_GAP_DEG`] on its lit
///   side;
/// - most of the remaining points spread uniformly where the lobe is not negligible (above about
///   e^−746 of its peak), the rest uniformly over the sweep, so narrow lobes at high shininess
///   are resolved.
///
/// The incidence is taken as |θi| clamped to [0°, 90°]; at 90° the light lies on the surface and
/// every r is 0. `points` is clamped to [[`MIN_POINTS`], [`MAX_POINTS`]] and the result has at
/// most that many points. NaN incidence, or a shininess that [`shading::validate_shininess`]
/// refuses, gives an empty vector.
#[must_use]
pub fn polar_lobe(
    model: Model,
    shininess: f64,
    normalized: bool,
    incidence_deg: f64,
    points: usize,
) -> Vec<[f64; 2]> {
    let (Ok(n), Some(incidence)) = (
        shading::validate_shininess(shininess),
        clamp_incidence(incidence_deg),
    ) else {
        return Vec::new();
    };
    let budget = points.clamp(MIN_POINTS, MAX_POINTS);
    let to_light = plane_direction(-incidence);
    sample_angles(model, n, incidence, budget)
        .into_iter()
        .map(|phi| {
            let v = plane_direction(phi);
            let r = shading::light_terms(DVec3::Y, to_light, v, model, n, normalized).specular;
            [r * v.x, r * v.y]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    // The contract's values at the peak and the horizon are exact: compared exactly on purpose.
    #![allow(clippy::float_cmp)]

    use super::*;

    const INCIDENCES: [f64; 6] = [0.0, 10.0, 30.0, 60.0, 80.0, 89.0];
    const SHININESS: [f64; 8] = [0.0, 1e-3, 1.0, 8.0, 64.0, 1e3, 1e5, 1e7];

    fn radius(p: [f64; 2]) -> f64 {
        p[0].hypot(p[1])
    }

    // The point farthest from the origin.
    fn peak(lobe: &[[f64; 2]]) -> [f64; 2] {
        lobe.iter()
            .copied()
            .fold([0.0, 0.0], |a, b| if radius(b) > radius(a) { b } else { a })
    }

    #[test]
    fn plane_direction_is_exact_at_the_normal_and_the_horizon() {
        assert_eq!(plane_direction(0.0), DVec3::Y);
        assert_eq!(plane_direction(90.0), DVec3::X);
        assert_eq!(plane_direction(-90.0), DVec3::NEG_X);
        for deg in [-75.0, -30.0, 1e-9, 45.0, 89.9] {
            assert!((plane_direction(deg).length() - 1.0).abs() < 1e-15);
        }
        assert_eq!(mirror_direction(0.0), [0.0, 1.0]);
        assert_eq!(mirror_direction(90.0), [1.0, 0.0]);
        assert_eq!(mirror_direction(-30.0), mirror_direction(30.0));
        assert!(mirror_direction(f64::NAN)[0].is_nan());
    }

    #[test]
    fn phong_peaks_at_the_mirror_direction_with_the_lobe_peak() {
        for incidence in INCIDENCES {
            let mirror = mirror_direction(incidence);
            for n in SHININESS {
                for normalized in [false, true] {
                    let lobe = polar_lobe(Model::Phong, n, normalized, incidence, 2000);
                    let top = peak(&lobe);
                    let expected = if normalized {
                        shading::normalization_factor(Model::Phong, n)
                    } else {
                        1.0
                    };
                    assert!(
                        (radius(top) - expected).abs() < 1e-12 * expected,
                        "θi={incidence} n={n}: {top:?}"
                    );
                    // A flat lobe (n = 0) is 1 over its whole support: there is no single peak.
                    if n > 0.0 {
                        let dir = [top[0] / radius(top), top[1] / radius(top)];
                        assert!(
                            (dir[0] - mirror[0]).abs() < 1e-12
                                && (dir[1] - mirror[1]).abs() < 1e-12,
                            "θi={incidence} n={n}: {dir:?} vs {mirror:?}"
                        );
                    }
                    // The mirror direction itself is a sample with exactly the peak value.
                    assert!(
                        lobe.iter()
                            .any(|&p| p == [expected * mirror[0], expected * mirror[1]])
                    );
                }
            }
        }
    }

    #[test]
    fn blinn_phong_peaks_at_the_mirror_direction() {
        // At normal incidence, as asked; in the plane of incidence N·H = cos(α/2) peaks at α = 0
        // for every incidence, so the other incidences hold too.
        for incidence in INCIDENCES {
            let mirror = mirror_direction(incidence);
            for n in SHININESS.into_iter().filter(|&n| n > 0.0) {
                let lobe = polar_lobe(Model::BlinnPhong, n, false, incidence, 2000);
                let top = peak(&lobe);
                assert!((radius(top) - 1.0).abs() < 1e-12, "θi={incidence} n={n}");
                let dir = [top[0] / radius(top), top[1] / radius(top)];
                assert!(
                    (dir[0] - mirror[0]).abs() < 1e-12 && (dir[1] - mirror[1]).abs() < 1e-12,
                    "θi={incidence} n={n}: {dir:?}"
                );
            }
        }
        let normal = peak(&polar_lobe(Model::BlinnPhong, 32.0, false, 0.0, 2000));
        assert_eq!(normal, [0.0, 1.0]);
    }

    #[test]
    fn zero_at_and_below_the_horizon() {
        for model in Model::ALL {
            for incidence in INCIDENCES {
                for n in SHININESS {
                    let lobe = polar_lobe(model, n, false, incidence, 500);
                    // No point lies below the surface, and both ends (the horizon) are 0.
                    assert!(lobe.iter().all(|p| p[1] >= 0.0), "{model:?} θi={incidence}");
                    assert_eq!(lobe[0], [0.0, 0.0]);
                    assert_eq!(lobe[lobe.len() - 1], [0.0, 0.0]);
                }
            }
            // Grazing light: the light lies on the surface and nothing is lit.
            let grazing = polar_lobe(model, 8.0, false, 90.0, 500);
            assert!(grazing.iter().all(|&p| p == [0.0, 0.0]));
        }
        // Beyond the ends of the sweep the viewer is below the surface: the contract gives 0.
        let l = plane_direction(-30.0);
        for phi in [91.0, 120.0, -95.0] {
            let v = plane_direction(phi);
            assert!(v.y < 0.0, "{phi}");
            for model in Model::ALL {
                let below = shading::light_terms(DVec3::Y, l, v, model, 8.0, false);
                assert_eq!(below.specular, 0.0, "{model:?} {phi}");
            }
        }
    }

    #[test]
    fn phong_is_cut_off_at_ninety_degrees_from_the_mirror() {
        for incidence in [0.0, 30.0, 60.0] {
            let lobe = polar_lobe(Model::Phong, 1.0, false, incidence, 2000);
            // Directions more than 90° from R (φ < θi − 90°) get nothing; some just inside do.
            let lit: Vec<f64> = lobe
                .iter()
                .filter(|&&p| radius(p) > 0.0)
                .map(|p| p[0].atan2(p[1]).to_degrees())
                .collect();
            assert!(
                lit.iter().all(|&phi| phi > incidence - 90.0 - 1e-9),
                "θi={incidence}"
            );
            assert!(
                lit.iter().any(|&phi| phi < incidence - 89.0),
                "θi={incidence}"
            );
        }
    }

    #[test]
    fn at_most_the_budget_and_narrow_lobes_resolved() {
        for model in Model::ALL {
            for incidence in INCIDENCES {
                for n in SHININESS {
                    for budget in [MIN_POINTS, 100, 2000] {
                        let lobe = polar_lobe(model, n, false, incidence, budget);
                        assert!(lobe.len() <= budget, "{model:?} θi={incidence} n={n}");
                        assert!(lobe.len() >= budget - 8, "{model:?} θi={incidence} n={n}");
                    }
                }
                // At n = 1e7 Phong's half-width is about 0.02°; the plot still has many points
                // above half the peak.
                let lobe = polar_lobe(model, 1e7, false, incidence, 2000);
                let bright = lobe.iter().filter(|&&p| radius(p) > 0.5).count();
                assert!(bright >= 20, "{model:?} θi={incidence}: {bright}");
            }
            let small = polar_lobe(model, 8.0, false, 30.0, 1).len();
            assert!((MIN_POINTS - 8..=MIN_POINTS).contains(&small), "{small}");
            assert!(polar_lobe(model, 8.0, false, 30.0, usize::MAX).len() <= MAX_POINTS);
        }
    }

    #[test]
    fn refused_inputs_give_an_empty_lobe() {
        for model in Model::ALL {
            for n in [f64::NAN, -1.0, f64::INFINITY, 1.1e7] {
                assert!(polar_lobe(model, n, false, 30.0, 200).is_empty());
            }
            assert!(polar_lobe(model, 8.0, false, f64::NAN, 200).is_empty());
        }
    }
}
