//! The note a control shows when a typed value lay outside its range: the value is clamped (or,
//! when it is not a number, the last value kept), so nothing out of range enters the scene, and
//! the control says so instead of changing it silently.

use std::ops::RangeInclusive;

use eframe::egui;

/// Enforces `range` on `value` after `response`'s control changed it from `previous`, and
/// shows the note under the control while it stands (until the next in-range change).
pub fn enforce(
    ui: &mut egui::Ui,
    response: &egui::Response,
    name: &str,
    value: &mut f32,
    previous: f32,
    range: RangeInclusive<f32>,
) {
    // Keyed by the control's name: a slider's response takes its number field's id while
    // that has focus, so the response's id changes between the edit and the next frame.
    let id = ui.make_persistent_id(("clamp note", name));
    if response.changed() {
        let typed = *value;
        let (low, high) = (*range.start(), *range.end());
        let note = if !typed.is_finite() {
            *value = previous;
            Some(format!("{name}: {typed} is not a number; kept {previous}"))
        } else if range.contains(&typed) {
            None
        } else {
            *value = typed.clamp(low, high);
            Some(format!(
                "{name}: {typed} is outside {low}…{high}; clamped to {}",
                *value
            ))
        };
        match note {
            Some(note) => {
                ui.data_mut(|d| d.insert_temp(id, note));
            }
            None => ui.data_mut(|d| d.remove::<String>(id)),
        }
    }
    if let Some(note) = ui.data(|d| d.get_temp::<String>(id)) {
        ui.colored_label(egui::Color32::YELLOW, note);
    }
}
