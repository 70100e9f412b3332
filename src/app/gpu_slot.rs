//! `GpuSlot`: the app's GPU in one place: the viewport on its own device (when there is one),
//! the adapter it names in the status line, why there is no viewport, and the recovery from
//! device faults ([`GpuSlot::check_fault`]): a faulted device is let go and the viewport starts
//! again on a new one, while the window and the scene go on.

use crate::gpu::GpuContext;

use super::viewport::Viewport;

/// How many faulted viewport devices are replaced before the viewport stays off: a device that
/// fails again and again (a driver that keeps resetting) is not retried forever.
const MAX_DEVICE_RECOVERIES: u32 = 3;

/// The viewport, its adapter and its fault recovery.
pub struct GpuSlot {
    /// The viewport, when a GPU is available.
    pub viewport: Option<Viewport>,
    /// Why there is no viewport, if there is none.
    problem: Option<String>,
    /// The adapter in words, for the status line.
    adapter: String,
    /// Where a new viewport device comes from after a fault: eframe's adapter, unless the
    /// viewport had to share eframe's device (then a fault cannot be survived).
    recovery_adapter: Option<wgpu::Adapter>,
    /// How many times the viewport's device was replaced after a fault.
    recoveries: u32,
}

impl GpuSlot {
    /// The viewport on a device of its own on eframe's adapter (see viewport.rs), or on
    /// eframe's device where the adapter allows only one (then without recovery from faults);
    /// none without eframe's wgpu renderer.
    #[must_use]
    pub fn new(render_state: Option<&eframe::egui_wgpu::RenderState>) -> Self {
        let Some(state) = render_state else {
            return Self {
                viewport: None,
                problem: Some("this app needs eframe's wgpu renderer".to_owned()),
                adapter: "none".to_owned(),
                recovery_adapter: None,
                recoveries: 0,
            };
        };
        let (gpu, own) = match GpuContext::new_device(&state.adapter) {
            Ok(gpu) => (gpu, Some(state.adapter.clone())),
            Err(e) => {
                log::warn!("the viewport shares egui's device ({e})");
                (GpuContext::from_render_state(state), None)
            }
        };
        Self {
            adapter: gpu.adapter_summary(),
            viewport: Some(Viewport::new(gpu)),
            problem: None,
            recovery_adapter: own,
            recoveries: 0,
        }
    }

    /// The viewport's GPU, shared by background jobs (None without a viewport).
    #[must_use]
    pub fn gpu(&self) -> Option<&GpuContext> {
        self.viewport.as_ref().map(Viewport::gpu)
    }

    /// The adapter in words.
    #[must_use]
    pub fn adapter(&self) -> &str {
        &self.adapter
    }

    /// Why there is no viewport, if there is none.
    #[must_use]
    pub fn problem(&self) -> Option<&str> {
        self.problem.as_deref()
    }

    /// How many times the viewport's device has been replaced after a fault.
    #[must_use]
    pub fn recoveries(&self) -> u32 {
        self.recoveries
    }

    /// After the viewport's device reported a fault (lost, or a validation error), the viewport
    /// is let go (nothing drawn on that device can be trusted, and every further call only adds
    /// errors) and a new one starts on a new device: the scene and everything else stay. A
    /// device that keeps failing is not replaced forever. Returns what happened, for the status
    /// line.
    pub fn check_fault(&mut self) -> Option<String> {
        let viewport = self.viewport.as_ref()?;
        // A lost device's callback runs on a poll; this one never waits.
        let _ = viewport.gpu().device.poll(wgpu::PollType::Poll);
        viewport.gpu().fault()?;
        // Every call on a destroyed device fails validation before wgpu reports the loss itself,
        // once its queue has drained: wait for that (only now, with the device already broken)
        // so the message names the cause, not its first symptom.
        let _ = viewport.gpu().wait();
        let fault = viewport.gpu().fault()?;
        self.viewport = None;
        log::warn!("viewport device fault: {fault}");
        let replacement = match &self.recovery_adapter {
            Some(adapter) if self.recoveries < MAX_DEVICE_RECOVERIES => {
                // After a real loss the adapter may refuse: then any adapter will do, since
                // frames reach egui as copies.
                GpuContext::new_device(adapter)
                    .or_else(|_| GpuContext::headless(None))
                    .map_err(|e| e.to_string())
            }
            Some(_) => Err(format!(
                "the viewport's device failed {} times",
                MAX_DEVICE_RECOVERIES + 1
            )),
            None => Err("the viewport shares the window's device".to_owned()),
        };
        Some(match replacement {
            Ok(gpu) => {
                self.recoveries += 1;
                self.adapter = gpu.adapter_summary();
                self.viewport = Some(Viewport::new(gpu));
                format!("{fault}: the viewport restarted on a new GPU device; the scene is kept")
            }
            Err(why) => {
                let problem = format!(
                    "{fault}: the viewport is off ({why}); the scene is kept, restart the app \
                     to render again"
                );
                self.problem = Some(problem.clone());
                problem
            }
        })
    }
}
