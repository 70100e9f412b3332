//! `FloorAlbedo`: the floor's texture on the GPU, with its mip chain and the chapter's sampler.
//! Rebuilt only when the texture file or the colour mode changes; a colour-mode switch reuses
//! the decoded image.

use std::path::PathBuf;

use wgpu::util::DeviceExt as _;

use crate::gpu::GpuContext;
use crate::scene::{ColorMode, Scene};
use crate::texture::{self, ColorSpace, MipChain, TextureError};

/// Which albedo texture is on the GPU: rebuilt only when one of these changes.
#[derive(Clone, Debug, PartialEq, Eq)]
struct AlbedoKey {
    path: Option<PathBuf>,
    color_mode: ColorMode,
}

/// The texture on the GPU and the key it was made from.
struct Albedo {
    key: AlbedoKey,
    view: wgpu::TextureView,
    texture: wgpu::Texture,
    generation: u64,
}

/// The floor's albedo texture, its sampler and the decoded image they came from.
#[derive(Default)]
pub struct FloorAlbedo {
    current: Option<Albedo>,
    // Counts the textures made, so that bind groups know which one they hold.
    generation: u64,
    // The decoded base image of the last texture file, so that a colour-mode switch only
    // rebuilds the mip chain.
    base_image: Option<(Option<PathBuf>, image::RgbaImage)>,
    sampler: Option<wgpu::Sampler>,
}

impl FloorAlbedo {
    /// The generation of the current texture (None before the first).
    #[must_use]
    pub fn generation(&self) -> Option<u64> {
        self.current.as_ref().map(|a| a.generation)
    }

    /// The texture view and sampler to bind, once both exist.
    #[must_use]
    pub fn binding(&self) -> Option<(&wgpu::TextureView, &wgpu::Sampler)> {
        Some((&self.current.as_ref()?.view, self.sampler.as_ref()?))
    }

    /// Width, height and mip levels of the current texture.
    #[must_use]
    pub fn texture_size(&self) -> Option<(u32, u32, u32)> {
        self.current.as_ref().map(|a| {
            let size = a.texture.size();
            (size.width, size.height, a.texture.mip_level_count())
        })
    }

    /// Whether the sampler exists.
    #[must_use]
    pub fn has_sampler(&self) -> bool {
        self.sampler.is_some()
    }

    /// Makes the scene's albedo texture (and the sampler) current, decoding the file only when the
    /// path changed; a texture beyond the adapter's limit is downscaled and a warning pushed.
    ///
    /// # Errors
    /// [`TextureError`] when the floor's texture file cannot be used.
    pub fn ensure(
        &mut self,
        gpu: &GpuContext,
        scene: &Scene,
        warnings: &mut Vec<String>,
    ) -> Result<(), TextureError> {
        let key = AlbedoKey {
            path: scene.floor.texture_path.clone(),
            color_mode: scene.color_mode,
        };
        if self.current.as_ref().is_some_and(|a| a.key == key) {
            return Ok(());
        }
        let base = self.base_image(gpu, key.path.as_ref(), warnings)?;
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
        self.generation += 1;
        self.current = Some(Albedo {
            key,
            view: texture.create_view(&wgpu::TextureViewDescriptor::default()),
            texture,
            generation: self.generation,
        });
        Ok(())
    }

    fn base_image(
        &mut self,
        gpu: &GpuContext,
        path: Option<&PathBuf>,
        warnings: &mut Vec<String>,
    ) -> Result<&image::RgbaImage, TextureError> {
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
                warnings.push(message);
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
