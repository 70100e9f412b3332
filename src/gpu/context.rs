//! The wgpu device: created headless for the CLI and tests, or borrowed from eframe.

use std::fmt::Write as _;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use super::faults::GpuFaults;

thread_local! {
    /// How many blocking waits ([`GpuContext::wait`]) this thread made.
    static WAITS_ON_THIS_THREAD: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// No usable adapter or device. The message names the fix.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    /// No adapter on any backend that was tried.
    #[error(
        "no usable GPU adapter found (backends tried: {tried}). Install Mesa's Vulkan driver \
         (Debian/Ubuntu: `apt-get install mesa-vulkan-drivers`) or try `WGPU_BACKEND=gl`"
    )]
    NoAdapter {
        /// The backends that were searched.
        tried: String,
    },
    /// `WGPU_BACKEND` or `--backend` named nothing wgpu knows.
    #[error("unknown backend '{0}': expected vulkan, gl, metal or dx12")]
    UnknownBackend(String),
    /// The adapter refused to give a device.
    #[error("the adapter {adapter} refused to create a device: {source}")]
    RequestDevice {
        /// The adapter's summary.
        adapter: String,
        /// wgpu's reason.
        source: wgpu::RequestDeviceError,
    },
}

/// Parses a backend name as `WGPU_BACKEND` and `--backend` accept it.
///
/// # Errors
/// [`GpuError::UnknownBackend`] for a name wgpu does not know.
pub fn parse_backends(name: &str) -> Result<wgpu::Backends, GpuError> {
    let backends = wgpu::Backends::from_comma_list(name);
    if backends.is_empty() {
        Err(GpuError::UnknownBackend(name.to_owned()))
    } else {
        Ok(backends)
    }
}

/// The device and queue every renderer uses, with the adapter they came from.
#[derive(Clone)]
pub struct GpuContext {
    /// The adapter in use.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// What the device's error and device-lost callbacks recorded.
    faults: Arc<GpuFaults>,
    /// How many times a thread blocked on this device (shared by clones): the app's test
    /// holds its UI thread to none during interaction.
    blocking_waits: Arc<AtomicU64>,
}

/// Ranks adapters: real GPUs first, then software rasterizers; Vulkan before GL on ties.
fn adapter_rank(info: &wgpu::AdapterInfo) -> (u8, u8) {
    let device = match info.device_type {
        wgpu::DeviceType::DiscreteGpu => 0,
        wgpu::DeviceType::IntegratedGpu => 1,
        wgpu::DeviceType::VirtualGpu => 2,
        wgpu::DeviceType::Cpu => 3,
        wgpu::DeviceType::Other => 4,
    };
    let backend = match info.backend {
        wgpu::Backend::Vulkan | wgpu::Backend::Metal | wgpu::Backend::Dx12 => 0,
        wgpu::Backend::Gl => 1,
        _ => 2,
    };
    (device, backend)
}

/// Picks the adapter from a list by [`adapter_rank`]. Choosing in code, rather than through
/// the Vulkan loader's `VK_DRIVER_FILES` (which it ignores when run as root), makes lavapipe
/// and llvmpipe work the same for every user.
#[must_use]
pub fn choose_adapter(adapters: &[wgpu::Adapter]) -> Option<wgpu::Adapter> {
    adapters
        .iter()
        .filter(|a| a.get_info().backend != wgpu::Backend::Noop)
        .min_by_key(|a| adapter_rank(&a.get_info()))
        .cloned()
}

/// The backends to search: `WGPU_BACKEND` if set, else Vulkan, Metal, DX12 and GL.
///
/// # Errors
/// [`GpuError::UnknownBackend`] when `WGPU_BACKEND` names nothing wgpu knows.
pub fn backends_from_env() -> Result<wgpu::Backends, GpuError> {
    match std::env::var("WGPU_BACKEND") {
        Ok(name) if !name.trim().is_empty() => parse_backends(&name),
        _ => Ok(wgpu::Backends::PRIMARY | wgpu::Backends::GL),
    }
}

impl GpuContext {
    /// Creates a device without any window: for the CLI, benchmarks and tests.
    ///
    /// `backends` overrides `WGPU_BACKEND`.
    ///
    /// # Errors
    /// [`GpuError`] when no adapter is found or it refuses a device.
    pub fn headless(backends: Option<wgpu::Backends>) -> Result<Self, GpuError> {
        let backends = match backends {
            Some(b) => b,
            None => backends_from_env()?,
        };
        let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        descriptor.backends = backends;
        let instance = wgpu::Instance::new(descriptor);
        let adapters = pollster::block_on(instance.enumerate_adapters(backends));
        for found in &adapters {
            log::info!("adapter found: {}", summary(&found.get_info()));
        }
        let adapter = choose_adapter(&adapters).ok_or_else(|| GpuError::NoAdapter {
            tried: backend_names(backends),
        })?;
        log::info!(
            "adapter chosen: {} (real GPUs first, then software rasterizers; Vulkan before GL)",
            summary(&adapter.get_info())
        );
        Self::new_device(&adapter)
    }

    /// A device of its own on `adapter` (eframe's, say), apart from every other device there:
    /// what it does wrong, up to losing itself, touches nothing else, so its owner can drop it
    /// and make another.
    ///
    /// # Errors
    /// [`GpuError::RequestDevice`] when the adapter refuses another device.
    pub fn new_device(adapter: &wgpu::Adapter) -> Result<Self, GpuError> {
        let (device, queue) = pollster::block_on(
            adapter.request_device(&device_descriptor(adapter)),
        )
        .map_err(|source| GpuError::RequestDevice {
            adapter: summary(&adapter.get_info()),
            source,
        })?;
        Ok(Self {
            faults: GpuFaults::install(&device),
            blocking_waits: Arc::default(),
            adapter: adapter.clone(),
            device,
            queue,
        })
    }

    /// Shares eframe's device, so that the viewport texture lives where egui draws. Its faults
    /// are recorded from here on (wgpu would panic on a validation error otherwise).
    #[must_use]
    pub fn from_render_state(state: &eframe::egui_wgpu::RenderState) -> Self {
        Self {
            faults: GpuFaults::install(&state.device),
            blocking_waits: Arc::default(),
            adapter: state.adapter.clone(),
            device: state.device.clone(),
            queue: state.queue.clone(),
        }
    }

    /// "name (backend, device type)", for status lines and reports.
    #[must_use]
    pub fn adapter_summary(&self) -> String {
        summary(&self.adapter.get_info())
    }

    /// The first fault the device reported (lost, or an uncaught validation error), if any:
    /// after one, nothing it renders can be trusted.
    #[must_use]
    pub fn fault(&self) -> Option<String> {
        self.faults.first()
    }

    /// The largest 2D texture the device accepts.
    #[must_use]
    pub fn max_texture_size(&self) -> u32 {
        self.device.limits().max_texture_dimension_2d
    }

    /// Blocks until the GPU has finished all submitted work.
    pub fn wait_idle(&self) {
        // A poll error means the device was lost; the next call on it reports that properly.
        let _ = self.wait();
    }

    /// Blocks until the GPU has finished all submitted work, and runs the callbacks of what
    /// finished (buffer maps). Every blocking wait of the tool goes through here and is counted.
    ///
    /// # Errors
    /// wgpu's poll error (a lost device).
    pub fn wait(&self) -> Result<wgpu::PollStatus, wgpu::PollError> {
        self.blocking_waits.fetch_add(1, Ordering::Relaxed);
        WAITS_ON_THIS_THREAD.with(|waits| waits.set(waits.get() + 1));
        self.device.poll(wgpu::PollType::wait_indefinitely())
    }

    /// How many blocking waits ([`Self::wait`]) the calling thread made so far, on any device:
    /// the app's UI thread is held to none while a model file is shown and the light moves (its
    /// curves are evaluated by background jobs, which wait on threads of their own).
    #[must_use]
    pub fn blocking_waits_on_this_thread() -> u64 {
        WAITS_ON_THIS_THREAD.with(std::cell::Cell::get)
    }

    /// How many blocking waits ([`Self::wait`]) were made on this device so far.
    #[must_use]
    pub fn blocking_waits(&self) -> u64 {
        self.blocking_waits.load(Ordering::Relaxed)
    }
}

/// The device every part of the tool asks for: the adapter's own limits (so large exports and
/// the compute probe fit), no optional features beyond timestamps where offered.
#[must_use]
pub fn device_descriptor(adapter: &wgpu::Adapter) -> wgpu::DeviceDescriptor<'static> {
    let wanted = wgpu::Features::TIMESTAMP_QUERY;
    wgpu::DeviceDescriptor {
        label: Some("specular-lab device"),
        required_features: adapter.features() & wanted,
        required_limits: adapter.limits(),
        ..Default::default()
    }
}

/// The names of `backends` as `WGPU_BACKEND` spells them, comma-separated.
#[must_use]
pub fn backend_names(backends: wgpu::Backends) -> String {
    let mut names = String::new();
    for (flag, name) in [
        (wgpu::Backends::VULKAN, "vulkan"),
        (wgpu::Backends::METAL, "metal"),
        (wgpu::Backends::DX12, "dx12"),
        (wgpu::Backends::GL, "gl"),
    ] {
        if backends.contains(flag) {
            if !names.is_empty() {
                names.push_str(", ");
            }
            let _ = write!(names, "{name}");
        }
    }
    names
}

/// "name (backend, device type)".
#[must_use]
pub fn summary(info: &wgpu::AdapterInfo) -> String {
    format!("{} ({:?}, {:?})", info.name, info.backend, info.device_type)
}
