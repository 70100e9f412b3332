//! Progress of long CLI work: an `indicatif` bar on a terminal, and one plain line per stage when
//! stderr is not a terminal, so that CI logs stay clean.

use std::io::IsTerminal as _;

use indicatif::{ProgressBar, ProgressStyle};

/// Steps of the bar: progress arrives as a fraction.
const STEPS: u64 = 1000;

/// Progress shown on stderr.
pub struct Progress {
    bar: Option<ProgressBar>,
}

impl Default for Progress {
    fn default() -> Self {
        Self::new()
    }
}

impl Progress {
    /// A bar on a terminal, plain stage lines otherwise.
    #[must_use]
    pub fn new() -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::new(STEPS);
            let style = ProgressStyle::with_template("{bar:32} {percent:>3}% {msg} [{elapsed}]")
                .unwrap_or_else(|_| ProgressStyle::default_bar());
            bar.set_style(style);
            bar
        });
        Self { bar }
    }

    /// The work is `fraction` done and now doing `stage`.
    pub fn stage(&self, fraction: f32, stage: &str) {
        match &self.bar {
            Some(bar) => {
                bar.set_position((f64::from(fraction.clamp(0.0, 1.0)) * STEPS as f64) as u64);
                bar.set_message(stage.to_owned());
            }
            None => eprintln!("[{:>3.0}%] {stage}", 100.0 * fraction),
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        // The results print after the bar: leave no half-drawn bar above them.
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
