//! The drag benchmark's baseline: a plain eframe window of the app's size, on the app's
//! adapter, with a side panel of two sliders and fifteen labels and nothing else. `bench`
//! section 6 drags its first slider exactly as it drags the app's controls, so that "ours /
//! empty" is a ratio measured in one run: the floor is what egui itself costs on the machine.

use eframe::egui;

use super::drag_probe::{self, DragProbe, FrameCost};

/// The baseline window's state: its two sliders' values.
#[derive(Default)]
struct EmptyWindow {
    values: [f32; 2],
    probe: DragProbe,
}

impl eframe::App for EmptyWindow {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let start = std::time::Instant::now();
        egui::Panel::left("controls").show(ui, |ui| {
            for (i, value) in self.values.iter_mut().enumerate() {
                let slider =
                    ui.add(egui::Slider::new(value, 0.0..=100.0).text(format!("value {i}")));
                if i == 0 {
                    drag_probe::note(ui.ctx(), || "baseline slider".to_owned(), slider.rect);
                }
            }
            for i in 0..15 {
                ui.label(format!("label {i}: a line of text as long as a panel's"));
            }
        });
        egui::CentralPanel::default().show(ui, |_| {});
        let cost = FrameCost {
            ui_ms: start.elapsed().as_secs_f64() * 1000.0,
            ..FrameCost::default()
        };
        self.probe.end_frame(ui.ctx(), true, cost);
    }
}

/// Runs the baseline window until it is closed: the app's own window options (size, adapter,
/// backends) without its storage.
///
/// # Errors
/// When there is no adapter or no display.
pub fn run_empty_window() -> anyhow::Result<()> {
    let mut options = super::native_options()?;
    options.persistence_path = None;
    options.persist_window = false;
    options.viewport = options.viewport.with_title("empty eframe window");
    eframe::run_native(
        "specular-lab-empty-window",
        options,
        Box::new(|cc| {
            drag_probe::install(&cc.egui_ctx);
            Ok(Box::<EmptyWindow>::default())
        }),
    )
    .map_err(|e| anyhow::anyhow!("cannot open the baseline window: {e}"))
}
