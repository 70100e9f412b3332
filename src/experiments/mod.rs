//! The experiments the tool runs on top of the renderers: the stability probe ([`stability`]:
//! the GPU's shading against the f64 mirror over a million hard cases) and the report
//! ([`report`]: error against run time of every shading variant). The CLI and the app's windows
//! show their results; neither holds any of their logic.

pub mod plot_style;
pub mod report;
pub mod stability;

/// A CSV field, RFC 4180 style: quoted (with quotes doubled) only when it holds a comma, a
/// quote or a line break.
pub(crate) fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_owned()
    }
}
