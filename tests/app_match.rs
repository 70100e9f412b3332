//! The Match section in the app: what each fit means, and a result marked stale once its inputs
//! change.

use crate::common;

use eframe::egui;
use egui_kittest::kittest::Queryable as _;

// Tall enough that the opened section, its result and its plot are all on screen.
const SIZE: egui::Vec2 = egui::vec2(1280.0, 1400.0);

#[test]
fn a_fit_is_marked_stale_when_the_light_moves_or_the_scene_resets() {
    let mut harness = common::app_harness(SIZE);
    harness.run();
    harness.get_by_label("Match Blinn-Phong to Phong").click();
    harness.run();
    // Each fit says in one line what it measures.
    harness.get_by_label_contains("Plane of incidence: the lobe's shape");
    harness.get_by_label_contains("Floor pixels: the highlight this camera");
    harness.get_by_label("Match: plane of incidence").click();
    harness.run();
    assert!(
        harness
            .query_by_label_contains("over plane of incidence")
            .is_some()
    );
    assert!(harness.query_by_label_contains("Stale").is_none());
    // Applying the fit changes only its output: the result stays current.
    harness.get_by_label("Use the fitted exponent").click();
    harness.run();
    assert!(harness.query_by_label_contains("Stale").is_none());
    harness.state_mut().scene.light.position.x = 1.5;
    harness.run();
    harness.get_by_label_contains("Stale");
    // Matching again makes it current; resetting the scene makes it stale again.
    harness.get_by_label("Match: plane of incidence").click();
    harness.run();
    assert!(harness.query_by_label_contains("Stale").is_none());
    harness.get_by_label("Reset scene").click();
    harness.run();
    harness.get_by_label_contains("Stale");
}
