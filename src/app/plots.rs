//! The falloff plots beside the viewport, both models overlaid in their fixed colours, with the
//! curves of each model file the view shows in its own colour. The built-in models' curves come
//! from the f64 mirror through [`crate::analysis`], never from the GPU; a model file's have no
//! mirror and come from the viewport's GPU in f32 ([`super::model_plots`]), named so.

use std::fmt::Write as _;

use eframe::egui;
use egui_plot::{Line, Plot, PlotPoints, PlotUi, Points, VLine};

use crate::analysis::PLOT_POINTS;
use crate::analysis::decimate::m4_decimate;
use crate::analysis::falloff::{self, Curve};
use crate::analysis::inspector::{Inspection, profile_coordinate};
use crate::analysis::matching::incidence_deg;
use crate::analysis::polar;
use crate::analysis::profile;
use crate::analysis::setup::LightSetup;
use crate::scene::Scene;
use crate::shading::Model;

use super::model_color;
use super::model_plots::{FileCurves, value_at};
use super::plot_legend::{LegendEntry, legend_row};

/// The id of the angular falloff plot (its memory holds the plot's frame, for tests).
pub const ANGULAR_PLOT: &str = "angular falloff";
/// The id of the floor-profile plot.
pub const PROFILE_PLOT: &str = "floor profile";
/// The id of the polar plot.
pub const POLAR_PLOT: &str = "polar lobes";
/// The inspected point's markers, as the plots and their legends name them.
const INSPECTED: [(Model, &str); 2] = [
    (Model::Phong, "inspected (Phong)"),
    (Model::BlinnPhong, "inspected (Blinn-Phong)"),
];

/// Both models' curves, the shown model files' curves, then `extra`, then the inspected point's
/// markers if there is one: the legend of each falloff plot, drawn above it so that it never
/// covers the data.
fn legend(ui: &mut egui::Ui, files: &[FileCurves], extra: &[LegendEntry], inspected: bool) {
    let mut entries: Vec<LegendEntry> = Model::ALL
        .iter()
        .map(|&m| LegendEntry::line(m.name(), model_color(m)))
        .chain(files.iter().map(|f| LegendEntry::line(&f.name, f.color)))
        .collect();
    entries.extend_from_slice(extra);
    if inspected {
        entries.extend(INSPECTED.iter().map(|&(m, name)| {
            LegendEntry::marker(name, model_color(m), egui_plot::MarkerShape::Diamond)
        }));
    }
    legend_row(ui, &entries);
}

/// Values below this are drawn at this height on the log axis.
const LOG_FLOOR: f64 = 1e-12;

/// Samples angular falloff curves for egui's frame cache (kept while drawn every frame).
#[derive(Default)]
struct AngularCurves;

impl egui::cache::ComputerMut<(Model, u64, bool), Curve> for AngularCurves {
    fn compute(&mut self, (model, shininess_bits, normalized): (Model, u64, bool)) -> Curve {
        falloff::angular_falloff(
            model,
            f64::from_bits(shininess_bits),
            normalized,
            PLOT_POINTS,
        )
    }
}

type AngularCache = egui::cache::FrameCache<Curve, AngularCurves>;

/// Plot options.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct PlotSettings {
    /// Plot log10 of the value and label the axis in powers of ten.
    pub log_y: bool,
}

fn to_y(value: f64, log_y: bool) -> f64 {
    if log_y {
        value.max(LOG_FLOOR).log10()
    } else {
        value
    }
}

/// `points` (in the plotted coordinates) cut down to `plot`'s resolution with
/// [`m4_decimate`]: at most about two points a pixel column of its visible x range, every
/// column's lowest and highest kept. The range and the width are the last frame's (the plot's
/// memory; its first frame has the bounds it was built with).
pub(super) fn at_plot_resolution(plot: &PlotUi<'_>, points: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    let transform = plot.transform();
    let bounds = transform.bounds();
    let (left, right) = (bounds.min()[0], bounds.max()[0]);
    let pixels = f64::from(transform.frame().width() * plot.ctx().pixels_per_point());
    if !(left.is_finite() && right.is_finite() && left < right && pixels >= 1.0) {
        return points;
    }
    let range = if plot.auto_bounds().x {
        // The plot fits its bounds to the data it is handed: over the last frame's bounds
        // alone, points beyond them would be dropped, the bounds fitted to what is left, and
        // the curve cut shorter frame by frame. The whole curve is visible then anyway.
        points
            .iter()
            .map(|p| p[0])
            .filter(|x| x.is_finite())
            .fold((left, right), |(lo, hi), x| (lo.min(x), hi.max(x)))
    } else {
        (left, right)
    };
    let columns = ((range.1 - range.0) / (right - left) * pixels).ceil() as usize;
    m4_decimate(&points, range, columns.max(1))
}

/// The points a curve is drawn with: its own points, with y mapped to log10 for a log-y plot.
fn drawn_points(curve: &Curve, log_y: bool) -> Vec<[f64; 2]> {
    if log_y {
        falloff::log10_curve(curve, LOG_FLOOR).points
    } else {
        curve.points.clone()
    }
}

/// A built-in model's curve, as `plot` draws it (y mapped for a log-y plot when `log_y`, at the
/// plot's resolution).
fn to_line(plot: &PlotUi<'_>, model: Model, curve: &Curve, log_y: bool) -> Line<'static> {
    // Phong is drawn wider, so that where the two curves coincide (Phong 8 against
    // Blinn-Phong 32) both stay visible.
    let width = match model {
        Model::Phong => 3.5,
        Model::BlinnPhong => 1.5,
    };
    let points = at_plot_resolution(plot, drawn_points(curve, log_y));
    Line::new(model.name(), PlotPoints::from(points))
        .color(model_color(model))
        .width(width)
        // egui_plot merges the points of each 1-pixel column into a vertical band and joins
        // neighbouring bands with a filled quad. Phong's cut-off puts a tall band at 90° (the
        // lobe's last values down to 0) next to the lone point at 180°: the quad between them
        // was a filled wedge over a range where the lobe is 0. A plain polyline draws the
        // vertical step as a step.
        .allow_band(false)
}

/// A model file's curve through `points` (as plotted: y mapped for a log-y plot), at `plot`'s
/// resolution.
fn file_line(plot: &PlotUi<'_>, file: &FileCurves, points: Vec<[f64; 2]>) -> Line<'static> {
    // A user's model may return NaN or Inf (the shipped unsafe Phong does, for the check to
    // find): such points are left out, not drawn (a NaN vertex breaks egui's tessellation).
    let points: Vec<[f64; 2]> = points
        .into_iter()
        .filter(|[x, y]| x.is_finite() && y.is_finite())
        .collect();
    let points = at_plot_resolution(plot, points);
    Line::new(file.name.clone(), PlotPoints::from(points))
        .color(file.color)
        .width(2.0)
        // As the built-in curves: a cut-off is drawn as a step, not a filled wedge.
        .allow_band(false)
}

fn marker(name: &str, model: Model, x: f64, y: f64) -> Points<'static> {
    Points::new(name.to_owned(), vec![[x, y]])
        .color(model_color(model))
        .radius(5.0)
        .shape(egui_plot::MarkerShape::Diamond)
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

/// Shows the angular falloff, the floor profile and the polar lobes of both models, with the
/// inspected point marked.
pub fn show(
    ui: &mut egui::Ui,
    scene: &Scene,
    settings: &mut PlotSettings,
    inspection: Option<&Inspection>,
    files: &[FileCurves],
) {
    ui.horizontal(|ui| {
        ui.heading("Specular falloff");
        ui.checkbox(&mut settings.log_y, "log y");
    });
    let log_y = settings.log_y;
    // Each plot has a line of title and one of legend above it.
    let height = ((ui.available_height() - 150.0) / 3.0).max(100.0);
    // The plots keep their height when a note (light below the floor, beyond its edge) adds
    // lines above them; the panel scrolls then, so the last plot is cut off nowhere.
    egui::ScrollArea::vertical()
        .auto_shrink(false)
        .show(ui, |ui| {
            for file in files {
                if let Some(error) = &file.error {
                    ui.colored_label(egui::Color32::YELLOW, error);
                }
            }
            angular_plot(ui, scene, log_y, height, inspection, files);
            profile_plot(ui, scene, log_y, height, inspection, files);
            polar_plot(ui, scene, height, files);
        });
}

fn angular_plot(
    ui: &mut egui::Ui,
    scene: &Scene,
    log_y: bool,
    height: f32,
    inspection: Option<&Inspection>,
    files: &[FileCurves],
) {
    let normalized = scene.material.normalized;
    let shininess = |model: Model| f64::from(scene.material.shininess(model));
    ui.label("Angle α between V and the mirror direction R (plane of incidence)");
    let hover_scene = scene.clone();
    let hover_files: Vec<(String, Curve)> = files
        .iter()
        .map(|f| (f.name.clone(), f.falloff.clone()))
        .collect();
    let cutoff_color = model_color(Model::Phong).gamma_multiply(0.6);
    legend(
        ui,
        files,
        &[LegendEntry::line("Phong cut-off (90°)", cutoff_color)],
        inspection.is_some(),
    );
    Plot::new(ANGULAR_PLOT)
        .id(egui::Id::unique(ANGULAR_PLOT))
        .height(height)
        .x_axis_label("α (degrees)")
        .y_axis_label(y_label(log_y))
        .y_axis_formatter(move |mark, _| format_y(mark.value, log_y))
        .label_formatter(move |hover| {
            // Both models' values at the hovered angle, whichever curve is nearest: from the
            // mirror and the files' full curves, never from the points drawn (cut down to the
            // plot's resolution).
            let (egui_plot::HoverPosition::NearDataPoint { position, .. }
            | egui_plot::HoverPosition::Elsewhere { position }) = hover;
            let alpha = position.x.clamp(0.0, 180.0);
            let value = |model: Model| {
                falloff::angular_value(
                    model,
                    alpha,
                    f64::from(hover_scene.material.shininess(model)),
                    hover_scene.material.normalized,
                )
            };
            let mut text = format!(
                "α = {alpha:.3}°\nPhong {:.5}\nBlinn-Phong {:.5}",
                value(Model::Phong),
                value(Model::BlinnPhong)
            );
            for (name, curve) in &hover_files {
                if let Some(y) = value_at(curve, alpha) {
                    let _ = write!(text, "\n{name} {y:.5}");
                }
            }
            Some(text)
        })
        .include_x(0.0)
        .include_x(180.0)
        .include_y(0.0)
        .show(ui, |plot| {
            for model in Model::ALL {
                // The angular curves depend on the exponent alone: a light or camera drag
                // reuses them from egui's frame cache instead of sampling them again.
                let key = (model, shininess(model).to_bits(), normalized);
                let curve = plot
                    .ctx()
                    .memory_mut(|m| m.caches.cache::<AngularCache>().get(key).clone());
                plot.line(to_line(plot, model, &curve, log_y));
            }
            for file in files {
                plot.line(file_line(plot, file, drawn_points(&file.falloff, log_y)));
            }
            if let Some(cutoff) = falloff::cutoff_angle_deg(Model::Phong) {
                plot.vline(
                    VLine::new("Phong cut-off (90°)", cutoff)
                        .color(cutoff_color)
                        .style(egui_plot::LineStyle::dashed_loose()),
                );
            }
            if let Some(i) = inspection {
                // Each model's point sits on its own curve: Phong at α, Blinn-Phong at 2θh.
                let phong = falloff::angular_value(
                    Model::Phong,
                    i.alpha_deg,
                    shininess(Model::Phong),
                    normalized,
                );
                let blinn_alpha = 2.0 * i.theta_h_deg;
                let blinn = falloff::angular_value(
                    Model::BlinnPhong,
                    blinn_alpha,
                    shininess(Model::BlinnPhong),
                    normalized,
                );
                plot.points(marker(
                    INSPECTED[0].1,
                    Model::Phong,
                    i.alpha_deg,
                    to_y(phong, log_y),
                ));
                plot.points(marker(
                    INSPECTED[1].1,
                    Model::BlinnPhong,
                    blinn_alpha,
                    to_y(blinn, log_y),
                ));
            }
        });
}

fn profile_plot(
    ui: &mut egui::Ui,
    scene: &Scene,
    log_y: bool,
    height: f32,
    inspection: Option<&Inspection>,
    files: &[FileCurves],
) {
    ui.label("Along the floor's centre line through the light's foot point");
    let curves = Model::ALL.map(|model| profile::floor_profile(scene, model, PLOT_POINTS));
    // An empty or dark profile says why, where the user looks for the curve.
    let setup = LightSetup::of(scene);
    let empty = curves.iter().all(|c| c.points.is_empty())
        && files.iter().all(|f| f.profile.points.is_empty());
    if let Some(setup) = setup
        && (empty || setup == LightSetup::BelowFloor)
    {
        ui.colored_label(egui::Color32::YELLOW, setup.explanation());
    }
    legend(
        ui,
        files,
        &[LegendEntry::line("light's foot point", egui::Color32::GRAY)],
        inspection.is_some(),
    );
    Plot::new(PROFILE_PLOT)
        .id(egui::Id::unique(PROFILE_PLOT))
        .height(height)
        .x_axis_label("distance from the light's foot point")
        // The line may only graze the floor (a light far off it): keep the axes from
        // collapsing to a point, which egui_plot refuses.
        .include_x(-1.0)
        .include_x(1.0)
        .include_y(f64::from(scene.material.specular_strength).max(1e-3))
        .y_axis_label(y_label(log_y))
        .y_axis_formatter(move |mark, _| format_y(mark.value, log_y))
        .include_y(0.0)
        .show(ui, |plot| {
            for (model, curve) in Model::ALL.into_iter().zip(&curves) {
                plot.line(to_line(plot, model, curve, log_y));
            }
            for file in files {
                plot.line(file_line(plot, file, drawn_points(&file.profile, log_y)));
            }
            plot.vline(VLine::new("light's foot point", 0.0).color(egui::Color32::GRAY));
            if let Some(i) = inspection {
                let s = profile_coordinate(scene, i.point);
                plot.points(marker(
                    INSPECTED[0].1,
                    Model::Phong,
                    s,
                    to_y(i.phong, log_y),
                ));
                plot.points(marker(
                    INSPECTED[1].1,
                    Model::BlinnPhong,
                    s,
                    to_y(i.blinn_phong, log_y),
                ));
            }
        });
}

fn polar_plot(ui: &mut egui::Ui, scene: &Scene, height: f32, files: &[FileCurves]) {
    let normalized = scene.material.normalized;
    let shininess = |model: Model| f64::from(scene.material.shininess(model));
    let incidence = incidence_deg(scene);
    // Below the floor there is no plane of incidence and no angle to name.
    if LightSetup::of(scene) == Some(LightSetup::BelowFloor) {
        ui.label("Polar lobes in the plane of incidence");
        ui.colored_label(egui::Color32::YELLOW, LightSetup::BelowFloor.explanation());
    } else {
        ui.label(format!(
            "Polar lobes in the plane of incidence, light at {incidence:.1}° from the normal"
        ));
    }
    legend(
        ui,
        files,
        &[LegendEntry::line("mirror direction", egui::Color32::GRAY)],
        false,
    );
    Plot::new(POLAR_PLOT)
        .id(egui::Id::unique(POLAR_PLOT))
        .height(height)
        .data_aspect(1.0)
        .x_axis_label("toward the mirror side")
        .y_axis_label("along the normal")
        .include_x(-1.0)
        .include_x(1.0)
        .include_y(0.0)
        .include_y(1.0)
        .show(ui, |plot| {
            if !incidence.is_finite() || incidence >= 90.0 {
                return;
            }
            for model in Model::ALL {
                let lobe =
                    polar::polar_lobe(model, shininess(model), normalized, incidence, PLOT_POINTS);
                // The lobe is a parametric curve: each visit of a column is decimated apart.
                let lobe = at_plot_resolution(plot, lobe);
                plot.line(
                    Line::new(model.name(), PlotPoints::from(lobe))
                        .color(model_color(model))
                        .width(2.0),
                );
            }
            for file in files {
                plot.line(file_line(plot, file, file.polar.clone()));
            }
            let [mx, my] = polar::mirror_direction(incidence);
            plot.line(
                Line::new(
                    "mirror direction",
                    PlotPoints::from(vec![[0.0, 0.0], [mx, my]]),
                )
                .color(egui::Color32::GRAY)
                .style(egui_plot::LineStyle::dashed_loose()),
            );
        });
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;

    // Exponents over the whole accepted range [0, 1e7]: log-spaced from 1e-3, and 0 itself.
    fn shininess() -> impl Strategy<Value = f64> {
        prop_oneof![
            1 => Just(0.0),
            9 => (-3.0f64..=7.0).prop_map(|e| 10f64.powf(e)),
        ]
    }

    proptest! {
        #[test]
        fn every_drawn_point_is_the_mirror_at_its_angle(n in shininess(), normalized: bool) {
            for model in Model::ALL {
                let curve = falloff::angular_falloff(model, n, normalized, PLOT_POINTS);
                for log_y in [false, true] {
                    let points = drawn_points(&curve, log_y);
                    prop_assert!(points.len() >= 2, "{model:?} n={n}: {} points", points.len());
                    for w in points.windows(2) {
                        prop_assert!(w[0][0] < w[1][0], "{model:?} n={n}: x not increasing {w:?}");
                    }
                    for &[x, y] in &points {
                        let mirror = falloff::angular_value(model, x, n, normalized);
                        prop_assert_eq!(
                            y.to_bits(),
                            to_y(mirror, log_y).to_bits(),
                            "{:?} n={} log_y={} at α={}: drawn {} vs mirror {}",
                            model, n, log_y, x, y, mirror
                        );
                    }
                }
            }
        }
    }
}
