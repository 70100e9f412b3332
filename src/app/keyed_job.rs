//! `KeyedJob`: a [`Job`] kept under a key of its inputs, for views computed in the background
//! (the BRDF slice and albedo windows): a new job starts only when the key differs from the
//! last one started and none is running, and the last finished result stays shown, under its
//! own key, while a newer one runs. A frame whose key is unchanged does no work.

use eframe::egui;

use super::job::{Job, ProgressSink, is_running};

/// A background result and the key of the inputs it was computed from.
pub struct KeyedJob<K, T> {
    /// The key of the job started last.
    started: Option<K>,
    /// The job running (or finished and not yet taken).
    job: Option<(K, Job<T>)>,
    /// The last finished result, under its key.
    shown: Option<(K, T)>,
    /// How many jobs were started.
    runs: u64,
}

impl<K, T> Default for KeyedJob<K, T> {
    fn default() -> Self {
        Self {
            started: None,
            job: None,
            shown: None,
            runs: 0,
        }
    }
}

impl<K: Clone + PartialEq + Send + 'static, T: Clone + Send + 'static> KeyedJob<K, T> {
    /// Takes a finished job's result; returns whether `key` wants a new job: none is running
    /// and the last one started was for other inputs.
    pub fn wants(&mut self, key: &K) -> bool {
        if let Some((_, job)) = &self.job
            && let Some(value) = job.with_result(Clone::clone)
            && let Some((done_key, _)) = self.job.take()
        {
            self.shown = Some((done_key, value));
        }
        !is_running(self.job.as_ref().map(|(_, j)| j)) && self.started.as_ref() != Some(key)
    }

    /// Starts `work` for `key` on a background thread.
    pub fn start(
        &mut self,
        ctx: &egui::Context,
        key: K,
        work: impl FnOnce(&ProgressSink) -> T + Send + 'static,
    ) {
        self.started = Some(key.clone());
        self.runs += 1;
        self.job = Some((key, Job::spawn(ctx, work)));
    }

    /// Whether a job is running.
    #[must_use]
    pub fn is_running(&self) -> bool {
        is_running(self.job.as_ref().map(|(_, j)| j))
    }

    /// The last finished result, if any.
    #[must_use]
    pub fn result(&self) -> Option<&T> {
        self.shown.as_ref().map(|(_, t)| t)
    }

    /// The key of the last finished result, if any.
    #[must_use]
    pub fn result_key(&self) -> Option<&K> {
        self.shown.as_ref().map(|(k, _)| k)
    }

    /// How many jobs were started so far (an unchanged input starts none).
    #[must_use]
    pub fn runs(&self) -> u64 {
        self.runs
    }
}
