//! The compute probe: runs `shading.wgsl`'s `light_terms` and `naive_light_terms` on the GPU for
//! a buffer of inputs and reads the results back.

use wgpu::util::DeviceExt as _;

use super::{GpuContext, shading_module};
use crate::stability::{self, ProbeCase, ProbeOutput, StabilityReport};

/// Cases per dispatch: small enough for every adapter's storage-buffer and dispatch limits.
const CHUNK: usize = 1 << 16;
const WORKGROUP: usize = 64;

/// A probe failed on the GPU.
#[derive(Debug, thiserror::Error)]
#[error("the GPU probe failed: {0}")]
pub struct ProbeError(String);

/// The probe pipeline on one device.
pub struct ShadingProbe {
    pipeline: wgpu::ComputePipeline,
    layout: wgpu::BindGroupLayout,
}

impl ShadingProbe {
    /// Builds the probe pipeline: `shading.wgsl` followed by `probe.wgsl`.
    #[must_use]
    pub fn new(gpu: &GpuContext) -> Self {
        let device = &gpu.device;
        let module = shading_module(
            device,
            "probe.wgsl",
            include_str!("../../shaders/probe.wgsl"),
        );
        let storage = |binding, read_only| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Storage { read_only },
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("probe"),
            entries: &[storage(0, true), storage(1, false)],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("probe"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("probe"),
            layout: Some(&pipeline_layout),
            module: &module,
            entry_point: Some("probe"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            cache: None,
        });
        Self { pipeline, layout }
    }

    /// Evaluates every case on the GPU, in order.
    ///
    /// # Errors
    /// [`ProbeError`] when a readback fails.
    pub fn run(
        &self,
        gpu: &GpuContext,
        cases: &[ProbeCase],
    ) -> Result<Vec<ProbeOutput>, ProbeError> {
        let mut outputs = Vec::with_capacity(cases.len());
        for chunk in cases.chunks(CHUNK) {
            outputs.extend(self.run_chunk(gpu, chunk)?);
        }
        Ok(outputs)
    }

    fn run_chunk(
        &self,
        gpu: &GpuContext,
        cases: &[ProbeCase],
    ) -> Result<Vec<ProbeOutput>, ProbeError> {
        let device = &gpu.device;
        let input = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("probe cases"),
            contents: bytemuck::cast_slice(cases),
            usage: wgpu::BufferUsages::STORAGE,
        });
        let size = std::mem::size_of_val(cases) as u64 / std::mem::size_of::<ProbeCase>() as u64
            * std::mem::size_of::<ProbeOutput>() as u64;
        let output = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("probe outputs"),
            size,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("probe readback"),
            size,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("probe"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: input.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: output.as_entire_binding(),
                },
            ],
        });
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("probe"),
        });
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("probe"),
                timestamp_writes: None,
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &bind_group, &[]);
            pass.dispatch_workgroups(cases.len().div_ceil(WORKGROUP) as u32, 1, 1);
        }
        encoder.copy_buffer_to_buffer(&output, 0, &readback, 0, size);
        gpu.queue.submit([encoder.finish()]);
        let (sender, receiver) = std::sync::mpsc::channel();
        readback.map_async(wgpu::MapMode::Read, .., move |result| {
            let _ = sender.send(result);
        });
        device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| ProbeError(e.to_string()))?;
        receiver
            .recv()
            .map_err(|e| ProbeError(e.to_string()))?
            .map_err(|e| ProbeError(e.to_string()))?;
        let results = {
            let view = readback
                .get_mapped_range(..)
                .map_err(|e| ProbeError(e.to_string()))?;
            bytemuck::pod_collect_to_vec::<u8, ProbeOutput>(&view)
        };
        readback.unmap();
        Ok(results)
    }
}

/// The seed of the probe's case set: fixed, so that every run checks the same cases.
pub const PROBE_SEED: u64 = 0x5EED;

/// Runs the probe on `gpu` over the full case set and analyzes it against the f64 mirror.
///
/// # Errors
/// [`ProbeError`] when the GPU work fails.
pub fn probe_report(gpu: &GpuContext) -> Result<StabilityReport, ProbeError> {
    let set = stability::probe_cases(PROBE_SEED);
    let outputs = ShadingProbe::new(gpu).run(gpu, &set.cases)?;
    Ok(stability::analyze(&gpu.adapter_summary(), &set, &outputs))
}
