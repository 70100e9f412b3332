//! The point inspector: the vectors N, L, V, R and H at a picked floor point, drawn in the plane
//! of N and L, with the angles and each model's specular value.

use eframe::egui;

use super::WindowEnv;
use crate::analysis::inspector::{Inspection, inspect};
use crate::app::model_color;
use crate::shading::Model;

const NAMES: [&str; 5] = ["N", "L", "V", "R", "H"];
/// The vectors drawn in the viewport, by index into [`NAMES`]: V points at the eye, so it
/// projects onto the point itself and is left out.
const VIEWPORT_VECTORS: [usize; 4] = [0, 1, 3, 4];
/// The radius of the inspected point's disc in the viewport, in points.
pub const VIEWPORT_MARKER_RADIUS: f32 = 5.0;
/// The length of the viewport's arrows in the world, as a share of the eye's distance to the
/// point: short arrows of about the same size on screen wherever the point is.
const ARROW_SHARE: f64 = 0.12;
/// The inspector window's title and id.
pub const INSPECTOR_WINDOW: &str = "Inspector";
/// The window's largest width: it fits in the plots panel beside the viewport.
const MAX_WIDTH: f32 = 320.0;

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

    /// Shows the window while a point is picked; closing it drops the point. It opens beside
    /// the viewport, at the bottom of the plots panel on its right (over the polar plot, the
    /// one plot that does not mark the point), so that the marked point stays in sight.
    pub fn show(&mut self, ui: &egui::Ui, env: &WindowEnv<'_>) {
        let Some(inspection) = self.inspection(env.scene) else {
            return;
        };
        let content = ui.ctx().content_rect();
        let bottom = env.viewport_rect.map_or(content.bottom(), |r| r.bottom());
        let mut open = true;
        egui::Window::new(INSPECTOR_WINDOW)
            .id(egui::Id::unique(INSPECTOR_WINDOW))
            .open(&mut open)
            .pivot(egui::Align2::RIGHT_BOTTOM)
            .default_pos(egui::pos2(content.right() - 8.0, bottom - 8.0))
            .max_width(MAX_WIDTH)
            .resizable(false)
            .show(ui.ctx(), |ui| contents(ui, &inspection));
        if !open {
            self.point = None;
        }
    }
}

/// Marks the inspected point in the viewport: a disc at the point and N, L, R and H as short
/// arrows from it, labelled, each in the window's colour. `to_screen` maps a world point to
/// the screen with the renderer's camera (None behind the eye).
pub fn paint_in_viewport(
    painter: &egui::Painter,
    inspection: &Inspection,
    eye: glam::DVec3,
    to_screen: impl Fn(glam::DVec3) -> Option<egui::Pos2>,
) {
    let Some(origin) = to_screen(inspection.point) else {
        return;
    };
    let length = ARROW_SHARE * eye.distance(inspection.point);
    let vectors = [
        inspection.n,
        inspection.l,
        inspection.v,
        inspection.r,
        inspection.h,
    ];
    for i in VIEWPORT_VECTORS {
        let v = vectors[i];
        if v == glam::DVec3::ZERO {
            continue;
        }
        let Some(tip) = to_screen(inspection.point + length * v) else {
            continue;
        };
        // A dark outline under each arrow keeps it legible on the bright highlight.
        painter.arrow(
            origin,
            tip - origin,
            egui::Stroke::new(4.0, egui::Color32::BLACK),
        );
        painter.arrow(
            origin,
            tip - origin,
            egui::Stroke::new(2.0, vector_color(i)),
        );
        let away = (tip - origin).normalized() * 8.0;
        painter.text(
            tip + away,
            egui::Align2::CENTER_CENTER,
            NAMES[i],
            egui::FontId::proportional(14.0),
            vector_color(i),
        );
    }
    painter.circle(
        origin,
        VIEWPORT_MARKER_RADIUS,
        egui::Color32::WHITE,
        egui::Stroke::new(1.5, egui::Color32::BLACK),
    );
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
