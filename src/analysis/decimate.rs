//! Curves at a plot's resolution: the M4 scheme of line-chart rendering. Of each run of
//! consecutive points that fall in one pixel column, the first, the lowest, the highest and the
//! last are kept, so the polyline drawn through what is kept covers, column by column, the same
//! heights as the polyline through every point: a step (Phong's cut-off at 90°) and a
//! single-sample spike (the n = 1e7 lobe) survive exactly, and no plot hands egui more than
//! about two points a column (four where a column holds a spike).

/// Where a point lies against the visible x range, as [`m4_decimate`] groups points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Place {
    /// A point no line can pass through (NaN y, or an x that is not finite): a break in the
    /// line.
    Break,
    /// Left of the visible range.
    Left,
    /// Right of the visible range.
    Right,
    /// In this pixel column of the visible range.
    Column(usize),
}

/// The pixel column of `x`, in `range` (low, high) cut into `columns` (at least one).
fn column_of(x: f64, (lo, hi): (f64, f64), columns: usize) -> usize {
    // x = hi lies on the last column's right edge: it belongs to that column.
    (((x - lo) / (hi - lo) * columns as f64).floor() as usize).min(columns - 1)
}

/// The points of `points` that draw the same picture in a plot `columns` pixel columns wide
/// over the visible x range `x_range` (low, high): of each run of consecutive points in one
/// column, its first, lowest, highest and last point, in their order, each once.
///
/// The points are those of a polyline, in drawing order: sorted by x for a function's curve
/// (then each column holds one run and the result has at most 4 points a column, plus one on
/// either side of the range); a parametric curve (the polar lobe) works too, each visit of a
/// column being a run of its own. Decimate in the plotted coordinate (log10 of the value on a
/// log-y plot), as the envelope is kept in the coordinate it is computed in.
///
/// - Points outside the visible range are dropped but for those next to a point inside it (or
///   to one on the other side), so that every segment crossing the range's edges is drawn as
///   before: for a sorted curve, the nearest point on each side.
/// - A point with a NaN y, or an x that is not finite, is a break in the line: kept, once for
///   a run of them, and the columns' extremes are taken on either side of it, never through
///   it. An infinite y is a value like any other (the extreme of its column).
/// - With no columns, an empty or not finite range, or at most two points a column already,
///   `points` comes back as it is.
#[must_use]
pub fn m4_decimate(points: &[[f64; 2]], x_range: (f64, f64), columns: usize) -> Vec<[f64; 2]> {
    let (lo, hi) = x_range;
    // No resolution to decimate to, or none needed: the curve is drawn as sampled.
    if columns == 0 || !(lo.is_finite() && hi.is_finite() && lo < hi) || points.len() <= 2 * columns
    {
        return points.to_vec();
    }
    let places: Vec<Place> = points
        .iter()
        .map(|&[x, y]| {
            if !x.is_finite() || y.is_nan() {
                Place::Break
            } else if x < lo {
                Place::Left
            } else if x > hi {
                Place::Right
            } else {
                Place::Column(column_of(x, x_range, columns))
            }
        })
        .collect();
    let mut kept = Vec::with_capacity(4 * columns + 2);
    let mut start = 0;
    while start < points.len() {
        let here = places[start];
        let end = places[start..]
            .iter()
            .position(|&p| p != here)
            .map_or(points.len(), |n| start + n);
        match here {
            // One point of a run of breaks keeps the break.
            Place::Break => kept.push(points[start]),
            Place::Left | Place::Right => {
                // Only the run's ends can join a segment into the visible range; a neighbour
                // that is a break joins none.
                let joined_before = start > 0 && places[start - 1] != Place::Break;
                let joined_after = end < points.len() && places[end] != Place::Break;
                if joined_before {
                    kept.push(points[start]);
                }
                if joined_after && !(joined_before && end - 1 == start) {
                    kept.push(points[end - 1]);
                }
            }
            Place::Column(_) => {
                let (mut lowest, mut highest) = (start, start);
                for i in start..end {
                    if points[i][1] < points[lowest][1] {
                        lowest = i;
                    }
                    if points[i][1] > points[highest][1] {
                        highest = i;
                    }
                }
                let mut ends = [start, lowest, highest, end - 1];
                ends.sort_unstable();
                let mut last = None;
                for i in ends {
                    if last != Some(i) {
                        kept.push(points[i]);
                        last = Some(i);
                    }
                }
            }
        }
        start = end;
    }
    kept
}

#[cfg(test)]
mod tests {
    // The points kept are the input's own, bit for bit: exact comparison is the claim.
    #![allow(clippy::float_cmp)]

    use super::*;

    /// The lowest and highest y of each column's points (None for an empty column), NaN left
    /// out, as a plot `columns` wide over `range` shows them.
    fn envelope(points: &[[f64; 2]], range: (f64, f64), columns: usize) -> Vec<Option<(f64, f64)>> {
        let mut out = vec![None; columns];
        for &[x, y] in points {
            if x < range.0 || x > range.1 || y.is_nan() {
                continue;
            }
            let e: &mut Option<(f64, f64)> = &mut out[column_of(x, range, columns)];
            *e = Some(e.map_or((y, y), |(lo, hi)| (lo.min(y), hi.max(y))));
        }
        out
    }

    fn assert_envelope_kept(points: &[[f64; 2]], range: (f64, f64), columns: usize) {
        let kept = m4_decimate(points, range, columns);
        let (full, decimated) = (
            envelope(points, range, columns),
            envelope(&kept, range, columns),
        );
        for (c, (f, d)) in full.iter().zip(&decimated).enumerate() {
            assert_eq!(f, d, "column {c}: full {f:?}, decimated {d:?}");
        }
    }

    /// `n` points over [0, 180] of `f`.
    fn sampled(n: usize, f: impl Fn(f64) -> f64) -> Vec<[f64; 2]> {
        (0..n)
            .map(|i| {
                let x = 180.0 * i as f64 / (n - 1) as f64;
                [x, f(x)]
            })
            .collect()
    }

    #[test]
    fn every_columns_lowest_and_highest_point_is_kept() {
        // A curve with a wiggle faster than the columns: each column's extremes differ from its
        // ends.
        let points = sampled(5000, |x| {
            (x.to_radians() * 3.0).cos() + 0.1 * (x * 7.0).sin()
        });
        for columns in [1, 7, 100, 401, 2000] {
            assert_envelope_kept(&points, (0.0, 180.0), columns);
        }
        // A zoomed-in range: its own columns.
        assert_envelope_kept(&points, (30.0, 40.0), 300);
    }

    #[test]
    fn the_first_and_last_point_are_kept() {
        let points = sampled(3000, |x| x.to_radians().sin());
        let kept = m4_decimate(&points, (0.0, 180.0), 200);
        assert_eq!(kept.first(), points.first());
        assert_eq!(kept.last(), points.last());
    }

    #[test]
    fn at_most_four_points_a_column_and_one_either_side() {
        let points = sampled(20_000, |x| (x * 13.0).sin());
        for (range, columns) in [((0.0, 180.0), 300), ((50.0, 60.0), 100), ((0.0, 180.0), 1)] {
            let kept = m4_decimate(&points, range, columns);
            assert!(
                kept.len() <= 4 * columns + 2,
                "{} points for {columns} columns over {range:?}",
                kept.len()
            );
        }
        // A monotone curve: the first and last of a column are its extremes, two a column.
        let monotone = sampled(20_000, |x| x * x);
        assert!(m4_decimate(&monotone, (0.0, 180.0), 300).len() <= 2 * 300);
    }

    #[test]
    fn a_cutoff_step_survives_exactly() {
        // Phong's lobe beyond its 90° cut-off is exactly 0: the step from its last value to 0
        // and the zeros after it stay.
        let points = sampled(2001, |x| {
            if x < 90.0 {
                x.to_radians().cos().powf(0.5)
            } else {
                0.0
            }
        });
        let kept = m4_decimate(&points, (0.0, 180.0), 100);
        assert_envelope_kept(&points, (0.0, 180.0), 100);
        let first_zero = points.iter().find(|p| p[1] == 0.0).copied();
        assert!(
            kept.iter().any(|&p| Some(p) == first_zero),
            "the step's foot"
        );
        let last_lit = points.iter().rev().find(|p| p[1] > 0.0).copied();
        assert!(kept.iter().any(|&p| Some(p) == last_lit), "the step's top");
        assert!(kept.iter().filter(|p| p[0] > 90.0).all(|p| p[1] == 0.0));
    }

    #[test]
    fn a_single_sample_spike_survives_exactly() {
        // The n = 1e7 lobe: one sample at 1, the rest next to nothing.
        let mut points = sampled(10_000, |x| 1e-300 * x);
        points[4321][1] = 1.0;
        let kept = m4_decimate(&points, (0.0, 180.0), 50);
        assert!(kept.contains(&points[4321]), "the spike's sample");
        assert_eq!(kept.iter().filter(|p| p[1] == 1.0).count(), 1);
        assert_envelope_kept(&points, (0.0, 180.0), 50);
    }

    #[test]
    fn a_nan_keeps_its_break_and_spoils_no_extreme() {
        let mut points = sampled(1000, |x| x);
        for p in &mut points[400..410] {
            p[1] = f64::NAN;
        }
        points[700][1] = f64::INFINITY;
        let kept = m4_decimate(&points, (0.0, 180.0), 10);
        assert_eq!(
            kept.iter().filter(|p| p[1].is_nan()).count(),
            1,
            "one point of the run of NaN"
        );
        // The points either side of the break stay: the line stops and starts where it did.
        assert!(kept.contains(&points[399]) && kept.contains(&points[410]));
        let nan_at = kept.iter().position(|p| p[1].is_nan());
        let before = kept.iter().position(|&p| p == points[399]);
        let after = kept.iter().position(|&p| p == points[410]);
        assert!(
            before < nan_at && nan_at < after,
            "{before:?} {nan_at:?} {after:?}"
        );
        // An infinite value is its column's highest.
        assert!(kept.contains(&points[700]));
        assert_envelope_kept(&points, (0.0, 180.0), 10);
    }

    #[test]
    fn outside_the_range_only_the_nearest_point_on_each_side_stays() {
        let points = sampled(1000, f64::sin);
        let kept = m4_decimate(&points, (60.0, 90.0), 20);
        let left: Vec<_> = kept.iter().filter(|p| p[0] < 60.0).collect();
        let right: Vec<_> = kept.iter().filter(|p| p[0] > 90.0).collect();
        let nearest_left = points.iter().rev().find(|p| p[0] < 60.0);
        let nearest_right = points.iter().find(|p| p[0] > 90.0);
        assert_eq!(left, vec![nearest_left.expect("a point left of 60")]);
        assert_eq!(right, vec![nearest_right.expect("a point right of 90")]);
        assert_envelope_kept(&points, (60.0, 90.0), 20);
    }

    #[test]
    fn a_segment_across_the_whole_range_stays() {
        let points = vec![[-2.0, 0.0], [-1.0, 0.0], [2.0, 1.0], [3.0, 1.0]];
        let kept = m4_decimate(&points, (0.0, 1.0), 1);
        assert_eq!(kept, vec![[-1.0, 0.0], [2.0, 1.0]]);
    }

    #[test]
    fn a_parametric_curve_keeps_each_visit_of_a_column() {
        // A circle: each column is crossed twice, on the top and the bottom arc.
        let points: Vec<[f64; 2]> = (0..=4000)
            .map(|i| {
                let t = std::f64::consts::TAU * f64::from(i) / 4000.0;
                [t.cos(), t.sin()]
            })
            .collect();
        let kept = m4_decimate(&points, (-1.0, 1.0), 40);
        assert!(kept.len() < points.len() / 4, "{} points", kept.len());
        assert_envelope_kept(&points, (-1.0, 1.0), 40);
        assert_eq!(kept.first(), points.first());
        assert_eq!(kept.last(), points.last());
    }

    #[test]
    fn the_falloff_curves_keep_their_envelope_their_cutoff_and_their_spike() {
        use crate::analysis::PLOT_POINTS;
        use crate::analysis::falloff::{angular_falloff, log10_curve};
        use crate::shading::Model;
        for (model, n) in [
            (Model::Phong, 0.5),
            (Model::Phong, 32.0),
            (Model::Phong, 1e7),
            (Model::BlinnPhong, 1e7),
        ] {
            let curve = angular_falloff(model, n, false, PLOT_POINTS);
            for points in [curve.points.clone(), log10_curve(&curve, 1e-12).points] {
                for columns in [97, 400, 800] {
                    assert_envelope_kept(&points, (0.0, 180.0), columns);
                    let kept = m4_decimate(&points, (0.0, 180.0), columns);
                    assert!(
                        kept.len() <= 4 * columns + 2,
                        "{model:?} {n}: {}",
                        kept.len()
                    );
                    // The peak, however narrow, is drawn at its full height.
                    let peak = |p: &[[f64; 2]]| p.iter().map(|p| p[1]).fold(f64::MIN, f64::max);
                    assert_eq!(peak(&kept), peak(&points), "{model:?} {n}");
                }
            }
        }
    }

    #[test]
    fn empty_and_one_point_inputs_come_back_as_they_are() {
        assert!(m4_decimate(&[], (0.0, 1.0), 10).is_empty());
        assert_eq!(m4_decimate(&[[0.5, 2.0]], (0.0, 1.0), 10), vec![[0.5, 2.0]]);
        // A point outside the range: a short curve is not decimated at all.
        assert_eq!(m4_decimate(&[[5.0, 2.0]], (0.0, 1.0), 10), vec![[5.0, 2.0]]);
    }

    #[test]
    fn no_columns_or_no_range_leaves_the_curve_as_sampled() {
        let points = sampled(100, |x| x);
        assert_eq!(m4_decimate(&points, (0.0, 180.0), 0), points);
        assert_eq!(m4_decimate(&points, (1.0, 1.0), 5), points);
        assert_eq!(m4_decimate(&points, (0.0, f64::NAN), 5), points);
    }
}
