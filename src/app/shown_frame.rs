//! `ShownFrame`: how the viewport's rendered target becomes the image egui paints, on either
//! [`ViewportPath`]: copied back and uploaded (`Readback`), or the target itself registered with
//! `egui_wgpu` (`Native`). It counts what the round trip costs.

use std::collections::VecDeque;
use std::sync::Arc;
use std::time::Instant;

use eframe::egui;
use eframe::egui_wgpu;

use super::viewport_path::ViewportPath;
use crate::gpu::{GpuContext, Readback, RenderTarget};

/// What the round trip of the viewport's frames cost so far.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RoundTrip {
    /// Copies of a frame to the CPU started.
    pub readbacks: u64,
    /// Frames uploaded to egui as a texture (`TextureHandle::set` or a first `load_texture`).
    pub uploads: u64,
    /// Bytes of those uploads (4 a pixel).
    pub upload_bytes: u64,
    /// Wall clock on the UI thread taking copies out of their mapped buffers, in milliseconds.
    pub copy_ms: f64,
    /// Wall clock on the UI thread making the images egui's and handing them over, in
    /// milliseconds (egui's own upload to the GPU happens later, in its paint).
    pub upload_ms: f64,
    /// Frames from a render's submit to the frame that handed its copy to egui, summed over
    /// the renders shown (a copy overtaken by a newer one is never shown).
    pub latency_frames: u64,
    /// The most frames one shown render took to reach egui.
    pub max_latency_frames: u64,
}

impl RoundTrip {
    /// What changed from `earlier` to this (the maximum stays this one's: it cannot be taken
    /// apart).
    #[must_use]
    pub fn since(&self, earlier: &Self) -> Self {
        Self {
            readbacks: self.readbacks - earlier.readbacks,
            uploads: self.uploads - earlier.uploads,
            upload_bytes: self.upload_bytes - earlier.upload_bytes,
            copy_ms: self.copy_ms - earlier.copy_ms,
            upload_ms: self.upload_ms - earlier.upload_ms,
            latency_frames: self.latency_frames - earlier.latency_frames,
            max_latency_frames: self.max_latency_frames,
        }
    }
}

/// The egui texture of a target registered natively, and what it was registered with.
struct Registered {
    id: egui::TextureId,
    texture: wgpu::Texture,
    filter: wgpu::FilterMode,
}

/// The image egui paints for the viewport, by path.
pub struct ShownFrame(ShownBy);

/// Each path's state.
enum ShownBy {
    /// Frames copied back without waiting and shown as an egui texture.
    Readback {
        /// The last frame that came back, as egui shows it.
        texture: Option<egui::TextureHandle>,
        /// Copies of submitted frames on their way back, oldest first, each with the frame
        /// number of its render.
        readbacks: VecDeque<(Readback, u64)>,
        /// What it cost.
        round_trip: RoundTrip,
    },
    /// The target itself, registered with eframe's `egui_wgpu` renderer.
    Native {
        /// eframe's renderer, which holds the registration.
        renderer: Arc<egui::mutex::RwLock<egui_wgpu::Renderer>>,
        /// eframe's device, the target's too.
        device: wgpu::Device,
        /// The registered target, once one was rendered.
        registered: Option<Registered>,
    },
}

/// The filter a frame of `size` is shown with in a view of `full` pixels: a preview frame is
/// stretched over the view, filtered rather than blocky; a full-size one shows its own pixels.
fn filter_for(size: [u32; 2], full: [u32; 2]) -> wgpu::FilterMode {
    if size == full {
        wgpu::FilterMode::Nearest
    } else {
        wgpu::FilterMode::Linear
    }
}

impl ShownFrame {
    /// The readback path's, with nothing shown yet.
    #[must_use]
    pub fn readback() -> Self {
        Self(ShownBy::Readback {
            texture: None,
            readbacks: VecDeque::new(),
            round_trip: RoundTrip::default(),
        })
    }

    /// The native path's, on eframe's `state` (the viewport must render on its device).
    #[must_use]
    pub fn native(state: &egui_wgpu::RenderState) -> Self {
        Self(ShownBy::Native {
            renderer: state.renderer.clone(),
            device: state.device.clone(),
            registered: None,
        })
    }

    /// Which path this is.
    #[must_use]
    pub fn path(&self) -> ViewportPath {
        match &self.0 {
            ShownBy::Readback { .. } => ViewportPath::Readback,
            ShownBy::Native { .. } => ViewportPath::Native,
        }
    }

    /// What the round trip cost so far (nothing on the native path).
    #[must_use]
    pub fn round_trip(&self) -> RoundTrip {
        match &self.0 {
            ShownBy::Readback { round_trip, .. } => *round_trip,
            ShownBy::Native { .. } => RoundTrip::default(),
        }
    }

    /// The egui texture to paint, once there is a frame.
    #[must_use]
    pub fn texture_id(&self) -> Option<egui::TextureId> {
        match &self.0 {
            ShownBy::Readback { texture, .. } => texture.as_ref().map(egui::TextureHandle::id),
            ShownBy::Native { registered, .. } => registered.as_ref().map(|r| r.id),
        }
    }

    /// After a render into `target` was submitted on `gpu` in a view of `full` pixels, in frame
    /// `frame` (egui's frame number): the readback path starts its copy; the native path
    /// registers the target with egui (only when it is a new target or needs another filter),
    /// so this frame's paint shows it.
    pub fn rendered(
        &mut self,
        gpu: &GpuContext,
        target: &RenderTarget,
        full: [u32; 2],
        frame: u64,
    ) {
        match &mut self.0 {
            ShownBy::Readback {
                readbacks,
                round_trip,
                ..
            } => {
                readbacks.push_back((target.start_readback(gpu), frame));
                round_trip.readbacks += 1;
            }
            ShownBy::Native {
                renderer,
                device,
                registered,
            } => {
                let filter = filter_for([target.width(), target.height()], full);
                match registered {
                    Some(r) if r.texture == target.color && r.filter == filter => {}
                    Some(r) => {
                        renderer.write().update_egui_texture_from_wgpu_texture(
                            device,
                            &target.color_view,
                            filter,
                            r.id,
                        );
                        r.texture = target.color.clone();
                        r.filter = filter;
                    }
                    None => {
                        let id = renderer.write().register_native_texture(
                            device,
                            &target.color_view,
                            filter,
                        );
                        *registered = Some(Registered {
                            id,
                            texture: target.color.clone(),
                            filter,
                        });
                    }
                }
            }
        }
    }

    /// The readback path: takes the newest copy that has come back, without waiting, and hands
    /// it to egui (shown at `full` pixels' filter rule); asks for another frame while one is
    /// still on its way. The native path has nothing to collect.
    pub fn collect(&mut self, ctx: &egui::Context, full: [u32; 2]) {
        let ShownBy::Readback {
            texture,
            readbacks,
            round_trip,
        } = &mut self.0
        else {
            return;
        };
        let mut newest = None;
        let copying = Instant::now();
        while let Some(taken) = readbacks.front().and_then(|(copy, _)| copy.try_take()) {
            let rendered_in = readbacks.pop_front().map_or(0, |(_, frame)| frame);
            match taken {
                Ok(image) => newest = Some((image, rendered_in)),
                // The device failed: the app's fault check replaces the viewport.
                Err(e) => log::warn!("viewport frame lost: {e}"),
            }
        }
        round_trip.copy_ms += copying.elapsed().as_secs_f64() * 1000.0;
        if let Some((image, rendered_in)) = newest {
            let latency = ctx.cumulative_frame_nr().saturating_sub(rendered_in);
            round_trip.latency_frames += latency;
            round_trip.max_latency_frames = round_trip.max_latency_frames.max(latency);
            let uploading = Instant::now();
            let size = [image.width() as usize, image.height() as usize];
            let filter = match filter_for([image.width(), image.height()], full) {
                wgpu::FilterMode::Nearest => egui::TextureOptions::NEAREST,
                wgpu::FilterMode::Linear => egui::TextureOptions::LINEAR,
            };
            let frame = egui::ColorImage::from_rgba_unmultiplied(size, image.as_raw());
            match texture {
                Some(texture) => texture.set(frame, filter),
                None => *texture = Some(ctx.load_texture("viewport", frame, filter)),
            }
            round_trip.uploads += 1;
            round_trip.upload_bytes += image.as_raw().len() as u64;
            round_trip.upload_ms += uploading.elapsed().as_secs_f64() * 1000.0;
        }
        if !readbacks.is_empty() {
            ctx.request_repaint_after(std::time::Duration::from_millis(5));
        }
    }
}

impl Drop for ShownFrame {
    fn drop(&mut self) {
        if let ShownBy::Readback { round_trip: r, .. } = &self.0
            && r.uploads > 0
        {
            // What the copies cost, for whoever measures the two paths (RUST_LOG=info).
            let per = |total: f64| total / r.uploads as f64;
            log::info!(
                "viewport round trip (readback): {} copies back, {} uploads of {:.2} MB each, \
                 copy {:.2} ms and upload {:.2} ms each on the UI thread, {:.2} frames from \
                 render to egui on average (at most {})",
                r.readbacks,
                r.uploads,
                per(r.upload_bytes as f64) / 1e6,
                per(r.copy_ms),
                per(r.upload_ms),
                per(r.latency_frames as f64),
                r.max_latency_frames
            );
        }
        // A native registration is eframe's renderer's entry, not ours to keep past the viewport.
        if let ShownBy::Native {
            renderer,
            registered: Some(r),
            ..
        } = &self.0
        {
            renderer.write().free_texture(&r.id);
        }
    }
}
