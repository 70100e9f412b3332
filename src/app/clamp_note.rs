//! The note a control shows when a typed value lay outside its range: the value is clamped (or,
//! when it is not a number, the last value kept), so nothing out of range enters the scene, and
//! the control says so instead of changing it silently.

use std::ops::RangeInclusive;

use eframe::egui;

/// Enforces `range` on `value` after `response`'s control changed it from `previous`, and
/// shows the note under the control while it stands: while the value is the one it set.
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
                ui.data_mut(|d| d.insert_temp(id, (note, value.to_bits())));
            }
            None => ui.data_mut(|d| d.remove::<(String, u32)>(id)),
        }
    }
    // The note speaks of the value it set: once the value is another (an undo, a preset, a
    // reset), it goes.
    match ui.data(|d| d.get_temp::<(String, u32)>(id)) {
        Some((note, noted)) if noted == value.to_bits() => {
            ui.colored_label(egui::Color32::YELLOW, note);
        }
        Some(_) => ui.data_mut(|d| d.remove::<(String, u32)>(id)),
        None => {}
    }
}
