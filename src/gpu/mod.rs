//! Everything that talks to wgpu: the device, the offscreen target, the floor renderer, the
//! light marker, the fill pass, the 3D lobe view's mesh, the stability compute pass and frame timing. The same objects
//! serve the app's viewport, the CLI and the tests.

pub mod context;
pub mod faults;
pub mod fill;
pub mod floor;
pub mod lobe_eval;
pub mod lobe_mesh;
pub mod marker;
pub mod pipeline;
pub mod shader_source;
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

/// Builds a shader module from a composed WGSL `source` ([`shader_source`]).
#[must_use]
pub fn shader_module(device: &wgpu::Device, label: &str, source: String) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    })
}

/// The workgroup size of every compute shader (`stability.wgsl`, `lobe_eval.wgsl`), set as
/// their `specular_lab_COMPUTE_WORKGROUP` override.
const COMPUTE_WORKGROUP: usize = 64;

/// The pipeline constants of every compute pipeline: its workgroup size.
pub(crate) fn compute_constants() -> [(&'static str, f64); 1] {
    [(
        shader_source::COMPUTE_WORKGROUP_OVERRIDE,
        COMPUTE_WORKGROUP as f64,
    )]
}

/// Runs `pipeline` with `bind_group` once per invocation (`invocations`, in workgroups of
/// [`COMPUTE_WORKGROUP`]),
/// then copies `output` (its first `size` bytes) back and waits for it: the compute passes of the
/// stability probe and of model files. The error is the device's, in words.
pub(crate) fn dispatch_and_read<T: bytemuck::Pod>(
    gpu: &GpuContext,
    label: &str,
    pipeline: &wgpu::ComputePipeline,
    bind_group: &wgpu::BindGroup,
    invocations: usize,
    output: &wgpu::Buffer,
    size: u64,
) -> Result<Vec<T>, String> {
    let device = &gpu.device;
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder =
        device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some(label) });
    {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some(label),
            timestamp_writes: None,
        });
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, bind_group, &[]);
        pass.dispatch_workgroups(invocations.div_ceil(COMPUTE_WORKGROUP) as u32, 1, 1);
    }
    encoder.copy_buffer_to_buffer(output, 0, &readback, 0, size);
    gpu.queue.submit([encoder.finish()]);
    let (sender, receiver) = std::sync::mpsc::channel();
    readback.map_async(wgpu::MapMode::Read, .., move |result| {
        let _ = sender.send(result);
    });
    gpu.wait().map_err(|e| e.to_string())?;
    receiver
        .recv()
        .map_err(|e| e.to_string())?
        .map_err(|e| e.to_string())?;
    let values = {
        let view = readback.get_mapped_range(..).map_err(|e| e.to_string())?;
        bytemuck::pod_collect_to_vec::<u8, T>(&view)
    };
    readback.unmap();
    Ok(values)
}
