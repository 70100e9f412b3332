//! The signed difference heat map of any two sides ([`SideModel`]: built-in Phong, built-in
//! Blinn-Phong, a model file with its values): custom vs Phong, custom vs custom.
//!
//! Two model files both define `fn specular`, so they cannot share one shader as floor.wgsl's
//! built-in difference (SHADE = 2) does. Each side draws the floor into an `Rg32Float` image of
//! its own (the specular factor, and 1 on the floor), and `shaders/difference_compose.wgsl`
//! maps strength · (a − b) / `difference_scale` into the target with the heat map's colours
//! (its header says why this design). [`FloorRenderer::prepare`] comes here when the plan has
//! [`DrawKind::DifferenceSide`](super::DrawKind) draws, [`FloorRenderer::record`] records the
//! three passes. Everything here is created on the first such difference, for the sides drawn:
//! a renderer that never draws one builds none of it.

use std::collections::HashMap;

use super::uniforms::FloorUniforms;
use super::{FloorRenderer, ModelParams, ModelPipelineError, RenderError, SideModel};
use crate::gpu::GpuContext;
use crate::gpu::pipeline::{PipelineSpec, render_pipeline, uniform_entry};
use crate::gpu::target::RenderTarget;
use crate::scene::{CLEAR_GREY, Scene};
use crate::shading::Model;

/// The format each side's specular factor is drawn in.
const VALUE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rg32Float;

/// What a side's pipeline is specialized on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum ValueKey {
    /// A built-in model, normalized or not.
    Builtin(Model, bool),
    /// A model file, by content hash.
    Model(u64),
}

/// The compose pass's uniforms: `difference_compose.wgsl`'s `ComposeUniforms`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ComposeUniforms {
    /// The material's specular strength.
    pub specular_strength: f32,
    /// The heat map's full scale.
    pub difference_scale: f32,
    /// Padding to 16 bytes.
    pub pad0: f32,
    /// Padding to 16 bytes.
    pub pad1: f32,
}

/// The two sides' images at one size, and the compose bind group reading them.
struct Images {
    size: (u32, u32),
    views: [wgpu::TextureView; 2],
    bind_group: wgpu::BindGroup,
}

/// The difference pass: the sides' pipelines, the compose pipeline and the images.
pub(super) struct DifferencePass {
    value_pipelines: HashMap<ValueKey, wgpu::RenderPipeline>,
    compose_layout: wgpu::BindGroupLayout,
    compose_pipelines: HashMap<(u32, bool), wgpu::RenderPipeline>,
    compose_module: wgpu::ShaderModule,
    compose_uniforms: wgpu::Buffer,
    // One floor uniform block and its plain bind group per side.
    floor_uniforms: [wgpu::Buffer; 2],
    floor_bind_groups: [wgpu::BindGroup; 2],
    images: Option<Images>,
    // The sides of the frame prepared last, and whether each binds model parameters.
    prepared: Option<[(ValueKey, bool); 2]>,
}

impl DifferencePass {
    fn new(device: &wgpu::Device, plain: &wgpu::BindGroupLayout) -> Self {
        let texture = |binding| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Float { filterable: false },
                view_dimension: wgpu::TextureViewDimension::D2,
                multisampled: false,
            },
            count: None,
        };
        let compose_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("difference compose"),
            entries: &[
                texture(0),
                texture(1),
                uniform_entry(2, wgpu::ShaderStages::FRAGMENT),
            ],
        });
        let compose_module = crate::gpu::shader_module(
            device,
            "difference_compose.wgsl",
            crate::gpu::shader_source::difference_compose(),
        );
        let buffer = |label, size| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        let floor_uniforms = [0, 1].map(|_| {
            buffer(
                "difference side uniforms",
                std::mem::size_of::<FloorUniforms>() as u64,
            )
        });
        let floor_bind_groups = [0, 1].map(|i| {
            device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("difference side"),
                layout: plain,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: floor_uniforms[i].as_entire_binding(),
                }],
            })
        });
        Self {
            value_pipelines: HashMap::new(),
            compose_layout,
            compose_pipelines: HashMap::new(),
            compose_module,
            compose_uniforms: buffer(
                "difference compose",
                std::mem::size_of::<ComposeUniforms>() as u64,
            ),
            floor_uniforms,
            floor_bind_groups,
            images: None,
            prepared: None,
        }
    }

    /// The pipelines built: the sides' and the compose pass's.
    pub(super) fn pipelines(&self) -> usize {
        self.value_pipelines.len() + self.compose_pipelines.len()
    }

    /// Forgets the side pipelines of every model file but those of `content_hashes`.
    pub(super) fn retain_models(&mut self, content_hashes: &[u64]) {
        self.value_pipelines.retain(|key, _| match key {
            ValueKey::Builtin(..) => true,
            ValueKey::Model(hash) => content_hashes.contains(hash),
        });
        if self.prepared.is_some_and(|sides| {
            sides
                .iter()
                .any(|(key, _)| !self.value_pipelines.contains_key(key))
        }) {
            self.prepared = None;
        }
    }

    fn ensure_images(&mut self, device: &wgpu::Device, width: u32, height: u32) {
        if self
            .images
            .as_ref()
            .is_some_and(|i| i.size == (width, height))
        {
            return;
        }
        let views = [0, 1].map(|_| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some("difference side"),
                    size: wgpu::Extent3d {
                        width,
                        height,
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: VALUE_FORMAT,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                        | wgpu::TextureUsages::TEXTURE_BINDING,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("difference compose"),
            layout: &self.compose_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&views[0]),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&views[1]),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: self.compose_uniforms.as_entire_binding(),
                },
            ],
        });
        self.images = Some(Images {
            size: (width, height),
            views,
            bind_group,
        });
    }

    fn ensure_compose(&mut self, device: &wgpu::Device, samples: u32, depth: bool) {
        if self.compose_pipelines.contains_key(&(samples, depth)) {
            return;
        }
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("difference compose"),
            bind_group_layouts: &[Some(&self.compose_layout)],
            immediate_size: 0,
        });
        let pipeline = render_pipeline(
            device,
            &PipelineSpec {
                label: "difference compose",
                layout: &layout,
                module: &self.compose_module,
                vertex_entry: "vs_compose",
                fragment_entry: "fs_compose",
                constants: &[],
                // One plane needs no depth; a target with a depth buffer gets the heat map
                // wherever it draws.
                depth_compare: depth.then_some(wgpu::CompareFunction::Always),
                samples,
            },
        );
        self.compose_pipelines.insert((samples, depth), pipeline);
    }
}

/// A side's pipeline: `module`'s `fragment` entry into [`VALUE_FORMAT`].
fn value_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    module: &wgpu::ShaderModule,
    (vertex, fragment): (&str, &str),
    constants: &[(&str, f64)],
) -> wgpu::RenderPipeline {
    let options = wgpu::PipelineCompilationOptions {
        constants,
        zero_initialize_workgroup_memory: false,
    };
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("difference side"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some(vertex),
            compilation_options: options.clone(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState {
            cull_mode: None,
            ..wgpu::PrimitiveState::default()
        },
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some(fragment),
            compilation_options: options,
            targets: &[Some(VALUE_FORMAT.into())],
        }),
        multiview_mask: None,
        cache: None,
    })
}

impl FloorRenderer {
    /// Prepares the difference of `sides` (left − right; their specular parts, times the
    /// material's strength, over the scene's `difference_scale`) over the whole of `target`:
    /// Phong's orange where the left is brighter, Blinn-Phong's blue where the right is, black
    /// where they agree, the chapter's grey off the floor, the light marker as the scene asks.
    /// Built-in Phong against Blinn-Phong gives the difference view's image (within 1 LSB).
    pub(super) fn prepare_difference(
        &mut self,
        gpu: &GpuContext,
        scene: &Scene,
        sides: [SideModel<'_>; 2],
        target: &RenderTarget,
    ) -> Result<(), RenderError> {
        let (plain, plain_layout) = self.pipelines.layout(&gpu.device, false);
        let mut pass = self
            .difference
            .take()
            .unwrap_or_else(|| DifferencePass::new(&gpu.device, &plain));
        pass.prepared = None;
        let result =
            self.prepare_difference_pass(gpu, scene, sides, target, &mut pass, &plain_layout);
        self.difference = Some(pass);
        result
    }

    fn ensure_value_pipeline(
        &mut self,
        device: &wgpu::Device,
        pass: &mut DifferencePass,
        side: SideModel<'_>,
        plain_layout: &wgpu::PipelineLayout,
        normalized: bool,
    ) -> Result<ValueKey, ModelPipelineError> {
        let key = match side {
            SideModel::Builtin(model) => ValueKey::Builtin(model, normalized),
            SideModel::Custom(c) => ValueKey::Model(c.file.content_hash),
        };
        if pass.value_pipelines.contains_key(&key) {
            return Ok(key);
        }
        let pipeline = match side {
            SideModel::Builtin(model) => value_pipeline(
                device,
                plain_layout,
                self.pipelines.module(),
                ("specular_lab_vs_floor", "fs_specular_value"),
                &[
                    ("SHADE", f64::from(model.gpu_id())),
                    ("NORMALIZED", f64::from(u8::from(normalized))),
                ],
            ),
            SideModel::Custom(c) => {
                let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
                let module = self.pipelines.model_module(device, c.file);
                let layout = self.pipelines.model_layout(device, false);
                let pipeline = value_pipeline(
                    device,
                    &layout,
                    &module,
                    ("specular_lab_vs_floor", "specular_lab_fs_specular_value"),
                    &[],
                );
                if let Some(error) = pollster::block_on(scope.pop()) {
                    self.pipelines.drop_model_module(c.file.content_hash);
                    return Err(ModelPipelineError {
                        origin: c.file.origin.clone(),
                        reason: error.to_string(),
                    });
                }
                pipeline
            }
        };
        pass.value_pipelines.insert(key, pipeline);
        Ok(key)
    }

    fn prepare_difference_pass(
        &mut self,
        gpu: &GpuContext,
        scene: &Scene,
        sides: [SideModel<'_>; 2],
        target: &RenderTarget,
        pass: &mut DifferencePass,
        plain_layout: &wgpu::PipelineLayout,
    ) -> Result<(), RenderError> {
        let device = &gpu.device;
        let (width, height) = (target.width(), target.height());
        let aspect = f64::from(width.max(1)) / f64::from(height.max(1));
        let normalized = scene.material.normalized;
        let mut prepared = Vec::with_capacity(2);
        for (i, side) in sides.into_iter().enumerate() {
            let key = self.ensure_value_pipeline(device, pass, side, plain_layout, normalized)?;
            prepared.push((key, matches!(side, SideModel::Custom(_))));
            let model = match side {
                SideModel::Builtin(model) => model,
                SideModel::Custom(_) => Model::Phong,
            };
            gpu.queue.write_buffer(
                &pass.floor_uniforms[i],
                0,
                bytemuck::bytes_of(
                    &FloorUniforms::new(scene, aspect, model)
                        .with_model_scale(side.specular_scale()),
                ),
            );
            if let SideModel::Custom(c) = side {
                self.ensure_params_slot(device, i);
                gpu.queue.write_buffer(
                    &self.params_slots[i].buffer,
                    0,
                    bytemuck::bytes_of(&ModelParams::new(c.params)),
                );
            }
        }
        pass.ensure_images(device, width, height);
        pass.ensure_compose(device, target.samples(), target.has_depth());
        gpu.queue.write_buffer(
            &pass.compose_uniforms,
            0,
            bytemuck::bytes_of(&ComposeUniforms {
                specular_strength: scene.material.specular_strength,
                difference_scale: scene.view.difference_scale,
                ..ComposeUniforms::default()
            }),
        );
        if scene.show_light_marker {
            self.marker
                .prepare(device, &gpu.queue, 0, scene, aspect, target.has_depth());
        }
        pass.prepared = prepared.try_into().ok();
        Ok(())
    }

    /// Records the prepared difference: each side's pass into its image, then the compose pass
    /// into `target`, the first starting and the last ending the `timestamps`.
    pub(super) fn record_difference(
        &self,
        pass: &DifferencePass,
        encoder: &mut wgpu::CommandEncoder,
        scene: &Scene,
        target: &RenderTarget,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        let (Some(prepared), Some(images), Some(compose)) = (
            pass.prepared,
            pass.images.as_ref(),
            pass.compose_pipelines
                .get(&(target.samples(), target.has_depth())),
        ) else {
            return;
        };
        let begin = timestamps
            .as_ref()
            .map(|t| wgpu::RenderPassTimestampWrites {
                query_set: t.query_set,
                beginning_of_pass_write_index: t.beginning_of_pass_write_index,
                end_of_pass_write_index: None,
            });
        let end = timestamps.map(|t| wgpu::RenderPassTimestampWrites {
            query_set: t.query_set,
            beginning_of_pass_write_index: None,
            end_of_pass_write_index: t.end_of_pass_write_index,
        });
        let mut begin = begin;
        for (i, (key, with_params)) in prepared.iter().enumerate() {
            let Some(pipeline) = pass.value_pipelines.get(key) else {
                continue;
            };
            let mut side_pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("difference side"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &images.views[i],
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: begin.take(),
                occlusion_query_set: None,
                multiview_mask: None,
            });
            side_pass.set_pipeline(pipeline);
            side_pass.set_bind_group(0, &pass.floor_bind_groups[i], &[]);
            if *with_params && let Some(params) = self.params_slots.get(i) {
                side_pass.set_bind_group(1, &params.bind_group, &[]);
            }
            side_pass.draw(0..6, 0..1);
        }
        let clear = super::grey_clear(CLEAR_GREY);
        let mut out = target.begin_pass(encoder, "difference compose", clear, end);
        out.set_pipeline(compose);
        out.set_bind_group(0, &images.bind_group, &[]);
        out.draw(0..3, 0..1);
        if scene.show_light_marker {
            self.marker.draw(&mut out, 0, target.has_depth());
        }
    }
}

#[cfg(test)]
mod tests {
    use std::mem::{offset_of, size_of};

    use super::ComposeUniforms;

    #[test]
    fn compose_uniforms_match_the_wgsl_declaration() {
        crate::gpu::wgsl_layout::assert_matches_wgsl(
            &crate::gpu::shader_source::difference_compose(),
            "ComposeUniforms",
            size_of::<ComposeUniforms>(),
            &[
                (
                    "specular_strength",
                    offset_of!(ComposeUniforms, specular_strength),
                ),
                (
                    "difference_scale",
                    offset_of!(ComposeUniforms, difference_scale),
                ),
                ("pad0", offset_of!(ComposeUniforms, pad0)),
                ("pad1", offset_of!(ComposeUniforms, pad1)),
            ],
        );
    }
}
