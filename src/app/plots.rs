//! The falloff plots beside the viewport, both models overlaid in their fixed colours. Curves
//! come from the f64 mirror through [`crate::falloff`], never from the GPU.

use eframe::egui;
use egui_plot::{Legend, Line, Plot, PlotPoints, VLine};

use crate::falloff::{self, Curve};
use crate::scene::Scene;
use crate::shading::Model;

use super::model_color;

/// The most points one curve may have.
pub const MAX_POINTS: usize = 2000;
/// Values below this are drawn at this height on the log axis.
const LOG_FLOOR: f64 = 1e-12;

/// Plot options.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct PlotSettings {
    /// Plot log10 of the value and label the axis in powers of ten.
    pub log_y: bool,
}

fn to_line(model: Model, curve: &Curve, log_y: bool) -> Line<'static> {
    let points = if log_y {
        falloff::log10_curve(curve, LOG_FLOOR).points
    } else {
        curve.points.clone()
    };
    // Phong is drawn wider, so that where the two curves coincide (Phong 8 against
    // Blinn-Phong 32) both stay visible.
    let width = match model {
        Model::Phong => 3.5,
        Model::BlinnPhong => 1.5,
    };
    Line::new(model.name(), PlotPoints::from(points))
        .color(model_color(model))
        .width(width)
}

fn y_label(log_y: bool) -> &'static str {
    if log_y {
        "log₁₀ specular"
    } else {
        "specular"
    }
}

fn format_y(value: f64, log_y: bool) -> String {
    if log_y {
        format!("1e{value:.0}")
    } else {
        format!("{value:.2}")
    }
}

/// Shows the angular falloff and the floor profile of both models.
pub fn show(ui: &mut egui::Ui, scene: &Scene, settings: &mut PlotSettings) {
    ui.horizontal(|ui| {
        ui.heading("Specular falloff");
        ui.checkbox(&mut settings.log_y, "log y");
    });
    let log_y = settings.log_y;
    let normalized = scene.material.normalized;
    let height = ((ui.available_height() - 60.0) / 2.0).max(120.0);

    ui.label("Angle α between V and the mirror direction R (plane of incidence)");
    Plot::new("angular falloff")
        .height(height)
        .legend(Legend::default())
        .x_axis_label("α (degrees)")
        .y_axis_label(y_label(log_y))
        .y_axis_formatter(move |mark, _| format_y(mark.value, log_y))
        .include_x(0.0)
        .include_x(180.0)
        .include_y(0.0)
        .show(ui, |plot| {
            for model in Model::ALL {
                let n = f64::from(scene.material.shininess(model));
                let curve = falloff::angular_falloff(model, n, normalized, MAX_POINTS);
                plot.line(to_line(model, &curve, log_y));
            }
            if let Some(cutoff) = falloff::cutoff_angle_deg(Model::Phong) {
                plot.vline(
                    VLine::new("Phong cut-off (90°)", cutoff)
                        .color(model_color(Model::Phong).gamma_multiply(0.6))
                        .style(egui_plot::LineStyle::dashed_loose()),
                );
            }
        });

    ui.label("Along the floor's centre line through the light's foot point");
    Plot::new("floor profile")
        .height(height)
        .legend(Legend::default())
        .x_axis_label("distance from the light's foot point")
        .y_axis_label(y_label(log_y))
        .y_axis_formatter(move |mark, _| format_y(mark.value, log_y))
        .include_y(0.0)
        .show(ui, |plot| {
            for model in Model::ALL {
                let curve = falloff::floor_profile(scene, model, MAX_POINTS);
                plot.line(to_line(model, &curve, log_y));
            }
            plot.vline(VLine::new("light's foot point", 0.0).color(egui::Color32::GRAY));
        });
}
