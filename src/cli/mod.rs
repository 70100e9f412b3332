//! The CLI subcommands, each owning its arguments, and what they share: the failure kinds and
//! the headless GPU.

use specular_lab::gpu::{GpuContext, GpuError};

pub mod args;
pub mod bench;
pub mod render;
pub mod report;
pub mod scene;
pub mod stability;

/// How a command failed: bad input (exit 2, one line naming the flag) or a runtime failure
/// (exit 1).
pub enum Failure {
    /// Bad input: nothing was done.
    Usage(String),
    /// The work failed.
    Runtime(anyhow::Error),
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        Self::Runtime(e)
    }
}

/// The headless GPU on the backends of `WGPU_BACKEND` (a bad value is a usage error).
///
/// # Errors
/// [`Failure::Usage`] for a bad `WGPU_BACKEND`, [`Failure::Runtime`] without an adapter.
pub fn headless_gpu() -> Result<GpuContext, Failure> {
    headless_gpu_on(None)
}

/// The headless GPU on `backends` (None: `WGPU_BACKEND`, else every backend).
///
/// # Errors
/// As [`headless_gpu`].
pub fn headless_gpu_on(backends: Option<wgpu::Backends>) -> Result<GpuContext, Failure> {
    GpuContext::headless(backends).map_err(|e| match e {
        GpuError::UnknownBackend(_) => Failure::Usage(format!("WGPU_BACKEND: {e}")),
        other => Failure::Runtime(other.into()),
    })
}
