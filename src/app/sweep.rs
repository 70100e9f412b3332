//! A scripted shininess sweep in a real window: the interactive-frame-rate benchmark. `bench`
//! starts the app with `SPECULAR_LAB_SHININESS_SWEEP=<seconds>`; each frame moves the exponent
//! as a slider drag would (1 to 10 000 and back, once a second, on a log scale), and at the end
//! the app prints frames per second, viewport renders per second and the viewport's GPU time,
//! then closes.

use std::time::Instant;

use eframe::egui;

use super::Viewport;
use crate::gpu::timing::FrameStats;
use crate::scene::Scene;

/// The environment variable that starts a sweep, in seconds.
pub const SWEEP_VAR: &str = "SPECULAR_LAB_SHININESS_SWEEP";

/// A sweep in progress.
pub struct ShininessSweep {
    seconds: f64,
    start: Option<(Instant, u64)>,
    frames: u64,
    // The figures are printed and the window is closing.
    reported: bool,
    gpu_ms: Vec<f64>,
    ui_ms: Vec<f64>,
    frame_ms: Vec<f64>,
    last_frame: Option<Instant>,
}

impl ShininessSweep {
    /// The sweep `SPECULAR_LAB_SHININESS_SWEEP` asks for, if any.
    #[must_use]
    pub fn from_env() -> Option<Self> {
        let seconds: f64 = std::env::var(SWEEP_VAR).ok()?.trim().parse().ok()?;
        (seconds > 0.0 && seconds.is_finite()).then(|| Self {
            seconds,
            start: None,
            frames: 0,
            reported: false,
            gpu_ms: Vec::new(),
            ui_ms: Vec::new(),
            frame_ms: Vec::new(),
            last_frame: None,
        })
    }

    /// Moves the exponent for this frame, once the viewport has rendered its first frame;
    /// prints the figures and closes the window when the time is up. `ui_ms`: the CPU time of
    /// the previous UI frame.
    pub fn step(
        &mut self,
        ctx: &egui::Context,
        scene: &mut Scene,
        viewport: Option<&Viewport>,
        ui_ms: f64,
    ) {
        let Some(viewport) = viewport.filter(|v| v.render_count() > 0) else {
            ctx.request_repaint();
            return;
        };
        let (start, renders_at_start) = *self
            .start
            .get_or_insert_with(|| (Instant::now(), viewport.render_count()));
        let t = start.elapsed().as_secs_f64();
        if self.reported {
            return;
        }
        if t >= self.seconds {
            let renders = viewport.render_count() - renders_at_start;
            let gpu = FrameStats::from_samples(&mut self.gpu_ms);
            let ui = FrameStats::from_samples(&mut self.ui_ms);
            let frame = FrameStats::from_samples(&mut self.frame_ms);
            let size = ctx.content_rect().size();
            println!(
                "sweep: {} frames in {t:.2} s = {:.1} fps; {renders} viewport renders = {:.1} \
                 per s; frame interval median {:.1} ms, of it UI CPU median {:.1} ms; viewport \
                 {} median {:.2} ms; window {:.0}×{:.0} points, viewport {}×{} px",
                self.frames,
                self.frames as f64 / t,
                renders as f64 / t,
                frame.median_ms,
                ui.median_ms,
                viewport.timing_method().name(),
                gpu.median_ms,
                size.x,
                size.y,
                viewport.size()[0],
                viewport.size()[1],
            );
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            self.reported = true;
            return;
        }
        // A triangle wave on log10(n) from 0 to 4, one period a second.
        let phase = (t % 1.0) * 2.0;
        let decades = 4.0 * if phase < 1.0 { phase } else { 2.0 - phase };
        *scene.material.shininess_mut(scene.model) = 10f64.powf(decades) as f32;
        self.frames += 1;
        self.gpu_ms.extend(viewport.last_render_ms());
        self.ui_ms.push(ui_ms);
        let now = Instant::now();
        if let Some(last) = self.last_frame.replace(now) {
            self.frame_ms.push((now - last).as_secs_f64() * 1000.0);
        }
        ctx.request_repaint();
    }
}
