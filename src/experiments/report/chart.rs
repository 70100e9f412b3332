//! The report's log-log chart of error against run time, drawn with `plotters` as report.png
//! and report.svg: a title naming the scene's size and the adapter, axis titles with units,
//! labelled decades, a legend beside the plot (never over the data) naming every variant by
//! colour and marker, the Pareto front, and the shipped variant ringed. The palette names each
//! variant's colour in the Markdown too.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{Report, ReportError, VariantResult, pareto_front};
use crate::experiments::plot_style::{
    BACKGROUND, FONT, GRID, GRID_MINOR, TEXT, WHITE as FRONT, decade_label, render_png, render_svg,
};
use crate::gpu::timing::TimingMethod;

// The chart palette: colour-blind-friendly hues first, none white or grey (the front line and
// the axes use those), all bright enough on the dark background.
pub(super) const PALETTE: [[u8; 3]; 12] = [
    [0xe6, 0x9f, 0x00],
    [0x56, 0xb4, 0xe9],
    [0x00, 0x9e, 0x73],
    [0xf0, 0xe4, 0x42],
    [0x00, 0x72, 0xb2],
    [0xd5, 0x5e, 0x00],
    [0xcc, 0x79, 0xa7],
    [0x9c, 0x75, 0x5f],
    [0x17, 0xbe, 0xcf],
    [0xbc, 0xbd, 0x22],
    [0x94, 0x67, 0xbd],
    [0xff, 0x9d, 0xa7],
];

/// The chart colour of the variant at `index`: the fixed palette, then hues spaced by the golden
/// angle, so more variants than palette entries still get colours of their own.
#[must_use]
pub fn palette_colour(index: usize) -> [u8; 3] {
    if let Some(&c) = PALETTE.get(index) {
        return c;
    }
    let hue = ((index - PALETTE.len()) as f64 * 137.507_764 + 15.0).rem_euclid(360.0);
    hsv_to_rgb(hue, 0.6, 0.95)
}

fn hsv_to_rgb(hue_deg: f64, s: f64, v: f64) -> [u8; 3] {
    let h = hue_deg / 60.0;
    let c = v * s;
    let x = c * (1.0 - (h.rem_euclid(2.0) - 1.0).abs());
    let (r, g, b) = match h as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = v - c;
    [r, g, b].map(|u| ((u + m) * 255.0).round().clamp(0.0, 255.0) as u8)
}

// RMSE below this is plotted at it: a log axis cannot show 0, and differences this far below
// one LSB are all "exact" for an 8-bit target.
pub(super) const RMSE_FLOOR: f64 = 1e-3;

/// The decades a log axis spans: from the decade at or below the smallest value to the one at
/// or above the largest, at least one decade; (0, 1) when nothing is plottable.
fn decade_range(logs: impl Iterator<Item = f64>) -> (i32, i32) {
    let (lo, hi) = logs.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), l| {
        (lo.min(l), hi.max(l))
    });
    if !lo.is_finite() || !hi.is_finite() {
        return (0, 1);
    }
    let lo = lo.floor() as i32;
    let hi = (hi.ceil() as i32).max(lo + 1);
    (lo, hi)
}

/// log10 of the point of `v` on the chart, or None where it cannot be drawn (a time that is
/// not positive and finite, an error that is NaN or infinite).
pub(super) fn chart_point(v: &VariantResult) -> Option<(f64, f64)> {
    let t = v.timing.median_ms;
    let e = v.full.rmse;
    (t.is_finite() && t > 0.0 && e.is_finite()).then(|| (t.log10(), e.max(RMSE_FLOOR).log10()))
}

/// The chart's axes: decades of median ms (x) and of full-image RMSE (y).
pub(super) fn chart_ranges(report: &Report) -> ((i32, i32), (i32, i32)) {
    let points: Vec<(f64, f64)> = report.variants.iter().filter_map(chart_point).collect();
    (
        decade_range(points.iter().map(|p| p.0)),
        decade_range(points.iter().map(|p| p.1)),
    )
}

pub(super) fn format_decade(d: i32) -> String {
    format!("10^{d}")
}

/// The marker shapes, cycled with the palette: with 12 colours and 5 shapes no two variants of a
/// report look alike, even for a reader who cannot tell two of the colours apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Marker {
    /// A filled disc.
    Disc,
    /// A filled upward triangle.
    Triangle,
    /// A filled square.
    Square,
    /// A filled diamond.
    Diamond,
    /// A diagonal cross.
    Cross,
}

impl Marker {
    const ALL: [Self; 5] = [
        Self::Disc,
        Self::Triangle,
        Self::Square,
        Self::Diamond,
        Self::Cross,
    ];

    /// The marker of the variant at `index`.
    #[must_use]
    pub fn of(index: usize) -> Self {
        Self::ALL[index % Self::ALL.len()]
    }
}

/// Whether a variant is the one the tool ships (the app's and the CLI's own rendering).
fn is_shipped(v: &VariantResult) -> bool {
    v.name.contains("shipped")
}

/// The chart's title: what, at which size, on which adapter.
fn title(report: &Report) -> String {
    format!(
        "Error against run time: {} × {} px on {}",
        report.width, report.height, report.adapter
    )
}

/// The y axis title of the chart and of the app's Report plot.
pub const ERROR_AXIS_TITLE: &str = "RMSE against the f64 reference (8-bit units)";

/// The x axis title of the chart and of the app's Report plot: the figure the report times
/// with.
#[must_use]
pub fn time_axis_title(report: &Report) -> &'static str {
    let wall = report
        .variants
        .iter()
        .any(|v| v.timing.method == TimingMethod::WallClock.name());
    if wall {
        "wall-clock time per frame (ms; no GPU timestamps on this adapter)"
    } else {
        "GPU time per frame (ms)"
    }
}

/// Draws `marker` at pixel offset (0, 0) of `at` into `area`.
fn draw_marker<DB: DrawingBackend, C>(
    area: &DrawingArea<DB, C>,
    at: C::From,
    marker: Marker,
    colour: RGBColor,
    size: i32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>
where
    C: plotters::coord::CoordTranslate,
    C::From: Clone,
{
    let fill = colour.filled();
    let base = EmptyElement::at(at);
    match marker {
        Marker::Disc => area.draw(&(base + Circle::new((0, 0), size, fill))),
        Marker::Triangle => area.draw(
            &(base
                + Polygon::new(
                    vec![(0, -size - 1), (size + 1, size), (-size - 1, size)],
                    fill,
                )),
        ),
        Marker::Square => area.draw(&(base + Rectangle::new([(-size, -size), (size, size)], fill))),
        Marker::Diamond => area.draw(
            &(base
                + Polygon::new(
                    vec![(0, -size - 2), (size + 2, 0), (0, size + 2), (-size - 2, 0)],
                    fill,
                )),
        ),
        Marker::Cross => {
            let stroke = colour.stroke_width(3);
            area.draw(
                &(base
                    + PathElement::new(vec![(-size, -size), (size, size)], stroke)
                    + PathElement::new(vec![(-size, size), (size, -size)], stroke)),
            )
        }
    }
}

/// Draws the whole chart into `root`.
fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    report: &Report,
    palette: &[[u8; 3]],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&BACKGROUND)?;
    let (width, _) = root.dim_in_pixel();
    let (plot_area, legend_area) = root.split_horizontally(width * 7 / 10);
    let ((x_lo, x_hi), (y_lo, y_hi)) = chart_ranges(report);
    let x_range = (10f64.powi(x_lo)..10f64.powi(x_hi)).log_scale();
    let y_range = (10f64.powi(y_lo)..10f64.powi(y_hi)).log_scale();
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(title(report), (FONT, 17).into_font().color(&TEXT))
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(x_range, y_range)?;
    chart
        .configure_mesh()
        .x_desc(time_axis_title(report))
        .y_desc(ERROR_AXIS_TITLE)
        .axis_desc_style((FONT, 15).into_font().color(&TEXT))
        .label_style((FONT, 13).into_font().color(&TEXT))
        .axis_style(TEXT)
        .bold_line_style(GRID)
        .light_line_style(GRID_MINOR)
        .x_label_formatter(&|v| decade_label(*v))
        .y_label_formatter(&|v| decade_label(*v))
        .draw()?;
    let point = |v: &VariantResult| chart_point(v).map(|(x, y)| (10f64.powf(x), 10f64.powf(y)));
    let front: Vec<(f64, f64)> = pareto_front(&report.variants)
        .into_iter()
        .filter_map(|i| point(&report.variants[i]))
        .collect();
    // The front first, so the markers stay visible on top of it.
    chart.draw_series(LineSeries::new(front, FRONT.stroke_width(2)))?;
    let plotting = chart.plotting_area();
    for (i, v) in report.variants.iter().enumerate() {
        let Some(p) = point(v) else { continue };
        let [r, g, b] = palette[i];
        if is_shipped(v) {
            // The shipped variant: ringed in white.
            plotting.draw(&Circle::new(p, 11, FRONT.stroke_width(2)))?;
        }
        draw_marker(plotting, p, Marker::of(i), RGBColor(r, g, b), 5)?;
    }

    // The legend, beside the plot: one row per variant, then the front.
    let text = (FONT, 14).into_font().color(&TEXT);
    let row = 22;
    let mut y = 56;
    legend_area.draw(&Text::new(
        "Variants",
        (8, y - 30),
        (FONT, 15).into_font().color(&TEXT),
    ))?;
    for (i, v) in report.variants.iter().enumerate() {
        let [r, g, b] = palette[i];
        if is_shipped(v) {
            legend_area.draw(&Circle::new((20, y), 10, FRONT.stroke_width(2)))?;
        }
        draw_marker(&legend_area, (20, y), Marker::of(i), RGBColor(r, g, b), 5)?;
        let drawn = if chart_point(v).is_some() {
            ""
        } else {
            " (not drawn)"
        };
        legend_area.draw(&Text::new(
            format!("{}{drawn}", v.name),
            (38, y - 8),
            text.clone(),
        ))?;
        y += row;
    }
    legend_area.draw(&PathElement::new(
        vec![(10, y), (30, y)],
        FRONT.stroke_width(2),
    ))?;
    legend_area.draw(&Text::new("Pareto front", (38, y - 8), text.clone()))?;
    y += row;
    legend_area.draw(&Circle::new((20, y), 10, FRONT.stroke_width(2)))?;
    legend_area.draw(&Text::new("shipped (ringed)", (38, y - 8), text))?;
    Ok(())
}

/// The log-log "error against run time" chart as an image: x the median frame time (ms) by the
/// report's timing method, y the full-image RMSE (8-bit units, values at or below 10⁻³ drawn at
/// 10⁻³), over whole decades. Each variant is a marker in its palette colour and shape
/// ([`Marker::of`]); the Pareto front is a white polyline in time order; the shipped variant is
/// ringed. Variants without a positive finite time or a finite error are listed but not drawn.
///
/// Returns the image and the colour of each variant, in the report's order.
///
/// # Errors
/// [`ReportError::Chart`] below [`crate::experiments::plot_style::MIN_CHART_SIZE`], or when
/// plotters fails to draw.
pub fn error_time_chart(
    report: &Report,
    width: u32,
    height: u32,
) -> Result<(image::RgbaImage, Vec<[u8; 3]>), ReportError> {
    let palette: Vec<[u8; 3]> = (0..report.variants.len()).map(palette_colour).collect();
    let image = render_png(width, height, |root| draw(root, report, &palette))
        .map_err(ReportError::Chart)?;
    Ok((image, palette))
}

/// The same chart as [`error_time_chart`], as SVG text (report.svg): every label is a `<text>`
/// element, so the variants can be searched and read at any zoom.
///
/// # Errors
/// As [`error_time_chart`].
pub fn error_time_chart_svg(
    report: &Report,
    width: u32,
    height: u32,
) -> Result<String, ReportError> {
    let palette: Vec<[u8; 3]> = (0..report.variants.len()).map(palette_colour).collect();
    render_svg(width, height, |root| draw(root, report, &palette)).map_err(ReportError::Chart)
}
