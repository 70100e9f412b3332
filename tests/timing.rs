//! GPU timing: timestamp queries on CI's software rasterizer, against the wall clock.

use crate::common::gpu;
use specular_lab::gpu::fill::FillPass;
use specular_lab::gpu::floor::builtin_sides;
use specular_lab::gpu::timing::{TimingMethod, time_passes, time_passes_batched};
use specular_lab::gpu::{FloorRenderer, RenderTarget};
use specular_lab::scene::Scene;

/// lavapipe has timestamp queries: a frame's GPU time comes from them, is positive, and is never
/// more than the wall clock around the same submit and wait (which adds the overhead).
#[test]
fn a_floor_frame_is_timed_by_timestamps_within_its_wall_clock() {
    let gpu = gpu();
    assert_eq!(TimingMethod::of(gpu), TimingMethod::GpuTimestamps);
    let scene = Scene {
        show_light_marker: false,
        ..Scene::default()
    };
    let target = RenderTarget::new(&gpu.device, 320, 240);
    let mut renderer = FloorRenderer::new(gpu);
    renderer
        .render(gpu, &scene, builtin_sides(&scene), &target, None)
        .expect("render");
    let times = time_passes(gpu, 2, 12, |encoder, timestamps| {
        renderer.record(encoder, &scene, &target, timestamps);
    });
    let gpu_stats = times.gpu.expect("timestamps on lavapipe");
    assert_eq!(gpu_stats.frames, 12);
    assert_eq!(times.wall.frames, 12);
    assert!(gpu_stats.median_ms > 0.0, "{times}");
    // Each GPU interval lies inside its own submit-to-idle interval.
    assert!(gpu_stats.min_ms <= times.wall.max_ms, "{times}");
    assert!(
        gpu_stats.median_ms <= times.wall.median_ms * 1.05,
        "{times}"
    );
    // A frame of milliseconds is far above the timestamp period: no batching needed.
    assert_eq!(times.batch, 1, "{times}");
    assert!(times.to_string().starts_with("GPU median"), "{times}");
}

/// Batches: N identical passes timed as one and divided give one pass's time (within 1.5×, not
/// 2× or 8×), and a lone pass's time is most of its frame's wall clock: the division is by N.
#[test]
fn a_batch_of_passes_is_divided_into_one_pass_time() {
    let gpu = gpu();
    // A large fill: its frame's submit-and-wait overhead is small beside the pass itself.
    let target = RenderTarget::new(&gpu.device, 1024, 1024);
    let fill = FillPass::new(gpu);
    let mut record = |encoder: &mut wgpu::CommandEncoder,
                      ts: Option<wgpu::RenderPassTimestampWrites<'_>>| {
        fill.record(encoder, &target, ts);
    };
    // The rasterizer shares the machine's cores with whatever else runs (the other tests, a
    // build): that only ever adds time. So the two are timed in turns, five rounds, and each
    // keeps its fastest frame: the least disturbed measurement of the same work.
    let (mut one, mut per_pass, mut wall) = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    for _ in 0..5 {
        let single = time_passes_batched(gpu, 2, 9, 1, &mut record);
        let batched = time_passes_batched(gpu, 2, 9, 8, &mut record);
        assert_eq!(batched.batch, 8);
        one = one.min(single.gpu.expect("timestamps").min_ms);
        wall = wall.min(single.wall.min_ms);
        per_pass = per_pass.min(batched.gpu.expect("timestamps").min_ms);
    }
    eprintln!("one pass {one} ms (wall {wall} ms), batched per pass {per_pass} ms");
    // The same fill on the same target, each at its least disturbed: on an idle or a busy
    // machine these agree within about 10–20 % (a batch saves a little per-pass overhead). A
    // missing division reads 8×, dividing by batch/2 reads 2× and by 2·batch 1/2×; 1.5× either
    // way holds that wander and refuses all three.
    assert!(
        per_pass > one / 1.5 && per_pass < one * 1.5,
        "one pass {one} ms, batched per pass {per_pass} ms"
    );
    // A lone pass is not divided by anything: its GPU time lies inside its own frame's wall
    // clock (5 % for the clocks' rounding) and, the overhead of a submit and a wait being a
    // small part of a 1024² fill (10–20 %), above two thirds of it. A divisor of 2 there
    // (2·batch) reads half the wall clock.
    assert!(
        one > wall / 1.5 && one <= wall * 1.05,
        "one pass {one} ms in a frame of {wall} ms"
    );
}
