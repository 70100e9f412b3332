//! The GLSL generated round a `.brdf` file's shader block ([`super::brdf`]): each parameter a
//! private global behind a `#define` of its name (a `bool` carried as a float,
//! `#define NAME (specular_lab_b_NAME != 0.0)`; a `color` a `vec3` set from three parameters
//! `NAME_r`, `NAME_g`, `NAME_b`), then, after `#undef`s of those names, the generated `specular`
//! that sets the globals from its arguments and returns the BRDF's RGB (the floor shows it; the
//! plots, the fit and the check take its luminance, Rec. 709 weights [`LUMINANCE`]), with the
//! tangent frame the tool hands every model that takes one as X and
//! Y. The file's text goes to naga with everything outside the shader block blanked, so every
//! place naga reports is the user's.

use std::fmt::Write as _;

use wgpu::naga;

use super::brdf_param::Declared;
use super::glsl::{self, Problem, Wrapper};
use super::header::Header;
use super::rules::span_start;
use super::{ENTRY_FUNCTION, RESERVED_PREFIX};

/// The function a `.brdf` file's shader block defines.
pub const BRDF_FUNCTION: &str = "BRDF";
/// The signature BRDF Explorer calls it with.
pub const BRDF_SIGNATURE: &str = "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)";

/// Rec. 709 luminance weights: how an RGB model becomes the one value the plots, the fit and the
/// check use.
pub const LUMINANCE: [f64; 3] = [0.2126, 0.7152, 0.0722];

/// Translates the shader block of `blanked` (the file, blanked outside the block, which starts
/// at byte `shader_start`) with `params` into WGSL.
///
/// # Errors
/// The first problem, at its byte offset in `blanked`, in the file's names.
pub fn translate_brdf(
    blanked: &str,
    shader_start: usize,
    header: &Header,
    params: &[Declared],
) -> Result<String, Problem> {
    let declarations: String = params.iter().map(Declared::declaration).collect();
    let wrapper = Wrapper::around(&declarations, &specular_glsl(header, params));
    let result = glsl::parse_user(blanked, &wrapper.prefix)
        .and_then(|module| check_brdf_signature(&module, shader_start))
        .and_then(|()| glsl::translate(blanked, header, &wrapper));
    result.map_err(|(offset, message)| (offset, without_generated_names(&message)))
}

/// The generated `specular`: `#undef`s of the parameters' names (its arguments carry them),
/// the globals set, then the BRDF's RGB, in the tangent frame the tool's shaders hand it
/// (`x`, `y` after `h`: on the floor +x and +z, elsewhere a fixed frame round N).
fn specular_glsl(header: &Header, params: &[Declared]) -> String {
    let p = RESERVED_PREFIX;
    let mut text = String::new();
    for param in params {
        let _ = writeln!(text, "#undef {}", param.name());
    }
    let mut arguments = format!("vec3 {p}n, vec3 {p}l, vec3 {p}v, vec3 {p}h, vec3 {p}x, vec3 {p}y");
    for decl in &header.params {
        let _ = write!(arguments, ", float {}", decl.name);
    }
    let _ = writeln!(text, "vec3 {ENTRY_FUNCTION}({arguments}) {{");
    for param in params {
        text.push_str(&param.assignment());
    }
    let _ = writeln!(
        text,
        "    return {BRDF_FUNCTION}({p}l, {p}v, {p}n, {p}x, {p}y);\n}}"
    );
    text
}

/// naga's words with the generated globals' names put back as the file's: `specular_lab_b_flag`
/// is the user's `flag`.
fn without_generated_names(message: &str) -> String {
    let mut text = message.to_owned();
    for kind in ["f", "b", "c"] {
        text = text.replace(&format!("{RESERVED_PREFIX}{kind}_"), "");
    }
    if text.contains("can't work with") && text.contains("bool") {
        // BRDF Explorer's GLSL is not naga's: a bool does not turn into a number. The hint
        // goes after naga's words, before where the error was placed (`; placed at the use of
        // `NAME` ...`, which names the parameter).
        const PLACED: &str = "; placed at the use of `";
        let (naga_words, placed) = text.split_at(text.find(PLACED).unwrap_or(text.len()));
        let name = placed
            .strip_prefix(PLACED)
            .and_then(|rest| rest.split('`').next())
            .unwrap_or("NAME");
        text = format!(
            "{naga_words} (a `bool` parameter is a bool, not a number: write `{name} ? 1.0 : \
             0.0`){placed}"
        );
    }
    text
}

/// The shader block's `BRDF` with BRDF Explorer's signature, where the block defines it.
fn check_brdf_signature(module: &naga::Module, shader_start: usize) -> Result<(), Problem> {
    let vec3 = naga::TypeInner::Vector {
        size: naga::VectorSize::Tri,
        scalar: naga::Scalar::F32,
    };
    let candidates: Vec<_> = module
        .functions
        .iter()
        .filter(|(_, f)| f.name.as_deref() == Some(BRDF_FUNCTION))
        .collect();
    let Some((first, _)) = candidates.first() else {
        return Err((
            shader_start,
            format!("no function '{BRDF_FUNCTION}' in the shader block: define `{BRDF_SIGNATURE}`"),
        ));
    };
    let mut problem = None;
    for (_, function) in &candidates {
        let arguments: Vec<&naga::TypeInner> = function
            .arguments
            .iter()
            .map(|a| &module.types[a.ty].inner)
            .collect();
        let returns_vec3 = function
            .result
            .as_ref()
            .is_some_and(|r| module.types[r.ty].inner == vec3);
        if arguments.len() == 5 && arguments.iter().all(|t| **t == vec3) && returns_vec3 {
            return Ok(());
        }
        problem.get_or_insert(if arguments.len() != 5 {
            format!(
                "'{BRDF_FUNCTION}' takes {} arguments, not 5",
                arguments.len()
            )
        } else if returns_vec3 {
            format!("an argument of '{BRDF_FUNCTION}' is not a vec3")
        } else {
            format!("'{BRDF_FUNCTION}' does not return a vec3")
        });
    }
    Err((
        span_start(module.functions.get_span(*first)),
        format!(
            "{}; expected `{BRDF_SIGNATURE}`",
            problem.unwrap_or_default()
        ),
    ))
}

/// `source` with every character outside `keep` a space (line breaks kept): the places naga
/// reports in it are the file's.
#[must_use]
pub fn blank_outside(source: &str, keep: &std::ops::Range<usize>) -> String {
    source
        .char_indices()
        .map(|(i, c)| {
            if keep.contains(&i) || c == '\n' {
                c
            } else {
                ' '
            }
        })
        .collect()
}
