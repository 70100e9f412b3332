//! The stability probe and its report: how far the GPU's shading strays from the f64 mirror,
//! decade of shininess by decade.
//!
//! The GPU compute pass ([`crate::gpu::stability`]) evaluates the WGSL `light_terms` (the
//! stable form) and `naive_light_terms` (the chapter's `pow(max(c, 0), n)`) on a buffer of
//! `StabilityCase`s and writes one `StabilityOutput` per case. This module builds the cases
//! ([`stability_cases`]: over a million, deterministic given a seed), evaluates the same two forms on the CPU for tests
//! without a GPU ([`cpu_twin_outputs`]), and holds outputs against [`shading::light_terms`]
//! evaluated in f64 on the very same f32 inputs ([`analyze`]).
//!
//! # Conditioning
//! Some cases are ill-conditioned with respect to their f32 inputs themselves: Phong with
//! n < 1 at V·R ≈ 0 (the lobe jumps from 0 to c^n ≈ 1 at c = 0), Blinn-Phong at high n with L
//! and V grazing on opposite sides (H's direction amplifies any change of L/|L| + V/|V| by
//! 1/|L/|L| + V/|V||), a light or viewer within rounding of the surface. There the f64
//! reference itself moves by more than [`TOLERANCE`] when an input vector changes in its last
//! bits, and no f32 evaluation can be held to the tolerance; it can only be held to what the
//! reference does nearby. So each case's reference is also evaluated on its unit vectors
//! perturbed componentwise by up to [`PERTURBATION`] (relative, about 2 f32 ulps: what f32
//! normalization cannot avoid; see [`analyze`] for the model and the points sampled), which
//! gives a range [lo, hi] of diffuse and of specular values. A case whose range is wider than
//! [`TOLERANCE`] is **ill-conditioned**.
//!
//! # What a row measures
//! One [`Row`] per model × form × decade of shininess:
//! - **ill-cond.**: the cases whose reference range is wider than [`TOLERANCE`].
//! - **max abs err**: over the other (well-conditioned) cases, the larger of |diffuse −
//!   reference| and |specular − reference|. For a normalized case both specular values are
//!   first divided by [`shading::normalization_factor`], so that [`TOLERANCE`] means the same
//!   thing at n = 1e7 (factor ≈ 1.6e6) as at n = 1 (the naive form has no normalization: its
//!   output is compared with the reference divided by the factor as it is). This is the
//!   figure the stable form is held to.
//! - **max abs err (all)**: the same over every case, ill-conditioned ones included; shown,
//!   not gated.
//! - **max rel err**: |specular − reference| / reference over the well-conditioned cases, only
//!   where the reference specular exceeds [`REL_FLOOR`].
//! - **backward**: cases whose diffuse or specular output lies outside the reference's range
//!   widened by [`TOLERANCE`], [lo − tolerance, hi + tolerance]: the output is not what the
//!   reference gives on any nearby input, give or take the tolerance.
//! - **NaN/Inf**: cases with a non-finite diffuse or specular output. They are left out of the
//!   maxima, which would otherwise be NaN, and of the backward count.
//! - **monotonic**: every [`Sweep`] of that model and decade is non-increasing:
//!   `spec[i + 1] <= spec[i] + MONOTONIC_SLACK` (see [`MONOTONIC_SLACK`]).
//!
//! Contract violations (stable form only) are cases whose geometry decides the result exactly
//! (see the contract table in [`shading`]) and whose output differs from it; see [`analyze`].
//! They are checked on every case, ill-conditioned or not.

pub mod analysis;
pub mod cases;
pub mod chart;
pub mod run;
pub mod table;
#[cfg(test)]
mod tests;

use std::ops::Range;
use std::sync::LazyLock;

use serde::Serialize;

use crate::gpu::stability::StabilityCase;
use crate::shading::Model;

pub use analysis::{analyze, worst_cases};
pub use cases::stability_cases;
pub use chart::{
    ErrorCurve, StabilityChartError, error_curves, stability_chart, stability_chart_svg,
};
pub use run::{STABILITY_SEED, cpu_twin_outputs, run_stability, run_stability_with_progress};
pub use table::{Row, StabilityReport};

/// The largest abs error (in units of the un-normalized lobe) the stable form may show.
pub const TOLERANCE: f64 = 1.0 / 1024.0;

/// The fewest cases a report may rest on and still pass.
pub const MIN_CASES: usize = 1_000_000;

/// Relative errors are taken only where the reference specular exceeds this.
pub const REL_FLOOR: f64 = 1e-6;

/// The relative size of the perturbations that probe a case's conditioning: 2·2^-24 = 2^-23,
/// between one and two f32 ulps of a component (an ulp is 2^-23 to 2^-24 of the value).
pub const PERTURBATION: f64 = 1.0 / 8_388_608.0;

/// How much a sweep's output may rise from one case to the next and still count as
/// non-increasing: 1e-7, just under two f32 ulps in [0.5, 1) (one ulp there is 2^-24 ≈ 6e-8),
/// so that a last-bit rounding wobble of `exp` passes while any real rise fails.
pub const MONOTONIC_SLACK: f64 = 1e-7;

/// How clearly a cosine (N·L, N·V or the model's c) must lie on one side of 0 before the
/// contract's exact result is demanded of the case: a hundred and more f32 ulps at 1. Closer to
/// 0 the f32 inputs themselves decide the side only up to rounding, and the case is held to
/// the tolerance alone (to the reference's range where it is ill-conditioned; see [`analyze`]).
pub const CONTRACT_MARGIN: f64 = 1e-5;

/// Why a case is in the set; for bookkeeping and for the messages of the report.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub enum CaseKind {
    /// A random configuration: in or near the lobe, or anywhere on the upper or full sphere.
    Random,
    /// A chosen angle: 0, 1e-6 … 1e-1 rad, multiples of the lobe width, 45°, 90°, 90° ± 1e-6
    /// rad, 180°.
    AngleEdge,
    /// One of the contract's special cases: L = 0, N = 0, V = 0, light on, below or grazing
    /// the surface, viewer on or below it, L = −V, vectors of length 1e-6 and 1e6.
    Degenerate,
    /// A case of a [`Sweep`].
    Sweep,
}

/// Consecutive cases whose angle α grows while everything else stays fixed (Phong: α between V
/// and R, 0 to 180°; Blinn-Phong: θh between N and H, 0 to 90°), steps concentrated near 0.
/// The cases are built so that α grows in the f32 inputs themselves, not only before rounding.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    /// The model of every case of the sweep.
    pub model: Model,
    /// The shininess of every case of the sweep.
    pub shininess: f32,
    /// The cases, as indices into [`CaseSet::cases`].
    pub range: Range<usize>,
}

/// The probe's inputs with their bookkeeping.
#[derive(Clone, Debug, Default)]
pub struct CaseSet {
    /// The cases, in the order the probe evaluates them.
    pub cases: Vec<StabilityCase>,
    /// Why each case is there (same length as `cases`).
    pub kinds: Vec<CaseKind>,
    /// The sweeps among the cases.
    pub sweeps: Vec<Sweep>,
}

/// A bucket of shininess: exactly 0, or a half-open decade (lo, hi].
///
/// Membership is decided in f32 ([`Decade::contains`]), since that is the shininess the GPU
/// sees: `1e-7_f32` is a little above 1e-7 yet belongs to "(0, 1e-7]".
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Decade {
    /// "0", "(0, 1e-7]", "(1e-7, 1e-6]", …, "(1e6, 1e7]".
    pub label: String,
    /// Lower bound (excluded, except for the "0" bucket where lo = hi = 0).
    pub lo: f64,
    /// Upper bound (included).
    pub hi: f64,
}

impl Decade {
    /// Whether shininess `n` falls in this bucket (bounds rounded to f32 first).
    #[must_use]
    pub fn contains(&self, n: f32) -> bool {
        if self.hi == 0.0 {
            n == 0.0
        } else {
            n > self.lo as f32 && n <= self.hi as f32
        }
    }

    /// The shininess the bucket's sweeps use: its upper bound (0 for the "0" bucket).
    #[must_use]
    pub fn representative(&self) -> f32 {
        self.hi as f32
    }
}

/// The 16 buckets: "0", "(0, 1e-7]", then every decade up to "(1e6, 1e7]".
#[must_use]
pub fn decades() -> Vec<Decade> {
    let mut out = vec![
        Decade {
            label: "0".to_owned(),
            lo: 0.0,
            hi: 0.0,
        },
        Decade {
            label: "(0, 1e-7]".to_owned(),
            lo: 0.0,
            hi: 1e-7,
        },
    ];
    for e in -7..7 {
        out.push(Decade {
            label: format!("(1e{e}, 1e{}]", e + 1),
            lo: 10f64.powi(e),
            hi: 10f64.powi(e + 1),
        });
    }
    out
}

// Built once: `decade_index` runs for every case of every analysis.
static DECADES: LazyLock<Vec<Decade>> = LazyLock::new(decades);

/// The index in [`decades`] of the bucket holding `n`, or `None` outside [0, 1e7] (and NaN).
#[must_use]
pub fn decade_index(n: f32) -> Option<usize> {
    if n == 0.0 {
        return Some(0);
    }
    if !(n > 0.0 && n <= 1e7) {
        return None;
    }
    if n <= 1e-7 {
        return Some(1);
    }
    // Start from the decimal exponent and correct it, so that f32 rounding of the bounds is
    // decided by `Decade::contains` alone.
    let all = &*DECADES;
    let guess = (f64::from(n).log10().ceil() as i64 + 8).clamp(2, 15) as usize;
    (guess.saturating_sub(1)..=(guess + 1).min(15)).find(|&i| all[i].contains(n))
}
