//! The Blinn-Phong exponent that best reproduces a Phong lobe, by least squares.
//!
//! The chapter's rule of thumb: Blinn-Phong needs 2–4 times the Phong exponent to look like
//! Phong. This module measures that ratio instead of assuming it, two ways:
//!
//! - [`fit_angular`]: in the plane of incidence. The light sits at θi from the normal, the viewer
//!   sweeps the plane from −90° to 90°, and the residual Blinn-Phong(m) − Phong(n) is integrated
//!   over the view angle.
//! - [`fit_pixels`] / [`fit_scene_pixels`]: over the floor points that a camera actually sees,
//!   one sample per pixel, so the directions out of the plane of incidence count as well.
//!
//! Both evaluate the lobes with [`shading::light_terms`] on real vectors N, L and V, so the
//! contract's cut-offs apply (a viewer at or below the surface gets 0, Phong is 0 from V·R ≤ 0
//! on), and both use the lobes without the normalization factor and without the specular
//! strength: the fit matches shapes whose peaks are both 1.
//!
//! # What the fits give
//! In the plane of incidence the half vector sits half-way between L and V, so with α the angle
//! between V and the mirror direction R, Phong's cosine is cos α and Blinn-Phong's is exactly
//! cos(α/2), whatever the incidence. For large n both lobes are close to Gaussians,
//! cos^n α ≈ exp(−n α²/2) and cos^m(α/2) ≈ exp(−m α²/8), which coincide at m = 4n: at normal
//! incidence the fitted ratio tends to 4 (4.002 at n = 512). In the plane of incidence the
//! incidence only enters through the horizon, which cuts the sweep off at α = 90° − θi on the
//! mirror side. A narrow lobe does not reach it, so the ratio stays at 4 up to grazing
//! incidence. A broad one (n of order 1) reaches α = 90°, where Phong is cut off while
//! Blinn-Phong goes on (its cosine reaches 0 only at α = 180°); matching that tail pushes the
//! ratio above 4, a little more at grazing incidence, where the sweep covers more of it.
//! The fitted m/n (rms of the residual over the 180° sweep) for the tests' grid:
//!
//! | n \ θi | 0° | 30° | 60° | 80° |
//! |---|---|---|---|---|
//! | 1 | 5.323 (4.96e-2) | 5.373 (5.37e-2) | 5.634 (4.90e-2) | 5.666 (4.83e-2) |
//! | 8 | 4.163 (4.96e-3) | 4.163 (4.92e-3) | 4.137 (3.91e-3) | 4.162 (3.54e-3) |
//! | 64 | 4.020 (3.57e-4) | 4.020 (3.57e-4) | 4.020 (3.57e-4) | 4.017 (2.81e-4) |
//! | 512 | 4.002 (2.64e-5) | 4.002 (2.64e-5) | 4.002 (2.64e-5) | 4.002 (2.64e-5) |
//!
//! So the plane-of-incidence fit does not fall toward 2 at grazing incidence. The drop comes
//! from the directions out of the plane: with V swung by β about the normal from the mirror
//! direction, V·R = 1 − sin²θi (1 − cos β) while N·H = (1 + tan²θi (1 − cos β)/2)^(−1/2), and
//! the two narrow lobes agree at m = 4n·cos²θi, which falls from 4 at normal incidence to 0.4 at
//! the chapter's 71.6° (the Blinn-Phong highlight is stretched along the plane of incidence
//! relative to Phong's). A pixel fit weighs both directions as the view shows them. For the
//! chapter's scene (Phong 8, camera 0.5 above the floor looking horizontally, θi = 71.57° at the
//! mirror point) the angular fit gives m = 33.2 (ratio 4.15, rms 3.8e-3), while the pixel fit
//! over its 160 × 120 view gives m = 5.54 (ratio 0.69, rms 0.086; the same to three digits at
//! 800 × 600): the floor there is seen so obliquely that the highlight spreads across the view
//! far more than along it, and matching across the plane of incidence wins. With the camera at (0, 3, 3) looking down at 45° and the
//! light at (0, 2, 0) (θi ≈ 27°) the pixel fit gives 3.64 (angular 4.16), back in the rule of
//! thumb.
//!
//! # The search
//! The exponent m is searched in [[`MIN_EXPONENT`], [`MAX_EXPONENT`]] in log space: a scan of
//! [`SCAN_POINTS`] exponents evenly spaced in ln m finds every local minimum of the sum of
//! squares on that grid, golden-section search refines the lowest few inside their grid cells,
//! and the best of them wins, so a second, shallower minimum cannot capture the search.

use glam::DVec3;
use rayon::prelude::*;

use super::numeric::golden_section;
use super::polar::{clamp_incidence, plane_direction};
use crate::cpu::reference::Rays;
use crate::scene::Scene;
use crate::shading::{self, Model};

/// The smallest Blinn-Phong exponent the fit considers.
pub const MIN_EXPONENT: f64 = 1e-3;

/// The largest Blinn-Phong exponent the fit considers: the largest the tool accepts.
pub const MAX_EXPONENT: f64 = shading::MAX_SHININESS;

/// How many exponents, evenly spaced in ln m over [[`MIN_EXPONENT`], [`MAX_EXPONENT`]], the
/// coarse scan evaluates before the golden-section refinement (24 per decade).
pub const SCAN_POINTS: usize = 241;

// How many of the scan's local minima are refined; the lowest refined one wins.
const REFINED_MINIMA: usize = 3;

// The angular sweep's panels: 1° apart everywhere, plus panels whose edges double in distance
// from the mirror direction (and from Phong's cutoff) starting at this many degrees, so that a
// lobe as narrow as Blinn-Phong's at 1e7 (half-width ≈ 0.04°) spans many samples.
const FINEST_PANEL_DEG: f64 = 1e-5;

// Midpoint-rule samples per panel. Midpoints never fall on a panel edge, so the steps of the
// lobes at the horizon and at Phong's cutoff, which are edges, are not smeared over a sample.
const PANEL_SAMPLES: usize = 8;

/// The result of a fit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fit {
    /// The fitted Blinn-Phong exponent m. NaN when the inputs are refused, or when every
    /// exponent fits equally well (no sample lit by either model).
    pub blinn_phong_shininess: f64,
    /// m divided by the Phong exponent n (+∞ for n = 0). NaN from [`fit_pixels`], which is not
    /// told n, and wherever m is NaN.
    pub ratio: f64,
    /// Root mean square of the residual Blinn-Phong(m) − Phong(n) at the fitted m: weighted by
    /// view angle for the angular fit, one weight per sample for the pixel fit.
    pub rms: f64,
    /// The largest |residual| over the samples at the fitted m.
    pub max: f64,
    /// How many samples the fit used.
    pub samples: usize,
}

impl Fit {
    /// The fit of refused inputs, or of no samples: everything NaN.
    fn undefined() -> Self {
        Self {
            blinn_phong_shininess: f64::NAN,
            ratio: f64::NAN,
            rms: f64::NAN,
            max: f64::NAN,
            samples: 0,
        }
    }
}

/// A least-squares problem: shading configurations (normal, to light, to view), the Phong value
/// to reproduce at each, and the weight of each.
struct Problem {
    configs: Vec<(DVec3, DVec3, DVec3)>,
    phong: Vec<f64>,
    weights: Vec<f64>,
}

impl Problem {
    /// The residuals Blinn-Phong(m) − Phong(n) with their weights.
    fn residuals(&self, m: f64) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.configs.iter().zip(&self.phong).zip(&self.weights).map(
            move |((&(n, l, v), &p), &w)| {
                let b = shading::light_terms(n, l, v, Model::BlinnPhong, m, false).specular;
                (w, b - p)
            },
        )
    }

    /// The weighted sum of squared residuals, the fit's objective.
    fn sum_of_squares(&self, m: f64) -> f64 {
        self.residuals(m).map(|(w, r)| w * r * r).sum()
    }

    /// (rms, max |residual|) at exponent m.
    fn stats(&self, m: f64) -> (f64, f64) {
        let (mut sum, mut total, mut max) = (0.0, 0.0, 0.0f64);
        for (w, r) in self.residuals(m) {
            sum += w * r * r;
            total += w;
            max = max.max(r.abs());
        }
        if total > 0.0 {
            ((sum / total).sqrt(), max)
        } else {
            (f64::NAN, f64::NAN)
        }
    }

    /// The fit: the exponent minimising the sum of squares, its residuals, and `ratio` for a
    /// Phong exponent `phong_shininess` (NaN if unknown).
    fn fit(&self, phong_shininess: f64) -> Fit {
        let samples = self.configs.len();
        if samples == 0 {
            return Fit::undefined();
        }
        let m = minimise_log(|m| self.sum_of_squares(m));
        // With no information in the samples the residual is the same for every m: report it
        // (at m = 1, any m would do) and leave the exponent undefined.
        let (rms, max) = self.stats(m.unwrap_or(1.0));
        let m = m.unwrap_or(f64::NAN);
        Fit {
            blinn_phong_shininess: m,
            ratio: m / phong_shininess,
            rms,
            max,
            samples,
        }
    }
}

/// The exponent in [[`MIN_EXPONENT`], [`MAX_EXPONENT`]] minimising `objective`, searched in
/// log space; None when the objective is the same at every scan point (nothing to fit).
fn minimise_log(objective: impl Fn(f64) -> f64 + Sync) -> Option<f64> {
    let lo = MIN_EXPONENT.ln();
    let hi = MAX_EXPONENT.ln();
    let last = SCAN_POINTS - 1;
    let grid: Vec<f64> = (0..SCAN_POINTS)
        .map(|i| lo + (hi - lo) * (i as f64 / last as f64))
        .collect();
    let f = |t: f64| objective(t.exp());
    // Each scan point is evaluated on its own thread, but each sum in a fixed order: the result
    // does not depend on the number of threads.
    let values: Vec<f64> = grid.par_iter().map(|&t| f(t)).collect();
    let (min, max) = values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    // A NaN objective everywhere leaves min = +∞ and max = −∞: no information either.
    if min >= max {
        return None;
    }
    // Every local minimum of the scan (plateaus included), lowest first.
    let mut minima: Vec<usize> = (0..SCAN_POINTS)
        .filter(|&i| {
            (i == 0 || values[i] <= values[i - 1]) && (i == last || values[i] <= values[i + 1])
        })
        .collect();
    minima.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
    minima.truncate(REFINED_MINIMA);
    let mut best = (grid[minima[0]], values[minima[0]]);
    for i in minima {
        let (t, value) = golden_section(&f, grid[i.saturating_sub(1)], grid[(i + 1).min(last)]);
        if value < best.1 {
            best = (t, value);
        }
    }
    // exp(ln 1e7) may round a hair above 1e7.
    Some(best.0.exp().clamp(MIN_EXPONENT, MAX_EXPONENT))
}

/// The view angles φ of the angular sweep (degrees from the normal, positive on the mirror
/// side) and their midpoint-rule weights, for a light at `incidence` degrees.
fn sweep_nodes(incidence: f64) -> Vec<(f64, f64)> {
    let mut edges: Vec<f64> = (0..=180).map(|i| -90.0 + f64::from(i)).collect();
    // Graded panels around the mirror direction, where narrow lobes live, and around Phong's
    // cutoff α = 90°, where a flat Phong lobe (n → 0) steps down to 0.
    for centre in [incidence, incidence - 90.0] {
        edges.push(centre);
        let mut d = FINEST_PANEL_DEG;
        while d < 180.0 {
            edges.push(centre - d);
            edges.push(centre + d);
            d *= 2.0;
        }
    }
    edges.retain(|e| (-90.0..=90.0).contains(e));
    edges.sort_by(f64::total_cmp);
    edges.dedup();
    let mut nodes = Vec::with_capacity(edges.len() * PANEL_SAMPLES);
    for pair in edges.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let step = (b - a) / PANEL_SAMPLES as f64;
        for k in 0..PANEL_SAMPLES {
            nodes.push((a + (k as f64 + 0.5) * step, step));
        }
    }
    nodes
}

/// The angular problem: Phong exponent `n` (already validated), light at `incidence` degrees.
fn angular_problem(n: f64, incidence: f64) -> Problem {
    let to_light = plane_direction(-incidence);
    let nodes = sweep_nodes(incidence);
    let configs: Vec<(DVec3, DVec3, DVec3)> = nodes
        .iter()
        .map(|&(phi, _)| (DVec3::Y, to_light, plane_direction(phi)))
        .collect();
    let phong = configs
        .iter()
        .map(|&(normal, l, v)| shading::light_terms(normal, l, v, Model::Phong, n, false).specular)
        .collect();
    Problem {
        configs,
        phong,
        weights: nodes.iter().map(|&(_, w)| w).collect(),
    }
}

/// The Blinn-Phong exponent whose lobe best matches the Phong lobe of exponent
/// `phong_shininess` in the plane of incidence, for a light at `incidence_deg` from the normal.
///
/// The viewer sweeps the plane of incidence from −90° to 90° about the normal (positive on the
/// mirror side, as in [`crate::analysis::polar`]); the sum of squares of Blinn-Phong(m) − Phong(n),
/// weighted by view angle (the midpoint rule on panels 1° apart, graded down to 1e-5° around
/// the mirror direction and Phong's cutoff), is minimised over m as the module docs describe.
/// Both lobes come from [`shading::light_terms`] without normalization. `rms` is the residual's
/// root mean square over the 180° sweep, `max` its largest magnitude at a sample.
///
/// The incidence is taken as |θi| clamped to [0°, 90°]. At 90° the light lies on the surface,
/// nothing is lit and the fitted exponent is NaN. A refused Phong exponent
/// ([`shading::validate_shininess`]) or a NaN incidence gives a fit that is NaN throughout.
#[must_use]
pub fn fit_angular(phong_shininess: f64, incidence_deg: f64) -> Fit {
    let (Ok(n), Some(incidence)) = (
        shading::validate_shininess(phong_shininess),
        clamp_incidence(incidence_deg),
    ) else {
        return Fit::undefined();
    };
    angular_problem(n, incidence).fit(n)
}

/// (rms, max |residual|) of the angular fit's residual for the fixed exponent
/// m = `ratio` × `phong_shininess`, on the same sweep and weights as [`fit_angular`]: how well
/// the chapter's fixed ratios (2, 3, 4) do against the fitted one.
///
/// NaN for a refused Phong exponent, a NaN incidence, or a ratio that is negative or not
/// finite.
#[must_use]
pub fn residual_at_ratio(phong_shininess: f64, incidence_deg: f64, ratio: f64) -> (f64, f64) {
    match (
        shading::validate_shininess(phong_shininess),
        clamp_incidence(incidence_deg),
    ) {
        (Ok(n), Some(incidence)) if ratio.is_finite() && ratio >= 0.0 => {
            angular_problem(n, incidence).stats(ratio * n)
        }
        _ => (f64::NAN, f64::NAN),
    }
}

/// The pixel problem: the samples of `phong` and `configs` pairwise, each weighing 1.
fn pixel_problem(phong: &[f64], configs: &[(DVec3, DVec3, DVec3)]) -> Problem {
    let count = phong.len().min(configs.len());
    Problem {
        configs: configs[..count].to_vec(),
        phong: phong[..count].to_vec(),
        weights: vec![1.0; count],
    }
}

/// The Blinn-Phong exponent that best reproduces given Phong values at given shading
/// configurations, by least squares with one weight per sample.
///
/// `configs` are (normal, to light, to view) as [`shading::light_terms`] takes them (none need
/// be unit); `phong[i]` is the Phong value to reproduce at `configs[i]`: the specular factor of
/// [`shading::light_terms`] without normalization and without the specular strength. Samples
/// are paired in order and the longer slice's extra entries are ignored. The search is the
/// module docs'; Blinn-Phong is evaluated without normalization.
///
/// This function is not told the Phong exponent, so `ratio` is NaN: divide
/// `blinn_phong_shininess` by it (as [`fit_scene_pixels`] does). No samples give a fit that is
/// NaN throughout; samples where every exponent fits equally well give a NaN exponent.
#[must_use]
pub fn fit_pixels(phong: &[f64], configs: &[(DVec3, DVec3, DVec3)]) -> Fit {
    pixel_problem(phong, configs).fit(f64::NAN)
}

/// (rms, max |residual|) of Blinn-Phong with exponent `blinn_phong_shininess` against the given
/// Phong values, on the samples and weights of [`fit_pixels`]; NaN without samples.
#[must_use]
pub fn pixel_residual(
    phong: &[f64],
    configs: &[(DVec3, DVec3, DVec3)],
    blinn_phong_shininess: f64,
) -> (f64, f64) {
    pixel_problem(phong, configs).stats(blinn_phong_shininess)
}

/// The shading configurations (normal, to light, to view) of the floor points that `scene`'s
/// camera sees through a `width` × `height` target, at every `stride`-th pixel centre in both
/// directions (a stride of 0 counts as 1), row by row.
///
/// The rays are the reference renderer's ([`Rays::hit_plane`] at pixel centres, +0.5), and a
/// hit counts when it lies on the floor's square, as the renderers draw it. The normal is +y,
/// `to_light` = light − p and `to_view` = eye − p. Empty for a target with no pixels.
#[must_use]
pub fn floor_configs(
    scene: &Scene,
    width: u32,
    height: u32,
    stride: u32,
) -> Vec<(DVec3, DVec3, DVec3)> {
    if width == 0 || height == 0 {
        return Vec::new();
    }
    let stride = stride.max(1) as usize;
    let rays = Rays::new(scene, width, height);
    let plane = f64::from(scene.floor.height);
    let half = 0.5 * f64::from(scene.floor.size);
    let light = scene.light.position.as_dvec3();
    let eye = scene.camera.position.as_dvec3();
    let mut configs = Vec::new();
    for py in (0..height).step_by(stride) {
        for px in (0..width).step_by(stride) {
            let x = f64::from(px) + 0.5;
            let y = f64::from(py) + 0.5;
            if let Some(p) = rays.hit_plane(x, y, plane)
                && p.x.abs() <= half
                && p.z.abs() <= half
            {
                configs.push((DVec3::Y, light - p, eye - p));
            }
        }
    }
    configs
}

/// The per-pixel fit for `scene`: [`fit_pixels`] over every floor pixel that the camera sees
/// through a `width` × `height` target ([`floor_configs`] with stride 1), against the Phong
/// lobe of the scene's Phong exponent (without normalization or specular strength, whatever
/// the material says), with `ratio` = m / n filled in.
///
/// A refused Phong exponent gives a fit that is NaN throughout.
///
/// The search evaluates Blinn-Phong at every floor pixel about 400 times: fine for a report, and
/// about 1.4 s at 320 × 240 on two cores at the dev profile; for interactive use take [`floor_configs`] with a
/// stride and [`fit_pixels`].
#[must_use]
pub fn fit_scene_pixels(scene: &Scene, width: u32, height: u32) -> Fit {
    let Ok(n) = shading::validate_shininess(f64::from(scene.material.phong_shininess)) else {
        return Fit::undefined();
    };
    let configs = floor_configs(scene, width, height, 1);
    let phong: Vec<f64> = configs
        .iter()
        .map(|&(normal, l, v)| shading::light_terms(normal, l, v, Model::Phong, n, false).specular)
        .collect();
    pixel_problem(&phong, &configs).fit(n)
}

/// The mirror point of `scene`: the point of the floor plane where the light's reflection
/// reaches the eye (the centre of the highlight), or None when the light or the eye is not above
/// the floor plane.
///
/// With the light at height a and the eye at height b above the plane, it lies on the segment
/// between their foot points at the fraction a/(a + b) from the light's (the eye's reflection
/// through the plane sees the light along a straight line). It lies on the infinite plane and
/// may be off the floor's square.
#[must_use]
pub fn mirror_point(scene: &Scene) -> Option<DVec3> {
    let light = scene.light.position.as_dvec3();
    let eye = scene.camera.position.as_dvec3();
    let plane = f64::from(scene.floor.height);
    let (a, b) = (light.y - plane, eye.y - plane);
    if !(a > 0.0 && b > 0.0) {
        return None;
    }
    let t = a / (a + b);
    Some(DVec3::new(
        light.x + t * (eye.x - light.x),
        plane,
        light.z + t * (eye.z - light.z),
    ))
}

/// The light's incidence angle in degrees (from the floor normal) at the scene's
/// [`mirror_point`], the point where the highlight is centred and where the view direction is
/// the light's mirror direction; 90 (grazing: no highlight) when there is no mirror point.
///
/// The mirror point is used rather than the floor point at the centre of the view because the
/// chapter's camera looks horizontally and its centre ray never meets the floor, while the
/// highlight, which the fit is about, is always centred on the mirror point. For the chapter's
/// scene it is atan(3) ≈ 71.57°.
#[must_use]
pub fn incidence_deg(scene: &Scene) -> f64 {
    let Some(p) = mirror_point(scene) else {
        return 90.0;
    };
    let l = scene.light.position.as_dvec3() - p;
    l.x.hypot(l.z).atan2(l.y).to_degrees()
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp)]

    use super::*;

    const SHININESS: [f64; 4] = [1.0, 8.0, 64.0, 512.0];
    const INCIDENCES: [f64; 4] = [0.0, 30.0, 60.0, 80.0];
    const FIXED_RATIOS: [f64; 3] = [2.0, 3.0, 4.0];

    // The fitted rms may equal a fixed ratio's only up to rounding (when the fit lands on it).
    fn no_worse(fit: f64, other: f64) -> bool {
        fit <= other * (1.0 + 1e-9) + 1e-15
    }

    #[test]
    fn mirror_point_and_incidence_of_the_chapter_scene() {
        let scene = Scene::default();
        let p = mirror_point(&scene).expect("light and eye above the floor");
        assert!((p - DVec3::new(0.0, -0.5, 1.5)).length() < 1e-12, "{p}");
        let expected = 3f64.atan().to_degrees();
        assert!((incidence_deg(&scene) - expected).abs() < 1e-12);
        // At the mirror point the view direction is the light's mirror direction.
        let l = shading::unit_or_zero(scene.light.position.as_dvec3() - p);
        let v = shading::unit_or_zero(scene.camera.position.as_dvec3() - p);
        let r = 2.0 * l.y * DVec3::Y - l;
        assert!((r - v).length() < 1e-12);
        let mut below = Scene::default();
        below.light.position.y = -1.0;
        assert_eq!(mirror_point(&below), None);
        assert_eq!(incidence_deg(&below), 90.0);
    }

    #[test]
    fn chapter_scene_fits_beat_the_fixed_ratios_and_lie_in_the_rule_of_thumb() {
        let scene = Scene::default();
        let n = f64::from(scene.material.phong_shininess);
        let incidence = incidence_deg(&scene);
        let angular = fit_angular(n, incidence);
        let pixels = fit_scene_pixels(&scene, 160, 120);
        let configs = floor_configs(&scene, 160, 120, 1);
        let phong: Vec<f64> = configs
            .iter()
            .map(|&(nn, l, v)| shading::light_terms(nn, l, v, Model::Phong, n, false).specular)
            .collect();
        eprintln!(
            "chapter scene (Phong {n}, θi = {incidence:.2}°): angular m = {:.3} (ratio {:.3}, \
             rms {:.3e}, max {:.3e}); pixels m = {:.3} (ratio {:.3}, rms {:.3e}, max {:.3e}, \
             {} pixels)",
            angular.blinn_phong_shininess,
            angular.ratio,
            angular.rms,
            angular.max,
            pixels.blinn_phong_shininess,
            pixels.ratio,
            pixels.rms,
            pixels.max,
            pixels.samples
        );
        assert_eq!(pixels.samples, configs.len());
        assert!(pixels.samples > 5000, "{}", pixels.samples);
        for k in FIXED_RATIOS {
            let (rms, max) = residual_at_ratio(n, incidence, k);
            eprintln!("  angular k = {k}: rms {rms:.3e}, max {max:.3e}");
            assert!(no_worse(angular.rms, rms), "k={k}: {angular:?} vs {rms}");
            let (rms, max) = pixel_residual(&phong, &configs, k * n);
            eprintln!("  pixels  k = {k}: rms {rms:.3e}, max {max:.3e}");
            assert!(no_worse(pixels.rms, rms), "k={k}: {pixels:?} vs {rms}");
        }
        // The rule of thumb holds in the plane of incidence.
        assert!((2.0..=4.5).contains(&angular.ratio), "{angular:?}");
        // Over the pixels it does not: at this grazing incidence the Blinn-Phong lobe is narrower
        // than Phong's across the plane of incidence (matching there takes 4·cos²θi, see
        // `lateral_matching_ratio_is_four_cos_squared`) and as wide along it only at 4, and the
        // pixels, spread wide across the view, side with the first.
        let lateral = 4.0 * incidence.to_radians().cos().powi(2);
        assert!(lateral < pixels.ratio && pixels.ratio < 2.0, "{pixels:?}");
        // The figures the module docs quote, to the digits they quote: half a unit of the last
        // quoted digit either way. The search converges far finer than that (an exact exponent
        // comes back to 1e-6, see `the_search_recovers_an_exact_exponent`), so a change of the
        // fit, the sampled configurations or the lobes that moves a quoted figure fails here,
        // where the band above lets the pixel fit drift anywhere in (0.4, 2).
        let quoted = [
            ("angular m", angular.blinn_phong_shininess, 33.2, 0.05),
            ("angular ratio", angular.ratio, 4.15, 0.005),
            ("angular rms", angular.rms, 3.8e-3, 0.05e-3),
            ("pixel m", pixels.blinn_phong_shininess, 5.54, 0.005),
            ("pixel ratio", pixels.ratio, 0.69, 0.005),
            ("pixel rms", pixels.rms, 0.086, 0.0005),
        ];
        for (what, value, doc, tolerance) in quoted {
            assert!(
                (value - doc).abs() <= tolerance,
                "{what}: {value} where the docs quote {doc}"
            );
        }
    }

    #[test]
    fn the_looking_down_scene_fits_as_the_docs_quote() {
        // The docs' second scene: camera at (0, 3, 3) looking down at 45°, light at (0, 2, 0);
        // the pixel fit 3.64 and the angular 4.16, to half a unit of the last quoted digit.
        let mut scene = Scene::default();
        scene.camera.position = glam::Vec3::new(0.0, 3.0, 3.0);
        scene.camera.pitch_deg = -45.0;
        scene.light.position = glam::Vec3::new(0.0, 2.0, 0.0);
        let n = f64::from(scene.material.phong_shininess);
        let incidence = incidence_deg(&scene);
        let angular = fit_angular(n, incidence);
        let pixels = fit_scene_pixels(&scene, 160, 120);
        eprintln!(
            "looking down (θi = {incidence:.2}°): angular ratio {:.4}, pixel ratio {:.4}",
            angular.ratio, pixels.ratio
        );
        assert!((incidence - 27.0).abs() < 0.5, "{incidence}");
        assert!((angular.ratio - 4.16).abs() <= 0.005, "{angular:?}");
        assert!((pixels.ratio - 3.64).abs() <= 0.005, "{pixels:?}");
    }

    #[test]
    fn lateral_matching_ratio_is_four_cos_squared() {
        // The viewer at the mirror direction's polar angle, swung by β about the normal, out of
        // the plane of incidence: there V·R = 1 − sin²θ(1 − cos β) and
        // N·H = (1 + tan²θ(1 − cos β)/2)^(−1/2), whose narrow-lobe limits agree at m = 4n·cos²θ.
        let n = 4096.0;
        // (At normal incidence V stays at N: no sweep. The in-plane ratio there is 4 too.)
        for incidence in [10.0f64, 30.0, 60.0, 80.0] {
            let t = incidence.to_radians();
            let l = DVec3::new(-t.sin(), t.cos(), 0.0);
            let configs: Vec<(DVec3, DVec3, DVec3)> = (0..=20_000)
                .map(|i| {
                    let beta = (-90.0 + 180.0 * f64::from(i) / 20_000.0).to_radians();
                    let v = DVec3::new(t.sin() * beta.cos(), t.cos(), t.sin() * beta.sin());
                    (DVec3::Y, l, v)
                })
                .collect();
            let phong: Vec<f64> = configs
                .iter()
                .map(|&(nn, l, v)| shading::light_terms(nn, l, v, Model::Phong, n, false).specular)
                .collect();
            let fit = fit_pixels(&phong, &configs);
            let expected = 4.0 * t.cos().powi(2);
            let ratio = fit.blinn_phong_shininess / n;
            assert!(
                (ratio / expected - 1.0).abs() < 0.02,
                "θi={incidence}: {ratio} vs {expected}"
            );
        }
    }

    #[test]
    fn fits_beat_the_fixed_ratios_over_the_grid_and_the_table() {
        // A Markdown table, as the module docs quote it.
        let header: Vec<String> = INCIDENCES.iter().map(|i| format!("{i}°")).collect();
        let mut rows = vec![
            format!("| n \\ θi | {} |", header.join(" | ")),
            format!("|---|{}", "---|".repeat(INCIDENCES.len())),
        ];
        for n in SHININESS {
            let mut cells = Vec::new();
            for incidence in INCIDENCES {
                let fit = fit_angular(n, incidence);
                cells.push(format!("{:.3} ({:.2e})", fit.ratio, fit.rms));
                assert!(
                    fit.blinn_phong_shininess.is_finite(),
                    "n={n} θi={incidence}"
                );
                for k in FIXED_RATIOS {
                    let (rms, _) = residual_at_ratio(n, incidence, k);
                    assert!(
                        no_worse(fit.rms, rms),
                        "n={n} θi={incidence} k={k}: {fit:?} vs {rms}"
                    );
                }
            }
            rows.push(format!("| {n} | {} |", cells.join(" | ")));
        }
        eprintln!("fitted ratio m/n (rms):\n{}", rows.join("\n"));
        // The module docs quote this very table: each of its rows, to the digits printed.
        let docs: Vec<&str> = include_str!("matching.rs")
            .lines()
            .filter_map(|l| l.strip_prefix("//! "))
            .collect();
        for row in &rows {
            assert!(docs.contains(&row.as_str()), "the docs lack `{row}`");
        }
    }

    #[test]
    fn ratio_tends_to_four_at_normal_incidence() {
        let fit = fit_angular(512.0, 0.0);
        assert!((fit.ratio - 4.0).abs() < 0.05 * 4.0, "{fit:?}");
        // Near the Gaussian limit the shapes nearly coincide.
        assert!(fit.max < 0.01, "{fit:?}");
        // The graded sweep resolves far narrower lobes too, at any incidence, up to where 4n
        // leaves the searched range.
        for n in [1e4, 1e5, 2e6] {
            for incidence in [0.0, 80.0, 89.9] {
                let fit = fit_angular(n, incidence);
                assert!(
                    (fit.ratio - 4.0).abs() < 0.01,
                    "n={n} θi={incidence}: {fit:?}"
                );
            }
        }
        let capped = fit_angular(1e7, 0.0);
        assert!(
            (capped.blinn_phong_shininess - MAX_EXPONENT).abs() < 1e-3,
            "{capped:?}"
        );
    }

    #[test]
    fn the_search_recovers_an_exact_exponent() {
        // Blinn-Phong values as the "Phong" data: the fit must find their exponent, from the
        // lower end of the range to where the highlight gets narrower than these pixels.
        let scene = Scene::default();
        let configs = floor_configs(&scene, 80, 60, 1);
        for m in [1e-3, 0.37, 8.0, 123.0, 4096.0] {
            let values: Vec<f64> = configs
                .iter()
                .map(|&(n, l, v)| {
                    shading::light_terms(n, l, v, Model::BlinnPhong, m, false).specular
                })
                .collect();
            let fit = fit_pixels(&values, &configs);
            assert!(
                (fit.blinn_phong_shininess / m - 1.0).abs() < 1e-6,
                "{m}: {fit:?}"
            );
            assert!(fit.rms < 1e-9 && fit.ratio.is_nan(), "{m}: {fit:?}");
        }
    }

    #[test]
    fn stride_thins_the_floor_samples() {
        let scene = Scene::default();
        let all = floor_configs(&scene, 160, 120, 1);
        let thinned = floor_configs(&scene, 160, 120, 4);
        assert!(thinned.iter().all(|c| all.contains(c)));
        let expected = all.len() as f64 / 16.0;
        let ratio = thinned.len() as f64 / expected;
        assert!(
            (0.9..1.15).contains(&ratio),
            "{} vs {expected}",
            thinned.len()
        );
        assert_eq!(floor_configs(&scene, 160, 120, 0).len(), all.len());
        assert!(floor_configs(&scene, 0, 120, 1).is_empty());
        // The chapter's camera looks horizontally: the floor fills the lower half of the view.
        assert!(all.iter().all(|&(_, _, v)| v.y > 0.0));
        assert!(all.len() <= 160 * 60);
    }

    #[test]
    fn degenerate_and_refused_inputs() {
        // Grazing light: nothing is lit, every exponent fits equally well.
        let grazing = fit_angular(8.0, 90.0);
        assert!(grazing.blinn_phong_shininess.is_nan() && grazing.ratio.is_nan());
        assert_eq!((grazing.rms, grazing.max), (0.0, 0.0));
        for n in [f64::NAN, -1.0, f64::INFINITY, 2e7] {
            assert!(fit_angular(n, 30.0).blinn_phong_shininess.is_nan());
            assert!(residual_at_ratio(n, 30.0, 4.0).0.is_nan());
        }
        assert!(fit_angular(8.0, f64::NAN).rms.is_nan());
        assert!(residual_at_ratio(8.0, 30.0, f64::NAN).0.is_nan());
        assert!(residual_at_ratio(8.0, 30.0, -1.0).0.is_nan());
        // Negative incidences mirror the sweep.
        assert_eq!(fit_angular(8.0, -30.0), fit_angular(8.0, 30.0));
        // A flat Phong lobe: the ratio to n = 0 is infinite, the exponent finite.
        let flat = fit_angular(0.0, 30.0);
        assert!(
            flat.ratio.is_infinite() && flat.blinn_phong_shininess.is_finite(),
            "{flat:?}"
        );
        // No pixels, and a light below the floor.
        assert_eq!(fit_pixels(&[], &[]).samples, 0);
        assert!(fit_pixels(&[], &[]).blinn_phong_shininess.is_nan());
        let mut below = Scene::default();
        below.light.position.y = -1.0;
        let fit = fit_scene_pixels(&below, 80, 60);
        assert!(fit.blinn_phong_shininess.is_nan() && fit.samples > 0);
        assert_eq!(fit.rms, 0.0);
    }
}
