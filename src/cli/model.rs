//! `specular-lab model check FILE`: a user's model file checked on the GPU.

use std::path::PathBuf;

use clap::Subcommand;

use super::Failure;
use crate::experiments::model_check;
use crate::model_file;

/// Model file commands.
#[derive(Subcommand)]
pub enum ModelCommand {
    /// Check a model file (WGSL with a `// @model` header) on the GPU: NaN/Inf and negative
    /// values over hard cases, values above its bound, reciprocity, directional albedo against
    /// incidence and the falloff's shape, at each parameter's range ends and default. Exits 0
    /// when clean, 1 when NaN/Inf or negative values are found, 2 for a bad file.
    Check {
        /// The model file.
        #[arg(value_name = "FILE.wgsl")]
        file: PathBuf,
    },
}

/// Runs a model command.
///
/// # Errors
/// [`Failure::Usage`] for a bad file (its `file:line:col`), [`Failure::Runtime`] when the GPU
/// fails or the model gives NaN/Inf or negative values.
pub fn run(command: &ModelCommand) -> Result<(), Failure> {
    match command {
        ModelCommand::Check { file } => {
            let model =
                model_file::load_model_file(file).map_err(|e| Failure::Usage(e.to_string()))?;
            let gpu = super::headless_gpu()?;
            let check =
                model_check::check_model(&gpu, &model).map_err(|e| Failure::Runtime(e.into()))?;
            super::check_gpu_faults(&gpu)?;
            println!("{}", file.display());
            print!("{}", check.to_markdown());
            println!("(adapter {}, GPU f32 values)", gpu.adapter_summary());
            if check.broken() {
                return Err(Failure::Runtime(anyhow::anyhow!(
                    "{}: NaN/Inf or negative values (see the table)",
                    file.display()
                )));
            }
            Ok(())
        }
    }
}
