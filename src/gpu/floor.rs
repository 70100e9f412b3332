//! `FloorRenderer`: the lit, textured floor. One renderer serves the app's viewport, headless
//! renders, screenshots and the tests, so what the tests check is what the user sees.

use std::collections::HashMap;
use std::path::PathBuf;

use wgpu::util::DeviceExt as _;

use super::marker::LightMarker;
use super::target::{ReadbackError, RenderTarget};
use super::{COLOR_FORMAT, DEPTH_FORMAT, GpuContext, shading_module};
use crate::scene::{CLEAR_GREY, ColorMode, Scene, ViewMode};
use crate::shading::Model;
use crate::texture::{self, ColorSpace, MipChain, TextureError};

/// A render that could not be made. Each variant names what failed.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The floor texture could not be loaded.
    #[error(transparent)]
    Texture(#[from] TextureError),
    /// The image could not be read back.
    #[error(transparent)]
    Readback(#[from] ReadbackError),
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

/// What a floor draw computes; the specialization constant `SHADE` of `floor.wgsl`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Shade {
    /// Phong only.
    Phong,
    /// Blinn-Phong only.
    BlinnPhong,
    /// The signed heat map of Phong − Blinn-Phong (specular part).
    Difference,
    /// Every choice made at run time from uniforms: the unspecialized, all-features pipeline.
    Runtime,
}

impl Shade {
    fn constant(self) -> f64 {
        match self {
            Self::Phong => 0.0,
            Self::BlinnPhong => 1.0,
            Self::Difference => 2.0,
            Self::Runtime => 3.0,
        }
    }

    /// The shade of a single-model draw.
    #[must_use]
    pub fn of_model(model: Model) -> Self {
        match model {
            Model::Phong => Self::Phong,
            Model::BlinnPhong => Self::BlinnPhong,
        }
    }
}

/// How c^n is evaluated: the shipped stable form, or a form the report compares against.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum SpecForm {
    /// exp(n · ln(1 − x)), as shipped.
    #[default]
    Stable,
    /// The chapter's `pow(max(c, 0), n)`.
    NaivePow,
    /// Schlick's rational approximation c / (n − n·c + c).
    Schlick,
}

/// A way of rendering the same scene, for the error-against-run-time report. The default is
/// what the app and the CLI render.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RenderVariant {
    /// How c^n is evaluated.
    pub form: SpecForm,
    /// Per-vertex (Gouraud) shading on a floor of this many quads per side; None: per pixel.
    pub gouraud_quads: Option<u32>,
    /// MSAA samples per pixel (the target must have as many).
    pub msaa: u32,
    /// Write the specular contribution only.
    pub specular_only: bool,
}

impl Default for RenderVariant {
    fn default() -> Self {
        Self {
            form: SpecForm::Stable,
            gouraud_quads: None,
            msaa: 1,
            specular_only: false,
        }
    }
}

/// Everything a floor pipeline is specialized on; pipelines are cached by it and built once.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PipelineKey {
    /// What the fragment shader computes.
    pub shade: Shade,
    /// Whether the pipeline samples the albedo texture (else it binds none).
    pub textured: bool,
    /// Whether the output is sRGB-encoded.
    pub srgb: bool,
    /// Whether the lobes are energy-normalized.
    pub normalized: bool,
    /// The report's variant (the default for everything the app shows).
    pub variant: RenderVariant,
}

/// One draw of a frame: which uniforms slot, what it shades, and where (x, y, w, h in pixels).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Draw {
    /// Index of the uniforms slot.
    pub slot: usize,
    /// The pipeline key.
    pub key: PipelineKey,
    /// Viewport rectangle: the camera's aspect is this rectangle's.
    pub viewport: [u32; 4],
    /// Scissor rectangle within the viewport.
    pub scissor: [u32; 4],
}

/// The draws that show `scene` in a `width` × `height` target, by its view mode: one for single
/// and difference, two (left and right halves, or the two sides of the wipe divider) otherwise.
#[must_use]
pub fn plan_draws(
    scene: &Scene,
    width: u32,
    height: u32,
    all_features: bool,
    variant: RenderVariant,
) -> Vec<Draw> {
    let textured = scene.floor.textured;
    let key = |shade: Shade| PipelineKey {
        shade: if all_features { Shade::Runtime } else { shade },
        // The heat map needs no albedo.
        textured: textured && shade != Shade::Difference,
        srgb: scene.color_mode == ColorMode::Srgb,
        normalized: scene.material.normalized,
        variant,
    };
    let full = [0, 0, width, height];
    match scene.view.mode {
        ViewMode::Single => vec![Draw {
            slot: 0,
            key: key(Shade::of_model(scene.model)),
            viewport: full,
            scissor: full,
        }],
        ViewMode::SideBySide => {
            let left = width / 2;
            let right = [left, 0, width - left, height];
            let left = [0, 0, left, height];
            vec![
                Draw {
                    slot: 0,
                    key: key(Shade::Phong),
                    viewport: left,
                    scissor: left,
                },
                Draw {
                    slot: 1,
                    key: key(Shade::BlinnPhong),
                    viewport: right,
                    scissor: right,
                },
            ]
        }
        ViewMode::Wipe => {
            let divider = wipe_divider(scene.view.wipe_position, width);
            let mut draws = Vec::with_capacity(2);
            if divider > 0 {
                draws.push(Draw {
                    slot: 0,
                    key: key(Shade::Phong),
                    viewport: full,
                    scissor: [0, 0, divider, height],
                });
            }
            if divider < width {
                draws.push(Draw {
                    slot: 1,
                    key: key(Shade::BlinnPhong),
                    viewport: full,
                    scissor: [divider, 0, width - divider, height],
                });
            }
            draws
        }
        ViewMode::Difference => vec![Draw {
            slot: 0,
            key: key(Shade::Difference),
            viewport: full,
            scissor: full,
        }],
    }
}

/// The pixel column of the wipe divider: columns left of it show Phong.
#[must_use]
pub fn wipe_divider(position: f32, width: u32) -> u32 {
    ((f64::from(position.clamp(0.0, 1.0)) * f64::from(width)).round() as u32).min(width)
}

/// The heat-map colour of a normalized difference d (clamped to [−1, 1]), as `floor.wgsl`'s
/// `difference_color`: Phong's orange where Phong is brighter, Blinn-Phong's blue otherwise.
#[must_use]
pub fn difference_color(d: f64) -> [f64; 3] {
    let t = d.clamp(-1.0, 1.0);
    let phong = [235.0 / 255.0, 140.0 / 255.0, 45.0 / 255.0];
    let blinn = [70.0 / 255.0, 150.0 / 255.0, 240.0 / 255.0];
    if t >= 0.0 {
        phong.map(|c| c * t)
    } else {
        blinn.map(|c| -c * t)
    }
}

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct FloorUniforms {
    view_proj: [[f32; 4]; 4],
    eye: [f32; 4],
    light: [f32; 4],
    // x: half edge, y: height, z: texture repeat, w: padding.
    floor: [f32; 4],
    ambient: f32,
    specular_strength: f32,
    phong_shininess: f32,
    blinn_phong_shininess: f32,
    model: u32,
    srgb: u32,
    normalized: u32,
    difference_scale: f32,
}

impl FloorUniforms {
    fn new(scene: &Scene, aspect: f64, model: Model) -> Self {
        let f = &scene.floor;
        let m = &scene.material;
        Self {
            view_proj: scene.camera.view_projection(aspect).to_cols_array_2d(),
            eye: scene.camera.position.extend(1.0).to_array(),
            light: scene.light.position.extend(1.0).to_array(),
            floor: [0.5 * f.size, f.height, f.texture_repeat, 0.0],
            ambient: m.ambient,
            specular_strength: m.specular_strength,
            phong_shininess: m.phong_shininess,
            blinn_phong_shininess: m.blinn_phong_shininess,
            model: model.gpu_id(),
            srgb: u32::from(scene.color_mode == ColorMode::Srgb),
            normalized: u32::from(m.normalized),
            difference_scale: scene.view.difference_scale,
        }
    }
}

/// Which albedo texture is on the GPU: rebuilt only when one of these changes.
#[derive(Clone, Debug, PartialEq, Eq)]
struct AlbedoKey {
    path: Option<PathBuf>,
    color_mode: ColorMode,
}

struct Albedo {
    key: AlbedoKey,
    view: wgpu::TextureView,
    texture: wgpu::Texture,
    generation: u64,
}

/// One draw's uniforms and bind group.
struct Slot {
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    // The albedo generation the bind group holds, None for the plain layout.
    bound: Option<u64>,
}

/// A bind group layout with its pipeline layout.
struct Layout {
    bind_group: wgpu::BindGroupLayout,
    pipeline: wgpu::PipelineLayout,
}

/// What a [`FloorRenderer`] has created on the GPU: for tests that check a scene builds only
/// what it needs.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ResourceReport {
    /// Keys of the pipelines built, sorted.
    pub pipeline_keys: Vec<PipelineKey>,
    /// How many pipelines were built in all (equals the number of keys: each is built once).
    pub pipelines_built: usize,
    /// The albedo texture: width, height and mip levels.
    pub albedo_texture: Option<(u32, u32, u32)>,
    /// Whether the texture sampler exists.
    pub sampler: bool,
    /// Uniform slots (one per draw of the largest frame so far).
    pub uniform_slots: usize,
    /// Whether the light-marker pipeline was built.
    pub marker: bool,
}

/// Renders a [`Scene`]'s floor (and the light marker) into a [`RenderTarget`], in any view mode.
pub struct FloorRenderer {
    module: wgpu::ShaderModule,
    textured_layout: Option<Layout>,
    plain_layout: Option<Layout>,
    pipelines: HashMap<PipelineKey, wgpu::RenderPipeline>,
    pipelines_built: usize,
    slots: Vec<Slot>,
    sampler: Option<wgpu::Sampler>,
    albedo: Option<Albedo>,
    albedo_generation: u64,
    // The decoded base image of the last texture file, so that a colour-mode switch only
    // rebuilds the mip chain.
    base_image: Option<(Option<PathBuf>, image::RgbaImage)>,
    marker: LightMarker,
    warnings: Vec<String>,
    draws: Vec<Draw>,
    /// Use the unspecialized all-features pipeline (for benchmarks).
    pub all_features: bool,
    /// How to render (the report's variants); the default is what the app shows.
    pub variant: RenderVariant,
}

fn uniform_entry() -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding: 0,
        visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

fn make_layout(device: &wgpu::Device, textured: bool) -> Layout {
    let mut entries = vec![uniform_entry()];
    if textured {
        entries.push(wgpu::BindGroupLayoutEntry {
            binding: 1,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Float { filterable: true },
                view_dimension: wgpu::TextureViewDimension::D2,
                multisampled: false,
            },
            count: None,
        });
        entries.push(wgpu::BindGroupLayoutEntry {
            binding: 2,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
            count: None,
        });
    }
    let label = if textured {
        "floor textured"
    } else {
        "floor plain"
    };
    let bind_group = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &entries,
    });
    let pipeline = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &[Some(&bind_group)],
        immediate_size: 0,
    });
    Layout {
        bind_group,
        pipeline,
    }
}

impl FloorRenderer {
    /// Compiles the floor shader. Pipelines, textures and uniforms are created on first use, for
    /// what the scenes rendered actually need.
    #[must_use]
    pub fn new(gpu: &GpuContext) -> Self {
        let module = shading_module(
            &gpu.device,
            "floor.wgsl",
            include_str!("../../shaders/floor.wgsl"),
        );
        Self {
            module,
            textured_layout: None,
            plain_layout: None,
            pipelines: HashMap::new(),
            pipelines_built: 0,
            slots: Vec::new(),
            sampler: None,
            albedo: None,
            albedo_generation: 0,
            base_image: None,
            marker: LightMarker::new(),
            warnings: Vec::new(),
            draws: Vec::new(),
            all_features: false,
            variant: RenderVariant::default(),
        }
    }

    /// Warnings raised while preparing (e.g. a texture downscaled to fit the adapter), drained.
    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    /// What this renderer has created so far.
    #[must_use]
    pub fn resources(&self) -> ResourceReport {
        let mut pipeline_keys: Vec<PipelineKey> = self.pipelines.keys().copied().collect();
        pipeline_keys.sort();
        ResourceReport {
            pipeline_keys,
            pipelines_built: self.pipelines_built,
            albedo_texture: self.albedo.as_ref().map(|a| {
                let size = a.texture.size();
                (size.width, size.height, a.texture.mip_level_count())
            }),
            sampler: self.sampler.is_some(),
            uniform_slots: self.slots.len(),
            marker: self.marker.is_built(),
        }
    }

    /// Uploads the scene's uniforms and creates what its draws need (pipelines, texture).
    ///
    /// # Errors
    /// [`RenderError::Texture`] when the floor's texture file cannot be used.
    pub fn prepare(
        &mut self,
        gpu: &GpuContext,
        scene: &Scene,
        target: &RenderTarget,
    ) -> Result<(), RenderError> {
        let variant = RenderVariant {
            msaa: target.samples(),
            ..self.variant
        };
        let draws = plan_draws(
            scene,
            target.width(),
            target.height(),
            self.all_features,
            variant,
        );
        if draws.iter().any(|d| d.key.textured) {
            self.ensure_albedo(gpu, scene)?;
        }
        for draw in &draws {
            self.ensure_pipeline(&gpu.device, draw.key);
            self.ensure_slot(&gpu.device, draw.slot, draw.key.textured);
            let [_, _, w, h] = draw.viewport;
            let aspect = f64::from(w.max(1)) / f64::from(h.max(1));
            let model = match draw.key.shade {
                Shade::BlinnPhong => Model::BlinnPhong,
                Shade::Runtime if draw.slot == 1 => Model::BlinnPhong,
                Shade::Runtime if scene.view.mode == ViewMode::Single => scene.model,
                _ => Model::Phong,
            };
            let uniforms = FloorUniforms::new(scene, aspect, model);
            gpu.queue.write_buffer(
                &self.slots[draw.slot].uniforms,
                0,
                bytemuck::bytes_of(&uniforms),
            );
            if scene.show_light_marker {
                self.marker
                    .prepare(&gpu.device, &gpu.queue, draw.slot, scene, aspect);
            }
        }
        self.draws = draws;
        Ok(())
    }

    /// Records the frame (clear, the draws of [`Self::prepare`], markers) into `encoder`.
    pub fn record(&self, encoder: &mut wgpu::CommandEncoder, scene: &Scene, target: &RenderTarget) {
        let grey = if scene.view.mode == ViewMode::Difference {
            // The heat map's zero is black; the background is the chapter's grey, unencoded.
            CLEAR_GREY
        } else {
            scene.color_mode.clear_value()
        };
        let clear = wgpu::Color {
            r: grey,
            g: grey,
            b: grey,
            a: 1.0,
        };
        let mut pass = target.begin_pass(encoder, "floor", clear);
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
            let quads = draw.key.variant.gouraud_quads.unwrap_or(1);
            pass.draw(0..6 * quads * quads, 0..1);
            if scene.show_light_marker {
                self.marker.draw(&mut pass, draw.slot);
            }
        }
    }

    /// Prepares, records and submits one frame into `target`.
    ///
    /// # Errors
    /// As [`Self::prepare`].
    pub fn render(
        &mut self,
        gpu: &GpuContext,
        scene: &Scene,
        target: &RenderTarget,
    ) -> Result<wgpu::SubmissionIndex, RenderError> {
        self.prepare(gpu, scene, target)?;
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("floor frame"),
            });
        self.record(&mut encoder, scene, target);
        Ok(gpu.queue.submit([encoder.finish()]))
    }

    /// Renders `scene` offscreen at `width` × `height` and reads it back.
    ///
    /// # Errors
    /// [`RenderError::TooLarge`] beyond the adapter's texture limit, and as [`Self::render`].
    pub fn render_image(
        &mut self,
        gpu: &GpuContext,
        scene: &Scene,
        width: u32,
        height: u32,
    ) -> Result<image::RgbaImage, RenderError> {
        let max = gpu.max_texture_size();
        if width > max || height > max {
            return Err(RenderError::TooLarge { width, height, max });
        }
        let target = RenderTarget::new(&gpu.device, width, height);
        self.render(gpu, scene, &target)?;
        Ok(target.read_rgba(gpu)?)
    }

    fn layout(
        &mut self,
        device: &wgpu::Device,
        textured: bool,
    ) -> (wgpu::BindGroupLayout, wgpu::PipelineLayout) {
        let slot = if textured {
            &mut self.textured_layout
        } else {
            &mut self.plain_layout
        };
        let layout = slot.get_or_insert_with(|| make_layout(device, textured));
        // wgpu handles are reference-counted: cloning is cheap.
        (layout.bind_group.clone(), layout.pipeline.clone())
    }

    fn ensure_pipeline(&mut self, device: &wgpu::Device, key: PipelineKey) {
        if self.pipelines.contains_key(&key) {
            return;
        }
        let (_, layout) = self.layout(device, key.textured);
        let variant = key.variant;
        let form = match variant.form {
            SpecForm::Stable => 0.0,
            SpecForm::NaivePow => 1.0,
            SpecForm::Schlick => 2.0,
        };
        let mut constants = vec![
            ("SHADE", key.shade.constant()),
            ("SRGB_OUTPUT", f64::from(u8::from(key.srgb))),
            ("NORMALIZED", f64::from(u8::from(key.normalized))),
            ("SPEC_FORM", form),
            ("SPECULAR_ONLY", f64::from(u8::from(variant.specular_only))),
        ];
        if let Some(quads) = variant.gouraud_quads {
            constants.push(("GOURAUD_QUADS", f64::from(quads)));
        }
        let (vertex_entry, fragment_entry) = match (variant.gouraud_quads, key.textured) {
            (None, true) => ("vs_floor", "fs_textured"),
            (None, false) => ("vs_floor", "fs_plain"),
            (Some(_), true) => ("vs_gouraud", "fs_gouraud_textured"),
            (Some(_), false) => ("vs_gouraud", "fs_gouraud_plain"),
        };
        let options = wgpu::PipelineCompilationOptions {
            constants: &constants,
            zero_initialize_workgroup_memory: false,
        };
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("floor"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &self.module,
                entry_point: Some(vertex_entry),
                compilation_options: options.clone(),
                buffers: &[],
            },
            // The chapter's triangles wind clockwise seen from above: no culling.
            primitive: wgpu::PrimitiveState {
                cull_mode: None,
                ..wgpu::PrimitiveState::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: wgpu::StencilState::default(),
                bias: wgpu::DepthBiasState::default(),
            }),
            multisample: wgpu::MultisampleState {
                count: variant.msaa.max(1),
                ..wgpu::MultisampleState::default()
            },
            fragment: Some(wgpu::FragmentState {
                module: &self.module,
                entry_point: Some(fragment_entry),
                compilation_options: options,
                targets: &[Some(COLOR_FORMAT.into())],
            }),
            multiview_mask: None,
            cache: None,
        });
        self.pipelines.insert(key, pipeline);
        self.pipelines_built += 1;
    }

    fn ensure_slot(&mut self, device: &wgpu::Device, index: usize, textured: bool) {
        let wanted = if textured {
            self.albedo.as_ref().map(|a| a.generation)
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
        let (layout, _) = self.layout(device, textured);
        let mut entries = vec![wgpu::BindGroupEntry {
            binding: 0,
            resource: uniforms.as_entire_binding(),
        }];
        if let (true, Some(albedo), Some(sampler)) = (textured, &self.albedo, &self.sampler) {
            entries.push(wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::TextureView(&albedo.view),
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

    fn ensure_albedo(&mut self, gpu: &GpuContext, scene: &Scene) -> Result<(), RenderError> {
        let key = AlbedoKey {
            path: scene.floor.texture_path.clone(),
            color_mode: scene.color_mode,
        };
        if self.albedo.as_ref().is_some_and(|a| a.key == key) {
            return Ok(());
        }
        let base = self.base_image(gpu, key.path.as_ref())?;
        let chain = MipChain::new(base, ColorSpace::of_mode(key.color_mode));
        let texture = upload_mip_chain(gpu, &chain, key.color_mode);
        // The chapter's filtering: repeat, linear magnification, trilinear minification.
        self.sampler.get_or_insert_with(|| {
            gpu.device.create_sampler(&wgpu::SamplerDescriptor {
                label: Some("floor albedo"),
                address_mode_u: wgpu::AddressMode::Repeat,
                address_mode_v: wgpu::AddressMode::Repeat,
                mag_filter: wgpu::FilterMode::Linear,
                min_filter: wgpu::FilterMode::Linear,
                mipmap_filter: wgpu::MipmapFilterMode::Linear,
                ..Default::default()
            })
        });
        self.albedo_generation += 1;
        self.albedo = Some(Albedo {
            key,
            view: texture.create_view(&wgpu::TextureViewDescriptor::default()),
            texture,
            generation: self.albedo_generation,
        });
        Ok(())
    }

    fn base_image(
        &mut self,
        gpu: &GpuContext,
        path: Option<&PathBuf>,
    ) -> Result<&image::RgbaImage, RenderError> {
        if self
            .base_image
            .as_ref()
            .is_none_or(|(p, _)| p.as_ref() != path)
        {
            let image = match path {
                Some(p) => texture::load_texture_file(p)?,
                None => texture::embedded_wood()?,
            };
            let (image, shrunk) = texture::fit_to_limit(image, gpu.max_texture_size());
            if shrunk {
                let name =
                    path.map_or_else(|| "<embedded wood>".to_owned(), |p| p.display().to_string());
                let message = format!(
                    "texture '{name}' exceeds this adapter's {} px limit; downscaled to {}×{}",
                    gpu.max_texture_size(),
                    image.width(),
                    image.height()
                );
                log::warn!("{message}");
                self.warnings.push(message);
            }
            self.base_image = Some((path.cloned(), image));
        }
        match &self.base_image {
            Some((_, image)) => Ok(image),
            None => unreachable!("set just above"),
        }
    }
}

/// Uploads every level of `chain`; an srgb scene gets an sRGB texture so that the sampler
/// decodes before it filters, as the chapter's `GL_SRGB` texture does.
fn upload_mip_chain(gpu: &GpuContext, chain: &MipChain, mode: ColorMode) -> wgpu::Texture {
    let base = &chain.levels[0];
    let format = match mode {
        ColorMode::Legacy => wgpu::TextureFormat::Rgba8Unorm,
        ColorMode::Srgb => wgpu::TextureFormat::Rgba8UnormSrgb,
    };
    let mut data = Vec::with_capacity(chain.byte_size());
    for level in &chain.levels {
        data.extend_from_slice(level.as_raw());
    }
    gpu.device.create_texture_with_data(
        &gpu.queue,
        &wgpu::TextureDescriptor {
            label: Some("floor albedo"),
            size: wgpu::Extent3d {
                width: base.width(),
                height: base.height(),
                depth_or_array_layers: 1,
            },
            mip_level_count: chain.levels.len() as u32,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        },
        wgpu::util::TextureDataOrder::LayerMajor,
        &data,
    )
}
