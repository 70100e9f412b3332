//! The WGSL of a model file, checked on its own (so that every place naga reports is a place in
//! the user's file, never in a concatenated shader): it must parse, keep the rules of model files
//! (read off naga's IR) and validate. naga's messages come back as one line each, at the place
//! they name.

use wgpu::naga;

use super::header::Header;
use super::{ENTRY_FUNCTION, ModelFileError, Place, RESERVED_PREFIX};

/// The signature every model's function has, with `params` after `h`.
#[must_use]
pub fn expected_signature(header: &Header) -> String {
    let mut arguments = "n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>".to_owned();
    for param in &header.params {
        arguments.push_str(", ");
        arguments.push_str(&param.name);
        arguments.push_str(": f32");
    }
    format!("fn {ENTRY_FUNCTION}({arguments}) -> f32")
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
    check_rules(&module, source, header).map_err(|(offset, message)| fail(offset, message))?;
    let mut validator = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    );
    validator.validate(&module).map_err(|e| {
        // The narrowest span is the expression at fault; the wider ones are its function.
        let offset = e
            .spans()
            .filter_map(|(span, _)| span.to_range())
            .min_by_key(|range| range.end - range.start)
            .map_or(0, |range| range.start);
        fail(offset, type_names(&error_chain(e.as_inner())))
    })?;
    Ok(())
}

/// The rules naga does not know: no entry points, resources, overrides or loops, and the one
/// function with the model's signature. Returns the byte offset of a problem and its message.
fn check_rules(
    module: &naga::Module,
    source: &str,
    header: &Header,
) -> Result<(), (usize, String)> {
    if let Some(entry) = module.entry_points.first() {
        let offset = ["@compute", "@vertex", "@fragment"]
            .iter()
            .filter_map(|attribute| source.find(attribute))
            .min()
            .unwrap_or(0);
        return Err((
            offset,
            format!(
                "entry point '{}': a model file holds functions only; the tool writes the \
                 shaders around it",
                entry.name
            ),
        ));
    }
    for (handle, var) in module.global_variables.iter() {
        if var.binding.is_some() || !matches!(var.space, naga::AddressSpace::Private) {
            let name = var.name.as_deref().unwrap_or("?");
            return Err((
                span_start(module.global_variables.get_span(handle)),
                format!(
                    "global '{name}': a model file may not declare resources or bindings; its \
                     inputs are the function's arguments"
                ),
            ));
        }
    }
    if let Some((handle, constant)) = module.overrides.iter().next() {
        let name = constant.name.as_deref().unwrap_or("?");
        return Err((
            span_start(module.overrides.get_span(handle)),
            format!("override '{name}': a model's settings are `@param` lines, not overrides"),
        ));
    }
    for (handle, function) in module.functions.iter() {
        let start = span_start(module.functions.get_span(handle));
        if let Some(span) = find_loop(&function.body) {
            let name = function.name.as_deref().unwrap_or("?");
            return Err((
                span.to_range().map_or(start, |range| range.start),
                format!(
                    "a loop in '{name}': model files may not loop (a loop that never ends \
                     would hang the GPU); write the terms out or use a closed form"
                ),
            ));
        }
    }
    check_signature(module, header)
}

/// The one function `specular`, with the model's signature.
fn check_signature(module: &naga::Module, header: &Header) -> Result<(), (usize, String)> {
    let signature = expected_signature(header);
    let Some((handle, function)) = module
        .functions
        .iter()
        .find(|(_, f)| f.name.as_deref() == Some(ENTRY_FUNCTION))
    else {
        return Err((
            0,
            format!("no function '{ENTRY_FUNCTION}': define `{signature}`"),
        ));
    };
    let at = span_start(module.functions.get_span(handle));
    let wrong = |what: String| Err((at, format!("{what}; expected `{signature}`")));
    let count = 4 + header.params.len();
    if function.arguments.len() != count {
        return wrong(format!(
            "'{ENTRY_FUNCTION}' takes {} arguments, not {count}",
            function.arguments.len()
        ));
    }
    for (index, argument) in function.arguments.iter().enumerate() {
        let inner = &module.types[argument.ty].inner;
        let shown = argument.name.as_deref().unwrap_or("?");
        if index < 4 {
            let vec3 = naga::TypeInner::Vector {
                size: naga::VectorSize::Tri,
                scalar: naga::Scalar::F32,
            };
            if *inner != vec3 {
                return wrong(format!(
                    "argument {} ('{shown}') is not a vec3<f32>",
                    index + 1
                ));
            }
        } else {
            let param = &header.params[index - 4];
            if *inner != naga::TypeInner::Scalar(naga::Scalar::F32) {
                return wrong(format!("argument {} ('{shown}') is not an f32", index + 1));
            }
            if argument.name.as_deref() != Some(param.name.as_str()) {
                return wrong(format!(
                    "argument {} is '{shown}', but the header's parameter {} is '{}'",
                    index + 1,
                    index - 3,
                    param.name
                ));
            }
        }
    }
    let returns_f32 = function.result.as_ref().is_some_and(|result| {
        module.types[result.ty].inner == naga::TypeInner::Scalar(naga::Scalar::F32)
    });
    if !returns_f32 {
        return wrong(format!("'{ENTRY_FUNCTION}' does not return an f32"));
    }
    Ok(())
}

/// The span of the first loop in `block` (undefined where naga kept none).
fn find_loop(block: &naga::Block) -> Option<naga::Span> {
    for (statement, span) in block.span_iter() {
        let found = match statement {
            naga::Statement::Loop { .. } => Some(*span),
            naga::Statement::Block(inner) => find_loop(inner),
            naga::Statement::If { accept, reject, .. } => {
                find_loop(accept).or_else(|| find_loop(reject))
            }
            naga::Statement::Switch { cases, .. } => {
                cases.iter().find_map(|case| find_loop(&case.body))
            }
            _ => None,
        };
        if found.is_some() {
            return found;
        }
    }
    None
}

fn span_start(span: naga::Span) -> usize {
    span.to_range().map_or(0, |range| range.start)
}

/// The line and character column of byte `offset` in `source`.
fn place_at(source: &str, offset: usize, origin: &str) -> Place {
    let offset = (0..=offset.min(source.len()))
        .rev()
        .find(|&i| source.is_char_boundary(i))
        .unwrap_or(0);
    let before = &source[..offset];
    Place {
        origin: origin.to_owned(),
        line: before.matches('\n').count() + 1,
        column: before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1,
    }
}

/// naga's parse message in the tool's words where it has some, else naga's own, with the
/// label when it adds something.
fn translate(message: &str, label: &str) -> String {
    if let Some(name) = message
        .strip_prefix("no definition in scope for identifier: ")
        .map(|n| n.trim_matches('`'))
    {
        return format!("unknown identifier '{name}'");
    }
    let message = message.replace("found \"\"", "found the end of the file");
    if label.is_empty() || message.contains(label) {
        message
    } else {
        format!("{message} ({label})")
    }
}

/// naga's debug spelling of types (`Scalar(Scalar { kind: Float, width: 4 })`) as WGSL spells
/// them (`f32`).
fn type_names(text: &str) -> String {
    let scalars = [
        ("Scalar { kind: Float, width: 4 }", "f32"),
        ("Scalar { kind: Sint, width: 4 }", "i32"),
        ("Scalar { kind: Uint, width: 4 }", "u32"),
        ("Scalar { kind: Bool, width: 1 }", "bool"),
        (
            "Scalar { kind: AbstractFloat, width: 8 }",
            "an abstract float",
        ),
        ("Scalar { kind: AbstractInt, width: 8 }", "an abstract int"),
    ];
    let mut text = text.to_owned();
    for (debug, wgsl) in scalars {
        for (size, n) in [("Bi", 2), ("Tri", 3), ("Quad", 4)] {
            text = text.replace(
                &format!("Vector {{ size: {size}, scalar: {debug} }}"),
                &format!("vec{n}<{wgsl}>"),
            );
        }
        text = text.replace(&format!("Scalar({debug})"), wgsl);
    }
    // "(of type f32)" reads as "f32".
    let mut out = String::with_capacity(text.len());
    let mut rest = text.as_str();
    while let Some(open) = rest.find("(of type ") {
        out.push_str(&rest[..open]);
        let inner = &rest[open + "(of type ".len()..];
        if let Some(close) = inner.find(')') {
            out.push_str(&inner[..close]);
            rest = &inner[close + 1..];
        } else {
            out.push_str(&rest[open..]);
            rest = "";
        }
    }
    out.push_str(rest);
    out.replace("Function '", "in '")
        .replace("' is invalid: ", "': ")
        .replace("Expression is invalid: ", "")
}

/// An error and its sources as one line, without naga's arena handles (`[3]`).
fn error_chain(error: &dyn std::error::Error) -> String {
    let mut parts = vec![error.to_string()];
    let mut source = error.source();
    while let Some(inner) = source {
        parts.push(inner.to_string());
        source = inner.source();
    }
    let line = parts.join(": ");
    let mut cleaned = String::with_capacity(line.len());
    let mut rest = line.as_str();
    while let Some(open) = rest.find('[') {
        let close = rest[open..].find(']').map(|c| open + c);
        match close {
            Some(close) if rest[open + 1..close].chars().all(|c| c.is_ascii_digit()) => {
                cleaned.push_str(rest[..open].trim_end());
                rest = &rest[close + 1..];
            }
            _ => {
                cleaned.push_str(&rest[..=open]);
                rest = &rest[open + 1..];
            }
        }
    }
    cleaned.push_str(rest);
    cleaned.lines().map(str::trim).collect::<Vec<_>>().join(" ")
}
