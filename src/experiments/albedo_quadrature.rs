//! The directional albedo of a lobe, by an adaptive cubature that says how far it can be
//! trusted: the integral over the hemisphere of V of f(L, V) (N.V) dV, N = +Z, at each asked
//! incidence of L.
//!
//! Why adaptive: a lobe as narrow as GGX at roughness 0.02 (α = 4e-4) is a few ten-thousandths of
//! a radian wide, far below any fixed grid's cell, and even GGX at roughness 0.25 put a 2 % error
//! into the fixed 256 × 512 grid this replaced. So:
//! - The hemisphere is parameterized round the mirror direction R of L: the azimuth β round R,
//!   and ψ (the angle from R) = Ψ(β) s² with Ψ(β) the horizon's angle, so that `s ∈ [0, 1]` runs from R to the horizon
//!   along each β (no kink in the integrand where N.V reaches 0) and cells crowd towards R, where
//!   reflection lobes peak; the first cells halve towards R down to 1e-7 rad.
//! - Each cell is integrated twice, by a 3 × 3 and by a 2 × 2 Gauss–Legendre product rule; the 3
//!   × 3 value is kept and the difference of the two is the cell's error estimate (an
//!   overestimate on smooth cells, since it is the coarser rule's error).
//! - Round by round, the cells holding the largest share of the estimated error are split in
//!   four, until the summed estimate is below the target or the evaluation budget is spent. What
//!   is left is the estimate's error bound, printed beside the value; a row whose budget ran out
//!   is marked under-resolved from that figure, not from a guess about the lobe's width.
//!
//! The integrand is handed to the caller in batches (one per round, every incidence at once), so
//! one GPU dispatch per round serves a user's model file and an f64 closure a built-in one.

use std::f64::consts::PI;

use glam::DVec3;

/// The estimate at one incidence.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AlbedoEstimate {
    /// The directional albedo (NaN when the lobe gave NaN/Inf above the horizon).
    pub value: f64,
    /// The estimate's error bound: the sum over the final cells of |3 × 3 rule − 2 × 2 rule|
    /// (infinite with a NaN/Inf value).
    pub error: f64,
    /// Lobe evaluations spent.
    pub evaluations: usize,
}

impl AlbedoEstimate {
    /// Whether the error bound is within half a unit of the third decimal, the digit the check
    /// prints (relative above 1): the refinement aims lower ([`target_error`]), and a lobe that
    /// the budget could not bring under this is shown as under-resolved, with its bound.
    #[must_use]
    pub fn resolved(&self) -> bool {
        self.error <= 5e-4 * self.value.abs().max(1.0)
    }
}

/// The error the cubature refines down to: 0.02 % of the albedo, and never below 5e-5 (an
/// albedo near 0 needs no more than the three digits that are printed). The bound is an
/// overestimate on smooth cells, so the true error is usually far smaller.
#[must_use]
pub fn target_error(value: f64) -> f64 {
    (2e-4 * value.abs()).max(5e-5)
}

/// Cells at the start, per incidence, in β; in s they are [`start_edges`].
const START_BETA_CELLS: usize = 32;

/// The cells' edges in s at the start: halving towards the mirror direction from 1/32 down to
/// 2^-12 (ψ under 1e-7 rad), so that a node lands inside a lobe as narrow as 1e-6 rad, then
/// uniform steps of 1/32 out to the horizon.
fn start_edges() -> Vec<f64> {
    let mut edges = vec![0.0];
    edges.extend((5..=12).rev().map(|k| 0.5_f64.powi(k)));
    edges.extend((2..=32).map(|i| f64::from(i) / 32.0));
    edges
}
/// The most cells split per incidence and round (each split costs 4 × 17 evaluations).
const SPLITS_PER_ROUND: usize = 8192;
/// The most refinement rounds.
const MAX_ROUNDS: usize = 40;
/// The most lobe evaluations per incidence.
const MAX_EVALUATIONS: usize = 2_000_000;

/// Gauss–Legendre nodes and weights on [0, 1]: three points (exact to degree 5) and two
/// (degree 3).
const GAUSS_3: [(f64, f64); 3] = [
    (0.112_701_665_379_258_3, 5.0 / 18.0),
    (0.5, 8.0 / 18.0),
    (0.887_298_334_620_741_7, 5.0 / 18.0),
];
const GAUSS_2: [(f64, f64); 2] = [
    (0.211_324_865_405_187_1, 0.5),
    (0.788_675_134_594_812_9, 0.5),
];

/// One cell of the (s, β) rectangle of one incidence, with its two rules' values.
#[derive(Clone, Copy, Debug)]
struct Cell {
    incidence: usize,
    s: (f64, f64),
    beta: (f64, f64),
    value: f64,
    error: f64,
}

/// A point of a cell's rules: where V is, and the weight of f there (zero below the horizon).
struct Node {
    v: DVec3,
    weight: f64,
}

/// The frame round the mirror direction of a light at `incidence` degrees (azimuth 0).
#[derive(Clone, Copy)]
struct MirrorFrame {
    light: DVec3,
    mirror: DVec3,
    across: DVec3,
    side: DVec3,
}

impl MirrorFrame {
    fn new(incidence: f64) -> Self {
        let (sin, cos) = incidence.to_radians().sin_cos();
        Self {
            light: DVec3::new(sin, 0.0, cos),
            mirror: DVec3::new(-sin, 0.0, cos),
            across: DVec3::new(cos, 0.0, sin),
            side: DVec3::Y,
        }
    }

    /// The angle from the mirror direction at which V meets the horizon, along azimuth `beta`
    /// round it: N.V = A cos(ψ − δ) there, so the horizon is at ψ = δ + π/2 (the light above
    /// the horizon keeps it in (0, π)).
    fn horizon(&self, beta: f64) -> f64 {
        let toward = beta.cos() * self.across + beta.sin() * self.side;
        toward.z.atan2(self.mirror.z) + 0.5 * PI
    }

    /// The node at (s, β) with the rule's weight `w` times the cell's area. Along each β the
    /// angle from the mirror direction runs over the visible part only, ψ = Ψ(β) s², so
    /// the integrand has no kink at the horizon; f is weighted by N.V, by sin ψ (the solid
    /// angle) and by dψ/ds = 2 Ψ(β) s.
    fn node(&self, s: f64, beta: f64, w: f64) -> Node {
        let horizon = self.horizon(beta);
        let psi = horizon * s * s;
        let (sin_psi, cos_psi) = psi.sin_cos();
        let (sin_beta, cos_beta) = beta.sin_cos();
        let v = cos_psi * self.mirror + sin_psi * (cos_beta * self.across + sin_beta * self.side);
        let weight = if v.z > 0.0 {
            w * v.z * sin_psi * 2.0 * horizon * s
        } else {
            0.0
        };
        Node { v, weight }
    }
}

/// Nodes per cell: the 3 × 3 rule's nine, the 2 × 2 rule's four, and four probes just inside
/// the corners.
const NODES: usize = 17;
/// How far inside its cell a corner probe sits (a share of the cell's sides): inside, so that a
/// probe on the horizon edge still sees the lobe above it. Probes enter no rule: they only tell
/// a cut-off, and their values, a quarter of the cell each, the cell's magnitude beside it.
const PROBE_INSET: f64 = 1e-3;

/// The nodes of a cell: the 3 × 3 rule's nine, then the 2 × 2 rule's four, then the four
/// corner probes. Gauss nodes leave a strip along every edge unsampled, so a cut-off that runs
/// there (Phong's, where R.V reaches 0) would go unseen by both rules; the probes see it.
fn nodes(frame: &MirrorFrame, cell: &Cell) -> [Node; NODES] {
    let (s0, s1) = cell.s;
    let (b0, b1) = cell.beta;
    let area = (s1 - s0) * (b1 - b0);
    let at = |(xs, ws): (f64, f64), (xb, wb): (f64, f64)| {
        frame.node(s0 + xs * (s1 - s0), b0 + xb * (b1 - b0), ws * wb * area)
    };
    let [g0, g1, g2] = GAUSS_3;
    let [h0, h1] = GAUSS_2;
    [
        at(g0, g0),
        at(g0, g1),
        at(g0, g2),
        at(g1, g0),
        at(g1, g1),
        at(g1, g2),
        at(g2, g0),
        at(g2, g1),
        at(g2, g2),
        at(h0, h0),
        at(h0, h1),
        at(h1, h0),
        at(h1, h1),
        at((PROBE_INSET, 0.5), (PROBE_INSET, 0.5)),
        at((PROBE_INSET, 0.5), (1.0 - PROBE_INSET, 0.5)),
        at((1.0 - PROBE_INSET, 0.5), (PROBE_INSET, 0.5)),
        at((1.0 - PROBE_INSET, 0.5), (1.0 - PROBE_INSET, 0.5)),
    ]
}

/// Per incidence: the running totals.
#[derive(Clone, Copy, Default)]
struct Totals {
    evaluations: usize,
    non_finite: bool,
    done: bool,
}

/// The directional albedo at each of `incidences` (degrees from the normal), with its error
/// bound. `evaluate` gets (L, V) pairs round N = +Z, unit vectors, V above the horizon, and
/// returns the lobe's value at each, in order.
///
/// # Errors
/// The first error `evaluate` returns.
pub fn directional_albedo<E>(
    incidences: &[f64],
    mut evaluate: impl FnMut(&[[DVec3; 2]]) -> Result<Vec<f64>, E>,
) -> Result<Vec<AlbedoEstimate>, E> {
    let frames: Vec<MirrorFrame> = incidences.iter().map(|a| MirrorFrame::new(*a)).collect();
    let mut totals = vec![Totals::default(); incidences.len()];
    let edges = start_edges();
    let beta_cells = START_BETA_CELLS;
    let mut fresh = Vec::new();
    for incidence in 0..incidences.len() {
        for s in edges.windows(2) {
            for j in 0..beta_cells {
                fresh.push(Cell {
                    incidence,
                    s: (s[0], s[1]),
                    beta: (
                        j as f64 / beta_cells as f64 * 2.0 * PI,
                        (j + 1) as f64 / beta_cells as f64 * 2.0 * PI,
                    ),
                    value: 0.0,
                    error: 0.0,
                });
            }
        }
    }
    let mut cells: Vec<Cell> = Vec::new();
    for _ in 0..=MAX_ROUNDS {
        integrate(&frames, &mut fresh, &mut totals, &mut evaluate)?;
        cells.append(&mut fresh);
        fresh = split_worst(&mut cells, &mut totals);
        if fresh.is_empty() {
            break;
        }
    }
    Ok((0..incidences.len())
        .map(|incidence| {
            let (value, error) = cells
                .iter()
                .filter(|c| c.incidence == incidence)
                .fold((0.0, 0.0), |(v, e), c| (v + c.value, e + c.error));
            if totals[incidence].non_finite {
                AlbedoEstimate {
                    value: f64::NAN,
                    error: f64::INFINITY,
                    evaluations: totals[incidence].evaluations,
                }
            } else {
                AlbedoEstimate {
                    value,
                    error,
                    evaluations: totals[incidence].evaluations,
                }
            }
        })
        .collect())
}

/// Evaluates both rules on every cell of `fresh`, in one call of `evaluate`.
fn integrate<E>(
    frames: &[MirrorFrame],
    fresh: &mut [Cell],
    totals: &mut [Totals],
    evaluate: &mut impl FnMut(&[[DVec3; 2]]) -> Result<Vec<f64>, E>,
) -> Result<(), E> {
    let cell_nodes: Vec<[Node; NODES]> = fresh
        .iter()
        .map(|c| nodes(&frames[c.incidence], c))
        .collect();
    // Only nodes above the horizon are evaluated: below it the weight is zero, and a lobe may
    // well give NaN there, which must not spoil the sum.
    let pairs: Vec<[DVec3; 2]> = fresh
        .iter()
        .zip(&cell_nodes)
        .flat_map(|(c, nodes)| {
            let light = frames[c.incidence].light;
            nodes
                .iter()
                .filter(|n| n.weight > 0.0)
                .map(move |n| [light, n.v])
        })
        .collect();
    let values = evaluate(&pairs)?;
    let mut next = values.iter();
    for (cell, nodes) in fresh.iter_mut().zip(&cell_nodes) {
        let mut rules = [0.0, 0.0];
        let mut magnitude = 0.0;
        let (mut zero, mut nonzero) = (false, false);
        for (k, node) in nodes.iter().enumerate() {
            if node.weight > 0.0 {
                let f = next.next().copied().unwrap_or(f64::NAN);
                totals[cell.incidence].evaluations += 1;
                if !f.is_finite() {
                    totals[cell.incidence].non_finite = true;
                }
                match k {
                    0..9 => {
                        rules[0] += f * node.weight;
                        magnitude += (f * node.weight).abs();
                    }
                    9..13 => rules[1] += f * node.weight,
                    // Each probe stands for a quarter of the cell (weights 1/2 × 1/2).
                    _ => magnitude += (f * node.weight).abs(),
                }
                if f == 0.0 {
                    zero = true;
                } else {
                    nonzero = true;
                }
            }
        }
        cell.value = rules[0];
        cell.error = (rules[0] - rules[1]).abs();
        if zero && nonzero {
            // The lobe is cut off inside the cell (Phong's max(R.V, 0) is): neither rule sees
            // a step, and their difference can be far below the error. The cell's whole
            // magnitude (at least that of its nonzero part) bounds it instead, so a cut-off is
            // refined until the strip of cells along it is small.
            cell.error = cell.error.max(magnitude);
        }
    }
    Ok(())
}

/// Takes out of `cells`, per incidence still short of its target, the cells that hold at least
/// half its estimated error (largest first, at most [`SPLITS_PER_ROUND`]), and returns their
/// quarters. An incidence whose target is met, or whose budget would be overrun, is done.
fn split_worst(cells: &mut Vec<Cell>, totals: &mut [Totals]) -> Vec<Cell> {
    let mut value = vec![0.0; totals.len()];
    let mut error = vec![0.0; totals.len()];
    for c in cells.iter() {
        value[c.incidence] += c.value;
        error[c.incidence] += c.error;
    }
    let mut chosen = vec![false; cells.len()];
    for (incidence, total) in totals.iter_mut().enumerate() {
        if total.done || total.non_finite || error[incidence] <= target_error(value[incidence]) {
            total.done = true;
            continue;
        }
        let mut worst: Vec<usize> = (0..cells.len())
            .filter(|&i| cells[i].incidence == incidence)
            .collect();
        worst.sort_by(|&a, &b| cells[b].error.total_cmp(&cells[a].error));
        let mut taken = 0.0;
        let mut count = 0;
        for &i in &worst {
            if taken >= 0.5 * error[incidence] || count == SPLITS_PER_ROUND {
                break;
            }
            taken += cells[i].error;
            count += 1;
            chosen[i] = true;
        }
        if total.evaluations + count * 4 * NODES > MAX_EVALUATIONS {
            // Out of budget: the bound stands as it is.
            total.done = true;
            for &i in &worst[..count] {
                chosen[i] = false;
            }
        }
    }
    let mut quarters = Vec::new();
    let mut kept = Vec::with_capacity(cells.len());
    for (cell, chosen) in cells.drain(..).zip(chosen) {
        if !chosen {
            kept.push(cell);
            continue;
        }
        let s_mid = 0.5 * (cell.s.0 + cell.s.1);
        let beta_mid = 0.5 * (cell.beta.0 + cell.beta.1);
        for s in [(cell.s.0, s_mid), (s_mid, cell.s.1)] {
            for beta in [(cell.beta.0, beta_mid), (beta_mid, cell.beta.1)] {
                quarters.push(Cell { s, beta, ..cell });
            }
        }
    }
    *cells = kept;
    quarters
}

#[cfg(test)]
mod tests {
    use super::*;

    fn albedo(incidence: f64, lobe: impl Fn(DVec3, DVec3) -> f64) -> AlbedoEstimate {
        directional_albedo::<()>(&[incidence], |pairs| {
            Ok(pairs.iter().map(|[l, v]| lobe(*l, *v)).collect())
        })
        .expect("no error")[0]
    }

    fn reflect(l: DVec3) -> DVec3 {
        2.0 * l.z * DVec3::Z - l
    }

    /// The GGX (Trowbridge-Reitz) distribution at half-vector cosine `nh`.
    fn ggx_d(alpha: f64, nh: f64) -> f64 {
        let a2 = alpha * alpha;
        let t = nh * nh * (a2 - 1.0) + 1.0;
        a2 / (PI * t * t)
    }

    #[test]
    fn a_lambertian_lobe_returns_all_its_energy_at_every_incidence() {
        // f = 1/π: the integral of N.V / π over the hemisphere is 1 exactly.
        for incidence in [0.0, 30.0, 60.0, 85.0, 89.0] {
            let estimate = albedo(incidence, |_, _| 1.0 / PI);
            assert!(
                (estimate.value - 1.0).abs() < 1e-4,
                "{incidence}°: {estimate:?}"
            );
            assert!(estimate.resolved(), "{incidence}°: {estimate:?}");
        }
    }

    #[test]
    fn normalized_phong_at_normal_incidence_integrates_to_one_at_any_width() {
        // (n + 2) / 2π (R.V)^n with R = N: the integral of cos^(n+1) over the hemisphere,
        // 2π / (n + 2), so exactly 1 for every n; n = 1e6 is a lobe 1e-3 rad wide.
        for n in [1.0, 8.0, 32.0, 1e3, 1e6] {
            let estimate = albedo(0.0, |l, v| {
                (n + 2.0) / (2.0 * PI) * reflect(l).dot(v).max(0.0).powf(n)
            });
            assert!(estimate.resolved(), "n = {n}: {estimate:?}");
            assert!((estimate.value - 1.0).abs() < 2e-3, "n = {n}: {estimate:?}");
            assert!(
                (estimate.value - 1.0).abs() <= estimate.error.max(1e-9),
                "n = {n}: the bound {estimate:?} must hold the true error"
            );
        }
    }

    #[test]
    fn the_ggx_distribution_projected_on_the_normal_gives_its_closed_form() {
        // The lobe D(H) (N.H) / (4 (V.H) (N.V)) at normal incidence integrates over V to the
        // share of D (N.H) with the half-vector inside 45° (beyond it V goes below the
        // horizon): tan² 45° / (α² + tan² 45°) = 1 / (1 + α²), GGX's closed-form CDF.
        for roughness in [0.02_f64, 0.05, 0.25, 0.5, 1.0] {
            let alpha = roughness * roughness;
            let estimate = albedo(0.0, |l, v| {
                let h = (l + v).normalize();
                ggx_d(alpha, h.z) * h.z / (4.0 * v.dot(h) * v.z)
            });
            let exact = 1.0 / (1.0 + alpha * alpha);
            assert!(
                (estimate.value - exact).abs() < 1e-3 * exact,
                "roughness {roughness}: {estimate:?} against {exact}"
            );
            assert!(estimate.resolved(), "roughness {roughness}: {estimate:?}");
        }
    }

    #[test]
    fn a_nan_above_the_horizon_makes_the_albedo_nan_but_one_below_does_not() {
        let above = albedo(30.0, |_, v| if v.z > 0.5 { f64::NAN } else { 0.1 });
        assert!(above.value.is_nan() && !above.resolved(), "{above:?}");
        // Below the horizon nothing is evaluated.
        let below = albedo(30.0, |_, v| if v.z <= 0.0 { f64::NAN } else { 1.0 / PI });
        assert!((below.value - 1.0).abs() < 1e-4, "{below:?}");
    }

    #[test]
    fn an_extremely_narrow_oblique_lobe_is_resolved_or_its_bound_holds_the_truth() {
        // Normalized Phong at n = 1e12, a lobe 1e-6 rad wide, with the mirror direction 60° off
        // the pole: the integral of (n + 2) / 2π (R.V)^n (N.V) is (N.R) (n + 2) / (n + 1) to
        // O(1/n), that is cos 60° = 0.5.
        let n = 1e12;
        let estimate = albedo(60.0, |l, v| {
            (n + 2.0) / (2.0 * PI) * reflect(l).dot(v).max(0.0).powf(n)
        });
        assert!(estimate.evaluations <= MAX_EVALUATIONS, "{estimate:?}");
        assert!(
            (estimate.value - 0.5).abs() <= estimate.error.max(1e-9),
            "{estimate:?}"
        );
        if estimate.resolved() {
            assert!((estimate.value - 0.5).abs() < 1e-3, "{estimate:?}");
        }
    }
}
