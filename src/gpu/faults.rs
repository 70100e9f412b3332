//! GPU faults the program did not cause by a wrong call it could check: a lost device (driver
//! reset, `Device::destroy`) and validation errors no error scope caught. wgpu's default for the
//! latter is a panic; here both are recorded, so the CLI can end with one line and the app can
//! show a message.

use std::sync::{Arc, Mutex, PoisonError};

/// The faults a device reported, shared by every clone of its [`super::GpuContext`]: the loss,
/// and the first uncaught error.
#[derive(Debug, Default)]
pub struct GpuFaults {
    lost: Mutex<Option<String>>,
    error: Mutex<Option<String>>,
}

impl GpuFaults {
    /// Installs the uncaptured-error and device-lost callbacks on `device`, replacing wgpu's
    /// panicking default, and returns where they record.
    #[must_use]
    pub fn install(device: &wgpu::Device) -> Arc<Self> {
        let faults = Arc::new(Self::default());
        let on_error = Arc::clone(&faults);
        device.on_uncaptured_error(Arc::new(move |error: wgpu::Error| {
            let kind = match &error {
                wgpu::Error::OutOfMemory { .. } => "out of GPU memory",
                wgpu::Error::Validation { .. } => "GPU validation error",
                wgpu::Error::Internal { .. } => "internal GPU error",
            };
            let detail = match &error {
                wgpu::Error::OutOfMemory { source } => source.to_string(),
                wgpu::Error::Validation { description, .. }
                | wgpu::Error::Internal { description, .. } => description.clone(),
            };
            record(&on_error.error, format!("{kind}: {}", one_line(&detail)));
        }));
        let on_lost = Arc::clone(&faults);
        device.set_device_lost_callback(move |reason, message| {
            let reason = match reason {
                wgpu::DeviceLostReason::Destroyed => "destroyed",
                wgpu::DeviceLostReason::Unknown => "reason unknown",
            };
            let message = one_line(&message);
            let detail = if message.is_empty() {
                String::new()
            } else {
                format!(": {message}")
            };
            record(
                &on_lost.lost,
                format!("the GPU device was lost ({reason}){detail}"),
            );
        });
        faults
    }

    /// The fault to report, if any: a loss before any error, since every call on a lost
    /// device fails too (and its callback may come after those errors).
    #[must_use]
    pub fn first(&self) -> Option<String> {
        let read = |slot: &Mutex<Option<String>>| {
            slot.lock().unwrap_or_else(PoisonError::into_inner).clone()
        };
        read(&self.lost).or_else(|| read(&self.error))
    }
}

/// Keeps `fault` in `slot` unless an earlier one is there: the first is the cause, the rest
/// follow from it.
fn record(slot: &Mutex<Option<String>>, fault: String) {
    let mut kept = slot.lock().unwrap_or_else(PoisonError::into_inner);
    if kept.is_none() {
        *kept = Some(fault);
    }
}

/// A multi-line wgpu message as one line: its non-empty lines, trimmed, joined by ": ".
fn one_line(text: &str) -> String {
    text.lines()
        .map(|line| line.trim().trim_end_matches(':'))
        .filter(|line| !line.is_empty())
        .collect::<Vec<_>>()
        .join(": ")
}
