//! The WGSL of a model file, checked on its own (so that every place naga reports is a place in
//! the user's file, never in a concatenated shader): it must parse, keep the rules of model files
//! ([`super::rules`], read off naga's IR) and validate. naga's messages come back as one line
//! each, at the place they name.

use wgpu::naga;

use super::header::Header;
use super::language::ModelLanguage;
use super::naga_messages::{error_chain, place_at, translate, type_names};
use super::rules::{check_rules, span_start};
use super::{ModelFileError, RESERVED_PREFIX};

/// The signature every model's function has, with `params` after `h`.
#[must_use]
pub fn expected_signature(header: &Header) -> String {
    ModelLanguage::Wgsl.signature(header)
}

/// Checks `source` (the file `origin`) against the model-file rules and naga's validator.
///
/// # Errors
/// [`ModelFileError::Wgsl`] at the first problem's place.
pub fn check_wgsl(source: &str, origin: &str, header: &Header) -> Result<(), ModelFileError> {
    let fail = |offset: usize, message: String| ModelFileError::Wgsl {
        at: place_at(source, offset, origin),
        message,
    };
    if let Some(offset) = source.find(RESERVED_PREFIX) {
        return Err(fail(
            offset,
            format!("names starting with '{RESERVED_PREFIX}' are the tool's own; rename it"),
        ));
    }
    let module = naga::front::wgsl::parse_str(source).map_err(|e| {
        let (offset, label) = e
            .labels()
            .next()
            .map_or((0, ""), |(span, label)| (span_start(span), label));
        fail(offset, translate(e.message(), label))
    })?;
    let entry_at = ["@compute", "@vertex", "@fragment"]
        .iter()
        .filter_map(|attribute| source.find(attribute))
        .min()
        .unwrap_or(0);
    check_rules(&module, header, ModelLanguage::Wgsl, entry_at)
        .map_err(|(offset, message)| fail(offset, message))?;
    let mut validator = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    );
    validator.validate(&module).map_err(|e| {
        let offset = narrowest_span(&e);
        fail(
            offset,
            type_names(&error_chain(e.as_inner()), ModelLanguage::Wgsl),
        )
    })?;
    Ok(())
}

/// The start of a validation error's narrowest span: the expression at fault (the wider ones
/// are its function).
#[must_use]
pub fn narrowest_span(e: &naga::WithSpan<naga::valid::ValidationError>) -> usize {
    e.spans()
        .filter_map(|(span, _)| span.to_range())
        .min_by_key(|range| range.end - range.start)
        .map_or(0, |range| range.start)
}
