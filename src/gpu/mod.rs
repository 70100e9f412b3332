//! Everything that talks to wgpu: the device, the offscreen target, the floor renderer, the
//! light marker, the fill pass, the stability compute pass and frame timing. The same objects
//! serve the app's viewport, the CLI and the tests.

pub mod context;
pub mod faults;
pub mod fill;
pub mod floor;
pub mod lobe_eval;
pub mod marker;
pub mod pipeline;
pub mod stability;
pub mod target;
pub mod timing;
#[cfg(test)]
mod wgsl_layout;

pub use context::{GpuContext, GpuError};
pub use floor::{FloorRenderer, RenderError};
pub use target::{Readback, RenderTarget};

/// The colour format of every offscreen target: egui can show it as a native texture, and the
/// shader encodes sRGB itself when the scene asks for it.
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The depth format of every offscreen target.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// `shaders/shading.wgsl`, prepended to every shader that shades.
pub const SHADING_WGSL: &str = include_str!("../../shaders/shading.wgsl");

/// Builds a shader module from `shading.wgsl` followed by `source`: one source for the math.
#[must_use]
pub fn shading_module(device: &wgpu::Device, label: &str, source: &str) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(format!("{SHADING_WGSL}\n{source}").into()),
    })
}
