//! The BRDF image slice as a false-colour PNG: θh across, θd up (degrees), viridis colours on a
//! linear or log scale with its colour bar, the lobe's name and what the slice shows above it.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;

use super::plot_style::{BACKGROUND, FONT, GRID, TEXT, decade_label, draw_header, render_png};
use crate::analysis::slice::{Slice, slice_caption};

/// Decades a log colour scale shows below the slice's largest value.
pub const LOG_DECADES: f64 = 4.0;
/// The width of the colour bar with its labels.
const BAR_WIDTH: u32 = 120;

/// A slice chart that could not be drawn.
#[derive(Debug, thiserror::Error)]
#[error("slice chart: {0}")]
pub struct SliceChartError(String);

/// How values map to colours: over [lo, hi], linearly or by log10.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColourScale {
    /// The value at the bottom of the bar (and below).
    pub lo: f64,
    /// The value at the top of the bar (and above).
    pub hi: f64,
    /// Whether the scale is logarithmic.
    pub log: bool,
}

impl ColourScale {
    /// The scale of `slice`: its range, or (log) [`LOG_DECADES`] below its largest value; a
    /// slice with nothing above 0 is shown linearly.
    #[must_use]
    pub fn of(slice: &Slice, log: bool) -> Self {
        if log && slice.max > 0.0 {
            return Self {
                lo: slice.max * 10f64.powf(-LOG_DECADES),
                hi: slice.max,
                log: true,
            };
        }
        let (lo, hi) = if slice.max - slice.min > 0.0 {
            (slice.min, slice.max)
        } else {
            (slice.min, slice.min + 1.0)
        };
        Self { lo, hi, log: false }
    }

    /// The bar's axis ends: the values, or their log10.
    #[must_use]
    pub fn axis(&self) -> (f64, f64) {
        if self.log {
            (self.lo.log10(), self.hi.log10())
        } else {
            (self.lo, self.hi)
        }
    }

    /// Where `value` sits on the scale, 0 at `lo` to 1 at `hi` (clamped; NaN stays NaN).
    #[must_use]
    pub fn position(&self, value: f64) -> f64 {
        let (lo, hi) = self.axis();
        let at = if self.log {
            value.max(self.lo).log10()
        } else {
            value
        };
        ((at - lo) / (hi - lo)).clamp(0.0, 1.0)
    }

    fn colour(&self, value: f64) -> RGBColor {
        let t = self.position(value);
        if t.is_nan() {
            GRID
        } else {
            ViridisRGB.get_color_normalized(t, 0.0, 1.0)
        }
    }

    fn label(&self, at: f64) -> String {
        if self.log {
            decade_label(10f64.powf(at))
        } else {
            format!("{at:.3}")
        }
    }
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    slice: &Slice,
    title: &str,
    value_name: &str,
    scale: ColourScale,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&BACKGROUND)?;
    let body = draw_header(root, title, &slice_caption(slice.phi_d_deg))?;
    let (width, _) = body.dim_in_pixel();
    let (plot, bar) = body.split_horizontally(width.saturating_sub(BAR_WIDTH));
    let mut chart = ChartBuilder::on(&plot)
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(56)
        .build_cartesian_2d(0.0..90.0, 0.0..90.0)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("θh (degrees)")
        .y_desc("θd (degrees)")
        .axis_desc_style((FONT, 15).into_font().color(&TEXT))
        .label_style((FONT, 13).into_font().color(&TEXT))
        .axis_style(TEXT)
        .x_labels(10)
        .y_labels(10)
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .draw()?;
    let image = chart.plotting_area().strip_coord_spec();
    let (w, h) = image.dim_in_pixel();
    let n = slice.samples;
    for py in 0..h {
        // Row 0 (θd near 0) at the bottom.
        let row = ((h - 1 - py) as usize * n / h as usize).min(n - 1);
        for px in 0..w {
            let column = (px as usize * n / w as usize).min(n - 1);
            let colour = scale.colour(slice.value(column, row));
            image.draw_pixel((px as i32, py as i32), &colour)?;
        }
    }
    let (lo, hi) = scale.axis();
    let mut bar_chart = ChartBuilder::on(&bar)
        .margin_top(14)
        .margin_bottom(58)
        .margin_right(10)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..1.0, lo..hi)?;
    bar_chart
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(value_name)
        .axis_desc_style((FONT, 14).into_font().color(&TEXT))
        .label_style((FONT, 12).into_font().color(&TEXT))
        .axis_style(TEXT)
        .y_labels(6)
        .y_label_formatter(&|v| scale.label(*v))
        .draw()?;
    let strip = bar_chart.plotting_area().strip_coord_spec();
    let (w, h) = strip.dim_in_pixel();
    for py in 0..h {
        let t = 1.0 - f64::from(py) / f64::from(h.max(2) - 1);
        let colour = ViridisRGB.get_color_normalized(t, 0.0, 1.0);
        strip.draw(&Rectangle::new(
            [(0, py as i32), (w as i32, py as i32 + 1)],
            colour.filled(),
        ))?;
    }
    Ok(())
}

/// The slice as a `width` × `height` image titled `title`, its colour bar naming the value
/// `value_name`, on a log scale when `log`.
///
/// # Errors
/// [`SliceChartError`] below the smallest chart size, or when plotters fails.
pub fn slice_chart(
    slice: &Slice,
    title: &str,
    value_name: &str,
    log: bool,
    (width, height): (u32, u32),
) -> Result<image::RgbaImage, SliceChartError> {
    let scale = ColourScale::of(slice, log);
    render_png(width, height, |root| {
        draw(root, slice, title, value_name, scale)
    })
    .map_err(SliceChartError)
}
