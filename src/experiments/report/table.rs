//! The report as text: a Markdown table (report.md) and CSV (report.csv) that reads back.

use std::fmt::Write as _;

use super::chart::{RMSE_FLOOR, chart_point, chart_ranges, format_decade, palette_colour};
use super::{ErrorMetrics, RMSE_TIE_LSB, Report, ReportError, Timing, VariantResult, pareto_front};
use crate::experiments::csv_text;
use crate::gpu::timing::TimingMethod;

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
pub(super) const CSV_HEADER: [&str; 19] = [
    "variant",
    "median_ms",
    "min_ms",
    "max_ms",
    "q1_ms",
    "q3_ms",
    "frames",
    "timing_method",
    "wall_clock_median_ms",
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

/// Splits CSV text into records with the line each starts on, through the `csv` crate (quoted
/// fields may hold commas, doubled quotes and line breaks; CRLF and a byte-order mark are
/// accepted; blank lines are skipped).
fn parse_csv_records(text: &str) -> Result<Vec<(usize, Vec<String>)>, ReportError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes());
    let mut records = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| ReportError::Csv {
            line: e.position().map_or(1, |p| p.line() as usize),
            reason: e.to_string(),
        })?;
        let line = record.position().map_or(1, |p| p.line() as usize);
        records.push((line, record.iter().map(str::to_owned).collect()));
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
    let frames = fields[6]
        .trim()
        .parse::<usize>()
        .map_err(|e| ReportError::Csv {
            line,
            reason: format!(
                "column 'frames': '{}' is not a frame count ({e})",
                fields[6]
            ),
        })?;
    if !matches!(fields[17].trim(), "true" | "false") {
        return Err(ReportError::Csv {
            line,
            reason: format!("column 'pareto': '{}' is not true or false", fields[17]),
        });
    }
    Ok(VariantResult {
        name: fields[0].clone(),
        timing: Timing {
            median_ms: number(1)?,
            min_ms: number(2)?,
            max_ms: number(3)?,
            q1_ms: number(4)?,
            q3_ms: number(5)?,
            frames,
            method: fields[7].clone(),
            wall_median_ms: number(8)?,
        },
        full: metrics(9)?,
        specular: metrics(13)?,
        note: fields[18].clone(),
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

    /// The table: one row per variant.
    fn write_variant_table(&self, out: &mut String) -> std::fmt::Result {
        writeln!(
            out,
            "| variant | ms median | ms quartiles | ms min–max | wall clock ms | RMSE | max | PSNR dB | % > 1 LSB \
             | spec RMSE | spec max | spec PSNR | spec % > 1 LSB | timing | note |"
        )?;
        writeln!(
            out,
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|"
        )?;
        for v in &self.variants {
            let t = &v.timing;
            writeln!(
                out,
                "| {} | {} | {}–{} | {}–{} | {} | {} | {} | {} frames, {} | {} |",
                md_cell(&v.name),
                fmt_sig(t.median_ms),
                fmt_sig(t.q1_ms),
                fmt_sig(t.q3_ms),
                fmt_sig(t.min_ms),
                fmt_sig(t.max_ms),
                fmt_sig(t.wall_median_ms),
                metric_cells(&v.full),
                metric_cells(&v.specular),
                t.frames,
                md_cell(&t.method),
                md_cell(&v.note)
            )?;
        }
        Ok(())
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
        for method in [TimingMethod::GpuTimestamps, TimingMethod::WallClock] {
            if methods.contains(&method.name()) {
                writeln!(out, "  - {}: {}", method.name(), method.description())?;
            }
        }
        writeln!(
            out,
            "- Errors in 8-bit units (1 LSB = 1/255) against the unquantized reference; \
             \"% > 1 LSB\" is the share of channel values off by more than 1 LSB; the spec \
             columns compare the specular contribution alone, over floor pixels."
        )?;
        writeln!(out)?;
        self.write_variant_table(out)?;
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
        // The tie rule in the words of pareto.rs.
        writeln!(
            out,
            "Pareto front (time vs full-image RMSE): {front}\n\nDifferences within the \
             measurement's noise are ties: RMSE within {RMSE_TIE_LSB} LSB (the reference's own \
             uncertainty) and time quartiles that overlap (frames pooled over interleaved rounds); of \
             variants tied in both the front names the faster.\n"
        )?;
        let ((x_lo, x_hi), (y_lo, y_hi)) = chart_ranges(self);
        writeln!(out, "![Error against run time](report.png)")?;
        writeln!(out)?;
        writeln!(
            out,
            "Colours in report.png and report.svg (x: median ms, {} to {}; y: full-image RMSE, \
             {} to {}, RMSE below {RMSE_FLOOR} drawn at it; both log scales with a tick per \
             decade; the white line is the Pareto front, the ringed marker the shipped variant; \
             markers cycle disc, triangle, square, diamond, cross in this order):",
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
        let header: Vec<String> = CSV_HEADER.iter().map(|&h| h.to_owned()).collect();
        let rows = self.variants.iter().enumerate().map(|(i, v)| {
            let t = &v.timing;
            let (f, s) = (&v.full, &v.specular);
            vec![
                v.name.clone(),
                t.median_ms.to_string(),
                t.min_ms.to_string(),
                t.max_ms.to_string(),
                t.q1_ms.to_string(),
                t.q3_ms.to_string(),
                t.frames.to_string(),
                t.method.clone(),
                t.wall_median_ms.to_string(),
                f.rmse.to_string(),
                f.max_abs.to_string(),
                f.psnr_db.to_string(),
                f.share_over_1_lsb.to_string(),
                s.rmse.to_string(),
                s.max_abs.to_string(),
                s.psnr_db.to_string(),
                s.share_over_1_lsb.to_string(),
                front.contains(&i).to_string(),
                v.note.clone(),
            ]
        });
        csv_text(std::iter::once(header).chain(rows))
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
