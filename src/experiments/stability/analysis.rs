//! The analysis: every output held against the f64 mirror evaluated on the very same f32
//! inputs, with the conditioning of each case measured by perturbing its inputs (see the
//! module documentation of [`super`]).

use glam::DVec3;
use rayon::prelude::*;

use super::{
    CONTRACT_MARGIN, CaseKind, CaseSet, MONOTONIC_SLACK, PERTURBATION, REL_FLOOR, Row,
    StabilityReport, Sweep, TOLERANCE, decade_index, decades,
};
use crate::gpu::stability::{StabilityCase, StabilityOutput};
use crate::shading::{self, Model, SpecForm};

/// How many contract violations a report spells out; one more line counts the rest.
const MAX_MESSAGES: usize = 20;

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
    // The probe evaluates only the stable and the naive form ([`SpecForm::PROBED`]).
    let f = usize::from(form != SpecForm::Stable);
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
pub(super) struct Reference {
    /// At the case's f32 inputs widened to f64.
    pub(super) value: [f64; 2],
    /// The smallest diffuse and specular over the perturbed inputs (the unperturbed included).
    pub(super) lo: [f64; 2],
    /// The largest, likewise.
    pub(super) hi: [f64; 2],
}

impl Reference {
    pub(super) fn include(&mut self, t: [f64; 2]) {
        for ((lo, hi), t) in self.lo.iter_mut().zip(&mut self.hi).zip(t) {
            *lo = lo.min(t);
            *hi = hi.max(t);
        }
    }

    /// How far the reference moves: the wider of the diffuse and the specular range.
    pub(super) fn spread(&self) -> f64 {
        (self.hi[0] - self.lo[0]).max(self.hi[1] - self.lo[1])
    }

    pub(super) fn ill_conditioned(&self) -> bool {
        self.spread() > TOLERANCE
    }

    /// Whether a scaled output lies within the range widened by [`TOLERANCE`].
    pub(super) fn admits(&self, out: [f64; 2]) -> bool {
        (0..2).all(|k| out[k] >= self.lo[k] - TOLERANCE && out[k] <= self.hi[k] + TOLERANCE)
    }
}

/// What a case's stable specular output and reference are divided by: the normalization
/// factor for a normalized case, else 1.
pub(super) fn lobe_factor(case: &StabilityCase) -> f64 {
    if case.is_normalized() {
        shading::normalization_factor(case.shading_model(), f64::from(case.shininess))
    } else {
        1.0
    }
}

/// [`shading::light_terms`] on a case's inputs: (diffuse, specular ÷ `factor`).
pub(super) fn reference_value(case: &StabilityCase, factor: f64) -> [f64; 2] {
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
pub(super) type Units = [f64; 9];

/// The reference at one (perturbed) point, with what the search for its range needs.
pub(super) struct Sample {
    /// (diffuse, specular ÷ normalization factor).
    pub(super) terms: [f64; 2],
    /// N·L, N·V and x = 1 − c: the result is a monotonic function of each away from the
    /// cut-offs.
    pub(super) geometry: [f64; 3],
    /// The vector d with x = ‖d‖²/2 that [`shading::one_minus_cosine`] forms: V + L − 2(N·L)N
    /// (Phong), N − H (Blinn-Phong).
    pub(super) d: DVec3,
}

/// The body of [`shading::light_terms`] after its normalization, on unit vectors taken as
/// they are (a perturbed one is not renormalized).
pub(super) fn sample(case: &StabilityCase, factor: f64, p: &Units) -> Sample {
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
pub(super) fn reference(case: &StabilityCase) -> Reference {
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
fn sweep_monotonic(
    set: &CaseSet,
    outputs: &[StabilityOutput],
    sweep: &Sweep,
    form: SpecForm,
) -> bool {
    if sweep.range.end > outputs.len().min(set.cases.len()) {
        return false;
    }
    let value = |i: usize| {
        let case = &set.cases[i];
        let raw = if form == SpecForm::Stable {
            outputs[i].stable[1]
        } else {
            outputs[i].naive[1]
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
