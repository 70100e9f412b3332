//! The Pareto front of the report: the variants no other beats in both time and error.

use super::VariantResult;

/// Indices of the Pareto-optimal variants for (time = `timing.median_ms`, error = `full.rmse`):
/// those that no other variant matches or beats in both with one strictly better. Equal points
/// do not dominate each other, so both stay. Variants with a NaN time or error cannot be
/// compared and are left out. Sorted by time, then error, then index.
#[must_use]
pub fn pareto_front(variants: &[VariantResult]) -> Vec<usize> {
    let point = |v: &VariantResult| (v.timing.median_ms, v.full.rmse);
    let comparable = |v: &VariantResult| {
        let (t, e) = point(v);
        !t.is_nan() && !e.is_nan()
    };
    let dominates =
        |a: (f64, f64), b: (f64, f64)| a.0 <= b.0 && a.1 <= b.1 && (a.0 < b.0 || a.1 < b.1);
    let mut front: Vec<usize> = (0..variants.len())
        .filter(|&i| comparable(&variants[i]))
        .filter(|&i| {
            !variants
                .iter()
                .filter(|v| comparable(v))
                .any(|v| dominates(point(v), point(&variants[i])))
        })
        .collect();
    front.sort_by(|&a, &b| {
        let (pa, pb) = (point(&variants[a]), point(&variants[b]));
        pa.0.total_cmp(&pb.0)
            .then(pa.1.total_cmp(&pb.1))
            .then(a.cmp(&b))
    });
    front
}
