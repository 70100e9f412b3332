//! The viewport's preview while dragging (src/app/preview.rs): a drag renders at the reduced
//! size its budget allows and says so in the status line, the frame of the release renders at
//! full size again, and a screenshot taken mid-drag is never reduced.

use eframe::egui;
use egui_kittest::kittest::Queryable as _;
use specular_lab::app::preview::{PREVIEW_BUDGET, preview_pixels};

use crate::common;

#[test]
fn a_drag_renders_a_preview_and_the_release_renders_full_size_on_its_frame() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = common::app_harness(egui::vec2(1400.0, 820.0));
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    harness.run();
    // The full-size render's time comes back a frame or two after it: until then the cost of a
    // drag is unknown (the preview would take half size blind).
    for _ in 0..50 {
        if harness
            .state()
            .viewport()
            .and_then(specular_lab::app::Viewport::ms_per_pixel)
            .is_some()
        {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
        harness.step();
    }
    let (full, ms_per_pixel) = {
        let v = harness.state().viewport().expect("a viewport");
        (
            v.size(),
            v.ms_per_pixel().expect("a full-size render was timed"),
        )
    };
    assert_eq!(
        full,
        harness.state().viewport().expect("viewport").full_size()
    );
    let frame_ms = f64::from(harness.ctx.input(|i| i.stable_dt)) * 1000.0;
    let full_ms = ms_per_pixel * f64::from(full[0]) * f64::from(full[1]);
    eprintln!("full size {full:?}: {full_ms:.2} ms against a frame of {frame_ms:.2} ms");
    // On lavapipe a full-size render is far beyond 15 % of a frame: the drag must preview.
    let must_preview = full_ms > PREVIEW_BUDGET * frame_ms;

    let slider = harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "light x")
        .rect();
    let renders_before = harness.state().viewport().expect("viewport").render_count();
    harness.drag_at(slider.center());
    harness.step();
    harness.hover_at(slider.center() + egui::vec2(30.0, 0.0));
    harness.step();
    let (scale, size) = {
        let v = harness.state().viewport().expect("viewport");
        (v.preview_scale(), v.size())
    };
    assert!(
        harness.state().viewport().expect("viewport").render_count() > renders_before,
        "the drag rendered"
    );
    if must_preview {
        let scale = scale.expect("a preview during the drag");
        assert!(scale < 1.0);
        assert_eq!(size, preview_pixels(full, scale));
        assert!(
            size[0] < full[0] && size[1] < full[1],
            "{size:?} of {full:?}"
        );
        assert!(
            harness
                .query_all_by_label_contains("preview at")
                .next()
                .is_some(),
            "the status line says preview"
        );
    } else {
        assert_eq!(size, full);
    }
    // A screenshot mid-drag is the view at its own size.
    let shot = harness.state_mut().save_screenshot().expect("screenshot");
    let image = image::open(&shot).expect("a PNG");
    assert_eq!([image.width(), image.height()], full);

    // The frame of the release renders at full size.
    harness.drop_at(slider.center() + egui::vec2(30.0, 0.0));
    harness.step();
    let v = harness.state().viewport().expect("viewport");
    assert_eq!(v.preview_scale(), None);
    assert_eq!(v.size(), full);
    harness.run();
    assert!(
        harness
            .query_all_by_label_contains("preview at")
            .next()
            .is_none()
    );
}
