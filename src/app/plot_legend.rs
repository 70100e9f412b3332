//! Plot legends drawn outside the plot's frame, as a row of entries above it. `egui_plot`'s own
//! legend sits inside the frame, in a corner, where it covers whatever data lies there (the
//! floor profile's inspected markers, the Report scatter's slowest variants).

use eframe::egui;
use egui_plot::MarkerShape;

/// How an entry's sample is drawn beside its name.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Swatch {
    /// A short line, for a curve.
    Line,
    /// A marker of this shape, for points.
    Marker(MarkerShape),
}

/// One entry of a legend: a name in its item's colour, with a sample of how it is drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct LegendEntry {
    /// The item's name, as the plot's hover text has it.
    pub name: String,
    /// The item's colour.
    pub color: egui::Color32,
    /// How the item is drawn.
    pub swatch: Swatch,
}

impl LegendEntry {
    /// An entry for a curve.
    #[must_use]
    pub fn line(name: impl Into<String>, color: egui::Color32) -> Self {
        Self {
            name: name.into(),
            color,
            swatch: Swatch::Line,
        }
    }

    /// An entry for points drawn as `shape`.
    #[must_use]
    pub fn marker(name: impl Into<String>, color: egui::Color32, shape: MarkerShape) -> Self {
        Self {
            name: name.into(),
            color,
            swatch: Swatch::Marker(shape),
        }
    }
}

/// The width of an entry's swatch, in points.
const SWATCH_WIDTH: f32 = 16.0;

/// Shows `entries` as a wrapped row, to be placed just above (or below) the plot it explains.
///
/// Each entry (swatch and name) is one widget, so a row wraps between entries and never past
/// the panel's edge: a gap added after an entry does not wrap and would widen the panel for the
/// frame, moving the viewport beside it.
pub fn legend_row(ui: &mut egui::Ui, entries: &[LegendEntry]) {
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing = egui::vec2(12.0, 2.0);
        for entry in entries {
            let galley = egui::WidgetText::from(egui::RichText::new(&entry.name).small())
                .into_galley(
                    ui,
                    Some(egui::TextWrapMode::Extend),
                    f32::INFINITY,
                    egui::TextStyle::Small,
                );
            let size = egui::vec2(
                SWATCH_WIDTH + 4.0 + galley.size().x,
                galley.size().y.max(12.0),
            );
            let (rect, response) = ui.allocate_exact_size(size, egui::Sense::hover());
            // Read out by screen readers (and found by tests) as the label it looks like.
            response
                .widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &entry.name));
            let swatch = egui::Rect::from_min_size(
                egui::pos2(rect.left(), rect.center().y - 6.0),
                egui::vec2(SWATCH_WIDTH, 12.0),
            );
            paint_swatch(ui.painter(), swatch, entry);
            let text_at = egui::pos2(
                swatch.right() + 4.0,
                rect.center().y - 0.5 * galley.size().y,
            );
            ui.painter()
                .galley(text_at, galley, ui.visuals().text_color());
        }
    });
}

fn paint_swatch(painter: &egui::Painter, rect: egui::Rect, entry: &LegendEntry) {
    let c = rect.center();
    let r = 4.5;
    let color = entry.color;
    match entry.swatch {
        Swatch::Line => {
            painter.hline(rect.x_range(), c.y, egui::Stroke::new(2.5, color));
        }
        Swatch::Marker(MarkerShape::Circle) => {
            painter.circle_filled(c, r, color);
        }
        Swatch::Marker(MarkerShape::Square) => {
            painter.rect_filled(
                egui::Rect::from_center_size(c, egui::vec2(2.0 * r, 2.0 * r)),
                0.0,
                color,
            );
        }
        Swatch::Marker(MarkerShape::Cross | MarkerShape::Plus | MarkerShape::Asterisk) => {
            let stroke = egui::Stroke::new(2.0, color);
            painter.line_segment([c + egui::vec2(-r, -r), c + egui::vec2(r, r)], stroke);
            painter.line_segment([c + egui::vec2(-r, r), c + egui::vec2(r, -r)], stroke);
        }
        Swatch::Marker(
            MarkerShape::Up | MarkerShape::Down | MarkerShape::Left | MarkerShape::Right,
        ) => {
            let points = vec![
                c + egui::vec2(0.0, -r),
                c + egui::vec2(r, r),
                c + egui::vec2(-r, r),
            ];
            painter.add(egui::Shape::convex_polygon(
                points,
                color,
                egui::Stroke::NONE,
            ));
        }
        Swatch::Marker(MarkerShape::Diamond) => {
            let points = vec![
                c + egui::vec2(0.0, -r),
                c + egui::vec2(r, 0.0),
                c + egui::vec2(0.0, r),
                c + egui::vec2(-r, 0.0),
            ];
            painter.add(egui::Shape::convex_polygon(
                points,
                color,
                egui::Stroke::NONE,
            ));
        }
    }
}
