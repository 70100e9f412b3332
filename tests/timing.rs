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

/// Batches: N identical passes timed as one and divided give about one pass's time, and much
/// less than N of them: the division is done.
#[test]
fn a_batch_of_passes_is_divided_into_one_pass_time() {
    let gpu = gpu();
    let target = RenderTarget::new(&gpu.device, 512, 512);
    let fill = FillPass::new(gpu);
    let mut record = |encoder: &mut wgpu::CommandEncoder,
                      ts: Option<wgpu::RenderPassTimestampWrites<'_>>| {
        fill.record(encoder, &target, ts);
    };
    let single = time_passes_batched(gpu, 2, 9, 1, &mut record);
    let batched = time_passes_batched(gpu, 2, 9, 8, &mut record);
    assert_eq!(batched.batch, 8);
    let (one, per_pass) = (
        single.gpu.expect("timestamps").median_ms,
        batched.gpu.expect("timestamps").median_ms,
    );
    // Software rasterizer timings wander by tens of per cent between runs; a missing division
    // would read 8× and a double one 1/8×.
    assert!(
        per_pass > one / 3.0 && per_pass < one * 3.0,
        "one pass {one} ms, batched per pass {per_pass} ms"
    );
}
