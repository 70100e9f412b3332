//! A panel's background, painted around what covers it opaquely (the viewport's image) instead
//! of under it. egui blends every pixel it paints, and on a
//! software rasterizer each one costs: the opaque layer hides the fill under it anyway, so
//! painting that fill doubled those pixels' share of a frame for nothing. Measured by `bench`
//! section 6 on lavapipe: with the central panel's fill left from under the viewport image, a
//! shininess drag's frame gap went from 1.94–2.01 to 1.52–1.66 times the empty window's, and
//! the image then cost nothing measurable (75 ms against 74 ms with it unpainted). What the
//! window shows is unchanged (the snapshot tests).

use eframe::egui;

/// How far inside the opaque rect the fill still reaches: a thin rim of overdraw costs little and
/// keeps the fill under the covering rect's anti-aliased edge.
pub const OPAQUE_INSET: f32 = 2.0;

/// `frame` without its fill: the fill is painted by [`PanelFill`].
pub fn unfilled(frame: egui::Frame) -> egui::Frame {
    frame.fill(egui::Color32::TRANSPARENT)
}

/// A place reserved at the bottom of a panel for its background, filled once the frame knows
/// where the opaque viewport image is.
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

    /// Fills the panel, less `opaque` (the viewport image's rect, when one was painted; shrunk
    /// by [`OPAQUE_INSET`] so that its edge still has the fill under it).
    pub fn paint(self, ui: &egui::Ui, opaque: Option<egui::Rect>) {
        // Whole pixels, rounded inward: where two fill rects meet at a fraction of a pixel their
        // anti-aliased edges would leave a faint seam.
        let ppp = ui.ctx().pixels_per_point();
        let hole = opaque.map(|r| {
            let r = r.shrink(OPAQUE_INSET);
            egui::Rect::from_min_max((r.min * ppp).ceil() / ppp, (r.max * ppp).floor() / ppp)
        });
        let shapes: Vec<egui::Shape> = hole
            .map_or_else(|| vec![self.outer], |hole| around(self.outer, hole))
            .into_iter()
            .map(|r| egui::Shape::rect_filled(r, 0.0, self.color))
            .collect();
        ui.painter()
            .with_clip_rect(self.outer)
            .set(self.idx, egui::Shape::Vec(shapes));
    }
}

/// `outer` less `hole`, as up to four rects that do not overlap: the rows above and below the
/// hole across the whole width, and the columns beside it.
#[must_use]
pub fn around(outer: egui::Rect, hole: egui::Rect) -> Vec<egui::Rect> {
    let hole = hole.intersect(outer);
    if !hole.is_positive() {
        return vec![outer];
    }
    let rects = [
        egui::Rect::from_min_max(outer.min, egui::pos2(outer.max.x, hole.min.y)),
        egui::Rect::from_min_max(egui::pos2(outer.min.x, hole.max.y), outer.max),
        egui::Rect::from_min_max(
            egui::pos2(outer.min.x, hole.min.y),
            egui::pos2(hole.min.x, hole.max.y),
        ),
        egui::Rect::from_min_max(
            egui::pos2(hole.max.x, hole.min.y),
            egui::pos2(outer.max.x, hole.max.y),
        ),
    ];
    rects.into_iter().filter(egui::Rect::is_positive).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(x0: f32, y0: f32, x1: f32, y1: f32) -> egui::Rect {
        egui::Rect::from_min_max(egui::pos2(x0, y0), egui::pos2(x1, y1))
    }

    #[test]
    fn the_rects_around_a_hole_cover_the_rest_once() {
        let outer = rect(0.0, 0.0, 100.0, 80.0);
        let hole = rect(8.0, 30.0, 92.0, 72.0);
        let rects = around(outer, hole);
        assert_eq!(rects.len(), 4);
        let area: f32 = rects.iter().map(egui::Rect::area).sum();
        assert!((area - (outer.area() - hole.area())).abs() < 1e-3, "{area}");
        // None overlaps another or the hole; each lies in the outer rect.
        for (i, a) in rects.iter().enumerate() {
            assert!(outer.contains_rect(*a));
            assert!(!a.intersect(hole).is_positive(), "{a:?}");
            for b in &rects[i + 1..] {
                assert!(!a.intersect(*b).is_positive(), "{a:?} {b:?}");
            }
        }
        // A hole over the whole leaves nothing; one outside, the whole.
        assert!(around(outer, outer).is_empty());
        assert_eq!(around(outer, rect(200.0, 0.0, 300.0, 10.0)), vec![outer]);
    }
}
