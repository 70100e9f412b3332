//! `GpuSlot`: the app's GPU in one place: the viewport on the path its adapter takes
//! ([`ViewportPath`]: a device of its own, or eframe's), the adapter it names in the status
//! line, why there is no viewport, and the recovery from device faults
//! ([`GpuSlot::check_fault`]): a faulted device is let go and the viewport starts again on a new
//! one of its own, while the window and the scene go on.

use eframe::egui_wgpu::RenderState;

use crate::gpu::GpuContext;

use super::shown_frame::ShownFrame;
use super::viewport::Viewport;
use super::viewport_path::ViewportPath;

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
    /// Where a new viewport device comes from after a fault: eframe's adapter.
    recovery_adapter: Option<wgpu::Adapter>,
    /// How many times the viewport's device was replaced after a fault.
    recoveries: u32,
}

impl GpuSlot {
    /// The viewport on the path eframe's adapter takes ([`ViewportPath::from_env`]); none
    /// without eframe's wgpu renderer.
    #[must_use]
    pub fn new(render_state: Option<&RenderState>) -> Self {
        let Some(state) = render_state else {
            return Self {
                viewport: None,
                problem: Some("this app needs eframe's wgpu renderer".to_owned()),
                adapter: "none".to_owned(),
                recovery_adapter: None,
                recoveries: 0,
            };
        };
        Self::with_path(state, ViewportPath::from_env(&state.adapter))
    }

    /// The viewport on `path`: Readback on a device of its own on eframe's adapter (on eframe's
    /// device, shown natively, where the adapter gives only one: a copy within one device buys
    /// nothing), Native on eframe's device.
    #[must_use]
    pub fn with_path(state: &RenderState, path: ViewportPath) -> Self {
        let viewport = match path {
            ViewportPath::Readback => match GpuContext::new_device(&state.adapter) {
                Ok(gpu) => Viewport::new(gpu, ShownFrame::readback()),
                Err(e) => {
                    log::warn!("the viewport shares egui's device, shown natively ({e})");
                    native_viewport(state)
                }
            },
            ViewportPath::Native => native_viewport(state),
        };
        log::info!("viewport path: {}", viewport.path().name());
        Self {
            adapter: viewport.gpu().adapter_summary(),
            viewport: Some(viewport),
            problem: None,
            recovery_adapter: Some(state.adapter.clone()),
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
    /// errors) and a new one starts on a new device of its own, on the readback path: the scene
    /// and everything else stay. A device that keeps failing is not replaced forever. Returns
    /// what happened, for the status line.
    ///
    /// On the native path the faulted device is eframe's own: the viewport still moves to a
    /// device of its own (enough after a validation error), but eframe 0.37 does not replace a
    /// lost device of its own, so after a real loss the window itself stops painting and only a
    /// restart brings it back.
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
            None => Err("there is no adapter to ask for a new device".to_owned()),
        };
        Some(match replacement {
            Ok(gpu) => {
                self.recoveries += 1;
                self.adapter = gpu.adapter_summary();
                self.viewport = Some(Viewport::new(gpu, ShownFrame::readback()));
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

/// A viewport on eframe's own device, its frames painted from the texture they render into.
fn native_viewport(state: &RenderState) -> Viewport {
    Viewport::new(
        GpuContext::from_render_state(state),
        ShownFrame::native(state),
    )
}
