//! The report, "error against run time": how far each shading variant's GPU image lies from the
//! 8×8-supersampled f64 reference, against what it costs per frame.
//!
//! The GPU side renders and times the variants; this module measures their error
//! ([`full_image_error`], [`specular_error`]), finds the variants worth their cost
//! ([`pareto_front`]), and writes the result as Markdown, CSV and a log-log chart
//! ([`Report`], [`error_time_chart`], [`error_time_chart_svg`], [`write_report_files`]).
//!
//! All errors are in 8-bit units: 1.0 is one least significant bit of a unorm8 target.

pub mod chart;
pub mod files;
pub mod metrics;
pub mod pareto;
pub mod run;
pub mod table;
#[cfg(test)]
mod tests;

use std::path::PathBuf;

use crate::export::ExportError;

pub use chart::{
    ERROR_AXIS_TITLE, Marker, error_time_chart, error_time_chart_svg, palette_colour,
    time_axis_title,
};
pub use files::{ChartFiles, write_report_files};
pub use metrics::{ErrorMetrics, full_image_error, psnr_db, specular_error};
pub use pareto::{RMSE_TIE_LSB, error_tie, pareto_front, time_tie, verdict};
pub use run::{ReportOptions, VariantSpec, reference_image, report_scene, run_report, variants};

/// How one variant's frame time was measured and what came out.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Timing {
    /// Median frame time in milliseconds, by `method` (GPU timestamps where the adapter has
    /// them): the figure the Pareto front and the ratios use.
    pub median_ms: f64,
    /// Fastest frame in milliseconds.
    pub min_ms: f64,
    /// Slowest frame in milliseconds.
    pub max_ms: f64,
    /// Lower quartile of the frame times in milliseconds, over every interleaved round: with
    /// [`Self::q3_ms`] the spread the Pareto front's tie rule uses ([`time_tie`]).
    pub q1_ms: f64,
    /// Upper quartile in milliseconds.
    pub q3_ms: f64,
    /// Number of frames timed.
    pub frames: usize,
    /// How the time was taken: "GPU timestamps" or "wall clock".
    pub method: String,
    /// Median wall clock per frame, submit to GPU idle, in milliseconds: beside a GPU time it
    /// shows how much of the wall clock is overhead.
    pub wall_median_ms: f64,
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

/// A report that could not be made, read or written.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A render failed.
    #[error(transparent)]
    Render(#[from] crate::gpu::RenderError),
    /// The texture could not be loaded.
    #[error(transparent)]
    Texture(#[from] crate::texture::TextureError),
    /// The requested size is beyond the adapter for a supersampled variant.
    #[error("{0}")]
    TooLarge(String),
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
    /// The chart could not be drawn (too small, or plotters failed).
    #[error("report chart: {0}")]
    Chart(String),
    /// The CSV text is not what [`Report::to_csv`] writes.
    #[error("report CSV, line {line}: {reason}")]
    Csv {
        /// The line (from 1) where the faulty record starts.
        line: usize,
        /// What is wrong there.
        reason: String,
    },
}
