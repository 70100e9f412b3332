//! A line-by-line f32 copy of `shaders/shading.wgsl`, so that property tests can exercise the
//! GPU's formulation on the CPU (the GPU probe then checks the real WGSL on the adapter).
//!
//! The stable form and the chapter's naive form (for the stability report's contrast) are
//! copied; names follow the WGSL.

// `!(a > 0.0)` is the WGSL's way of sending NaN down the zero branch; keep it word for word.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use glam::Vec3;

use super::Model;

/// The unit vector along `v`, or zero when `v` is zero (WGSL `unit_or_zero`).
#[must_use]
pub fn unit_or_zero(v: Vec3) -> Vec3 {
    let m = v.abs().max_element();
    if !(m > 0.0) {
        return Vec3::ZERO;
    }
    let s = v / m;
    s / s.dot(s).sqrt()
}

/// ln(1 − x) for x in [0, 1) (WGSL `log_one_minus`).
#[must_use]
pub fn log_one_minus(x: f32) -> f32 {
    if x < 0.5 {
        let z = x / (2.0 - x);
        let z2 = z * z;
        let series = 1.0
            + z2 * (1.0 / 3.0
                + z2 * (1.0 / 5.0
                    + z2 * (1.0 / 7.0
                        + z2 * (1.0 / 9.0
                            + z2 * (1.0 / 11.0 + z2 * (1.0 / 13.0 + z2 * (1.0 / 15.0)))))));
        return -2.0 * z * series;
    }
    (1.0 - x).ln()
}

/// c^n given x = 1 − c (WGSL `pow_one_minus`).
#[must_use]
pub fn pow_one_minus(x: f32, n: f32) -> f32 {
    if x >= 1.0 {
        return 0.0;
    }
    if n == 0.0 {
        return 1.0;
    }
    (n * log_one_minus(x)).exp()
}

/// WGSL `normalization_factor`.
#[must_use]
pub fn normalization_factor(model: Model, n: f32) -> f32 {
    match model {
        Model::Phong => (n + 2.0) / (2.0 * std::f32::consts::PI),
        Model::BlinnPhong => {
            (n + 2.0) * (n + 4.0) / (8.0 * std::f32::consts::PI * ((-0.5 * n).exp2() + n))
        }
    }
}

/// WGSL `light_terms`: (diffuse, specular).
#[must_use]
pub fn light_terms(
    normal: Vec3,
    to_light: Vec3,
    to_view: Vec3,
    model: Model,
    shininess: f32,
    normalized: bool,
) -> (f32, f32) {
    let n = unit_or_zero(normal);
    let l = unit_or_zero(to_light);
    let v = unit_or_zero(to_view);
    let n_dot_l = n.dot(l);
    if !(n_dot_l > 0.0) {
        return (0.0, 0.0);
    }
    if !(n.dot(v) > 0.0) {
        return (n_dot_l, 0.0);
    }
    let d = match model {
        Model::Phong => v + l - 2.0 * n_dot_l * n,
        Model::BlinnPhong => n - unit_or_zero(l + v),
    };
    let x = 0.5 * d.dot(d);
    let mut spec = pow_one_minus(x, shininess);
    if normalized {
        spec *= normalization_factor(model, shininess);
    }
    (n_dot_l, spec)
}

/// WGSL `normalize`, whose accuracy the spec defines as that of `x / length(x)`: NaN for a
/// zero vector, as on most GPUs.
fn wgsl_normalize(v: Vec3) -> Vec3 {
    v / v.dot(v).sqrt()
}

/// WGSL `pow`, which the spec defines as `exp2(y * log2(x))`: NaN for x = 0 and y = 0.
fn wgsl_pow(x: f32, y: f32) -> f32 {
    (y * x.log2()).exp2()
}

/// The f32 copy of the WGSL `naive_light_terms`: (diffuse, specular).
#[must_use]
pub fn naive_light_terms(
    normal: Vec3,
    to_light: Vec3,
    to_view: Vec3,
    model: Model,
    shininess: f32,
) -> (f32, f32) {
    let n = wgsl_normalize(normal);
    let l = wgsl_normalize(to_light);
    let v = wgsl_normalize(to_view);
    let c = match model {
        // WGSL reflect(e1, e2) = e1 − 2 dot(e2, e1) e2.
        Model::Phong => v.dot(-l - 2.0 * n.dot(-l) * n),
        Model::BlinnPhong => n.dot(wgsl_normalize(l + v)),
    };
    (n.dot(l).max(0.0), wgsl_pow(c.max(0.0), shininess))
}
