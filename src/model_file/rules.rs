//! The rules of model files that naga does not know, read off naga's IR whatever language the
//! file is written in: no entry points, resources, overrides or loops, and one function
//! `specular` with the model's signature. Each problem comes back as the byte offset naga's span
//! gives it (in the text naga parsed) and a message in the file's language's words.

use wgpu::naga;

use super::ENTRY_FUNCTION;
use super::header::Header;
use super::language::ModelLanguage;

/// Checks `module` against the rules. `entry_at` is where the file's first entry point lies,
/// for the message about it.
///
/// # Errors
/// The byte offset of the first problem and its message.
pub fn check_rules(
    module: &naga::Module,
    header: &Header,
    language: ModelLanguage,
    entry_at: usize,
) -> Result<(), (usize, String)> {
    if let Some(entry) = module.entry_points.first() {
        return Err((
            entry_at,
            format!(
                "entry point '{}': a model file holds functions only; the tool writes the \
                 shaders around it",
                entry.name
            ),
        ));
    }
    for (handle, var) in module.global_variables.iter() {
        if var.binding.is_some() || !matches!(var.space, naga::AddressSpace::Private) {
            // An anonymous GLSL block is named by its type.
            let name = var
                .name
                .as_deref()
                .or(module.types[var.ty].name.as_deref())
                .unwrap_or("?");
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
    check_signature(module, header, language)
}

/// The one function `specular`, with the model's signature.
fn check_signature(
    module: &naga::Module,
    header: &Header,
    language: ModelLanguage,
) -> Result<(), (usize, String)> {
    let signature = language.signature(header);
    let mut found = module
        .functions
        .iter()
        .filter(|(_, f)| f.name.as_deref() == Some(ENTRY_FUNCTION));
    let Some((handle, function)) = found.next() else {
        return Err((
            0,
            format!("no function '{ENTRY_FUNCTION}': define `{signature}`"),
        ));
    };
    let at = span_start(module.functions.get_span(handle));
    let (vec3, float) = (language.vec3(), language.float());
    let wrong = |what: String| {
        Err((
            at,
            format!(
                "{what}; expected `{signature}` (or with the tangent frame `x`, `y`, {vec3} \
                 each, after `h`)"
            ),
        ))
    };
    if let Some((other, _)) = found.next() {
        // GLSL overloads by argument types; the tool calls one function by its name.
        return Err((
            span_start(module.functions.get_span(other)),
            format!("a second '{ENTRY_FUNCTION}': a model file defines it once, as `{signature}`"),
        ));
    }
    let count = 4 + header.params.len();
    // Six vectors, the tangent frame after h, or the four every file had before it.
    let vectors = if takes_frame(module, header) { 6 } else { 4 };
    if vectors == 4 && function.arguments.len() != count {
        return wrong(format!(
            "'{ENTRY_FUNCTION}' takes {} arguments, not {count}",
            function.arguments.len()
        ));
    }
    for (index, argument) in function.arguments.iter().enumerate() {
        let inner = &module.types[argument.ty].inner;
        let shown = argument.name.as_deref().unwrap_or("?");
        if index < vectors {
            let vector = naga::TypeInner::Vector {
                size: naga::VectorSize::Tri,
                scalar: naga::Scalar::F32,
            };
            if *inner != vector {
                return wrong(format!(
                    "argument {} ('{shown}') is not {}",
                    index + 1,
                    with_article(vec3)
                ));
            }
        } else {
            let param = &header.params[index - vectors];
            if *inner != naga::TypeInner::Scalar(naga::Scalar::F32) {
                return wrong(format!(
                    "argument {} ('{shown}') is not {}",
                    index + 1,
                    with_article(float)
                ));
            }
            if argument.name.as_deref() != Some(param.name.as_str()) {
                return wrong(format!(
                    "argument {} is '{shown}', but the header's parameter {} is '{}'",
                    index + 1,
                    index - vectors + 1,
                    param.name
                ));
            }
        }
    }
    let returns_float = function.result.as_ref().is_some_and(|result| {
        module.types[result.ty].inner == naga::TypeInner::Scalar(naga::Scalar::F32)
    });
    if !returns_float && !returns_rgb(module) {
        return wrong(format!(
            "'{ENTRY_FUNCTION}' does not return {} (or {}: RGB)",
            with_article(float),
            with_article(vec3)
        ));
    }
    Ok(())
}

/// Whether the module's `specular` returns RGB (a three-float vector) rather than one value.
#[must_use]
pub fn returns_rgb(module: &naga::Module) -> bool {
    let rgb = naga::TypeInner::Vector {
        size: naga::VectorSize::Tri,
        scalar: naga::Scalar::F32,
    };
    module
        .functions
        .iter()
        .find(|(_, f)| f.name.as_deref() == Some(ENTRY_FUNCTION))
        .and_then(|(_, f)| f.result.as_ref())
        .is_some_and(|result| module.types[result.ty].inner == rgb)
}

/// Whether the module's `specular` takes the tangent frame: two arguments more than `n`, `l`,
/// `v`, `h` and the header's parameters (their types are held to the signature by the rules).
#[must_use]
pub fn takes_frame(module: &naga::Module, header: &Header) -> bool {
    module
        .functions
        .iter()
        .find(|(_, f)| f.name.as_deref() == Some(ENTRY_FUNCTION))
        .is_some_and(|(_, f)| f.arguments.len() == 6 + header.params.len())
}

/// "an f32" (read "ef"), "a float", "a vec3".
fn with_article(word: &str) -> String {
    let article = if word == "f32" { "an" } else { "a" };
    format!("{article} {word}")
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

/// The first byte of `span`, 0 where naga kept none.
#[must_use]
pub fn span_start(span: naga::Span) -> usize {
    span.to_range().map_or(0, |range| range.start)
}
