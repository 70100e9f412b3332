//! `FloorRenderer`: the lit, textured floor. One renderer serves the app's viewport, headless
//! renders, screenshots and the tests, so what the tests check is what the user sees.

use std::path::PathBuf;

use wgpu::util::DeviceExt as _;

use super::marker::LightMarker;
use super::target::{ReadbackError, RenderTarget};
use super::{COLOR_FORMAT, DEPTH_FORMAT, GpuContext, shading_module};
use crate::assets::{self, TextureError};
use crate::scene::{ColorMode, Scene};
use crate::shading::linear_to_srgb;
use crate::texture::{ColorSpace, MipChain};

/// The chapter's clear colour, 0.1 grey.
pub const CLEAR_GREY: f64 = 0.1;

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
    shininess: f32,
    model: u32,
    color_mode: u32,
    normalized: u32,
    textured: u32,
    _pad: u32,
}

impl FloorUniforms {
    fn new(scene: &Scene, aspect: f64) -> Self {
        let f = &scene.floor;
        let m = &scene.material;
        Self {
            view_proj: scene.camera.view_projection(aspect).to_cols_array_2d(),
            eye: scene.camera.position.extend(1.0).to_array(),
            light: scene.light.position.extend(1.0).to_array(),
            floor: [0.5 * f.size, f.height, f.texture_repeat, 0.0],
            ambient: m.ambient,
            specular_strength: m.specular_strength,
            shininess: scene.shininess(),
            model: scene.model.gpu_id(),
            color_mode: u32::from(scene.color_mode == ColorMode::Srgb),
            normalized: u32::from(m.normalized),
            textured: u32::from(f.textured),
            _pad: 0,
        }
    }
}

/// Which albedo texture is on the GPU: rebuilt only when one of these changes.
#[derive(Clone, Debug, PartialEq, Eq)]
struct AlbedoKey {
    textured: bool,
    path: Option<PathBuf>,
    color_mode: ColorMode,
}

struct Albedo {
    key: AlbedoKey,
    bind_group: wgpu::BindGroup,
    // Kept alive for the bind group; also reported in resource counts.
    _texture: wgpu::Texture,
}

/// The floor's colour space for a scene's colour mode.
#[must_use]
pub fn color_space(mode: ColorMode) -> ColorSpace {
    match mode {
        ColorMode::Legacy => ColorSpace::Stored,
        ColorMode::Srgb => ColorSpace::Srgb,
    }
}

/// The clear colour of a scene's colour mode, as written to the target.
#[must_use]
pub fn clear_value(mode: ColorMode) -> f64 {
    match mode {
        ColorMode::Legacy => CLEAR_GREY,
        ColorMode::Srgb => linear_to_srgb(CLEAR_GREY),
    }
}

/// Renders a [`Scene`]'s floor (and the light marker) into a [`RenderTarget`].
pub struct FloorRenderer {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    uniforms: wgpu::Buffer,
    sampler: wgpu::Sampler,
    albedo: Option<Albedo>,
    // The decoded base image of the last texture file, so that a colour-mode switch only
    // rebuilds the mip chain.
    base_image: Option<(Option<PathBuf>, image::RgbaImage)>,
    marker: LightMarker,
    warnings: Vec<String>,
}

impl FloorRenderer {
    /// Builds the pipelines. Textures are loaded on the first [`Self::prepare`].
    #[must_use]
    pub fn new(gpu: &GpuContext) -> Self {
        let device = &gpu.device;
        let module = shading_module(
            device,
            "floor.wgsl",
            include_str!("../../shaders/floor.wgsl"),
        );
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("floor"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 2,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("floor"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("floor"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_floor"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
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
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_floor"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(COLOR_FORMAT.into())],
            }),
            multiview_mask: None,
            cache: None,
        });
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("floor uniforms"),
            size: std::mem::size_of::<FloorUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        // The chapter's filtering: repeat, linear magnification, trilinear minification.
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("floor albedo"),
            address_mode_u: wgpu::AddressMode::Repeat,
            address_mode_v: wgpu::AddressMode::Repeat,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            ..Default::default()
        });
        Self {
            pipeline,
            layout,
            uniforms,
            sampler,
            albedo: None,
            base_image: None,
            marker: LightMarker::new(device),
            warnings: Vec::new(),
        }
    }

    /// Warnings raised while preparing (e.g. a texture downscaled to fit the adapter), drained.
    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    /// Uploads the scene's uniforms and, when the scene's texture changed, its mip chain.
    ///
    /// # Errors
    /// [`RenderError::Texture`] when the floor's texture file cannot be used.
    pub fn prepare(
        &mut self,
        gpu: &GpuContext,
        scene: &Scene,
        target: &RenderTarget,
    ) -> Result<(), RenderError> {
        self.ensure_albedo(gpu, scene)?;
        let uniforms = FloorUniforms::new(scene, target.aspect());
        gpu.queue
            .write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&uniforms));
        self.marker.prepare(&gpu.queue, scene, target.aspect());
        Ok(())
    }

    /// Records the floor pass (clear, floor, marker) into `encoder`. Call [`Self::prepare`] first.
    pub fn record(&self, encoder: &mut wgpu::CommandEncoder, scene: &Scene, target: &RenderTarget) {
        let grey = clear_value(scene.color_mode);
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("floor"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &target.color_view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color {
                        r: grey,
                        g: grey,
                        b: grey,
                        a: 1.0,
                    }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &target.depth_view,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        if let Some(albedo) = &self.albedo {
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &albedo.bind_group, &[]);
            pass.draw(0..6, 0..1);
        }
        if scene.show_light_marker {
            self.marker.draw(&mut pass);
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

    fn ensure_albedo(&mut self, gpu: &GpuContext, scene: &Scene) -> Result<(), RenderError> {
        let key = AlbedoKey {
            textured: scene.floor.textured,
            path: scene.floor.texture_path.clone(),
            color_mode: scene.color_mode,
        };
        if self.albedo.as_ref().is_some_and(|a| a.key == key) {
            return Ok(());
        }
        let chain = if key.textured {
            let base = self.base_image(gpu, key.path.as_ref())?;
            MipChain::new(base, color_space(key.color_mode))
        } else {
            // An untextured floor samples a 1×1 white texel; albedo is 1 either way.
            MipChain::new(
                &image::RgbaImage::from_pixel(1, 1, image::Rgba([255; 4])),
                ColorSpace::Stored,
            )
        };
        let texture = upload_mip_chain(gpu, &chain, key.color_mode);
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let bind_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("floor"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: self.uniforms.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&view),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
            ],
        });
        self.albedo = Some(Albedo {
            key,
            bind_group,
            _texture: texture,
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
                Some(p) => assets::load_texture_file(p)?,
                None => assets::embedded_wood()?,
            };
            let (image, shrunk) = assets::fit_to_limit(image, gpu.max_texture_size());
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
