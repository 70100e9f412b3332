//! The stability report's table: one [`Row`] per model × form × decade, as Markdown for the
//! terminal and as CSV.

use std::fmt::Write as _;

use serde::Serialize;

use super::{Decade, MIN_CASES, TOLERANCE};
use crate::experiments::csv_text;
use crate::shading::{Model, SpecForm};

/// The figures of one model × form × decade.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Row {
    /// The specular model.
    pub model: Model,
    /// Which WGSL function.
    pub form: SpecForm,
    /// The shininess bucket.
    pub decade: Decade,
    /// Cases analyzed (sweep cases included).
    pub cases: usize,
    /// Cases whose reference range under the input perturbations is wider than [`TOLERANCE`]
    /// (a property of the case: the same for both forms).
    pub ill_conditioned: usize,
    /// Cases neither ill-conditioned nor with a NaN/Inf output: those [`Row::max_abs`] and
    /// [`Row::max_rel`] are taken over.
    pub well_conditioned: usize,
    /// Largest abs error of diffuse or specular (normalized cases divided by the factor) over
    /// the well-conditioned cases: the figure the stable form is held to.
    pub max_abs: f64,
    /// Largest abs error as [`Row::max_abs`], but over every case with a finite output,
    /// ill-conditioned ones included; shown, not gated.
    pub max_abs_all: f64,
    /// Largest relative specular error over the well-conditioned cases where the reference
    /// exceeds [`REL_FLOOR`].
    pub max_rel: f64,
    /// Cases with a finite output outside the reference's range widened by [`TOLERANCE`], in
    /// diffuse or in specular.
    pub backward_errors: usize,
    /// Cases with a NaN or infinite output.
    pub nan_inf: usize,
    /// Every sweep of this model and decade is non-increasing (true when there is none).
    pub monotonic: bool,
}

impl Row {
    /// Why this row breaks the contract the stable form is held to, one reason per line;
    /// empty when it keeps it (naive rows are shown, never held to it: see
    /// [`StabilityReport::failures`]).
    #[must_use]
    pub fn failures(&self) -> Vec<String> {
        let mut out = Vec::new();
        let name = format!("{} {}", self.model.name(), self.decade.label);
        if self.cases == 0 {
            out.push(format!("{name}: no case"));
        } else if self.well_conditioned == 0 {
            out.push(format!(
                "{name}: no well-conditioned case with a finite output"
            ));
        }
        if self.nan_inf > 0 {
            out.push(format!("{name}: {} NaN/Inf outputs", self.nan_inf));
        }
        if self.max_abs.is_nan() || self.max_abs > TOLERANCE {
            out.push(format!(
                "{name}: max abs error {:.3e} over the tolerance {TOLERANCE:.3e} on a \
                 well-conditioned case",
                self.max_abs
            ));
        }
        if self.backward_errors > 0 {
            out.push(format!(
                "{name}: {} outputs outside the reference's range ± the tolerance",
                self.backward_errors
            ));
        }
        if !self.monotonic {
            out.push(format!("{name}: not monotonic along a sweep"));
        }
        out
    }
}

/// The whole report.
#[derive(Clone, Debug, Serialize)]
pub struct StabilityReport {
    /// The adapter that produced the outputs ("CPU twin" for [`cpu_twin_outputs`]).
    pub adapter: String,
    /// Stable rows (Phong decades, then Blinn-Phong decades), then naive rows in the same order.
    pub rows: Vec<Row>,
    /// Cases analyzed.
    pub total_cases: usize,
    /// Readable messages for the first violations of the contract by the stable form (at most
    /// 20, then one line counting all of them), and for malformed inputs.
    pub contract_violations: Vec<String>,
}

/// The columns of [`StabilityReport::to_table`].
pub const COLUMNS: usize = 11;

/// What the table's less obvious columns mean, one line each, printed below it.
pub const COLUMN_NOTES: [&str; 5] = [
    "ill-cond.: cases where a 2-ulp change of the f32 inputs (of their unit vectors, in \
     direction and length) moves the f64 reference by more than 1/1024",
    "max abs err: over the other (well-conditioned) cases; the stable form must stay within \
     1/1024",
    "max abs err (all): over every case, ill-conditioned ones included; shown, not gated",
    "max rel err: over the well-conditioned cases whose reference specular exceeds 1e-6",
    "backward: outputs outside the reference's 2-ulp range ± 1/1024; must be 0 for the stable \
     form",
];

/// The mark after a "max abs err (all)" figure that [`STEP_NOTE`] explains.
pub const STEP_MARK: &str = "†";

/// Why a stable row that passes can show "max abs err (all)" up to 1.000e0.
pub const STEP_NOTE: &str = "†: a stable row that passes can show max abs err (all) up to \
     1.000e0: ill-conditioned cases on a step of the shading contract (Phong's cut-off at R·V = 0, \
     the light or the viewer at the horizon), where a 2-ulp change of the f32 input moves the \
     reference across the step, from c^n (near 1 at low n) to 0. The figure is the step's \
     height, not an error of the form: such cases are left out of the gated max abs err.";

/// Whether `row`'s "max abs err (all)" carries [`STEP_MARK`]: a stable row that passes, with an
/// error over every case beyond the tolerance (it can only come from ill-conditioned cases).
#[must_use]
pub fn step_marked(row: &Row) -> bool {
    row.form == SpecForm::Stable && row.failures().is_empty() && row.max_abs_all > TOLERANCE
}

impl StabilityReport {
    /// Whether the stable form passed: in every stable row no NaN/Inf, max abs error over the
    /// well-conditioned cases within [`TOLERANCE`], no backward error, monotonic, at least one
    /// well-conditioned case; no contract violation; at least [`MIN_CASES`] cases.
    #[must_use]
    pub fn passed(&self) -> bool {
        self.failures().is_empty()
    }

    /// Ill-conditioned cases in all (each case counted once, not once per form).
    #[must_use]
    pub fn ill_conditioned(&self) -> usize {
        self.rows
            .iter()
            .filter(|r| r.form == SpecForm::Stable)
            .map(|r| r.ill_conditioned)
            .sum()
    }

    /// Why the report fails, one reason per line; empty when it passes.
    #[must_use]
    pub fn failures(&self) -> Vec<String> {
        let mut out = Vec::new();
        if self.total_cases < MIN_CASES {
            out.push(format!(
                "only {} cases (at least {MIN_CASES} needed)",
                self.total_cases
            ));
        }
        for row in self.rows.iter().filter(|r| r.form == SpecForm::Stable) {
            out.extend(row.failures());
        }
        if !self.contract_violations.is_empty() {
            out.push(format!(
                "{} contract violation message(s)",
                self.contract_violations.len()
            ));
        }
        out
    }

    /// An aligned plain-text table (markdown-compatible pipes): a header line with the adapter
    /// and the number of cases, one line per row (stable rows, then naive rows), a line per
    /// less obvious column saying what it counts, the PASS or FAIL line with the reasons, and
    /// the contract violations if any.
    #[must_use]
    pub fn to_table(&self) -> String {
        let header = HEADER;
        let cells: Vec<[String; COLUMNS]> = self.rows.iter().map(row_cells).collect();
        let mut widths = header.map(str::len);
        for row in &cells {
            for (w, c) in widths.iter_mut().zip(row) {
                *w = (*w).max(c.chars().count());
            }
        }
        let mut out = format!(
            "Stability report: adapter {}, {} cases ({} ill-conditioned), tolerance \
             {TOLERANCE:.3e} (1/1024) abs\n\n",
            self.adapter,
            self.total_cases,
            self.ill_conditioned()
        );
        push_line(&mut out, &header.map(str::to_owned), &widths);
        let rule = widths.map(|w| "-".repeat(w));
        push_line(&mut out, &rule, &widths);
        for row in &cells {
            push_line(&mut out, row, &widths);
        }
        out.push('\n');
        for note in COLUMN_NOTES {
            let _ = writeln!(out, "{note}");
        }
        if self.rows.iter().any(step_marked) {
            let _ = writeln!(out, "{STEP_NOTE}");
        }
        let failures = self.failures();
        if failures.is_empty() {
            out.push_str("\nPASS\n");
        } else {
            let _ = writeln!(out, "\nFAIL: {}", failures.join("; "));
        }
        if !self.contract_violations.is_empty() {
            out.push_str("\nContract violations:\n");
            for m in &self.contract_violations {
                let _ = writeln!(out, "- {m}");
            }
        }
        out
    }

    /// The rows as CSV, with a header line; fields holding commas or quotes are quoted.
    #[must_use]
    pub fn to_csv(&self) -> String {
        let header = [
            "adapter",
            "model",
            "form",
            "shininess",
            "lo",
            "hi",
            "cases",
            "ill_conditioned",
            "well_conditioned",
            "max_abs_err",
            "max_abs_err_all",
            "max_rel_err",
            "backward_errors",
            "nan_inf",
            "monotonic",
        ]
        .map(str::to_owned)
        .to_vec();
        let rows = self.rows.iter().map(|r| {
            vec![
                self.adapter.clone(),
                r.model.name().to_owned(),
                r.form.name().to_owned(),
                r.decade.label.clone(),
                format!("{:e}", r.decade.lo),
                format!("{:e}", r.decade.hi),
                r.cases.to_string(),
                r.ill_conditioned.to_string(),
                r.well_conditioned.to_string(),
                format!("{:e}", r.max_abs),
                format!("{:e}", r.max_abs_all),
                format!("{:e}", r.max_rel),
                r.backward_errors.to_string(),
                r.nan_inf.to_string(),
                r.monotonic.to_string(),
            ]
        });
        csv_text(std::iter::once(header).chain(rows))
    }
}

/// The table cells of one row; an error figure with no case to rest on shows as "-".
/// The table's column titles, in the order of [`row_cells`].
pub const HEADER: [&str; COLUMNS] = [
    "model",
    "form",
    "shininess",
    "cases",
    "ill-cond.",
    "max abs err",
    "max abs err (all)",
    "max rel err",
    "backward",
    "NaN/Inf",
    "monotonic",
];

/// The cells of `r`'s table row, as [`HEADER`] names them.
#[must_use]
pub fn row_cells(r: &Row) -> [String; COLUMNS] {
    let err = |x: f64, over: usize| {
        if over > 0 {
            format!("{x:.3e}")
        } else {
            "-".to_owned()
        }
    };
    let all = err(r.max_abs_all, r.cases - r.nan_inf.min(r.cases));
    [
        r.model.name().to_owned(),
        r.form.name().to_owned(),
        r.decade.label.clone(),
        r.cases.to_string(),
        r.ill_conditioned.to_string(),
        err(r.max_abs, r.well_conditioned),
        if step_marked(r) {
            format!("{all} {STEP_MARK}")
        } else {
            all
        },
        err(r.max_rel, r.well_conditioned),
        r.backward_errors.to_string(),
        r.nan_inf.to_string(),
        if r.monotonic { "yes" } else { "no" }.to_owned(),
    ]
}

/// Appends `| a | b | … |` with every cell padded to its column's width.
fn push_line(out: &mut String, cells: &[String; COLUMNS], widths: &[usize; COLUMNS]) {
    out.push('|');
    for (c, &w) in cells.iter().zip(widths) {
        let _ = write!(out, " {c:<w$} |");
    }
    out.push('\n');
}
