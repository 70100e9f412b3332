//! The "Model files" section: users' lobes in WGSL, GLSL or BRDF Explorer .brdf files loaded by
//! dialog, typed path or drop (at most [`MAX_MODEL_FILES`]), each with its language and what it
//! returns, their parameters as sliders (a .brdf bool a checkbox, a colour a colour picker)
//! while a shown model uses them, and hot reload: each loaded file's folder is watched
//! (`notify`, not recursive: editors replace a file on save), a changed file is read again, and
//! a broken save keeps the last good version with its message (`file:line:col: ...`) shown.
//!
//! The scene holds what is loaded (`Scene::model_files`: paths and values), so undo, scene
//! files and PNG exports carry it; this section keeps the checked files themselves, keyed by
//! the scene's entries.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::sync::{Arc, mpsc};

use eframe::egui;
use notify::Watcher as _;

use super::choice_labels::{Resolved, file_color};
use super::dialogs::{DialogPurpose, DialogRequest};
use super::panel_env::{PanelEnv, PanelRequest, PanelSection};
use crate::model_file::{self, ModelFile, ParamKind, ParamScale};
use crate::scene::{MAX_MODEL_FILES, ModelChoice, ModelFileRef, Scene, ViewMode};

/// Whether `path` names a model file (`.wgsl` or `.glsl`), which a drop loads as a model, not
/// a scene.
#[must_use]
pub fn is_model_file(path: &Path) -> bool {
    model_file::is_model_path(path)
}

/// One loaded model file.
struct Entry {
    /// The path as the scene names it.
    path: PathBuf,
    /// The absolute path, which change events name.
    absolute: PathBuf,
    /// Whether the scene carries its source (a dropped PNG): used as carried, not watched.
    carried: bool,
    /// The last version that checked.
    good: Option<ModelFile>,
    /// Why the file on disk cannot be used now, if it cannot.
    error: Option<String>,
}

/// The model files' section: checked files, the watcher, the typed path.
#[derive(Default)]
pub struct ModelFiles {
    entries: Vec<Entry>,
    // Shared with the panel's sections for the frame (see `shared`).
    resolved: Arc<Resolved>,
    /// The typed path of "Load".
    pub path_text: String,
    /// What the last load, reload or refusal said, and whether it was a failure.
    message: Option<(String, bool)>,
    watcher: Option<notify::RecommendedWatcher>,
    watched: BTreeSet<PathBuf>,
    events: Option<mpsc::Receiver<notify::Result<notify::Event>>>,
    reloads: u64,
    /// What a reload changed since the app last asked (a file broke, or was fixed or changed),
    /// for the status line: a message there belongs to the file's state now.
    news: Option<String>,
}

fn absolute(path: &Path) -> PathBuf {
    let path = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    // The folder as the file system names it (events carry the real path).
    match (path.parent(), path.file_name()) {
        (Some(folder), Some(name)) => folder
            .canonicalize()
            .map_or_else(|_| path.clone(), |f| f.join(name)),
        _ => path,
    }
}

impl ModelFiles {
    /// The scene's model files checked, `[i]` for `scene.model_files[i]` (see [`Resolved`]).
    #[must_use]
    pub fn resolved(&self) -> &Resolved {
        &self.resolved
    }

    /// The same as [`Self::resolved`], shared: what the panel's sections read while this
    /// section is drawn.
    #[must_use]
    pub fn shared(&self) -> Arc<Resolved> {
        Arc::clone(&self.resolved)
    }

    /// What the section said last (a load, reload, refusal or error), for the status line.
    #[must_use]
    pub fn message(&self) -> Option<&str> {
        self.message.as_ref().map(|(text, _)| text.as_str())
    }

    /// Says `result` in the section (an error in red) and returns its text.
    pub fn say(&mut self, result: Result<String, String>) -> String {
        let (text, failed) = match result {
            Ok(text) => (text, false),
            Err(text) => (text, true),
        };
        self.message = Some((text.clone(), failed));
        text
    }

    /// The checked version of `scene.model_files[index]` with its label ("1. GGX"), for its
    /// model check.
    #[must_use]
    pub fn checked(&self, index: usize) -> Option<(String, ModelFile)> {
        let file = self.entries.get(index)?.good.clone()?;
        Some((format!("{}. {}", index + 1, file.header.name), file))
    }

    /// What reloads changed since the last call (a file broke, was fixed or changed), taken
    /// once: for the status line, whose message must not outlive the state it describes.
    pub fn take_news(&mut self) -> Option<String> {
        self.news.take()
    }

    /// How many times a watched file was read again after a change on disk.
    #[must_use]
    pub fn reloads(&self) -> u64 {
        self.reloads
    }

    /// The error of `scene.model_files[index]` on disk now, if any (a good version may still
    /// be shown).
    #[must_use]
    pub fn error(&self, index: usize) -> Option<&str> {
        self.entries.get(index).and_then(|e| e.error.as_deref())
    }

    /// Loads the model file at `path` into `scene` (checked first: a bad file is refused with
    /// its `file:line:col` message) and shows it: in single view, and on the right of side by
    /// side and wipe.
    ///
    /// # Errors
    /// The fifth file, a file loaded already, or the file's own error.
    pub fn add(&mut self, path: &Path, scene: &mut Scene) -> Result<String, String> {
        if scene.model_files.len() >= MAX_MODEL_FILES {
            return Err(format!(
                "{} not loaded: at most {MAX_MODEL_FILES} model files at once; remove one first",
                path.display()
            ));
        }
        let wanted = absolute(path);
        if let Some(index) = self.entries.iter().position(|e| e.absolute == wanted) {
            return Err(format!(
                "{} is loaded already (model file {})",
                path.display(),
                index + 1
            ));
        }
        let file = model_file::load_model_file(path).map_err(|e| e.to_string())?;
        let index = scene.model_files.len();
        let name = file.header.name.clone();
        scene.model_files.push(ModelFileRef {
            path: path.to_path_buf(),
            params: file
                .header
                .params
                .iter()
                .map(|p| (p.name.clone(), p.default))
                .collect(),
            source: None,
            specular_scale: crate::scene::unit_specular_scale(),
        });
        scene.shown_model_file = Some(index);
        if scene.view.mode != ViewMode::Single {
            scene.view.right = ModelChoice::File(index);
        }
        self.entries.push(Entry {
            path: path.to_path_buf(),
            absolute: wanted,
            carried: false,
            good: Some(file),
            error: None,
        });
        Ok(format!("loaded model file {}: {name}", path.display()))
    }

    /// Brings the checked files in line with `scene` (a file opened, undone or restored is read
    /// here), takes the watcher's news (a changed file is read again, a broken one keeps its
    /// last good version) and resolves the values for the renderer. `ctx` is woken by changes.
    pub fn sync(&mut self, ctx: &egui::Context, scene: &Scene) {
        let mut entries = Vec::with_capacity(scene.model_files.len());
        for reference in &scene.model_files {
            let carried = reference.source.is_some();
            let kept = self
                .entries
                .iter()
                .position(|e| e.path == reference.path && e.carried == carried);
            let entry = match kept {
                Some(i) => self.entries.swap_remove(i),
                None => load_entry(reference),
            };
            entries.push(entry);
        }
        self.entries = entries;
        self.watch(ctx);
        self.take_changes();
        self.resolved = Arc::new(
            self.entries
                .iter()
                .zip(&scene.model_files)
                .map(|(entry, reference)| {
                    entry
                        .good
                        .as_ref()
                        .map(|file| (file.clone(), values(file, reference)))
                })
                .collect(),
        );
    }

    /// Watches the folder of every loaded file that is read from disk.
    fn watch(&mut self, ctx: &egui::Context) {
        let folders: BTreeSet<PathBuf> = self
            .entries
            .iter()
            .filter(|e| !e.carried)
            .filter_map(|e| e.absolute.parent().map(Path::to_path_buf))
            .collect();
        if folders == self.watched {
            return;
        }
        if self.watcher.is_none() {
            let (sender, receiver) = mpsc::channel();
            let ctx = ctx.clone();
            let handler = move |event: notify::Result<notify::Event>| {
                // Reading a file in a watched folder (this app's own loads, other programs) is
                // no change: it neither wakes the window nor queues an event.
                if event.as_ref().is_ok_and(|e| e.kind.is_access()) {
                    return;
                }
                let _ = sender.send(event);
                ctx.request_repaint();
            };
            match notify::recommended_watcher(handler) {
                Ok(watcher) => {
                    self.watcher = Some(watcher);
                    self.events = Some(receiver);
                }
                Err(e) => {
                    self.say(Err(format!("model files are not reloaded on save: {e}")));
                    self.watched = folders;
                    return;
                }
            }
        }
        let Some(watcher) = &mut self.watcher else {
            return;
        };
        for gone in self.watched.difference(&folders) {
            let _ = watcher.unwatch(gone);
        }
        for new in folders.difference(&self.watched) {
            if let Err(e) = watcher.watch(new, notify::RecursiveMode::NonRecursive) {
                self.message = Some((
                    format!(
                        "{} is not watched, its model files are not reloaded on save: {e}",
                        new.display()
                    ),
                    true,
                ));
            }
        }
        self.watched = folders;
    }

    /// Reads again each loaded file a change event names.
    fn take_changes(&mut self) {
        let Some(events) = &self.events else {
            return;
        };
        let mut changed = BTreeSet::new();
        while let Ok(event) = events.try_recv() {
            let Ok(event) = event else {
                continue;
            };
            if event.kind.is_access() {
                continue;
            }
            changed.extend(event.paths);
        }
        for entry in &mut self.entries {
            if entry.carried || !changed.contains(&entry.absolute) {
                continue;
            }
            self.reloads += 1;
            match model_file::load_model_file(&entry.path) {
                Ok(file) => {
                    // A new version, or the last good one saved back over a broken save: either
                    // way the error shown is gone with its cause.
                    let changed =
                        entry.good.as_ref().map(|g| g.content_hash) != Some(file.content_hash);
                    if changed || entry.error.is_some() {
                        let text = format!("reloaded {}", entry.path.display());
                        self.message = Some((text.clone(), false));
                        self.news = Some(text);
                    }
                    entry.good = Some(file);
                    entry.error = None;
                }
                Err(e) => {
                    let text = e.to_string();
                    let kept = if entry.good.is_some() {
                        " (the last good version stays)"
                    } else {
                        ""
                    };
                    self.message = Some((format!("{text}{kept}"), true));
                    self.news = Some(format!("{text}{kept}"));
                    entry.error = Some(text);
                }
            }
        }
    }

    /// The controls of each model file the view shows: a slider per number (log rails for
    /// `log`), a checkbox per bool, a colour picker per colour (its three channels).
    fn param_sliders(&self, ui: &mut egui::Ui, scene: &mut Scene) {
        for choice in scene.choices_shown() {
            let ModelChoice::File(index) = choice else {
                continue;
            };
            let Some(file) = self.entries.get(index).and_then(|e| e.good.as_ref()) else {
                continue;
            };
            let Some(reference) = scene.model_files.get_mut(index) else {
                continue;
            };
            for decl in &file.header.params {
                let value = reference
                    .params
                    .entry(decl.name.clone())
                    .or_insert(decl.default);
                *value = value.clamp(decl.min, decl.max);
            }
            let params = &mut reference.params;
            for decl in &file.header.params {
                let label = |name: &str| {
                    egui::RichText::new(format!("{}: {name}", file.header.name))
                        .color(file_color(index))
                };
                match &decl.kind {
                    ParamKind::Float => {
                        let Some(value) = params.get_mut(&decl.name) else {
                            continue;
                        };
                        // The name on its own row, wrapped: beside the slider a long model name
                        // would push the slider's number past the panel's edge.
                        let name = ui.label(label(&decl.name));
                        let slider = ui
                            .add(
                                egui::Slider::new(value, decl.min..=decl.max)
                                    .logarithmic(decl.scale == ParamScale::Log)
                                    .clamping(egui::SliderClamping::Always),
                            )
                            .labelled_by(name.id);
                        // The first shown model file's first slider: what the drag benchmark
                        // drags.
                        super::drag_probe::note(
                            ui.ctx(),
                            || "model parameter".to_owned(),
                            slider.rect,
                        );
                    }
                    ParamKind::Bool => {
                        let Some(value) = params.get_mut(&decl.name) else {
                            continue;
                        };
                        let mut on = *value != 0.0;
                        if ui.checkbox(&mut on, label(&decl.name)).changed() {
                            *value = f64::from(u8::from(on));
                        }
                    }
                    // One picker for the three channels, shown at the first.
                    ParamKind::Color { colour, channel: 0 } => {
                        colour_picker(ui, params, colour, label(colour));
                    }
                    ParamKind::Color { .. } => {}
                }
            }
            // Set by a fit's "also match the peak"; shown while it scales the floor.
            if (reference.specular_scale - 1.0).abs() > f64::EPSILON {
                ui.horizontal_wrapped(|ui| {
                    ui.colored_label(
                        file_color(index),
                        format!(
                            "{}: specular ×{:.4} on the floor",
                            file.header.name, reference.specular_scale
                        ),
                    )
                    .on_hover_text(
                        "Set by a fit's \"also match the peak\"; the floor profile follows it, \
                         the falloff and polar plots and the model check show the model as its \
                         file defines it",
                    );
                    if ui.small_button("×1").clicked() {
                        reference.specular_scale = 1.0;
                    }
                });
            }
        }
    }
}

/// The colour picker of the colour `colour` (its channels `colour_r`, `_g`, `_b` in `params`).
fn colour_picker(
    ui: &mut egui::Ui,
    params: &mut std::collections::BTreeMap<String, f64>,
    colour: &str,
    label: egui::RichText,
) {
    let names = ["r", "g", "b"].map(|c| format!("{colour}_{c}"));
    let mut rgb = names
        .clone()
        .map(|n| params.get(&n).copied().unwrap_or(0.0) as f32);
    ui.horizontal_wrapped(|ui| {
        let changed = egui::color_picker::color_edit_button_rgb(ui, &mut rgb).changed();
        ui.label(label);
        if changed {
            for (name, value) in names.into_iter().zip(rgb) {
                params.insert(name, f64::from(value).clamp(0.0, 1.0));
            }
        }
    });
}

impl PanelSection for ModelFiles {
    /// The section: the loaded files (each removable, with its error, and Check…), Load by
    /// typed path or dialog, and the sliders of the shown models' parameters.
    fn ui(&mut self, ui: &mut egui::Ui, env: &mut PanelEnv<'_>) {
        let scene = &mut *env.scene;
        let dialogs = &mut *env.dialogs;
        let mut said = None;
        let mut remove = None;
        // Closed until used: the list and Load take no room from the controls below.
        let header = egui::CollapsingHeader::new(format!(
            "Model files ({} of {MAX_MODEL_FILES})",
            scene.model_files.len()
        ))
        // One id whatever the count, so that loading a file leaves it open.
        .id_salt("model files section")
        .default_open(false);
        header.show(ui, |ui| {
            for (index, reference) in scene.model_files.iter().enumerate() {
                let entry = self.entries.get(index);
                let name = entry
                    .and_then(|e| e.good.as_ref())
                    .map_or_else(|| "(not loaded)".to_owned(), |f| f.header.name.clone());
                ui.horizontal_wrapped(|ui| {
                    if ui
                        .add_enabled(
                            entry.is_some_and(|e| e.good.is_some()),
                            egui::Button::new("Check…").small(),
                        )
                        .on_hover_text(
                            "NaN/Inf, negatives, bound, reciprocity, albedo, falloff, on the GPU",
                        )
                        .clicked()
                    {
                        env.requests.push(PanelRequest::CheckModel(index));
                    }
                    if ui.small_button("Remove").clicked() {
                        remove = Some(index);
                    }
                    // The buttons first: a long name is cut short, not the buttons pushed out.
                    ui.add(
                        egui::Label::new(
                            egui::RichText::new(format!("{}. {name}", index + 1))
                                .color(file_color(index)),
                        )
                        .truncate(),
                    )
                    .on_hover_text(reference.path.display().to_string());
                });
                if let Some(file) = entry.and_then(|e| e.good.as_ref()) {
                    // What the value is decides how the floor lights it: say it.
                    ui.weak(details(file));
                }
                if let Some(error) = entry.and_then(|e| e.error.as_deref()) {
                    ui.colored_label(egui::Color32::LIGHT_RED, error);
                }
            }
            if let Some(index) = remove {
                let path = scene.model_files[index].path.display().to_string();
                scene.remove_model_file(index);
                said = Some(self.say(Ok(format!("removed model file {path}"))));
            }
            // Wrapped: in the panel's width Browse… goes to the next row instead of under the
            // scroll bar.
            ui.horizontal_wrapped(|ui| {
                let label = ui.label("WGSL, GLSL or .brdf file");
                let field = ui
                    .add(
                        egui::TextEdit::singleline(&mut self.path_text)
                            .hint_text("mylobe.wgsl")
                            .desired_width(110.0),
                    )
                    .labelled_by(label.id);
                // Enter in the field loads, as the button does.
                let entered = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
                if ui.button("Load").clicked() || entered {
                    let text = self.path_text.trim().to_owned();
                    let result = if text.is_empty() {
                        Err("type a model file's path first".to_owned())
                    } else {
                        self.add(Path::new(&text), scene)
                    };
                    if result.is_ok() {
                        dialogs.forget_hint(DialogPurpose::ModelFile);
                    }
                    said = Some(self.say(result));
                }
                dialogs.button(ui, "Browse…", || DialogRequest {
                    purpose: DialogPurpose::ModelFile,
                    folder: None,
                    file_name: None,
                });
            });
            dialogs.show_status(ui, |p| p == DialogPurpose::ModelFile);
        });
        if let Some((message, failed)) = &self.message {
            let color = if *failed {
                egui::Color32::LIGHT_RED
            } else {
                ui.visuals().weak_text_color()
            };
            ui.colored_label(color, message);
        }
        self.param_sliders(ui, scene);
        if let Some(said) = said {
            env.say(said);
        }
    }
}

/// A loaded file's details under its name: its language and what it returns,
/// `GLSL · returns a BRDF (the floor adds f · N·L · light)`.
#[must_use]
pub fn details(file: &ModelFile) -> String {
    format!(
        "{} · returns {}",
        file.language.name(),
        file.header.returns.description()
    )
}

/// Reads `reference` (its carried source, or its file) into an entry.
fn load_entry(reference: &ModelFileRef) -> Entry {
    let origin = reference.path.display().to_string();
    let loaded = match &reference.source {
        Some(source) => model_file::parse_model(source, &origin),
        None => model_file::load_model_file(&reference.path),
    };
    let (good, error) = match loaded {
        Ok(file) => (Some(file), None),
        Err(e) => (None, Some(e.to_string())),
    };
    Entry {
        path: reference.path.clone(),
        absolute: absolute(&reference.path),
        carried: reference.source.is_some(),
        good,
        error,
    }
}

/// The values of `file`'s parameters in header order: the scene's, held to the declared range,
/// else the default.
fn values(file: &ModelFile, reference: &ModelFileRef) -> Vec<f64> {
    file.header
        .params
        .iter()
        .map(|decl| {
            reference
                .params
                .get(&decl.name)
                .filter(|v| v.is_finite())
                .map_or(decl.default, |v| v.clamp(decl.min, decl.max))
        })
        .collect()
}

/// The scene as a PNG carries it: each model file with its source, so that the PNG restores
/// the exact lobes without the files.
#[must_use]
pub fn scene_with_sources(scene: &Scene, resolved: &Resolved) -> Scene {
    let mut scene = scene.clone();
    for (reference, loaded) in scene.model_files.iter_mut().zip(resolved) {
        if let Some((file, _)) = loaded {
            reference.source = Some(file.source.clone());
        }
    }
    scene
}

/// Loads every model file dropped on the window this frame (the other files open as scenes,
/// in `files`); returns what it says for the status line.
pub fn handle_drop(ui: &egui::Ui, models: &mut ModelFiles, scene: &mut Scene) -> Option<String> {
    let dropped = ui.input(|i| i.raw.dropped_files.clone());
    let mut said = None;
    for path in dropped.iter().map(|d| d.path().to_path_buf()) {
        if is_model_file(&path) {
            let result = models.add(&path, scene);
            said = Some(models.say(result));
        }
    }
    said
}
