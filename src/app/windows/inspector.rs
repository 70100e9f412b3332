//! The point inspector: the vectors N, L, V, R and H at a picked floor point, drawn in the plane
//! of N and L, with the angles and each model's specular value.

use eframe::egui;

use super::WindowEnv;
use crate::analysis::inspector::{Inspection, inspect};
use crate::app::model_color;
use crate::shading::Model;

const NAMES: [&str; 5] = ["N", "L", "V", "R", "H"];

fn vector_color(i: usize) -> egui::Color32 {
    match i {
        0 => egui::Color32::from_gray(220),
        1 => egui::Color32::from_rgb(255, 220, 90),
        2 => egui::Color32::from_rgb(120, 220, 120),
        3 => model_color(Model::Phong),
        _ => model_color(Model::BlinnPhong),
    }
}

/// The inspector: the floor point under inspection, if any.
#[derive(Default)]
pub struct InspectorWindow {
    /// The picked floor point; None closes the window.
    pub point: Option<glam::DVec3>,
}

impl InspectorWindow {
    /// The inspection of the picked point in the current scene, for the window and the plots.
    #[must_use]
    pub fn inspection(&self, scene: &crate::scene::Scene) -> Option<Inspection> {
        self.point.map(|p| inspect(scene, p))
    }

    /// Shows the window while a point is picked; closing it drops the point.
    pub fn show(&mut self, ui: &egui::Ui, env: &WindowEnv<'_>) {
        let Some(inspection) = self.inspection(env.scene) else {
            return;
        };
        let mut open = true;
        egui::Window::new("Inspector")
            .open(&mut open)
            .default_pos(egui::pos2(320.0, 80.0))
            .resizable(false)
            .show(ui.ctx(), |ui| contents(ui, &inspection));
        if !open {
            self.point = None;
        }
    }
}

/// The inspection of a point, drawn in `ui`.
fn contents(ui: &mut egui::Ui, inspection: &Inspection) {
    let p = inspection.point;
    ui.label(format!("point ({:.3}, {:.3}, {:.3})", p.x, p.y, p.z));
    ui.label(format!(
        "α (V to R) = {:.3}°   θh (N to H) = {:.3}°",
        inspection.alpha_deg, inspection.theta_h_deg
    ));
    ui.label(
        egui::RichText::new(format!("Phong specular {:.5}", inspection.phong))
            .color(model_color(Model::Phong)),
    );
    ui.label(
        egui::RichText::new(format!(
            "Blinn-Phong specular {:.5}",
            inspection.blinn_phong
        ))
        .color(model_color(Model::BlinnPhong)),
    );
    let (rect, _) = ui.allocate_exact_size(egui::vec2(220.0, 130.0), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 4.0, egui::Color32::from_gray(24));
    let origin = egui::pos2(rect.center().x, rect.bottom() - 12.0);
    let scale = rect.height() - 24.0;
    // The surface line, then each vector: N points up, L's side is to the right.
    painter.hline(
        rect.x_range(),
        origin.y,
        egui::Stroke::new(1.0, egui::Color32::from_gray(110)),
    );
    for (i, v) in inspection.in_plane.iter().enumerate() {
        if !(v[0].is_finite() && v[1].is_finite()) {
            continue;
        }
        let tip = origin + egui::vec2(v[1] as f32, -(v[0] as f32)) * scale;
        painter.arrow(
            origin,
            tip - origin,
            egui::Stroke::new(2.0, vector_color(i)),
        );
        painter.text(
            tip,
            egui::Align2::CENTER_BOTTOM,
            NAMES[i],
            egui::FontId::proportional(13.0),
            vector_color(i),
        );
    }
    ui.small("In the plane of N and L; vectors out of it are drawn projected.");
}
