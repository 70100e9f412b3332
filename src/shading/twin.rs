//! A line-by-line f32 copy of `shaders/shading.wgsl`, so that property tests can exercise the
//! GPU's formulation on the CPU (the GPU probe then checks the real WGSL on the adapter).
//!
//! Only the stable form is copied; names follow the WGSL.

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
