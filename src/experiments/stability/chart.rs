//! The probe's chart: the largest error of each model and form against the shininess decade,
//! on a log scale with the 1/1024 tolerance drawn across, as PNG and SVG (`stability --plot`)
//! and as the points the app's Stability window plots.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{StabilityReport, TOLERANCE, decades};
use crate::experiments::plot_style::{
    BACKGROUND, FONT, GRID, GRID_MINOR, TEXT, WHITE, decade_label, render_png, render_svg,
};
use crate::shading::{Model, SpecForm};

/// Errors below this are drawn at it: a log axis cannot show 0, and this is far below any
/// difference an 8-bit target shows.
pub const ERROR_FLOOR: f64 = 1e-9;

/// A chart that could not be drawn.
#[derive(Debug, thiserror::Error)]
#[error("stability chart: {0}")]
pub struct StabilityChartError(String);

/// One curve: a model and form, its max abs error (well-conditioned cases, at least
/// [`ERROR_FLOOR`]) at each decade index that has cases.
#[derive(Clone, Debug, PartialEq)]
pub struct ErrorCurve {
    /// The model.
    pub model: Model,
    /// The WGSL form.
    pub form: SpecForm,
    /// (decade index into [`decades`], max abs error).
    pub points: Vec<(usize, f64)>,
}

impl ErrorCurve {
    /// "Phong, stable", as the legend names it.
    #[must_use]
    pub fn name(&self) -> String {
        format!("{}, {}", self.model.name(), self.form.name())
    }
}

/// The curves of `report`: each model in each probed form.
#[must_use]
pub fn error_curves(report: &StabilityReport) -> Vec<ErrorCurve> {
    let all = decades();
    let mut curves = Vec::new();
    for form in SpecForm::PROBED {
        for model in Model::ALL {
            let points = report
                .rows
                .iter()
                .filter(|r| r.model == model && r.form == form && r.well_conditioned > 0)
                .filter_map(|r| {
                    let index = all.iter().position(|d| *d == r.decade)?;
                    Some((index, r.max_abs.max(ERROR_FLOOR)))
                })
                .collect();
            curves.push(ErrorCurve {
                model,
                form,
                points,
            });
        }
    }
    curves
}

/// The short label of a decade on the x axis: its upper bound ("0", "1e-7", …, "1e7").
#[must_use]
pub fn decade_axis_label(index: usize) -> String {
    match decades().get(index) {
        Some(d) if d.hi == 0.0 => "0".to_owned(),
        Some(d) => format!("1e{}", d.hi.log10().round()),
        None => String::new(),
    }
}

/// The colour of a curve, in the chart and in the app's plot: the model's own colour for the
/// stable form, a lighter one for the naive form.
#[must_use]
pub fn curve_rgb(model: Model, form: SpecForm) -> [u8; 3] {
    let [r, g, b] = crate::scene::model_colors::model_rgb(model);
    match form {
        SpecForm::Stable => [r, g, b],
        _ => [r / 2 + 110, g / 2 + 110, b / 2 + 110],
    }
}

fn colour(model: Model, form: SpecForm) -> RGBColor {
    let [r, g, b] = curve_rgb(model, form);
    RGBColor(r, g, b)
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    report: &StabilityReport,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&BACKGROUND)?;
    let curves = error_curves(report);
    let top = curves
        .iter()
        .flat_map(|c| c.points.iter().map(|p| p.1))
        .fold(TOLERANCE, f64::max);
    let y_hi = 10f64.powf(top.log10().ceil().max(0.0));
    let last = decades().len() - 1;
    let mut chart = ChartBuilder::on(root)
        .caption(
            format!("Largest error against the f64 mirror: {}", report.adapter),
            (FONT, 17).into_font().color(&TEXT),
        )
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(0..last, (ERROR_FLOOR..y_hi).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("shininess n (upper end of each decade)")
        .y_desc("max abs error, well-conditioned cases")
        .axis_desc_style((FONT, 15).into_font().color(&TEXT))
        .label_style((FONT, 13).into_font().color(&TEXT))
        .axis_style(TEXT)
        .bold_line_style(GRID)
        .light_line_style(GRID_MINOR)
        .x_labels(last + 1)
        .x_label_formatter(&|i| decade_axis_label(*i))
        .y_label_formatter(&|v| decade_label(*v))
        .draw()?;
    chart
        .draw_series(LineSeries::new(
            [(0, TOLERANCE), (last, TOLERANCE)],
            WHITE.stroke_width(1),
        ))?
        .label("tolerance 1/1024")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], WHITE.stroke_width(1)));
    for curve in &curves {
        let c = colour(curve.model, curve.form);
        let width = if curve.form == SpecForm::Stable { 3 } else { 1 };
        chart
            .draw_series(LineSeries::new(curve.points.clone(), c.stroke_width(width)))?
            .label(curve.name())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(width))
            });
        chart.draw_series(curve.points.iter().map(|&p| Circle::new(p, 3, c.filled())))?;
    }
    chart
        .configure_series_labels()
        // Upper left: the naive form's large errors sit at the high decades, on the right.
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(BACKGROUND.mix(0.9))
        .border_style(GRID)
        .label_font((FONT, 14).into_font().color(&TEXT))
        .draw()?;
    Ok(())
}

/// The chart as an image.
///
/// # Errors
/// [`StabilityChartError`] below the smallest chart size, or when plotters fails.
pub fn stability_chart(
    report: &StabilityReport,
    width: u32,
    height: u32,
) -> Result<image::RgbaImage, StabilityChartError> {
    render_png(width, height, |root| draw(root, report)).map_err(StabilityChartError)
}

/// The chart as SVG text.
///
/// # Errors
/// As [`stability_chart`].
pub fn stability_chart_svg(
    report: &StabilityReport,
    width: u32,
    height: u32,
) -> Result<String, StabilityChartError> {
    render_svg(width, height, |root| draw(root, report)).map_err(StabilityChartError)
}
