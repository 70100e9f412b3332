//! `Job`: work on a background thread that the UI polls each frame: its progress while it runs,
//! its result once done. The Stability and Report windows and the error readout run on it, so
//! the UI never waits for them.

use std::sync::{Arc, Mutex, PoisonError};

use eframe::egui;

/// How far a job has come: a fraction in [0, 1] and the stage it is in.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct JobProgress {
    /// Fraction done.
    pub fraction: f32,
    /// What the job is doing now.
    pub stage: String,
}

/// The handle a job's work reports progress through; each report asks egui for a repaint.
pub struct ProgressSink {
    progress: Arc<Mutex<JobProgress>>,
    ctx: egui::Context,
}

impl ProgressSink {
    /// Records `fraction` done, now in `stage`.
    pub fn report(&self, fraction: f32, stage: &str) {
        let mut progress = self.progress.lock().unwrap_or_else(PoisonError::into_inner);
        progress.fraction = fraction;
        stage.clone_into(&mut progress.stage);
        drop(progress);
        self.ctx.request_repaint();
    }
}

/// A background job producing a `T`.
pub struct Job<T> {
    progress: Arc<Mutex<JobProgress>>,
    result: Arc<Mutex<Option<T>>>,
}

impl<T: Send + 'static> Job<T> {
    /// Runs `work` on a new thread; egui repaints when it reports progress and when it ends.
    pub fn spawn(
        ctx: &egui::Context,
        work: impl FnOnce(&ProgressSink) -> T + Send + 'static,
    ) -> Self {
        let progress = Arc::new(Mutex::new(JobProgress::default()));
        let result = Arc::new(Mutex::new(None));
        let sink = ProgressSink {
            progress: Arc::clone(&progress),
            ctx: ctx.clone(),
        };
        let slot = Arc::clone(&result);
        std::thread::spawn(move || {
            let value = work(&sink);
            *slot.lock().unwrap_or_else(PoisonError::into_inner) = Some(value);
            // A finished background job is a reason to draw.
            sink.ctx.request_repaint();
        });
        Self { progress, result }
    }

    /// A job that is already done, with `value`.
    #[must_use]
    pub fn done(value: T) -> Self {
        Self {
            progress: Arc::new(Mutex::new(JobProgress::default())),
            result: Arc::new(Mutex::new(Some(value))),
        }
    }

    /// Whether the work has finished.
    #[must_use]
    pub fn is_done(&self) -> bool {
        self.result
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .is_some()
    }

    /// The last progress reported.
    #[must_use]
    pub fn progress(&self) -> JobProgress {
        self.progress
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .clone()
    }

    /// Calls `f` with the result, once there is one.
    pub fn with_result<R>(&self, f: impl FnOnce(&T) -> R) -> Option<R> {
        self.result
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .as_ref()
            .map(f)
    }
}

/// Whether `job` exists and is still running.
#[must_use]
pub fn is_running<T: Send + 'static>(job: Option<&Job<T>>) -> bool {
    job.is_some_and(|j| !j.is_done())
}
