//! The side panel: every control edits the [`Scene`] directly, so a change shows in the viewport
//! and the plots in the same frame.

use eframe::egui;

use crate::scene::{Camera, ColorMode, Light, Material, Scene, View, ViewMode};
use crate::shading::{MAX_SHININESS, Model};

use super::model_color;

/// Shows the controls; returns true when "Save screenshot" was clicked.
pub fn show(ui: &mut egui::Ui, scene: &mut Scene) -> bool {
    view_controls(ui, &mut scene.view);
    ui.separator();
    model_controls(ui, scene);
    ui.separator();
    light_controls(ui, &mut scene.light);
    ui.separator();
    ui.label("Colour");
    ui.horizontal(|ui| {
        for mode in ColorMode::ALL {
            ui.selectable_value(&mut scene.color_mode, mode, mode.name());
        }
    });
    ui.checkbox(&mut scene.show_light_marker, "Show light marker");
    ui.separator();
    material_controls(ui, &mut scene.material);
    ui.separator();
    ui.horizontal(|ui| {
        ui.label("Camera");
        if ui.button("Reset camera").clicked() {
            scene.camera = Camera::default();
        }
    });
    ui.label("Drag: orbit · wheel: zoom · W A S D: fly");
    ui.separator();
    let save = ui
        .button("Save screenshot")
        .on_hover_text("Writes the viewport as a new PNG in the working folder (Ctrl+S)")
        .clicked();
    if ui.button("Reset scene").clicked() {
        *scene = Scene::default();
    }
    save
}

fn view_controls(ui: &mut egui::Ui, view: &mut View) {
    ui.label("View (keys 1–4)");
    ui.horizontal_wrapped(|ui| {
        for mode in ViewMode::ALL {
            ui.selectable_value(&mut view.mode, mode, mode.name());
        }
    });
    match view.mode {
        ViewMode::Wipe => {
            ui.add(
                egui::Slider::new(&mut view.wipe_position, 0.0..=1.0)
                    .text("divider")
                    .clamping(egui::SliderClamping::Always),
            );
        }
        ViewMode::Difference => {
            ui.add(
                egui::Slider::new(&mut view.difference_scale, 0.001..=1.0)
                    .logarithmic(true)
                    .text("heat-map scale")
                    .clamping(egui::SliderClamping::Always),
            );
        }
        ViewMode::Single | ViewMode::SideBySide => {}
    }
}

fn model_controls(ui: &mut egui::Ui, scene: &mut Scene) {
    ui.horizontal(|ui| {
        ui.label("Model (B)");
        for model in Model::ALL {
            let text = egui::RichText::new(model.name()).color(model_color(model));
            ui.selectable_value(&mut scene.model, model, text);
        }
    });
    for model in Model::ALL {
        let label =
            egui::RichText::new(format!("{} shininess", model.name())).color(model_color(model));
        ui.add_enabled_ui(model == Model::Phong || !scene.material.link, |ui| {
            shininess_slider(ui, scene.material.shininess_mut(model), label);
        });
    }
    ui.horizontal(|ui| {
        ui.checkbox(&mut scene.material.link, "link: Blinn-Phong =");
        ui.add(
            egui::DragValue::new(&mut scene.material.link_ratio)
                .range(0.01..=100.0)
                .speed(0.01)
                .suffix(" × Phong"),
        );
    });
}

/// A logarithmic slider over [0, 1e7]; its value field accepts a typed number, clamped to the
/// accepted range so that nothing outside the contract enters.
fn shininess_slider(ui: &mut egui::Ui, value: &mut f32, label: egui::RichText) {
    ui.add(
        egui::Slider::new(value, 0.0..=MAX_SHININESS as f32)
            .text(label)
            .logarithmic(true)
            .smallest_positive(1e-3)
            .clamping(egui::SliderClamping::Always)
            .max_decimals(3),
    );
}

fn light_controls(ui: &mut egui::Ui, light: &mut Light) {
    ui.horizontal(|ui| {
        ui.label("Light position");
        if ui.button("Reset").clicked() {
            *light = Light::default();
        }
    });
    // x and z span the floor and beyond; y reaches below it (-0.5) to show the contract's
    // cut-off. Typed values are clamped too: NaN or 1e30 never reach the scene.
    let axes: [(&str, f32, f32); 3] = [
        ("light x", -20.0, 20.0),
        ("light y", -2.0, 20.0),
        ("light z", -20.0, 20.0),
    ];
    for (i, (name, min, max)) in axes.into_iter().enumerate() {
        ui.add(
            egui::Slider::new(&mut light.position[i], min..=max)
                .text(name)
                .drag_value_speed(0.01)
                .clamping(egui::SliderClamping::Always),
        );
    }
}

fn material_controls(ui: &mut egui::Ui, material: &mut Material) {
    egui::CollapsingHeader::new("Material")
        .default_open(false)
        .show(ui, |ui| {
            ui.add(egui::Slider::new(&mut material.ambient, 0.0..=1.0).text("ambient"));
            ui.add(
                egui::Slider::new(&mut material.specular_strength, 0.0..=2.0)
                    .text("specular strength"),
            );
            ui.checkbox(&mut material.normalized, "Energy-normalized lobes");
            if ui.button("Reset material").clicked() {
                *material = Material::default();
            }
        });
}
