//! The viewport's two paths to the screen (`src/app/viewport_path.rs`,
//! `src/app/shown_frame.rs`): Readback (a device of its own, each frame copied back and
//! uploaded) and Native (eframe's device, the target registered with `egui_wgpu`). Both run here on lavapipe, each forced
//! whatever the adapter would choose: the same scene shows the same pixels on screen, Native
//! makes no copy and no upload during a drag and shows a change in the frame of its input,
//! Readback within a bounded number of frames, and a fault of eframe's device on the native path
//! moves the viewport to a device of its own.

use std::time::{Duration, Instant};

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use specular_lab::app::{SpecularApp, ViewportPath};

use crate::common;

/// The window of the measurements (issue 24), in points.
const WINDOW: egui::Vec2 = egui::vec2(1400.0, 820.0);

/// The viewport's area of what the harness paints (its frame through egui's renderer).
fn viewport_on_screen(harness: &mut Harness<'_, SpecularApp>) -> image::RgbaImage {
    let rect = harness.state().viewport().expect("a viewport").rect();
    let ppp = harness.ctx.pixels_per_point();
    let shown = harness.render().expect("render");
    let [x, y] = [rect.min.x, rect.min.y].map(|v| (v * ppp).round() as u32);
    let [w, h] = [rect.width(), rect.height()].map(|v| (v * ppp).round() as u32);
    image::imageops::crop_imm(&shown, x, y, w, h).to_image()
}

/// Steps (a few milliseconds apart, as frames come) until no frame is on its way and the screen
/// stays the same for two frames; what it shows then.
fn settled_screen(harness: &mut Harness<'_, SpecularApp>) -> image::RgbaImage {
    let mut last = viewport_on_screen(harness);
    let mut same = 0;
    for _ in 0..100 {
        std::thread::sleep(Duration::from_millis(10));
        harness.step();
        let now = viewport_on_screen(harness);
        same = if now == last { same + 1 } else { 0 };
        last = now;
        if same >= 2 {
            return last;
        }
    }
    panic!("the viewport never settled");
}

#[test]
fn both_paths_show_the_same_scene_with_the_same_pixels_on_screen() {
    let mut shown = ViewportPath::ALL.map(|path| {
        let mut harness = common::app_harness_on_path(WINDOW, path);
        harness.run();
        assert_eq!(harness.state().viewport().expect("a viewport").path(), path);
        settled_screen(&mut harness)
    });
    let [readback, native] = &mut shown;
    assert_eq!(readback.dimensions(), native.dimensions());
    // The same renderer on the same adapter writes the same bytes into either target, and egui
    // paints an Rgba8Unorm texture's bytes as gamma-encoded colour whether it uploaded them or
    // was handed the texture: the only room left is egui's own sampling and dithering, which are
    // the same for both. So the pixels must agree exactly but for rounding (1 in 255); measured
    // on lavapipe: 0.
    let worst = common::max_channel_difference(readback, native);
    eprintln!(
        "viewport on screen, {}×{} px: the paths differ by up to {worst}",
        native.width(),
        native.height()
    );
    assert!(worst <= 1, "the paths differ by up to {worst} in a channel");
    // And it is the floor, not an empty view: the image has light and shade.
    let brightness = common::floor_brightness(native);
    let (lo, hi) = (
        brightness.iter().min().copied().unwrap_or(0),
        brightness.iter().max().copied().unwrap_or(0),
    );
    assert!(hi > lo + 100, "a lit floor: brightness {lo}..{hi}");
}

/// Presses the light x slider (the drag's start, its preview size chosen) once the app has
/// settled; the slider's rectangle.
fn press_light_x(harness: &mut Harness<'_, SpecularApp>) -> egui::Rect {
    harness.run();
    settled_screen(harness);
    let slider = harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "light x")
        .rect();
    harness.drag_at(slider.center());
    harness.step();
    slider
}

/// What one path did over a drag of the light x slider.
struct DragFigures {
    frames: usize,
    renders: u64,
    round_trip: specular_lab::app::RoundTrip,
    frame_ms: f64,
    sizes: Vec<[u32; 2]>,
}

/// Drags the light x slider over `moves` frames (each one step and one paint), after a press
/// and a settle; the figures of the moves alone.
fn drag_light_x(harness: &mut Harness<'_, SpecularApp>, moves: usize) -> DragFigures {
    let slider = press_light_x(harness);
    settled_screen(harness);
    let before = harness.state().viewport().expect("a viewport");
    let (renders, round_trip) = (before.render_count(), before.round_trip());
    let mut sizes = Vec::new();
    let started = Instant::now();
    for i in 1..=moves {
        let dx = 60.0 * (i as f32 / moves as f32);
        harness.hover_at(slider.center() + egui::vec2(dx, 0.0));
        harness.step();
        harness.render().expect("render");
        sizes.push(harness.state().viewport().expect("a viewport").size());
    }
    let frame_ms = started.elapsed().as_secs_f64() * 1000.0 / moves as f64;
    let after = harness.state().viewport().expect("a viewport");
    let now = after.round_trip();
    let figures = DragFigures {
        frames: moves,
        renders: after.render_count() - renders,
        round_trip: now.since(&round_trip),
        frame_ms,
        sizes,
    };
    harness.drop_at(slider.center() + egui::vec2(60.0, 0.0));
    harness.run();
    figures
}

#[test]
fn a_drag_on_the_native_path_copies_nothing_back_and_uploads_nothing_and_readback_does_both() {
    let moves = 12;
    for path in ViewportPath::ALL {
        let mut harness = common::app_harness_on_path(WINDOW, path);
        let figures = drag_light_x(&mut harness, moves);
        let trip = figures.round_trip;
        eprintln!(
            "{}: {} drag frames, {} renders, {:.1} ms a frame (step + paint); readbacks {}, \
             uploads {} ({:.2} MB a frame), copy {:.2} ms a frame, upload {:.2} ms a frame, \
             {} frames from render to egui in all (at most {}); target size {:?}",
            path.name(),
            figures.frames,
            figures.renders,
            figures.frame_ms,
            trip.readbacks,
            trip.uploads,
            trip.upload_bytes as f64 / 1e6 / moves as f64,
            trip.copy_ms / moves as f64,
            trip.upload_ms / moves as f64,
            trip.latency_frames,
            trip.max_latency_frames,
            figures.sizes.first()
        );
        // Every move changes light x; a frame renders it unless two renders are still out (then
        // the newest scene renders once one is done).
        assert!(figures.renders >= 1, "{}: the drag rendered", path.name());
        match path {
            ViewportPath::Native => {
                assert_eq!(trip.readbacks, 0, "native: no copy back");
                assert_eq!(trip.uploads, 0, "native: no texture upload");
                assert_eq!(trip.upload_bytes, 0);
            }
            ViewportPath::Readback => {
                // One copy per render; the uploads are the copies that came back (a drag's
                // frames may overtake one another, and only the newest is uploaded).
                assert_eq!(trip.readbacks, figures.renders);
                assert!(trip.uploads >= 1 && trip.uploads <= trip.readbacks);
                // Each upload is the target's 4 bytes a pixel (the size is held all drag long).
                let [w, h] = figures.sizes[0];
                assert!(figures.sizes.iter().all(|s| *s == [w, h]));
                assert_eq!(trip.upload_bytes, trip.uploads * 4 * u64::from(w * h));
            }
        }
    }
}

/// Frames from a change of the light (one pointer move of a slider drag, with the drag's
/// preview size already held) to the first frame whose paint shows the new image, and whether
/// that image is the one the app settles on (the new scene's frame, not another).
fn frames_to_screen(path: ViewportPath) -> (usize, bool) {
    let mut harness = common::app_harness_on_path(WINDOW, path);
    let slider = press_light_x(&mut harness);
    let before = settled_screen(&mut harness);
    let x_before = harness.state().scene.light.position.x;
    harness.hover_at(slider.center() + egui::vec2(40.0, 0.0));
    // Frame 0 is the input's own: the slider moves the light in it.
    harness.step();
    assert!(
        (harness.state().scene.light.position.x - x_before).abs() > 1e-3,
        "the move"
    );
    let mut frames = 0;
    let mut first = viewport_on_screen(&mut harness);
    while first == before {
        assert!(frames < 100, "{}: the change never showed", path.name());
        // Frames as they come when the app asks for one a few milliseconds on.
        std::thread::sleep(Duration::from_millis(5));
        harness.step();
        frames += 1;
        first = viewport_on_screen(&mut harness);
    }
    let settled = settled_screen(&mut harness);
    harness.drop_at(slider.center() + egui::vec2(40.0, 0.0));
    harness.run();
    (frames, first == settled)
}

#[test]
fn native_shows_a_change_in_the_frame_of_its_input_and_readback_within_a_few_frames() {
    let (native, native_final) = frames_to_screen(ViewportPath::Native);
    let (readback, readback_final) = frames_to_screen(ViewportPath::Readback);
    eprintln!("frames from input to screen: native {native}, readback {readback}");
    assert_eq!(native, 0, "native: the input's own frame shows it");
    assert!(native_final, "native: the frame shown is the new scene's");
    assert!(
        readback_final,
        "readback: the frame shown is the new scene's"
    );
    // Measured on lavapipe (test build, 2 cores, 1400×820, a preview-sized target): 0 or 1
    // frame, about half each over eight runs: 1 when the copy is taken on the next frame, 0 when
    // lavapipe had it back already by the poll that ends the render's own frame. The bound
    // leaves room for a loaded machine, where the copy may miss a frame or two; more than 5
    // would mean frames pile up behind the copies.
    assert!(
        readback <= 5,
        "readback: {readback} frames from input to screen"
    );
}

#[test]
fn a_fault_of_eframes_device_moves_a_native_viewport_to_a_device_of_its_own() {
    let mut harness = common::app_harness_on_path(WINDOW, ViewportPath::Native);
    harness.run();
    let eframes_device = common::viewport_device(&harness);
    let scene = harness.state().scene.clone();
    // A validation error on eframe's device (it survives one; a lost device it would not).
    // MAP_READ may only go with COPY_DST: wgpu refuses this buffer.
    let _ = eframes_device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("test fault"),
        size: 4,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::STORAGE,
        mapped_at_creation: false,
    });
    let mut message = None;
    for _ in 0..100 {
        harness.step();
        message = harness.state().message.clone();
        if message.is_some() {
            break;
        }
    }
    let message = message.expect("a message after the fault");
    assert!(
        message.ends_with("the viewport restarted on a new GPU device; the scene is kept"),
        "{message}"
    );
    harness.run();
    let viewport = harness.state().viewport().expect("a new viewport");
    assert_eq!(viewport.path(), ViewportPath::Readback);
    assert!(
        viewport.gpu().device != eframes_device,
        "a device of its own"
    );
    assert_eq!(harness.state().scene, scene);
    // The window goes on painting, the new viewport's frames in it.
    let screen = settled_screen(&mut harness);
    let expected = harness
        .state_mut()
        .viewport_mut()
        .expect("a viewport")
        .read_image()
        .expect("the new device's frame");
    let worst = below_the_label_difference(&screen, &expected);
    assert!(worst <= 1, "the screen differs by up to {worst}");
}

/// The largest channel difference of two images of one size below the model label's rows (the
/// top 32 px, drawn over the frame): the rest of the viewport on screen is the frame's bytes.
fn below_the_label_difference(screen: &image::RgbaImage, frame: &image::RgbaImage) -> u8 {
    assert_eq!(screen.dimensions(), frame.dimensions());
    let (w, h) = frame.dimensions();
    let below =
        |image: &image::RgbaImage| image::imageops::crop_imm(image, 0, 32, w, h - 32).to_image();
    common::max_channel_difference(&below(screen), &below(frame))
}

#[test]
fn after_a_resize_either_path_shows_the_frame_of_the_new_size() {
    for path in ViewportPath::ALL {
        let mut harness = common::app_harness_on_path(WINDOW, path);
        harness.run();
        settled_screen(&mut harness);
        let first = harness.state().viewport().expect("a viewport").size();
        // A new size is a new target: the native path registers it again with egui.
        harness.set_size(egui::vec2(1200.0, 700.0));
        harness.run();
        let screen = settled_screen(&mut harness);
        let viewport = harness.state_mut().viewport_mut().expect("a viewport");
        let size = viewport.size();
        assert_ne!(size, first, "{}: the view changed size", path.name());
        let frame = viewport.read_image().expect("the last frame");
        assert_eq!(
            [screen.width(), screen.height()],
            size,
            "{}: the whole view",
            path.name()
        );
        let worst = below_the_label_difference(&screen, &frame);
        assert!(
            worst <= 1,
            "{}: the screen differs from the new frame by up to {worst}",
            path.name()
        );
    }
}
