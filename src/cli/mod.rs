//! The CLI subcommands, each owning its arguments, and what they share: the failure kinds and
//! the headless GPU.

use specular_lab::gpu::{GpuContext, GpuError};

pub mod args;
pub mod bench;
pub mod progress;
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

/// The environment variable of the CLI's fault test hook: `lose-device` destroys the device,
/// `validation-error` makes one uncaught validation error, both right before the first render.
pub const TEST_GPU_FAULT_VAR: &str = "SPECULAR_LAB_TEST_GPU_FAULT";

/// Injects the fault `SPECULAR_LAB_TEST_GPU_FAULT` names, if any: how the tests check that a lost
/// device or a validation error ends a command with one line and exit 1.
pub fn inject_test_fault(gpu: &GpuContext) {
    match std::env::var(TEST_GPU_FAULT_VAR).as_deref() {
        Ok("lose-device") => gpu.device.destroy(),
        Ok("validation-error") => {
            // MAP_READ may only go with COPY_DST: wgpu refuses this buffer.
            let _ = gpu.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("test fault"),
                size: 4,
                usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::STORAGE,
                mapped_at_creation: false,
            });
        }
        _ => {}
    }
}

/// A fault the device reported, as the command's failure (exit 1).
///
/// # Errors
/// [`Failure::Runtime`] naming the fault.
pub fn check_gpu_faults(gpu: &GpuContext) -> Result<(), Failure> {
    match gpu.fault() {
        Some(fault) => Err(Failure::Runtime(anyhow::anyhow!("{fault}"))),
        None => Ok(()),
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
