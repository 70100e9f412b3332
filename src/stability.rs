//! The stability report: how far the GPU's shading strays from the f64 mirror, decade of
//! shininess by decade.
//!
//! The GPU compute probe evaluates the WGSL `light_terms` (the stable form) and
//! `naive_light_terms` (the chapter's `pow(max(c, 0), n)`) on a buffer of [`StabilityCase`]s and
//! writes one [`StabilityOutput`] per case. This module builds the cases ([`stability_cases`]: over a
//! million, deterministic given a seed), evaluates the same two forms on the CPU for tests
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

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};
use std::fmt::Write as _;
use std::ops::Range;
use std::sync::LazyLock;

use glam::{DQuat, DVec3, Vec3};
use rayon::prelude::*;
use serde::Serialize;

use crate::gpu::GpuContext;
use crate::gpu::stability::{StabilityCase, StabilityOutput, StabilityPass, StabilityPassError};
use crate::shading::{self, Model, SpecForm};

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

/// How many contract violations a report spells out; one more line counts the rest.
const MAX_MESSAGES: usize = 20;

/// Cases of each sweep.
const SWEEP_LEN: usize = 2000;

/// Sweeps of each model × decade.
const SWEEPS_PER_ROW: usize = 2;

/// Cases of each model × decade, the sweeps included: 2 models × 16 decades × 32 000 = 1 024 000.
const CASES_PER_ROW: usize = 32_000;

/// Share of the non-sweep cases that ask for the normalized lobe.
const NORMALIZED_SHARE: f64 = 0.05;

/// Random shininess values (beside the decade's own) that get the edge and degenerate batteries.
const BATTERY_VALUES: usize = 7;

/// Frames (rotations, lengths) each edge angle is tried in.
const EDGE_REPS: usize = 6;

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

/// The figures of one model × form × decade.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Row {
    /// The specular model.
    pub model: Model,
    /// Which WGSL function.
    pub form: SpecForm,
    /// The shininess bucket.
    pub decade: Decade,
    /// Cases analyzed (sweep cases included).
    pub cases: usize,
    /// Cases whose reference range under the input perturbations is wider than [`TOLERANCE`]
    /// (a property of the case: the same for both forms).
    pub ill_conditioned: usize,
    /// Cases neither ill-conditioned nor with a NaN/Inf output: those [`Row::max_abs`] and
    /// [`Row::max_rel`] are taken over.
    pub well_conditioned: usize,
    /// Largest abs error of diffuse or specular (normalized cases divided by the factor) over
    /// the well-conditioned cases: the figure the stable form is held to.
    pub max_abs: f64,
    /// Largest abs error as [`Row::max_abs`], but over every case with a finite output,
    /// ill-conditioned ones included; shown, not gated.
    pub max_abs_all: f64,
    /// Largest relative specular error over the well-conditioned cases where the reference
    /// exceeds [`REL_FLOOR`].
    pub max_rel: f64,
    /// Cases with a finite output outside the reference's range widened by [`TOLERANCE`], in
    /// diffuse or in specular.
    pub backward_errors: usize,
    /// Cases with a NaN or infinite output.
    pub nan_inf: usize,
    /// Every sweep of this model and decade is non-increasing (true when there is none).
    pub monotonic: bool,
}

/// The whole report.
#[derive(Clone, Debug, Serialize)]
pub struct StabilityReport {
    /// The adapter that produced the outputs ("CPU twin" for [`cpu_twin_outputs`]).
    pub adapter: String,
    /// Stable rows (Phong decades, then Blinn-Phong decades), then naive rows in the same order.
    pub rows: Vec<Row>,
    /// Cases analyzed.
    pub total_cases: usize,
    /// Readable messages for the first violations of the contract by the stable form (at most
    /// 20, then one line counting all of them), and for malformed inputs.
    pub contract_violations: Vec<String>,
}

/// The columns of [`StabilityReport::to_table`].
const COLUMNS: usize = 11;

/// What the table's less obvious columns mean, one line each, printed below it.
const COLUMN_NOTES: [&str; 5] = [
    "ill-cond.: cases where a 2-ulp change of the f32 inputs (of their unit vectors, in \
     direction and length) moves the f64 reference by more than 1/1024",
    "max abs err: over the other (well-conditioned) cases; the stable form must stay within \
     1/1024",
    "max abs err (all): over every case, ill-conditioned ones included; shown, not gated",
    "max rel err: over the well-conditioned cases whose reference specular exceeds 1e-6",
    "backward: outputs outside the reference's 2-ulp range ± 1/1024; must be 0 for the stable \
     form",
];

impl StabilityReport {
    /// Whether the stable form passed: in every stable row no NaN/Inf, max abs error over the
    /// well-conditioned cases within [`TOLERANCE`], no backward error, monotonic, at least one
    /// well-conditioned case; no contract violation; at least [`MIN_CASES`] cases.
    #[must_use]
    pub fn passed(&self) -> bool {
        self.failures().is_empty()
    }

    /// Ill-conditioned cases in all (each case counted once, not once per form).
    #[must_use]
    pub fn ill_conditioned(&self) -> usize {
        self.rows
            .iter()
            .filter(|r| r.form == SpecForm::Stable)
            .map(|r| r.ill_conditioned)
            .sum()
    }

    /// Why the report fails, one reason per line; empty when it passes.
    fn failures(&self) -> Vec<String> {
        let mut out = Vec::new();
        if self.total_cases < MIN_CASES {
            out.push(format!(
                "only {} cases (at least {MIN_CASES} needed)",
                self.total_cases
            ));
        }
        for row in self.rows.iter().filter(|r| r.form == SpecForm::Stable) {
            let name = format!("{} {}", row.model.name(), row.decade.label);
            if row.cases == 0 {
                out.push(format!("{name}: no case"));
            } else if row.well_conditioned == 0 {
                out.push(format!(
                    "{name}: no well-conditioned case with a finite output"
                ));
            }
            if row.nan_inf > 0 {
                out.push(format!("{name}: {} NaN/Inf outputs", row.nan_inf));
            }
            if row.max_abs.is_nan() || row.max_abs > TOLERANCE {
                out.push(format!(
                    "{name}: max abs error {:.3e} over the tolerance {TOLERANCE:.3e} on a \
                     well-conditioned case",
                    row.max_abs
                ));
            }
            if row.backward_errors > 0 {
                out.push(format!(
                    "{name}: {} outputs outside the reference's range ± the tolerance",
                    row.backward_errors
                ));
            }
            if !row.monotonic {
                out.push(format!("{name}: not monotonic along a sweep"));
            }
        }
        if !self.contract_violations.is_empty() {
            out.push(format!(
                "{} contract violation message(s)",
                self.contract_violations.len()
            ));
        }
        out
    }

    /// An aligned plain-text table (markdown-compatible pipes): a header line with the adapter
    /// and the number of cases, one line per row (stable rows, then naive rows), a line per
    /// less obvious column saying what it counts, the PASS or FAIL line with the reasons, and
    /// the contract violations if any.
    #[must_use]
    pub fn to_table(&self) -> String {
        let header = [
            "model",
            "form",
            "shininess",
            "cases",
            "ill-cond.",
            "max abs err",
            "max abs err (all)",
            "max rel err",
            "backward",
            "NaN/Inf",
            "monotonic",
        ];
        let cells: Vec<[String; COLUMNS]> = self.rows.iter().map(row_cells).collect();
        let mut widths = header.map(str::len);
        for row in &cells {
            for (w, c) in widths.iter_mut().zip(row) {
                *w = (*w).max(c.chars().count());
            }
        }
        let mut out = format!(
            "Stability report: adapter {}, {} cases ({} ill-conditioned), tolerance \
             {TOLERANCE:.3e} (1/1024) abs\n\n",
            self.adapter,
            self.total_cases,
            self.ill_conditioned()
        );
        push_line(&mut out, &header.map(str::to_owned), &widths);
        let rule = widths.map(|w| "-".repeat(w));
        push_line(&mut out, &rule, &widths);
        for row in &cells {
            push_line(&mut out, row, &widths);
        }
        out.push('\n');
        for note in COLUMN_NOTES {
            let _ = writeln!(out, "{note}");
        }
        let failures = self.failures();
        if failures.is_empty() {
            out.push_str("\nPASS\n");
        } else {
            let _ = writeln!(out, "\nFAIL: {}", failures.join("; "));
        }
        if !self.contract_violations.is_empty() {
            out.push_str("\nContract violations:\n");
            for m in &self.contract_violations {
                let _ = writeln!(out, "- {m}");
            }
        }
        out
    }

    /// The rows as CSV, with a header line; fields holding commas or quotes are quoted.
    #[must_use]
    pub fn to_csv(&self) -> String {
        let mut out = String::from(
            "adapter,model,form,shininess,lo,hi,cases,ill_conditioned,well_conditioned,\
             max_abs_err,max_abs_err_all,max_rel_err,backward_errors,nan_inf,monotonic\n",
        );
        for r in &self.rows {
            let _ = writeln!(
                out,
                "{},{},{},{},{:e},{:e},{},{},{},{:e},{:e},{:e},{},{},{}",
                csv_field(&self.adapter),
                r.model.name(),
                r.form.name(),
                csv_field(&r.decade.label),
                r.decade.lo,
                r.decade.hi,
                r.cases,
                r.ill_conditioned,
                r.well_conditioned,
                r.max_abs,
                r.max_abs_all,
                r.max_rel,
                r.backward_errors,
                r.nan_inf,
                r.monotonic
            );
        }
        out
    }
}

/// The table cells of one row; an error figure with no case to rest on shows as "-".
fn row_cells(r: &Row) -> [String; COLUMNS] {
    let err = |x: f64, over: usize| {
        if over > 0 {
            format!("{x:.3e}")
        } else {
            "-".to_owned()
        }
    };
    [
        r.model.name().to_owned(),
        r.form.name().to_owned(),
        r.decade.label.clone(),
        r.cases.to_string(),
        r.ill_conditioned.to_string(),
        err(r.max_abs, r.well_conditioned),
        err(r.max_abs_all, r.cases - r.nan_inf.min(r.cases)),
        err(r.max_rel, r.well_conditioned),
        r.backward_errors.to_string(),
        r.nan_inf.to_string(),
        if r.monotonic { "yes" } else { "no" }.to_owned(),
    ]
}

/// Appends `| a | b | … |` with every cell padded to its column's width.
fn push_line(out: &mut String, cells: &[String; COLUMNS], widths: &[usize; COLUMNS]) {
    out.push('|');
    for (c, &w) in cells.iter().zip(widths) {
        let _ = write!(out, " {c:<w$} |");
    }
    out.push('\n');
}

/// A CSV field, quoted (with quotes doubled) when it holds a comma, a quote or a line break.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

// ---------------------------------------------------------------------------------------------
// The CPU evaluation.
// ---------------------------------------------------------------------------------------------

/// Evaluates both forms on the CPU: [`shading::twin::light_terms`] (the f32 twin of the WGSL
/// stable form) and an f32 copy of the WGSL `naive_light_terms`; for tests without a GPU.
#[must_use]
pub fn cpu_twin_outputs(cases: &[StabilityCase]) -> Vec<StabilityOutput> {
    cases
        .par_iter()
        .map(|case| {
            let (normal, to_light, to_view) = case.vectors();
            let model = case.shading_model();
            let (d, s) = shading::twin::light_terms(
                normal,
                to_light,
                to_view,
                model,
                case.shininess,
                case.is_normalized(),
            );
            let (nd, ns) =
                shading::twin::naive_light_terms(normal, to_light, to_view, model, case.shininess);
            StabilityOutput {
                stable: [d, s],
                naive: [nd, ns],
            }
        })
        .collect()
}

// ---------------------------------------------------------------------------------------------
// The analysis.
// ---------------------------------------------------------------------------------------------

/// The running figures of one row.
#[derive(Clone, Copy, Debug, Default)]
struct Acc {
    cases: usize,
    ill_conditioned: usize,
    well_conditioned: usize,
    max_abs: f64,
    max_abs_all: f64,
    max_rel: f64,
    backward_errors: usize,
    nan_inf: usize,
}

impl Acc {
    fn merge(mut self, o: Self) -> Self {
        self.cases += o.cases;
        self.ill_conditioned += o.ill_conditioned;
        self.well_conditioned += o.well_conditioned;
        self.max_abs = self.max_abs.max(o.max_abs);
        self.max_abs_all = self.max_abs_all.max(o.max_abs_all);
        self.max_rel = self.max_rel.max(o.max_rel);
        self.backward_errors += o.backward_errors;
        self.nan_inf += o.nan_inf;
        self
    }

    /// Adds one case: its output (already scaled, `None` when not finite) against its
    /// reference.
    fn add(&mut self, out: Option<[f64; 2]>, reference: &Reference) {
        self.cases += 1;
        let ill = reference.ill_conditioned();
        if ill {
            self.ill_conditioned += 1;
        }
        let Some(out) = out else {
            self.nan_inf += 1;
            return;
        };
        let (abs, rel) = errors(out, reference.value);
        self.max_abs_all = self.max_abs_all.max(abs);
        if !ill {
            self.well_conditioned += 1;
            self.max_abs = self.max_abs.max(abs);
            if let Some(rel) = rel {
                self.max_rel = self.max_rel.max(rel);
            }
        }
        if !reference.admits(out) {
            self.backward_errors += 1;
        }
    }
}

/// Rows are indexed model × form × decade.
const ROWS: usize = 2 * 2 * 16;

fn row_index(model: Model, form: SpecForm, decade: usize) -> usize {
    let m = match model {
        Model::Phong => 0,
        Model::BlinnPhong => 1,
    };
    let f = match form {
        SpecForm::Stable => 0,
        SpecForm::NaivePow => 1,
    };
    (f * 2 + m) * 16 + decade
}

/// What one worker thread has found.
struct Partial {
    rows: Vec<Acc>,
    // The violations with the lowest case indices, at most MAX_MESSAGES of them.
    messages: Vec<(usize, String)>,
    violations: usize,
}

impl Partial {
    fn new() -> Self {
        Self {
            rows: vec![Acc::default(); ROWS],
            messages: Vec::new(),
            violations: 0,
        }
    }

    fn violation(&mut self, index: usize, message: impl FnOnce() -> String) {
        self.violations += 1;
        if self.messages.len() < MAX_MESSAGES {
            self.messages.push((index, message()));
        }
    }

    fn merge(mut self, o: Self) -> Self {
        for (a, b) in self.rows.iter_mut().zip(o.rows) {
            *a = a.merge(b);
        }
        self.messages.extend(o.messages);
        self.messages.sort_by_key(|(i, _)| *i);
        self.messages.truncate(MAX_MESSAGES);
        self.violations += o.violations;
        self
    }
}

/// What the contract demands of a case exactly, where its geometry decides that beyond f32
/// rounding (cosines at least [`CONTRACT_MARGIN`] from 0, or exactly 0 in the inputs).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Expect {
    /// Nothing exact: the tolerance alone applies.
    Free,
    /// Diffuse 0 and specular 0.
    Dark(&'static str),
    /// Specular 0 (diffuse free).
    NoSpecular(&'static str),
    /// Specular exactly 1 (n = 0, c > 0, not normalized).
    FullSpecular,
}

/// Decides [`Expect`] for a case, in f64 on its f32 inputs.
fn expectation(case: &StabilityCase) -> Expect {
    let (normal, to_light, to_view) = case.vectors();
    let (nn, ll, vv) = (normal.as_dvec3(), to_light.as_dvec3(), to_view.as_dvec3());
    if ll == DVec3::ZERO {
        return Expect::Dark("light at the point (L = 0)");
    }
    if nn == DVec3::ZERO {
        return Expect::Dark("zero normal (N = 0)");
    }
    // Products of two f32 are exact in f64: short of a last-bit accident in the sum, a zero
    // here is the inputs' own (the exact on-surface cases are built so).
    if nn.dot(ll) == 0.0 {
        return Expect::Dark("light on the surface (N·L = 0)");
    }
    let n = shading::unit_or_zero(nn);
    let l = shading::unit_or_zero(ll);
    let v = shading::unit_or_zero(vv);
    let cos_nl = n.dot(l);
    if cos_nl <= -CONTRACT_MARGIN {
        return Expect::Dark("light below the surface (N·L < 0)");
    }
    if cos_nl < CONTRACT_MARGIN {
        return Expect::Free;
    }
    if vv == DVec3::ZERO {
        return Expect::NoSpecular("viewer at the point (V = 0)");
    }
    if nn.dot(vv) == 0.0 {
        return Expect::NoSpecular("viewer on the surface (N·V = 0)");
    }
    let cos_nv = n.dot(v);
    if cos_nv <= -CONTRACT_MARGIN {
        return Expect::NoSpecular("viewer below the surface (N·V < 0)");
    }
    if cos_nv < CONTRACT_MARGIN {
        return Expect::Free;
    }
    let c = 1.0 - shading::one_minus_cosine(case.shading_model(), n, l, v);
    if c <= -CONTRACT_MARGIN {
        return Expect::NoSpecular("model cosine c < 0");
    }
    if c >= CONTRACT_MARGIN && case.shininess == 0.0 && !case.is_normalized() {
        return Expect::FullSpecular;
    }
    Expect::Free
}

/// The contract's complaint about a stable output, if any.
fn contract_complaint(expect: Expect, [d, s]: [f32; 2]) -> Option<String> {
    match expect {
        Expect::Free => None,
        Expect::Dark(what) => (!(d == 0.0 && s == 0.0))
            .then(|| format!("{what}: expected (0, 0), got ({d:e}, {s:e})")),
        Expect::NoSpecular(what) => {
            (s != 0.0).then(|| format!("{what}: expected specular 0, got ({d:e}, {s:e})"))
        }
        // Bit equality: "exactly 1" is the point (1.0 has a single encoding).
        Expect::FullSpecular => (s.to_bits() != 1.0_f32.to_bits())
            .then(|| format!("n = 0 with c > 0: expected specular exactly 1, got ({d:e}, {s:e})")),
    }
}

/// One output as f64, its specular divided by `scale` (the normalization factor for the
/// stable form of a normalized case, else 1), or `None` when it is not finite.
fn scaled(out: [f32; 2], scale: f64) -> Option<[f64; 2]> {
    let (d, s) = (f64::from(out[0]), f64::from(out[1]));
    (d.is_finite() && s.is_finite()).then(|| [d, s / scale])
}

/// (abs error, rel error if the reference is large enough) of one scaled output.
fn errors(out: [f64; 2], reference: [f64; 2]) -> (f64, Option<f64>) {
    let spec_err = (out[1] - reference[1]).abs();
    let abs = (out[0] - reference[0]).abs().max(spec_err);
    let rel = (reference[1] > REL_FLOOR).then(|| spec_err / reference[1]);
    (abs, rel)
}

/// The f64 reference of one case, (diffuse, specular ÷ normalization factor), at its own
/// inputs and over its perturbed inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Reference {
    /// At the case's f32 inputs widened to f64.
    value: [f64; 2],
    /// The smallest diffuse and specular over the perturbed inputs (the unperturbed included).
    lo: [f64; 2],
    /// The largest, likewise.
    hi: [f64; 2],
}

impl Reference {
    fn include(&mut self, t: [f64; 2]) {
        for ((lo, hi), t) in self.lo.iter_mut().zip(&mut self.hi).zip(t) {
            *lo = lo.min(t);
            *hi = hi.max(t);
        }
    }

    /// How far the reference moves: the wider of the diffuse and the specular range.
    fn spread(&self) -> f64 {
        (self.hi[0] - self.lo[0]).max(self.hi[1] - self.lo[1])
    }

    fn ill_conditioned(&self) -> bool {
        self.spread() > TOLERANCE
    }

    /// Whether a scaled output lies within the range widened by [`TOLERANCE`].
    fn admits(&self, out: [f64; 2]) -> bool {
        (0..2).all(|k| out[k] >= self.lo[k] - TOLERANCE && out[k] <= self.hi[k] + TOLERANCE)
    }
}

/// What a case's stable specular output and reference are divided by: the normalization
/// factor for a normalized case, else 1.
fn lobe_factor(case: &StabilityCase) -> f64 {
    if case.is_normalized() {
        shading::normalization_factor(case.shading_model(), f64::from(case.shininess))
    } else {
        1.0
    }
}

/// [`shading::light_terms`] on a case's inputs: (diffuse, specular ÷ `factor`).
fn reference_value(case: &StabilityCase, factor: f64) -> [f64; 2] {
    let (normal, to_light, to_view) = case.vectors();
    let t = shading::light_terms(
        normal.as_dvec3(),
        to_light.as_dvec3(),
        to_view.as_dvec3(),
        case.shading_model(),
        f64::from(case.shininess),
        case.is_normalized(),
    );
    [t.diffuse, t.specular / factor]
}

/// The components of the unit vectors N̂, L̂ and V̂ (in that order) of a case.
type Units = [f64; 9];

/// The reference at one (perturbed) point, with what the search for its range needs.
struct Sample {
    /// (diffuse, specular ÷ normalization factor).
    terms: [f64; 2],
    /// N·L, N·V and x = 1 − c: the result is a monotonic function of each away from the
    /// cut-offs.
    geometry: [f64; 3],
    /// The vector d with x = ‖d‖²/2 that [`shading::one_minus_cosine`] forms: V + L − 2(N·L)N
    /// (Phong), N − H (Blinn-Phong).
    d: DVec3,
}

/// The body of [`shading::light_terms`] after its normalization, on unit vectors taken as
/// they are (a perturbed one is not renormalized).
fn sample(case: &StabilityCase, factor: f64, p: &Units) -> Sample {
    let model = case.shading_model();
    let [n, l, v] = [0, 3, 6].map(|k| DVec3::from_slice(&p[k..k + 3]));
    let (n_dot_l, n_dot_v) = (n.dot(l), n.dot(v));
    let x = shading::one_minus_cosine(model, n, l, v);
    // The same tests as `light_terms`, NaN included.
    let terms = if n_dot_l <= 0.0 || n_dot_l.is_nan() {
        [0.0, 0.0]
    } else if n_dot_v <= 0.0 {
        [n_dot_l, 0.0]
    } else {
        let spec = shading::lobe(model, x, f64::from(case.shininess), case.is_normalized());
        [n_dot_l, spec / factor]
    };
    let d = match model {
        Model::Phong => v + l - 2.0 * n_dot_l * n,
        Model::BlinnPhong => n - shading::unit_or_zero(l + v),
    };
    Sample {
        terms,
        geometry: [n_dot_l, n_dot_v, x],
        d,
    }
}

/// The Gauss-Newton step toward x = 0: the least-norm η with d + Jη = 0 (J's columns the
/// change of d per unit of each η component), or `None` when J vanishes.
fn toward_peak(d: DVec3, jacobian: &[DVec3; 9]) -> Option<[f64; 9]> {
    // J Jᵀ, lightly regularized so that a rank-deficient J (L̂ + V̂ = 0, zero components)
    // still gives the least-squares step.
    let mut m = glam::DMat3::ZERO;
    for c in jacobian {
        m += glam::DMat3::from_cols(*c * c.x, *c * c.y, *c * c.z);
    }
    let trace = m.x_axis.x + m.y_axis.y + m.z_axis.z;
    if !(trace > 0.0 && trace.is_finite()) {
        return None;
    }
    m += glam::DMat3::from_diagonal(DVec3::splat(1e-9 * trace));
    let det = m.determinant();
    if !(det.is_normal() && det > 0.0) {
        return None;
    }
    let w = m.inverse() * d;
    Some(jacobian.map(|c| -c.dot(w)))
}

/// The reference of a case and its range when each component of the unit vectors N̂, L̂ and V̂
/// (computed in f64 from the case's f32 inputs) may be multiplied by a factor in
/// [1 − [`PERTURBATION`], 1 + [`PERTURBATION`]], without renormalizing; the model and the
/// points sampled are described at [`analyze`].
fn reference(case: &StabilityCase) -> Reference {
    let factor = lobe_factor(case);
    let value = reference_value(case, factor);
    let (normal, to_light, to_view) = case.vectors();
    let mut base = [0.0; 9];
    for (k, v) in [normal, to_light, to_view].into_iter().enumerate() {
        base[3 * k..3 * k + 3].copy_from_slice(&shading::unit_or_zero(v.as_dvec3()).to_array());
    }
    let mut r = Reference {
        value,
        lo: value,
        hi: value,
    };
    let at = |eta: &[f64; 9]| {
        let mut p = base;
        for (x, e) in p.iter_mut().zip(eta) {
            *x *= 1.0 + e * PERTURBATION;
        }
        sample(case, factor, &p)
    };
    // slopes[q][j]: how geometry quantity q changes as η_j goes from −1 to 1; jacobian[j]:
    // half the change of d.
    let mut slopes = [[0.0; 9]; 3];
    let mut jacobian = [DVec3::ZERO; 9];
    for j in 0..9 {
        if base[j] == 0.0 {
            continue;
        }
        let mut eta = [0.0; 9];
        eta[j] = 1.0;
        let up = at(&eta);
        eta[j] = -1.0;
        let down = at(&eta);
        r.include(up.terms);
        r.include(down.terms);
        for ((slope, u), d) in slopes.iter_mut().zip(up.geometry).zip(down.geometry) {
            slope[j] = u - d;
        }
        jacobian[j] = 0.5 * (up.d - down.d);
    }
    for slope in &slopes {
        for direction in [1.0, -1.0] {
            let eta = slope.map(|g| if g < 0.0 { -direction } else { direction });
            r.include(at(&eta).terms);
        }
    }
    let d = sample(case, factor, &base).d;
    if let Some(step) = toward_peak(d, &jacobian) {
        let largest = step.iter().fold(0.0_f64, |m, e| m.max(e.abs()));
        if largest.is_finite() && largest > 0.0 {
            r.include(at(&step.map(|e| e.clamp(-1.0, 1.0))).terms);
            if largest > 1.0 {
                r.include(at(&step.map(|e| e / largest)).terms);
            }
        }
    }
    r
}

/// Analyzes one case into `p`.
fn analyze_case(
    p: &mut Partial,
    index: usize,
    case: &StabilityCase,
    kind: CaseKind,
    out: &StabilityOutput,
) {
    let Some(decade) = decade_index(case.shininess) else {
        p.violation(index, || {
            format!(
                "case {index}: shininess {} outside [0, 1e7]: not analyzed",
                case.shininess
            )
        });
        return;
    };
    let model = case.shading_model();
    let normalized = case.is_normalized();
    let factor = lobe_factor(case);
    let reference = reference(case);
    for (form, values, scale) in [
        (SpecForm::Stable, out.stable, factor),
        (SpecForm::NaivePow, out.naive, 1.0),
    ] {
        p.rows[row_index(model, form, decade)].add(scaled(values, scale), &reference);
    }
    if let Some(what) = contract_complaint(expectation(case), out.stable) {
        p.violation(index, || {
            format!(
                "case {index} ({kind:?}, {}, n = {:e}{}): {what}",
                model.name(),
                case.shininess,
                if normalized { ", normalized" } else { "" }
            )
        });
    }
}

/// Whether one form's specular output is non-increasing along a sweep (within
/// [`MONOTONIC_SLACK`], normalized cases divided by their factor, NaN never).
fn sweep_monotonic(set: &CaseSet, outputs: &[StabilityOutput], sweep: &Sweep, form: SpecForm) -> bool {
    if sweep.range.end > outputs.len().min(set.cases.len()) {
        return false;
    }
    let value = |i: usize| {
        let case = &set.cases[i];
        let raw = match form {
            SpecForm::Stable => outputs[i].stable[1],
            SpecForm::NaivePow => outputs[i].naive[1],
        };
        let v = f64::from(raw);
        if form == SpecForm::Stable {
            v / lobe_factor(case)
        } else {
            v
        }
    };
    let values: Vec<f64> = sweep.range.clone().map(value).collect();
    values.iter().all(|v| v.is_finite())
        && values.windows(2).all(|w| w[1] <= w[0] + MONOTONIC_SLACK)
}

/// Holds `outputs` (one per case of `set`, as the probe wrote them) against the f64 mirror.
///
/// The reference of each case is [`shading::light_terms`] in f64 on the case's f32 inputs
/// widened to f64. Its range is the same evaluation on unit vectors N̂, L̂, V̂ rounded in their
/// last bits: each component of the f64 unit vectors multiplied by a factor in
/// [1 − [`PERTURBATION`], 1 + [`PERTURBATION`]], not renormalized. That is what an f32
/// evaluation cannot avoid: its unit vectors are off in direction (the directions a relative
/// change of the f32 input components by up to [`PERTURBATION`] gives) and in length. The
/// length matters: it moves x = ‖a − b‖²/2 by x·(δa + δb), so c by up to 2^-22 at c ≈ 0, and
/// for Blinn-Phong it moves L̂ + V̂ along L̂, which turns H by up to 2^-22/|L̂ + V̂| when L and V
/// are nearly opposite; a change of the inputs alone, renormalized exactly, can do neither.
/// The range is sampled at up to 27 points, η ∈ [−1, 1]⁹ the factors' offsets in units of
/// [`PERTURBATION`]:
/// - the unit vectors themselves (η = 0);
/// - each of the 9 components moved up and down alone (η = ±eⱼ);
/// - the two opposite corners of the box along which each of N·L, N·V and x = 1 − c changes
///   most to first order (η = ± the signs of the changes each component caused alone);
/// - the Gauss-Newton step from η = 0 toward x = 0 (the lobe's peak), clamped into the box,
///   and the same step scaled into it: where H or R turns by more than its angle to N or V
///   under the perturbation, x is far from linear in η and the corners jump past its minimum.
///
/// Away from the contract's cut-offs the diffuse term is N·L and the specular a decreasing
/// function of x, so where they are smooth at this scale the corners are where they are
/// largest and smallest; at a cut-off the corners are what pushes the case furthest across
/// it. A zero component stays zero, as it does in f32 arithmetic. The shininess is not
/// perturbed: one ulp of n moves c^n by at most 2^-24 · max(n |ln c| c^n) ≈ 2.2e-8.
///
/// Besides the rows, the stable form must give exactly what the contract says wherever the
/// inputs decide it beyond rounding, ill-conditioned or not: L = 0, N = 0, N·L = 0 exactly or
/// N·L ≤ −[`CONTRACT_MARGIN`] → (0, 0); V = 0, N·V = 0 exactly, N·V ≤ −margin or c ≤ −margin
/// → specular 0; n = 0 with c ≥ margin (not normalized) → specular exactly 1. Each violation,
/// a shininess outside [0, 1e7] and a count of outputs that differs from the count of cases
/// are reported in [`StabilityReport::contract_violations`].
///
/// About 28 f64 evaluations per case, in parallel: about 2 s for [`stability_cases`]'s
/// 1 024 000 cases on 2 cores (opt-level 2).
#[must_use]
pub fn analyze(adapter: &str, set: &CaseSet, outputs: &[StabilityOutput]) -> StabilityReport {
    let total = set.cases.len().min(outputs.len());
    let kind = |i: usize| set.kinds.get(i).copied().unwrap_or(CaseKind::Random);
    let partial = (0..total)
        .into_par_iter()
        .fold(Partial::new, |mut p, i| {
            analyze_case(&mut p, i, &set.cases[i], kind(i), &outputs[i]);
            p
        })
        .reduce(Partial::new, Partial::merge);

    let mut monotonic = [true; ROWS];
    for sweep in &set.sweeps {
        let Some(decade) = decade_index(sweep.shininess) else {
            continue;
        };
        for form in SpecForm::PROBED {
            if !sweep_monotonic(set, outputs, sweep, form) {
                monotonic[row_index(sweep.model, form, decade)] = false;
            }
        }
    }

    let all = decades();
    let mut rows = Vec::with_capacity(ROWS);
    for form in SpecForm::PROBED {
        for model in Model::ALL {
            for (d, decade) in all.iter().enumerate() {
                let i = row_index(model, form, d);
                let acc = partial.rows[i];
                rows.push(Row {
                    model,
                    form,
                    decade: decade.clone(),
                    cases: acc.cases,
                    ill_conditioned: acc.ill_conditioned,
                    well_conditioned: acc.well_conditioned,
                    max_abs: acc.max_abs,
                    max_abs_all: acc.max_abs_all,
                    max_rel: acc.max_rel,
                    backward_errors: acc.backward_errors,
                    nan_inf: acc.nan_inf,
                    monotonic: monotonic[i],
                });
            }
        }
    }

    let mut contract_violations = Vec::new();
    if set.cases.len() != outputs.len() {
        contract_violations.push(format!(
            "{} cases but {} outputs: only the first {total} analyzed",
            set.cases.len(),
            outputs.len()
        ));
    }
    contract_violations.extend(partial.messages.into_iter().map(|(_, m)| m));
    if partial.violations > MAX_MESSAGES {
        contract_violations.push(format!(
            "… and {} more ({} in all)",
            partial.violations - MAX_MESSAGES,
            partial.violations
        ));
    }
    StabilityReport {
        adapter: adapter.to_owned(),
        rows,
        total_cases: total,
        contract_violations,
    }
}

/// Cases whose range [`worst_cases`] works out at once, worst first.
/// The seed of the probe's case set: fixed, so that every run checks the same cases.
pub const STABILITY_SEED: u64 = 0x5EED;

/// Runs the probe on `gpu` over the full case set and analyzes it against the f64 mirror.
///
/// # Errors
/// [`StabilityPassError`] when the GPU work fails.
pub fn run_stability(gpu: &GpuContext) -> Result<StabilityReport, StabilityPassError> {
    let set = stability_cases(STABILITY_SEED);
    let outputs = StabilityPass::new(gpu).run(gpu, &set.cases)?;
    Ok(analyze(&gpu.adapter_summary(), &set, &outputs))
}

const WORST_BATCH: usize = 4096;

/// The `k` well-conditioned cases on which the stable form strays furthest from the
/// reference (abs error as in [`Row::max_abs`]), worst first, one line each: index, kind,
/// model, shininess, the f32 inputs as stored, the output, the reference and its range under
/// the perturbations of [`analyze`], and the error; for diagnostics. Cases with a NaN/Inf
/// output or a shininess outside [0, 1e7] are left out (the report counts them); fewer than
/// `k` lines come back when there are not as many well-conditioned cases.
#[must_use]
pub fn worst_cases(set: &CaseSet, outputs: &[StabilityOutput], k: usize) -> Vec<String> {
    if k == 0 {
        return Vec::new();
    }
    let total = set.cases.len().min(outputs.len());
    // Rank by the error against the unperturbed reference (one evaluation per case), then work
    // out the range, batch by batch, only until k well-conditioned cases are found: the worst
    // errors are mostly on ill-conditioned cases, but there are few of those.
    let mut ranked: Vec<(f64, usize)> = (0..total)
        .into_par_iter()
        .filter_map(|i| {
            let case = &set.cases[i];
            decade_index(case.shininess)?;
            let factor = lobe_factor(case);
            let out = scaled(outputs[i].stable, factor)?;
            Some((errors(out, reference_value(case, factor)).0, i))
        })
        .collect();
    ranked.par_sort_unstable_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    let mut lines = Vec::with_capacity(k);
    for batch in ranked.chunks(WORST_BATCH) {
        let references: Vec<Reference> = batch
            .par_iter()
            .map(|&(_, i)| reference(&set.cases[i]))
            .collect();
        for (&(err, i), r) in batch.iter().zip(&references) {
            if r.ill_conditioned() {
                continue;
            }
            let kind = set.kinds.get(i).copied().unwrap_or(CaseKind::Random);
            lines.push(describe_case(i, kind, &set.cases[i], &outputs[i], r, err));
            if lines.len() == k {
                return lines;
            }
        }
    }
    lines
}

/// One line of [`worst_cases`].
fn describe_case(
    index: usize,
    kind: CaseKind,
    case: &StabilityCase,
    out: &StabilityOutput,
    r: &Reference,
    err: f64,
) -> String {
    let factor = lobe_factor(case);
    let divided = if case.is_normalized() {
        format!(" (specular ÷ normalization factor {factor:e})")
    } else {
        String::new()
    };
    let xyz = |v: &[f32; 4]| [v[0], v[1], v[2]];
    format!(
        "case {index} ({kind:?}, {}, n = {:e}{}): N = {:?}, L = {:?}, V = {:?}; stable \
         ({:e}, {:e}), reference ({:e}, {:e}){divided}, reference range diffuse [{:e}, {:e}] \
         specular [{:e}, {:e}]; abs err {err:.3e}",
        case.shading_model().name(),
        case.shininess,
        if case.is_normalized() {
            ", normalized"
        } else {
            ""
        },
        xyz(&case.normal),
        xyz(&case.to_light),
        xyz(&case.to_view),
        out.stable[0],
        f64::from(out.stable[1]) / factor,
        r.value[0],
        r.value[1],
        r.lo[0],
        r.hi[0],
        r.lo[1],
        r.hi[1],
    )
}

// ---------------------------------------------------------------------------------------------
// The case set.
// ---------------------------------------------------------------------------------------------

/// splitmix64 (Steele, Lea and Flood): tiny, fast and good enough to scatter test inputs.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        let mut rng = Self(seed);
        // One step so that nearby seeds start far apart.
        rng.next_u64();
        rng
    }

    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in (0, 1].
    fn unit_open(&mut self) -> f64 {
        1.0 - self.unit()
    }

    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    fn below(&mut self, n: usize) -> usize {
        (self.unit() * n as f64) as usize % n.max(1)
    }

    /// Log-uniform in [lo, hi], both positive.
    fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + self.unit() * (hi.ln() - lo.ln())).exp()
    }

    /// Uniform on the unit sphere.
    fn sphere(&mut self) -> DVec3 {
        let z = 2.0 * self.unit() - 1.0;
        let phi = TAU * self.unit();
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * phi.cos(), z, r * phi.sin())
    }

    /// Uniform on the upper (+y) hemisphere.
    fn hemisphere(&mut self) -> DVec3 {
        let d = self.sphere();
        DVec3::new(d.x, d.y.abs(), d.z)
    }

    /// A unit vector perpendicular to the unit vector `a`, uniform around it.
    fn perpendicular(&mut self, a: DVec3) -> DVec3 {
        let (p, q) = a.any_orthonormal_pair();
        let b = TAU * self.unit();
        p * b.cos() + q * b.sin()
    }

    /// A uniformly random rotation (Shoemake's method).
    fn rotation(&mut self) -> DQuat {
        let (u1, u2, u3) = (self.unit(), TAU * self.unit(), TAU * self.unit());
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        DQuat::from_xyzw(a * u2.sin(), a * u2.cos(), b * u3.sin(), b * u3.cos()).normalize()
    }
}

/// The shading parameters of a case.
#[derive(Clone, Copy, Debug)]
struct Lobe {
    model: Model,
    shininess: f32,
    normalized: bool,
}

/// A configuration in the local frame, where the unit normal is +y.
#[derive(Clone, Copy, Debug)]
struct Local {
    l: DVec3,
    v: DVec3,
}

/// How a local configuration is placed: the frame's rotation and the lengths of N, L and V.
#[derive(Clone, Copy, Debug)]
struct Place {
    rotation: DQuat,
    normal: f64,
    light: f64,
    view: f64,
}

impl Place {
    const UNIT: Self = Self {
        rotation: DQuat::IDENTITY,
        normal: 1.0,
        light: 1.0,
        view: 1.0,
    };

    fn with_lengths(self, light: f64, view: f64) -> Self {
        Self {
            light,
            view,
            ..self
        }
    }
}

/// The largest relevant angle of a model: α up to 180° (Phong), θh up to 90° (Blinn-Phong).
fn max_angle(model: Model) -> f64 {
    match model {
        Model::Phong => PI,
        Model::BlinnPhong => FRAC_PI_2,
    }
}

/// Phong: L with cos(incidence) `cos_i`, V at angle `alpha` from R = reflect(−L, N).
fn phong_at(rng: &mut Rng, alpha: f64, cos_i: f64) -> Local {
    let sin_i = (1.0 - cos_i * cos_i).max(0.0).sqrt();
    let l = DVec3::new(sin_i, cos_i, 0.0);
    let r = DVec3::new(-sin_i, cos_i, 0.0);
    let v = r * alpha.cos() + rng.perpendicular(r) * alpha.sin();
    Local { l, v }
}

/// Blinn-Phong: H at angle `theta` from N, L at angle acos(`cos_psi`) from H, V = L mirrored
/// about H (V = 2(H·L)H − L), so that the half vector of L and V is H.
fn blinn_at(rng: &mut Rng, theta: f64, cos_psi: f64) -> Local {
    let h = DVec3::new(theta.sin(), theta.cos(), 0.0);
    let sin_psi = (1.0 - cos_psi * cos_psi).max(0.0).sqrt();
    let l = h * cos_psi + rng.perpendicular(h) * sin_psi;
    let v = 2.0 * h.dot(l) * h - l;
    Local { l, v }
}

/// The model's construction at `angle` with L (Phong) or the L–H angle (Blinn-Phong) random.
fn at_angle(rng: &mut Rng, model: Model, angle: f64) -> Local {
    let c = rng.unit_open();
    match model {
        Model::Phong => phong_at(rng, angle, c),
        Model::BlinnPhong => blinn_at(rng, angle, c),
    }
}

/// The angle to a configuration's reflected direction at which the lobe has fallen to about
/// e^(−1/2): sqrt(1/n), capped at the model's largest angle.
fn lobe_width(model: Model, shininess: f32) -> f64 {
    if shininess > 0.0 {
        (1.0 / f64::from(shininess)).sqrt().min(max_angle(model))
    } else {
        max_angle(model)
    }
}

/// Applies a signed permutation of the axes: exact in f32, so exact zeros stay exact.
fn permute(v: Vec3, perm: [usize; 3], signs: [f32; 3]) -> Vec3 {
    let a = v.to_array();
    Vec3::new(
        a[perm[0]] * signs[0],
        a[perm[1]] * signs[1],
        a[perm[2]] * signs[2],
    )
}

/// A random signed permutation of the axes.
fn random_axes(rng: &mut Rng) -> ([usize; 3], [f32; 3]) {
    const PERMS: [[usize; 3]; 6] = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let perm = PERMS[rng.below(6)];
    let mut signs = [1.0; 3];
    for s in &mut signs {
        if rng.chance(0.5) {
            *s = -1.0;
        }
    }
    (perm, signs)
}

/// Collects the cases of one model × decade.
struct Chunk {
    cases: Vec<StabilityCase>,
    kinds: Vec<CaseKind>,
    sweeps: Vec<Sweep>,
}

impl Chunk {
    fn push(&mut self, kind: CaseKind, lobe: Lobe, normal: Vec3, light: Vec3, view: Vec3) {
        self.cases.push(StabilityCase::new(
            normal,
            light,
            view,
            lobe.model,
            lobe.shininess,
            lobe.normalized,
        ));
        self.kinds.push(kind);
    }

    /// Places a local configuration and rounds it to f32.
    fn place(&mut self, kind: CaseKind, lobe: Lobe, local: Local, place: Place) {
        let q = place.rotation;
        self.push(
            kind,
            lobe,
            (q * (DVec3::Y * place.normal)).as_vec3(),
            (q * (local.l * place.light)).as_vec3(),
            (q * (local.v * place.view)).as_vec3(),
        );
    }
}

/// The angles the edge battery tries: near 0, in units of the lobe width, and the edges of the
/// model's range.
fn edge_angles(model: Model, shininess: f32) -> Vec<f64> {
    let mut out = vec![0.0, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1];
    if shininess > 0.0 {
        let w = (1.0 / f64::from(shininess)).sqrt();
        for k in [0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0] {
            if k * w < max_angle(model) {
                out.push(k * w);
            }
        }
    }
    out.extend([FRAC_PI_4, FRAC_PI_2 - 1e-6, FRAC_PI_2, FRAC_PI_2 + 1e-6, PI]);
    out
}

/// Each edge angle in [`EDGE_REPS`] frames: one axis-aligned at unit lengths, the others
/// rotated, with L or V scaled to 1e-6 or 1e6, and N to a random length.
fn edge_battery(rng: &mut Rng, chunk: &mut Chunk, lobe: Lobe) {
    for angle in edge_angles(lobe.model, lobe.shininess) {
        for rep in 0..EDGE_REPS {
            let local = at_angle(rng, lobe.model, angle);
            let mut place = Place::UNIT;
            if rep > 0 {
                place.rotation = rng.rotation();
            }
            match rep {
                1 => place.light = 1e-6,
                2 => place.light = 1e6,
                3 => place.view = 1e-6,
                4 => place.view = 1e6,
                5 => place.normal = rng.log_uniform(1e-3, 1e3),
                _ => {}
            }
            let lobe = Lobe {
                normalized: rng.chance(NORMALIZED_SHARE),
                ..lobe
            };
            chunk.place(CaseKind::AngleEdge, lobe, local, place);
        }
    }
}

/// The contract's special cases, in rotated frames, plus exact ones in axis-permuted frames.
fn degenerate_battery(rng: &mut Rng, chunk: &mut Chunk, lobe: Lobe) {
    const KIND: CaseKind = CaseKind::Degenerate;
    let grazing = (89.999_f64).to_radians();
    let width = lobe_width(lobe.model, lobe.shininess);
    for _ in 0..3 {
        let lobe = Lobe {
            normalized: rng.chance(NORMALIZED_SHARE),
            ..lobe
        };
        let place = Place {
            rotation: rng.rotation(),
            ..Place::UNIT
        };
        let up = |rng: &mut Rng| rng.hemisphere();
        let tilted = |angle: f64, rng: &mut Rng| {
            let t = rng.perpendicular(DVec3::Y);
            DVec3::Y * angle.cos() + t * angle.sin()
        };
        let mut locals = vec![
            // L = 0, N = 0 (placed with a zero normal below) and V = 0.
            Local {
                l: DVec3::ZERO,
                v: up(rng),
            },
            Local {
                l: up(rng),
                v: up(rng),
            },
            Local {
                l: up(rng),
                v: DVec3::ZERO,
            },
        ];
        // Light below the surface, barely to straight below, viewer anywhere above.
        for a in [FRAC_PI_2 + 1e-6, FRAC_PI_2 + 1e-3, 2.0 * PI / 3.0, PI] {
            locals.push(Local {
                l: tilted(a, rng),
                v: up(rng),
            });
        }
        // Light grazing at 89.999°: viewer in the mirror direction (α = 0, or H = N) and
        // anywhere above.
        locals.push(match lobe.model {
            Model::Phong => phong_at(rng, 0.0, grazing.cos()),
            Model::BlinnPhong => blinn_at(rng, 0.0, grazing.cos()),
        });
        locals.push(Local {
            l: tilted(grazing, rng),
            v: up(rng),
        });
        // Viewer below the surface, barely to straight below.
        for a in [FRAC_PI_2 + 1e-6, 100f64.to_radians(), PI] {
            locals.push(Local {
                l: up(rng),
                v: tilted(a, rng),
            });
        }
        // L = −V, light above and light below.
        let l = up(rng);
        locals.push(Local { l, v: -l });
        locals.push(Local { l: -l, v: l });
        for (i, local) in locals.into_iter().enumerate() {
            let place = if i == 1 {
                Place {
                    normal: 0.0,
                    ..place
                }
            } else {
                place
            };
            chunk.place(KIND, lobe, local, place);
        }
        // Extreme lengths of L and V (and N), at the lobe's width.
        let angle = width.min(0.1);
        for (light, view) in [(1e-6, 1e6), (1e6, 1e-6), (1e-6, 1e-6), (1e6, 1e6)] {
            let local = at_angle(rng, lobe.model, angle);
            chunk.place(KIND, lobe, local, place.with_lengths(light, view));
        }
        for normal in [1e-6, 1e6] {
            let local = at_angle(rng, lobe.model, angle);
            chunk.place(KIND, lobe, local, Place { normal, ..place });
        }
    }
    exact_surface_cases(rng, chunk, lobe);
}

/// Light, then viewer, exactly in the tangent plane, built so that N·L (N·V) is exactly 0 in
/// f32 and in f64 even after normalization: N on an axis with L free of that axis, or
/// N ∝ (1, 1, 0) with L ∝ (−1, 1, c), in a randomly signed and permuted frame.
fn exact_surface_cases(rng: &mut Rng, chunk: &mut Chunk, lobe: Lobe) {
    for diagonal in [false, true] {
        for viewer in [false, true] {
            let (perm, signs) = random_axes(rng);
            let k = rng.log_uniform(0.1, 10.0) as f32;
            let j = rng.log_uniform(0.1, 10.0) as f32;
            let c = rng.unit() as f32 * 2.0 - 1.0;
            let (normal, in_plane, above) = if diagonal {
                let a = rng.unit() as f32;
                (
                    Vec3::new(k, k, 0.0),
                    Vec3::new(-j, j, c * j),
                    Vec3::new(0.5 + a, 0.5 - a * 0.5, c),
                )
            } else {
                let a = rng.hemisphere().as_vec3();
                (Vec3::new(0.0, k, 0.0), Vec3::new(j, 0.0, c * j), a)
            };
            let (light, view) = if viewer {
                (above, in_plane)
            } else {
                (in_plane, above)
            };
            chunk.push(
                CaseKind::Degenerate,
                lobe,
                permute(normal, perm, signs),
                permute(light, perm, signs),
                permute(view, perm, signs),
            );
        }
    }
}

/// A random shininess in the decade, log-uniform ((0, 1e-7] draws from [1e-12, 1e-7]).
fn random_shininess(rng: &mut Rng, decade: &Decade) -> f32 {
    let n = if decade.hi == 0.0 {
        0.0
    } else if decade.lo == 0.0 {
        rng.log_uniform(1e-12, decade.hi) as f32
    } else {
        rng.log_uniform(decade.lo, decade.hi) as f32
    };
    if decade.contains(n) {
        n
    } else {
        decade.representative()
    }
}

/// Random cases: 40 % in or near the lobe, 30 % L and V on the upper hemisphere, 30 % on the
/// full sphere; 1 in 8 in the axis frame, the rest rotated; random lengths.
fn random_cases(rng: &mut Rng, chunk: &mut Chunk, model: Model, decade: &Decade, count: usize) {
    for _ in 0..count {
        let shininess = if rng.chance(0.25) {
            decade.representative()
        } else {
            random_shininess(rng, decade)
        };
        let lobe = Lobe {
            model,
            shininess,
            normalized: rng.chance(NORMALIZED_SHARE),
        };
        let u = rng.unit();
        let local = if u < 0.4 {
            let reach = (4.0 * lobe_width(model, shininess)).min(max_angle(model));
            let angle = reach * rng.unit();
            at_angle(rng, model, angle)
        } else if u < 0.7 {
            Local {
                l: rng.hemisphere(),
                v: rng.hemisphere(),
            }
        } else {
            Local {
                l: rng.sphere(),
                v: rng.sphere(),
            }
        };
        let rotation = if rng.chance(0.125) {
            DQuat::IDENTITY
        } else {
            rng.rotation()
        };
        let place = Place {
            rotation,
            normal: rng.log_uniform(0.1, 10.0),
            light: rng.log_uniform(1e-3, 1e3),
            view: rng.log_uniform(1e-3, 1e3),
        };
        chunk.place(CaseKind::Random, lobe, local, place);
    }
}

/// One sweep of [`SWEEP_LEN`] cases, angle = max · t³ for t uniform in [0, 1].
///
/// The cases are built in f32 so that the angle grows in the rounded inputs too: N = +y (in a
/// signed, permuted frame); Phong: L = (−a, b, 0), so that R = (a, b, 0) exactly, and V = R +
/// s·z with s = |R| tan α (past 90°, V = −R + s·z with s = |R| tan(180° − α)); Blinn-Phong:
/// L = (−a, b, −s) and V = (a, b, −s) with s = b tan θh, whose half vector ∝ (0, b, −s) lies
/// at θh from N and is found without rounding (the x components cancel exactly).
fn sweep(
    chunk: &mut Chunk,
    model: Model,
    shininess: f32,
    which: usize,
    axes: ([usize; 3], [f32; 3]),
) {
    let start = chunk.cases.len();
    let lobe = Lobe {
        model,
        shininess,
        normalized: false,
    };
    let (perm, signs) = axes;
    let normal = Vec3::Y;
    // Incidence 30° and 70° for Phong; L–V half-angles atan(0.5) and atan(2) for Blinn-Phong.
    let incidence = [30f64, 70.0][which % 2].to_radians();
    let (a, b) = match model {
        Model::Phong => (incidence.sin() as f32, incidence.cos() as f32),
        Model::BlinnPhong => ([0.5, 2.0][which % 2], 1.0),
    };
    let r = f64::from(a).hypot(f64::from(b));
    for i in 0..SWEEP_LEN {
        let t = i as f64 / (SWEEP_LEN - 1) as f64;
        let angle = max_angle(model) * t * t * t;
        let (light, view) = match model {
            Model::Phong => {
                let light = Vec3::new(-a, b, 0.0);
                let view = if angle < FRAC_PI_2 {
                    Vec3::new(a, b, (r * angle.tan()) as f32)
                } else {
                    Vec3::new(-a, -b, (r * (PI - angle).tan()) as f32)
                };
                (light, view)
            }
            Model::BlinnPhong => {
                if angle < FRAC_PI_2 {
                    let s = (f64::from(b) * angle.tan()) as f32;
                    (Vec3::new(-a, b, -s), Vec3::new(a, b, -s))
                } else {
                    (Vec3::new(-a, 0.0, -1.0), Vec3::new(a, 0.0, -1.0))
                }
            }
        };
        chunk.push(
            CaseKind::Sweep,
            lobe,
            permute(normal, perm, signs),
            permute(light, perm, signs),
            permute(view, perm, signs),
        );
    }
    chunk.sweeps.push(Sweep {
        model,
        shininess,
        range: start..chunk.cases.len(),
    });
}

/// The cases of one model × decade.
fn build_chunk(seed: u64, model: Model, index: usize, decade: &Decade) -> Chunk {
    let stream = (index as u64 + 1) * 2 + u64::from(model.gpu_id());
    let mut rng = Rng::new(seed ^ stream.wrapping_mul(0xD1B5_4A32_D192_ED03));
    let mut chunk = Chunk {
        cases: Vec::with_capacity(CASES_PER_ROW),
        kinds: Vec::with_capacity(CASES_PER_ROW),
        sweeps: Vec::new(),
    };
    let mut values = vec![decade.representative()];
    if decade.hi > 0.0 {
        if decade.lo == 0.0 {
            values.extend([f32::MIN_POSITIVE, 1e-20]);
        }
        while values.len() < BATTERY_VALUES + 1 {
            values.push(random_shininess(&mut rng, decade));
        }
    }
    for &shininess in &values {
        let lobe = Lobe {
            model,
            shininess,
            normalized: false,
        };
        edge_battery(&mut rng, &mut chunk, lobe);
        degenerate_battery(&mut rng, &mut chunk, lobe);
    }
    let rest = CASES_PER_ROW.saturating_sub(chunk.cases.len() + SWEEPS_PER_ROW * SWEEP_LEN);
    random_cases(&mut rng, &mut chunk, model, decade, rest);
    for which in 0..SWEEPS_PER_ROW {
        let axes = if which == 0 {
            ([0, 1, 2], [1.0; 3])
        } else {
            random_axes(&mut rng)
        };
        sweep(&mut chunk, model, decade.representative(), which, axes);
    }
    chunk
}

/// The probe's inputs, deterministic given `seed`: for each model and each of the 16 shininess
/// buckets of [`decades`], 32 000 cases (1 024 000 in all):
/// - the edge battery ([`CaseKind::AngleEdge`]) and the degenerate battery
///   ([`CaseKind::Degenerate`]) for the bucket's upper bound (0, 1e-7, 1e-6 … 1e7 exactly), 7
///   random log-uniform values inside it, and for "(0, 1e-7]" also `f32::MIN_POSITIVE` and 1e-20;
/// - random cases ([`CaseKind::Random`]), a quarter at the bucket's upper bound, the rest at
///   fresh log-uniform values inside it;
/// - two sweeps ([`Sweep`]) of 2000 cases at the bucket's upper bound.
///
/// About 5 % of the non-sweep cases ask for the normalized lobe. Generated per model × bucket in
/// parallel from independent splitmix64 streams, then concatenated in order.
#[must_use]
pub fn stability_cases(seed: u64) -> CaseSet {
    let all = decades();
    let jobs: Vec<(Model, usize)> = Model::ALL
        .iter()
        .flat_map(|&m| (0..all.len()).map(move |d| (m, d)))
        .collect();
    let chunks: Vec<Chunk> = jobs
        .par_iter()
        .map(|&(model, d)| build_chunk(seed, model, d, &all[d]))
        .collect();
    let mut set = CaseSet::default();
    for chunk in chunks {
        let offset = set.cases.len();
        set.cases.extend(chunk.cases);
        set.kinds.extend(chunk.kinds);
        set.sweeps.extend(chunk.sweeps.into_iter().map(|s| Sweep {
            range: s.range.start + offset..s.range.end + offset,
            ..s
        }));
    }
    set
}

#[cfg(test)]
mod tests {
    use std::sync::OnceLock;
    use std::time::Instant;

    use super::*;

    const SEED: u64 = 0x5EED;

    // One case set and its CPU outputs for all tests: building them twice would double the time.
    fn fixture() -> &'static (CaseSet, Vec<StabilityOutput>) {
        static FIXTURE: OnceLock<(CaseSet, Vec<StabilityOutput>)> = OnceLock::new();
        FIXTURE.get_or_init(|| {
            let t = Instant::now();
            let set = stability_cases(SEED);
            eprintln!("stability_cases: {:?}", t.elapsed());
            let t = Instant::now();
            let outputs = cpu_twin_outputs(&set.cases);
            eprintln!("cpu_twin_outputs: {:?}", t.elapsed());
            (set, outputs)
        })
    }

    fn row<'a>(report: &'a StabilityReport, model: Model, form: SpecForm, label: &str) -> &'a Row {
        report
            .rows
            .iter()
            .find(|r| r.model == model && r.form == form && r.decade.label == label)
            .expect("row exists")
    }

    #[test]
    fn layouts_match_the_wgsl_structs() {
        assert_eq!(std::mem::size_of::<StabilityCase>(), 64);
        assert_eq!(std::mem::align_of::<StabilityCase>(), 4);
        assert_eq!(std::mem::offset_of!(StabilityCase, to_light), 16);
        assert_eq!(std::mem::offset_of!(StabilityCase, shininess), 48);
        assert_eq!(std::mem::size_of::<StabilityOutput>(), 16);
    }

    #[test]
    fn decades_cover_zero_to_1e7() {
        let all = decades();
        assert_eq!(all.len(), 16);
        assert_eq!(all[2].label, "(1e-7, 1e-6]");
        assert_eq!(all[15].label, "(1e6, 1e7]");
        for (n, want) in [
            (0.0, 0),
            (f32::MIN_POSITIVE, 1),
            (1e-7, 1),
            (1.01e-7, 2),
            (1.0, 8),
            (1.000_001, 9),
            (1e7, 15),
        ] {
            assert_eq!(decade_index(n), Some(want), "{n:e}");
            assert!(all[want].contains(n));
        }
        for bad in [-1e-9, 1.000_001e7, f32::NAN, f32::INFINITY] {
            assert_eq!(decade_index(bad), None, "{bad}");
        }
    }

    #[test]
    fn case_set_is_large_deterministic_and_covers_every_bucket() {
        let (set, _) = fixture();
        assert!(set.cases.len() >= MIN_CASES, "{}", set.cases.len());
        assert_eq!(set.kinds.len(), set.cases.len());
        let again = stability_cases(SEED);
        assert!(again.cases == set.cases && again.sweeps == set.sweeps);
        assert_ne!(stability_cases(SEED + 1).cases[..100], set.cases[..100]);

        let mut seen = [[0usize; 16]; 2];
        for case in &set.cases {
            let d = decade_index(case.shininess).expect("valid shininess");
            seen[case.model as usize][d] += 1;
            assert!(case.model <= 1);
        }
        assert!(seen.iter().flatten().all(|&n| n >= 30_000), "{seen:?}");
        for model in Model::ALL {
            for (d, decade) in decades().iter().enumerate() {
                let sweeps: Vec<_> = set
                    .sweeps
                    .iter()
                    .filter(|s| s.model == model && decade_index(s.shininess) == Some(d))
                    .collect();
                assert_eq!(sweeps.len(), SWEEPS_PER_ROW, "{model:?} {}", decade.label);
                assert!(sweeps.iter().all(|s| s.range.len() == SWEEP_LEN));
            }
        }
        for kind in [
            CaseKind::Random,
            CaseKind::AngleEdge,
            CaseKind::Degenerate,
            CaseKind::Sweep,
        ] {
            assert!(set.kinds.contains(&kind), "{kind:?}");
        }
        let normalized = set.cases.iter().filter(|c| c.is_normalized()).count();
        let share = normalized as f64 / set.cases.len() as f64;
        assert!((0.03..0.07).contains(&share), "{share}");
    }

    fn twin_report() -> &'static StabilityReport {
        static REPORT: OnceLock<StabilityReport> = OnceLock::new();
        REPORT.get_or_init(|| {
            let (set, outputs) = fixture();
            let t = Instant::now();
            let report = analyze("CPU twin", set, outputs);
            eprintln!("analyze: {:?}", t.elapsed());
            println!("{}", report.to_table());
            report
        })
    }

    // The acceptance test: the twin of the WGSL passes, ill-conditioned cases held to the
    // reference's range rather than to its value.
    #[test]
    fn cpu_twin_passes() {
        let report = twin_report();
        assert!(report.passed(), "{}", report.to_table());
        for r in report.rows.iter().filter(|r| r.form == SpecForm::Stable) {
            assert!(r.max_abs <= TOLERANCE && r.backward_errors == 0, "{r:?}");
        }
    }

    // The exemption must stay narrow: were many cases ill-conditioned, the gate would say
    // little. Today 0.34 % are, at most 4.6 % of a row (Blinn-Phong at n > 1e6).
    #[test]
    fn ill_conditioned_cases_are_few() {
        let report = twin_report();
        let ill = report.ill_conditioned();
        assert!(ill > 0 && ill * 100 < report.total_cases, "{ill}");
        for r in report.rows.iter().filter(|r| r.form == SpecForm::Stable) {
            assert!(r.ill_conditioned * 10 < r.cases, "{r:?}");
        }
    }

    // The range's sampling starts from the very value `light_terms` gives.
    #[test]
    fn unperturbed_sample_is_the_reference() {
        let (set, _) = fixture();
        let mismatch = set.cases.par_iter().position_any(|case| {
            let factor = lobe_factor(case);
            let (normal, to_light, to_view) = case.vectors();
            let mut base = [0.0; 9];
            for (k, v) in [normal, to_light, to_view].into_iter().enumerate() {
                base[3 * k..3 * k + 3]
                    .copy_from_slice(&shading::unit_or_zero(v.as_dvec3()).to_array());
            }
            let want = reference_value(case, factor);
            let got = sample(case, factor, &base).terms;
            got[0].to_bits() != want[0].to_bits() || got[1].to_bits() != want[1].to_bits()
        });
        assert_eq!(mismatch, None);
    }

    // L and V in the plane of N at `deg` from it on opposite sides, in the axis frame and
    // rotated: H = N, but |L̂ + V̂| = 2 cos(deg).
    fn opposite_cases(deg: f64, model: Model, shininess: f32) -> Vec<StabilityCase> {
        let a = deg.to_radians();
        let (l, v) = (
            DVec3::new(a.sin(), a.cos(), 0.0),
            DVec3::new(-a.sin(), a.cos(), 0.0),
        );
        let q = DQuat::from_euler(glam::EulerRot::XYZ, 0.3, -1.1, 2.0);
        [DQuat::IDENTITY, q]
            .map(|q| {
                StabilityCase::new(
                    (q * DVec3::Y).as_vec3(),
                    (q * l).as_vec3(),
                    (q * v).as_vec3(),
                    model,
                    shininess,
                    false,
                )
            })
            .to_vec()
    }

    #[test]
    fn grazing_opposite_blinn_phong_is_ill_conditioned() {
        let ill = opposite_cases(89.999, Model::BlinnPhong, 1e5);
        let fine = opposite_cases(45.0, Model::BlinnPhong, 1e5);
        for case in &ill {
            let r = reference(case);
            assert!(r.ill_conditioned(), "{case:?}: {r:?}");
            // The reference at the inputs is near the peak, yet a 2-ulp change turns H far
            // enough to lose much of the lobe.
            assert!(r.hi[1] > 0.99 && r.lo[1] < 0.9, "{r:?}");
        }
        for case in &fine {
            let r = reference(case);
            assert!(!r.ill_conditioned() && r.spread() < 1e-6, "{case:?}: {r:?}");
        }

        let mut set = CaseSet::default();
        set.cases.extend(ill.iter().chain(&fine));
        set.kinds = vec![CaseKind::Degenerate; set.cases.len()];
        let outputs = cpu_twin_outputs(&set.cases);
        let report = analyze("test", &set, &outputs);
        let r = row(&report, Model::BlinnPhong, SpecForm::Stable, "(1e4, 1e5]");
        assert_eq!(
            (r.cases, r.ill_conditioned, r.well_conditioned),
            (4, 2, 2),
            "{r:?}"
        );
        // The twin is held to the range on the ill-conditioned pair and to the tolerance on
        // the others.
        assert_eq!(r.backward_errors, 0, "{r:?}");
        assert!(r.max_abs <= TOLERANCE, "{r:?}");
    }

    #[test]
    fn a_wrong_output_on_a_well_conditioned_case_fails() {
        let (set, outputs) = fixture();
        let (mut set, mut outputs) = (set.clone(), outputs.clone());
        let i = set
            .kinds
            .iter()
            .position(|&k| k == CaseKind::Random)
            .expect("random case");
        // Phong, n = 8, light at 30° incidence, viewer 20° from the mirror direction:
        // cos^8 20° ≈ 0.61.
        let (a, alpha) = (30f64.to_radians(), 20f64.to_radians());
        let l = DVec3::new(a.sin(), a.cos(), 0.0);
        let r = DVec3::new(-a.sin(), a.cos(), 0.0);
        let v = r * alpha.cos() + DVec3::Z * alpha.sin();
        let case = StabilityCase::new(Vec3::Y, l.as_vec3(), v.as_vec3(), Model::Phong, 8.0, false);
        assert!(!reference(&case).ill_conditioned());
        set.cases[i] = case;
        let mut out = cpu_twin_outputs(&[case])[0];
        out.stable[1] += 0.01;
        outputs[i] = out;

        let report = analyze("CPU twin", &set, &outputs);
        assert!(!report.passed());
        let r = row(&report, Model::Phong, SpecForm::Stable, "(1e0, 1e1]");
        assert!(r.max_abs > 0.009 && r.backward_errors == 1, "{r:?}");
        assert!(report.to_table().contains("FAIL"));
        let worst = worst_cases(&set, &outputs, 1);
        assert!(worst[0].starts_with(&format!("case {i} ")), "{worst:?}");
    }

    #[test]
    fn worst_cases_are_well_conditioned_and_ranked() {
        let (set, outputs) = fixture();
        let lines = worst_cases(set, outputs, 5);
        assert_eq!(lines.len(), 5);
        let errs: Vec<f64> = lines
            .iter()
            .map(|l| {
                assert!(
                    l.starts_with("case ") && l.contains("reference range"),
                    "{l}"
                );
                l.rsplit("abs err ")
                    .next()
                    .expect("error")
                    .parse()
                    .expect("a number")
            })
            .collect();
        assert!(errs.windows(2).all(|w| w[0] >= w[1]), "{errs:?}");
        assert!(errs[0] <= TOLERANCE && errs[0] > 0.0, "{lines:?}");
        assert!(worst_cases(set, outputs, 0).is_empty());
    }

    #[test]
    fn cpu_twin_keeps_the_contract_without_nan_and_monotonic() {
        let report = twin_report();
        assert!(report.total_cases >= MIN_CASES);
        assert!(
            report.contract_violations.is_empty(),
            "{:?}",
            report.contract_violations
        );
        for r in report.rows.iter().filter(|r| r.form == SpecForm::Stable) {
            assert!(
                r.cases > 0 && r.well_conditioned > 0 && r.nan_inf == 0 && r.monotonic,
                "{r:?}"
            );
        }
    }

    #[test]
    fn naive_form_shows_the_gain() {
        let report = twin_report();
        for model in Model::ALL {
            for label in ["(1e5, 1e6]", "(1e6, 1e7]"] {
                let naive = row(report, model, SpecForm::NaivePow, label);
                assert!(
                    naive.max_abs > 0.01 && naive.backward_errors > 0,
                    "{naive:?}"
                );
            }
        }
    }

    #[test]
    fn an_injected_nan_is_counted() {
        let (set, outputs) = fixture();
        let mut outputs = outputs.clone();
        let i = set
            .kinds
            .iter()
            .position(|&k| k == CaseKind::Random)
            .expect("random case");
        outputs[i].stable[1] = f32::NAN;
        let report = analyze("CPU twin", set, &outputs);
        let case = &set.cases[i];
        let label = &decades()[decade_index(case.shininess).expect("valid")].label;
        let r = row(&report, case.shading_model(), SpecForm::Stable, label);
        assert_eq!(r.nan_inf, 1);
        assert!(!report.passed());
        assert!(report.to_table().contains("FAIL"));
    }

    #[test]
    fn a_wrong_contract_output_is_a_violation() {
        let (set, outputs) = fixture();
        let mut outputs = outputs.clone();
        let i = set
            .cases
            .iter()
            .position(|c| c.to_light[..3] == [0.0; 3])
            .expect("an L = 0 case");
        outputs[i].stable[1] = 0.5;
        let report = analyze("CPU twin", set, &outputs);
        assert!(!report.passed());
        assert!(
            report
                .contract_violations
                .iter()
                .any(|m| m.starts_with(&format!("case {i} ")) && m.contains("L = 0")),
            "{:?}",
            report.contract_violations
        );
    }

    #[test]
    fn short_output_and_bad_shininess_are_reported() {
        let mut set = CaseSet::default();
        for n in [8.0, -1.0] {
            set.cases.push(StabilityCase::new(
                Vec3::Y,
                Vec3::Y,
                Vec3::Y,
                Model::Phong,
                n,
                false,
            ));
            set.kinds.push(CaseKind::Random);
        }
        let outputs = cpu_twin_outputs(&set.cases);
        let report = analyze("test", &set, &outputs[..1]);
        assert_eq!(report.total_cases, 1);
        assert!(report.contract_violations[0].contains("2 cases but 1 outputs"));
        let report = analyze("test", &set, &outputs);
        assert!(
            report
                .contract_violations
                .iter()
                .any(|m| m.contains("outside"))
        );
        assert!(!report.passed());
    }

    #[test]
    fn non_monotonic_sweep_is_flagged() {
        let (set, outputs) = fixture();
        let mut outputs = outputs.clone();
        let sweep = &set.sweeps[set.sweeps.len() / 2];
        let i = sweep.range.start + 10;
        outputs[i].stable[1] = outputs[i - 1].stable[1] + 1e-6;
        let report = analyze("CPU twin", set, &outputs);
        let label = &decades()[decade_index(sweep.shininess).expect("valid")].label;
        assert!(!row(&report, sweep.model, SpecForm::Stable, label).monotonic);
    }

    #[test]
    fn csv_has_a_line_per_row() {
        let (set, outputs) = fixture();
        let report = analyze("a \"quoted\", adapter", set, outputs);
        let csv = report.to_csv();
        assert_eq!(csv.lines().count(), report.rows.len() + 1);
        assert!(csv.contains("\"a \"\"quoted\"\", adapter\",Phong,stable,0,"));
        assert!(csv.contains(",\"(1e6, 1e7]\","));
    }
}
