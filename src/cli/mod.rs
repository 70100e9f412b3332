//! The CLI subcommands.

pub mod args;
pub mod bench;
pub mod render;
pub mod report;
pub mod scene;
pub mod stability;

/// How a command failed: bad input (exit 2, one line naming the flag) or a runtime failure
/// (exit 1).
pub enum Failure {
    /// Bad input: nothing was done.
    Usage(String),
    /// The work failed.
    Runtime(anyhow::Error),
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        Self::Runtime(e)
    }
}
