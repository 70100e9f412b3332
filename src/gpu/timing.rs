//! GPU time: timestamp queries around render passes (through `wgpu-profiler`), with the wall
//! clock around submit and wait beside them, and the wall clock alone where an adapter has no
//! timestamp queries.
//!
//! Two users: benchmarks and the report time frames one after another and wait for each
//! ([`time_passes`]); the app's viewport never waits and collects its frame's time a frame or
//! two later ([`PassTimer::poll`]).

use std::time::Instant;

use wgpu_profiler::{GpuProfiler, GpuProfilerQuery, GpuProfilerSettings};

use super::GpuContext;

/// Median and spread of a set of frame times, in milliseconds.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct FrameStats {
    /// Median.
    pub median_ms: f64,
    /// Lower quartile (linear interpolation between order statistics).
    pub q1_ms: f64,
    /// Upper quartile.
    pub q3_ms: f64,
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
        Self {
            median_ms: quantile(samples, 0.5),
            q1_ms: quantile(samples, 0.25),
            q3_ms: quantile(samples, 0.75),
            min_ms: samples[0],
            max_ms: samples[n - 1],
            frames: n,
        }
    }
}

/// The `q` quantile of sorted, non-empty `samples`, interpolating linearly between the order
/// statistics at positions `q (n - 1)` (so the median of an even count is the mean of the middle
/// two).
#[must_use]
pub fn quantile(samples: &[f64], q: f64) -> f64 {
    let position = q * (samples.len() - 1) as f64;
    let below = position.floor() as usize;
    let above = (below + 1).min(samples.len() - 1);
    let t = position - below as f64;
    samples[below] + t * (samples[above] - samples[below])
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

/// How a frame time was measured. Every printed time names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum TimingMethod {
    /// Timestamp queries written by the GPU at the start and end of the pass.
    GpuTimestamps,
    /// The adapter has no timestamp queries: the wall clock around submit and wait.
    WallClock,
}

impl TimingMethod {
    /// The method a device offers.
    #[must_use]
    pub fn of(gpu: &GpuContext) -> Self {
        Self::when(
            gpu.device
                .features()
                .contains(wgpu::Features::TIMESTAMP_QUERY),
        )
    }

    /// Timestamps where they were taken, else the wall clock.
    #[must_use]
    pub fn when(timestamps: bool) -> Self {
        if timestamps {
            Self::GpuTimestamps
        } else {
            Self::WallClock
        }
    }

    /// A short name, for tables and CSV columns.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::GpuTimestamps => "GPU timestamps",
            Self::WallClock => "wall clock",
        }
    }

    /// One line saying what the figures mean, for output headers and tooltips.
    #[must_use]
    pub fn description(self) -> &'static str {
        match self {
            Self::GpuTimestamps => {
                "GPU time from timestamp queries at the start and end of the render pass; the \
                 wall clock around submit and wait stands beside it"
            }
            Self::WallClock => {
                "wall clock from submit to the GPU finishing: this adapter has no timestamp \
                 queries, so the figure includes submission and wake-up overhead"
            }
        }
    }
}

/// Frame times of one case: the GPU's own (where the adapter has timestamps) and the wall clock.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct FrameTimes {
    /// GPU time per pass from timestamp queries; None without them.
    pub gpu: Option<FrameStats>,
    /// Wall clock per pass, submit to GPU idle.
    pub wall: FrameStats,
    /// Identical passes timed together and divided (1: each pass timed alone).
    pub batch: u32,
}

impl FrameTimes {
    /// The figure comparisons use: GPU time where there is one, else the wall clock.
    #[must_use]
    pub fn best(&self) -> FrameStats {
        self.gpu.unwrap_or(self.wall)
    }

    /// How [`Self::best`] was measured.
    #[must_use]
    pub fn method(&self) -> TimingMethod {
        TimingMethod::when(self.gpu.is_some())
    }
}

impl std::fmt::Display for FrameTimes {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some(gpu) = &self.gpu {
            write!(
                f,
                "GPU {gpu}; wall clock median {:.3} ms",
                self.wall.median_ms
            )?;
        } else {
            write!(f, "wall clock {}", self.wall)?;
        }
        if self.batch > 1 {
            write!(f, " [batches of {} passes, divided]", self.batch)?;
        }
        Ok(())
    }
}

/// Timestamp queries around render passes, read back without blocking.
pub struct PassTimer {
    profiler: Option<GpuProfiler>,
    // Frames submitted whose times have not come back yet.
    pending: usize,
}

impl PassTimer {
    /// A timer on `gpu`'s device; it measures nothing (and costs nothing) where the device has
    /// no timestamp queries.
    #[must_use]
    pub fn new(gpu: &GpuContext) -> Self {
        let settings = GpuProfilerSettings {
            enable_timer_queries: TimingMethod::of(gpu) == TimingMethod::GpuTimestamps,
            enable_debug_groups: false,
            max_num_pending_frames: 4,
        };
        let profiler = match GpuProfiler::new(&gpu.device, settings) {
            Ok(p) => Some(p),
            Err(e) => {
                log::warn!("GPU timestamps unavailable: {e}");
                None
            }
        };
        Self {
            profiler: profiler.filter(|p| p.settings().enable_timer_queries),
            pending: 0,
        }
    }

    /// Whether this timer writes timestamps.
    #[must_use]
    pub fn enabled(&self) -> bool {
        self.profiler.is_some()
    }

    /// How the frames this timer times are measured: by it, or by the wall clock without it.
    #[must_use]
    pub fn method(&self) -> TimingMethod {
        TimingMethod::when(self.enabled())
    }

    /// Reserves a timestamp pair for one pass, or a run of passes (see [`pass_writes`]).
    pub fn begin(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        label: &str,
    ) -> Option<GpuProfilerQuery> {
        self.profiler
            .as_ref()
            .map(|p| p.begin_pass_query(label, encoder))
    }

    /// Closes `query`, resolves the frame's queries into `encoder` (call before finishing it).
    pub fn end(&mut self, encoder: &mut wgpu::CommandEncoder, query: Option<GpuProfilerQuery>) {
        if let (Some(p), Some(q)) = (self.profiler.as_mut(), query) {
            p.end_query(encoder, q);
            p.resolve_queries(encoder);
        }
    }

    /// Marks the frame submitted: its results are mapped for reading, without waiting.
    pub fn submitted(&mut self) {
        if let Some(p) = self.profiler.as_mut() {
            match p.end_frame() {
                Ok(()) => self.pending += 1,
                Err(e) => log::warn!("GPU timestamps of a frame lost: {e}"),
            }
        }
    }

    /// Whether a submitted frame's time has yet to come back.
    #[must_use]
    pub fn pending(&self) -> bool {
        self.pending > 0
    }

    /// The GPU time (ms) of the oldest finished frame, if one has finished; never blocks.
    /// Results arrive once the device has been polled since the frame finished (a wait, or the
    /// caller's non-blocking `poll`): that poll is the caller's, once per frame, not one per call.
    pub fn poll(&mut self, gpu: &GpuContext) -> Option<f64> {
        let profiler = self.profiler.as_mut()?;
        if self.pending == 0 {
            return None;
        }
        let results = profiler.process_finished_frame(gpu.queue.get_timestamp_period())?;
        self.pending -= 1;
        let seconds: f64 = results
            .iter()
            .filter_map(|r| r.time.as_ref().map(|t| t.end - t.start))
            .sum();
        Some(seconds * 1000.0)
    }
}

/// The timestamp writes of pass `index` of `count` passes timed as one: the first writes the
/// start, the last the end.
#[must_use]
pub fn pass_writes(
    query: Option<&GpuProfilerQuery>,
    index: u32,
    count: u32,
) -> Option<wgpu::RenderPassTimestampWrites<'_>> {
    let writes = query?.render_pass_timestamp_writes()?;
    let first = index == 0;
    let last = index + 1 == count;
    (first || last).then_some(wgpu::RenderPassTimestampWrites {
        query_set: writes.query_set,
        beginning_of_pass_write_index: writes.beginning_of_pass_write_index.filter(|_| first),
        end_of_pass_write_index: writes.end_of_pass_write_index.filter(|_| last),
    })
}

/// Shortest GPU time worth timing alone, in timestamp periods: shorter passes are batched.
const MIN_PERIODS: f64 = 100.0;
/// The most identical passes one batch holds.
const MAX_BATCH: u32 = 256;

/// Times `frames` frames of `record_pass` (which records one render pass with the timestamp
/// writes it is given) after `warmup` untimed ones, waiting for the GPU after each. Where a
/// pass is shorter than 100 timestamp periods, each frame is a batch of identical passes
/// timed together and divided ([`FrameTimes::batch`] says how many).
pub fn time_passes(
    gpu: &GpuContext,
    warmup: usize,
    frames: usize,
    record_pass: impl FnMut(&mut wgpu::CommandEncoder, Option<wgpu::RenderPassTimestampWrites<'_>>),
) -> FrameTimes {
    sample_passes(gpu, warmup, frames, record_pass).stats()
}

/// The raw frame times of one case, before they are summarised: what the report pools over its
/// interleaved rounds.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrameSamples {
    /// GPU time per pass, one per frame; None without timestamp queries, or when a frame's
    /// timestamps did not come back (a partial set would be a biased sample).
    pub gpu: Option<Vec<f64>>,
    /// Wall clock per pass, one per frame.
    pub wall: Vec<f64>,
    /// Identical passes timed together and divided.
    pub batch: u32,
}

impl FrameSamples {
    /// The samples summarised.
    #[must_use]
    pub fn stats(&self) -> FrameTimes {
        FrameTimes {
            gpu: self
                .gpu
                .clone()
                .map(|mut gpu| FrameStats::from_samples(&mut gpu)),
            wall: FrameStats::from_samples(&mut self.wall.clone()),
            batch: self.batch,
        }
    }

    /// The samples of the method comparisons use: GPU time where every frame has one, else the
    /// wall clock.
    #[must_use]
    pub fn best(&self) -> &[f64] {
        self.gpu.as_deref().unwrap_or(&self.wall)
    }
}

/// [`time_passes`] without the summary: the frame times themselves.
pub fn sample_passes(
    gpu: &GpuContext,
    warmup: usize,
    frames: usize,
    mut record_pass: impl FnMut(&mut wgpu::CommandEncoder, Option<wgpu::RenderPassTimestampWrites<'_>>),
) -> FrameSamples {
    if frames == 0 {
        return FrameSamples {
            gpu: None,
            wall: Vec::new(),
            batch: 1,
        };
    }
    let probe = sample_passes_batched(gpu, 0, warmup.max(1), 1, &mut record_pass).stats();
    // The batch that lifts one frame above the timestamp resolution.
    let period_ms = f64::from(gpu.queue.get_timestamp_period()) * 1e-6;
    let batch = match probe.gpu {
        Some(stats) if stats.min_ms < MIN_PERIODS * period_ms => {
            ((MIN_PERIODS * period_ms / stats.min_ms.max(period_ms)).ceil() as u32)
                .clamp(2, MAX_BATCH)
        }
        _ => 1,
    };
    sample_passes_batched(gpu, 0, frames, batch, &mut record_pass)
}

/// Times `frames` frames of `batch` identical passes each (timed together and divided), after
/// `warmup` untimed frames, waiting for the GPU after each frame.
pub fn time_passes_batched(
    gpu: &GpuContext,
    warmup: usize,
    frames: usize,
    batch: u32,
    record_pass: &mut impl FnMut(&mut wgpu::CommandEncoder, Option<wgpu::RenderPassTimestampWrites<'_>>),
) -> FrameTimes {
    sample_passes_batched(gpu, warmup, frames, batch, record_pass).stats()
}

/// [`time_passes_batched`] without the summary.
fn sample_passes_batched(
    gpu: &GpuContext,
    warmup: usize,
    frames: usize,
    batch: u32,
    record_pass: &mut impl FnMut(&mut wgpu::CommandEncoder, Option<wgpu::RenderPassTimestampWrites<'_>>),
) -> FrameSamples {
    let batch = batch.max(1);
    let mut timer = PassTimer::new(gpu);
    let mut gpu_ms = Vec::with_capacity(frames);
    let mut wall_ms = Vec::with_capacity(frames);
    for frame in 0..warmup + frames {
        let start = Instant::now();
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("timed frame"),
            });
        let query = timer.begin(&mut encoder, "timed passes");
        for i in 0..batch {
            record_pass(&mut encoder, pass_writes(query.as_ref(), i, batch));
        }
        timer.end(&mut encoder, query);
        gpu.queue.submit([encoder.finish()]);
        timer.submitted();
        gpu.wait_idle();
        let wall = start.elapsed().as_secs_f64() * 1000.0 / f64::from(batch);
        let time = timer.poll(gpu).map(|ms| ms / f64::from(batch));
        if frame >= warmup {
            wall_ms.push(wall);
            gpu_ms.extend(time);
        }
    }
    // Every frame must have come back for the GPU figure to stand: a partial set would be a
    // biased sample.
    let gpu = (timer.enabled() && frames > 0 && gpu_ms.len() == frames).then_some(gpu_ms);
    FrameSamples {
        gpu,
        wall: wall_ms,
        batch,
    }
}

#[cfg(test)]
mod tests {
    use super::FrameStats;

    #[test]
    fn quartiles_interpolate_between_order_statistics() {
        let odd = FrameStats::from_samples(&mut [9.0, 1.0, 5.0, 3.0, 7.0, 2.0, 8.0, 4.0, 6.0]);
        assert_eq!((odd.q1_ms, odd.median_ms, odd.q3_ms), (3.0, 5.0, 7.0));
        assert_eq!((odd.min_ms, odd.max_ms, odd.frames), (1.0, 9.0, 9));
        let even = FrameStats::from_samples(&mut [4.0, 1.0, 3.0, 2.0]);
        assert_eq!((even.q1_ms, even.median_ms, even.q3_ms), (1.75, 2.5, 3.25));
        // One stalled frame moves a quartile by at most one order statistic.
        let stalled =
            FrameStats::from_samples(&mut [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 1405.0]);
        assert_eq!((stalled.q1_ms, stalled.q3_ms), (3.0, 7.0));
        let one = FrameStats::from_samples(&mut [2.0]);
        assert_eq!((one.q1_ms, one.median_ms, one.q3_ms), (2.0, 2.0, 2.0));
    }
}
