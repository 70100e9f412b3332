//! Albedo against incidence as a PNG: the curve of each lobe from 0° to 89° in its colour, the
//! line at 1 (all the energy returned), the lobes' names and what the chart shows above it.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::albedo_curve::{ALBEDO_CAPTION, AlbedoCurve};
use super::plot_style::{BACKGROUND, FONT, GRID, GRID_MINOR, TEXT, WHITE, draw_header, render_png};

/// An albedo chart that could not be drawn.
#[derive(Debug, thiserror::Error)]
#[error("albedo chart: {0}")]
pub struct AlbedoChartError(String);

/// A curve's finite points, (incidence, albedo).
fn points(curve: &AlbedoCurve) -> Vec<(f64, f64)> {
    curve
        .incidence_deg
        .iter()
        .zip(&curve.estimates)
        .filter(|(_, e)| e.value.is_finite())
        .map(|(a, e)| (*a, e.value))
        .collect()
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    curves: &[(&AlbedoCurve, [u8; 3])],
    title: &str,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&BACKGROUND)?;
    let body = draw_header(root, title, ALBEDO_CAPTION)?;
    let top = curves
        .iter()
        .flat_map(|(c, _)| points(c))
        .map(|p| p.1)
        .fold(1.0, f64::max)
        * 1.1;
    let mut chart = ChartBuilder::on(&body)
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..90.0, 0.0..top)?;
    chart
        .configure_mesh()
        .x_desc("angle of incidence (degrees from the normal)")
        .y_desc("directional albedo")
        .axis_desc_style((FONT, 15).into_font().color(&TEXT))
        .label_style((FONT, 13).into_font().color(&TEXT))
        .axis_style(TEXT)
        .bold_line_style(GRID)
        .light_line_style(GRID_MINOR)
        .x_labels(10)
        .x_label_formatter(&|v| format!("{v:.0}"))
        .draw()?;
    chart
        .draw_series(LineSeries::new(
            [(0.0, 1.0), (90.0, 1.0)],
            WHITE.stroke_width(1),
        ))?
        .label("1: all the energy returned")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], WHITE.stroke_width(1)));
    for &(curve, [r, g, b]) in curves {
        let colour = RGBColor(r, g, b);
        chart
            .draw_series(LineSeries::new(points(curve), colour.stroke_width(3)))?
            .label(format!(
                "{} (error bound up to {:.1e})",
                curve.label,
                curve.worst_error()
            ))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(3))
            });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerLeft)
        .background_style(BACKGROUND.mix(0.9))
        .border_style(GRID)
        .label_font((FONT, 14).into_font().color(&TEXT))
        .draw()?;
    Ok(())
}

/// The curves, each in its colour (sRGB bytes), as a `width` × `height` image titled `title`.
///
/// # Errors
/// [`AlbedoChartError`] below the smallest chart size, or when plotters fails.
pub fn albedo_chart(
    curves: &[(&AlbedoCurve, [u8; 3])],
    title: &str,
    (width, height): (u32, u32),
) -> Result<image::RgbaImage, AlbedoChartError> {
    render_png(width, height, |root| draw(root, curves, title)).map_err(AlbedoChartError)
}
