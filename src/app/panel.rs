//! The side panel: every control edits the [`Scene`] directly, so a change shows in the viewport
//! and the plots in the same frame.

use eframe::egui;
use eframe::egui::AtomExt as _;

use crate::scene::{Camera, ColorMode, Floor, Light, Material, ModelChoice, Scene, View, ViewMode};
use crate::shading::Model;

use super::choice_labels::{Resolved, all_choices, choice_label};
use super::dialogs::{DialogPurpose, DialogRequest, FileDialogs};
use super::panel_env::{PanelEnv, PanelRequest, PanelSection};
use super::{clamp_note, model_color, shininess_slider};

/// The room a picker leaves for its label ("Right"), its arrow, padding and spacing, in points.
const PICKER_LABEL_ROOM: f32 = 100.0;

/// The panel's first controls: the view mode and what each side shows (the model picker with
/// the loaded model files, the left and right of a pair, the exponents of the built-in models
/// shown).
#[derive(Default)]
pub struct ViewControls;

impl PanelSection for ViewControls {
    fn ui(&mut self, ui: &mut egui::Ui, env: &mut PanelEnv<'_>) {
        view_controls(ui, &mut env.scene.view);
        ui.separator();
        model_controls(ui, env.scene, env.models);
    }
}

/// The scene's other controls: light, colour, floor, material, camera, and the screenshot and
/// reset buttons.
#[derive(Default)]
pub struct SceneControls;

impl PanelSection for SceneControls {
    fn ui(&mut self, ui: &mut egui::Ui, env: &mut PanelEnv<'_>) {
        let scene = &mut *env.scene;
        light_controls(ui, &mut scene.light);
        ui.separator();
        // The heat map is written unencoded: the colour mode does not apply to it.
        if scene.view.mode != ViewMode::Difference {
            ui.label("Colour");
            ui.horizontal(|ui| {
                for mode in ColorMode::ALL {
                    ui.selectable_value(&mut scene.color_mode, mode, mode.name());
                }
            });
        }
        ui.checkbox(&mut scene.show_light_marker, "Show light marker");
        ui.separator();
        floor_controls(ui, &mut scene.floor, env.dialogs);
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
        if ui
            .button("Save screenshot")
            .on_hover_text("Writes the viewport as a new PNG in the working folder (F12)")
            .clicked()
        {
            env.requests.push(PanelRequest::Screenshot);
        }
        if ui
            .button("Reset scene")
            .on_hover_text("Back to the chapter's scene; Ctrl+Z undoes it")
            .clicked()
        {
            *env.scene = Scene::default();
            // Reset asks nothing, because it can be undone: say so where the user looks.
            env.say("scene reset to the chapter's defaults; Ctrl+Z undoes it");
        }
    }
}

/// The buttons that open the Stability and Report windows.
#[derive(Default)]
pub struct WindowButtons;

impl PanelSection for WindowButtons {
    fn ui(&mut self, ui: &mut egui::Ui, env: &mut PanelEnv<'_>) {
        ui.horizontal_wrapped(|ui| {
            if ui.button("Stability…").clicked() {
                env.requests.push(PanelRequest::OpenStability);
            }
            if ui.button("Report…").clicked() {
                env.requests.push(PanelRequest::OpenReport);
            }
            if ui.button("BRDF slice…").clicked() {
                env.requests.push(PanelRequest::OpenBrdfSlice);
            }
            if ui.button("Albedo…").clicked() {
                env.requests.push(PanelRequest::OpenAlbedo);
            }
            if ui.button("BRDF lobe 3D…").clicked() {
                env.requests.push(PanelRequest::OpenLobe3d);
            }
        });
    }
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
            slider_under_its_name(
                ui,
                "heat-map scale",
                egui::Slider::new(&mut view.difference_scale, 0.001..=1.0)
                    .logarithmic(true)
                    .clamping(egui::SliderClamping::Always),
            );
        }
        ViewMode::Single | ViewMode::SideBySide => {}
    }
}

fn model_controls(ui: &mut egui::Ui, scene: &mut Scene, models: &Resolved) {
    // The model buttons act on the single view only; the other views choose Left and Right.
    if scene.view.mode != ViewMode::Single {
        pair_and_exponents(ui, scene, models);
        return;
    }
    ui.horizontal_wrapped(|ui| {
        ui.label("Model (B)");
        for model in Model::ALL {
            let text = egui::RichText::new(model.name()).color(model_color(model));
            let selected = scene.model == model && scene.shown_model_file.is_none();
            if ui.selectable_label(selected, text).clicked() {
                scene.model = model;
                scene.shown_model_file = None;
            }
        }
        // The loaded model files join the single view's picker.
        if scene.view.mode == ViewMode::Single {
            for index in 0..scene.model_files.len() {
                let (name, color) = choice_label(ModelChoice::File(index), models);
                let text = egui::RichText::new(name).color(color);
                if ui
                    .selectable_label(scene.shown_model_file == Some(index), text)
                    .clicked()
                {
                    scene.shown_model_file = Some(index);
                }
            }
        }
    });
    pair_and_exponents(ui, scene, models);
}

/// The left and right of a pair (where the view shows one), then the exponents of the
/// built-in models shown and their link.
fn pair_and_exponents(ui: &mut egui::Ui, scene: &mut Scene, models: &Resolved) {
    // The difference view's pair (left − right) is chosen once there are model files to
    // choose from.
    let pair = match scene.view.mode {
        ViewMode::SideBySide | ViewMode::Wipe => true,
        ViewMode::Difference => !scene.model_files.is_empty(),
        ViewMode::Single => false,
    };
    if pair {
        let choices = all_choices(scene);
        for (side, choice) in [
            ("Left", &mut scene.view.left),
            ("Right", &mut scene.view.right),
        ] {
            let (name, color) = choice_label(*choice, models);
            // A long name is cut short with an ellipsis, whole on hover: the picker keeps one
            // line and its label.
            let text_width = (ui.available_width() - PICKER_LABEL_ROOM).max(60.0);
            egui::ComboBox::from_label(side)
                .truncate()
                .selected_text(
                    egui::RichText::new(&name)
                        .color(color)
                        .atom_max_width(text_width)
                        .atom_shrink(true),
                )
                .show_ui(ui, |ui| {
                    for option in &choices {
                        let (name, color) = choice_label(*option, models);
                        ui.selectable_value(
                            choice,
                            *option,
                            egui::RichText::new(name).color(color),
                        );
                    }
                })
                .response
                .on_hover_text(name);
        }
    }
    // Only the exponents of the built-in models the view shows: a Blinn-Phong-only view has no
    // Phong exponent to set (B brings it back).
    let shown: Vec<Model> = scene
        .choices_shown()
        .into_iter()
        .filter_map(|c| match c {
            ModelChoice::Builtin(model) => Some(model),
            ModelChoice::File(_) => None,
        })
        .collect();
    for model in Model::ALL.into_iter().filter(|m| shown.contains(m)) {
        let name = format!("{} shininess", model.name());
        let label = egui::RichText::new(&name).color(model_color(model));
        ui.add_enabled_ui(model == Model::Phong || !scene.material.link, |ui| {
            shininess_slider::show(ui, scene.material.shininess_mut(model), label, &name);
        });
    }
    if shown.len() < 2 {
        return;
    }
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut scene.material.link, "link: Blinn-Phong =");
        ui.add(
            egui::DragValue::new(&mut scene.material.link_ratio)
                .range(0.01..=100.0)
                .speed(0.01)
                .suffix(" × Phong"),
        );
    });
}

fn light_controls(ui: &mut egui::Ui, light: &mut Light) {
    ui.horizontal(|ui| {
        ui.label("Light position");
        if ui.button("Reset").clicked() {
            *light = Light::default();
        }
    });
    // x and z span the floor and beyond; y reaches below it (-0.5) to show the contract's
    // cut-off. Typed values are clamped too, and say so: NaN or 1e30 never reach the scene.
    let axes: [(&str, f32, f32); 3] = [
        ("light x", -20.0, 20.0),
        ("light y", -2.0, 20.0),
        ("light z", -20.0, 20.0),
    ];
    for (i, (name, min, max)) in axes.into_iter().enumerate() {
        let previous = light.position[i];
        // The slider leaves a typed value as typed, so that the note can name it.
        let response = ui.add(
            egui::Slider::new(&mut light.position[i], min..=max)
                .text(name)
                .drag_value_speed(0.01)
                .clamping(egui::SliderClamping::Never),
        );
        super::drag_probe::note(ui.ctx(), || name.to_owned(), response.rect);
        clamp_note::enforce(
            ui,
            &response,
            name,
            &mut light.position[i],
            previous,
            min..=max,
        );
    }
}

fn material_controls(ui: &mut egui::Ui, material: &mut Material) {
    egui::CollapsingHeader::new("Material")
        .default_open(false)
        .show(ui, |ui| {
            ui.add(egui::Slider::new(&mut material.ambient, 0.0..=1.0).text("ambient"));
            slider_under_its_name(
                ui,
                "specular strength",
                egui::Slider::new(&mut material.specular_strength, 0.0..=2.0),
            );
            ui.checkbox(&mut material.normalized, "Energy-normalized lobes");
            if ui.button("Reset material").clicked() {
                *material = Material::default();
            }
        });
}

fn floor_controls(ui: &mut egui::Ui, floor: &mut Floor, dialogs: &mut FileDialogs) {
    ui.checkbox(&mut floor.textured, "Textured floor");
    // An untextured floor has no texture to choose: its rows stay hidden.
    if !floor.textured {
        return;
    }
    // Wrapped: in a narrow panel Choose… goes to the next row, not under the panel's edge.
    ui.horizontal_wrapped(|ui| {
        let label = ui.label("Texture");
        // The text being typed lives in egui's memory until the field loses focus; only then
        // does it enter the scene (so half a path never reaches the renderer).
        let id = ui.make_persistent_id("texture path");
        let mut text = ui
            .data_mut(|d| d.get_temp::<String>(id))
            .unwrap_or_else(|| {
                floor
                    .texture_path
                    .as_ref()
                    .map(|p| p.display().to_string())
                    .unwrap_or_default()
            });
        let edit = ui
            .add(
                egui::TextEdit::singleline(&mut text)
                    .hint_text("embedded wood")
                    .desired_width(115.0),
            )
            .labelled_by(label.id);
        if edit.lost_focus() {
            let trimmed = text.trim();
            floor.texture_path = (!trimmed.is_empty()).then(|| std::path::PathBuf::from(trimmed));
            ui.data_mut(|d| d.remove::<String>(id));
        } else if edit.has_focus() {
            ui.data_mut(|d| d.insert_temp(id, text));
        }
        dialogs.button(ui, "Choose…", || DialogRequest {
            purpose: DialogPurpose::FloorTexture,
            folder: floor
                .texture_path
                .as_ref()
                .and_then(|p| p.parent())
                .filter(|p| !p.as_os_str().is_empty())
                .map(std::path::Path::to_path_buf),
            file_name: None,
        });
    });
    dialogs.show_status(ui, |p| p == DialogPurpose::FloorTexture);
    slider_under_its_name(
        ui,
        "texture repeats",
        egui::Slider::new(&mut floor.texture_repeat, 0.5..=50.0)
            .logarithmic(true)
            .clamping(egui::SliderClamping::Always),
    );
}

/// `slider` with its name on the row above: beside the rail a long name would push the
/// slider's number past the edge of a narrow panel. The slider is labelled by it (screen readers
/// and tests find it by its name).
fn slider_under_its_name(ui: &mut egui::Ui, name: &str, slider: egui::Slider<'_>) {
    let label = ui.label(name);
    ui.add(slider).labelled_by(label.id);
}
