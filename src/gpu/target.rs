//! Offscreen colour target and its readback: what the viewport shows, what screenshots and
//! headless renders save, at any resolution independent of the window.
//!
//! The floor is one plane and the light marker is occluded analytically, so a frame needs no
//! depth buffer; a target can still have one, for `bench` to show what leaving it out saves.

use super::{COLOR_FORMAT, DEPTH_FORMAT, GpuContext};

/// How long a readback waits for its map callback after the device's work is done (see
/// `Readback::take_after_wait`): far beyond the moment another thread's poll takes to run it.
const READBACK_CALLBACK_WAIT: std::time::Duration = std::time::Duration::from_secs(10);

/// A colour texture (`Rgba8Unorm`, shown by egui as a native texture), with a depth buffer only
/// where asked for.
pub struct RenderTarget {
    /// The colour texture.
    pub color: wgpu::Texture,
    /// View of the whole colour texture.
    pub color_view: wgpu::TextureView,
    /// View of the depth texture (multisampled when the target is), where there is one.
    pub depth_view: Option<wgpu::TextureView>,
    /// The multisampled colour view rendered into and resolved to `color` (MSAA targets only).
    pub msaa_view: Option<wgpu::TextureView>,
    width: u32,
    height: u32,
    samples: u32,
}

/// A readback failed (the device was lost, or the mapping was refused).
#[derive(Debug, thiserror::Error)]
#[error("reading the rendered image back from the GPU failed: {0}")]
pub struct ReadbackError(String);

impl RenderTarget {
    /// Creates a target of `width` × `height` pixels (both at least 1).
    #[must_use]
    pub fn new(device: &wgpu::Device, width: u32, height: u32) -> Self {
        Self::with_samples(device, width, height, 1)
    }

    /// Creates a target rendered with `samples` MSAA samples per pixel and resolved into the
    /// single-sampled colour texture (1 = no MSAA).
    #[must_use]
    pub fn with_samples(device: &wgpu::Device, width: u32, height: u32, samples: u32) -> Self {
        Self::with_options(device, width, height, samples, false)
    }

    /// Creates a target as [`Self::with_samples`], with a depth buffer when `depth` is set
    /// (the pipelines drawn into it then test and write depth).
    #[must_use]
    pub fn with_options(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        samples: u32,
        depth: bool,
    ) -> Self {
        let width = width.max(1);
        let height = height.max(1);
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let color = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("viewport colour"),
            size,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: COLOR_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let samples = samples.max(1);
        let msaa_view = (samples > 1).then(|| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some("viewport colour (MSAA)"),
                    size,
                    mip_level_count: 1,
                    sample_count: samples,
                    dimension: wgpu::TextureDimension::D2,
                    format: COLOR_FORMAT,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        });
        let depth_view = depth.then(|| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some("viewport depth"),
                    size,
                    mip_level_count: 1,
                    sample_count: samples,
                    dimension: wgpu::TextureDimension::D2,
                    format: DEPTH_FORMAT,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        });
        Self {
            color_view: color.create_view(&wgpu::TextureViewDescriptor::default()),
            depth_view,
            color,
            msaa_view,
            width,
            height,
            samples,
        }
    }

    /// Begins a pass that clears this target to `clear` (and depth to 1, if any) and draws into it,
    /// resolving MSAA samples into the colour texture; `timestamps` (see
    /// [`super::timing`]) are written at its start and end.
    pub fn begin_pass<'e>(
        &self,
        encoder: &'e mut wgpu::CommandEncoder,
        label: &str,
        clear: wgpu::Color,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> wgpu::RenderPass<'e> {
        encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some(label),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: self.msaa_view.as_ref().unwrap_or(&self.color_view),
                depth_slice: None,
                resolve_target: self.msaa_view.as_ref().map(|_| &self.color_view),
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(clear),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: self.depth_view.as_ref().map(|view| {
                wgpu::RenderPassDepthStencilAttachment {
                    view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }
            }),
            timestamp_writes: timestamps,
            occlusion_query_set: None,
            multiview_mask: None,
        })
    }

    /// MSAA samples per pixel (1 without MSAA).
    #[must_use]
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// Whether the target has a depth buffer.
    #[must_use]
    pub fn has_depth(&self) -> bool {
        self.depth_view.is_some()
    }

    /// Width in pixels.
    #[must_use]
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    #[must_use]
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Width over height.
    #[must_use]
    pub fn aspect(&self) -> f64 {
        f64::from(self.width) / f64::from(self.height)
    }

    /// Copies the colour texture to the CPU as tightly packed RGBA rows, waiting for it.
    ///
    /// # Errors
    /// [`ReadbackError`] when mapping the staging buffer fails.
    pub fn read_rgba(&self, gpu: &GpuContext) -> Result<image::RgbaImage, ReadbackError> {
        let readback = self.start_readback(gpu);
        gpu.wait().map_err(|e| ReadbackError(e.to_string()))?;
        readback.take_after_wait()
    }

    /// Starts copying the colour texture to the CPU and returns at once: the image is there once
    /// the GPU has done the work queued so far, and [`Readback::try_take`] hands it over without
    /// waiting (the device must be polled meanwhile).
    #[must_use]
    pub fn start_readback(&self, gpu: &GpuContext) -> Readback {
        // Rows of a texture-to-buffer copy must be padded to 256 bytes.
        let unpadded = 4 * self.width;
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let padded = unpadded.div_ceil(align) * align;
        let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: u64::from(padded) * u64::from(self.height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("readback"),
            });
        encoder.copy_texture_to_buffer(
            self.color.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded),
                    rows_per_image: Some(self.height),
                },
            },
            self.color.size(),
        );
        gpu.queue.submit([encoder.finish()]);
        let (sender, mapped) = std::sync::mpsc::channel();
        buffer.map_async(wgpu::MapMode::Read, .., move |result| {
            // Nobody may be listening any more (the readback was dropped): nothing to do then.
            let _ = sender.send(result.map_err(|e| e.to_string()));
        });
        Readback {
            buffer,
            mapped,
            width: self.width,
            height: self.height,
            padded_row: padded,
        }
    }
}

/// A copy of a target on its way to the CPU (see [`RenderTarget::start_readback`]).
pub struct Readback {
    buffer: wgpu::Buffer,
    mapped: std::sync::mpsc::Receiver<Result<(), String>>,
    width: u32,
    height: u32,
    padded_row: u32,
}

impl Readback {
    /// The image, once the GPU has copied it; None while the copy is still on its way. Never
    /// waits.
    ///
    /// # Errors
    /// [`ReadbackError`] when the mapping failed (a lost device, say).
    pub fn try_take(&self) -> Option<Result<image::RgbaImage, ReadbackError>> {
        let mapped = match self.mapped.try_recv() {
            Ok(mapped) => mapped,
            Err(std::sync::mpsc::TryRecvError::Empty) => return None,
            Err(std::sync::mpsc::TryRecvError::Disconnected) => Err("the copy was dropped by                                                                      the device"
                .to_owned()),
        };
        Some(mapped.map_err(ReadbackError).and_then(|()| self.pixels()))
    }

    /// The image, once the GPU has done the copy and the device has been waited on. The map's
    /// callback runs in whichever thread's poll handles it: with the device shared (the tests'
    /// threads), another thread's poll may still be running it when this thread's wait returns,
    /// so this waits for it, for at most [`READBACK_CALLBACK_WAIT`].
    fn take_after_wait(&self) -> Result<image::RgbaImage, ReadbackError> {
        match self.mapped.recv_timeout(READBACK_CALLBACK_WAIT) {
            Ok(mapped) => mapped.map_err(ReadbackError).and_then(|()| self.pixels()),
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => Err(ReadbackError(
                "the GPU finished without the copy".to_owned(),
            )),
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => Err(ReadbackError(
                "the copy was dropped by the device".to_owned(),
            )),
        }
    }

    fn pixels(&self) -> Result<image::RgbaImage, ReadbackError> {
        let unpadded = 4 * self.width;
        let mut pixels = Vec::with_capacity((unpadded * self.height) as usize);
        {
            let view = self
                .buffer
                .get_mapped_range(..)
                .map_err(|e| ReadbackError(e.to_string()))?;
            for row in view.chunks_exact(self.padded_row as usize) {
                pixels.extend_from_slice(&row[..unpadded as usize]);
            }
        }
        self.buffer.unmap();
        image::RgbaImage::from_raw(self.width, self.height, pixels)
            .ok_or_else(|| ReadbackError("the readback had the wrong size".to_owned()))
    }
}
