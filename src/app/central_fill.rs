//! The central panel's background, painted around the viewport's image instead of under it.
//! egui blends every pixel it paints, and on a software rasterizer each one costs: the opaque
//! image hides the fill under it anyway, so painting that fill doubled the view's share of a
//! frame for nothing (measured by `bench` section 6: a shininess drag's frame gap over the
//! empty window's 1.96 and 1.87 with the fill under the image, 1.05 and 1.57 without, in
//! interleaved runs). What the window shows is unchanged.

use eframe::egui;

/// The central panel's frame: its margin, no fill (see [`CentralFill`]).
pub fn frame(style: &egui::Style) -> egui::Frame {
    egui::Frame::central_panel(style).fill(egui::Color32::TRANSPARENT)
}

/// A place reserved at the bottom of the central panel for its background, filled once the
/// frame knows where the opaque viewport image is.
pub struct CentralFill {
    idx: egui::layers::ShapeIdx,
    outer: egui::Rect,
    color: egui::Color32,
}

impl CentralFill {
    /// Reserves the background's place, first thing inside the central panel's `ui`.
    #[must_use]
    pub fn reserve(ui: &egui::Ui) -> Self {
        let panel = egui::Frame::central_panel(ui.style());
        Self {
            idx: ui.painter().add(egui::Shape::Noop),
            outer: ui.max_rect() + panel.inner_margin,
            color: panel.fill,
        }
    }

    /// Fills the panel, less `opaque` (the viewport image's rect, when one was painted).
    pub fn paint(self, ui: &egui::Ui, opaque: Option<egui::Rect>) {
        let rects = match opaque {
            Some(hole) => around(self.outer, hole),
            None => vec![self.outer],
        };
        let shapes: Vec<egui::Shape> = rects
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

    #[test]
    fn the_rects_around_a_hole_cover_the_rest_once() {
        let outer = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(100.0, 80.0));
        let hole = egui::Rect::from_min_max(egui::pos2(8.0, 30.0), egui::pos2(92.0, 72.0));
        let rects = around(outer, hole);
        assert_eq!(rects.len(), 4);
        let area: f32 = rects.iter().map(egui::Rect::area).sum();
        assert!((area - (outer.area() - hole.area())).abs() < 1e-3, "{area}");
        // None overlaps another or the hole; each lies in the outer rect.
        for (i, a) in rects.iter().enumerate() {
            assert!(outer.contains_rect(*a));
            assert!(!a.intersect(hole).is_positive());
            for b in &rects[i + 1..] {
                assert!(!a.intersect(*b).is_positive(), "{a:?} {b:?}");
            }
        }
        // A hole to the outer rect's edge leaves no empty strip; a hole outside, the whole.
        assert_eq!(around(outer, outer), Vec::<egui::Rect>::new());
        let away = egui::Rect::from_min_max(egui::pos2(200.0, 0.0), egui::pos2(300.0, 10.0));
        assert_eq!(around(outer, away), vec![outer]);
    }
}
