//! The shininess slider: a logarithmic rail over [0, 1e7] as wide as the panel, with fine
//! control. Ten decades on one rail leave a few points per doubling, so the rail follows the
//! pointer's movement rather than its position (Shift-drag moves a tenth as fast), the arrow
//! keys step a tenth of a decade when it has focus, and so does the mouse wheel over it (a rail
//! without focus leaves the wheel to the panel's scrolling). A typed
//! field beside its label takes exact values.

use eframe::egui;

use crate::shading::MAX_SHININESS;

use super::clamp_note;

/// The smallest positive exponent on the rail; the rail's left end is 0.
const SMALLEST_POSITIVE: f64 = 1e-3;
/// One arrow key press or wheel notch: a tenth of a decade.
pub const STEP_DECADES: f64 = 0.1;
/// Shift-drag moves the value this much slower than a plain drag.
const FINE_DRAG: f64 = 0.1;
/// What egui reports as one wheel notch, in points.
const POINTS_PER_NOTCH: f64 = 50.0;

fn lowest_decade() -> f64 {
    SMALLEST_POSITIVE.log10()
}

fn highest_decade() -> f64 {
    MAX_SHININESS.log10()
}

/// The value moved by `decades` along the logarithmic rail: below the smallest positive
/// exponent it becomes 0, and it stays within [0, 1e7]. From 0 a step up lands on the
/// smallest positive exponent.
#[must_use]
pub fn moved_by_decades(value: f64, decades: f64) -> f64 {
    if decades == 0.0 || !value.is_finite() {
        return value;
    }
    if value < SMALLEST_POSITIVE {
        return if decades > 0.0 {
            SMALLEST_POSITIVE
        } else {
            0.0
        };
    }
    let decade = value.log10() + decades;
    if decade < lowest_decade() - 1e-9 {
        0.0
    } else {
        10f64.powf(decade.min(highest_decade())).min(MAX_SHININESS)
    }
}

/// Where `value` sits on the rail, 0 at the left end (0 and the smallest positive) to 1.
fn fraction_of(value: f64) -> f64 {
    if value <= SMALLEST_POSITIVE {
        return 0.0;
    }
    ((value.log10() - lowest_decade()) / (highest_decade() - lowest_decade())).clamp(0.0, 1.0)
}

/// The value at a fraction of the rail; the left end is 0.
fn value_at(fraction: f64) -> f64 {
    if fraction <= 0.0 {
        return 0.0;
    }
    let decade = lowest_decade() + fraction.min(1.0) * (highest_decade() - lowest_decade());
    10f64.powf(decade).min(MAX_SHININESS)
}

/// Shows the label and the typed field on one row, the rail across the full width below.
/// `label` also names the rail for screen readers and tests.
pub fn show(ui: &mut egui::Ui, value: &mut f32, label: egui::RichText, name: &str) {
    let previous = *value;
    let typed = ui
        .horizontal(|ui| {
            let label = ui.label(label);
            // No range on the field: a typed value outside [0, 1e7] reaches the note below.
            ui.add(egui::DragValue::new(value).speed(0.0).max_decimals(3))
                .labelled_by(label.id)
                .on_hover_text("Type an exact exponent")
        })
        .inner;
    clamp_note::enforce(
        ui,
        &typed,
        name,
        value,
        previous,
        0.0..=MAX_SHININESS as f32,
    );
    let height = ui.spacing().interact_size.y;
    let (rect, response) = ui.allocate_exact_size(
        egui::vec2(ui.available_width(), height),
        egui::Sense::click_and_drag(),
    );
    super::drag_probe::note(ui.ctx(), || format!("{name} rail"), rect);
    let mut current = f64::from(*value);
    let radius = 0.5 * height - 2.0;
    let rail = rect.shrink2(egui::vec2(radius, 0.0));
    let decades_per_point = (highest_decade() - lowest_decade()) / f64::from(rail.width());
    if response.dragged() {
        let fine = ui.input(|i| i.modifiers.shift);
        let speed = if fine { FINE_DRAG } else { 1.0 };
        let dx = f64::from(response.drag_delta().x);
        current = moved_by_decades(current, dx * decades_per_point * speed);
    } else if response.clicked()
        && let Some(pos) = response.interact_pointer_pos()
    {
        current = value_at(f64::from((pos.x - rail.left()) / rail.width()));
    }
    if response.clicked() || response.drag_started() {
        // A rail once clicked or dragged takes the wheel and the arrow keys (see below).
        response.request_focus();
    }
    if response.has_focus() {
        // The arrows step the value instead of moving the focus on.
        ui.memory_mut(|m| {
            m.set_focus_lock_filter(
                response.id,
                egui::EventFilter {
                    horizontal_arrows: true,
                    vertical_arrows: true,
                    ..Default::default()
                },
            );
        });
        let steps = ui.input(|i| {
            let up = i.num_presses(egui::Key::ArrowRight) + i.num_presses(egui::Key::ArrowUp);
            let down = i.num_presses(egui::Key::ArrowLeft) + i.num_presses(egui::Key::ArrowDown);
            up as f64 - down as f64
        });
        current = moved_by_decades(current, steps * STEP_DECADES);
    }
    if response.hovered() && response.has_focus() {
        // The wheel steps the value only over a rail that has focus (clicked, dragged or
        // tabbed to): scrolling the panel past a rail under the pointer must not change an
        // exponent. Over a focused rail the panel must not scroll at the same time.
        let scroll = ui.input_mut(|i| {
            let delta = i.smooth_scroll_delta.y;
            i.smooth_scroll_delta.y = 0.0;
            delta
        });
        let notches = f64::from(scroll) / POINTS_PER_NOTCH;
        current = moved_by_decades(current, notches * STEP_DECADES);
    }
    // Only a changed value is written back, so a value between the rail's points (a typed 0.0005)
    // survives an untouched frame.
    let changed = current.to_bits() != f64::from(*value).to_bits();
    if changed {
        *value = current as f32;
    }
    response.widget_info(|| egui::WidgetInfo::slider(ui.is_enabled(), f64::from(*value), name));
    if ui.is_rect_visible(rect) {
        let visuals = ui.style().interact(&response);
        let painter = ui.painter();
        let centre_y = rect.center().y;
        let rail_rect = egui::Rect::from_min_max(
            egui::pos2(rail.left(), centre_y - 2.0),
            egui::pos2(rail.right(), centre_y + 2.0),
        );
        painter.rect_filled(rail_rect, 2.0, ui.visuals().widgets.inactive.bg_fill);
        let x = rail.left() + rail.width() * fraction_of(f64::from(*value)) as f32;
        painter.circle(
            egui::pos2(x, centre_y),
            radius,
            visuals.bg_fill,
            visuals.fg_stroke,
        );
    }
    response.on_hover_text(
        "Drag (Shift: finer). Once clicked (it has focus), the wheel over it and the arrow \
         keys step a tenth of a decade; an unclicked rail lets the wheel scroll the panel",
    );
}

#[cfg(test)]
mod tests {
    // The ends of the rail are exact values: compared exactly on purpose.
    #![allow(clippy::float_cmp)]

    use super::*;

    #[test]
    fn ten_steps_are_one_decade() {
        let mut value = 16.0;
        for _ in 0..10 {
            value = moved_by_decades(value, STEP_DECADES);
        }
        assert!((value - 160.0).abs() < 1e-9, "{value}");
    }

    #[test]
    fn the_ends_are_zero_and_the_largest_exponent() {
        assert_eq!(moved_by_decades(0.0, STEP_DECADES), SMALLEST_POSITIVE);
        assert_eq!(moved_by_decades(SMALLEST_POSITIVE, -STEP_DECADES), 0.0);
        assert_eq!(moved_by_decades(0.0, -STEP_DECADES), 0.0);
        assert_eq!(moved_by_decades(MAX_SHININESS, STEP_DECADES), MAX_SHININESS);
        assert_eq!(value_at(0.0), 0.0);
        assert!((value_at(1.0) - MAX_SHININESS).abs() < 1e-3);
        assert!((fraction_of(value_at(0.37)) - 0.37).abs() < 1e-12);
    }
}
