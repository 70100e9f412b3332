//! Frame timing: the wall clock around submit and wait, over frames after a warm-up.

use std::time::Instant;

use super::GpuContext;

/// Median and spread of a set of frame times, in milliseconds.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct FrameStats {
    /// Median.
    pub median_ms: f64,
    /// Fastest frame.
    pub min_ms: f64,
    /// Slowest frame.
    pub max_ms: f64,
    /// Frames measured (after the warm-up).
    pub frames: usize,
}

impl FrameStats {
    /// Statistics of `samples` (milliseconds).
    #[must_use]
    pub fn from_samples(samples: &mut [f64]) -> Self {
        if samples.is_empty() {
            return Self::default();
        }
        samples.sort_by(f64::total_cmp);
        let n = samples.len();
        let median = if n % 2 == 1 {
            samples[n / 2]
        } else {
            0.5 * (samples[n / 2 - 1] + samples[n / 2])
        };
        Self {
            median_ms: median,
            min_ms: samples[0],
            max_ms: samples[n - 1],
            frames: n,
        }
    }
}

impl std::fmt::Display for FrameStats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "median {:.3} ms (min {:.3}, max {:.3}, {} frames)",
            self.median_ms, self.min_ms, self.max_ms, self.frames
        )
    }
}

/// How GPU time is measured here, for reports.
pub const TIMING_METHOD: &str = "wall clock around submit and wait (device poll)";

/// Times `frame` (which records and submits one frame) `frames` times after `warmup` untimed
/// runs, waiting for the GPU after each.
pub fn time_frames(
    gpu: &GpuContext,
    warmup: usize,
    frames: usize,
    mut frame: impl FnMut(),
) -> FrameStats {
    for _ in 0..warmup {
        frame();
        gpu.wait_idle();
    }
    let mut samples = Vec::with_capacity(frames);
    for _ in 0..frames {
        let start = Instant::now();
        frame();
        gpu.wait_idle();
        samples.push(start.elapsed().as_secs_f64() * 1000.0);
    }
    FrameStats::from_samples(&mut samples)
}
