//! The Pareto front of the report: the variants no other beats in time and error, where a
//! difference smaller than the measurement's own noise is a tie.

use std::fmt::Write as _;

use super::VariantResult;

/// RMSE differences up to this many 8-bit LSB are ties: the reference's own uncertainty. The
/// 8×8-supersampled reference the report measures against is 0.19 LSB (RMSE) from a 16×16 one
/// (`tests/report.rs`, `the_8x8_reference_is_within_a_quarter_of_an_lsb_of_16x16`), so two
/// variants whose RMSE differ by less cannot be told apart by it.
pub const RMSE_TIE_LSB: f64 = 0.19;

/// Whether `a` is faster than `b` beyond the timing noise: `a`'s upper quartile lies below `b`'s
/// lower one, so at least three in four of `a`'s frames beat three in four of `b`'s. Quartiles,
/// not min–max: one frame stalled by another process (seen here: 5 ms against 1405 ms in one
/// run) would stretch a min–max spread over every other variant and tie them all, while it
/// moves a quartile by at most one order statistic. The report times the variants in
/// interleaved rounds, so a slow spell of the machine lands in every variant's quartiles alike.
fn faster(a: &VariantResult, b: &VariantResult) -> bool {
    a.timing.q3_ms < b.timing.q1_ms
}

/// Whether `a`'s error is lower than `b`'s by more than the reference's uncertainty.
fn more_accurate(a: &VariantResult, b: &VariantResult) -> bool {
    a.full.rmse < b.full.rmse - RMSE_TIE_LSB
}

/// Whether `a` and `b` cannot be told apart in time (neither is faster beyond the noise).
#[must_use]
pub fn time_tie(a: &VariantResult, b: &VariantResult) -> bool {
    !faster(a, b) && !faster(b, a)
}

/// Whether `a` and `b` cannot be told apart in error: RMSE within [`RMSE_TIE_LSB`].
#[must_use]
pub fn error_tie(a: &VariantResult, b: &VariantResult) -> bool {
    !more_accurate(a, b) && !more_accurate(b, a)
}

/// Whether `a` dominates `b`: not worse beyond the noise in time or error, and better beyond it
/// in at least one.
fn dominates(a: &VariantResult, b: &VariantResult) -> bool {
    let no_slower = !faster(b, a);
    let no_worse = !more_accurate(b, a);
    no_slower && no_worse && (faster(a, b) || more_accurate(a, b))
}

/// Indices of the Pareto-optimal variants for (time = `timing.median_ms`, error = `full.rmse`),
/// with differences within the noise as ties ([`time_tie`], [`error_tie`]): a variant is left
/// out when another dominates it (no worse beyond the noise in either, better beyond it in one),
/// and of variants tied in both the front keeps only the first in time order (the lower median,
/// then the lower RMSE, then the table's order), as one point stands for them all. Variants with
/// a NaN time or error cannot be compared and are left out. Sorted by time, then error, then
/// index.
#[must_use]
pub fn pareto_front(variants: &[VariantResult]) -> Vec<usize> {
    let comparable = |v: &VariantResult| !v.timing.median_ms.is_nan() && !v.full.rmse.is_nan();
    let mut order: Vec<usize> = (0..variants.len())
        .filter(|&i| comparable(&variants[i]))
        .collect();
    order.sort_by(|&a, &b| {
        let (va, vb) = (&variants[a], &variants[b]);
        va.timing
            .median_ms
            .total_cmp(&vb.timing.median_ms)
            .then(va.full.rmse.total_cmp(&vb.full.rmse))
            .then(a.cmp(&b))
    });
    let undominated: Vec<usize> = order
        .iter()
        .copied()
        .filter(|&i| !order.iter().any(|&j| dominates(&variants[j], &variants[i])))
        .collect();
    let mut front: Vec<usize> = Vec::with_capacity(undominated.len());
    for i in undominated {
        let v = &variants[i];
        let represented = front
            .iter()
            .any(|&k| time_tie(&variants[k], v) && error_tie(&variants[k], v));
        if !represented {
            front.push(i);
        }
    }
    front
}

/// The report's headline, in words: the Pareto front by name, where the shipped variant (the
/// one named "… (shipped)") stands against it (on it, tied with a variant on it, or beaten by
/// one, by how much), and why the naive `pow` is not shipped however it places: its stability
/// failure, which the stability probe shows.
#[must_use]
pub fn verdict(variants: &[VariantResult]) -> String {
    let front = pareto_front(variants);
    let names: Vec<&str> = front.iter().map(|&i| variants[i].name.as_str()).collect();
    let mut words = format!("Verdict: the Pareto front is {}.", names.join(", "));
    if let Some((index, shipped)) = variants
        .iter()
        .enumerate()
        .find(|(_, v)| v.name.contains("(shipped)"))
    {
        let place = if front.contains(&index) {
            "is on it".to_owned()
        } else if let Some(&tied) = front
            .iter()
            .find(|&&k| time_tie(&variants[k], shipped) && error_tie(&variants[k], shipped))
        {
            format!(
                "ties with {} within the noise (RMSE within {RMSE_TIE_LSB} LSB, time within the \
                 quartiles), which stands for both",
                variants[tied].name
            )
        } else if let Some(&better) = front.iter().find(|&&k| dominates(&variants[k], shipped)) {
            let b = &variants[better];
            format!(
                "is beaten by {} ({:.2} against {:.2} ms, RMSE {:.3} against {:.3})",
                b.name,
                b.timing.median_ms,
                shipped.timing.median_ms,
                b.full.rmse,
                shipped.full.rmse
            )
        } else {
            "is off it".to_owned()
        };
        let _ = write!(words, " The shipped {} {place}.", shipped.name);
    }
    if variants.iter().any(|v| v.name == "naive pow") {
        words.push_str(
            " Naive pow is not shipped whatever its place here: it fails the stability probe \
             (c^n as pow of a cosine that rounds above 1 at large n; see Stability…).",
        );
    }
    words
}
