//! Writing a report's files (report.md, report.csv, report.png, report.svg) into a folder, all or
//! none.

use std::path::{Path, PathBuf};

use super::{Report, ReportError};
use crate::export::{check_destination, write_atomic};

const MARKDOWN_FILE: &str = "report.md";
const CSV_FILE: &str = "report.csv";
const PLOT_FILE: &str = "report.png";
const SVG_FILE: &str = "report.svg";

/// The chart of a report as the files hold it.
pub struct ChartFiles {
    /// report.png: [`super::error_time_chart`] encoded with `crate::export::encode_png`.
    pub png: Vec<u8>,
    /// report.svg: [`super::error_time_chart_svg`].
    pub svg: String,
}

/// Writes `report.md`, `report.csv` and, if `chart` is given, `report.png` and `report.svg` into
/// `dir`, each atomically, creating `dir` if missing. Returns the paths written, in that order.
///
/// Without `overwrite` all destinations are checked before any is written, and none is
/// written if one exists. Should a later write fail, the files this call created are removed
/// again; files it overwrote cannot be restored. An older chart is left alone when none is
/// given.
///
/// # Errors
/// [`ReportError::Folder`] if `dir` cannot be created; [`ReportError::Export`] naming the file
/// that exists (without `overwrite`) or could not be written.
pub fn write_report_files(
    dir: &Path,
    report: &Report,
    chart: Option<&ChartFiles>,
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
    if let Some(chart) = chart {
        files.push((dir.join(PLOT_FILE), &chart.png));
        files.push((dir.join(SVG_FILE), chart.svg.as_bytes()));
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
