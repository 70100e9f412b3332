//! egui CPU time per frame while a slider is dragged: panel, plots and tessellation, no GPU
//! (the app runs without a viewport), at 1280×800.

use criterion::{Criterion, criterion_group, criterion_main};
use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use specular_lab::app::SpecularApp;
use specular_lab::scene::Scene;

fn slider_drag(c: &mut Criterion) {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .build_eframe(|cc| SpecularApp::with_scene(cc, Scene::default()));
    harness.run();
    let slider = harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "light x")
        .rect();
    harness.drag_at(slider.center());
    harness.step();
    let mut t = 0.0f32;
    c.bench_function(
        "ui frame while dragging the light x slider (1280x800)",
        |b| {
            b.iter(|| {
                // Sweep back and forth across the slider: every frame changes the scene.
                t += 0.05;
                let x = slider.left() + slider.width() * (0.5 + 0.45 * t.sin());
                harness.hover_at(egui::pos2(x, slider.center().y));
                harness.step();
                let output = harness.output().clone();
                let ppp = output.pixels_per_point;
                let primitives = harness.ctx.tessellate(output.shapes, ppp);
                std::hint::black_box(primitives);
            });
        },
    );
}

criterion_group!(benches, slider_drag);
criterion_main!(benches);
