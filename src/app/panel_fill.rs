//! A panel's background, painted around what covers it opaquely (the viewport's image) instead
//! of under it. egui blends every pixel it paints, and on a
//! software rasterizer each one costs: the opaque layer hides the fill under it anyway, so
//! painting that fill doubled those pixels' share of a frame for nothing. Measured by `bench`
//! section 6 on lavapipe: with the central panel's fill left from under the viewport image, a
//! shininess drag's frame gap went from 1.94–2.01 to 1.52–1.66 times the empty window's, and
//! the image then cost nothing measurable (75 ms against 74 ms with it unpainted). What the
//! window shows is unchanged (the snapshot tests).

use eframe::egui;

/// How far inside an opaque rect the fill still reaches: a thin rim of overdraw costs little and
/// keeps the fill under a covering rect's anti-aliased or rounded edge.
pub const OPAQUE_INSET: f32 = 2.0;

/// `frame` without its fill: the fill is painted by [`PanelFill`].
pub fn unfilled(frame: egui::Frame) -> egui::Frame {
    frame.fill(egui::Color32::TRANSPARENT)
}

/// A place reserved at the bottom of a panel for its background, filled once the frame knows
/// what covers the panel opaquely.
pub struct PanelFill {
    idx: egui::layers::ShapeIdx,
    outer: egui::Rect,
    color: egui::Color32,
}

impl PanelFill {
    /// Reserves the background's place, first thing inside the panel's `ui`; `frame` is the
    /// panel's own (filled) frame.
    #[must_use]
    pub fn reserve(ui: &egui::Ui, frame: egui::Frame) -> Self {
        Self {
            idx: ui.painter().add(egui::Shape::Noop),
            outer: ui.max_rect() + frame.inner_margin,
            color: frame.fill,
        }
    }

    /// Fills the panel, less the `opaque` rects (each shrunk by [`OPAQUE_INSET`], so a rounded
    /// corner of what covers it still has the fill under it).
    pub fn paint(self, ui: &egui::Ui, opaque: &[egui::Rect]) {
        // Whole pixels, rounded inward: where two fill rects meet at a fraction of a pixel their
        // anti-aliased edges would leave a faint seam.
        let ppp = ui.ctx().pixels_per_point();
        let holes: Vec<egui::Rect> = opaque
            .iter()
            .map(|r| {
                let r = r.shrink(OPAQUE_INSET);
                egui::Rect::from_min_max((r.min * ppp).ceil() / ppp, (r.max * ppp).floor() / ppp)
            })
            .collect();
        let shapes: Vec<egui::Shape> = around(self.outer, &holes)
            .into_iter()
            .map(|r| egui::Shape::rect_filled(r, 0.0, self.color))
            .collect();
        ui.painter()
            .with_clip_rect(self.outer)
            .set(self.idx, egui::Shape::Vec(shapes));
    }
}

/// `outer` less `holes`, as rects that do not overlap: band by band between the holes' top and
/// bottom edges, the stretches of each band no hole covers.
#[must_use]
pub fn around(outer: egui::Rect, holes: &[egui::Rect]) -> Vec<egui::Rect> {
    let holes: Vec<egui::Rect> = holes
        .iter()
        .map(|h| h.intersect(outer))
        .filter(egui::Rect::is_positive)
        .collect();
    let mut edges: Vec<f32> = vec![outer.min.y, outer.max.y];
    edges.extend(holes.iter().flat_map(|h| [h.min.y, h.max.y]));
    edges.sort_by(f32::total_cmp);
    edges.dedup();
    let mut rects = Vec::new();
    for band in edges.windows(2) {
        let (top, bottom) = (band[0], band[1]);
        // The holes across this band, left to right.
        let mut covered: Vec<(f32, f32)> = holes
            .iter()
            .filter(|h| h.min.y <= top && h.max.y >= bottom)
            .map(|h| (h.min.x, h.max.x))
            .collect();
        covered.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut x = outer.min.x;
        for (left, right) in covered.into_iter().chain([(outer.max.x, outer.max.x)]) {
            if left > x {
                rects.push(egui::Rect::from_min_max(
                    egui::pos2(x, top),
                    egui::pos2(left, bottom),
                ));
            }
            x = x.max(right);
        }
    }
    rects
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(x0: f32, y0: f32, x1: f32, y1: f32) -> egui::Rect {
        egui::Rect::from_min_max(egui::pos2(x0, y0), egui::pos2(x1, y1))
    }

    /// The rects lie in `outer`, overlap neither each other nor a hole, and cover `outer` less
    /// the holes (whose own overlaps `overlap` says).
    fn assert_covers(outer: egui::Rect, holes: &[egui::Rect], overlap: f32) {
        let rects = around(outer, holes);
        let area: f32 = rects.iter().map(egui::Rect::area).sum();
        let holes_area: f32 = holes.iter().map(|h| h.intersect(outer).area()).sum();
        let want = outer.area() - holes_area + overlap;
        assert!((area - want).abs() < 1e-3, "{area} against {want}");
        for (i, a) in rects.iter().enumerate() {
            assert!(outer.contains_rect(*a));
            assert!(
                holes.iter().all(|h| !a.intersect(*h).is_positive()),
                "{a:?}"
            );
            for b in &rects[i + 1..] {
                assert!(!a.intersect(*b).is_positive(), "{a:?} {b:?}");
            }
        }
    }

    #[test]
    fn the_rects_around_holes_cover_the_rest_once() {
        let outer = rect(0.0, 0.0, 100.0, 80.0);
        // The viewport: one hole inside the margin.
        assert_covers(outer, &[rect(8.0, 30.0, 92.0, 72.0)], 0.0);
        assert_eq!(around(outer, &[rect(8.0, 30.0, 92.0, 72.0)]).len(), 4);
        // Three plots stacked, and two side by side overlapping each other.
        let plots = [
            rect(8.0, 10.0, 92.0, 30.0),
            rect(8.0, 35.0, 92.0, 50.0),
            rect(8.0, 55.0, 92.0, 75.0),
        ];
        assert_covers(outer, &plots, 0.0);
        assert_covers(
            outer,
            &[rect(10.0, 10.0, 50.0, 40.0), rect(40.0, 20.0, 90.0, 60.0)],
            10.0 * 20.0,
        );
        // A hole over the whole leaves nothing; one outside, the whole; none, the whole.
        assert!(around(outer, &[outer]).is_empty());
        assert_eq!(around(outer, &[rect(200.0, 0.0, 300.0, 10.0)]), vec![outer]);
        assert_eq!(around(outer, &[]), vec![outer]);
    }
}
