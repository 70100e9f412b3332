//! The eframe app: a side panel that edits the [`Scene`], the wgpu viewport of the floor, and the
//! falloff plots beside it.

mod brdf_lobes;
mod camera_control;
mod choice_labels;
mod clamp_note;
mod dialogs;
pub mod drag_probe;
mod empty_window;
mod error_readout;
mod export_labels;
mod files;
mod gpu_slot;
mod icon;
mod job;
mod keyed_job;
mod layout;
mod log_axis;
mod matching;
mod model_files;
mod model_plots;
mod panel;
mod panel_env;
mod panel_fill;
pub mod persistence;
mod plot_legend;
mod plots;
pub mod preview;
mod shininess_slider;
mod shown_frame;
mod viewport;
mod viewport_path;
mod windows;

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use eframe::egui;

use crate::gpu::timing::TimingMethod;
use crate::gpu::{GpuError, context};
use crate::scene::{Scene, ViewMode, model_colors};
use crate::shading::Model;

pub use choice_labels::{Resolved, choice_label};
pub use dialogs::{DialogPurpose, DialogRequest, FileChooser, FileDialogs, native_chooser};
pub use empty_window::run_empty_window;
pub use files::{FileState, plot_csv};
pub use gpu_slot::GpuSlot;
pub use matching::{FitOver, MatchState, ModelFitResult, ModelFitState};
pub use model_files::ModelFiles;
pub use model_plots::FileCurves;
pub use panel_env::{PanelEnv, PanelRequest, PanelSection};
pub use plots::{ANGULAR_PLOT, POLAR_PLOT, PROFILE_PLOT, PlotSettings};
pub use shown_frame::{RoundTrip, ShownFrame};
pub use viewport::{Pick, Viewport, pick};
pub use viewport_path::{VIEWPORT_PATH_VARIABLE, ViewportPath};
pub use windows::albedo::{ALBEDO_EXPORT, ALBEDO_PLOT};
pub use windows::brdf_settings::{BRDF_WINDOWS_KEY, BrdfWindowSettings};
pub use windows::brdf_slice::{SLICE_EXPORT, SliceSettings, slice_plot_id};
pub use windows::inspector::{INSPECTOR_WINDOW, VIEWPORT_MARKER_RADIUS};
pub use windows::lobe_3d::{LOBE_EXPORT, LOBE_VIEW_PREFIX, LOBE_WINDOW, LobeSettings, NO_LIGHT};
pub use windows::model_check::verdict as model_check_verdict;
pub use windows::report::REPORT_PLOT;

const fn rgb([r, g, b]: [u8; 3]) -> egui::Color32 {
    egui::Color32::from_rgb(r, g, b)
}

/// The fixed colour of a model's curves and labels, everywhere in the app.
#[must_use]
pub fn model_color(model: Model) -> egui::Color32 {
    rgb(model_colors::model_rgb(model))
}

static PROCESS_START: std::sync::OnceLock<Instant> = std::sync::OnceLock::new();

/// Records when the process started, for the start-to-first-frame figure. Call first in `main`.
pub fn mark_process_start() {
    let _ = PROCESS_START.set(Instant::now());
}

/// What the user answered when an action would drop the open document's unsaved changes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum UnsavedAnswer {
    /// Save the document, then go on.
    SaveFirst,
    /// Go on without saving.
    Discard,
    /// Do nothing.
    Cancel,
}

/// The one question asked before an action (`action`: "open", "close") would drop the unsaved
/// changes of `document`: "… has changes that are not saved.", `detail` below it, and the
/// buttons `[save and go on, go on without saving]` and Cancel. None until one is clicked.
fn ask_about_unsaved(
    ctx: &egui::Context,
    action: &str,
    document: &str,
    detail: Option<&str>,
    [save, discard]: [&str; 2],
) -> Option<UnsavedAnswer> {
    let mut answer = None;
    let id = egui::Id::unique(format!("{action} with unsaved changes"));
    egui::Modal::new(id).show(ctx, |ui| {
        ui.label(format!("{document} has changes that are not saved."));
        if let Some(detail) = detail {
            ui.label(detail);
        }
        ui.horizontal(|ui| {
            if ui.button(save).clicked() {
                answer = Some(UnsavedAnswer::SaveFirst);
            }
            if ui.button(discard).clicked() {
                answer = Some(UnsavedAnswer::Discard);
            }
            if ui.button("Cancel").clicked() {
                answer = Some(UnsavedAnswer::Cancel);
            }
        });
    });
    answer
}

/// What the central room shows in a narrow window.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
enum CentralTab {
    /// The floor.
    #[default]
    Viewport,
    /// The three plots.
    Plots,
}

/// The storage key of the file state (recent scenes, export size).
const FILES_KEY: &str = "specular-lab.files";
/// The storage key of the plot options.
const PLOTS_KEY: &str = "specular-lab.plots";
/// The storage key of the window layout (the controls panel's width).
const LAYOUT_KEY: &str = "specular-lab.layout";

fn new_undoer() -> egui::util::undoer::Undoer<Scene> {
    egui::util::undoer::Undoer::with_settings(egui::util::undoer::Settings {
        max_undos: 200,
        // A change becomes an undo step once the scene has rested this long with no button held.
        stable_time: 0.25,
        auto_save_interval: 30.0,
    })
}

/// What the undoer keeps of `scene`: all of it but the view mode. Switching between single,
/// side by side, wipe and difference only looks at the scene another way, so it is no undo
/// step: after a slider change and then a view change, Ctrl+Z undoes the slider, and the view
/// stays as chosen.
fn undo_state(scene: &Scene) -> Scene {
    let mut state = scene.clone();
    state.view.mode = ViewMode::default();
    state
}

/// The app's state: the scene being edited and everything that shows it.
pub struct SpecularApp {
    /// The scene; the only input of the viewport and the plots.
    pub scene: Scene,
    /// Plot options (log axis).
    pub plots: PlotSettings,
    /// The viewport on its GPU, the adapter and the recovery from device faults.
    pub gpu: GpuSlot,
    /// Where screenshots go.
    pub screenshot_folder: PathBuf,
    /// What the last screenshot or render said (path or error).
    pub message: Option<String>,
    /// The floor point under inspection and its window.
    pub inspector: windows::inspector::InspectorWindow,
    /// The last exponent fit.
    pub matching: MatchState,
    /// The stability probe's window.
    pub stability: windows::stability::StabilityWindow,
    /// The error-against-run-time report window.
    pub report: windows::report::ReportWindow,
    /// The model check window.
    pub model_check: windows::model_check::ModelCheckWindow,
    /// The BRDF slice window.
    pub brdf_slice: windows::brdf_slice::BrdfSliceWindow,
    /// The albedo window.
    pub albedo: windows::albedo::AlbedoWindow,
    /// The 3D lobe window.
    pub lobe_3d: windows::lobe_3d::Lobe3dWindow,
    /// The status line's on-demand error of the current view.
    pub error_readout: error_readout::ErrorReadout,
    /// Scene files, recent scenes and exports.
    pub files: FileState,
    /// The model files loaded, checked and watched for changes.
    pub models: ModelFiles,
    /// The file dialogs of every section (Open, Save as, Export, the floor texture, model
    /// files): the app routes each answer by its purpose ([`SpecularApp::route_dialog_answer`]).
    pub dialogs: FileDialogs,
    /// Undo and redo of scene edits: one step per finished edit, not per frame.
    pub undoer: egui::util::undoer::Undoer<Scene>,
    ui_ms: f64,
    first_frame_reported: bool,
    /// The drag benchmark's probe (prints only when asked for).
    drag_probe: drag_probe::DragProbe,
    /// The window was asked to close with unsaved changes: the prompt is up.
    pub close_prompt: bool,
    /// The user chose to close (after saving or discarding): the next close goes through.
    close_confirmed: bool,
    /// The title last sent to the window, so that it is sent only when it changes.
    shown_title: String,
    /// What the central room shows in a narrow window.
    central_tab: CentralTab,
    /// The controls panel's width, remembered across runs.
    pub layout: layout::Layout,
}

impl SpecularApp {
    /// Creates the app on eframe's wgpu device, restoring the last session's scene, view mode,
    /// recent scenes, plot options and BRDF windows' settings if they were saved.
    /// An unreadable saved scene or storage file starts the app on the defaults, with a notice
    /// in the status line and the bad bytes kept beside the file (see [`persistence`]).
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        drag_probe::install(&cc.egui_ctx);
        let mut app = Self::with_storage(cc, cc.storage, persistence::storage_file().as_deref());
        // The drag benchmark's scene, opened as a user would open it.
        if let Some(path) = drag_probe::scene_file() {
            app.message = Some(match app.files.open(&path, &mut app.scene) {
                Ok(message) | Err(message) => message,
            });
        }
        app
    }

    /// As [`SpecularApp::new`], restoring from `storage`, which eframe read from `storage_file`.
    #[must_use]
    pub fn with_storage(
        cc: &eframe::CreationContext<'_>,
        storage: Option<&dyn eframe::Storage>,
        storage_file: Option<&std::path::Path>,
    ) -> Self {
        let (scene, notice) = persistence::restore_scene(storage, storage_file);
        let mut app = Self::with_scene(cc, scene);
        app.message = notice;
        if let Some(storage) = storage {
            if let Some(files) = eframe::get_value::<FileState>(storage, FILES_KEY) {
                app.files = files;
            }
            if let Some(plots) = eframe::get_value::<PlotSettings>(storage, PLOTS_KEY) {
                app.plots = plots;
            }
            if let Some(layout) = eframe::get_value::<layout::Layout>(storage, LAYOUT_KEY) {
                app.layout = layout;
            }
            if let Some(brdf) = eframe::get_value::<BrdfWindowSettings>(storage, BRDF_WINDOWS_KEY) {
                brdf.apply(&mut app.brdf_slice, &mut app.albedo, &mut app.lobe_3d);
            }
        }
        app
    }

    /// Creates the app on eframe's wgpu device with a given scene.
    #[must_use]
    pub fn with_scene(cc: &eframe::CreationContext<'_>, scene: Scene) -> Self {
        Self {
            scene,
            plots: PlotSettings::default(),
            gpu: GpuSlot::new(cc.wgpu_render_state.as_ref()),
            screenshot_folder: std::env::current_dir().unwrap_or_else(|_| PathBuf::from(".")),
            message: None,
            inspector: windows::inspector::InspectorWindow::default(),
            matching: MatchState::default(),
            stability: windows::stability::StabilityWindow::default(),
            report: windows::report::ReportWindow::default(),
            model_check: windows::model_check::ModelCheckWindow::default(),
            brdf_slice: windows::brdf_slice::BrdfSliceWindow::default(),
            albedo: windows::albedo::AlbedoWindow::default(),
            lobe_3d: windows::lobe_3d::Lobe3dWindow::default(),
            error_readout: error_readout::ErrorReadout::default(),
            files: FileState::default(),
            models: ModelFiles::default(),
            dialogs: FileDialogs::default(),
            undoer: new_undoer(),
            ui_ms: 0.0,
            first_frame_reported: false,
            drag_probe: drag_probe::DragProbe::default(),
            close_prompt: false,
            close_confirmed: false,
            shown_title: String::new(),
            central_tab: CentralTab::Viewport,
            layout: layout::Layout::default(),
        }
    }

    /// Saves the viewport as a new PNG (carrying the scene) in the screenshot folder; returns
    /// its path.
    ///
    /// # Errors
    /// When nothing was rendered yet, or the readback or write failed.
    pub fn save_screenshot(&mut self) -> anyhow::Result<PathBuf> {
        let viewport = self
            .gpu
            .viewport
            .as_mut()
            .ok_or_else(|| anyhow::anyhow!("no viewport to save"))?;
        // A screenshot is never a preview: during a drag it renders the view at its own size.
        let image = if viewport.preview_scale().is_some() {
            let [w, h] = viewport.full_size();
            viewport.render_offscreen(&self.scene, self.models.resolved(), w, h)?
        } else {
            viewport.read_image()?
        };
        let scene = model_files::scene_with_sources(&self.scene, self.models.resolved());
        files::save_png_new_name(&self.screenshot_folder, "specular-lab", &image, &scene)
    }

    /// Renders the scene offscreen at `width` × `height` (independent of the window) with the
    /// viewport's renderer, with the model names and the divider of side by side and wipe while
    /// `files.export_labels` is on, and saves it as a PNG carrying the scene: at `to` (replacing a file
    /// there: the file dialog that named it asked first), or under a new name in the screenshot
    /// folder; returns its path. Sizes beyond the adapter's largest texture are refused with a
    /// message naming the limit.
    ///
    /// # Errors
    /// When the size is too large, or the render or write fails.
    pub fn export_image(
        &mut self,
        width: u32,
        height: u32,
        to: Option<&Path>,
    ) -> anyhow::Result<PathBuf> {
        let viewport = self
            .gpu
            .viewport
            .as_mut()
            .ok_or_else(|| anyhow::anyhow!("no GPU to render on"))?;
        let resolved = self.models.resolved();
        let mut image = viewport.render_offscreen(&self.scene, resolved, width, height)?;
        if self.files.export_labels {
            let names = self.scene.side_choices().map(|c| {
                let (name, color) = choice_labels::choice_label(c, resolved);
                (name, [color.r(), color.g(), color.b()])
            });
            export_labels::label_export(&mut image, &self.scene, names)
                .map_err(|e| anyhow::anyhow!("export labels: {e}"))?;
        }
        // The PNG carries each model file's source: it restores the exact lobes without them.
        let scene = model_files::scene_with_sources(&self.scene, resolved);
        let Some(path) = to else {
            let stem = format!("specular-lab-{width}x{height}");
            return files::save_png_new_name(&self.screenshot_folder, &stem, &image, &scene);
        };
        files::save_png_at(path, &image, &scene)?;
        Ok(path.to_path_buf())
    }

    /// The title the window shows: the open document's name (see [`FileState::window_title`]).
    #[must_use]
    pub fn window_title(&self) -> &str {
        &self.shown_title
    }

    /// An Open over unsaved changes to the open document asks first, as a close does: save
    /// and open, open without saving, or cancel.
    fn confirm_open(&mut self, ctx: &egui::Context) {
        let Some(arg) = self.files.pending_open.clone() else {
            return;
        };
        let document = self.files.document_name();
        let question = format!("Open {arg}?");
        let buttons = ["Save and open", "Open without saving"];
        let Some(answer) = ask_about_unsaved(ctx, "open", &document, Some(&question), buttons)
        else {
            return;
        };
        self.files.pending_open = None;
        match answer {
            UnsavedAnswer::Cancel => self.message = Some(format!("not opened: {arg}")),
            UnsavedAnswer::SaveFirst if let Err(e) = self.files.save_document(&self.scene) => {
                self.message = Some(format!("not opened: {e}"));
            }
            UnsavedAnswer::SaveFirst | UnsavedAnswer::Discard => {
                self.message = Some(self.files.open(&arg, &mut self.scene).unwrap_or_else(|e| e));
            }
        }
    }

    /// A close with unsaved changes to the open document asks first: save, discard or stay.
    fn confirm_close(&mut self, ctx: &egui::Context) {
        if ctx.input(|i| i.viewport().close_requested())
            && !self.close_confirmed
            && self.files.has_unsaved_changes(&self.scene)
        {
            ctx.send_viewport_cmd(egui::ViewportCommand::CancelClose);
            self.close_prompt = true;
        }
        if !self.close_prompt {
            return;
        }
        let document = self.files.document_name();
        let buttons = ["Save and close", "Close without saving"];
        let Some(answer) = ask_about_unsaved(ctx, "close", &document, None, buttons) else {
            return;
        };
        self.close_prompt = false;
        let close = match answer {
            UnsavedAnswer::Cancel => false,
            UnsavedAnswer::SaveFirst => match self.files.save_document(&self.scene) {
                Ok(_) => true,
                Err(e) => {
                    self.message = Some(format!("not closed: {e}"));
                    false
                }
            },
            UnsavedAnswer::Discard => true,
        };
        if close {
            self.close_confirmed = true;
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }

    fn handle_keys(&mut self, ui: &egui::Ui) {
        // Typing into a value field must not toggle the model or fly the camera.
        if ui.ctx().egui_wants_keyboard_input() {
            return;
        }
        // Shortcuts through consume_shortcut, which reads each key event's own modifiers: a
        // quick chord whose Ctrl is already up when the frame runs still counts. Ctrl+Shift+Z
        // first: Ctrl+Z matches it too (extra Shift is ignored).
        let shortcut = egui::KeyboardShortcut::new;
        let (redo, undo, save_as, save, screenshot) = ui.input_mut(|i| {
            let redo = i.consume_shortcut(&shortcut(
                egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
                egui::Key::Z,
            )) | i.consume_shortcut(&shortcut(egui::Modifiers::COMMAND, egui::Key::Y));
            let undo = i.consume_shortcut(&shortcut(egui::Modifiers::COMMAND, egui::Key::Z));
            // As in a document app: Ctrl+S saves the open scene file, Ctrl+Shift+S saves it
            // as; the viewport's screenshot has a key of its own.
            let save_as = i.consume_shortcut(&shortcut(
                egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
                egui::Key::S,
            ));
            let save = i.consume_shortcut(&shortcut(egui::Modifiers::COMMAND, egui::Key::S));
            let screenshot = i.consume_key(egui::Modifiers::NONE, egui::Key::F12);
            (redo, undo, save_as, save, screenshot)
        });
        // B changes the model of the single view, the only view where a model is shown alone.
        let toggle = ui.input(|i| i.key_pressed(egui::Key::B) && !i.modifiers.command)
            && self.scene.view.mode == ViewMode::Single;
        if undo && let Some(previous) = self.undoer.undo(&undo_state(&self.scene)).cloned() {
            self.restore_undone(previous);
        }
        if redo && let Some(next) = self.undoer.redo(&undo_state(&self.scene)).cloned() {
            self.restore_undone(next);
        }
        if toggle {
            // B shows the other built-in model, in place of a model file too.
            self.scene.model = self.scene.model.toggled();
            self.scene.shown_model_file = None;
        }
        let keys = [
            egui::Key::Num1,
            egui::Key::Num2,
            egui::Key::Num3,
            egui::Key::Num4,
        ];
        for (key, mode) in keys.into_iter().zip(ViewMode::ALL) {
            if ui.input(|i| i.key_pressed(key) && !i.modifiers.any()) {
                self.scene.view.mode = mode;
            }
        }
        if save_as || (save && self.files.current.is_none()) {
            // No document yet: Save names one, as the Save button's tooltip says.
            let request = self.files.save_as_request_in(&self.screenshot_folder);
            self.dialogs.open(ui.ctx(), request);
        } else if save {
            self.message = Some(self.files.save_document(&self.scene).unwrap_or_else(|e| e));
        }
        if screenshot {
            self.screenshot_clicked();
        }
    }

    /// An undone or redone scene, with the view mode kept: a view mode is no undo step (see
    /// [`undo_state`]).
    fn restore_undone(&mut self, state: Scene) {
        let mode = self.scene.view.mode;
        self.scene = state;
        self.scene.view.mode = mode;
    }

    /// A fault of the viewport's device replaces the viewport ([`GpuSlot::check_fault`]); the
    /// status line says so.
    fn check_gpu_fault(&mut self) {
        if let Some(message) = self.gpu.check_fault() {
            self.message = Some(message);
        }
    }

    /// The plots beside the viewport, with the shown model files' curves.
    fn plots_panel(&mut self, ui: &mut egui::Ui) {
        egui::Panel::right("plots")
            // Fixed as the controls are: the inspected point's legend entries, or any wider
            // row, must not move the viewport under the point it marks.
            .resizable(false)
            .exact_size(layout::PLOTS_WIDTH)
            .show(ui, |ui| {
                if !drag_probe::left_out(drag_probe::Part::Plots) {
                    self.plots_contents(ui);
                }
            });
    }

    /// The three plots, with the shown model files' curves, into `ui`.
    fn plots_contents(&mut self, ui: &mut egui::Ui) {
        let inspection = self.inspector.inspection(&self.scene);
        // The shown model files' curves come from the viewport's GPU (none without one).
        let file_curves = self
            .gpu
            .viewport
            .as_mut()
            .map(|v| v.model_curves(ui.ctx(), &self.scene, self.models.resolved()))
            .unwrap_or_default();
        plots::show(
            ui,
            &self.scene,
            &mut self.plots,
            inspection.as_ref(),
            &file_curves,
        );
    }

    /// The central panel's contents: the viewport, or where the window is too narrow for the
    /// plots beside it, the viewport and the plots as tabs. Returns the rect of the opaque
    /// viewport image, when one was painted.
    fn central_contents(&mut self, ui: &mut egui::Ui, narrow: bool) -> Option<egui::Rect> {
        if !narrow {
            return self.viewport_contents(ui);
        }
        // Too narrow for the plots beside the viewport: the two share the room as tabs.
        ui.horizontal(|ui| {
            ui.selectable_value(&mut self.central_tab, CentralTab::Viewport, "Viewport");
            ui.selectable_value(&mut self.central_tab, CentralTab::Plots, "Plots")
                .on_hover_text("The plots sit beside the viewport in a wider window");
        });
        match self.central_tab {
            CentralTab::Viewport => self.viewport_contents(ui),
            CentralTab::Plots => {
                egui::ScrollArea::vertical().show(ui, |ui| self.plots_contents(ui));
                None
            }
        }
    }

    /// The viewport (or why there is none) into `ui`; the rect of its opaque image, if painted.
    fn viewport_contents(&mut self, ui: &mut egui::Ui) -> Option<egui::Rect> {
        let problem = self.gpu.problem().map(str::to_owned);
        match (&mut self.gpu.viewport, problem) {
            (Some(viewport), _) => {
                let variant = self.report.shown_variant.as_ref().map(|v| v.render);
                viewport.set_variant(variant.unwrap_or_default());
                if let Err(e) = viewport.show(ui, &mut self.scene, self.models.resolved()) {
                    self.message = Some(format!("render failed: {e}"));
                }
                drag_probe::note(ui.ctx(), || "viewport".to_owned(), viewport.rect());
                viewport.image_painted().then(|| viewport.rect())
            }
            (None, problem) => {
                ui.label(problem.as_deref().unwrap_or("no GPU"));
                None
            }
        }
    }

    /// The viewport, when a GPU is available (see [`GpuSlot`]).
    #[must_use]
    pub fn viewport(&self) -> Option<&Viewport> {
        self.gpu.viewport.as_ref()
    }

    /// The viewport, to render or read with (see [`GpuSlot`]).
    pub fn viewport_mut(&mut self) -> Option<&mut Viewport> {
        self.gpu.viewport.as_mut()
    }

    /// How many times the viewport's device has been replaced after a fault.
    #[must_use]
    pub fn device_recoveries(&self) -> u32 {
        self.gpu.recoveries()
    }

    /// The floating windows, after the viewport took this frame's pick.
    fn show_windows(&mut self, ui: &egui::Ui) {
        match self.gpu.viewport.as_mut().and_then(Viewport::take_pick) {
            Some(Pick::Floor(point)) => self.inspector.point = Some(point),
            Some(Pick::Missed) => self.inspector.point = None,
            None => {}
        }
        let env = windows::WindowEnv {
            scene: &self.scene,
            resolved: self.models.resolved(),
            inspection: self.inspector.inspection(&self.scene),
            folder: &self.screenshot_folder,
            gpu: self.gpu.gpu(),
            viewport_rect: self.gpu.viewport.as_ref().map(Viewport::rect),
        };
        self.inspector.show(ui, &env);
        self.stability.show(ui, &env);
        self.report.show(ui, &env);
        self.model_check.show(ui, &env);
        let exported = [
            self.brdf_slice.show(ui, &env),
            self.albedo.show(ui, &env),
            self.lobe_3d.show(ui, &env),
        ];
        if let Some(said) = exported.into_iter().flatten().last() {
            self.message = Some(said);
        }
    }

    /// Files dropped on the window: model files join the model files, a scene or PNG opens.
    fn take_drops(&mut self, ui: &egui::Ui) {
        if let Some(message) = files::handle_drop(ui, &mut self.files, &mut self.scene) {
            self.message = Some(message);
        }
        if let Some(message) = model_files::handle_drop(ui, &mut self.models, &mut self.scene) {
            self.message = Some(message);
        }
        self.models.sync(ui.ctx(), &self.scene);
    }

    /// Does what an answered file dialog asked for, whichever section opened it: the one
    /// place a dialog's answer goes. A save dialog asked before it named an existing file:
    /// that is the confirmation.
    fn route_dialog_answer(&mut self) {
        let Some((purpose, path)) = self.dialogs.poll() else {
            return;
        };
        let said = match purpose {
            DialogPurpose::OpenScene => self
                .files
                .open_asking(&path.display().to_string(), &mut self.scene),
            DialogPurpose::SaveSceneAs => self.files.save(&path, &self.scene, true),
            DialogPurpose::ExportImage([w, h]) => Ok(self.export_message(w, h, Some(&path))),
            DialogPurpose::FloorTexture => {
                let message = format!("floor texture {}", path.display());
                self.scene.floor.texture_path = Some(path);
                Ok(message)
            }
            DialogPurpose::ModelFile => {
                let result = self.models.add(&path, &mut self.scene);
                Ok(self.models.say(result))
            }
        };
        self.message = Some(said.unwrap_or_else(|e| e));
    }

    /// The side panel: each section in turn, through one [`PanelEnv`]; returns what they asked
    /// of the app.
    fn controls_panel(&mut self, ui: &mut egui::Ui) -> Vec<PanelRequest> {
        let models = self.models.shared();
        let mut env = PanelEnv {
            scene: &mut self.scene,
            status: &mut self.message,
            dialogs: &mut self.dialogs,
            gpu: &self.gpu,
            models: &models,
            folder: &self.screenshot_folder,
            requests: Vec::new(),
        };
        let window_width = ui.max_rect().width();
        let shown = egui::Panel::left("controls")
            // The user drags the edge to make room for long names and results; the width
            // stays within the range and is remembered.
            .resizable(true)
            .default_size(self.layout.controls_width_in(window_width))
            .size_range(layout::CONTROLS_MIN_WIDTH..=layout::controls_max_width(window_width))
            .show(ui, |ui| {
                // Scrollable both ways and never shrunk to its content: a section that opens
                // with a wider row (a long file name, an unwrapped row of buttons) scrolls
                // within the panel instead of widening it and moving the viewport. Text wraps
                // to the panel's width first.
                egui::ScrollArea::both()
                    .auto_shrink([false, true])
                    .show(ui, |ui| {
                        ui.heading("specular-lab");
                        self.files.ui(ui, &mut env);
                        ui.separator();
                        panel::ViewControls.ui(ui, &mut env);
                        ui.separator();
                        self.models.ui(ui, &mut env);
                        ui.separator();
                        panel::SceneControls.ui(ui, &mut env);
                        ui.separator();
                        self.matching.ui(ui, &mut env);
                        ui.separator();
                        panel::WindowButtons.ui(ui, &mut env);
                    });
            });
        self.layout.controls_width = shown.response.rect.width();
        env.requests
    }

    /// Does what the panel's sections asked, after the viewport rendered this frame.
    fn handle_requests(&mut self, requests: Vec<PanelRequest>) {
        for request in requests {
            match request {
                PanelRequest::Screenshot => self.screenshot_clicked(),
                PanelRequest::ExportToFolder([w, h]) => {
                    self.message = Some(self.export_message(w, h, None));
                }
                PanelRequest::CheckModel(index) => {
                    if let Some((label, file)) = self.models.checked(index) {
                        self.model_check.request(label, file);
                    }
                }
                PanelRequest::OpenStability => self.stability.open = true,
                PanelRequest::OpenReport => self.report.open = true,
                PanelRequest::OpenBrdfSlice => self.brdf_slice.open = true,
                PanelRequest::OpenAlbedo => self.albedo.open = true,
                PanelRequest::OpenLobe3d => self.lobe_3d.open = true,
            }
        }
    }

    /// Exports the image (see [`Self::export_image`]) and says how it went.
    fn export_message(&mut self, width: u32, height: u32, to: Option<&Path>) -> String {
        match self.export_image(width, height, to) {
            Ok(path) => format!("saved {}", path.display()),
            Err(e) => format!("export failed: {e:#}"),
        }
    }

    fn screenshot_clicked(&mut self) {
        self.message = Some(match self.save_screenshot() {
            Ok(path) => format!("saved {}", path.display()),
            Err(e) => format!("screenshot failed: {e:#}"),
        });
    }

    /// With `SPECULAR_LAB_EXIT_AFTER_FIRST_FRAME` set (the benchmark does), prints the time from
    /// process start to the first rendered viewport frame and closes the window.
    fn report_first_frame(&mut self, ui: &egui::Ui) {
        let rendered = self
            .gpu
            .viewport
            .as_ref()
            .is_some_and(|v| v.render_count() > 0);
        if self.first_frame_reported || !rendered {
            return;
        }
        self.first_frame_reported = true;
        if std::env::var_os("SPECULAR_LAB_EXIT_AFTER_FIRST_FRAME").is_some() {
            if let Some(start) = PROCESS_START.get() {
                if let Some(v) = &self.gpu.viewport {
                    v.gpu().wait_idle();
                }
                println!(
                    "first frame after {:.1} ms",
                    start.elapsed().as_secs_f64() * 1000.0
                );
            }
            ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }

    fn status_line(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.label(format!("adapter: {}", self.gpu.adapter()));
            ui.separator();
            // The UI's own CPU time per frame; the app repaints only on change, so the time
            // between frames says nothing about speed.
            ui.label(format!("ui {:.2} ms (CPU)", self.ui_ms))
                .on_hover_text("CPU time of the last UI frame: layout, plots and input");
            if let Some(v) = &self.gpu.viewport {
                ui.separator();
                let method = v.timing_method();
                let time = v
                    .last_render_ms()
                    .map_or_else(|| "…".to_owned(), |ms| format!("{ms:.2} ms"));
                let (name, time) = match (method, v.last_wall_ms()) {
                    (TimingMethod::GpuTimestamps, Some(wall)) => {
                        ("viewport GPU", format!("{time}, wall clock {wall:.2} ms"))
                    }
                    (TimingMethod::GpuTimestamps, None) => ("viewport GPU", time),
                    (TimingMethod::WallClock, _) => ("viewport (wall clock)", time),
                };
                let size = match v.preview_scale() {
                    Some(scale) => format!(
                        "{}×{}, preview at {:.0} % while dragging",
                        v.size()[0],
                        v.size()[1],
                        scale * 100.0
                    ),
                    None => format!("{}×{}", v.size()[0], v.size()[1]),
                };
                ui.label(format!(
                    "{name} {time} ({} renders, {size})",
                    v.render_count()
                ))
                .on_hover_text(format!(
                    "{}. The view renders only on change and never waits for the GPU: the \
                     time of a render shows a frame or two after it.",
                    method.description()
                ));
            }
            self.error_readout
                .show(ui, self.gpu.viewport.as_mut(), &self.scene);
            if let Some(message) = &self.message {
                ui.separator();
                // One row, so the viewport's size never depends on a message: a long one (a
                // file's whole path) ends in "…" at the window's edge and shows whole on hover.
                ui.add(egui::Label::new(message.as_str()).truncate())
                    .on_hover_text(message.as_str());
            }
        });
    }
}

impl eframe::App for SpecularApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let start = Instant::now();
        let renders_before = self.gpu.viewport.as_ref().map(Viewport::render_count);
        self.handle_keys(ui);
        egui::Panel::bottom("status").show(ui, |ui| self.status_line(ui));
        self.route_dialog_answer();
        self.take_drops(ui);
        let requests = self.controls_panel(ui);
        let narrow = layout::is_narrow(ui.max_rect().width(), self.layout.controls_width);
        if !narrow {
            self.plots_panel(ui);
        }
        self.check_gpu_fault();
        if let Some(viewport) = &mut self.gpu.viewport {
            viewport.set_inspected(self.inspector.inspection(&self.scene));
        }
        // The link applies before the viewport renders, so the frame shows the linked exponent.
        self.scene.apply_link();
        // What the panel loaded, removed or changed, in the model files the viewport shows in
        // this frame.
        self.models.sync(ui.ctx(), &self.scene);
        if let Some(news) = self.models.take_news() {
            self.message = Some(news);
        }
        let before_viewport = self.scene.clone();
        let central = egui::Frame::central_panel(ui.style());
        egui::CentralPanel::default()
            .frame(panel_fill::unfilled(central))
            .show(ui, |ui| {
                let fill = panel_fill::PanelFill::reserve(ui, central);
                let opaque = self.central_contents(ui, narrow);
                fill.paint(ui, opaque);
            });
        self.confirm_open(ui.ctx());
        self.confirm_close(ui.ctx());
        let title = self.files.window_title(&self.scene);
        if title != self.shown_title {
            // The title bar names the open document: what Save writes is always in sight.
            ui.ctx()
                .send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
            self.shown_title = title;
        }
        self.handle_requests(requests);
        // Undo steps: only while no button is held, so a slider drag becomes one step.
        if !ui.input(|i| i.pointer.any_down()) {
            let time = ui.input(|i| i.time);
            self.undoer.feed_state(time, &undo_state(&self.scene));
        }
        self.show_windows(ui);
        self.report_first_frame(ui);
        if self.scene != before_viewport {
            // The camera moved in the viewport after the plots were drawn: draw them again at
            // once, so they follow within the same input event.
            ui.ctx().request_repaint();
        }
        self.ui_ms = start.elapsed().as_secs_f64() * 1000.0;
        if let Some(v) = &self.gpu.viewport {
            let cost = drag_probe::FrameCost {
                ui_ms: self.ui_ms,
                rendered: renders_before != Some(v.render_count()),
                viewport_gpu_ms: v.last_render_ms(),
                viewport_pixels: v.size(),
            };
            self.drag_probe
                .end_frame(ui.ctx(), v.render_count() > 0, cost);
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, persistence::SCENE_KEY, &self.scene);
        eframe::set_value(storage, FILES_KEY, &self.files);
        eframe::set_value(storage, PLOTS_KEY, &self.plots);
        eframe::set_value(storage, LAYOUT_KEY, &self.layout);
        eframe::set_value(
            storage,
            BRDF_WINDOWS_KEY,
            &BrdfWindowSettings::of(&self.brdf_slice, &self.albedo, &self.lobe_3d),
        );
    }
}

/// eframe options: our adapter choice (real GPUs first, then Mesa's software rasterizers), on
/// the backends of `WGPU_BACKEND` if set.
///
/// # Errors
/// [`GpuError::UnknownBackend`] for a bad `WGPU_BACKEND`.
pub fn native_options() -> Result<eframe::NativeOptions, GpuError> {
    let backends = context::backends_from_env()?;
    let mut setup = eframe::egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    setup.instance_descriptor.backends = backends;
    setup.native_adapter_selector = Some(Arc::new(|adapters, _surface| {
        context::choose_adapter(adapters).ok_or_else(|| "no adapter".to_owned())
    }));
    let mut options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("specular-lab")
            .with_inner_size([1400.0, 820.0])
            // Below this the panels and the viewport no longer fit side by side.
            .with_min_inner_size([900.0, 560.0])
            .with_icon(icon::app_icon()),
        renderer: eframe::Renderer::Wgpu,
        // Named here so that the file eframe reads is the one `SpecularApp::new` inspects.
        persistence_path: persistence::storage_file(),
        ..Default::default()
    };
    if drag_probe::enabled() {
        // The drag benchmark drags at the screen's pixels: the window at its corner.
        options.viewport = options.viewport.with_position([0.0, 0.0]);
    }
    options.wgpu_options.wgpu_setup =
        with_app_device(eframe::egui_wgpu::WgpuSetup::CreateNew(setup));
    Ok(options)
}

/// `setup` asking for the device the app wants (its adapter's limits, timestamp queries where
/// offered): for the window, and for tests and examples that drive the app headless, so that the
/// app times itself there as it does for users.
#[must_use]
pub fn with_app_device(setup: eframe::egui_wgpu::WgpuSetup) -> eframe::egui_wgpu::WgpuSetup {
    match setup {
        eframe::egui_wgpu::WgpuSetup::CreateNew(mut new) => {
            new.device_descriptor = Arc::new(context::device_descriptor);
            eframe::egui_wgpu::WgpuSetup::CreateNew(new)
        }
        existing @ eframe::egui_wgpu::WgpuSetup::Existing(_) => existing,
    }
}

/// Runs the app in a window until it is closed.
///
/// # Errors
/// One message naming the fix when there is no adapter or no display.
pub fn run_native() -> anyhow::Result<()> {
    let options = native_options()?;
    eframe::run_native(
        persistence::APP_ID,
        options,
        Box::new(|cc| Ok(Box::new(SpecularApp::new(cc)))),
    )
    .map_err(|e| match e {
        eframe::Error::Wgpu(_) => anyhow::anyhow!(
            "{}",
            GpuError::NoAdapter {
                tried: context::backend_names(
                    context::backends_from_env().unwrap_or(wgpu::Backends::all())
                )
            }
        ),
        eframe::Error::Winit(_) | eframe::Error::WinitEventLoop(_) => anyhow::anyhow!(
            "cannot open a window ({e}); run it on a desktop (or under Xvfb), or render \
             headless with `specular-lab render --out FILE.png`"
        ),
        other @ eframe::Error::AppCreation(_) => anyhow::anyhow!("{other}"),
    })
}
