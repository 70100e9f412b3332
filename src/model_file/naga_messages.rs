//! naga's messages in the tool's words: one line each, placed in the user's file, types spelt
//! as the file's language spells them.

use super::Place;
use super::language::ModelLanguage;

/// The line and character column of byte `offset` in `source`.
#[must_use]
pub fn place_at(source: &str, offset: usize, origin: &str) -> Place {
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
#[must_use]
pub fn translate(message: &str, label: &str) -> String {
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

/// naga's debug spelling of types (`Scalar(Scalar { kind: Float, width: 4 })`) as `language`
/// spells them (`f32` in WGSL, `float` in GLSL).
#[must_use]
pub fn type_names(text: &str, language: ModelLanguage) -> String {
    // (naga's scalar, WGSL's name, GLSL's name, GLSL's vector prefix)
    let scalars = [
        ("Scalar { kind: Float, width: 4 }", "f32", "float", ""),
        ("Scalar { kind: Sint, width: 4 }", "i32", "int", "i"),
        ("Scalar { kind: Uint, width: 4 }", "u32", "uint", "u"),
        ("Scalar { kind: Bool, width: 1 }", "bool", "bool", "b"),
        (
            "Scalar { kind: AbstractFloat, width: 8 }",
            "an abstract float",
            "an abstract float",
            "abstract ",
        ),
        (
            "Scalar { kind: AbstractInt, width: 8 }",
            "an abstract int",
            "an abstract int",
            "abstract i",
        ),
    ];
    let mut text = text.to_owned();
    for (debug, wgsl, glsl, prefix) in scalars {
        for (size, n) in [("Bi", 2), ("Tri", 3), ("Quad", 4)] {
            let vector = match language {
                ModelLanguage::Wgsl => format!("vec{n}<{wgsl}>"),
                ModelLanguage::Glsl | ModelLanguage::Brdf => format!("{prefix}vec{n}"),
            };
            text = text.replace(
                &format!("Vector {{ size: {size}, scalar: {debug} }}"),
                &vector,
            );
        }
        let scalar = match language {
            ModelLanguage::Wgsl => wgsl,
            ModelLanguage::Glsl | ModelLanguage::Brdf => glsl,
        };
        text = text.replace(&format!("Scalar({debug})"), scalar);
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
#[must_use]
pub fn error_chain(error: &dyn std::error::Error) -> String {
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
    // "Some([3])" lost its handle above; what is left says nothing.
    let cleaned = cleaned.replace(" Some()", "");
    cleaned.lines().map(str::trim).collect::<Vec<_>>().join(" ")
}
