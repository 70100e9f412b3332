//! `ViewportPath`: how the viewport's frames reach the screen, and which one the app takes.
//!
//! `Readback`: the floor renders on a device of its own, each changed frame is copied back to
//! the CPU and uploaded again as an egui texture. It costs a copy each way and a frame or more of
//! latency, and buys recovery from the viewport's own device faults while the window goes on.
//!
//! `Native`: the floor renders on eframe's own device into a texture registered with `egui_wgpu`,
//! which egui paints in the very frame it was rendered: no copy, no added latency. A fault of that
//! device is eframe's own (see `GpuSlot::check_fault`).

/// The environment variable that overrides the automatic choice: `native` or `readback`.
pub const VIEWPORT_PATH_VARIABLE: &str = "SPECULAR_LAB_VIEWPORT_PATH";

/// How the viewport's frames reach the screen (see the module's note).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViewportPath {
    /// A device of its own, each frame copied back and uploaded as an egui texture.
    Readback,
    /// eframe's device, the frame painted by egui from the texture it was rendered into.
    Native,
}

impl ViewportPath {
    /// Both paths.
    pub const ALL: [Self; 2] = [Self::Readback, Self::Native];

    /// The name the environment variable takes.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Readback => "readback",
            Self::Native => "native",
        }
    }

    /// The path for an adapter of `device_type` when nothing overrides it: Native on a real GPU,
    /// Readback on a software rasterizer.
    #[must_use]
    pub fn auto(device_type: wgpu::DeviceType) -> Self {
        // On a software rasterizer (lavapipe, llvmpipe) the GPU is the same two cores that run
        // the UI, and egui's own paint is most of a frame, so leaving the copy out buys little.
        // Measured on lavapipe (release, 2 shared cores, `bench` section 6, 3 s drags in the
        // 1400×820 window, two alternating runs of each path): readback uploaded 896–1291 KiB a
        // frame and took 4.1–5.5 ms of UI CPU on the rail and orbit drags against 2.0–2.1
        // native; the median frame gap was 74–80 ms readback against 68–77 native (the empty
        // window's 42–48). A few per cent of a frame, against the readback path's device of its
        // own, which keeps the viewport's faults apart from the window.
        if device_type == wgpu::DeviceType::Cpu {
            Self::Readback
        } else {
            Self::Native
        }
    }

    /// The path `value` (the environment variable's, if set) names, else the automatic one for
    /// `device_type`; with a warning when `value` names neither path.
    #[must_use]
    pub fn choose(value: Option<&str>, device_type: wgpu::DeviceType) -> (Self, Option<String>) {
        let auto = Self::auto(device_type);
        let Some(value) = value.map(str::trim).filter(|v| !v.is_empty()) else {
            return (auto, None);
        };
        match Self::ALL
            .into_iter()
            .find(|path| path.name().eq_ignore_ascii_case(value))
        {
            Some(path) => (path, None),
            None => (
                auto,
                Some(format!(
                    "{VIEWPORT_PATH_VARIABLE}={value:?} is neither \"native\" nor \"readback\"; \
                     taking the automatic choice ({}) for this adapter",
                    auto.name()
                )),
            ),
        }
    }

    /// The path for `adapter`, overridden by [`VIEWPORT_PATH_VARIABLE`]; a bad value is logged
    /// as a warning and the automatic choice taken.
    #[must_use]
    pub fn from_env(adapter: &wgpu::Adapter) -> Self {
        let value = std::env::var(VIEWPORT_PATH_VARIABLE).ok();
        let (path, warning) = Self::choose(value.as_deref(), adapter.get_info().device_type);
        if let Some(warning) = warning {
            log::warn!("{warning}");
        }
        path
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_real_gpu_takes_the_native_path_and_a_software_rasterizer_the_readback_path() {
        for device_type in [
            wgpu::DeviceType::DiscreteGpu,
            wgpu::DeviceType::IntegratedGpu,
            wgpu::DeviceType::VirtualGpu,
            wgpu::DeviceType::Other,
        ] {
            assert_eq!(ViewportPath::auto(device_type), ViewportPath::Native);
        }
        assert_eq!(
            ViewportPath::auto(wgpu::DeviceType::Cpu),
            ViewportPath::Readback
        );
    }

    #[test]
    fn the_variable_overrides_the_automatic_choice_either_way() {
        let cpu = wgpu::DeviceType::Cpu;
        let gpu = wgpu::DeviceType::DiscreteGpu;
        assert_eq!(
            ViewportPath::choose(Some("native"), cpu),
            (ViewportPath::Native, None)
        );
        assert_eq!(
            ViewportPath::choose(Some(" Readback "), gpu),
            (ViewportPath::Readback, None)
        );
        assert_eq!(
            ViewportPath::choose(None, gpu),
            (ViewportPath::Native, None)
        );
        assert_eq!(
            ViewportPath::choose(Some(""), cpu),
            (ViewportPath::Readback, None)
        );
    }

    #[test]
    fn a_bad_value_warns_naming_the_variable_and_the_accepted_values_then_goes_automatic() {
        let (path, warning) = ViewportPath::choose(Some("zero-copy"), wgpu::DeviceType::Cpu);
        assert_eq!(path, ViewportPath::Readback);
        let warning = warning.unwrap_or_default();
        for part in [
            "SPECULAR_LAB_VIEWPORT_PATH",
            "\"zero-copy\"",
            "\"native\"",
            "\"readback\"",
            "automatic choice (readback)",
        ] {
            assert!(warning.contains(part), "{part} missing from: {warning}");
        }
    }
}
