//! The experiments the tool runs on top of the renderers: the stability probe ([`stability`]:
//! the GPU's shading against the f64 mirror over a million hard cases) and the report
//! ([`report`]: error against run time of every shading variant) and the check of a user's
//! model file ([`model_check`]: NaN, negative values, reciprocity, albedo, falloff) and the fit
//! of one of its parameters to a built-in lobe ([`model_fit`]), and the BRDF views' albedo
//! against incidence ([`albedo_curve`]) with the charts of it and of the image slice
//! ([`albedo_chart`], [`slice_chart`]), the 3D lobe's mesh, camera and chart ([`lobe_view`])
//! and their values as CSV ([`brdf_csv`]). The CLI and the app's windows
//! show their results; neither holds any of their logic.

pub mod albedo_chart;
pub mod albedo_curve;
pub mod albedo_quadrature;
pub mod brdf_csv;
pub mod lobe_view;
pub mod model_check;
pub mod model_fit;
pub mod plot_style;
pub mod report;
pub mod slice_chart;
pub mod stability;

/// `records` as CSV text (RFC 4180 through the `csv` crate: fields quoted only where they hold a
/// comma, a quote or a line break; `\n` line ends).
pub(crate) fn csv_text<R, F>(records: R) -> String
where
    R: IntoIterator<Item = Vec<F>>,
    F: AsRef<[u8]>,
{
    let mut writer = csv::WriterBuilder::new()
        .flexible(true)
        .from_writer(Vec::new());
    for record in records {
        // Writing into a Vec cannot fail.
        let _ = writer.write_record(record);
    }
    let bytes = writer.into_inner().unwrap_or_default();
    // Every field came in as UTF-8 text.
    String::from_utf8(bytes).unwrap_or_default()
}
