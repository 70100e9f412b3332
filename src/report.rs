//! "Error against run time": how far each shading variant's GPU image lies from the
//! 8×8-supersampled f64 reference, against what it costs per frame.
//!
//! The GPU side renders and times the variants; this module measures their error
//! ([`full_image_error`], [`specular_error`]), finds the variants worth their cost
//! ([`pareto_front`]), and writes the result as Markdown, CSV and a log-log chart
//! ([`Report`], [`error_time_chart`], [`write_report_files`]).
//!
//! All errors are in 8-bit units: 1.0 is one least significant bit of a unorm8 target.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use rayon::prelude::*;

use crate::export::{ExportError, check_destination, write_atomic};
use crate::cpu::reference::ReferenceImage;

/// Error figures of one image against the reference, in 8-bit units.
///
/// Over zero compared values (an empty image, no floor pixels) every figure reports "no error":
/// `rmse` and `max_abs` 0, `psnr_db` infinite, `share_over_1_lsb` 0.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ErrorMetrics {
    /// Root mean square of the differences.
    pub rmse: f64,
    /// Largest absolute difference.
    pub max_abs: f64,
    /// Peak signal-to-noise ratio with peak 255: `20 log10(255 / rmse)`; [`f64::INFINITY`] when
    /// `rmse` is 0 (the CSV writes it as `inf`).
    pub psnr_db: f64,
    /// Fraction (0 to 1) of the compared channel values off by more than 1 LSB.
    pub share_over_1_lsb: f64,
}

/// How one variant's frame time was measured and what came out.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Timing {
    /// Median frame time in milliseconds.
    pub median_ms: f64,
    /// Fastest frame in milliseconds.
    pub min_ms: f64,
    /// Slowest frame in milliseconds.
    pub max_ms: f64,
    /// Number of frames timed.
    pub frames: usize,
    /// How the time was taken, e.g. "GPU timestamp queries".
    pub method: String,
}

/// One shading variant's row of the report.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct VariantResult {
    /// The variant, e.g. "Gouraud 16×16".
    pub name: String,
    /// Its frame time.
    pub timing: Timing,
    /// Error of the whole image ([`full_image_error`]).
    pub full: ErrorMetrics,
    /// Error of the specular contribution alone ([`specular_error`]).
    pub specular: ErrorMetrics,
    /// Free text for the table's last column.
    pub note: String,
}

/// An error-against-run-time report: the setting and one row per variant.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Report {
    /// Heading of the Markdown file.
    pub title: String,
    /// What was rendered (scene, light, material), as a paragraph.
    pub scene_description: String,
    /// The GPU and driver that ran the variants.
    pub adapter: String,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// What the variants were compared with, e.g. "f64 CPU, 8×8 supersampled".
    pub reference: String,
    /// The variants, in the order the table and the chart's palette list them.
    pub variants: Vec<VariantResult>,
}

/// A report that could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// Writing one of the files failed, or it exists and overwriting was not allowed.
    #[error(transparent)]
    Export(#[from] ExportError),
    /// The output folder could not be created.
    #[error("cannot create the report folder '{dir}': {reason}")]
    Folder {
        /// The folder.
        dir: PathBuf,
        /// The operating system's reason.
        reason: String,
    },
    /// The CSV text is not what [`Report::to_csv`] writes.
    #[error("report CSV, line {line}: {reason}")]
    Csv {
        /// The line (from 1) where the faulty record starts.
        line: usize,
        /// What is wrong there.
        reason: String,
    },
}

// An error exactly at 1 LSB is computed from a reference like k / 255 × 255, which may land a
// rounding step above 1; that slack keeps such a value on the "within 1 LSB" side.
const LSB_SLACK: f64 = 1e-9;

/// Running sums of one comparison. Rows are summed separately and then in row order, so the
/// figures do not depend on how rayon splits the work.
#[derive(Clone, Copy, Default)]
struct Accumulator {
    count: usize,
    sum_sq: f64,
    max_abs: f64,
    over_1_lsb: usize,
}

impl Accumulator {
    fn add(&mut self, diff: f64) {
        let a = diff.abs();
        self.count += 1;
        self.sum_sq += diff * diff;
        self.max_abs = self.max_abs.max(a);
        if a > 1.0 + LSB_SLACK {
            self.over_1_lsb += 1;
        }
    }

    fn merge(mut self, other: Self) -> Self {
        self.count += other.count;
        self.sum_sq += other.sum_sq;
        self.max_abs = self.max_abs.max(other.max_abs);
        self.over_1_lsb += other.over_1_lsb;
        self
    }

    fn metrics(self) -> ErrorMetrics {
        if self.count == 0 {
            return ErrorMetrics {
                psnr_db: f64::INFINITY,
                ..ErrorMetrics::default()
            };
        }
        let rmse = (self.sum_sq / self.count as f64).sqrt();
        ErrorMetrics {
            rmse,
            max_abs: self.max_abs,
            psnr_db: psnr_db(rmse),
            share_over_1_lsb: self.over_1_lsb as f64 / self.count as f64,
        }
    }
}

/// PSNR in dB for an RMSE in 8-bit units, peak 255; [`f64::INFINITY`] for an RMSE of 0.
#[must_use]
pub fn psnr_db(rmse: f64) -> f64 {
    if rmse == 0.0 {
        f64::INFINITY
    } else {
        20.0 * (255.0 / rmse).log10()
    }
}

/// Full image (RGB of all pixels; alpha ignored) against `reference.color` scaled by 255 and not
/// quantized: the reference is continuous, so even a perfectly rounded image shows up to 0.5.
///
/// # Panics
/// If the image and the reference differ in size.
#[must_use]
pub fn full_image_error(image: &image::RgbaImage, reference: &ReferenceImage) -> ErrorMetrics {
    assert_eq!(
        image.dimensions(),
        (reference.width, reference.height),
        "image and reference differ in size"
    );
    let width = reference.width as usize;
    assert_eq!(
        reference.color.len(),
        width * reference.height as usize,
        "reference colour buffer does not match its size"
    );
    if reference.color.is_empty() {
        return Accumulator::default().metrics();
    }
    let rows: Vec<Accumulator> = image
        .as_raw()
        .par_chunks(width * 4)
        .zip(reference.color.par_chunks(width))
        .map(|(pixels, expected)| {
            let mut acc = Accumulator::default();
            for (pixel, want) in pixels.chunks_exact(4).zip(expected) {
                for k in 0..3 {
                    acc.add(f64::from(pixel[k]) - want[k] * 255.0);
                }
            }
            acc
        })
        .collect();
    rows.into_iter()
        .fold(Accumulator::default(), Accumulator::merge)
        .metrics()
}

/// The specular part alone: `specular` is the variant's per-pixel specular contribution in
/// [0, 1] units (row-major, as the caller recovered it), compared with `reference.specular`
/// over the floor pixels only, both scaled by 255. Off the floor neither has a specular term,
/// so counting those pixels would only dilute the figures.
///
/// # Panics
/// If `specular`, `reference.specular` and `reference.floor` differ in length.
#[must_use]
pub fn specular_error(specular: &[f64], reference: &ReferenceImage) -> ErrorMetrics {
    assert_eq!(
        specular.len(),
        reference.specular.len(),
        "specular buffer and reference differ in size"
    );
    assert_eq!(
        reference.floor.len(),
        reference.specular.len(),
        "reference floor mask does not match its specular buffer"
    );
    if specular.is_empty() {
        return Accumulator::default().metrics();
    }
    // Rows when the size is consistent; any chunking gives the same sums in the same order.
    let chunk = (reference.width as usize).max(1);
    let rows: Vec<Accumulator> = specular
        .par_chunks(chunk)
        .zip(reference.specular.par_chunks(chunk))
        .zip(reference.floor.par_chunks(chunk))
        .map(|((got, want), floor)| {
            let mut acc = Accumulator::default();
            for ((g, w), &on_floor) in got.iter().zip(want).zip(floor) {
                if on_floor {
                    acc.add((g - w) * 255.0);
                }
            }
            acc
        })
        .collect();
    rows.into_iter()
        .fold(Accumulator::default(), Accumulator::merge)
        .metrics()
}

/// Indices of the Pareto-optimal variants for (time = `timing.median_ms`, error = `full.rmse`):
/// those that no other variant matches or beats in both with one strictly better. Equal points
/// do not dominate each other, so both stay. Variants with a NaN time or error cannot be
/// compared and are left out. Sorted by time, then error, then index.
#[must_use]
pub fn pareto_front(variants: &[VariantResult]) -> Vec<usize> {
    let point = |v: &VariantResult| (v.timing.median_ms, v.full.rmse);
    let comparable = |v: &VariantResult| {
        let (t, e) = point(v);
        !t.is_nan() && !e.is_nan()
    };
    let dominates =
        |a: (f64, f64), b: (f64, f64)| a.0 <= b.0 && a.1 <= b.1 && (a.0 < b.0 || a.1 < b.1);
    let mut front: Vec<usize> = (0..variants.len())
        .filter(|&i| comparable(&variants[i]))
        .filter(|&i| {
            !variants
                .iter()
                .filter(|v| comparable(v))
                .any(|v| dominates(point(v), point(&variants[i])))
        })
        .collect();
    front.sort_by(|&a, &b| {
        let (pa, pb) = (point(&variants[a]), point(&variants[b]));
        pa.0.total_cmp(&pb.0)
            .then(pa.1.total_cmp(&pb.1))
            .then(a.cmp(&b))
    });
    front
}

// The chart palette: colour-blind-friendly hues first, none white or grey (the front line and
// the axes use those), all bright enough on the dark background.
const PALETTE: [[u8; 3]; 12] = [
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
fn palette_colour(index: usize) -> [u8; 3] {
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
const RMSE_FLOOR: f64 = 1e-3;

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
fn chart_point(v: &VariantResult) -> Option<(f64, f64)> {
    let t = v.timing.median_ms;
    let e = v.full.rmse;
    (t.is_finite() && t > 0.0 && e.is_finite()).then(|| (t.log10(), e.max(RMSE_FLOOR).log10()))
}

/// The chart's axes: decades of median ms (x) and of full-image RMSE (y).
fn chart_ranges(report: &Report) -> ((i32, i32), (i32, i32)) {
    let points: Vec<(f64, f64)> = report.variants.iter().filter_map(chart_point).collect();
    (
        decade_range(points.iter().map(|p| p.0)),
        decade_range(points.iter().map(|p| p.1)),
    )
}

fn format_decade(d: i32) -> String {
    format!("10^{d}")
}

// Markdown tables split cells on '|' and end rows at line breaks.
fn md_cell(text: &str) -> String {
    one_line(text).replace('|', "\\|")
}

// A line break would end a heading or list item early.
fn one_line(text: &str) -> String {
    text.replace(['\r', '\n'], " ")
}

/// A number with about three significant digits, without exponent notation.
fn fmt_sig(v: f64) -> String {
    if !v.is_finite() {
        return fmt_special(v);
    }
    if v == 0.0 {
        return "0".to_owned();
    }
    let magnitude = v.abs().log10().floor() as i32;
    let decimals = (2 - magnitude).clamp(0, 6) as usize;
    format!("{v:.decimals$}")
}

fn fmt_fixed(v: f64, decimals: usize) -> String {
    if v.is_finite() {
        format!("{v:.decimals$}")
    } else {
        fmt_special(v)
    }
}

fn fmt_special(v: f64) -> String {
    if v.is_nan() {
        "n/a".to_owned()
    } else if v > 0.0 {
        "inf".to_owned()
    } else {
        "-inf".to_owned()
    }
}

fn metric_cells(m: &ErrorMetrics) -> String {
    format!(
        "{} | {} | {} | {}",
        fmt_sig(m.rmse),
        fmt_sig(m.max_abs),
        fmt_fixed(m.psnr_db, 2),
        fmt_fixed(m.share_over_1_lsb * 100.0, 2)
    )
}

/// The CSV columns, in order. `pareto` is written for other tools; [`Report::from_csv`] checks
/// it is a boolean and otherwise ignores it (it follows from the other columns).
const CSV_HEADER: [&str; 16] = [
    "variant",
    "median_ms",
    "min_ms",
    "max_ms",
    "frames",
    "timing_method",
    "rmse",
    "max_abs",
    "psnr_db",
    "share_over_1_lsb",
    "spec_rmse",
    "spec_max_abs",
    "spec_psnr_db",
    "spec_share_over_1_lsb",
    "pareto",
    "note",
];

// RFC 4180 quoting, only where a field needs it.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_owned()
    }
}

/// Splits CSV text into records (with the line each starts on), RFC 4180 style: quoted fields
/// may hold commas, doubled quotes and line breaks; blank lines are skipped.
fn parse_csv_records(text: &str) -> Result<Vec<(usize, Vec<String>)>, ReportError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut records = Vec::new();
    let mut record: Vec<String> = Vec::new();
    let mut field = String::new();
    let mut line = 1;
    let mut record_line = 1;
    let mut chars = text.chars().peekable();
    // Whether the current field began with a quote and whether that quote is still open.
    let mut quoted = false;
    let mut in_quotes = false;
    let csv_error = |line: usize, reason: &str| ReportError::Csv {
        line,
        reason: reason.to_owned(),
    };
    while let Some(c) = chars.next() {
        if in_quotes {
            match c {
                '"' if chars.peek() == Some(&'"') => {
                    chars.next();
                    field.push('"');
                }
                '"' => in_quotes = false,
                '\n' => {
                    line += 1;
                    field.push(c);
                }
                _ => field.push(c),
            }
            continue;
        }
        match c {
            '"' if field.is_empty() && !quoted => {
                quoted = true;
                in_quotes = true;
            }
            ',' => {
                record.push(std::mem::take(&mut field));
                quoted = false;
            }
            '\r' if chars.peek() == Some(&'\n') => {}
            '\n' => {
                record.push(std::mem::take(&mut field));
                quoted = false;
                let blank = record.len() == 1 && record[0].is_empty();
                if !blank {
                    records.push((record_line, std::mem::take(&mut record)));
                }
                record = Vec::new();
                line += 1;
                record_line = line;
            }
            _ if quoted => {
                return Err(csv_error(line, "text after a closing quote"));
            }
            '"' => return Err(csv_error(line, "a quote inside an unquoted field")),
            _ => field.push(c),
        }
    }
    if in_quotes {
        return Err(csv_error(record_line, "a quoted field is never closed"));
    }
    if !record.is_empty() || !field.is_empty() || quoted {
        record.push(field);
        records.push((record_line, record));
    }
    Ok(records)
}

/// Reads one CSV row back into a variant; `line` only names the place in errors.
fn variant_from_record(line: usize, fields: &[String]) -> Result<VariantResult, ReportError> {
    if fields.len() != CSV_HEADER.len() {
        return Err(ReportError::Csv {
            line,
            reason: format!(
                "{} fields where the header has {}",
                fields.len(),
                CSV_HEADER.len()
            ),
        });
    }
    let number = |column: usize| -> Result<f64, ReportError> {
        fields[column]
            .trim()
            .parse::<f64>()
            .map_err(|e| ReportError::Csv {
                line,
                reason: format!(
                    "column '{}': '{}' is not a number ({e})",
                    CSV_HEADER[column], fields[column]
                ),
            })
    };
    let metrics = |first: usize| -> Result<ErrorMetrics, ReportError> {
        Ok(ErrorMetrics {
            rmse: number(first)?,
            max_abs: number(first + 1)?,
            psnr_db: number(first + 2)?,
            share_over_1_lsb: number(first + 3)?,
        })
    };
    let frames = fields[4]
        .trim()
        .parse::<usize>()
        .map_err(|e| ReportError::Csv {
            line,
            reason: format!(
                "column 'frames': '{}' is not a frame count ({e})",
                fields[4]
            ),
        })?;
    if !matches!(fields[14].trim(), "true" | "false") {
        return Err(ReportError::Csv {
            line,
            reason: format!("column 'pareto': '{}' is not true or false", fields[14]),
        });
    }
    Ok(VariantResult {
        name: fields[0].clone(),
        timing: Timing {
            median_ms: number(1)?,
            min_ms: number(2)?,
            max_ms: number(3)?,
            frames,
            method: fields[5].clone(),
        },
        full: metrics(6)?,
        specular: metrics(10)?,
        note: fields[15].clone(),
    })
}

impl Report {
    /// The report as Markdown: the setting (title, scene, adapter, size, reference, timing
    /// methods), a table with one row per variant, the Pareto front, and which colour stands for
    /// which variant in the chart of [`error_time_chart`] (saved as report.png).
    #[must_use]
    pub fn to_markdown(&self) -> String {
        let mut out = String::new();
        // Writing into a String cannot fail.
        let _ = self.write_markdown(&mut out);
        out
    }

    fn write_markdown(&self, out: &mut String) -> std::fmt::Result {
        writeln!(out, "# {}", one_line(&self.title))?;
        writeln!(out)?;
        if !self.scene_description.trim().is_empty() {
            writeln!(out, "{}", self.scene_description.trim_end())?;
            writeln!(out)?;
        }
        let mut methods: Vec<&str> = Vec::new();
        for v in &self.variants {
            if !methods.contains(&v.timing.method.as_str()) {
                methods.push(&v.timing.method);
            }
        }
        writeln!(out, "- Adapter: {}", one_line(&self.adapter))?;
        writeln!(out, "- Size: {} × {} px", self.width, self.height)?;
        writeln!(out, "- Reference: {}", one_line(&self.reference))?;
        writeln!(out, "- Timing: {}", one_line(&methods.join("; ")))?;
        writeln!(
            out,
            "- Errors in 8-bit units (1 LSB = 1/255) against the unquantized reference; \
             \"% > 1 LSB\" is the share of channel values off by more than 1 LSB; the spec \
             columns compare the specular contribution alone, over floor pixels."
        )?;
        writeln!(out)?;
        writeln!(
            out,
            "| variant | ms median | ms min–max | RMSE | max | PSNR dB | % > 1 LSB | spec RMSE \
             | spec max | spec PSNR | spec % > 1 LSB | timing | note |"
        )?;
        writeln!(
            out,
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|"
        )?;
        for v in &self.variants {
            let t = &v.timing;
            writeln!(
                out,
                "| {} | {} | {}–{} | {} | {} | {} frames, {} | {} |",
                md_cell(&v.name),
                fmt_sig(t.median_ms),
                fmt_sig(t.min_ms),
                fmt_sig(t.max_ms),
                metric_cells(&v.full),
                metric_cells(&v.specular),
                t.frames,
                md_cell(&t.method),
                md_cell(&v.note)
            )?;
        }
        writeln!(out)?;
        let front: Vec<String> = pareto_front(&self.variants)
            .into_iter()
            .map(|i| one_line(&self.variants[i].name))
            .collect();
        let front = if front.is_empty() {
            "(none)".to_owned()
        } else {
            front.join(" → ")
        };
        writeln!(out, "Pareto front (time vs full-image RMSE): {front}")?;
        writeln!(out)?;
        let ((x_lo, x_hi), (y_lo, y_hi)) = chart_ranges(self);
        writeln!(
            out,
            "Colours in report.png (x: median ms, {} to {}; y: full-image RMSE, {} to {}, \
             RMSE below {RMSE_FLOOR} drawn at it; both log scales with a tick per decade; the \
             white line is the Pareto front):",
            format_decade(x_lo),
            format_decade(x_hi),
            format_decade(y_lo),
            format_decade(y_hi)
        )?;
        writeln!(out)?;
        for (i, v) in self.variants.iter().enumerate() {
            let [r, g, b] = palette_colour(i);
            let drawn = if chart_point(v).is_some() {
                ""
            } else {
                " (not drawn: no positive finite time or finite error)"
            };
            writeln!(
                out,
                "- #{r:02x}{g:02x}{b:02x}: {}{drawn}",
                one_line(&v.name)
            )?;
        }
        Ok(())
    }

    /// The variants as CSV: a header row, then one row per variant with numbers as Rust prints
    /// them (shortest text that reads back to the same `f64`; `inf`, `NaN`), shares as
    /// fractions, a `pareto` column (`true`/`false`), and text fields quoted where needed.
    #[must_use]
    pub fn to_csv(&self) -> String {
        let front = pareto_front(&self.variants);
        let mut out = CSV_HEADER.join(",");
        out.push('\n');
        for (i, v) in self.variants.iter().enumerate() {
            let t = &v.timing;
            let (f, s) = (&v.full, &v.specular);
            let fields = [
                csv_field(&v.name),
                t.median_ms.to_string(),
                t.min_ms.to_string(),
                t.max_ms.to_string(),
                t.frames.to_string(),
                csv_field(&t.method),
                f.rmse.to_string(),
                f.max_abs.to_string(),
                f.psnr_db.to_string(),
                f.share_over_1_lsb.to_string(),
                s.rmse.to_string(),
                s.max_abs.to_string(),
                s.psnr_db.to_string(),
                s.share_over_1_lsb.to_string(),
                front.contains(&i).to_string(),
                csv_field(&v.note),
            ];
            out.push_str(&fields.join(","));
            out.push('\n');
        }
        out
    }

    /// Parses what [`Report::to_csv`] wrote back into the variants, in order (CRLF line ends
    /// and a byte-order mark are accepted too).
    ///
    /// # Errors
    /// [`ReportError::Csv`] naming the line and the problem: a missing or different header, a
    /// row with the wrong number of fields, a field that is not a number, a frame count or a
    /// boolean, or broken quoting.
    pub fn from_csv(text: &str) -> Result<Vec<VariantResult>, ReportError> {
        let records = parse_csv_records(text)?;
        let Some(((header_line, header), rows)) = records.split_first() else {
            return Err(ReportError::Csv {
                line: 1,
                reason: "no header row".to_owned(),
            });
        };
        if header.iter().map(|h| h.trim()).ne(CSV_HEADER) {
            return Err(ReportError::Csv {
                line: *header_line,
                reason: format!("header is not '{}'", CSV_HEADER.join(",")),
            });
        }
        rows.iter()
            .map(|(line, fields)| variant_from_record(*line, fields))
            .collect()
    }
}

const MARKDOWN_FILE: &str = "report.md";
const CSV_FILE: &str = "report.csv";
const PLOT_FILE: &str = "report.png";

/// Writes `report.md`, `report.csv` and, if `plot_png` is given (PNG bytes, e.g. the chart of
/// [`error_time_chart`] encoded with `crate::export::encode_png`), `report.png` into `dir`,
/// each atomically, creating `dir` if missing. Returns the paths written, in that order.
///
/// Without `overwrite` all destinations are checked before any is written, and none is
/// written if one exists. Should a later write fail, the files this call created are removed
/// again; files it overwrote cannot be restored. An older `report.png` is left alone when no
/// plot is given.
///
/// # Errors
/// [`ReportError::Folder`] if `dir` cannot be created; [`ReportError::Export`] naming the file
/// that exists (without `overwrite`) or could not be written.
pub fn write_report_files(
    dir: &Path,
    report: &Report,
    plot_png: Option<&[u8]>,
    overwrite: bool,
) -> Result<Vec<PathBuf>, ReportError> {
    std::fs::create_dir_all(dir).map_err(|e| ReportError::Folder {
        dir: dir.to_path_buf(),
        reason: e.to_string(),
    })?;
    let markdown = report.to_markdown();
    let csv = report.to_csv();
    let mut files: Vec<(PathBuf, &[u8])> = vec![
        (dir.join(MARKDOWN_FILE), markdown.as_bytes()),
        (dir.join(CSV_FILE), csv.as_bytes()),
    ];
    if let Some(png) = plot_png {
        files.push((dir.join(PLOT_FILE), png));
    }
    for (path, _) in &files {
        check_destination(path, overwrite)?;
    }
    let mut written = Vec::with_capacity(files.len());
    let mut created = Vec::new();
    for (path, bytes) in files {
        let existed = path.exists();
        if let Err(e) = write_atomic(&path, bytes, overwrite) {
            // Leave no half report: take back what this call added. A failed removal leaves
            // nothing worse than the error already reported.
            for p in &created {
                let _ = std::fs::remove_file(p);
            }
            return Err(e.into());
        }
        if !existed {
            created.push(path.clone());
        }
        written.push(path);
    }
    Ok(written)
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

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp)]

    use super::*;

    /// A `w` × `h` reference whose colour is exactly `level` / 255 in every channel, with the
    /// left half of the columns on the floor.
    fn flat_reference(w: u32, h: u32, level: f64) -> ReferenceImage {
        let n = (w * h) as usize;
        ReferenceImage {
            width: w,
            height: h,
            color: vec![[level / 255.0; 3]; n],
            specular: vec![0.0; n],
            floor: (0..n).map(|i| (i as u32 % w) < w / 2).collect(),
        }
    }

    fn flat_image(w: u32, h: u32, value: u8) -> image::RgbaImage {
        image::RgbaImage::from_pixel(w, h, image::Rgba([value, value, value, 255]))
    }

    fn variant(name: &str, ms: f64, rmse: f64) -> VariantResult {
        VariantResult {
            name: name.to_owned(),
            timing: Timing {
                median_ms: ms,
                min_ms: ms * 0.9,
                max_ms: ms * 1.2,
                frames: 100,
                method: "GPU timestamps".to_owned(),
            },
            full: ErrorMetrics {
                rmse,
                max_abs: rmse * 3.0,
                psnr_db: psnr_db(rmse),
                share_over_1_lsb: 0.25,
            },
            specular: ErrorMetrics {
                rmse: rmse / 2.0,
                max_abs: rmse,
                psnr_db: psnr_db(rmse / 2.0),
                share_over_1_lsb: 0.125,
            },
            note: String::new(),
        }
    }

    fn sample_report() -> Report {
        let mut exact = variant("per-pixel f32", 1.0, 0.0);
        exact.note = "as shipped | default".to_owned();
        Report {
            title: "Error against run time".to_owned(),
            scene_description: "Chapter floor, Blinn-Phong, shininess 32.".to_owned(),
            adapter: "Test adapter".to_owned(),
            width: 64,
            height: 48,
            reference: "f64 CPU, 8×8 supersampled".to_owned(),
            variants: vec![
                exact,
                variant("Gouraud 4×4", 0.5, 12.0),
                variant("SSAA 4×4", 9.0, 0.0),
                variant("naive pow", 1.5, 0.5),
            ],
        }
    }

    #[test]
    fn identical_images_have_no_error() {
        let reference = flat_reference(7, 5, 100.0);
        let m = full_image_error(&flat_image(7, 5, 100), &reference);
        assert_eq!(m.rmse, 0.0);
        assert_eq!(m.max_abs, 0.0);
        assert_eq!(m.psnr_db, f64::INFINITY);
        assert_eq!(m.share_over_1_lsb, 0.0);
        // Exactly 1 LSB off is not "more than 1 LSB".
        let m = full_image_error(&flat_image(7, 5, 101), &reference);
        assert!((m.rmse - 1.0).abs() < 1e-9);
        assert_eq!(m.share_over_1_lsb, 0.0);
    }

    #[test]
    fn constant_offset_of_two_lsb() {
        let reference = flat_reference(9, 4, 60.0);
        let m = full_image_error(&flat_image(9, 4, 62), &reference);
        assert!((m.rmse - 2.0).abs() < 1e-9, "{m:?}");
        assert!((m.max_abs - 2.0).abs() < 1e-9, "{m:?}");
        assert_eq!(m.share_over_1_lsb, 1.0);
        assert!((m.psnr_db - 20.0 * 127.5f64.log10()).abs() < 1e-9);
    }

    #[test]
    fn known_psnr_and_mixed_errors() {
        // 25.5 LSB everywhere: PSNR = 20 log10(255 / 25.5) = 20 dB.
        let reference = flat_reference(4, 4, 74.5);
        let m = full_image_error(&flat_image(4, 4, 100), &reference);
        assert!((m.rmse - 25.5).abs() < 1e-9);
        assert!((m.psnr_db - 20.0).abs() < 1e-9);
        assert_eq!(psnr_db(2.55), 40.0);
        assert_eq!(psnr_db(0.0), f64::INFINITY);

        // One channel of one pixel 3 LSB off, the rest exact; alpha plays no part.
        let reference = flat_reference(2, 2, 10.0);
        let mut img = flat_image(2, 2, 10);
        img.put_pixel(1, 1, image::Rgba([10, 13, 10, 0]));
        let m = full_image_error(&img, &reference);
        assert!((m.rmse - (9.0f64 / 12.0).sqrt()).abs() < 1e-9);
        assert!((m.max_abs - 3.0).abs() < 1e-9);
        assert_eq!(m.share_over_1_lsb, 1.0 / 12.0);

        // A continuous reference: a correctly rounded image is at most 0.5 off.
        let reference = flat_reference(3, 3, 100.4);
        let m = full_image_error(&flat_image(3, 3, 100), &reference);
        assert!((m.max_abs - 0.4).abs() < 1e-9);
    }

    #[test]
    fn empty_image_reports_no_error() {
        let reference = flat_reference(0, 0, 0.0);
        let m = full_image_error(&flat_image(0, 0, 0), &reference);
        assert_eq!(m.rmse, 0.0);
        assert_eq!(m.psnr_db, f64::INFINITY);
        assert_eq!(specular_error(&[], &reference), m);
    }

    #[test]
    #[should_panic(expected = "differ in size")]
    fn size_mismatch_panics() {
        let _ = full_image_error(&flat_image(3, 3, 0), &flat_reference(3, 4, 0.0));
    }

    #[test]
    fn specular_error_counts_floor_pixels_only() {
        let (w, h) = (8, 3);
        let mut reference = flat_reference(w, h, 0.0);
        for (i, s) in reference.specular.iter_mut().enumerate() {
            *s = (i % 5) as f64 / 50.0;
        }
        // On the floor (left half) 4 LSB too bright; off the floor wildly wrong, which must
        // not count.
        let specular: Vec<f64> = reference
            .specular
            .iter()
            .zip(&reference.floor)
            .map(|(&s, &f)| if f { s + 4.0 / 255.0 } else { s + 0.9 })
            .collect();
        let m = specular_error(&specular, &reference);
        assert!((m.rmse - 4.0).abs() < 1e-9, "{m:?}");
        assert!((m.max_abs - 4.0).abs() < 1e-9);
        assert_eq!(m.share_over_1_lsb, 1.0);

        // Half the floor pixels exact, half 2 LSB off.
        let mut specular = reference.specular.clone();
        let floor: Vec<usize> = (0..specular.len())
            .filter(|&i| reference.floor[i])
            .collect();
        for &i in floor.iter().step_by(2) {
            specular[i] += 2.0 / 255.0;
        }
        for (i, s) in specular.iter_mut().enumerate() {
            if !reference.floor[i] {
                *s = 1.0;
            }
        }
        let m = specular_error(&specular, &reference);
        assert_eq!(floor.len(), 12);
        assert!((m.rmse - 2.0f64.sqrt()).abs() < 1e-9, "{m:?}");
        assert_eq!(m.share_over_1_lsb, 0.5);
    }

    #[test]
    fn pareto_front_of_a_hand_made_set() {
        let variants = vec![
            variant("a", 1.0, 5.0),
            variant("b", 2.0, 3.0),
            // The same point as b: neither dominates the other.
            variant("b-twin", 2.0, 3.0),
            // Slower than b at the same error: dominated.
            variant("slow-b", 3.0, 3.0),
            variant("fastest", 0.5, 10.0),
            variant("best", 4.0, 1.0),
            // As fast as best but worse: dominated.
            variant("worse-best", 4.0, 2.0),
            // Dominated by b on both counts.
            variant("bad", 5.0, 5.0),
            // Cannot be compared.
            variant("nan", f64::NAN, 0.0),
        ];
        assert_eq!(pareto_front(&variants), vec![4, 0, 1, 2, 5]);
        assert!(pareto_front(&[]).is_empty());
        assert_eq!(pareto_front(&variants[..1]), vec![0]);
    }

    #[test]
    fn markdown_lists_every_variant_and_the_front() {
        let report = sample_report();
        let md = report.to_markdown();
        for v in &report.variants {
            assert!(md.contains(&v.name), "{} missing", v.name);
        }
        assert!(md.starts_with("# Error against run time\n"));
        assert!(md.contains("Test adapter"));
        assert!(md.contains("64 × 48 px"));
        assert!(md.contains("f64 CPU, 8×8 supersampled"));
        assert!(md.contains("- Timing: GPU timestamps\n"));
        assert!(
            md.contains("Pareto front (time vs full-image RMSE): Gouraud 4×4 → per-pixel f32\n")
        );
        // The pipe in the note must not split the table cell.
        assert!(md.contains("as shipped \\| default"));
        assert!(md.contains("| inf |"));
        assert!(md.contains("- #e69f00: per-pixel f32\n"));
        assert!(md.contains("- #56b4e9: Gouraud 4×4\n"));
        // Every table row has the 13 columns of the header.
        let rows: Vec<&str> = md.lines().filter(|l| l.starts_with("| ")).collect();
        assert_eq!(rows.len(), 1 + report.variants.len());
        for row in rows {
            assert_eq!(row.replace("\\|", "").matches('|').count(), 14, "{row}");
        }
    }

    #[test]
    fn csv_round_trip() {
        let mut report = sample_report();
        report.variants[1].name = "Gouraud, \"coarse\" 4×4".to_owned();
        report.variants[1].note = "two\nlines, with comma".to_owned();
        report.variants[2].timing.median_ms = 1.0 / 3.0;
        report.variants[2].full.max_abs = 1e-300;
        let csv = report.to_csv();
        assert!(csv.starts_with("variant,median_ms,"));
        assert!(csv.contains(",inf,"));
        let back = Report::from_csv(&csv).expect("parses");
        assert_eq!(back, report.variants);
        // Windows line ends read back the same.
        let crlf = csv.replace('\n', "\r\n");
        let back = Report::from_csv(&crlf).expect("parses");
        assert_eq!(back[0], report.variants[0]);
        assert_eq!(back[1].name, report.variants[1].name);
        // The pareto column marks the front: the 1/3 ms exact variant dominates all others.
        assert_eq!(pareto_front(&report.variants), vec![2]);
        assert_eq!(csv.matches(",true,").count(), 1);
        assert_eq!(csv.matches(",false,").count(), 3);
        // NaN survives too, though it never compares equal.
        report.variants[0].full.rmse = f64::NAN;
        let back = Report::from_csv(&report.to_csv()).expect("parses");
        assert!(back[0].full.rmse.is_nan());
        assert!(
            Report::from_csv(&Report::default().to_csv())
                .expect("header only")
                .is_empty()
        );
    }

    #[test]
    fn csv_errors_name_the_line_and_problem() {
        let csv = sample_report().to_csv();
        let err = |text: &str| match Report::from_csv(text) {
            Err(ReportError::Csv { line, reason }) => (line, reason),
            other => panic!("expected a CSV error, got {other:?}"),
        };
        assert_eq!(err("").0, 1);
        assert_eq!(err("name,ms\n").0, 1);
        let bad = csv.replacen(",1,0.9,", ",one,0.9,", 1);
        let (line, reason) = err(&bad);
        assert_eq!(line, 2);
        assert!(reason.contains("median_ms"), "{reason}");
        let short = format!("{}x,1\n", CSV_HEADER.join(",") + "\n");
        assert!(err(&short).1.contains("2 fields"));
        assert!(err(&format!("{csv}\"open")).1.contains("never closed"));
        assert!(
            err(&csv.replacen(",true,", ",yes,", 1))
                .1
                .contains("pareto")
        );
        let message = ReportError::Csv {
            line: 3,
            reason: "x".to_owned(),
        }
        .to_string();
        assert_eq!(message, "report CSV, line 3: x");
    }

    fn dir_names(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .expect("readable")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn report_files_are_written_refused_and_overwritten() {
        let tmp = tempfile::tempdir().expect("temp dir");
        let dir = tmp.path().join("nested").join("report");
        let report = sample_report();
        let png = b"not really a png";
        let paths = write_report_files(&dir, &report, Some(png), false).expect("written");
        assert_eq!(
            paths,
            vec![
                dir.join("report.md"),
                dir.join("report.csv"),
                dir.join("report.png")
            ]
        );
        assert_eq!(dir_names(&dir), ["report.csv", "report.md", "report.png"]);
        let csv = std::fs::read_to_string(dir.join("report.csv")).expect("csv");
        assert_eq!(Report::from_csv(&csv).expect("parses"), report.variants);
        assert_eq!(std::fs::read(dir.join("report.png")).expect("png"), png);

        // Only the CSV exists: nothing may be written, the CSV stays as it was.
        let other = tmp.path().join("other");
        std::fs::create_dir(&other).expect("dir");
        std::fs::write(other.join("report.csv"), "old").expect("old csv");
        match write_report_files(&other, &report, Some(png), false) {
            Err(ReportError::Export(ExportError::Exists(p))) => {
                assert_eq!(p, other.join("report.csv"));
            }
            result => panic!("expected Exists, got {result:?}"),
        }
        assert_eq!(dir_names(&other), ["report.csv"]);
        assert_eq!(
            std::fs::read_to_string(other.join("report.csv")).expect("csv"),
            "old"
        );

        // With overwrite everything is (re)written; without a plot no PNG appears.
        let paths = write_report_files(&other, &report, None, true).expect("overwritten");
        assert_eq!(paths.len(), 2);
        assert_eq!(dir_names(&other), ["report.csv", "report.md"]);
        assert_eq!(
            std::fs::read_to_string(other.join("report.csv")).expect("csv"),
            report.to_csv()
        );
        assert_eq!(
            std::fs::read_to_string(other.join("report.md")).expect("md"),
            report.to_markdown()
        );
        // Refused again without overwrite once the files exist, and no temporary file left.
        assert!(write_report_files(&dir, &report, Some(png), false).is_err());
        assert_eq!(dir_names(&dir), ["report.csv", "report.md", "report.png"]);
    }

    #[test]
    fn report_folder_that_is_a_file_is_an_error() {
        let tmp = tempfile::tempdir().expect("temp dir");
        let file = tmp.path().join("plain");
        std::fs::write(&file, "x").expect("file");
        let err = write_report_files(&file, &sample_report(), None, true).expect_err("a file");
        assert!(matches!(err, ReportError::Folder { .. }));
        assert!(err.to_string().contains("plain"), "{err}");
    }

    #[test]
    fn chart_draws_points_front_and_axes() {
        let (w, h) = (400, 300);
        let report = Report {
            variants: vec![
                variant("slow exact", 10.0, 0.1),
                variant("middle", 10f64.powf(0.4), 10f64.powf(-0.4)),
                variant("fast rough", 1.0, 1.0),
                variant("dominated", 10.0, 1.0),
                // On the front (nothing is faster) but not on a log axis: left out.
                variant("not drawn", 0.0, 5.0),
            ],
            ..Report::default()
        };
        assert_eq!(pareto_front(&report.variants), vec![4, 2, 1, 0]);
        let (img, palette) = error_time_chart(&report, w, h);
        assert_eq!(img.dimensions(), (w, h));
        assert_eq!(palette.len(), report.variants.len());
        assert_eq!(palette[0], PALETTE[0]);
        let rgb = |x: u32, y: u32| {
            let p = img.get_pixel(x, y).0;
            [p[0], p[1], p[2]]
        };
        // Plot area 60..=339 × 60..=239; x spans 10^0..10^1 ms, y 10^-1..10^0 RMSE.
        assert_eq!(rgb(339, 239), palette[0]);
        // 10^0.4 ms, 10^-0.4 RMSE: x = 60 + 0.4 × 279 ≈ 172, y = 239 − 0.6 × 179 ≈ 132.
        assert_eq!(rgb(172, 132), palette[1]);
        assert_eq!(rgb(60, 60), palette[2]);
        assert_eq!(rgb(339, 60), palette[3]);
        // Discs of radius 5.
        assert_eq!(rgb(177, 132), palette[1]);
        assert_eq!(rgb(172, 127), palette[1]);
        assert_eq!(rgb(179, 132), [30, 30, 30]);
        // The front is white between the points, the plot is background away from it.
        assert_eq!(rgb(116, 96), [255, 255, 255]);
        assert_eq!(rgb(100, 200), [30, 30, 30]);
        // The axes and a decade tick below the x axis; the margin is background.
        assert_eq!(rgb(60, 180), [190, 190, 190]);
        assert_eq!(rgb(250, 239), [190, 190, 190]);
        assert_eq!(rgb(339, 245), [190, 190, 190]);
        assert_eq!(rgb(20, 20), [30, 30, 30]);
        // A minor tick at 2 ms: 60 + log10(2) × 279 ≈ 144.
        assert_eq!(rgb(144, 242), [190, 190, 190]);
        assert_eq!(rgb(144, 246), [30, 30, 30]);
    }

    #[test]
    fn chart_copes_with_odd_sizes_and_many_variants() {
        let report = Report {
            variants: (0..20)
                .map(|i| variant(&format!("v{i}"), 0.01 * f64::from(i + 1), 1e-6))
                .collect(),
            ..Report::default()
        };
        let (img, palette) = error_time_chart(&report, 0, 0);
        assert_eq!(img.dimensions(), (0, 0));
        let mut unique = palette.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), 20);
        let (img, _) = error_time_chart(&report, 30, 7);
        assert_eq!(img.dimensions(), (30, 7));
        // RMSE below 1e-3 is drawn at 1e-3: on the bottom axis (margins 60 and 50 px here).
        // x spans 10^-2..10^0 ms over 60..=239: 0.2 ms lands at 60 + 0.6505 × 179 ≈ 176.
        let (img, palette) = error_time_chart(&report, 300, 200);
        let p = img.get_pixel(176, 149).0;
        assert_eq!([p[0], p[1], p[2]], palette[19]);
    }
}
