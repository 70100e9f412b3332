//! Frame timing: the wall clock around submit and wait, over frames after a warm-up.

use std::time::Instant;

use super::target::RenderTarget;
use super::{COLOR_FORMAT, DEPTH_FORMAT, GpuContext};

/// Median and spread of a set of frame times, in milliseconds.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct FrameStats {
    /// Median.
    pub median_ms: f64,
    /// Fastest frame.
    pub min_ms: f64,
    /// Slowest frame.
    pub max_ms: f64,
    /// Frames measured (after the warm-up).
    pub frames: usize,
}

impl FrameStats {
    /// Statistics of `samples` (milliseconds).
    #[must_use]
    pub fn from_samples(samples: &mut [f64]) -> Self {
        if samples.is_empty() {
            return Self::default();
        }
        samples.sort_by(f64::total_cmp);
        let n = samples.len();
        let median = if n % 2 == 1 {
            samples[n / 2]
        } else {
            0.5 * (samples[n / 2 - 1] + samples[n / 2])
        };
        Self {
            median_ms: median,
            min_ms: samples[0],
            max_ms: samples[n - 1],
            frames: n,
        }
    }
}

impl std::fmt::Display for FrameStats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "median {:.3} ms (min {:.3}, max {:.3}, {} frames)",
            self.median_ms, self.min_ms, self.max_ms, self.frames
        )
    }
}

/// How GPU time is measured here, for reports.
pub const TIMING_METHOD: &str = "wall clock around submit and wait (device poll)";

/// Times `frame` (which records and submits one frame) `frames` times after `warmup` untimed
/// runs, waiting for the GPU after each.
pub fn time_frames(
    gpu: &GpuContext,
    warmup: usize,
    frames: usize,
    mut frame: impl FnMut(),
) -> FrameStats {
    for _ in 0..warmup {
        frame();
        gpu.wait_idle();
    }
    let mut samples = Vec::with_capacity(frames);
    for _ in 0..frames {
        let start = Instant::now();
        frame();
        gpu.wait_idle();
        samples.push(start.elapsed().as_secs_f64() * 1000.0);
    }
    FrameStats::from_samples(&mut samples)
}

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
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("fill"),
            bind_group_layouts: &[],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("fill"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_fill"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: wgpu::StencilState::default(),
                bias: wgpu::DepthBiasState::default(),
            }),
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_fill"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(COLOR_FORMAT.into())],
            }),
            multiview_mask: None,
            cache: None,
        });
        Self { pipeline }
    }

    /// Submits one fill frame into `target`.
    pub fn render(&self, gpu: &GpuContext, target: &RenderTarget) {
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("fill"),
            });
        {
            let mut pass = target.begin_pass(&mut encoder, "fill", wgpu::Color::BLACK);
            pass.set_pipeline(&self.pipeline);
            pass.draw(0..3, 0..1);
        }
        gpu.queue.submit([encoder.finish()]);
    }
}
