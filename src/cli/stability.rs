//! `specular-lab stability`: the GPU probe against the f64 mirror, as a table.

use std::path::Path;

use specular_lab::gpu::GpuContext;
use specular_lab::experiments::stability::run_stability;

/// Prints the report, writes the CSV if asked, and says whether the contract holds.
///
/// # Errors
/// When the probe or the CSV write fails.
pub fn run(gpu: &GpuContext, csv: Option<&Path>, overwrite: bool) -> anyhow::Result<bool> {
    let report = run_stability(gpu)?;
    println!("{}", report.to_table());
    if let Some(path) = csv {
        specular_lab::export::write_atomic(path, report.to_csv().as_bytes(), overwrite)?;
        println!("wrote {}", path.display());
    }
    Ok(report.passed())
}
