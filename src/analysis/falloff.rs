//! Falloff curves of the two specular lobes, for the plots: pure f64, no UI types.
//!
//! Two kinds of curve:
//! - [`angular_falloff`]: the lobe against α, the angle between the view direction V and the
//!   mirror direction R, in the plane of incidence. Phong's cosine is c = cos α; Blinn-Phong's is
//!   c = N·H = cos(α/2), because in the plane of incidence the half vector sits half-way.
//! - the floor profile (`profile.rs`, built on this module): the specular term actually seen
//!   along a line across the floor of a scene, through the light's foot point.
//!
//! Both go through [`crate::shading`], so the plots show the numbers the renderers use. At
//! shininess up to 1e7 the lobes are far narrower than any uniform sampling resolves (Phong's
//! half-width is about 0.02° at 1e7), so both place most of their points where the lobe is not
//! negligible. `egui_plot` has no logarithmic axis: [`log10_curve`] maps a curve for a log-y plot.

use crate::shading::{self, Model};

/// A polyline for a plot: `(x, y)` points sorted by increasing x.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Curve {
    /// The points, `[x, y]`, sorted by x.
    pub points: Vec<[f64; 2]>,
}

/// The fewest points a curve is built from: `max_points` and `samples` below this are raised to
/// it, so that the breakpoints every curve needs always fit.
pub const MIN_POINTS: usize = 16;

/// The most points a curve is built from: larger budgets are lowered to it.
pub const MAX_POINTS: usize = 100_000;

/// How far before the end of the lobe's support (Phong's 90° cutoff, Blinn-Phong's 180°) the
/// curve places the last point of the lobe, in degrees: the step down to 0 is drawn vertical.
pub const STEP_GAP_DEG: f64 = 1e-12;

// exp(−746) is 0 in f64: beyond the angle where n·(−ln c) reaches this the lobe is exactly 0,
// so no point is needed there for either a linear or a logarithmic plot.
pub(crate) const NEGLIGIBLE_LOG: f64 = 746.0;

// The share of the points given to the part of the domain where the lobe is not negligible,
// when that part is smaller than the whole; the rest covers the domain uniformly.
pub(crate) const PEAK_SHARE: f64 = 0.85;

/// The end of the lobe's support in α, in degrees: where its cosine reaches 0.
///
/// Phong: 90° (V·R = cos α), with the lobe 0 beyond, the hard cutoff; Blinn-Phong: 180°, where
/// N·H = cos(α/2) reaches 0 only at the end of the domain.
fn support_end_deg(model: Model) -> f64 {
    match model {
        Model::Phong => 90.0,
        Model::BlinnPhong => 180.0,
    }
}

/// Phong's hard cutoff in α: `Some(90.0)` for Phong, where V·R reaches 0 and the lobe drops to
/// 0 for every shininess; `None` for Blinn-Phong, which falls off smoothly up to 180°.
#[must_use]
pub fn cutoff_angle_deg(model: Model) -> Option<f64> {
    match model {
        Model::Phong => Some(90.0),
        Model::BlinnPhong => None,
    }
}

/// 1 − cos θ for θ in degrees in [0, 180], accurate for every θ.
fn one_minus_cos_deg(theta_deg: f64) -> f64 {
    if theta_deg <= 60.0 {
        // 1 − cos θ = 2 sin²(θ/2) keeps full relative precision as θ → 0, where 1 − cos θ
        // would cancel to 0 long before the lobe at n = 1e7 has fallen off.
        let s = (0.5 * theta_deg).to_radians().sin();
        2.0 * s * s
    } else {
        // Here cos θ ≤ 1/2 and the subtraction is harmless; cos θ = sin(90° − θ) with the
        // difference taken exactly in degrees makes c exact near 90° (and exactly 0 at 90°,
        // so that the cutoff gives x = 1 and the lobe exactly 0).
        1.0 - (90.0 - theta_deg).to_radians().sin()
    }
}

/// x = 1 − c at angle α (degrees) between V and R in the plane of incidence: c = cos α for
/// Phong, c = cos(α/2) for Blinn-Phong.
fn one_minus_cosine_at(model: Model, alpha_deg: f64) -> f64 {
    match model {
        Model::Phong => one_minus_cos_deg(alpha_deg),
        Model::BlinnPhong => one_minus_cos_deg(0.5 * alpha_deg),
    }
}

/// The angle θ in degrees, in [0, 90], whose 1 − cos θ is `x` in [0, 1]: 2·asin(√(x/2)),
/// accurate for x near 0 where acos(1 − x) would lose all its digits.
fn angle_of_one_minus_cos_deg(x: f64) -> f64 {
    // The clamp keeps x = 1 at exactly 90°, where the rounding of π/2 would land just past it.
    (2.0 * (0.5 * x.clamp(0.0, 1.0)).sqrt().asin())
        .to_degrees()
        .min(90.0)
}

/// The angle α in degrees at which the model's cosine has 1 − c = `x`: the inverse of the
/// mapping the curves sample.
fn alpha_of_one_minus_cosine_deg(model: Model, x: f64) -> f64 {
    let theta = angle_of_one_minus_cos_deg(x);
    match model {
        Model::Phong => theta,
        Model::BlinnPhong => 2.0 * theta,
    }
}

/// The lobe at angle `alpha_deg` between V and R, in the plane of incidence: the function that
/// [`angular_falloff`] samples, for hovering and for checks.
///
/// `alpha_deg` is clamped to [0, 180]; NaN gives NaN. The value is
/// `shading::lobe(model, 1 − c, shininess, normalized)` with c = cos α (Phong, 0 from 90° on)
/// or c = cos(α/2) (Blinn-Phong, 0 at 180°).
#[must_use]
pub fn angular_value(model: Model, alpha_deg: f64, shininess: f64, normalized: bool) -> f64 {
    let x = one_minus_cosine_at(model, alpha_deg.clamp(0.0, 180.0));
    shading::lobe(model, x, shininess, normalized)
}

/// The lobe against α in degrees from 0 to 180, sampled adaptively, with at most `max_points`
/// points.
///
/// α is the angle between V and the mirror direction R in the plane of incidence; the curve is
/// [`angular_value`] at its points. It has:
/// - a point at α = 0 whose value is exactly the lobe's peak (1, or
///   [`shading::normalization_factor`] when `normalized`), and a point at α = 180;
/// - for Phong, a point at exactly 90° with value 0 and one [`STEP_GAP_DEG`] before it, so the
///   cutoff is a vertical step however near 1 the lobe still is there (small shininess); for
///   Blinn-Phong likewise a point [`STEP_GAP_DEG`] before 180°;
/// - most of its points spread uniformly over the part of the domain where the lobe is not
///   negligible (above about e^−746, below which f64 holds 0), the rest over the whole domain,
///   so that the half-maximum read off the polyline ([`half_width_of_curve`]) is within 1% of
///   [`analytic_half_width_deg`] for every shininess in [1e-3, 1e7].
///
/// `max_points` is clamped to [[`MIN_POINTS`], [`MAX_POINTS`]]. A shininess that
/// [`shading::validate_shininess`] refuses gives an empty curve.
#[must_use]
pub fn angular_falloff(model: Model, shininess: f64, normalized: bool, max_points: usize) -> Curve {
    let Ok(n) = shading::validate_shininess(shininess) else {
        return Curve::default();
    };
    let budget = max_points.clamp(MIN_POINTS, MAX_POINTS);
    let end = support_end_deg(model);
    let before_end = end - STEP_GAP_DEG;
    let tail: &[f64] = match model {
        Model::Phong => &[before_end, 90.0, 180.0],
        Model::BlinnPhong => &[before_end, 180.0],
    };
    let body = budget - tail.len();

    // Where the lobe reaches e^−746, i.e. exactly 0 in f64: n·(−ln(1 − x)) = 746. For n = 0
    // this is x = 1, the end of the support.
    let negligible_x = -(-NEGLIGIBLE_LOG / n).exp_m1();
    let extent = alpha_of_one_minus_cosine_deg(model, negligible_x).min(end);

    let mut points = Vec::with_capacity(budget);
    let mut push = |alpha: f64| {
        // Near the support's end the spacing can fall below one ulp of α: a point that rounds
        // onto the one before it would break the strictly increasing x a polyline needs.
        if points.last().is_none_or(|last: &[f64; 2]| last[0] < alpha) {
            points.push([alpha, angular_value(model, alpha, n, normalized)]);
        }
    };
    if extent >= before_end {
        // A broad lobe: uniform over [0, end).
        for i in 0..body {
            push(end * (i as f64 / body as f64));
        }
    } else {
        // A narrow lobe: most points over [0, extent), the rest over [extent, end), where the
        // lobe is 0 (they keep hovering and linear plots honest).
        let peak = ((body as f64 * PEAK_SHARE).round() as usize).clamp(1, body - 1);
        let rest = body - peak;
        for i in 0..peak {
            push(extent * (i as f64 / peak as f64));
        }
        for j in 0..rest {
            let alpha = extent + (end - extent) * (j as f64 / rest as f64);
            // Guard the order against a support end that `extent` all but reaches.
            if alpha < before_end {
                push(alpha);
            }
        }
    }
    for &alpha in tail {
        push(alpha);
    }
    Curve { points }
}

/// The α in degrees where the lobe falls to half its peak, c^n = 1/2, in closed form.
///
/// Phong: acos(2^(−1/n)); Blinn-Phong: 2·acos(2^(−1/n)). The arccosine of a value y near 1 is
/// taken as 2·asin(√((1 − y)/2)) with 1 − y = −expm1(−ln 2 / n), so that it stays accurate at
/// n = 1e7.
///
/// Returns:
/// - `None` for n = 0: the lobe is 1 up to the end of its support and never takes the value
///   1/2 (the polyline of [`angular_falloff`] steps through it at 90° for Phong, 180° for
///   Blinn-Phong, which is the cutoff, not a width); and `None` for a shininess that
///   [`shading::validate_shininess`] refuses.
/// - `Some` for every n > 0. For very small n the half point lies so close to the end of the
///   support that it rounds to it: for n ≤ 1e-2 Phong's is within 1e-28 degrees of 90°
///   (c = 2^(−1/n) ≤ 2^(−100)), and this returns exactly 90 (Blinn-Phong: 180), where the
///   curve's vertical step crosses half the peak.
#[must_use]
pub fn analytic_half_width_deg(model: Model, shininess: f64) -> Option<f64> {
    let n = shading::validate_shininess(shininess).ok()?;
    if n == 0.0 {
        return None;
    }
    let one_minus_y = -(-std::f64::consts::LN_2 / n).exp_m1();
    Some(alpha_of_one_minus_cosine_deg(model, one_minus_y))
}

/// The x where the polyline first falls to half its maximum, after the maximum, by linear
/// interpolation between the two points around the crossing.
///
/// For [`angular_falloff`] curves, whose peak sits at α = 0, this is the half-width in degrees.
/// `None` for a curve without a positive finite maximum, or one that never falls to half of it.
#[must_use]
pub fn half_width_of_curve(curve: &Curve) -> Option<f64> {
    let mut peak_index = None;
    let mut peak = 0.0;
    for (i, &[_, y]) in curve.points.iter().enumerate() {
        if y.is_finite() && y > peak {
            peak = y;
            peak_index = Some(i);
        }
    }
    let start = peak_index?;
    let half = 0.5 * peak;
    for pair in curve.points[start..].windows(2) {
        let [x0, y0] = pair[0];
        let [x1, y1] = pair[1];
        // y0 > half here: it is the peak or a point the previous step found above half.
        if y1 <= half {
            let t = (y0 - half) / (y0 - y1);
            return Some(x0 + t * (x1 - x0));
        }
    }
    None
}

/// The curve with y mapped to log10(max(y, `floor`)), x unchanged, for a log-y plot.
///
/// `floor` must be positive to be used: a floor that is not a positive finite number is
/// replaced by [`f64::MIN_POSITIVE`], so that zeros map to a finite value. NaN values of y map to
/// log10 of the floor.
#[must_use]
pub fn log10_curve(curve: &Curve, floor: f64) -> Curve {
    let floor = if floor.is_finite() && floor > 0.0 {
        floor
    } else {
        f64::MIN_POSITIVE
    };
    Curve {
        points: curve
            .points
            .iter()
            .map(|&[x, y]| [x, y.max(floor).log10()])
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::*;
    use crate::analysis::numeric::linspace;

    use std::f64::consts::PI;

    const MODELS: [Model; 2] = [Model::Phong, Model::BlinnPhong];

    // Found by the plot's property test: the points just before 180° were closer than one ulp
    // of α apart and two of them rounded to the same angle.
    #[test]
    fn angles_increase_strictly_where_the_spacing_falls_below_an_ulp() {
        for normalized in [false, true] {
            let curve = angular_falloff(Model::BlinnPhong, 23.137_768_011_577_25, normalized, 2000);
            for w in curve.points.windows(2) {
                assert!(w[0][0] < w[1][0], "x not increasing: {w:?}");
            }
            assert_eq!(curve.points.last().map(|p| p[0]), Some(180.0));
        }
    }

    // Exact equality is what these checks require: compare the bits.
    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits()
    }

    fn same_point(a: [f64; 2], b: [f64; 2]) -> bool {
        same(a[0], b[0]) && same(a[1], b[1])
    }

    fn log_spaced(from: f64, to: f64, count: usize) -> impl Iterator<Item = f64> {
        linspace(from.log10(), to.log10(), count).map(|e| 10f64.powf(e))
    }

    // Linear interpolation of the polyline at `x`.
    fn interpolate(curve: &Curve, x: f64) -> f64 {
        let i = curve.points.partition_point(|p| p[0] < x);
        let [x1, y1] = curve.points[i];
        if i == 0 || same(x1, x) {
            return y1;
        }
        let [x0, y0] = curve.points[i - 1];
        y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    }

    #[test]
    fn peak_is_exactly_the_lobe_peak() {
        for model in MODELS {
            for n in [0.0, 0.5, 1.0, 8.0, 32.0, 1e3, 1e5, 1e7] {
                let plain = angular_falloff(model, n, false, 2000);
                assert!(same_point(plain.points[0], [0.0, 1.0]), "{model:?} n={n}");
                let normalized = angular_falloff(model, n, true, 2000);
                let factor = shading::normalization_factor(model, n);
                assert!(
                    same_point(normalized.points[0], [0.0, factor]),
                    "{model:?} n={n}"
                );
                let max = normalized.points.iter().map(|p| p[1]).fold(0.0, f64::max);
                assert!(same(max, factor));
            }
        }
    }

    #[test]
    fn half_width_matches_closed_form_at_listed_shininess() {
        for model in MODELS {
            for n in [1e-3, 0.5, 1.0, 8.0, 32.0, 1e4, 1e6, 1e7] {
                let analytic = analytic_half_width_deg(model, n).expect("defined for n > 0");
                for normalized in [false, true] {
                    let curve = angular_falloff(model, n, normalized, 2000);
                    let read = half_width_of_curve(&curve).expect("the lobe falls to half");
                    let error = (read - analytic).abs() / analytic;
                    assert!(error < 0.01, "{model:?} n={n}: {read} vs {analytic}");
                }
            }
        }
    }

    #[test]
    fn half_width_within_one_percent_over_the_whole_range() {
        for model in MODELS {
            for n in log_spaced(1e-3, 1e7, 301) {
                let analytic = analytic_half_width_deg(model, n).expect("defined for n > 0");
                let read = half_width_of_curve(&angular_falloff(model, n, false, 2000))
                    .expect("the lobe falls to half");
                let error = (read - analytic).abs() / analytic;
                assert!(error < 0.01, "{model:?} n={n}: {read} vs {analytic}");
            }
        }
    }

    #[test]
    fn closed_form_half_widths() {
        let phong = analytic_half_width_deg(Model::Phong, 1.0).expect("n > 0");
        assert!((phong - 60.0).abs() < 1e-12, "{phong}");
        let blinn = analytic_half_width_deg(Model::BlinnPhong, 1.0).expect("n > 0");
        assert!((blinn - 120.0).abs() < 1e-12, "{blinn}");
        // Small-angle limit at n = 1e7: cos α ≈ 1 − α²/2, so α ≈ √(2 ln 2 / n).
        let n = 1e7;
        let expected = (2.0 * std::f64::consts::LN_2 / n).sqrt().to_degrees();
        let phong = analytic_half_width_deg(Model::Phong, n).expect("n > 0");
        assert!(
            (phong - expected).abs() / expected < 1e-6,
            "{phong} vs {expected}"
        );
        let blinn = analytic_half_width_deg(Model::BlinnPhong, n).expect("n > 0");
        assert!((blinn - 2.0 * expected).abs() / expected < 1e-6);
        // Where the half point rounds onto the end of the support.
        assert_eq!(analytic_half_width_deg(Model::Phong, 1e-3), Some(90.0));
        assert_eq!(analytic_half_width_deg(Model::Phong, 1e-2), Some(90.0));
        let below = analytic_half_width_deg(Model::Phong, 0.05).expect("n > 0");
        assert!(below < 90.0 && below > 89.999, "{below}");
        assert_eq!(
            analytic_half_width_deg(Model::BlinnPhong, 1e-3),
            Some(180.0)
        );
        // A flat lobe has no half-width; refused values have none either.
        for model in MODELS {
            for n in [0.0, -1.0, f64::NAN, f64::INFINITY, 2e7] {
                assert_eq!(analytic_half_width_deg(model, n), None, "{model:?} {n}");
            }
        }
    }

    #[test]
    fn at_most_max_points_and_sorted() {
        for model in MODELS {
            for n in log_spaced(1e-3, 1e7, 41).chain([0.0]) {
                for max_points in [MIN_POINTS, 100, 2000] {
                    let curve = angular_falloff(model, n, false, max_points);
                    assert!(curve.points.len() <= max_points, "{model:?} n={n}");
                    assert!(curve.points.len() >= max_points - 2, "{model:?} n={n}");
                    assert!(curve.points.windows(2).all(|w| w[0][0] < w[1][0]));
                    assert!(same(curve.points[0][0], 0.0));
                    assert!(same(curve.points[curve.points.len() - 1][0], 180.0));
                }
            }
            assert_eq!(
                angular_falloff(model, 8.0, false, 1).points.len(),
                MIN_POINTS
            );
        }
    }

    #[test]
    fn non_increasing_in_alpha() {
        for model in MODELS {
            for n in log_spaced(1e-3, 1e7, 61).chain([0.0]) {
                for normalized in [false, true] {
                    let curve = angular_falloff(model, n, normalized, 2000);
                    for w in curve.points.windows(2) {
                        assert!(w[1][1] <= w[0][1], "{model:?} n={n}: {w:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn phong_cutoff_is_a_vertical_step_at_90() {
        for n in [0.0, 1e-3, 0.5, 1.0, 8.0, 1e7] {
            let curve = angular_falloff(Model::Phong, n, false, 2000);
            let at = curve
                .points
                .iter()
                .position(|p| same(p[0], 90.0))
                .expect("a point at exactly 90°");
            assert!(same(curve.points[at][1], 0.0));
            let [before_x, before_y] = curve.points[at - 1];
            assert!(before_x >= 90.0 - 1e-9, "{before_x}");
            assert!(curve.points[at + 1..].iter().all(|p| p[1] == 0.0));
            if n <= 1.0 {
                assert!(before_y > 0.0, "n={n}");
            }
            if n <= 1e-3 {
                // The lobe is still near 1 just before the cutoff: the step is the full drop.
                assert!(before_y > 0.9, "n={n}: {before_y}");
            }
        }
        assert!(same(angular_value(Model::Phong, 90.0, 8.0, false), 0.0));
        assert!(angular_value(Model::Phong, 89.999, 1.0, false) > 0.0);
        assert!(angular_value(Model::Phong, 90.0 - 1e-9, 1.0, false) > 0.0);
        assert_eq!(cutoff_angle_deg(Model::Phong), Some(90.0));
        assert_eq!(cutoff_angle_deg(Model::BlinnPhong), None);
    }

    #[test]
    fn blinn_phong_has_no_cutoff_before_180() {
        for n in [1e-3, 1.0, 8.0] {
            let curve = angular_falloff(Model::BlinnPhong, n, false, 2000);
            let last = curve.points.len() - 1;
            assert!(same_point(curve.points[last], [180.0, 0.0]));
            assert!(curve.points[..last].iter().all(|p| p[1] > 0.0), "n={n}");
        }
    }

    #[test]
    fn closed_forms() {
        assert!((angular_value(Model::Phong, 60.0, 2.0, false) - 0.25).abs() < 1e-12);
        let curve = angular_falloff(Model::Phong, 2.0, false, 2000);
        assert!((interpolate(&curve, 60.0) - 0.25).abs() < 1e-4);
        for n in [0.5, 1.0, 5.0, 32.0] {
            let expected = 60f64.to_radians().cos().powf(n);
            let value = angular_value(Model::BlinnPhong, 120.0, n, false);
            assert!((value - expected).abs() < 1e-12, "n={n}: {value}");
            let curve = angular_falloff(Model::BlinnPhong, n, false, 2000);
            let read = interpolate(&curve, 120.0);
            assert!((read - expected).abs() < 1e-4, "n={n}: {read}");
        }
    }

    #[test]
    fn agrees_with_light_terms_in_the_plane_of_incidence() {
        // L at −θi from the normal, so R is at +θi; V at θi − α is α from R, and the half
        // vector of L and V is at −α/2.
        let dir = |deg: f64| {
            let r = deg.to_radians();
            DVec3::new(r.sin(), r.cos(), 0.0)
        };
        for model in MODELS {
            for theta_i in [0.0, 20.0, 45.0, 70.0] {
                for alpha in [0.0, 0.5, 5.0, 30.0, 60.0, 85.0, 100.0, 150.0] {
                    let theta_v: f64 = theta_i - alpha;
                    if theta_v.abs() >= 89.0 {
                        continue;
                    }
                    for n in [0.5, 8.0, 1e3] {
                        let terms = shading::light_terms(
                            DVec3::Y,
                            dir(-theta_i),
                            dir(theta_v),
                            model,
                            n,
                            false,
                        );
                        let value = angular_value(model, alpha, n, false);
                        assert!(
                            (terms.specular - value).abs() < 1e-9,
                            "{model:?} θi={theta_i} α={alpha} n={n}: {terms:?} vs {value}"
                        );
                    }
                }
            }
        }
    }

    // Gauss-Legendre nodes and weights on [−1, 1], by Newton's method on the three-term
    // recurrence of the Legendre polynomials.
    fn gauss_legendre(order: usize) -> Vec<(f64, f64)> {
        let m = order as f64;
        (0..order)
            .map(|i| {
                let mut z = (PI * (i as f64 + 0.75) / (m + 0.5)).cos();
                let mut derivative = 0.0;
                for _ in 0..100 {
                    let (mut p0, mut p1) = (1.0, z);
                    for k in 2..=order {
                        let k = k as f64;
                        let p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
                        p0 = p1;
                        p1 = p2;
                    }
                    derivative = m * (z * p1 - p0) / (z * z - 1.0);
                    let step = p1 / derivative;
                    z -= step;
                    if step.abs() < 1e-16 {
                        break;
                    }
                }
                (z, 2.0 / ((1.0 - z * z) * derivative * derivative))
            })
            .collect()
    }

    #[test]
    fn gauss_legendre_is_exact_for_polynomials() {
        let rule = gauss_legendre(16);
        let total: f64 = rule.iter().map(|&(_, w)| w).sum();
        assert!((total - 2.0).abs() < 1e-13);
        // ∫ x^30 over [−1, 1] = 2/31; 16 nodes integrate degree 31 exactly.
        let x30: f64 = rule.iter().map(|&(z, w)| w * z.powi(30)).sum();
        assert!((x30 - 2.0 / 31.0).abs() < 1e-13, "{x30}");
    }

    // 2π ∫_0^{π/2} lobe(θ) cos θ sin θ dθ at normal incidence: the light, N and the viewer's
    // mirror direction coincide, Phong's cosine is cos θ and Blinn-Phong's cos(θ/2).
    fn hemisphere_integral(model: Model, n: f64) -> f64 {
        let rule = gauss_legendre(16);
        // Panels split at multiples of the lobe's angular scale, so the narrow peak at large
        // n gets as many nodes as the broad tail.
        let scale = match model {
            Model::Phong => 1.0 / n.sqrt(),
            Model::BlinnPhong => 2.0 / n.sqrt(),
        };
        let mut edges = vec![0.0];
        let mut edge = 0.125 * scale;
        while edge < 0.5 * PI {
            edges.push(edge);
            edge *= 2.0;
        }
        edges.push(0.5 * PI);
        // With the mirror direction at N, the viewer at θ from N is α = θ from R.
        let integrand = |theta: f64| {
            angular_value(model, theta.to_degrees(), n, true) * theta.cos() * theta.sin()
        };
        let mut sum = 0.0;
        for w in edges.windows(2) {
            let (a, b) = (w[0], w[1]);
            let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
            sum += half
                * rule
                    .iter()
                    .map(|&(z, weight)| weight * integrand(mid + half * z))
                    .sum::<f64>();
        }
        2.0 * PI * sum
    }

    #[test]
    fn normalized_lobes_integrate_to_one_at_normal_incidence() {
        for model in MODELS {
            for n in [1.0, 2.0, 8.0, 32.0, 100.0, 1000.0, 1e4] {
                let integral = hemisphere_integral(model, n);
                assert!((integral - 1.0).abs() < 1e-3, "{model:?} n={n}: {integral}");
            }
        }
    }

    #[test]
    fn log10_curve_maps_values_and_floors_zeros() {
        let curve = Curve {
            points: vec![[0.0, 1.0], [1.0, 1e-3], [2.0, 0.0], [3.0, f64::NAN]],
        };
        let log = log10_curve(&curve, 1e-12);
        assert_eq!(log.points.len(), 4);
        assert!(
            log.points
                .iter()
                .zip(&curve.points)
                .all(|(a, b)| same(a[0], b[0]))
        );
        assert!(same(log.points[0][1], 0.0));
        assert!((log.points[1][1] + 3.0).abs() < 1e-12);
        assert!((log.points[2][1] + 12.0).abs() < 1e-12);
        assert!((log.points[3][1] + 12.0).abs() < 1e-12);
        let unfloored = log10_curve(&curve, 0.0);
        assert!(unfloored.points.iter().all(|p| p[1].is_finite()));
    }

    #[test]
    fn refused_shininess_gives_an_empty_curve() {
        for model in MODELS {
            for n in [f64::NAN, -1.0, f64::INFINITY, 1.1e7] {
                assert!(angular_falloff(model, n, false, 2000).points.is_empty());
            }
        }
    }

    // The point of the curve with the largest value.
}
