//! Keeping what was found: open and save scenes (through the desktop's file dialog or a typed
//! path), recent scenes, drag-and-drop, image exports at any resolution, a whole-window
//! screenshot and the plot data as CSV. Every PNG carries its scene; nothing existing is
//! overwritten without a confirmation (the file dialog's own, or ours for a typed path).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use eframe::egui;

use crate::analysis::PLOT_POINTS;
use crate::analysis::{falloff, profile};
use crate::bounded_read::read_head;
use crate::export;
use crate::scene::presets;
use crate::scene::{Scene, ViewMode};
use crate::scene_io::png_scene;
use crate::scene_io::scene_file;
use crate::scene_io::scene_source;
use crate::shading::Model;

use super::dialogs::{DialogPurpose, DialogRequest, FileDialogs};
use super::panel_env::{PanelEnv, PanelRequest, PanelSection};

/// How many recent scenes the list keeps.
const RECENT: usize = 8;

/// The file controls' state; `recent`, `path_text` and `export_size` persist across runs.
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct FileState {
    /// The path field: where Open reads and Save as writes.
    pub path_text: String,
    /// The open document: the file the scene came from or was last saved to, where Save
    /// writes. Only a successful Open or Save changes it; the path field never does.
    pub current: Option<PathBuf>,
    /// Recently opened or saved scenes, newest first.
    pub recent: Vec<PathBuf>,
    /// Size of "Export image", independent of the window.
    pub export_size: [u32; 2],
    /// Whether side-by-side and wipe exports carry the model names and the divider (on by
    /// default; see `export_labels`).
    pub export_labels: bool,
    /// A Save as that waits for the user to confirm overwriting.
    #[serde(skip)]
    pub pending_overwrite: Option<PathBuf>,
    /// An Open waiting for the user's word on the open document's unsaved changes (the app
    /// asks, as on close): what to open.
    #[serde(skip)]
    pub pending_open: Option<String>,
    /// The scene as the open document holds it, once known: set by Open and Save, read from
    /// the file once after a restart (None when it cannot be read).
    #[serde(skip)]
    saved: SavedScene,
    #[serde(skip)]
    window_shot: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
}

impl Default for FileState {
    fn default() -> Self {
        Self {
            path_text: String::new(),
            current: None,
            recent: Vec::new(),
            export_size: [3840, 2160],
            export_labels: true,
            pending_overwrite: None,
            pending_open: None,
            saved: SavedScene::Unknown,
            window_shot: Arc::default(),
        }
    }
}

/// What is known of the open document's contents.
#[derive(Default)]
enum SavedScene {
    /// Not read yet (after a restart the document is known by name only).
    #[default]
    Unknown,
    /// The file cannot be read: every scene differs from it.
    Unreadable,
    /// The scene the file holds, as last opened or saved.
    Known(Scene),
}

impl FileState {
    fn remember(&mut self, path: &Path) {
        let path = path.to_path_buf();
        self.recent.retain(|p| *p != path);
        self.recent.insert(0, path);
        self.recent.truncate(RECENT);
    }

    /// The open document as the user sees it named: its path, or "unsaved" when the scene came
    /// from no scene file (a preset, a PNG, the start).
    #[must_use]
    pub fn document_name(&self) -> String {
        self.current
            .as_ref()
            .map_or_else(|| "unsaved".to_owned(), |p| p.display().to_string())
    }

    /// Whether `scene` differs from the open document as last opened or saved (false without
    /// a document: the session itself is kept by eframe's storage).
    pub fn has_unsaved_changes(&mut self, scene: &Scene) -> bool {
        let Some(path) = &self.current else {
            return false;
        };
        if matches!(self.saved, SavedScene::Unknown) {
            // After a restart the document is known by name only: read it once.
            self.saved =
                scene_file::load_scene(path).map_or(SavedScene::Unreadable, SavedScene::Known);
        }
        match &self.saved {
            SavedScene::Known(saved) => saved != scene,
            SavedScene::Unknown | SavedScene::Unreadable => true,
        }
    }

    /// The window's title: the open document's file name, `*` when `scene` has changes the
    /// file does not, then the app's name.
    pub fn window_title(&mut self, scene: &Scene) -> String {
        let changed = self.has_unsaved_changes(scene);
        match self.current.as_ref().and_then(|p| p.file_name()) {
            Some(name) => format!(
                "{}{} — specular-lab",
                name.to_string_lossy(),
                if changed { " *" } else { "" }
            ),
            None => "unsaved scene — specular-lab".to_owned(),
        }
    }

    /// Saves the open document (Save); an error when there is none.
    ///
    /// # Errors
    /// No document, or the writer's message.
    pub fn save_document(&mut self, scene: &Scene) -> Result<String, String> {
        let path = self
            .current
            .clone()
            .ok_or_else(|| "no document yet: Save as names one".to_owned())?;
        self.save(&path, scene, true)
    }

    /// Opens a scene file (.toml), an exported PNG or a preset name into `scene`.
    ///
    /// # Errors
    /// The loader's message, naming the file, line, column and field, and the document that
    /// stays open (a failed Open changes nothing).
    pub fn open(&mut self, arg: &str, scene: &mut Scene) -> Result<String, String> {
        let loaded = scene_source::resolve_scene_arg(arg)
            .map_err(|e| format!("{e} (still open: {})", self.document_name()))?;
        *scene = loaded;
        let path = Path::new(arg);
        if path.exists() {
            // The signature alone: the file was read (with its bound) by the loader already.
            let is_png = read_head(path, 8).is_some_and(|head| png_scene::looks_like_png(&head));
            self.remember(path);
            // Saving an opened PNG must not write TOML over it: only a .toml becomes current.
            self.current = (!is_png).then(|| path.to_path_buf());
            self.saved = SavedScene::Known(scene.clone());
        } else {
            self.current = None;
        }
        arg.clone_into(&mut self.path_text);
        Ok(format!("opened {arg}"))
    }

    /// Opens `arg` as [`Self::open`] does, unless the open document has changes that are not
    /// saved: then the Open waits in [`Self::pending_open`] until the user says save, discard
    /// or cancel (the app asks, as it does on close).
    ///
    /// # Errors
    /// As [`Self::open`].
    pub fn open_asking(&mut self, arg: &str, scene: &mut Scene) -> Result<String, String> {
        if self.has_unsaved_changes(scene) {
            self.pending_open = Some(arg.to_owned());
            return Ok(format!(
                "{} has changes that are not saved: asking before opening {arg}",
                self.document_name()
            ));
        }
        self.open(arg, scene)
    }

    /// Saves `scene` as TOML at `path`; `overwrite` only after the user confirmed.
    ///
    /// # Errors
    /// The writer's message; nothing is left half-written.
    pub fn save(&mut self, path: &Path, scene: &Scene, overwrite: bool) -> Result<String, String> {
        scene_file::save_scene(path, scene, overwrite).map_err(|e| e.to_string())?;
        self.current = Some(path.to_path_buf());
        self.saved = SavedScene::Known(scene.clone());
        self.path_text = path.display().to_string();
        self.remember(path);
        Ok(format!("saved {}", path.display()))
    }

    /// Save as: to the path field; asks first when the file exists.
    fn save_as(&mut self, scene: &Scene) -> Result<String, String> {
        let text = self.path_text.trim();
        if text.is_empty() {
            return Err("type a file name into the path field first".to_owned());
        }
        let path = PathBuf::from(text);
        if path.exists() {
            self.pending_overwrite = Some(path.clone());
            return Ok(format!("{} exists: confirm to overwrite", path.display()));
        }
        self.save(&path, scene, false)
    }

    /// The folder a dialog starts in: the open document's, else the working folder.
    fn dialog_folder(&self, folder: &Path) -> PathBuf {
        self.current
            .as_ref()
            .and_then(|p| p.parent())
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(folder)
            .to_path_buf()
    }

    /// The overwrite confirmation of a pending Save as, if any; returns the save's message once
    /// the user confirmed.
    fn overwrite_prompt(&mut self, ui: &mut egui::Ui, scene: &Scene) -> Option<String> {
        let path = self.pending_overwrite.clone()?;
        let mut message = None;
        // Wrapped: a long path must not push the buttons out of the panel's fixed width.
        ui.horizontal_wrapped(|ui| {
            ui.colored_label(
                egui::Color32::YELLOW,
                format!("Overwrite {}?", path.display()),
            );
            if ui.button("Overwrite").clicked() {
                self.pending_overwrite = None;
                message = Some(self.save(&path, scene, true).unwrap_or_else(|e| e));
            }
            if ui.button("Cancel").clicked() {
                self.pending_overwrite = None;
            }
        });
        message
    }

    /// The Save as… dialog, starting in `start` with the open document's name (or
    /// `scene.toml`): the button's and Ctrl+Shift+S's.
    pub(super) fn save_as_request(&self, start: &Path) -> DialogRequest {
        let name = self.current.as_ref().and_then(|p| p.file_name());
        let name = name.map_or_else(
            || "scene.toml".to_owned(),
            |n| n.to_string_lossy().into_owned(),
        );
        DialogRequest {
            purpose: DialogPurpose::SaveSceneAs,
            folder: Some(start.to_path_buf()),
            file_name: Some(name),
        }
    }

    /// The Save as… dialog as [`Self::save_as_request`], starting where the section's dialogs
    /// start (the open document's folder, else `folder`).
    pub(super) fn save_as_request_in(&self, folder: &Path) -> DialogRequest {
        self.save_as_request(&self.dialog_folder(folder))
    }

    /// The document's rows: Open…, Save and Save as… (dialogs starting in `start`), then the
    /// typed path with its Open and Save as; returns a message for the status line.
    fn document_rows(
        &mut self,
        ui: &mut egui::Ui,
        scene: &mut Scene,
        dialogs: &mut FileDialogs,
        start: &Path,
    ) -> Option<String> {
        let mut message = None;
        // The open document, named where Save is: the path field below is only what
        // Open reads and Save as writes, and may name another file.
        ui.label(format!("Document: {}", self.document_name()));
        // Wrapped, as every row of buttons in the panel: at the panel's narrowest a button goes
        // to the next row instead of past the edge.
        ui.horizontal_wrapped(|ui| {
            let request = |purpose, file_name| DialogRequest {
                purpose,
                folder: Some(start.to_path_buf()),
                file_name,
            };
            dialogs.button(ui, "Open…", || request(DialogPurpose::OpenScene, None));
            let save = ui
                .add_enabled(self.current.is_some(), egui::Button::new("Save"))
                .on_hover_text(format!("Writes {} (Ctrl+S)", self.document_name()))
                .on_disabled_hover_text("No document yet: Save as names one");
            if save.clicked() {
                // Save writes back to the file being edited: that is what it means.
                message = Some(self.save_document(scene).unwrap_or_else(|e| e));
            }
            dialogs.button(ui, "Save as…", || self.save_as_request(start));
        });
        // The typed way, for presets and wherever there is no file dialog.
        ui.horizontal(|ui| {
            let label = ui.label("Path");
            ui.add(
                egui::TextEdit::singleline(&mut self.path_text)
                    .hint_text("scene.toml, an exported .png, or a preset")
                    .desired_width(f32::INFINITY),
            )
            .labelled_by(label.id);
        });
        ui.horizontal_wrapped(|ui| {
            if ui.button("Open").clicked() {
                let arg = self.path_text.trim().to_owned();
                let opened = self.open_asking(&arg, scene);
                if opened.is_ok() {
                    dialogs.forget_hint(DialogPurpose::OpenScene);
                }
                message = Some(opened.unwrap_or_else(|e| e));
            }
            if ui.button("Save as").clicked() {
                let saved = self.save_as(scene);
                if saved.is_ok() {
                    dialogs.forget_hint(DialogPurpose::SaveSceneAs);
                }
                message = Some(saved.unwrap_or_else(|e| e));
            }
        });
        dialogs.show_status(ui, |p| {
            matches!(p, DialogPurpose::OpenScene | DialogPurpose::SaveSceneAs)
        });
        message
    }

    /// The export rows: the size, Export image… (a dialog) and Export to folder (a new name in
    /// `folder`); returns the export asked for.
    fn export_rows(
        &mut self,
        ui: &mut egui::Ui,
        dialogs: &mut FileDialogs,
        folder: &Path,
        mode: ViewMode,
    ) -> Option<PanelRequest> {
        let mut action = None;
        if super::export_labels::has_labels(mode) {
            ui.checkbox(&mut self.export_labels, "Labels and divider")
                .on_hover_text("Exports carry the model names and the divider, as the view shows");
        }
        ui.horizontal(|ui| {
            let width = ui.label("Export size");
            ui.add(egui::DragValue::new(&mut self.export_size[0]).range(1..=16384))
                .labelled_by(width.id);
            let height = ui.label("×");
            ui.add(egui::DragValue::new(&mut self.export_size[1]).range(1..=16384))
                .labelled_by(height.id);
        });
        ui.horizontal_wrapped(|ui| {
            let size = self.export_size;
            dialogs.button(ui, "Export image…", || DialogRequest {
                purpose: DialogPurpose::ExportImage(size),
                folder: Some(folder.to_path_buf()),
                file_name: Some(format!("specular-lab-{}x{}.png", size[0], size[1])),
            });
            let to_folder = ui
                .button("Export to folder")
                .on_hover_text(format!("Writes a new PNG in {}", folder.display()));
            if to_folder.clicked() {
                action = Some(PanelRequest::ExportToFolder(size));
            }
        });
        dialogs.show_status(ui, |p| matches!(p, DialogPurpose::ExportImage(_)));
        action
    }
}

impl PanelSection for FileState {
    /// The file section: the document (Open…, Save, Save as…, the typed path), presets,
    /// recent scenes, exports, the window screenshot and the plot CSV.
    fn ui(&mut self, ui: &mut egui::Ui, env: &mut PanelEnv<'_>) {
        let scene = &mut *env.scene;
        let dialogs = &mut *env.dialogs;
        let folder = env.folder;
        let mut message = None;
        let mut action = None;
        let start = self.dialog_folder(folder);
        egui::CollapsingHeader::new("Scene file and export")
            .default_open(false)
            .show(ui, |ui| {
                if let Some(done) = self.document_rows(ui, scene, dialogs, &start) {
                    message = Some(done);
                }
                if let Some(confirmed) = self.overwrite_prompt(ui, scene) {
                    message = Some(confirmed);
                }
                ui.horizontal_wrapped(|ui| {
                    ui.label("Presets:");
                    for p in presets::PRESETS {
                        if ui.button(p.title).on_hover_text(p.description).clicked() {
                            message = Some(self.open_asking(p.name, scene).unwrap_or_else(|e| e));
                        }
                    }
                });
                if !self.recent.is_empty() {
                    ui.label("Recent:");
                    for path in self.recent.clone() {
                        let name = path.display().to_string();
                        if ui.small_button(&name).clicked() {
                            message = Some(self.open_asking(&name, scene).unwrap_or_else(|e| e));
                        }
                    }
                }
                ui.separator();
                if let Some(asked) = self.export_rows(ui, dialogs, folder, scene.view.mode) {
                    action = Some(asked);
                }
                ui.horizontal_wrapped(|ui| {
                    if ui.button("Window screenshot").clicked() {
                        let slot = Arc::clone(&self.window_shot);
                        let ctx = ui.ctx().clone();
                        ui.ctx()
                            .send_viewport_cmd(egui::ViewportCommand::Screenshot(
                                egui::ScreenshotCallback::new(move |image| {
                                    if let Ok(mut slot) = slot.lock() {
                                        *slot = Some(image);
                                    }
                                    ctx.request_repaint();
                                }),
                            ));
                        message = Some("taking a window screenshot…".to_owned());
                    }
                    if ui.button("Export plot CSV").clicked() {
                        message = Some(match write_plot_csv(folder, scene) {
                            Ok((a, b)) => format!("saved {} and {}", a.display(), b.display()),
                            Err(e) => format!("CSV export failed: {e}"),
                        });
                    }
                });
            });
        if let Some(shot) = self.window_shot.lock().ok().and_then(|mut s| s.take()) {
            message = Some(match save_window_shot(folder, &shot, scene) {
                Ok(path) => format!("saved {}", path.display()),
                Err(e) => format!("window screenshot failed: {e}"),
            });
        }
        if let Some(message) = message {
            env.say(message);
        }
        env.requests.extend(action);
    }
}

/// Opens a file dropped on the window, if any; model files (`.wgsl`, `.glsl`) are left to the model
/// files' section ([`super::model_files::is_model_file`]).
pub fn handle_drop(ui: &egui::Ui, files: &mut FileState, scene: &mut Scene) -> Option<String> {
    let dropped = ui.input(|i| i.raw.dropped_files.clone());
    let path = dropped
        .iter()
        .map(|d| d.path().to_path_buf())
        .find(|p| !super::model_files::is_model_file(p))?;
    let arg = path.display().to_string();
    Some(files.open_asking(&arg, scene).unwrap_or_else(|e| e))
}

/// Writes a PNG with the scene in its text chunk at `path`, replacing a file there.
///
/// # Errors
/// When the scene cannot be encoded or the write fails.
pub fn save_png_at(path: &Path, image: &image::RgbaImage, scene: &Scene) -> anyhow::Result<()> {
    let bytes = png_scene::encode_png_with_scene(image, scene)?;
    Ok(export::write_atomic(path, &bytes, true)?)
}

/// Writes a PNG with the scene in its text chunk into `folder` under a new name.
///
/// # Errors
/// When the scene cannot be encoded or the write fails.
pub fn save_png_new_name(
    folder: &Path,
    stem: &str,
    image: &image::RgbaImage,
    scene: &Scene,
) -> anyhow::Result<PathBuf> {
    let bytes = png_scene::encode_png_with_scene(image, scene)?;
    Ok(export::write_new_name(folder, stem, "png", &bytes)?)
}

/// A plot's export: its chart as a PNG carrying the scene and its values as CSV, each under a
/// new name `stem`-N in `folder`, as the other plots' exports are named; returns both paths.
///
/// # Errors
/// When the scene cannot be encoded or a write fails.
pub fn save_plot(
    folder: &Path,
    stem: &str,
    image: &image::RgbaImage,
    csv: &str,
    scene: &Scene,
) -> anyhow::Result<(PathBuf, PathBuf)> {
    let png = save_png_new_name(folder, stem, image, scene)?;
    let csv = export::write_new_name(folder, stem, "csv", csv.as_bytes())?;
    Ok((png, csv))
}

fn save_window_shot(
    folder: &Path,
    shot: &egui::ColorImage,
    scene: &Scene,
) -> anyhow::Result<PathBuf> {
    let [w, h] = shot.size;
    let pixels: Vec<u8> = shot
        .pixels
        .iter()
        .flat_map(egui::Color32::to_array)
        .collect();
    let image = image::RgbaImage::from_raw(w as u32, h as u32, pixels)
        .ok_or_else(|| anyhow::anyhow!("the screenshot has the wrong size"))?;
    save_png_new_name(folder, "specular-lab-window", &image, scene)
}

/// The plots' data as CSV: the angular falloff (angle, phong, blinn-phong) and the floor profile
/// (position, phong, blinn-phong), each model evaluated on the union of both curves' samples.
#[must_use]
pub fn plot_csv(scene: &Scene) -> (String, String) {
    let normalized = scene.material.normalized;
    let n = |m: Model| f64::from(scene.material.shininess(m));
    let xs = |curves: [falloff::Curve; 2]| {
        let mut xs: Vec<f64> = curves
            .iter()
            .flat_map(|c| c.points.iter().map(|p| p[0]))
            .collect();
        xs.sort_by(f64::total_cmp);
        xs.dedup();
        xs
    };
    let angles = xs(Model::ALL.map(|m| falloff::angular_falloff(m, n(m), normalized, PLOT_POINTS)));
    let mut angular = String::from("angle_deg,phong,blinn_phong\n");
    for a in angles {
        let p = falloff::angular_value(Model::Phong, a, n(Model::Phong), normalized);
        let b = falloff::angular_value(Model::BlinnPhong, a, n(Model::BlinnPhong), normalized);
        let _ = writeln!(angular, "{a},{p},{b}");
    }
    let positions = xs(Model::ALL.map(|m| profile::floor_profile(scene, m, PLOT_POINTS)));
    let mut profile = String::from("position,phong,blinn_phong\n");
    for s in positions {
        let p = profile::profile_value(scene, Model::Phong, s);
        let b = profile::profile_value(scene, Model::BlinnPhong, s);
        let _ = writeln!(profile, "{s},{p},{b}");
    }
    (angular, profile)
}

fn write_plot_csv(folder: &Path, scene: &Scene) -> anyhow::Result<(PathBuf, PathBuf)> {
    let (angular, profile) = plot_csv(scene);
    let a = export::write_new_name(folder, "specular-lab-angular", "csv", angular.as_bytes())?;
    let b = export::write_new_name(folder, "specular-lab-profile", "csv", profile.as_bytes())?;
    Ok((a, b))
}
