//! Renders the whole app at its default state, headless through `egui_kittest`'s wgpu renderer
//! (the app's own code and renderer), and writes it to `docs/screenshot.png` for the README.
//!
//! Run: `cargo run --example readme_screenshot [OUT.png]`.

use std::path::PathBuf;
use std::process::ExitCode;

use eframe::egui;
use egui_kittest::Harness;
use specular_lab::app::SpecularApp;
use specular_lab::scene::Scene;

fn main() -> ExitCode {
    let out = std::env::args_os()
        .nth(1)
        .map_or_else(|| PathBuf::from("docs/screenshot.png"), PathBuf::from);
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu_setup(specular_lab::app::with_app_device(
            egui_kittest::wgpu::default_wgpu_setup(),
        ))
        .build_eframe(|cc| SpecularApp::with_scene(cc, Scene::default()));
    harness.run();
    // The status line shows the viewport's GPU time once it has come back (nothing waits for
    // it): step until it is there.
    for _ in 0..200 {
        let timed = harness
            .state()
            .viewport()
            .is_some_and(|v| v.last_render_ms().is_some());
        if timed {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
        harness.step();
    }
    harness.run();
    let image = match harness.render() {
        Ok(image) => image,
        Err(e) => {
            eprintln!("error: rendering the app failed: {e}");
            return ExitCode::from(1);
        }
    };
    // A generated file: replacing the previous one is the point.
    match specular_lab::export::write_png(&out, &image, true) {
        Ok(()) => {
            println!("wrote {}", out.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
