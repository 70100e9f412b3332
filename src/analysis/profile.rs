//! The floor profile: the specular term actually seen along the floor's centre line through the
//! light's foot point, for the profile plot and the inspector. Pure f64, no UI types.

use glam::DVec3;

use super::falloff::{Curve, MAX_POINTS, MIN_POINTS, NEGLIGIBLE_LOG, PEAK_SHARE};
use super::numeric::{golden_section, linspace, merge_sorted};
use crate::scene::{Camera, Scene};
use crate::shading::{self, Model};

// Floor profile search: a coarse scan to bracket the brightest point, then golden-section
// search ([`golden_section`]) on x = 1 − c inside the bracket, and bisection for the edges of
// the lobe.
const SCAN_SAMPLES: usize = 64;
const BISECTION_ITERATIONS: usize = 64;

/// The line across the floor that [`floor_profile`] samples, and the shading along it.
struct FloorLine {
    foot: DVec3,
    dir: DVec3,
    light: DVec3,
    eye: DVec3,
    model: Model,
    shininess: f64,
    normalized: bool,
    strength: f64,
}

impl FloorLine {
    fn new(scene: &Scene, model: Model, shininess: f64) -> Self {
        let light = scene.light.position.as_dvec3();
        let height = f64::from(scene.floor.height);
        Self {
            foot: DVec3::new(light.x, height, light.z),
            dir: profile_direction(&scene.camera),
            light,
            eye: scene.camera.position.as_dvec3(),
            model,
            shininess,
            normalized: scene.material.normalized,
            strength: f64::from(scene.material.specular_strength),
        }
    }

    fn point(&self, s: f64) -> DVec3 {
        self.foot + self.dir * s
    }

    /// The specular contribution at signed distance `s`, exactly as the renderers shade it.
    fn value(&self, s: f64) -> f64 {
        let p = self.point(s);
        let terms = shading::light_terms(
            DVec3::Y,
            self.light - p,
            self.eye - p,
            self.model,
            self.shininess,
            self.normalized,
        );
        self.strength * terms.specular
    }

    /// x = 1 − c at `s`: the lobe is a decreasing function of it, and unlike the lobe it does
    /// not underflow to a flat 0 away from a narrow highlight, so it can be searched.
    fn one_minus_cosine(&self, s: f64) -> f64 {
        let p = self.point(s);
        shading::one_minus_cosine(
            self.model,
            DVec3::Y,
            shading::unit_or_zero(self.light - p),
            shading::unit_or_zero(self.eye - p),
        )
    }

    /// ln of the lobe at `s` (before the strength and the normalization factor), −∞ where the
    /// cosine is at or below 0.
    fn log_lobe(&self, s: f64) -> f64 {
        let x = self.one_minus_cosine(s);
        if x >= 1.0 {
            f64::NEG_INFINITY
        } else {
            self.shininess * (-x).ln_1p()
        }
    }

    /// The s in [s0, s1] where the specular is largest: the minimum of x = 1 − c, bracketed by
    /// a coarse scan and refined by golden-section search.
    fn brightest(&self, s0: f64, s1: f64) -> f64 {
        let step = (s1 - s0) / SCAN_SAMPLES as f64;
        let at = |i: usize| {
            if i == SCAN_SAMPLES {
                s1
            } else {
                s0 + step * i as f64
            }
        };
        let mut best = 0;
        let mut best_x = f64::INFINITY;
        for i in 0..=SCAN_SAMPLES {
            let x = self.one_minus_cosine(at(i));
            if x < best_x {
                best = i;
                best_x = x;
            }
        }
        let (s, x) = golden_section(
            &|s| self.one_minus_cosine(s),
            at(best.saturating_sub(1)),
            at((best + 1).min(SCAN_SAMPLES)),
        );
        // The scan's best stands if the search found nothing better (a flat or odd function).
        if x <= best_x { s } else { at(best) }
    }

    /// From `peak` toward `edge`, the first s where the lobe has fallen by e^−746 below its
    /// value at `peak` (found by bisection), or `edge` if it never does.
    fn lobe_edge(&self, peak: f64, edge: f64) -> f64 {
        let top = self.log_lobe(peak);
        // NaN (−∞ − −∞: no lobe at either point) counts as negligible too.
        let negligible = |s: f64| {
            let drop = top - self.log_lobe(s);
            drop.is_nan() || drop >= NEGLIGIBLE_LOG
        };
        if !negligible(edge) {
            return edge;
        }
        let (mut inside, mut outside) = (peak, edge);
        for _ in 0..BISECTION_ITERATIONS {
            let mid = 0.5 * (inside + outside);
            if negligible(mid) {
                outside = mid;
            } else {
                inside = mid;
            }
        }
        outside
    }
}

/// The specular contribution of `model` at signed distance `s` along the floor profile's line
/// (the value [`floor_profile`] samples there), or 0 for a refused shininess.
#[must_use]
pub fn profile_value(scene: &Scene, model: Model, s: f64) -> f64 {
    match shading::validate_shininess(f64::from(scene.material.shininess(model))) {
        Ok(n) => FloorLine::new(scene, model, n).value(s),
        Err(_) => 0.0,
    }
}

/// The floor's centre line direction: the camera's viewing direction projected onto the floor,
/// or +x when the camera looks (all but) straight down or up. [`floor_profile`] samples the line
/// through the light's foot point along it.
#[must_use]
pub fn profile_direction(camera: &Camera) -> DVec3 {
    let front = camera.front_f64();
    let flat = DVec3::new(front.x, 0.0, front.z);
    let length = flat.length();
    if length > 1e-9 && length.is_finite() {
        flat / length
    } else {
        DVec3::X
    }
}

/// The range of s for which `origin + s·dir` lies in the square |x|, |z| ≤ `half`, or `None`
/// where the line misses it (or only touches it).
fn clip_to_square(origin: DVec3, dir: DVec3, half: f64) -> Option<(f64, f64)> {
    let mut lo = f64::NEG_INFINITY;
    let mut hi = f64::INFINITY;
    for (o, d) in [(origin.x, dir.x), (origin.z, dir.z)] {
        if d.abs() < 1e-12 {
            if o.abs() > half {
                return None;
            }
        } else {
            let (t0, t1) = ((-half - o) / d, (half - o) / d);
            lo = lo.max(t0.min(t1));
            hi = hi.min(t0.max(t1));
        }
    }
    (lo.is_finite() && hi.is_finite() && hi > lo).then_some((lo, hi))
}

/// The floor profile's line: the foot point (light.x, floor height, light.z), the unit
/// direction ([`profile_direction`]) and the range of s inside the floor's square, or `None`
/// where the line misses the floor. The point at s is `foot + s·dir`, as [`floor_profile`]
/// samples it.
#[must_use]
pub fn profile_line(scene: &Scene) -> Option<(DVec3, DVec3, (f64, f64))> {
    let light = scene.light.position.as_dvec3();
    let foot = DVec3::new(light.x, f64::from(scene.floor.height), light.z);
    let dir = profile_direction(&scene.camera);
    clip_to_square(foot, dir, 0.5 * f64::from(scene.floor.size)).map(|range| (foot, dir, range))
}

/// The specular contribution along the floor's centre line through the light's foot point, with
/// at most `samples` points.
///
/// The line lies in the floor plane y = `floor.height`, passes through (light.x, light.z) and
/// runs along the camera's viewing direction projected onto the floor (+x if the camera looks
/// straight down). x of the curve is the signed distance s from the foot point, positive in
/// that direction, over the part of the line inside the floor's square of edge `floor.size`;
/// y is `material.specular_strength` × the specular factor of [`shading::light_terms`] with
/// normal +y, `to_light` = light − p and `to_view` = camera − p, using `model`'s shininess and the
/// material's normalization flag.
///
/// The brightest point on the line (the minimum of 1 − c, found by a coarse scan and
/// golden-section search) is always a sample; most samples are spread over the stretch around
/// it where the lobe is not negligible, the rest uniformly over the whole line, so that narrow
/// highlights at high shininess are resolved.
///
/// `samples` is clamped to [[`MIN_POINTS`], [`MAX_POINTS`]]. The curve is empty when the line
/// misses the floor or the shininess is refused by [`shading::validate_shininess`].
#[must_use]
pub fn floor_profile(scene: &Scene, model: Model, samples: usize) -> Curve {
    let Ok(shininess) = shading::validate_shininess(f64::from(scene.material.shininess(model)))
    else {
        return Curve::default();
    };
    let budget = samples.clamp(MIN_POINTS, MAX_POINTS);
    let line = FloorLine::new(scene, model, shininess);
    let Some((s0, s1)) = clip_to_square(line.foot, line.dir, 0.5 * f64::from(scene.floor.size))
    else {
        return Curve::default();
    };

    // With the light or the eye on or below the floor the contract makes the specular 0
    // everywhere: there is no highlight to look for.
    let height = line.foot.y;
    let lit = line.light.y > height && line.eye.y > height;
    let peak = if lit {
        line.brightest(s0, s1)
    } else {
        0.5 * (s0 + s1)
    };
    // Without a lobe anywhere on the line (c ≤ 0 even at its best) there is nothing to refine.
    let (lo, hi) = if lit && shininess > 0.0 && line.log_lobe(peak) > f64::NEG_INFINITY {
        (line.lobe_edge(peak, s0), line.lobe_edge(peak, s1))
    } else {
        (s0, s1)
    };

    let body = budget - 1;
    let mut positions: Vec<f64> = if lo <= s0 && hi >= s1 {
        linspace(s0, s1, body).collect()
    } else {
        let dense = ((body as f64 * PEAK_SHARE).round() as usize).clamp(2, body - 2);
        let dense: Vec<f64> = linspace(lo, hi, dense).collect();
        let coarse: Vec<f64> = linspace(s0, s1, body - dense.len()).collect();
        merge_sorted(&dense, &coarse)
    };
    let at = positions.partition_point(|&s| s < peak);
    if positions.get(at) != Some(&peak) {
        positions.insert(at, peak);
    }
    Curve {
        points: positions.into_iter().map(|s| [s, line.value(s)]).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refused_shininess_gives_an_empty_profile() {
        let mut scene = Scene::default();
        scene.material.phong_shininess = -1.0;
        assert!(floor_profile(&scene, Model::Phong, 2000).points.is_empty());
    }

    fn curve_peak(curve: &Curve) -> [f64; 2] {
        curve
            .points
            .iter()
            .copied()
            .fold([f64::NAN, f64::NEG_INFINITY], |a, b| {
                if b[1] > a[1] { b } else { a }
            })
    }

    // The default scene's mirror point on the line, in s: the camera looks along −z, so the
    // line is x = 0 on the floor and s = −z. The eye's reflection through the floor plane is
    // E' = (0, 2h − ey, ez); the mirror point is where the segment from the light to E' meets
    // the floor.
    fn default_mirror_s(scene: &Scene) -> f64 {
        let light = scene.light.position.as_dvec3();
        let eye = scene.camera.position.as_dvec3();
        let h = f64::from(scene.floor.height);
        let reflected = DVec3::new(eye.x, 2.0 * h - eye.y, eye.z);
        let t = (light.y - h) / (light.y - reflected.y);
        -(light.z + t * (reflected.z - light.z))
    }

    #[test]
    fn floor_profile_on_the_default_scene() {
        let scene = Scene::default();
        let mirror = default_mirror_s(&scene);
        assert!((mirror + 1.5).abs() < 1e-12, "{mirror}");
        let strength = f64::from(scene.material.specular_strength);
        for model in Model::ALL {
            let curve = floor_profile(&scene, model, 2000);
            assert!(curve.points.len() <= 2000 && curve.points.len() > 1900);
            assert!(curve.points.windows(2).all(|w| w[0][0] < w[1][0]));
            let first = curve.points[0][0];
            let last = curve.points[curve.points.len() - 1][0];
            assert!((first + 10.0).abs() < 1e-9 && (last - 10.0).abs() < 1e-9);
            assert!(
                curve
                    .points
                    .iter()
                    .all(|p| (0.0..=strength).contains(&p[1]))
            );
            let [s, peak] = curve_peak(&curve);
            assert!(peak > 0.0);
            assert!(
                (s - mirror).abs() < 1e-6,
                "{model:?}: peak at {s}, mirror at {mirror}"
            );
            // On this line the mirror direction hits the eye exactly: the lobe's peak is 1.
            assert!((peak - strength).abs() < 1e-9, "{model:?}: {peak}");
        }
    }

    #[test]
    fn floor_profile_resolves_narrow_highlights() {
        let mut scene = Scene::default();
        let mirror = default_mirror_s(&scene);
        let strength = f64::from(scene.material.specular_strength);
        for n in [1e4f32, 1e6, 1e7] {
            *scene.material.shininess_mut(Model::Phong) = n;
            *scene.material.shininess_mut(Model::BlinnPhong) = n;
            for model in Model::ALL {
                let curve = floor_profile(&scene, model, 2000);
                assert!(curve.points.len() <= 2000);
                let [s, peak] = curve_peak(&curve);
                assert!((s - mirror).abs() < 1e-6, "{model:?} n={n}: {s}");
                assert!((peak - strength).abs() < 1e-9, "{model:?} n={n}: {peak}");
                let bright = curve.points.iter().filter(|p| p[1] > 0.5 * peak).count();
                assert!(bright >= 20, "{model:?} n={n}: {bright} points above half");
            }
        }
    }

    #[test]
    fn floor_profile_finds_an_off_axis_highlight() {
        // Camera off to the side and looking across: the line misses the exact mirror point,
        // and the sampled peak must still be the line's brightest, as a brute-force scan says.
        let mut scene = Scene::default();
        scene.camera.position = glam::Vec3::new(2.0, 1.5, 4.0);
        scene.camera.yaw_deg = -110.0;
        scene.camera.pitch_deg = -20.0;
        scene.light.position = glam::Vec3::new(0.5, 1.0, -1.0);
        for n in [8.0f32, 1e3, 1e5] {
            *scene.material.shininess_mut(Model::Phong) = n;
            *scene.material.shininess_mut(Model::BlinnPhong) = n;
            for model in Model::ALL {
                let curve = floor_profile(&scene, model, 2000);
                let [_, peak] = curve_peak(&curve);
                let light = scene.light.position.as_dvec3();
                let line = FloorLine {
                    foot: DVec3::new(light.x, -0.5, light.z),
                    dir: profile_direction(&scene.camera),
                    light,
                    eye: scene.camera.position.as_dvec3(),
                    model,
                    shininess: f64::from(n),
                    normalized: false,
                    strength: 0.3,
                };
                let (s0, s1) = clip_to_square(line.foot, line.dir, 10.0).expect("crosses");
                let brute = linspace(s0, s1, 200_001)
                    .map(|s| line.value(s))
                    .fold(0.0, f64::max);
                assert!(peak > 0.0, "{model:?} n={n}");
                assert!(
                    peak >= brute * (1.0 - 1e-9),
                    "{model:?} n={n}: {peak} < {brute}"
                );
            }
        }
    }

    #[test]
    fn floor_profile_edge_cases() {
        // Looking straight down falls back to the x axis.
        let mut camera = Camera {
            pitch_deg: -90.0,
            ..Camera::default()
        };
        assert_eq!(profile_direction(&camera), DVec3::X);
        camera.pitch_deg = -89.0;
        assert!((profile_direction(&camera) - DVec3::NEG_Z).length() < 1e-9);
        // A light below the floor gives no specular anywhere.
        let mut scene = Scene::default();
        scene.light.position.y = -1.0;
        let curve = floor_profile(&scene, Model::BlinnPhong, 2000);
        assert!(!curve.points.is_empty() && curve.points.iter().all(|p| p[1] == 0.0));
        // A light whose line misses the floor gives an empty curve.
        let mut scene = Scene::default();
        scene.light.position.x = 50.0;
        assert!(floor_profile(&scene, Model::Phong, 2000).points.is_empty());
        // The budget is clamped.
        let scene = Scene::default();
        assert!(floor_profile(&scene, Model::Phong, 3).points.len() <= MIN_POINTS);
    }
}
