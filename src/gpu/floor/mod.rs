//! `FloorRenderer`: the lit, textured floor. One renderer serves the app's viewport, headless
//! renders, screenshots and the tests, so what the tests check is what the user sees.
//!
//! A frame is planned as draws ([`draws`]) from the scene and what shades each side of it
//! ([`sides`]: a built-in model or a model file with its values), each draw needing a
//! specialized pipeline ([`pipelines`]), a uniform block ([`uniforms`]) and, when textured, the
//! albedo ([`albedo`]); all of them are created on first use, for what the scenes rendered need.
//! Four entry points draw every frame the same way: [`FloorRenderer::prepare`] and
//! [`FloorRenderer::record`] (for timing loops), [`FloorRenderer::render`] (both, submitted,
//! optionally timed) and [`FloorRenderer::render_image`] (offscreen, read back).
//!
//! A model file's pipelines are cached by the file's content hash, its parameters are a uniform
//! block. The difference view of any pair but the built-in Phong | Blinn-Phong draws each side's
//! specular factor into an image of its own and composes the two ([`difference`]).

pub mod albedo;
pub mod difference;
pub mod draws;
pub mod pipelines;
pub mod sides;
pub mod uniforms;

use albedo::FloorAlbedo;
use difference::DifferencePass;
pub use draws::{Draw, DrawKind, PipelineKey, PlanOptions, RenderVariant, Shade, plan_draws};
use pipelines::FloorPipelines;
pub use pipelines::{ModelParams, ModelPipelineError};
pub use sides::{
    CustomModel, SideModel, builtin_pair, builtin_sides, replacing_scene_model, scene_sides,
};
use uniforms::FloorUniforms;

use super::GpuContext;
use super::marker::LightMarker;
use super::target::{ReadbackError, RenderTarget};
use super::timing::{PassTimer, pass_writes};
use crate::scene::{CLEAR_GREY, Scene, ViewMode};
use crate::texture::TextureError;

/// A render that could not be made. Each variant names what failed.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The floor texture could not be loaded.
    #[error(transparent)]
    Texture(#[from] TextureError),
    /// The image could not be read back.
    #[error(transparent)]
    Readback(#[from] ReadbackError),
    /// A model file's floor shader could not be built.
    #[error(transparent)]
    Model(#[from] ModelPipelineError),
    /// A model file was given the wrong number of parameter values.
    #[error("{origin}: {given} parameter values for {declared} parameters")]
    ModelParams {
        /// The model file.
        origin: String,
        /// Values given.
        given: usize,
        /// Parameters its header declares.
        declared: usize,
    },
    /// The requested size exceeds what the adapter can render in one target.
    #[error("{width}×{height} exceeds this adapter's largest texture ({max}×{max})")]
    TooLarge {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// The adapter's limit.
        max: u32,
    },
}

/// What a [`FloorRenderer`] has created on the GPU: for tests that check a scene builds only
/// what it needs.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ResourceReport {
    /// Keys of the pipelines kept, sorted.
    pub pipeline_keys: Vec<PipelineKey>,
    /// How many pipelines were built in all (the number of keys, and those of model files
    /// forgotten by [`FloorRenderer::retain_models`]: each key is built once while kept).
    pub pipelines_built: usize,
    /// The albedo texture: width, height and mip levels.
    pub albedo_texture: Option<(u32, u32, u32)>,
    /// Whether the texture sampler exists.
    pub sampler: bool,
    /// Uniform slots (one per draw of the largest frame so far).
    pub uniform_slots: usize,
    /// Whether the light-marker pipeline was built.
    pub marker: bool,
    /// Model files' floor shaders compiled (one per content hash).
    pub model_modules: usize,
    /// Pipelines of the difference of any two sides ([`SideModel`]): one per side drawn
    /// and one compose pipeline per target kind; none until one is drawn.
    pub difference_pipelines: usize,
}

/// One draw's uniforms and bind group.
struct Slot {
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    // The albedo generation the bind group holds, None for the plain layout.
    bound: Option<u64>,
}

/// One draw's model-file parameters (group 1 of a model pipeline).
struct ParamsSlot {
    buffer: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
}

/// Renders a [`Scene`]'s floor (and the light marker) into a [`RenderTarget`], in any view mode.
pub struct FloorRenderer {
    pipelines: FloorPipelines,
    albedo: FloorAlbedo,
    slots: Vec<Slot>,
    params_slots: Vec<ParamsSlot>,
    marker: LightMarker,
    difference: Option<DifferencePass>,
    warnings: Vec<String>,
    draws: Vec<Draw>,
    /// Use the unspecialized all-features pipeline (for benchmarks).
    pub all_features: bool,
    /// How to render (the report's variants); the default is what the app shows.
    pub variant: RenderVariant,
    /// Draw the difference of the built-in pair through the side images and the compose pass
    /// too (for tests holding it against floor.wgsl's own heat map).
    pub compose_every_difference: bool,
}

impl FloorRenderer {
    /// Compiles the floor shader. Pipelines, textures and uniforms are created on first use, for
    /// what the scenes rendered actually need.
    #[must_use]
    pub fn new(gpu: &GpuContext) -> Self {
        Self {
            pipelines: FloorPipelines::new(&gpu.device),
            albedo: FloorAlbedo::default(),
            slots: Vec::new(),
            params_slots: Vec::new(),
            marker: LightMarker::new(),
            difference: None,
            warnings: Vec::new(),
            draws: Vec::new(),
            all_features: false,
            variant: RenderVariant::default(),
            compose_every_difference: false,
        }
    }

    /// Warnings raised while preparing (e.g. a texture downscaled to fit the adapter), drained.
    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    /// What this renderer has created so far.
    #[must_use]
    pub fn resources(&self) -> ResourceReport {
        ResourceReport {
            pipeline_keys: self.pipelines.keys(),
            pipelines_built: self.pipelines.built(),
            albedo_texture: self.albedo.texture_size(),
            sampler: self.albedo.has_sampler(),
            uniform_slots: self.slots.len(),
            marker: self.marker.is_built(),
            model_modules: self.pipelines.model_modules(),
            difference_pipelines: self
                .difference
                .as_ref()
                .map_or(0, DifferencePass::pipelines),
        }
    }

    /// Forgets the shaders and pipelines of every model file but those with `content_hashes`
    /// (the files a user has loaded now): each hot-reload save of a file compiles a shader
    /// under a new content hash, and the earlier ones would otherwise stay for good.
    pub fn retain_models(&mut self, content_hashes: &[u64]) {
        self.pipelines.retain_models(content_hashes);
        if let Some(pass) = &mut self.difference {
            pass.retain_models(content_hashes);
        }
    }

    /// Uploads the scene's uniforms and creates what its draws need (pipelines, texture), with
    /// each side of the view shaded by `sides` (left, right; the single view draws `sides[0]`):
    /// any pair of built-in models and model files, in every view mode. The difference view is
    /// the heat map of left − right; the report's per-vertex variants shade the built-in models.
    ///
    /// # Errors
    /// [`RenderError::Texture`] when the floor's texture file cannot be used,
    /// [`RenderError::Model`] when the device refuses a model file's shader,
    /// [`RenderError::ModelParams`] when a model file has the wrong number of values.
    pub fn prepare(
        &mut self,
        gpu: &GpuContext,
        scene: &Scene,
        sides: [SideModel<'_>; 2],
        target: &RenderTarget,
    ) -> Result<(), RenderError> {
        for side in sides {
            if let SideModel::Custom(c) = side
                && c.params.len() != c.file.header.params.len()
            {
                return Err(RenderError::ModelParams {
                    origin: c.file.origin.clone(),
                    given: c.params.len(),
                    declared: c.file.header.params.len(),
                });
            }
        }
        let options = PlanOptions {
            all_features: self.all_features,
            compose_every_difference: self.compose_every_difference,
            variant: RenderVariant {
                msaa: target.samples(),
                depth_buffer: target.has_depth(),
                ..self.variant
            },
        };
        let draws = plan_draws(scene, sides, target.width(), target.height(), options);
        if draws.iter().any(|d| d.key.textured) {
            self.albedo.ensure(gpu, scene, &mut self.warnings)?;
        }
        if draws.iter().any(|d| d.kind == DrawKind::DifferenceSide) {
            self.prepare_difference(gpu, scene, sides, target)?;
            self.draws = draws;
            return Ok(());
        }
        for draw in &draws {
            let file = match sides[draw.slot] {
                SideModel::Custom(c) if draw.key.model.is_some() => {
                    self.ensure_params_slot(&gpu.device, draw.slot);
                    gpu.queue.write_buffer(
                        &self.params_slots[draw.slot].buffer,
                        0,
                        bytemuck::bytes_of(&ModelParams::new(c.params)),
                    );
                    Some(c.file)
                }
                _ => None,
            };
            self.pipelines.ensure(&gpu.device, draw.key, file)?;
            self.ensure_slot(&gpu.device, draw.slot, draw.key.textured);
            let [_, _, w, h] = draw.viewport;
            let aspect = f64::from(w.max(1)) / f64::from(h.max(1));
            let uniforms = FloorUniforms::new(scene, aspect, draw.model)
                .with_model_scale(sides[draw.slot].specular_scale());
            gpu.queue.write_buffer(
                &self.slots[draw.slot].uniforms,
                0,
                bytemuck::bytes_of(&uniforms),
            );
            if scene.show_light_marker {
                self.marker.prepare(
                    &gpu.device,
                    &gpu.queue,
                    draw.slot,
                    scene,
                    aspect,
                    options.variant.depth_buffer,
                );
            }
        }
        self.draws = draws;
        Ok(())
    }

    /// Records the frame of the last [`Self::prepare`] into `encoder` (clear, its draws,
    /// markers), with `timestamps` (see [`super::timing`]) written around it: one render pass,
    /// or for a composed difference the two side passes and the compose pass, timed as one.
    pub fn record(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        scene: &Scene,
        target: &RenderTarget,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        if self
            .draws
            .iter()
            .any(|d| d.kind == DrawKind::DifferenceSide)
        {
            if let Some(pass) = &self.difference {
                self.record_difference(pass, encoder, scene, target, timestamps);
            }
            return;
        }
        let grey = if scene.view.mode == ViewMode::Difference {
            // The heat map's zero is black; the background is the chapter's grey, unencoded.
            CLEAR_GREY
        } else {
            scene.color_mode.clear_value()
        };
        let mut pass = target.begin_pass(encoder, "floor", grey_clear(grey), timestamps);
        for draw in &self.draws {
            let (Some(pipeline), Some(slot)) =
                (self.pipelines.get(&draw.key), self.slots.get(draw.slot))
            else {
                continue;
            };
            let [x, y, w, h] = draw.viewport;
            let [sx, sy, sw, sh] = draw.scissor;
            if w == 0 || h == 0 || sw == 0 || sh == 0 {
                continue;
            }
            pass.set_viewport(x as f32, y as f32, w as f32, h as f32, 0.0, 1.0);
            pass.set_scissor_rect(sx, sy, sw, sh);
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, &slot.bind_group, &[]);
            if draw.key.model.is_some() {
                let Some(params) = self.params_slots.get(draw.slot) else {
                    continue;
                };
                pass.set_bind_group(1, &params.bind_group, &[]);
            }
            let quads = draw.key.variant.gouraud_quads.unwrap_or(1);
            pass.draw(0..6 * quads * quads, 0..1);
            if scene.show_light_marker {
                self.marker.draw(&mut pass, draw.slot, target.has_depth());
            }
        }
    }

    /// Prepares, records and submits one frame of `scene` with `sides` into `target` (see
    /// [`Self::prepare`]), its passes timed by `timer` when given (the result comes back later,
    /// through [`PassTimer::poll`]); nothing here waits for the GPU.
    ///
    /// # Errors
    /// As [`Self::prepare`].
    pub fn render(
        &mut self,
        gpu: &GpuContext,
        scene: &Scene,
        sides: [SideModel<'_>; 2],
        target: &RenderTarget,
        mut timer: Option<&mut PassTimer>,
    ) -> Result<wgpu::SubmissionIndex, RenderError> {
        self.prepare(gpu, scene, sides, target)?;
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("floor frame"),
            });
        let query = timer.as_ref().and_then(|t| t.begin(&mut encoder, "floor"));
        self.record(
            &mut encoder,
            scene,
            target,
            pass_writes(query.as_ref(), 0, 1),
        );
        if let Some(t) = timer.as_deref_mut() {
            t.end(&mut encoder, query);
        }
        let submission = gpu.queue.submit([encoder.finish()]);
        if let Some(t) = timer {
            t.submitted();
        }
        Ok(submission)
    }

    /// Renders `scene` with `sides` (see [`Self::prepare`]) offscreen at `width` × `height` and
    /// reads it back.
    ///
    /// # Errors
    /// [`RenderError::TooLarge`] beyond the adapter's texture limit, and as [`Self::prepare`].
    pub fn render_image(
        &mut self,
        gpu: &GpuContext,
        scene: &Scene,
        sides: [SideModel<'_>; 2],
        width: u32,
        height: u32,
    ) -> Result<image::RgbaImage, RenderError> {
        let max = gpu.max_texture_size();
        if width > max || height > max {
            return Err(RenderError::TooLarge { width, height, max });
        }
        let target = RenderTarget::new(&gpu.device, width, height);
        self.render(gpu, scene, sides, &target, None)?;
        Ok(target.read_rgba(gpu)?)
    }

    fn ensure_params_slot(&mut self, device: &wgpu::Device, index: usize) {
        let layout = self.pipelines.params_layout(device);
        while self.params_slots.len() <= index {
            let buffer = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("floor model params"),
                size: std::mem::size_of::<ModelParams>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("floor model params"),
                layout: &layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: buffer.as_entire_binding(),
                }],
            });
            self.params_slots.push(ParamsSlot { buffer, bind_group });
        }
    }

    fn ensure_slot(&mut self, device: &wgpu::Device, index: usize, textured: bool) {
        let wanted = if textured {
            self.albedo.generation()
        } else {
            None
        };
        if let Some(slot) = self.slots.get(index)
            && slot.bound == wanted
        {
            return;
        }
        let uniforms = match self.slots.get(index) {
            Some(slot) => slot.uniforms.clone(),
            None => device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("floor uniforms"),
                size: std::mem::size_of::<FloorUniforms>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }),
        };
        let (layout, _) = self.pipelines.layout(device, textured);
        let mut entries = vec![wgpu::BindGroupEntry {
            binding: 0,
            resource: uniforms.as_entire_binding(),
        }];
        if let (true, Some((view, sampler))) = (textured, self.albedo.binding()) {
            entries.push(wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::TextureView(view),
            });
            entries.push(wgpu::BindGroupEntry {
                binding: 2,
                resource: wgpu::BindingResource::Sampler(sampler),
            });
        }
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("floor"),
            layout: &layout,
            entries: &entries,
        });
        let slot = Slot {
            uniforms,
            bind_group,
            bound: wanted,
        };
        if index < self.slots.len() {
            self.slots[index] = slot;
        } else {
            self.slots.push(slot);
        }
    }
}

/// The clear colour of a grey level (the same in r, g and b, opaque).
pub(super) fn grey_clear(grey: f64) -> wgpu::Color {
    wgpu::Color {
        r: grey,
        g: grey,
        b: grey,
        a: 1.0,
    }
}
