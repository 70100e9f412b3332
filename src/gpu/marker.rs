//! The light marker: a small disc at the light's position, drawn over the floor. Frames have no
//! depth buffer, so the floor hides the marker analytically: when the segment from the eye to
//! the light crosses the floor's square, the light is behind the floor and no disc is drawn
//! ([`behind_floor`], decided here on the CPU: the same test in the vertex shader made
//! lavapipe's memory grow by about 100 KiB a frame).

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
    // The floor hides the light from this slot's camera: nothing to draw.
    hidden: bool,
}

/// Whether the floor's square lies between the eye and the light, hiding the light: the segment
/// between them crosses the floor plane inside the square. A light exactly on the floor, or on
/// the eye's side of it, is not hidden.
#[must_use]
pub fn behind_floor(scene: &Scene) -> bool {
    let eye = scene.camera.position.as_dvec3();
    let light = scene.light.position.as_dvec3();
    let h = f64::from(scene.floor.height);
    if (eye.y - h) * (light.y - h) >= 0.0 {
        return false;
    }
    let t = (h - eye.y) / (light.y - eye.y);
    let crossing = eye + t * (light - eye);
    let half = 0.5 * f64::from(scene.floor.size);
    crossing.x.abs() <= half && crossing.z.abs() <= half
}

/// Draws the light marker; owned by [`super::FloorRenderer`]. The pipeline is built on first use,
/// so a scene that hides the marker never builds it.
pub struct LightMarker {
    // Without and with a depth test, by the target's depth buffer.
    pipelines: [Option<wgpu::RenderPipeline>; 2],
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
            pipelines: [None, None],
            layout: None,
            slots: Vec::new(),
        }
    }

    /// Whether a marker pipeline has been built.
    #[must_use]
    pub fn is_built(&self) -> bool {
        self.pipelines.iter().any(Option::is_some)
    }

    fn build(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        depth: bool,
    ) -> wgpu::RenderPipeline {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("marker.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/marker.wgsl").into()),
        });
        let pipeline_layout = pipeline_layout(device, "marker", Some(layout));
        render_pipeline(
            device,
            &PipelineSpec {
                label: "marker",
                layout: &pipeline_layout,
                module: &module,
                vertex_entry: "vs_marker",
                fragment_entry: "fs_marker",
                constants: &[],
                // Drawn after the floor, at the same depth where it touches it.
                depth_compare: depth.then_some(wgpu::CompareFunction::LessEqual),
                samples: 1,
            },
        )
    }

    /// Uploads slot `slot`'s light position and camera, for a viewport of `aspect`.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        slot: usize,
        scene: &Scene,
        aspect: f64,
        depth: bool,
    ) {
        let layout = self.layout.get_or_insert_with(|| {
            device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("marker"),
                entries: &[uniform_entry(0, wgpu::ShaderStages::VERTEX)],
            })
        });
        let pipeline = &mut self.pipelines[usize::from(depth)];
        if pipeline.is_none() {
            *pipeline = Some(Self::build(device, layout, depth));
        }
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
                hidden: false,
            });
        }
        let uniforms = MarkerUniforms {
            view_proj: scene.camera.view_projection(aspect).to_cols_array_2d(),
            light: scene.light.position.extend(1.0).to_array(),
            shape: [MARKER_RADIUS, aspect as f32, 0.0, 0.0],
        };
        self.slots[slot].hidden = behind_floor(scene);
        queue.write_buffer(&self.slots[slot].uniforms, 0, bytemuck::bytes_of(&uniforms));
    }

    /// Draws slot `slot`'s marker into the current pass (after [`Self::prepare`]); `depth`: the
    /// pass has a depth buffer.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, slot: usize, depth: bool) {
        if let (Some(pipeline), Some(slot)) = (
            &self.pipelines[usize::from(depth)],
            self.slots.get(slot).filter(|s| !s.hidden),
        ) {
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, &slot.bind_group, &[]);
            pass.draw(0..6, 0..1);
        }
    }
}

#[cfg(test)]
mod tests {
    use std::mem::{offset_of, size_of};

    use glam::Vec3;

    use super::{MarkerUniforms, behind_floor};
    use crate::scene::Scene;

    #[test]
    fn the_floor_hides_a_light_below_it_only_inside_its_square() {
        let mut scene = Scene::default();
        // The chapter's light above the floor, seen from above: visible.
        assert!(!behind_floor(&scene));
        // Below the floor, seen from above through the square: hidden.
        scene.light.position = Vec3::new(0.0, -2.0, 0.0);
        assert!(behind_floor(&scene));
        // Below the floor and far beyond its edge: the line of sight crosses the floor plane
        // at z = 3 − 0.25 · 83 ≈ −17.8, outside the square (half edge 10): visible.
        scene.light.position = Vec3::new(0.0, -2.0, -80.0);
        assert!(!behind_floor(&scene));
        // Exactly on the floor: visible.
        scene.light.position = Vec3::new(0.0, scene.floor.height, 0.0);
        assert!(!behind_floor(&scene));
        // The camera below the floor and the light above it: hidden too.
        scene.light.position = Vec3::new(0.0, 1.0, 0.0);
        scene.camera.position = Vec3::new(0.0, -3.0, 1.0);
        assert!(behind_floor(&scene));
    }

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
