//! Numeric helpers shared by the analyses: evenly spaced values, merging sorted samples and
//! golden-section search for a minimum.

/// Golden-section iterations: 80 shrink a bracket by 0.618^80 ≈ 2e-17, below the rounding of
/// the f64 values the analyses search (positions on the floor, ln of an exponent).
const GOLDEN_ITERATIONS: usize = 80;

/// `count` evenly spaced values from `a` to `b`, both included (`a` alone when `count` is 1).
pub fn linspace(a: f64, b: f64, count: usize) -> impl Iterator<Item = f64> {
    let last = count.saturating_sub(1);
    (0..count).map(move |i| {
        if i == last && i > 0 {
            b
        } else if last == 0 {
            a
        } else {
            a + (b - a) * (i as f64 / last as f64)
        }
    })
}

/// Merges two sorted sequences into one sorted vector, dropping exact duplicates.
#[must_use]
pub fn merge_sorted(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        let v = if j == b.len() || (i < a.len() && a[i] <= b[j]) {
            i += 1;
            a[i - 1]
        } else {
            j += 1;
            b[j - 1]
        };
        if out.last().is_none_or(|&prev| prev < v) {
            out.push(v);
        }
    }
    out
}

/// Golden-section search for the minimum of `f` on [a, b]: the best point found and its value.
#[must_use]
pub fn golden_section(f: &impl Fn(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    // 1/φ, the golden-section ratio.
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (a, b);
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let mut fc = f(c);
    let mut fd = f(d);
    for _ in 0..GOLDEN_ITERATIONS {
        if fc <= fd {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = f(d);
        }
    }
    if fc <= fd { (c, fc) } else { (d, fd) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merge_and_linspace() {
        assert_eq!(
            merge_sorted(&[0.0, 1.0, 3.0], &[1.0, 2.0, 4.0]),
            vec![0.0, 1.0, 2.0, 3.0, 4.0]
        );
        assert_eq!(linspace(1.0, 2.0, 1).collect::<Vec<_>>(), vec![1.0]);
        assert_eq!(
            linspace(1.0, 2.0, 3).collect::<Vec<_>>(),
            vec![1.0, 1.5, 2.0]
        );
    }
}
