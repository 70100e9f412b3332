//! Native file dialogs: the desktop's file chooser through `rfd`'s xdg-desktop-portal backend,
//! run as a background [`Job`] so that the UI never waits for the user's answer. Where no portal
//! answers (no D-Bus session bus, no portal service, a failed call) the dialog returns nothing,
//! as a cancel does; the typed path fields stay the way in, and a one-line hint says so.

use std::path::PathBuf;
use std::sync::Arc;

use eframe::egui;

use super::job::Job;
use crate::model_file;

/// What a dialog is for: which dialog it shows and where its answer goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DialogPurpose {
    /// Open a scene file or an exported PNG.
    OpenScene,
    /// Save the scene as a TOML file.
    SaveSceneAs,
    /// Export the scene, rendered at this size, as a PNG.
    ExportImage([u32; 2]),
    /// Choose the floor's texture image.
    FloorTexture,
    /// Load a model file (a lobe in WGSL or GLSL, or a BRDF Explorer .brdf file).
    ModelFile,
}

impl DialogPurpose {
    /// Whether the dialog names a file to write (a save dialog) rather than one to read.
    #[must_use]
    pub fn is_save(self) -> bool {
        matches!(self, Self::SaveSceneAs | Self::ExportImage(_))
    }

    /// The dialog's title.
    #[must_use]
    pub fn title(self) -> &'static str {
        match self {
            Self::OpenScene => "Open a scene",
            Self::SaveSceneAs => "Save the scene as",
            Self::ExportImage(_) => "Export the image",
            Self::FloorTexture => "Choose the floor texture",
            Self::ModelFile => "Load a model file",
        }
    }

    /// The file filter the dialog offers: its name and extensions.
    #[must_use]
    pub fn filter(self) -> (&'static str, &'static [&'static str]) {
        match self {
            Self::OpenScene => ("Scene file or exported PNG", &["toml", "png"]),
            Self::SaveSceneAs => ("Scene file", &["toml"]),
            Self::ExportImage(_) => ("PNG image", &["png"]),
            Self::FloorTexture => ("Image", &["png", "jpg", "jpeg"]),
            Self::ModelFile => (
                "Model file (WGSL, GLSL or .brdf)",
                &model_file::MODEL_EXTENSIONS,
            ),
        }
    }

    /// The hint shown when the dialog returned nothing: that there may be no dialog here, and
    /// the typed way to do the same.
    #[must_use]
    pub fn fallback_hint(self) -> String {
        let route = match self {
            Self::OpenScene => "type the path and press Open",
            Self::SaveSceneAs => "type the path and press Save as",
            Self::ExportImage(_) => "Export to folder writes a new PNG in the working folder",
            Self::FloorTexture => "type the texture's path into the field",
            Self::ModelFile => "type the model file's path and press Load",
        };
        format!(
            "No file chosen. If no dialog opened, there is no xdg-desktop-portal here: {route}."
        )
    }
}

/// One dialog to show: what it is for, the folder it starts in and the file name it suggests.
#[derive(Clone, Debug, PartialEq)]
pub struct DialogRequest {
    /// What the dialog is for.
    pub purpose: DialogPurpose,
    /// The folder it starts in, if any.
    pub folder: Option<PathBuf>,
    /// The file name a save dialog suggests.
    pub file_name: Option<String>,
}

/// How a dialog is shown: [`native_chooser`] for users, another in tests. It runs on a
/// background thread and may block until the user answers; it returns the chosen file, or
/// `None` for a cancel or where there is no dialog at all.
pub type FileChooser = Arc<dyn Fn(&DialogRequest) -> Option<PathBuf> + Send + Sync>;

/// The desktop's file chooser through `rfd` (the xdg-desktop-portal, or zenity where rfd falls
/// back to it). Blocks until the user answers; returns `None` at once where neither answers.
#[must_use]
pub fn native_chooser(request: &DialogRequest) -> Option<PathBuf> {
    let (name, extensions) = request.purpose.filter();
    let mut dialog = rfd::FileDialog::new()
        .set_title(request.purpose.title())
        .add_filter(name, extensions);
    if let Some(folder) = &request.folder {
        dialog = dialog.set_directory(folder);
    }
    if let Some(file_name) = &request.file_name {
        dialog = dialog.set_file_name(file_name);
    }
    if request.purpose.is_save() {
        dialog.save_file()
    } else {
        dialog.pick_file()
    }
}

/// The app's file dialogs: at most one open at a time, its answer polled once per frame.
pub struct FileDialogs {
    chooser: FileChooser,
    pending: Option<(DialogPurpose, Job<Option<PathBuf>>)>,
    /// The dialog that last returned nothing, whose hint is shown.
    unanswered: Option<DialogPurpose>,
}

impl Default for FileDialogs {
    fn default() -> Self {
        Self::with_chooser(Arc::new(native_chooser))
    }
}

impl FileDialogs {
    /// Dialogs shown by `chooser` instead of the native one.
    #[must_use]
    pub fn with_chooser(chooser: FileChooser) -> Self {
        Self {
            chooser,
            pending: None,
            unanswered: None,
        }
    }

    /// Whether a dialog is open (its answer not yet taken).
    #[must_use]
    pub fn is_open(&self) -> bool {
        self.pending.is_some()
    }

    /// Forgets the hint of `purpose`'s dialog once the user has done it another way (a typed
    /// path that loaded): the hint belongs to the dialog that returned nothing, not after.
    pub fn forget_hint(&mut self, purpose: DialogPurpose) {
        if self.unanswered == Some(purpose) {
            self.unanswered = None;
        }
    }

    /// Whether the hint of `purpose`'s dialog (the typed way instead) is shown.
    #[must_use]
    pub fn shows_hint(&self, purpose: DialogPurpose) -> bool {
        self.unanswered == Some(purpose)
    }

    /// Shows `request`'s dialog on a background thread, unless one is open already.
    pub fn open(&mut self, ctx: &egui::Context, request: DialogRequest) {
        if self.is_open() {
            return;
        }
        self.unanswered = None;
        let chooser = Arc::clone(&self.chooser);
        let purpose = request.purpose;
        let job = Job::spawn(ctx, move |_| chooser(&request));
        self.pending = Some((purpose, job));
    }

    /// A button that shows the dialog `request` builds (only when clicked); disabled while
    /// another dialog is open.
    pub fn button(
        &mut self,
        ui: &mut egui::Ui,
        text: &str,
        request: impl FnOnce() -> DialogRequest,
    ) {
        let clicked = ui
            .add_enabled(!self.is_open(), egui::Button::new(text))
            .on_hover_text("Opens the desktop's file dialog")
            .on_disabled_hover_text("A file dialog is open")
            .clicked();
        if clicked {
            self.open(ui.ctx(), request());
        }
    }

    /// The chosen file, once the open dialog was answered with one; a dialog that returned
    /// nothing ends here too, and its hint shows from then on.
    pub fn poll(&mut self) -> Option<(DialogPurpose, PathBuf)> {
        let (purpose, job) = self.pending.as_ref()?;
        let purpose = *purpose;
        let answer = job.with_result(Clone::clone)?;
        self.pending = None;
        if answer.is_none() {
            self.unanswered = Some(purpose);
        }
        answer.map(|path| (purpose, path))
    }

    /// Shows, where `here` says it belongs: that a dialog is open, with a way to stop waiting
    /// for one that never answers (a portal may take a request and never reply); or the hint of
    /// the dialog that last returned nothing.
    pub fn show_status(&mut self, ui: &mut egui::Ui, here: impl Fn(DialogPurpose) -> bool) {
        if let Some((purpose, _)) = &self.pending {
            if here(*purpose) {
                ui.horizontal_wrapped(|ui| {
                    ui.label("Waiting for the file dialog…");
                    if ui.small_button("Stop waiting").clicked() {
                        // Its thread ends when the dialog does; its answer is dropped.
                        self.pending = None;
                    }
                });
            }
        } else if let Some(purpose) = self.unanswered.filter(|p| here(*p)) {
            ui.colored_label(ui.visuals().warn_fg_color, purpose.fallback_hint());
        }
    }
}
