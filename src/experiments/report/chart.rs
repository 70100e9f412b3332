//! The report's log-log chart of error against run time, drawn into an image (report.png), and
//! the palette that names each variant's colour in the Markdown too.

use super::{Report, VariantResult, pareto_front};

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
pub(super) fn palette_colour(index: usize) -> [u8; 3] {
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

const BACKGROUND: image::Rgba<u8> = image::Rgba([30, 30, 30, 255]);
const GRID: image::Rgba<u8> = image::Rgba([58, 58, 58, 255]);
const AXIS: image::Rgba<u8> = image::Rgba([190, 190, 190, 255]);
const FRONT: image::Rgba<u8> = image::Rgba([255, 255, 255, 255]);
const MARGIN: u32 = 60;
const POINT_RADIUS: i64 = 5;
const MAJOR_TICK: i64 = 8;
const MINOR_TICK: i64 = 4;

/// Sets a pixel, ignoring coordinates outside the image.
fn put(img: &mut image::RgbaImage, x: i64, y: i64, colour: image::Rgba<u8>) {
    if x >= 0 && y >= 0 && x < i64::from(img.width()) && y < i64::from(img.height()) {
        img.put_pixel(x as u32, y as u32, colour);
    }
}

/// A line of `thickness`-pixel square dots from (x0, y0) to (x1, y1), Bresenham style.
fn line(
    img: &mut image::RgbaImage,
    (x0, y0): (i64, i64),
    (x1, y1): (i64, i64),
    thickness: i64,
    colour: image::Rgba<u8>,
) {
    let (dx, dy) = ((x1 - x0).abs(), -(y1 - y0).abs());
    let (sx, sy) = ((x1 - x0).signum(), (y1 - y0).signum());
    let (mut x, mut y, mut err) = (x0, y0, dx + dy);
    loop {
        for oy in 0..thickness {
            for ox in 0..thickness {
                put(img, x + ox, y + oy, colour);
            }
        }
        if x == x1 && y == y1 {
            break;
        }
        let e2 = 2 * err;
        if e2 >= dy {
            err += dy;
            x += sx;
        }
        if e2 <= dx {
            err += dx;
            y += sy;
        }
    }
}

fn disc(img: &mut image::RgbaImage, (cx, cy): (i64, i64), r: i64, colour: image::Rgba<u8>) {
    for y in -r..=r {
        for x in -r..=r {
            if x * x + y * y <= r * r {
                put(img, cx + x, cy + y, colour);
            }
        }
    }
}

/// A log-log "error against run time" chart, drawn without a font: x is the median frame time
/// (ms), y the full-image RMSE (8-bit units, values at or below 10⁻³ drawn at 10⁻³), both over
/// whole decades with gridlines and a tick per decade (shorter ticks at 2…9). Each variant is a
/// filled circle in its palette colour; the Pareto front is a white polyline in time order.
/// Variants without a positive finite time or a finite error are not drawn.
///
/// Returns the image and the colour of each variant, in the report's order. The margins are
/// 60 px, less on images under 240 px so that something remains to plot in.
#[must_use]
pub fn error_time_chart(
    report: &Report,
    width: u32,
    height: u32,
) -> (image::RgbaImage, Vec<[u8; 3]>) {
    let palette: Vec<[u8; 3]> = (0..report.variants.len()).map(palette_colour).collect();
    let mut img = image::RgbaImage::from_pixel(width, height, BACKGROUND);
    if width == 0 || height == 0 {
        return (img, palette);
    }
    let mx = i64::from(MARGIN.min(width / 4));
    let my = i64::from(MARGIN.min(height / 4));
    let (left, right) = (mx, i64::from(width) - 1 - mx);
    let (top, bottom) = (my, i64::from(height) - 1 - my);
    let ((x_lo, x_hi), (y_lo, y_hi)) = chart_ranges(report);
    let to_x = |log: f64| {
        let f = (log - f64::from(x_lo)) / f64::from(x_hi - x_lo);
        left + (f * (right - left) as f64).round() as i64
    };
    let to_y = |log: f64| {
        let f = (log - f64::from(y_lo)) / f64::from(y_hi - y_lo);
        bottom - (f * (bottom - top) as f64).round() as i64
    };

    // Decade gridlines and ticks; the minor ticks at 2…9 let the eye read values between.
    for d in x_lo..=x_hi {
        let x = to_x(f64::from(d));
        line(&mut img, (x, top), (x, bottom), 1, GRID);
        line(&mut img, (x, bottom), (x, bottom + MAJOR_TICK), 1, AXIS);
        if d < x_hi {
            for m in 2..10 {
                let x = to_x(f64::from(d) + f64::from(m).log10());
                line(&mut img, (x, bottom), (x, bottom + MINOR_TICK), 1, AXIS);
            }
        }
    }
    for d in y_lo..=y_hi {
        let y = to_y(f64::from(d));
        line(&mut img, (left, y), (right, y), 1, GRID);
        line(&mut img, (left - MAJOR_TICK, y), (left, y), 1, AXIS);
        if d < y_hi {
            for m in 2..10 {
                let y = to_y(f64::from(d) + f64::from(m).log10());
                line(&mut img, (left - MINOR_TICK, y), (left, y), 1, AXIS);
            }
        }
    }
    line(&mut img, (left, top), (left, bottom), 1, AXIS);
    line(&mut img, (left, bottom), (right, bottom), 1, AXIS);

    let pixel_of = |v: &VariantResult| chart_point(v).map(|(lx, ly)| (to_x(lx), to_y(ly)));
    // The front first, so that the points stay visible on top of it.
    let front: Vec<(i64, i64)> = pareto_front(&report.variants)
        .into_iter()
        .filter_map(|i| pixel_of(&report.variants[i]))
        .collect();
    for pair in front.windows(2) {
        line(&mut img, pair[0], pair[1], 2, FRONT);
    }
    for (v, &[r, g, b]) in report.variants.iter().zip(&palette) {
        if let Some(p) = pixel_of(v) {
            disc(&mut img, p, POINT_RADIUS, image::Rgba([r, g, b, 255]));
        }
    }
    (img, palette)
}
