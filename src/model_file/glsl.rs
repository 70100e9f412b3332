//! The GLSL of a model file, translated to the WGSL the tool's shaders are composed of.
//!
//! The user's text is wrapped in a generated fragment shader, `#version 450`, the text as
//! written, then an empty `void main() {}` (naga's GLSL front end wants an entry point; it does
//! not call `specular`, so that a wrong signature is named by the rules below, not as a failed
//! call in generated code). naga parses it; the generated entry point is taken off again; the
//! same rules as a WGSL file's ([`super::rules`]) are read off the IR; it validates; naga's WGSL
//! back end writes it, and that WGSL is parsed and validated once more. Every place naga reports
//! is a byte offset in the wrapper: the wrapper's first line is taken off to place it in the
//! user's file, and an error naga finds in the generated part is explained by the user's code
//! that caused it (a file that ends inside a block, or its own `main`), never shown as a line of
//! the wrapper.

use wgpu::naga;

use super::defined_use;
use super::header::Header;
use super::language::ModelLanguage;
use super::naga_messages::{error_chain, place_at, type_names};
use super::rules::{check_rules, span_start};
use super::wgsl::narrowest_span;
use super::{ENTRY_FUNCTION, ModelFileError, RESERVED_PREFIX};

/// What comes before a `.glsl` file's text: its first byte is the wrapper's byte
/// `PREFIX.len()`.
const PREFIX: &str = "#version 450\n";

/// What comes after it: the entry point naga's GLSL front end requires.
const SUFFIX: &str = "\nvoid main() {}\n";

/// The name of a GLSL shader's entry point.
const GLSL_ENTRY: &str = "main";

/// A problem at a byte offset in the user's text, and its message.
pub type Problem = (usize, String);

/// The generated text naga parses around the user's: `prefix` (starting `#version 450` and
/// ending with a newline) before it, `suffix` (ending with the entry point naga requires, the
/// last function) after it.
#[derive(Clone, Debug)]
pub struct Wrapper {
    /// Before the user's text.
    pub prefix: String,
    /// After it.
    pub suffix: String,
}

impl Wrapper {
    /// The wrapper of a `.glsl` file: nothing but the version and the entry point.
    #[must_use]
    pub fn plain() -> Self {
        Self {
            prefix: PREFIX.to_owned(),
            suffix: SUFFIX.to_owned(),
        }
    }

    /// A wrapper of `declarations` (whole lines) after the version line and `functions` before
    /// the entry point.
    #[must_use]
    pub fn around(declarations: &str, functions: &str) -> Self {
        Self {
            prefix: format!("{PREFIX}{declarations}"),
            suffix: format!("\n{functions}{SUFFIX}"),
        }
    }
}

/// Where the user's text lies in the wrapped text: from byte `start`, `end` bytes long.
#[derive(Clone, Copy)]
struct Bounds {
    start: usize,
    end: usize,
}

/// Translates `source` (the GLSL file `origin`) into WGSL holding the user's functions and
/// constants, after the model-file rules and naga's validator.
///
/// # Errors
/// [`ModelFileError::Glsl`] at the first problem's place in the user's file.
pub fn translate_glsl(
    source: &str,
    origin: &str,
    header: &Header,
) -> Result<String, ModelFileError> {
    translate(source, header, &Wrapper::plain()).map_err(|(offset, message)| ModelFileError::Glsl {
        at: place_at(source, offset, origin),
        message,
    })
}

/// Translates `source` inside `wrapper` (whose suffix defines `specular`), after the rules and
/// naga's validator.
///
/// # Errors
/// The first problem, at its byte offset in `source`.
pub fn translate(source: &str, header: &Header, wrapper: &Wrapper) -> Result<String, Problem> {
    if let Some(offset) = source.find(RESERVED_PREFIX) {
        return Err((
            offset,
            format!("names starting with '{RESERVED_PREFIX}' are the tool's own; rename it"),
        ));
    }
    if let Some(offset) = directive(source, "version") {
        return Err((
            offset,
            "a model file has no `#version` line: the tool writes the shader around it \
             (GLSL 450)"
                .to_owned(),
        ));
    }
    let wrapped = format!("{}{source}{}", wrapper.prefix, wrapper.suffix);
    let bounds = Bounds {
        start: wrapper.prefix.len(),
        end: source.len(),
    };
    let module = match parse(&wrapped) {
        Ok(module) => module,
        Err((offset, message)) if offset <= bounds.start + bounds.end => {
            return Err((user_offset(offset, bounds), message));
        }
        Err((_, message)) => return Err(explain_generated(source, header, wrapper, &message)),
    };
    let module = with_entry_name_free(without_generated_entry(module, bounds)?);
    let user_module = in_user_offsets(&module, bounds);
    check_rules(&user_module, header, ModelLanguage::Glsl, 0)?;
    let info = validate(&module).map_err(|e| {
        let message = with_hint(&type_names(&error_chain(e.as_inner()), ModelLanguage::Glsl));
        match defined_name_problem(&e, source, wrapper, bounds) {
            Some((offset, name)) => (
                offset,
                format!(
                    "{message}; placed at the use of `{name}` nearest the expression naga names \
                     (naga gives a parameter's use no place of its own)"
                ),
            ),
            None => (user_offset(narrowest_span(&e), bounds), message),
        }
    })?;
    let specular_at = specular_offset(&user_module);
    let wgsl =
        naga::back::wgsl::write_string(&module, &info, naga::back::wgsl::WriterFlags::empty())
            .map_err(|e| {
                (
                    specular_at,
                    format!("naga cannot write this GLSL as WGSL: {e}"),
                )
            })?;
    // The translation is what the GPU runs: it must parse and validate as WGSL on its own.
    let again = naga::front::wgsl::parse_str(&wgsl).map_err(|e| {
        (
            specular_at,
            format!(
                "naga's WGSL translation of this GLSL does not parse ({}); write it another way",
                e.message()
            ),
        )
    })?;
    validate(&again).map_err(|e| {
        (
            specular_at,
            format!(
                "naga's WGSL translation of this GLSL does not validate ({}); write it another \
                 way",
                error_chain(e.as_inner())
            ),
        )
    })?;
    Ok(wgsl)
}

/// The wrapper parsed as a fragment shader; a failure's wrapper offset and message.
fn parse(wrapped: &str) -> Result<naga::Module, Problem> {
    let options = naga::front::glsl::Options::from(naga::ShaderStage::Fragment);
    naga::front::glsl::Frontend::default()
        .parse(&options, wrapped)
        .map_err(|errors| {
            errors.errors.first().map_or_else(
                || {
                    (
                        0,
                        "naga's GLSL front end failed without saying why".to_owned(),
                    )
                },
                |e| match &e.kind {
                    // The generated `main` was swallowed (by a comment left open): a problem
                    // past the user's text.
                    naga::front::glsl::ErrorKind::SemanticError(m)
                        if m == "Missing entry point" =>
                    {
                        (wrapped.len(), m.to_string())
                    }
                    kind => (span_start(e.meta), glsl_message(kind)),
                },
            )
        })
}

/// Where a validation error that comes from a name the wrapper's prefix `#define`s lies in the
/// user's text (see [`defined_use`]): an error span that starts in the prefix (the definition,
/// where naga places an expanded macro) and ends in the user's text; the use of a defined name
/// nearest its end, and the name. None for any other error.
fn defined_name_problem(
    e: &naga::WithSpan<naga::valid::ValidationError>,
    source: &str,
    wrapper: &Wrapper,
    bounds: Bounds,
) -> Option<(usize, String)> {
    let names = defined_use::defined_names(&wrapper.prefix);
    let end = e
        .spans()
        .filter_map(|(span, _)| span.to_range())
        .filter(|range| range.start < bounds.start && range.end > bounds.start)
        .min_by_key(|range| range.end - range.start)?
        .end;
    defined_use::nearest_use(source, &names, user_offset(end, bounds))
        .map(|(offset, name)| (offset, name.to_owned()))
}

fn validate(
    module: &naga::Module,
) -> Result<naga::valid::ModuleInfo, Box<naga::WithSpan<naga::valid::ValidationError>>> {
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    )
    .validate(module)
    .map_err(Box::new)
}

/// The offset in the user's text of wrapper offset `offset` (clamped to the text).
fn user_offset(offset: usize, bounds: Bounds) -> usize {
    offset.saturating_sub(bounds.start).min(bounds.end)
}

/// The user's text parsed after `prefix` (without the wrapper's functions), its spans offsets
/// in the user's text: for a container's own checks before [`translate`].
///
/// # Errors
/// naga's first error, placed in the user's text.
pub fn parse_user(source: &str, prefix: &str) -> Result<naga::Module, Problem> {
    let bounds = Bounds {
        start: prefix.len(),
        end: source.len(),
    };
    match parse(&format!("{prefix}{source}{SUFFIX}")) {
        Ok(module) => Ok(in_user_offsets(&module, bounds)),
        Err((offset, message)) => Err((user_offset(offset, bounds), message)),
    }
}

/// An error naga found in the generated `main`, explained by the user's code: the text parsed
/// without it fails at the user's own place (a block or comment left open), or parses, and then
/// it defines `main` itself.
fn explain_generated(
    source: &str,
    header: &Header,
    wrapper: &Wrapper,
    naga_message: &str,
) -> Problem {
    let bounds = Bounds {
        start: wrapper.prefix.len(),
        end: source.len(),
    };
    match parse(&format!("{}{source}", wrapper.prefix)) {
        Ok(module) => {
            let module = in_user_offsets(&module, bounds);
            let at = main_offset(&module).unwrap_or(0);
            check_rules(&module, header, ModelLanguage::Glsl, at)
                .err()
                .unwrap_or((
                    at,
                    format!(
                        "the file does not end where a declaration may follow ({naga_message})"
                    ),
                ))
        }
        Err((offset, message)) if offset < bounds.start + bounds.end => {
            (user_offset(offset, bounds), message)
        }
        Err(_) => (
            bounds.end,
            "the file ends inside a comment, a block or a declaration: close it".to_owned(),
        ),
    }
}

/// `module` without the generated `main` (the last function, as the wrapper's last text) and
/// its entry point; a `main` of the user's, or shader inputs and outputs the entry point would
/// carry, are refused.
fn without_generated_entry(
    mut module: naga::Module,
    bounds: Bounds,
) -> Result<naga::Module, Problem> {
    let generated = module
        .functions
        .iter()
        .last()
        .filter(|(handle, f)| {
            f.name.as_deref() == Some(GLSL_ENTRY)
                && span_start(module.functions.get_span(*handle)) >= bounds.start + bounds.end
        })
        .map(|(handle, _)| handle);
    let Some(generated) = generated else {
        return Err((
            0,
            "naga's GLSL front end lost the generated entry point".to_owned(),
        ));
    };
    if let Some((handle, _)) = module
        .functions
        .iter()
        .find(|(h, f)| *h != generated && f.name.as_deref() == Some(GLSL_ENTRY))
    {
        return Err((
            user_offset(span_start(module.functions.get_span(handle)), bounds),
            format!(
                "a function '{GLSL_ENTRY}': that is a shader's entry point; a model file holds \
                 functions only, the tool writes the shaders around it"
            ),
        ));
    }
    if let Some(global) = module.entry_points.first().and_then(interface) {
        return Err(interface_global(&module, global, bounds));
    }
    module.entry_points.clear();
    let mut functions = naga::Arena::new();
    for (handle, function) in module.functions.iter() {
        if handle != generated {
            functions.append(function.clone(), module.functions.get_span(handle));
        }
    }
    module.functions = functions;
    Ok(module)
}

/// `module` with every local, argument and named value called `specular` in the other functions
/// renamed: naga's WGSL writer gives each name once, in order, so a local `specular` of a
/// function before it would otherwise leave the function itself renamed `specular_1`, which the
/// tool's shaders do not call.
fn with_entry_name_free(mut module: naga::Module) -> naga::Module {
    let free = |name: &mut Option<String>| {
        if name.as_deref() == Some(ENTRY_FUNCTION) {
            *name = Some(format!("{ENTRY_FUNCTION}_value"));
        }
    };
    for (_, function) in module.functions.iter_mut() {
        // Its own arguments are named after it: they do not take its name.
        if function.name.as_deref() == Some(ENTRY_FUNCTION) {
            continue;
        }
        for (_, local) in function.local_variables.iter_mut() {
            free(&mut local.name);
        }
        for argument in &mut function.arguments {
            free(&mut argument.name);
        }
        for name in function.named_expressions.values_mut() {
            let mut named = Some(std::mem::take(name));
            free(&mut named);
            *name = named.unwrap_or_default();
        }
    }
    module
}

/// The first global the generated entry point reads into (an input) or writes out of (an
/// output): the globals it only lists, it does not touch.
fn interface(entry: &naga::EntryPoint) -> Option<naga::Handle<naga::GlobalVariable>> {
    let expressions = &entry.function.expressions;
    let global = |pointer: naga::Handle<naga::Expression>| match expressions[pointer] {
        naga::Expression::GlobalVariable(global) => Some(global),
        naga::Expression::AccessIndex { base, .. } | naga::Expression::Access { base, .. } => {
            match expressions[base] {
                naga::Expression::GlobalVariable(global) => Some(global),
                _ => None,
            }
        }
        _ => None,
    };
    let stored = entry
        .function
        .body
        .iter()
        .find_map(|statement| match *statement {
            naga::Statement::Store { pointer, .. } => global(pointer),
            _ => None,
        });
    stored.or_else(|| {
        expressions
            .iter()
            .find_map(|(_, expression)| match *expression {
                naga::Expression::Load { pointer } => global(pointer),
                _ => None,
            })
    })
}

/// A shader input or output (`in`, `out`, `gl_FragCoord`...), refused where the user declared
/// or first used it.
fn interface_global(
    module: &naga::Module,
    global: naga::Handle<naga::GlobalVariable>,
    bounds: Bounds,
) -> Problem {
    let name = module.global_variables[global]
        .name
        .as_deref()
        .unwrap_or("?");
    let declared = span_start(module.global_variables.get_span(global));
    let used = module.functions.iter().find_map(|(_, function)| {
        function
            .expressions
            .iter()
            .find(|(_, e)| matches!(e, naga::Expression::GlobalVariable(g) if *g == global))
            .map(|(handle, _)| span_start(function.expressions.get_span(handle)))
    });
    let offset = if declared >= bounds.start {
        declared
    } else {
        used.unwrap_or(declared)
    };
    (
        user_offset(offset, bounds),
        format!(
            "'{name}' is a shader input or output: a model file may not declare or read them; \
             its inputs are the function's arguments"
        ),
    )
}

/// A copy of `module` whose function, global and override spans are offsets in the user's
/// text, for the rules (which place their problems by those spans).
fn in_user_offsets(module: &naga::Module, bounds: Bounds) -> naga::Module {
    let shift = |span: naga::Span| {
        span.to_range().map_or(span, |range| {
            let start = user_offset(range.start, bounds);
            naga::Span::new(
                start as u32,
                user_offset(range.end, bounds).max(start) as u32,
            )
        })
    };
    let mut copy = module.clone();
    let mut functions = naga::Arena::new();
    for (handle, function) in module.functions.iter() {
        let mut function = function.clone();
        function.body = shifted_block(&function.body, &shift);
        functions.append(function, shift(module.functions.get_span(handle)));
    }
    copy.functions = functions;
    let mut globals = naga::Arena::new();
    for (handle, global) in module.global_variables.iter() {
        globals.append(
            global.clone(),
            shift(module.global_variables.get_span(handle)),
        );
    }
    copy.global_variables = globals;
    let mut overrides = naga::Arena::new();
    for (handle, constant) in module.overrides.iter() {
        overrides.append(constant.clone(), shift(module.overrides.get_span(handle)));
    }
    copy.overrides = overrides;
    copy
}

/// `block` with its statements' spans shifted, nested blocks included (the loop rule reads
/// them).
fn shifted_block(block: &naga::Block, shift: &dyn Fn(naga::Span) -> naga::Span) -> naga::Block {
    let mut out = naga::Block::new();
    for (statement, span) in block.span_iter() {
        let statement = match statement.clone() {
            naga::Statement::Block(inner) => naga::Statement::Block(shifted_block(&inner, shift)),
            naga::Statement::If {
                condition,
                accept,
                reject,
            } => naga::Statement::If {
                condition,
                accept: shifted_block(&accept, shift),
                reject: shifted_block(&reject, shift),
            },
            naga::Statement::Switch { selector, cases } => naga::Statement::Switch {
                selector,
                cases: cases
                    .into_iter()
                    .map(|case| naga::SwitchCase {
                        body: shifted_block(&case.body, shift),
                        ..case
                    })
                    .collect(),
            },
            other => other,
        };
        out.push(statement, shift(*span));
    }
    out
}

/// Where the user's `specular` begins (0 if there is none).
fn specular_offset(module: &naga::Module) -> usize {
    module
        .functions
        .iter()
        .find(|(_, f)| f.name.as_deref() == Some(ENTRY_FUNCTION))
        .map_or(0, |(handle, _)| {
            span_start(module.functions.get_span(handle))
        })
}

/// Where the user's `main` begins, if it has one.
fn main_offset(module: &naga::Module) -> Option<usize> {
    module
        .functions
        .iter()
        .find(|(_, f)| f.name.as_deref() == Some(GLSL_ENTRY))
        .map(|(handle, _)| span_start(module.functions.get_span(handle)))
}

/// The offset of the first `#NAME` directive line in `source`.
fn directive(source: &str, name: &str) -> Option<usize> {
    let mut offset = 0;
    for line in source.split_inclusive('\n') {
        let trimmed = line.trim_start();
        if let Some(rest) = trimmed.strip_prefix('#')
            && rest.trim_start().starts_with(name)
        {
            return Some(offset + line.len() - trimmed.len());
        }
        offset += line.len();
    }
    None
}

/// A validation message, with what to do where naga's GLSL differs from a GLSL compiler.
fn with_hint(message: &str) -> String {
    if message.contains("does not match the declared return type") {
        // naga applies no implicit int-to-float conversion to a returned value.
        format!(
            "{message} (return a float: naga's GLSL converts nothing implicitly, so write `1.0`, not `1`)"
        )
    } else {
        message.to_owned()
    }
}

/// naga's GLSL message in the tool's words where it has some, else naga's own.
fn glsl_message(kind: &naga::front::glsl::ErrorKind) -> String {
    use naga::front::glsl::ErrorKind;
    match kind {
        ErrorKind::UnknownVariable(name) => format!("unknown identifier '{name}'"),
        ErrorKind::UnknownType(name) => format!("unknown type '{name}'"),
        ErrorKind::EndOfFile => "the file ends before the declaration does".to_owned(),
        ErrorKind::SemanticError(m) if m.contains("require layout(binding") => {
            "a uniform: a model file may not declare resources or bindings; its inputs are the \
             function's arguments"
                .to_owned()
        }
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::super::parse_model;

    const PHONG: &str = "// @model P\n// @param shininess 0.1..1000 = 8 log\n\
        float specular(vec3 n, vec3 l, vec3 v, vec3 h, float shininess) {\n\
        \x20   if (dot(n, l) <= 0.0 || dot(n, v) <= 0.0) { return 0.0; }\n\
        \x20   float c = dot(reflect(-l, n), v);\n\
        \x20   return c <= 0.0 ? 0.0 : pow(min(c, 1.0), shininess);\n\
        }\n";

    #[test]
    fn glsl_translates_to_wgsl_with_the_users_function() {
        let model = parse_model(PHONG, "p.glsl").expect("translates");
        assert!(model.wgsl.contains("fn specular("), "{}", model.wgsl);
        assert!(!model.wgsl.contains("main"), "{}", model.wgsl);
        eprintln!("{}", model.wgsl);
    }
}
