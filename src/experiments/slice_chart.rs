//! The BRDF image slice as a false-colour PNG: θh across, θd up (degrees), viridis colours on a
//! linear or log scale with its colour bar, the lobe's name and what the slice shows above it;
//! a signed difference of two slices in the difference view's heat map. One chart holds one
//! panel per slice (a pair and its difference side by side). [`ColourScale::rgb`] is the one
//! colour map: the app's slice window paints its texture with it too.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;

use super::plot_style::{BACKGROUND, FONT, GRID, TEXT, decade_label, draw_header, render_png};
use crate::analysis::slice::{Slice, slice_caption};
use crate::scene::model_colors::difference_color;

/// Decades a log colour scale shows below the slice's largest value.
pub const LOG_DECADES: f64 = 4.0;
/// The width of the colour bar with its labels.
const BAR_WIDTH: u32 = 120;

/// A slice chart that could not be drawn.
#[derive(Debug, thiserror::Error)]
#[error("slice chart: {0}")]
pub struct SliceChartError(String);

/// How values map to colours: over [lo, hi], linearly or by log10, in viridis; or (signed)
/// over [−m, m] in the difference view's heat map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColourScale {
    /// The value at the bottom of the bar (and below).
    pub lo: f64,
    /// The value at the top of the bar (and above).
    pub hi: f64,
    /// Whether the scale is logarithmic.
    pub log: bool,
    /// Whether the values are a signed difference, drawn in the heat map (black at 0).
    pub signed: bool,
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
                signed: false,
            };
        }
        let (lo, hi) = if slice.max - slice.min > 0.0 {
            (slice.min, slice.max)
        } else {
            (slice.min, slice.min + 1.0)
        };
        Self {
            lo,
            hi,
            log: false,
            signed: false,
        }
    }

    /// The scale of a signed difference: linear over ±its largest magnitude (±1 where it is
    /// 0 throughout), 0 in the middle.
    #[must_use]
    pub fn difference(slice: &Slice) -> Self {
        let m = slice.max.abs().max(slice.min.abs());
        let m = if m > 0.0 { m } else { 1.0 };
        Self {
            lo: -m,
            hi: m,
            log: false,
            signed: true,
        }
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

    /// The colour of `value`, sRGB bytes: grey for NaN.
    #[must_use]
    pub fn rgb(&self, value: f64) -> [u8; 3] {
        let t = self.position(value);
        if t.is_nan() {
            let RGBColor(r, g, b) = GRID;
            [r, g, b]
        } else {
            self.bar_rgb(t)
        }
    }

    /// The colour at `t` along the bar, 0 at `lo` to 1 at `hi`, sRGB bytes.
    #[must_use]
    pub fn bar_rgb(&self, t: f64) -> [u8; 3] {
        if self.signed {
            difference_color(2.0 * t - 1.0).map(|c| (c * 255.0).round() as u8)
        } else {
            let RGBColor(r, g, b) = ViridisRGB.get_color_normalized(t, 0.0, 1.0);
            [r, g, b]
        }
    }

    fn colour(&self, value: f64) -> RGBColor {
        let [r, g, b] = self.rgb(value);
        RGBColor(r, g, b)
    }

    /// The bar's label at `at` on its axis (see [`Self::axis`]).
    #[must_use]
    pub fn label(&self, at: f64) -> String {
        if self.log {
            decade_label(10f64.powf(at))
        } else {
            format!("{at:.3}")
        }
    }
}

/// One slice of a chart: its values, its name over it (when the chart has several), what its
/// colour bar names, and its colours.
#[derive(Clone, Copy)]
pub struct SlicePanel<'a> {
    /// The values.
    pub slice: &'a Slice,
    /// The name over the panel: `Phong 8 (f64 mirror)`, `difference left − right`.
    pub title: &'a str,
    /// What the colour bar names: `f (1/sr)`, `specular factor`.
    pub value_name: &'a str,
    /// How its values map to colours.
    pub scale: ColourScale,
}

/// The height of a panel's own name, when a chart has several.
const PANEL_TITLE_HEIGHT: u32 = 24;

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panels: &[SlicePanel<'_>],
    title: &str,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&BACKGROUND)?;
    let phi_d = panels.first().map_or(90.0, |p| p.slice.phi_d_deg);
    let body = draw_header(root, title, &slice_caption(phi_d))?;
    for (area, panel) in body
        .split_evenly((1, panels.len().max(1)))
        .iter()
        .zip(panels)
    {
        let area = if panels.len() > 1 {
            let (head, area) = area.split_vertically(PANEL_TITLE_HEIGHT);
            head.draw(&Text::new(
                panel.title.to_owned(),
                (14, 4),
                (FONT, 15).into_font().color(&TEXT),
            ))?;
            area
        } else {
            area.clone()
        };
        draw_panel(&area, panel)?;
    }
    Ok(())
}

fn draw_panel<DB: DrawingBackend>(
    body: &DrawingArea<DB, Shift>,
    panel: &SlicePanel<'_>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let SlicePanel {
        slice,
        value_name,
        scale,
        ..
    } = *panel;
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
        let [r, g, b] = scale.bar_rgb(t);
        let colour = RGBColor(r, g, b);
        strip.draw(&Rectangle::new(
            [(0, py as i32), (w as i32, py as i32 + 1)],
            colour.filled(),
        ))?;
    }
    Ok(())
}

/// The slices of `panels` side by side (each with its colour bar) as a `width` × `height`
/// image titled `title`, the caption of the first panel's φd under it.
///
/// # Errors
/// [`SliceChartError`] below the smallest chart size, or when plotters fails.
pub fn slice_chart(
    panels: &[SlicePanel<'_>],
    title: &str,
    (width, height): (u32, u32),
) -> Result<image::RgbaImage, SliceChartError> {
    render_png(width, height, |root| draw(root, panels, title)).map_err(SliceChartError)
}
