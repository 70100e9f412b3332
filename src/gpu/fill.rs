//! `FillPass`: a constant colour over the whole target, with the same attachments as the floor
//! pass. `bench` times it as the fill limit that no floor frame can beat.

use super::GpuContext;
use super::pipeline::{PipelineSpec, pipeline_layout, render_pipeline};
use super::target::RenderTarget;

/// The fill-limit pass: a constant colour over the whole target, with the same attachments as
/// the floor pass.
pub struct FillPass {
    pipeline: wgpu::RenderPipeline,
}

impl FillPass {
    /// Builds the pipeline.
    #[must_use]
    pub fn new(gpu: &GpuContext) -> Self {
        let device = &gpu.device;
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("fill.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/fill.wgsl").into()),
        });
        let layout = pipeline_layout(device, "fill", None);
        let pipeline = render_pipeline(
            device,
            &PipelineSpec {
                label: "fill",
                layout: &layout,
                module: &module,
                vertex_entry: "vs_fill",
                fragment_entry: "fs_fill",
                constants: &[],
                // Drawn into the same targets as the floor: without depth.
                depth_compare: None,
                samples: 1,
            },
        );
        Self { pipeline }
    }

    /// Records one fill pass into `target`, with `timestamps` written around it.
    pub fn record(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        let mut pass = target.begin_pass(encoder, "fill", wgpu::Color::BLACK, timestamps);
        pass.set_pipeline(&self.pipeline);
        pass.draw(0..3, 0..1);
    }

    /// Submits one fill frame into `target`.
    pub fn render(&self, gpu: &GpuContext, target: &RenderTarget) {
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("fill"),
            });
        self.record(&mut encoder, target, None);
        gpu.queue.submit([encoder.finish()]);
    }
}
