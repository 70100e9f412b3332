//! The shading math in f64: the mirror of `shaders/shading.wgsl`.
//!
//! Plots, the CPU reference renderer, the stability report and every test use these functions;
//! the GPU runs the WGSL twin and the tests hold the two against each other. [`twin`] is a
//! line-by-line f32 copy of the WGSL, for property tests on the CPU.
//!
//! # The contract
//! For a point with normal N, direction to the light L and direction to the viewer V (none of
//! them need be unit length on input):
//!
//! | case | result |
//! |---|---|
//! | relevant cosine c (Phong V·R, Blinn-Phong N·H) ≤ 0 | specular = 0 |
//! | shininess n = 0 and c > 0 | specular = 1 |
//! | c would round above 1 | it cannot: c is computed as 1 − x with x = ‖a − b‖²/2 ≥ 0 |
//! | light at or below the surface (N·L ≤ 0) | diffuse = 0, specular = 0 (both models) |
//! | viewer at or below the surface (N·V ≤ 0) | specular = 0 |
//! | light exactly at the point (L = 0) | no contribution from that light |
//! | shininess | accepted in [0, 1e7] ([`validate_shininess`]); NaN, ±Inf and negatives are refused where the value enters |
//!
//! # Why c^n is computed as exp(n · ln(1 − x))
//! For unit vectors a and b, 1 − a·b = ‖a − b‖²/2. Computing x = 1 − c that way keeps its full
//! relative precision even when c itself rounds to 1 in f32, and ln(1 − x) evaluated accurately
//! for small x (here by the series of −2·atanh(x/(2 − x))) then gives c^n = exp(n · ln(1 − x))
//! to within about 1e-4 absolute in f32 at n = 1e7, where `pow(c, n)` is off by up to 0.7.

pub mod twin;

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// The largest shininess the tool accepts.
pub const MAX_SHININESS: f64 = 1e7;

/// Which specular model shades the floor.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Model {
    /// Phong: c = V·R, R the mirror direction of L about N. Cuts off hard where V·R reaches 0.
    /// The chapter starts with it.
    #[default]
    Phong,
    /// Blinn-Phong: c = N·H, H = normalize(L + V). Falls off smoothly to grazing angles.
    BlinnPhong,
}

impl Model {
    /// Both models, in the order the tool lists them.
    pub const ALL: [Self; 2] = [Self::Phong, Self::BlinnPhong];

    /// The name shown to users and accepted by the CLI.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Phong => "Phong",
            Self::BlinnPhong => "Blinn-Phong",
        }
    }

    /// The other model (the chapter's B key).
    #[must_use]
    pub fn toggled(self) -> Self {
        match self {
            Self::Phong => Self::BlinnPhong,
            Self::BlinnPhong => Self::Phong,
        }
    }

    /// The value of the `model` uniform in `shaders/shading.wgsl`.
    #[must_use]
    pub fn gpu_id(self) -> u32 {
        match self {
            Self::Phong => 0,
            Self::BlinnPhong => 1,
        }
    }
}

/// How c^n is evaluated: the shipped stable form, or a form the report and the stability
/// probe compare against.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub enum SpecForm {
    /// exp(n · ln(1 − x)), as shipped.
    #[default]
    Stable,
    /// The chapter's `pow(max(c, 0), n)`.
    NaivePow,
    /// Schlick's rational approximation c / (n − n·c + c).
    Schlick,
}

impl SpecForm {
    /// The forms the stability probe evaluates, in the order its table lists them.
    pub const PROBED: [Self; 2] = [Self::Stable, Self::NaivePow];

    /// The name the stability table shows.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Stable => "stable",
            Self::NaivePow => "naive",
            Self::Schlick => "schlick",
        }
    }
}

/// A shininess outside [0, 1e7], or not a number.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("expected a finite number in [0, 1e7], found {0}")]
pub struct ShininessError(pub f64);

/// Accepts a shininess if it lies in [0, [`MAX_SHININESS`]]; refuses NaN, ±Inf and negatives.
///
/// # Errors
/// [`ShininessError`] carrying the refused value.
pub fn validate_shininess(n: f64) -> Result<f64, ShininessError> {
    if n.is_finite() && (0.0..=MAX_SHININESS).contains(&n) {
        Ok(n)
    } else {
        Err(ShininessError(n))
    }
}

/// Diffuse factor max(N·L, 0) and specular factor of one light at one point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LightTerms {
    /// max(N·L, 0), or 0 by the contract.
    pub diffuse: f64,
    /// The model's specular lobe value (times the normalization factor when asked).
    pub specular: f64,
}

/// The unit vector along `v`, or zero when `v` is zero or not finite.
#[must_use]
pub fn unit_or_zero(v: DVec3) -> DVec3 {
    let m = v.abs().max_element();
    if m > 0.0 && m.is_finite() {
        let s = v / m;
        s / s.length()
    } else {
        DVec3::ZERO
    }
}

/// c^n given x = 1 − c, with the contract's edge cases: c ≤ 0 gives 0, n = 0 gives 1.
#[must_use]
pub fn pow_one_minus(x: f64, n: f64) -> f64 {
    if x >= 1.0 {
        0.0
    } else if n == 0.0 {
        1.0
    } else {
        (n * (-x).ln_1p()).exp()
    }
}

/// The factor that makes a lobe integrate to 1 (against cos θ over the hemisphere) at normal
/// incidence, where the light, the viewer's mirror direction and N coincide.
///
/// Phong: ∫ cos^n θ · cos θ dω = 2π/(n + 2), so the factor is (n + 2)/(2π).
/// Blinn-Phong: at normal incidence the half vector's angle is θ/2, and
/// ∫ cos^n(θ/2) · cos θ dω = 8π(2^(−n/2) + n)/((n + 2)(n + 4)) (substitute u = cos(θ/2),
/// cos θ = 2u² − 1), so the factor is (n + 2)(n + 4)/(8π(2^(−n/2) + n)). Away from normal
/// incidence neither lobe integrates to exactly 1.
#[must_use]
pub fn normalization_factor(model: Model, n: f64) -> f64 {
    use std::f64::consts::PI;
    match model {
        Model::Phong => (n + 2.0) / (2.0 * PI),
        Model::BlinnPhong => (n + 2.0) * (n + 4.0) / (8.0 * PI * ((-0.5 * n).exp2() + n)),
    }
}

/// The specular lobe as a function of x = 1 − c (c the model's cosine), optionally normalized.
#[must_use]
pub fn lobe(model: Model, x: f64, n: f64, normalized: bool) -> f64 {
    let spec = pow_one_minus(x, n);
    if normalized {
        spec * normalization_factor(model, n)
    } else {
        spec
    }
}

/// Diffuse and specular factors of one light at one point, by the contract above.
///
/// `normal`, `to_light` (light position − point) and `to_view` (eye − point) need not be unit.
#[must_use]
pub fn light_terms(
    normal: DVec3,
    to_light: DVec3,
    to_view: DVec3,
    model: Model,
    shininess: f64,
    normalized: bool,
) -> LightTerms {
    let n = unit_or_zero(normal);
    let l = unit_or_zero(to_light);
    let v = unit_or_zero(to_view);
    let n_dot_l = n.dot(l);
    if n_dot_l <= 0.0 || n_dot_l.is_nan() {
        return LightTerms::default();
    }
    let mut terms = LightTerms {
        diffuse: n_dot_l,
        specular: 0.0,
    };
    if n.dot(v) <= 0.0 {
        return terms;
    }
    let x = one_minus_cosine(model, n, l, v);
    terms.specular = lobe(model, x, shininess, normalized);
    terms
}

/// x = 1 − c for unit N, L and V: c = V·R (Phong) or N·H (Blinn-Phong), as ‖a − b‖²/2.
#[must_use]
pub fn one_minus_cosine(model: Model, n: DVec3, l: DVec3, v: DVec3) -> f64 {
    let d = match model {
        Model::Phong => v + l - 2.0 * n.dot(l) * n,
        Model::BlinnPhong => n - unit_or_zero(l + v),
    };
    0.5 * d.length_squared()
}

/// The chapter's `pow(max(c, 0), n)` in f64, for comparisons only.
#[must_use]
pub fn naive_specular(model: Model, n: DVec3, l: DVec3, v: DVec3, shininess: f64) -> f64 {
    let c = match model {
        Model::Phong => v.dot(2.0 * n.dot(l) * n - l),
        Model::BlinnPhong => n.dot((l + v).normalize()),
    };
    c.max(0.0).powf(shininess)
}

/// Schlick's rational approximation of c^n, c / (n − n·c + c), as `shading.wgsl`'s
/// `schlick_light_terms` computes it: the fast approximation the report measures for contrast.
#[must_use]
pub fn schlick_pow(c: f64, n: f64) -> f64 {
    let c = c.clamp(0.0, 1.0);
    c / (n - n * c + c).max(1e-30)
}

/// sRGB transfer function: linear [0, 1] to encoded [0, 1] (IEC 61966-2-1).
#[must_use]
pub fn linear_to_srgb(c: f64) -> f64 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// sRGB transfer function: encoded [0, 1] to linear [0, 1].
#[must_use]
pub fn srgb_to_linear(c: f64) -> f64 {
    if c <= 0.040_45 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

#[cfg(test)]
mod tests {
    // The contract's values are exact: 0 and 1 are compared exactly on purpose.
    #![allow(clippy::float_cmp)]

    use super::*;

    const N: DVec3 = DVec3::Y;

    // A unit direction in the plane of incidence at `deg` from the normal, positive toward +x.
    fn dir(deg: f64) -> DVec3 {
        let r = deg.to_radians();
        DVec3::new(r.sin(), r.cos(), 0.0)
    }

    #[test]
    fn phong_at_alpha_60_with_n_2_is_a_quarter() {
        // L at -30°: its mirror R is at +30°, so V at -30° is 60° from R.
        let t = light_terms(N, dir(-30.0), dir(-30.0), Model::Phong, 2.0, false);
        assert!((t.specular - 0.25).abs() < 1e-12, "{t:?}");
        assert!((t.diffuse - 30f64.to_radians().cos()).abs() < 1e-12);
    }

    #[test]
    fn at_alpha_120_blinn_is_cos60_pow_n_and_phong_is_zero() {
        // L at -60°: R at +60°; V at -60° is α = 120° from R and H = L, so θh = 60° = α/2.
        for n_exp in [0.5, 1.0, 5.0, 32.0] {
            let blinn = light_terms(N, dir(-60.0), dir(-60.0), Model::BlinnPhong, n_exp, false);
            assert!(
                (blinn.specular - 0.5f64.powf(n_exp)).abs() < 1e-12,
                "{blinn:?}"
            );
            let phong = light_terms(N, dir(-60.0), dir(-60.0), Model::Phong, n_exp, false);
            assert_eq!(phong.specular, 0.0);
        }
    }

    #[test]
    fn degenerate_cases_follow_the_contract() {
        let l = dir(-40.0);
        let v = dir(40.0);
        for model in Model::ALL {
            // Light at the point.
            assert_eq!(
                light_terms(N, DVec3::ZERO, v, model, 8.0, false),
                LightTerms::default()
            );
            // Light on and below the surface.
            assert_eq!(
                light_terms(N, DVec3::NEG_X, v, model, 8.0, false),
                LightTerms::default()
            );
            assert_eq!(
                light_terms(N, dir(120.0), v, model, 8.0, false),
                LightTerms::default()
            );
            // Viewer below the surface keeps the diffuse term only.
            let below = light_terms(N, l, dir(100.0), model, 8.0, false);
            assert!(below.diffuse > 0.0);
            assert_eq!(below.specular, 0.0);
            // n = 0 with c > 0 is exactly 1; the mirror configuration peaks at exactly 1.
            assert_eq!(light_terms(N, l, v, model, 0.0, false).specular, 1.0);
            assert!((light_terms(N, l, v, model, 1e7, false).specular - 1.0).abs() < 1e-9);
        }
    }

    #[test]
    fn shininess_outside_the_range_is_refused() {
        for bad in [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            -1e-9,
            1.000_001e7,
        ] {
            assert!(validate_shininess(bad).is_err(), "{bad}");
        }
        for good in [0.0, 1e-7, 8.0, 1e7] {
            assert_eq!(validate_shininess(good), Ok(good));
        }
    }

    #[test]
    fn srgb_round_trips() {
        for i in 0..=255 {
            let c = f64::from(i) / 255.0;
            assert!((linear_to_srgb(srgb_to_linear(c)) - c).abs() < 1e-12);
        }
    }

    #[test]
    fn srgb_transfer_has_the_standards_values() {
        // IEC 61966-2-1, computed by hand from its formulas: a round trip alone would let an
        // identity (or any other bijection) pass.
        let close = |a: f64, b: f64| (a - b).abs() < 1e-9;
        // The linear segment below the knee: c / 12.92 and 12.92 c.
        assert!(close(srgb_to_linear(0.04), 0.04 / 12.92));
        assert!(close(linear_to_srgb(0.003), 0.038_76));
        // The power segment: ((0.5 + 0.055) / 1.055)^2.4 and 1.055 · 0.5^(1/2.4) − 0.055.
        assert!(close(srgb_to_linear(0.5), 0.214_041_140_482_232_5));
        assert!(close(linear_to_srgb(0.5), 0.735_356_983_052_449_9));
        // The chapter's 0.1 grey clear colour, encoded.
        assert!(close(linear_to_srgb(0.1), 0.349_190_212_628_293_8));
        // The ends, to rounding (1.055 − 0.055 is one ulp short of 1 in f64).
        for (a, b) in [(srgb_to_linear(0.0), 0.0), (srgb_to_linear(1.0), 1.0)] {
            assert!(close(a, b), "{a} vs {b}");
        }
        for (a, b) in [(linear_to_srgb(0.0), 0.0), (linear_to_srgb(1.0), 1.0)] {
            assert!(close(a, b), "{a} vs {b}");
        }
    }
}
