//! What the report's and the stability probe's charts share: egui's own font for their text,
//! the dark theme's colours, and the smallest size worth drawing.

use plotters::coord::Shift;
use plotters::prelude::{
    BitMapBackend, DrawingArea, DrawingAreaErrorKind, DrawingBackend, IntoDrawingArea as _,
    SVGBackend, Text,
};
use plotters::style::{FontStyle, IntoFont as _, RGBColor};

/// Background of every chart.
pub const BACKGROUND: RGBColor = RGBColor(30, 30, 30);
/// Text, axes and tick labels.
pub const TEXT: RGBColor = RGBColor(220, 220, 220);
/// Decade gridlines.
pub const GRID: RGBColor = RGBColor(70, 70, 70);
/// Gridlines between decades.
pub const GRID_MINOR: RGBColor = RGBColor(45, 45, 45);
/// Lines that are not data: the Pareto front, a tolerance.
pub const WHITE: RGBColor = RGBColor(255, 255, 255);
/// The smallest chart that still fits its title, axes and legend.
pub const MIN_CHART_SIZE: (u32, u32) = (480, 320);
/// The font family every text of the charts uses: egui's default (Ubuntu Light), already in
/// the binary.
pub const FONT: &str = "sans-serif";

/// Registers [`FONT`] with plotters, once per process.
pub fn register_font() {
    static REGISTERED: std::sync::Once = std::sync::Once::new();
    REGISTERED.call_once(|| {
        // The bytes are egui's own default font, valid TrueType: a failure here would leave
        // only the text out, and plotters reports it when drawing.
        let _ = plotters::style::register_font(
            FONT,
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        );
    });
}

/// A chart drawn into a `width` × `height` image: the size checked, the font registered, then
/// `draw` on a bitmap, presented and widened to RGBA. Errors are one line of text for the
/// caller's error type.
///
/// # Errors
/// The size is below [`MIN_CHART_SIZE`], or plotters failed to draw.
pub fn render_png(
    width: u32,
    height: u32,
    draw: impl FnOnce(
        &DrawingArea<BitMapBackend<'_>, Shift>,
    ) -> Result<
        (),
        DrawingAreaErrorKind<<BitMapBackend<'static> as DrawingBackend>::ErrorType>,
    >,
) -> Result<image::RgbaImage, String> {
    if let Some(why) = too_small(width, height) {
        return Err(why);
    }
    register_font();
    let mut rgb = vec![0u8; (width * height * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        draw(&root).map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    let rgba: Vec<u8> = rgb
        .chunks_exact(3)
        .flat_map(|p| [p[0], p[1], p[2], 255])
        .collect();
    image::RgbaImage::from_raw(width, height, rgba)
        .ok_or_else(|| "the chart's pixels do not fill the image".to_owned())
}

/// The same chart as [`render_png`], as SVG text.
///
/// # Errors
/// As [`render_png`].
pub fn render_svg(
    width: u32,
    height: u32,
    draw: impl FnOnce(
        &DrawingArea<SVGBackend<'_>, Shift>,
    ) -> Result<
        (),
        DrawingAreaErrorKind<<SVGBackend<'static> as DrawingBackend>::ErrorType>,
    >,
) -> Result<String, String> {
    if let Some(why) = too_small(width, height) {
        return Err(why);
    }
    register_font();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        draw(&root).map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

/// Why `width` × `height` is too small for a chart, if it is.
#[must_use]
pub fn too_small(width: u32, height: u32) -> Option<String> {
    let (min_w, min_h) = MIN_CHART_SIZE;
    (width < min_w || height < min_h).then(|| {
        format!("{width}×{height} px is too small for the chart (at least {min_w}×{min_h})")
    })
}

/// A value on a log axis as its label: decades as plain numbers (0.01, 1, 100).
#[must_use]
pub fn decade_label(v: f64) -> String {
    if v >= 1.0 {
        format!("{v:.0}")
    } else {
        let digits = (-v.log10()).ceil().max(0.0) as usize;
        format!("{v:.digits$}")
    }
}

/// The height of [`draw_header`]'s two lines.
const HEADER_HEIGHT: u32 = 52;

/// A chart's two header lines, the title (what is plotted) and under it the one line that says
/// what the chart shows; returns the area below them for the chart.
///
/// # Errors
/// When plotters fails to draw the text.
pub fn draw_header<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    caption: &str,
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let (header, body) = root.split_vertically(HEADER_HEIGHT);
    header.draw(&Text::new(
        title.to_owned(),
        (14, 8),
        (FONT, 17).into_font().color(&TEXT),
    ))?;
    header.draw(&Text::new(
        caption.to_owned(),
        (14, 30),
        (FONT, 14).into_font().color(&TEXT),
    ))?;
    Ok(body)
}
