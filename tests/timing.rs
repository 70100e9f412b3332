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

/// Batches: N identical passes timed as one and divided by N on both clocks, the timestamps'
/// and the wall clock's: per pass, the GPU time is most of the wall clock and never more (not
/// twice or half of it: dividing by batch/2 or 2·batch), and about one lone pass's time (not
/// eight: no division).
#[test]
fn a_batch_of_passes_is_divided_into_one_pass_time() {
    let gpu = gpu();
    // A large fill: a frame's submit-and-wait overhead is small beside its passes.
    let target = RenderTarget::new(&gpu.device, 1024, 1024);
    let fill = FillPass::new(gpu);
    let mut record = |encoder: &mut wgpu::CommandEncoder,
                      ts: Option<wgpu::RenderPassTimestampWrites<'_>>| {
        fill.record(encoder, &target, ts);
    };
    // Rounds of a lone pass and a batch of eight in turns. The rasterizer shares the machine's
    // cores with whatever else runs (the other tests, a build): that only ever adds time, so
    // each figure below is the least disturbed round's, and rounds go on (up to ten) until
    // one undisturbed enough has been seen. More rounds only lower a least figure; a missing
    // or wrong division stays 2× to 8× off however many rounds run.
    let (mut one, mut per_pass, mut clocks) = (f64::INFINITY, f64::INFINITY, 0.0_f64);
    for _ in 0..10 {
        let single = time_passes_batched(gpu, 2, 9, 1, &mut record);
        let batched = time_passes_batched(gpu, 2, 9, 8, &mut record);
        assert_eq!(batched.batch, 8);
        let batched_gpu = batched.gpu.expect("timestamps").median_ms;
        one = one.min(single.gpu.expect("timestamps").median_ms);
        per_pass = per_pass.min(batched_gpu);
        clocks = clocks.max(batched_gpu / batched.wall.median_ms);
        if clocks > 0.6 && per_pass < one * 3.0 {
            break;
        }
    }
    eprintln!(
        "one pass {one} ms, batched per pass {per_pass} ms, GPU / wall clock per batched pass \
         {clocks:.3}"
    );
    // The same frames on two clocks: their GPU interval lies inside their submit-to-idle
    // interval (5 % for the clocks' rounding), and a frame of eight 1024² fills spends most of
    // it in the passes (0.95 on an idle machine; a busy one adds a wake-up delay after the
    // GPU is done, which the least disturbed of three rounds keeps small). Dividing the GPU
    // time by batch/2 reads at least twice the best ratio, by 2·batch at most 0.53: 0.6 to 1.05
    // holds the method and refuses both.
    assert!(
        clocks > 0.6 && clocks <= 1.05,
        "GPU time / wall clock of a batched pass: {clocks}"
    );
    // Across batch sizes: under load a lone pass's frames carry the scheduler's delays
    // undivided (measured 6.5 ms against 2.6 ms batched in a full parallel test run, and on CI once a
    // batched 6.9 against a lone 1.8 over three rounds; 1.9 against
    // 1.8 idle), so the two agree only to a few times; a missing division reads 8×.
    assert!(
        per_pass < one * 3.0,
        "one pass {one} ms, batched per pass {per_pass} ms"
    );
}
