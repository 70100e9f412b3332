//! The app driven headless by `egui_kittest` with its wgpu renderer (lavapipe on CI).

use std::time::Duration;

use crate::common;
use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use specular_lab::app::{SpecularApp, ViewportPath};
use specular_lab::gpu::floor::{RenderVariant, builtin_sides};
use specular_lab::gpu::timing::TimingMethod;
use specular_lab::gpu::{FloorRenderer, GpuContext};
use specular_lab::scene::{Scene, ViewMode};
use specular_lab::shading::Model;

fn harness() -> Harness<'static, SpecularApp> {
    common::app_harness(egui::vec2(1280.0, 800.0))
}

fn readback_harness() -> Harness<'static, SpecularApp> {
    common::app_harness_on_path(egui::vec2(1280.0, 800.0), ViewportPath::Readback)
}

fn viewport_image(harness: &mut Harness<'_, SpecularApp>) -> image::RgbaImage {
    harness
        .state_mut()
        .viewport_mut()
        .expect("a viewport")
        .read_image()
        .expect("readback")
}

/// Masks the status line: it shows live timings, so a snapshot holds only what is stable.
fn mask_status(harness: &mut Harness<'_, SpecularApp>) {
    let status = harness.get_by_label_contains("adapter:").rect();
    let full_width = egui::Rect::from_min_max(
        egui::pos2(0.0, status.min.y - 2.0),
        egui::pos2(1280.0, status.max.y + 2.0),
    );
    harness.mask(full_width);
}

#[test]
fn default_state_snapshot() {
    let mut harness = harness();
    harness.run();
    mask_status(&mut harness);
    // The viewport, both plots' titles and the controls are all there.
    harness.get_by_label("Save screenshot");
    harness.get_by_label_contains("Angle α");
    harness.get_by_label_contains("centre line");
    assert!(
        harness
            .state()
            .viewport()
            .is_some_and(|v| v.render_count() >= 1)
    );
    harness.snapshot("app_default");
}

#[test]
fn dragging_the_light_x_slider_changes_the_viewport() {
    let mut harness = harness();
    harness.run();
    let before = viewport_image(&mut harness);
    let x_before = harness.state().scene.light.position.x;
    let slider = harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "light x")
        .rect();
    harness.drag_at(slider.center());
    harness.step();
    harness.drop_at(slider.center() + egui::vec2(40.0, 0.0));
    harness.run();
    let x_after = harness.state().scene.light.position.x;
    assert!(x_after > x_before, "light x {x_before} → {x_after}");
    let after = viewport_image(&mut harness);
    let changed = before
        .pixels()
        .zip(after.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert!(changed > 1000, "only {changed} pixels changed");
}

#[test]
fn b_toggles_the_model() {
    let mut harness = harness();
    harness.run();
    assert_eq!(harness.state().scene.model, Model::Phong);
    let before = viewport_image(&mut harness);
    harness.key_press(egui::Key::B);
    harness.run();
    assert_eq!(harness.state().scene.model, Model::BlinnPhong);
    assert_ne!(before, viewport_image(&mut harness));
    harness.key_press(egui::Key::B);
    harness.run();
    assert_eq!(harness.state().scene.model, Model::Phong);
}

#[test]
fn screenshot_button_writes_the_same_image_as_a_headless_render() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness();
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    harness.run();
    harness.get_by_label("Save screenshot").click();
    harness.run();
    let path = dir.path().join("specular-lab-0001.png");
    let saved = image::open(&path).expect("screenshot written").into_rgba8();
    assert!(
        harness
            .state()
            .message
            .as_deref()
            .is_some_and(|m| m.contains("specular-lab-0001.png"))
    );
    // A second click never overwrites: it takes the next name.
    harness.get_by_label("Save screenshot").click();
    harness.run();
    let second = image::open(dir.path().join("specular-lab-0002.png"))
        .expect("second screenshot written")
        .into_rgba8();
    // Nothing changed in between: the same image under the next name.
    assert!(
        second == saved,
        "the second screenshot differs from the first"
    );

    let scene = harness.state().scene.clone();
    let gpu = GpuContext::headless(None).expect("adapter");
    let mut renderer = FloorRenderer::new(&gpu);
    let headless = renderer
        .render_image(
            &gpu,
            &scene,
            builtin_sides(&scene),
            saved.width(),
            saved.height(),
        )
        .expect("render");
    // The same renderer and scene on the same kind of adapter: pixel-exact.
    assert_eq!(saved.dimensions(), headless.dimensions());
    let differing = saved
        .pixels()
        .zip(headless.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(differing, 0, "{differing} pixels differ");
}

#[test]
fn f12_saves_a_screenshot() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = harness();
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    harness.run();
    // The scene on screen when the key is pressed.
    let scene = harness.state().scene.clone();
    harness.key_press(egui::Key::F12);
    harness.run();
    let path = dir.path().join("specular-lab-0001.png");
    let saved = image::open(&path).expect("screenshot written").into_rgba8();
    // The shortcut saves what the button saves: the scene's render, carrying the scene.
    assert_eq!(
        specular_lab::scene_io::png_scene::load_scene_from_png(&path).expect("a scene chunk"),
        scene
    );
    let gpu = GpuContext::headless(None).expect("adapter");
    let headless = FloorRenderer::new(&gpu)
        .render_image(
            &gpu,
            &scene,
            builtin_sides(&scene),
            saved.width(),
            saved.height(),
        )
        .expect("render");
    // The same renderer and scene on the same kind of adapter: pixel-exact.
    assert!(
        saved == headless,
        "the screenshot is not the scene's render"
    );
}

#[test]
fn keys_1_to_4_switch_view_modes_with_a_snapshot_each() {
    let mut harness = harness();
    harness.run();
    let keys = [
        egui::Key::Num2,
        egui::Key::Num3,
        egui::Key::Num4,
        egui::Key::Num1,
    ];
    let expected = [
        (ViewMode::SideBySide, "app_side_by_side"),
        (ViewMode::Wipe, "app_wipe"),
        (ViewMode::Difference, "app_difference"),
        (ViewMode::Single, "app_single"),
    ];
    for (key, (mode, name)) in keys.into_iter().zip(expected) {
        harness.key_press(key);
        harness.run();
        assert_eq!(harness.state().scene.view.mode, mode);
        if mode == ViewMode::Difference {
            // The legend's figures come from a background job: the snapshot shows them in.
            crate::common::run_until(&mut harness, "the difference figures", |app| {
                app.viewport()
                    .and_then(|v| v.difference_figures(&app.scene))
                    .is_some_and(|(_, current)| current)
            });
        }
        mask_status(&mut harness);
        harness.snapshot(name);
    }
    // Each mode built its pipeline once; going back to single built nothing new.
    let resources = harness.state().viewport().expect("viewport").resources();
    assert_eq!(
        resources.pipelines_built, 3,
        "{:?}",
        resources.pipeline_keys
    );
}

#[test]
fn dragging_the_wipe_divider_moves_it() {
    let mut harness = harness();
    harness.state_mut().scene.view.mode = ViewMode::Wipe;
    harness.run();
    let rect = harness.state().viewport().expect("viewport").rect();
    let start = egui::pos2(rect.center().x, rect.center().y);
    let end = start + egui::vec2(rect.width() * 0.25, 0.0);
    harness.drag_at(start);
    harness.step();
    // Moving with the button held makes it a drag (a press and release alone is a click).
    harness.hover_at(start.lerp(end, 0.5));
    harness.step();
    harness.hover_at(end);
    harness.step();
    harness.drop_at(end);
    harness.run();
    let position = harness.state().scene.view.wipe_position;
    assert!((position - 0.75).abs() < 0.02, "divider at {position}");
    // The camera did not move: the drag went to the divider.
    assert_eq!(harness.state().scene.camera, Scene::default().camera);
}

#[test]
fn an_idle_app_renders_nothing() {
    let mut harness = harness();
    harness.run();
    let renders = harness.state().viewport().expect("viewport").render_count();
    assert!(renders >= 1);
    for _ in 0..100 {
        harness.step();
    }
    let after = harness.state().viewport().expect("viewport").render_count();
    assert_eq!(
        after,
        renders,
        "{} viewport renders over 100 idle frames",
        after - renders
    );
    // And egui asks for no repaint on its own: an idle window sleeps.
    let repaint = harness
        .output()
        .viewport_output
        .values()
        .any(|v| v.repaint_delay.is_zero());
    assert!(!repaint, "an idle frame requested an immediate repaint");
}

#[test]
fn the_report_window_runs_in_the_background_and_the_viewport_shows_a_variant() {
    let mut harness = harness();
    harness.run();
    harness.get_by_label("Report…").click();
    harness.run();
    harness.get_by_label("Run report").click();
    harness.step();
    // The UI keeps stepping while the report runs on its thread.
    let start = std::time::Instant::now();
    while harness.query_by_label_contains("ms min–max").is_none() {
        assert!(start.elapsed().as_secs() < 300, "the report did not finish");
        std::thread::sleep(std::time::Duration::from_millis(50));
        harness.step();
    }
    let before = viewport_image(&mut harness);
    // The picker's button comes first; the plot legend and the table name it too.
    harness
        .get_all_by_label("Gouraud 4×4")
        .next()
        .expect("the picker offers the variant")
        .click();
    harness.run();
    let after = viewport_image(&mut harness);
    // The viewport shows that variant and nothing else: the shipped rendering before the pick
    // and the Gouraud 4×4 rendering of the same scene after it, each pixel for pixel what a
    // headless renderer of the same kind draws (the same renderer and scene on the same kind of
    // adapter).
    let scene = harness.state().scene.clone();
    let headless = |gouraud_quads: Option<u32>| {
        let mut renderer = FloorRenderer::new(common::gpu());
        renderer.variant = RenderVariant {
            gouraud_quads,
            ..RenderVariant::default()
        };
        renderer
            .render_image(
                common::gpu(),
                &scene,
                builtin_sides(&scene),
                after.width(),
                after.height(),
            )
            .expect("headless render")
    };
    let (shipped, gouraud) = (headless(None), headless(Some(4)));
    assert!(
        shipped != gouraud,
        "the variant differs from the shipped rendering"
    );
    assert!(
        before == shipped,
        "before the pick the viewport shows the shipped rendering"
    );
    assert!(
        after == gouraud,
        "the viewport does not show the Gouraud 4×4 rendering"
    );
}

/// Destroys the viewport's device and steps the app until it has noticed (it never waits, so it
/// hears of the loss on a later frame, once wgpu has seen the queue drain, as a user's next
/// frames would). Returns the message it showed.
fn lose_the_viewport_device(harness: &mut Harness<'_, SpecularApp>) -> String {
    harness.state_mut().message = None;
    common::viewport_device(harness).destroy();
    for _ in 0..400 {
        if let Some(message) = harness.state().message.clone() {
            return message;
        }
        std::thread::sleep(Duration::from_millis(5));
        harness.step();
    }
    panic!("no message after the device was lost");
}

#[test]
fn a_lost_viewport_device_is_replaced_and_the_scene_is_kept() {
    // The readback path, whatever the adapter: its device is the viewport's own to lose.
    let mut harness = readback_harness();
    harness.run();
    let first_device = common::viewport_device(&harness);
    let mut scene = harness.state().scene.clone();
    // Edits go on while the device is gone: the scene is the app's, not the device's.
    scene.light.position.x = 1.5;
    harness.state_mut().scene = scene.clone();
    let message = lose_the_viewport_device(&mut harness);
    assert!(
        message.starts_with("the GPU device was lost (destroyed)")
            && message.ends_with("the viewport restarted on a new GPU device; the scene is kept"),
        "{message}"
    );
    assert_eq!(harness.state().device_recoveries(), 1);
    harness.run();
    assert!(
        harness.query_all_by_label(&message).count() >= 1,
        "in the status line"
    );
    assert_eq!(harness.state().scene, scene);
    let viewport = harness.state().viewport().expect("a new viewport");
    assert!(viewport.gpu().device != first_device, "a new device");
    assert_eq!(viewport.gpu().fault(), None);
    assert!(viewport.render_count() >= 1);
    let (rect, [w, h]) = (viewport.rect(), viewport.size());
    // The window shows the kept scene again, rendered on the new device: its viewport area
    // against a headless render of the scene at that size, exactly (egui shows the copied
    // frame's own bytes). Rows under the model label (top 32 px) are left out.
    let ppp = harness.ctx.pixels_per_point();
    let shown = harness.render().expect("render");
    let (x0, y0) = ((rect.min.x * ppp) as u32, (rect.min.y * ppp) as u32);
    let expected = FloorRenderer::new(common::gpu())
        .render_image(common::gpu(), &scene, builtin_sides(&scene), w, h)
        .expect("headless render");
    let mut worst = 0_u8;
    for y in 32..h {
        for x in 0..w {
            let a = shown.get_pixel(x0 + x, y0 + y);
            let b = expected.get_pixel(x, y);
            for c in 0..3 {
                worst = worst.max(a[c].abs_diff(b[c]));
            }
        }
    }
    assert!(
        worst <= 1,
        "the shown frame differs by up to {worst} from the scene's render"
    );
}

#[test]
fn a_viewport_device_that_keeps_failing_is_given_up_after_three_replacements() {
    // The readback path, whatever the adapter: its device is the viewport's own to lose.
    let mut harness = readback_harness();
    harness.run();
    for n in 1..=3 {
        let message = lose_the_viewport_device(&mut harness);
        assert!(
            message.contains("restarted on a new GPU device"),
            "loss {n}: {message}"
        );
        harness.run();
    }
    let message = lose_the_viewport_device(&mut harness);
    assert!(
        message.contains("the viewport is off (the viewport's device failed 4 times)")
            && message.contains("the scene is kept"),
        "{message}"
    );
    assert!(harness.state().viewport().is_none());
    assert_eq!(harness.state().device_recoveries(), 3);
    // The window itself still works.
    harness.run();
    assert!(harness.query_all_by_label(&message).count() >= 1);
}

/// The viewport never blocks the UI thread on the GPU: a scripted drag of the shininess rail
/// re-renders on every step that changes the exponent with no blocking wait at all, and the GPU
/// time of those renders still comes back, from timestamps, a few frames later.
#[test]
fn dragging_the_shininess_rail_renders_without_one_blocking_wait() {
    let mut harness = harness();
    harness.run();
    let viewport = |h: &Harness<'_, SpecularApp>| {
        let v = h.state().viewport().expect("a viewport");
        (
            v.gpu().blocking_waits(),
            v.render_count(),
            v.timing_method(),
        )
    };
    let (waits_before, renders_before, method) = viewport(&harness);
    // lavapipe offers timestamp queries, and the harness asks for them as the app does.
    assert_eq!(method, TimingMethod::GpuTimestamps);
    let rail = harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "Phong shininess")
        .rect();
    let start = rail.left_center() + egui::vec2(rail.width() * 0.3, 0.0);
    let mut exponents = vec![harness.state().scene.shininess()];
    harness.drag_at(start);
    harness.step();
    exponents.push(harness.state().scene.shininess());
    for i in 1..=20 {
        harness.hover_at(start + egui::vec2(3.0 * i as f32, 0.0));
        harness.step();
        exponents.push(harness.state().scene.shininess());
    }
    harness.drop_at(start + egui::vec2(60.0, 0.0));
    harness.step();
    exponents.dedup();
    let changes = exponents.len() as u64 - 1;
    let (waits, renders, _) = viewport(&harness);
    assert_eq!(
        waits - waits_before,
        0,
        "blocking GPU waits during a drag through {changes} exponents"
    );
    // The view rendered as the drag went (it skips a change only while two renders are still
    // on the GPU, so how many depends on the machine's speed).
    assert!(
        changes >= 10,
        "the drag changed the exponent only {exponents:?}"
    );
    assert!(
        renders - renders_before >= 2,
        "{} renders for {changes} changes of the exponent",
        renders - renders_before
    );
    // The last render's GPU time arrives without a wait: step until it is there.
    let mut time = None;
    for _ in 0..400 {
        harness.step();
        time = harness
            .state()
            .viewport()
            .and_then(specular_lab::app::Viewport::last_render_ms);
        if time.is_some() {
            break;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    let ms = time.expect("the GPU time of a render came back within 2 s");
    // A 1280×800-point window's viewport on lavapipe takes milliseconds, never nothing.
    assert!(ms > 0.0 && ms < 5000.0, "GPU time {ms} ms");
    assert_eq!(
        viewport(&harness).0 - waits_before,
        0,
        "waits while collecting"
    );
    // No change was lost: the frame on screen is the final scene's, pixel for pixel as a
    // headless render of it (same renderer, same kind of adapter).
    let shown = viewport_image(&mut harness);
    let scene = harness.state().scene.clone();
    let mut renderer = FloorRenderer::new(common::gpu());
    let expected = renderer
        .render_image(
            common::gpu(),
            &scene,
            builtin_sides(&scene),
            shown.width(),
            shown.height(),
        )
        .expect("render");
    assert!(
        shown == expected,
        "the view does not show the drag's last exponent"
    );
}
