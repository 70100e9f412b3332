//! The light marker: a small disc at the light's position, drawn over the floor.

use super::pipeline::{PipelineSpec, pipeline_layout, render_pipeline, uniform_entry};
use crate::scene::Scene;

/// Radius of the marker as a fraction of the target height: the same look at any resolution.
const MARKER_RADIUS: f32 = 0.012;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct MarkerUniforms {
    view_proj: [[f32; 4]; 4],
    light: [f32; 4],
    // x: radius / target height, y: aspect, z and w: padding.
    shape: [f32; 4],
}

/// One marker draw's uniforms (one per viewport of a frame).
struct MarkerSlot {
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
}

/// Draws the light marker; owned by [`super::FloorRenderer`]. The pipeline is built on first use,
/// so a scene that hides the marker never builds it.
pub struct LightMarker {
    pipeline: Option<wgpu::RenderPipeline>,
    layout: Option<wgpu::BindGroupLayout>,
    slots: Vec<MarkerSlot>,
}

impl Default for LightMarker {
    fn default() -> Self {
        Self::new()
    }
}

impl LightMarker {
    /// A marker with nothing built yet.
    #[must_use]
    pub fn new() -> Self {
        Self {
            pipeline: None,
            layout: None,
            slots: Vec::new(),
        }
    }

    /// Whether the marker pipeline has been built.
    #[must_use]
    pub fn is_built(&self) -> bool {
        self.pipeline.is_some()
    }

    fn build(device: &wgpu::Device) -> (wgpu::RenderPipeline, wgpu::BindGroupLayout) {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("marker.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/marker.wgsl").into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("marker"),
            entries: &[uniform_entry(0, wgpu::ShaderStages::VERTEX)],
        });
        let pipeline_layout = pipeline_layout(device, "marker", Some(&layout));
        let pipeline = render_pipeline(
            device,
            &PipelineSpec {
                label: "marker",
                layout: &pipeline_layout,
                module: &module,
                vertex_entry: "vs_marker",
                fragment_entry: "fs_marker",
                constants: &[],
                // Drawn after the floor at the same depth where it touches it.
                depth_compare: wgpu::CompareFunction::LessEqual,
                samples: 1,
            },
        );
        (pipeline, layout)
    }

    /// Uploads slot `slot`'s light position and camera, for a viewport of `aspect`.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        slot: usize,
        scene: &Scene,
        aspect: f64,
    ) {
        if self.pipeline.is_none() {
            let (pipeline, layout) = Self::build(device);
            self.pipeline = Some(pipeline);
            self.layout = Some(layout);
        }
        let Some(layout) = &self.layout else {
            return;
        };
        while self.slots.len() <= slot {
            // wgpu zero-fills new buffers; `create_buffer_init` would map it, which panics on a
            // lost device instead of reporting the loss.
            let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("marker uniforms"),
                size: std::mem::size_of::<MarkerUniforms>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("marker"),
                layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniforms.as_entire_binding(),
                }],
            });
            self.slots.push(MarkerSlot {
                uniforms,
                bind_group,
            });
        }
        let uniforms = MarkerUniforms {
            view_proj: scene.camera.view_projection(aspect).to_cols_array_2d(),
            light: scene.light.position.extend(1.0).to_array(),
            shape: [MARKER_RADIUS, aspect as f32, 0.0, 0.0],
        };
        queue.write_buffer(&self.slots[slot].uniforms, 0, bytemuck::bytes_of(&uniforms));
    }

    /// Draws slot `slot`'s marker into the current pass (after [`Self::prepare`]).
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, slot: usize) {
        if let (Some(pipeline), Some(slot)) = (&self.pipeline, self.slots.get(slot)) {
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, &slot.bind_group, &[]);
            pass.draw(0..6, 0..1);
        }
    }
}

#[cfg(test)]
mod tests {
    use std::mem::{offset_of, size_of};

    use super::MarkerUniforms;

    #[test]
    fn matches_the_wgsl_declaration() {
        crate::gpu::wgsl_layout::assert_matches_wgsl(
            include_str!("../../shaders/marker.wgsl"),
            "MarkerUniforms",
            size_of::<MarkerUniforms>(),
            &[
                ("view_proj", offset_of!(MarkerUniforms, view_proj)),
                ("light", offset_of!(MarkerUniforms, light)),
                ("shape", offset_of!(MarkerUniforms, shape)),
            ],
        );
    }
}
