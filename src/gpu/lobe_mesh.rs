//! `LobeMeshRenderer`: the 3D lobe view's triangles (a lobe's surface and its arrows, built by
//! `experiments::lobe_view`) drawn by `shaders/lobe_mesh.wgsl` into an offscreen target of
//! its own (with depth and 4× MSAA), for the app to copy back and show as a texture, and for
//! exports and tests to read. Nothing is drawn until asked: a view that does not change costs
//! nothing.

use wgpu::util::DeviceExt as _;

use super::GpuContext;
use super::pipeline::{PipelineSpec, pipeline_layout, render_pipeline, uniform_entry};
use super::target::RenderTarget;

/// MSAA samples per pixel of the view: the surface's silhouette and the thin arrows stay
/// smooth.
const SAMPLES: u32 = 4;
/// The view's background, as stored in the target (the charts' dark grey).
const BACKGROUND: wgpu::Color = wgpu::Color {
    r: 30.0 / 255.0,
    g: 30.0 / 255.0,
    b: 30.0 / 255.0,
    a: 1.0,
};

/// One vertex: position and colour, padded to `vec4`s as WGSL lays them out.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct LobeVertex {
    /// xyz: the position in the lobe's frame (normal +z); w: padding.
    pub position: [f32; 4],
    /// rgb: the colour as stored in the target, 0 to 1; a: padding.
    pub colour: [f32; 4],
}

impl LobeVertex {
    /// A vertex at `position` of colour `rgb` (sRGB bytes, as the colour maps give them).
    #[must_use]
    pub fn new(position: [f32; 3], rgb: [u8; 3]) -> Self {
        let [r, g, b] = rgb.map(|c| f32::from(c) / 255.0);
        Self {
            position: [position[0], position[1], position[2], 0.0],
            colour: [r, g, b, 0.0],
        }
    }
}

/// Triangles to draw: vertices and three indices per triangle.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LobeMesh {
    /// The vertices.
    pub vertices: Vec<LobeVertex>,
    /// Indices into `vertices`, three per triangle.
    pub indices: Vec<u32>,
}

/// The view's camera, padded as WGSL lays it out.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
struct LobeUniforms {
    view_proj: [[f32; 4]; 4],
    // xyz: the eye; w: padding.
    eye: [f32; 4],
}

/// The uploaded mesh: its vertices bound for the vertex shader, its indices.
struct Uploaded {
    bind_group: wgpu::BindGroup,
    indices: wgpu::Buffer,
    count: u32,
}

/// Draws one [`LobeMesh`] into its own target.
pub struct LobeMeshRenderer {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    uniforms: wgpu::Buffer,
    mesh: Option<Uploaded>,
    target: RenderTarget,
}

impl LobeMeshRenderer {
    /// Builds the pipeline and a `width` × `height` target.
    #[must_use]
    pub fn new(gpu: &GpuContext, width: u32, height: u32) -> Self {
        let device = &gpu.device;
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("lobe_mesh.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/lobe_mesh.wgsl").into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("lobe mesh"),
            entries: &[
                uniform_entry(0, wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT),
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::VERTEX,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Storage { read_only: true },
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
            ],
        });
        let pipeline_layout = pipeline_layout(device, "lobe mesh", Some(&layout));
        let pipeline = render_pipeline(
            device,
            &PipelineSpec {
                label: "lobe mesh",
                layout: &pipeline_layout,
                module: &module,
                vertex_entry: "vs_lobe",
                fragment_entry: "fs_lobe",
                constants: &[],
                depth_compare: Some(wgpu::CompareFunction::Less),
                samples: SAMPLES,
            },
        );
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("lobe mesh camera"),
            size: std::mem::size_of::<LobeUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Self {
            pipeline,
            layout,
            uniforms,
            mesh: None,
            target: RenderTarget::with_options(device, width, height, SAMPLES, true),
        }
    }

    /// Makes the target `width` × `height` (a new one only when the size changed).
    pub fn resize(&mut self, gpu: &GpuContext, width: u32, height: u32) {
        let (width, height) = (width.max(1), height.max(1));
        if self.target.width() != width || self.target.height() != height {
            self.target = RenderTarget::with_options(&gpu.device, width, height, SAMPLES, true);
        }
    }

    /// Uploads `mesh`, replacing the one drawn so far.
    pub fn update(&mut self, gpu: &GpuContext, mesh: &LobeMesh) {
        let device = &gpu.device;
        if mesh.vertices.is_empty() || mesh.indices.is_empty() {
            self.mesh = None;
            return;
        }
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("lobe mesh vertices"),
            contents: bytemuck::cast_slice(&mesh.vertices),
            usage: wgpu::BufferUsages::STORAGE,
        });
        let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("lobe mesh indices"),
            contents: bytemuck::cast_slice(&mesh.indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("lobe mesh"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: self.uniforms.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: vertices.as_entire_binding(),
                },
            ],
        });
        self.mesh = Some(Uploaded {
            bind_group,
            indices,
            count: u32::try_from(mesh.indices.len()).unwrap_or(u32::MAX),
        });
    }

    /// Submits one frame of the mesh seen through `view_proj` from `eye`, and returns at once.
    pub fn render(&self, gpu: &GpuContext, view_proj: glam::Mat4, eye: glam::Vec3) {
        let uniforms = LobeUniforms {
            view_proj: view_proj.to_cols_array_2d(),
            eye: eye.extend(0.0).to_array(),
        };
        gpu.queue
            .write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&uniforms));
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("lobe mesh"),
            });
        {
            let mut pass = self
                .target
                .begin_pass(&mut encoder, "lobe mesh", BACKGROUND, None);
            if let Some(mesh) = &self.mesh {
                pass.set_pipeline(&self.pipeline);
                pass.set_bind_group(0, &mesh.bind_group, &[]);
                pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.count, 0, 0..1);
            }
        }
        gpu.queue.submit([encoder.finish()]);
    }

    /// The target drawn into: read it back with [`RenderTarget::start_readback`] (or
    /// [`RenderTarget::read_rgba`], waiting).
    #[must_use]
    pub fn target(&self) -> &RenderTarget {
        &self.target
    }
}

#[cfg(test)]
mod tests {
    use std::mem::{offset_of, size_of};

    use super::{LobeUniforms, LobeVertex};

    #[test]
    fn the_structs_match_the_wgsl_declarations() {
        let source = include_str!("../../shaders/lobe_mesh.wgsl");
        crate::gpu::wgsl_layout::assert_matches_wgsl(
            source,
            "LobeVertex",
            size_of::<LobeVertex>(),
            &[
                ("position", offset_of!(LobeVertex, position)),
                ("colour", offset_of!(LobeVertex, colour)),
            ],
        );
        crate::gpu::wgsl_layout::assert_matches_wgsl(
            source,
            "LobeUniforms",
            size_of::<LobeUniforms>(),
            &[
                ("view_proj", offset_of!(LobeUniforms, view_proj)),
                ("eye", offset_of!(LobeUniforms, eye)),
            ],
        );
    }
}
