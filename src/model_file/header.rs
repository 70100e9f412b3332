//! The header of a model file: the `// @` lines that name the model and declare its parameters.
//!
//! ```text
//! // @model GGX (Trowbridge-Reitz)
//! // @normalized
//! // @bound 1000
//! // @returns factor
//! // @param roughness 0.02..1 = 0.25 linear
//! ```
//!
//! `@model NAME` is required; `@returns brdf|factor` says what the function's value is
//! ([`Returns`]; a specular factor when the line is left out); `@normalized` says the lobe claims to conserve energy (the check
//! flags an albedo above 1); `@bound B` states the largest value the model returns (the check
//! counts values above it; without it the bound is 1, or none for a normalized model);
//! `@param NAME MIN..MAX = DEFAULT linear|log`, at most [`MAX_PARAMS`], become the sliders and the
//! function's arguments after `h`, in this order. Any other `// @word` line is an error, so a typo
//! never passes as a comment.

use super::{ModelFileError, Place};

/// The most parameters a model declares (one uniform block of eight `vec4`s carries them):
/// BRDF Explorer's Disney file has 11, one of them a colour of three.
pub const MAX_PARAMS: usize = 32;

/// What a model's function returns, as its `@returns` line says.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Returns {
    /// A specular factor, as the chapter's lobes are: the floor adds factor · light, no N·L.
    #[default]
    Factor,
    /// A BRDF value f (1/sr), as BRDF Explorer's files are: the floor adds f · N·L · light.
    Brdf,
}

impl Returns {
    /// The word of its `@returns` line.
    #[must_use]
    pub fn word(self) -> &'static str {
        match self {
            Self::Factor => "factor",
            Self::Brdf => "brdf",
        }
    }

    /// The kind a `@returns` line's word names.
    ///
    /// # Errors
    /// What is expected, for a word that is neither.
    pub fn from_word(word: &str) -> Result<Self, String> {
        match word {
            "brdf" => Ok(Self::Brdf),
            "factor" => Ok(Self::Factor),
            other => Err(format!("`@returns` takes brdf or factor, found '{other}'")),
        }
    }

    /// What it is, in the panel's words.
    #[must_use]
    pub fn description(self) -> &'static str {
        match self {
            Self::Factor => "a specular factor (the floor adds factor · light)",
            Self::Brdf => "a BRDF (the floor adds f · N·L · light)",
        }
    }
}

/// How a parameter's slider moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ParamScale {
    /// Evenly in the value.
    Linear,
    /// Evenly in the logarithm of the value (min must be above 0).
    Log,
}

/// What a parameter is to the user: its control in the panel.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum ParamKind {
    /// A number: a slider (every `@param`, a .brdf file's `float`).
    #[default]
    Float,
    /// A .brdf file's `bool`: a checkbox, carried as 0 or 1.
    Bool,
    /// One channel of a .brdf file's `color`: three parameters in a row make one colour picker.
    Color {
        /// The colour's name in the file.
        colour: String,
        /// 0, 1, 2: red, green, blue.
        channel: usize,
    },
}

/// One declared parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamDecl {
    /// Its name: an identifier, and the name of the function's argument.
    pub name: String,
    /// The smallest value.
    pub min: f64,
    /// The largest value.
    pub max: f64,
    /// The value a scene starts with.
    pub default: f64,
    /// How its slider moves.
    pub scale: ParamScale,
    /// Its control.
    pub kind: ParamKind,
}

/// What the header says.
#[derive(Clone, Debug, PartialEq)]
pub struct Header {
    /// The model's name, as the picker shows it.
    pub name: String,
    /// Whether the lobe claims energy conservation.
    pub normalized: bool,
    /// The largest value it claims to return, if it states one.
    pub bound: Option<f64>,
    /// What its function returns.
    pub returns: Returns,
    /// Its parameters, in the order of the function's arguments.
    pub params: Vec<ParamDecl>,
}

impl Header {
    /// Whether the model's value is a BRDF: it says it returns one, or it is normalized (the
    /// chapter's normalized lobes are BRDFs), so its views name it `f (1/sr)`.
    #[must_use]
    pub fn value_is_brdf(&self) -> bool {
        self.normalized || self.returns == Returns::Brdf
    }
}

/// Reads the header lines of `source`; `origin` names the file in errors.
///
/// # Errors
/// [`ModelFileError::Header`] at the line and column of the first bad header line.
pub fn parse_header(source: &str, origin: &str) -> Result<Header, ModelFileError> {
    let mut name: Option<String> = None;
    let mut normalized = false;
    let mut bound = None;
    let mut returns: Option<Returns> = None;
    let mut params: Vec<ParamDecl> = Vec::new();
    for (index, line) in source.lines().enumerate() {
        let trimmed = line.trim_start();
        let Some(rest) = trimmed.strip_prefix("//") else {
            continue;
        };
        let Some(directive) = rest.trim_start().strip_prefix('@') else {
            continue;
        };
        let column = line.len() - trimmed.len() + (trimmed.len() - rest.trim_start().len()) + 1;
        let fail = |message: String| ModelFileError::Header {
            at: Place {
                origin: origin.to_owned(),
                line: index + 1,
                column: char_column(line, column),
            },
            message,
        };
        let (word, argument) = directive
            .split_once(char::is_whitespace)
            .map_or((directive, ""), |(w, a)| (w, a.trim()));
        match word {
            "model" => {
                if name.is_some() {
                    return Err(fail(
                        "a second `@model` line: a file holds one model".into(),
                    ));
                }
                if argument.is_empty() {
                    return Err(fail("`@model` needs a name, e.g. `// @model GGX`".into()));
                }
                name = Some(argument.to_owned());
            }
            "normalized" => {
                if !argument.is_empty() {
                    return Err(fail(format!(
                        "`@normalized` takes nothing after it, found '{argument}'"
                    )));
                }
                normalized = true;
            }
            "bound" => {
                let value = number(argument).filter(|b| *b > 0.0).ok_or_else(|| {
                    fail(format!(
                        "`@bound` needs a positive finite number, found '{argument}'"
                    ))
                })?;
                bound = Some(value);
            }
            "returns" => {
                if returns.is_some() {
                    return Err(fail("a second `@returns` line".into()));
                }
                returns = Some(Returns::from_word(argument).map_err(fail)?);
            }
            "param" => {
                let param = parse_param(argument).map_err(fail)?;
                if params.iter().any(|p| p.name == param.name) {
                    return Err(fail(format!(
                        "parameter '{}' is declared twice",
                        param.name
                    )));
                }
                if params.len() == MAX_PARAMS {
                    return Err(fail(format!(
                        "more than {MAX_PARAMS} parameters; a model takes at most {MAX_PARAMS}"
                    )));
                }
                params.push(param);
            }
            other => {
                return Err(fail(format!(
                    "unknown header line '@{other}' (known: @model, @param, @normalized, @bound, @returns)"
                )));
            }
        }
    }
    let name = name.ok_or_else(|| ModelFileError::Header {
        at: Place {
            origin: origin.to_owned(),
            line: 1,
            column: 1,
        },
        message: "no `// @model NAME` line: a model file names its model".to_owned(),
    })?;
    Ok(Header {
        name,
        normalized,
        bound,
        returns: returns.unwrap_or_default(),
        params,
    })
}

/// `NAME MIN..MAX = DEFAULT linear|log`.
fn parse_param(text: &str) -> Result<ParamDecl, String> {
    let usage =
        || format!("expected `@param NAME MIN..MAX = DEFAULT linear|log`, found '@param {text}'");
    let (name, rest) = text.split_once(char::is_whitespace).ok_or_else(usage)?;
    if !is_identifier(name) {
        return Err(format!(
            "parameter name '{name}' is not an identifier (letters, digits, _; not a digit first)"
        ));
    }
    let (range, rest) = rest.trim().split_once('=').ok_or_else(usage)?;
    let (min, max) = range.trim().split_once("..").ok_or_else(usage)?;
    let mut words = rest.split_whitespace();
    let (Some(default), Some(scale), None) = (words.next(), words.next(), words.next()) else {
        return Err(usage());
    };
    let read = |what: &str, text: &str| {
        number(text)
            .ok_or_else(|| format!("{what} of '{name}': expected a finite number, found '{text}'"))
    };
    let (min, max, default) = (
        read("min", min)?,
        read("max", max)?,
        read("default", default)?,
    );
    let scale = match scale {
        "linear" => ParamScale::Linear,
        "log" => ParamScale::Log,
        other => {
            return Err(format!(
                "unknown scale '{other}' of '{name}': expected linear or log"
            ));
        }
    };
    if min >= max {
        return Err(format!("'{name}': min {min} is not below max {max}"));
    }
    if !(min..=max).contains(&default) {
        return Err(format!(
            "'{name}': default {default} lies outside {min}..{max}"
        ));
    }
    if scale == ParamScale::Log && min <= 0.0 {
        return Err(format!(
            "'{name}': a log scale needs min above 0, found {min}"
        ));
    }
    Ok(ParamDecl {
        name: name.to_owned(),
        min,
        max,
        default,
        scale,
        kind: ParamKind::Float,
    })
}

fn number(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok().filter(|v| v.is_finite())
}

/// Whether `text` is a WGSL-style identifier (ASCII only: enough for parameter names).
#[must_use]
pub fn is_identifier(text: &str) -> bool {
    let mut chars = text.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && text != "_"
}

/// The 1-based character column of the 1-based byte column `byte_column` in `line`.
fn char_column(line: &str, byte_column: usize) -> usize {
    line.get(..byte_column.saturating_sub(1))
        .map_or(byte_column, |prefix| prefix.chars().count() + 1)
}

#[cfg(test)]
mod tests {
    use std::fmt::Write as _;

    use super::*;

    #[test]
    fn a_full_header_reads_back() {
        let header = parse_header(
            "// @model GGX (Trowbridge-Reitz)\n// A comment: free text.\n// @normalized\n\
             // @bound 1000\n// @param roughness 0.02..1 = 0.25 linear\n\
             //   @param exponent 0.5..4096 = 32 log\nfn f() {}\n",
            "m.wgsl",
        )
        .expect("valid");
        assert_eq!(header.name, "GGX (Trowbridge-Reitz)");
        assert!(header.normalized);
        assert_eq!(header.bound, Some(1000.0));
        assert_eq!(header.returns, Returns::Factor, "factor without the line");
        assert_eq!(header.params.len(), 2);
        assert_eq!(
            header.params[1],
            ParamDecl {
                name: "exponent".to_owned(),
                min: 0.5,
                max: 4096.0,
                default: 32.0,
                scale: ParamScale::Log,
                kind: ParamKind::Float,
            }
        );
    }

    #[test]
    fn bad_header_lines_are_named_at_their_place() {
        let cases = [
            (
                "// @param r 1..0.5 = 0.7 linear",
                "min 1 is not below max 0.5",
            ),
            ("// @param r 0..1 = 2 linear", "default 2 lies outside 0..1"),
            ("// @param r 0..1 = 0.5 cubic", "unknown scale 'cubic'"),
            (
                "// @param r 0..1 = 0.5 log",
                "a log scale needs min above 0",
            ),
            ("// @param 2r 0..1 = 0.5 linear", "is not an identifier"),
            (
                "// @param r 0..x = 0.5 linear",
                "max of 'r': expected a finite number",
            ),
            (
                "// @param r 0..1 linear",
                "expected `@param NAME MIN..MAX = DEFAULT",
            ),
            (
                "// @parm r 0..1 = 0.5 linear",
                "unknown header line '@parm'",
            ),
            ("// @bound -1", "`@bound` needs a positive finite number"),
            ("// @normalized yes", "`@normalized` takes nothing after it"),
            (
                "// @returns radiance",
                "`@returns` takes brdf or factor, found 'radiance'",
            ),
        ];
        for (line, wanted) in cases {
            let text = format!("// @model M\n{line}\n");
            let e = parse_header(&text, "m.wgsl").expect_err(line);
            let shown = e.to_string();
            assert!(shown.starts_with("m.wgsl:2:4: "), "{line}: {shown}");
            assert!(shown.contains(wanted), "{line}: {shown}");
        }
        let e = parse_header(
            "// @model M\n// @param r 0..1 = 0.5 linear\n// @param r 0..2 = 1 linear\n",
            "m.wgsl",
        )
        .expect_err("duplicate");
        assert_eq!(e.to_string(), "m.wgsl:3:4: parameter 'r' is declared twice");
        let brdf = parse_header("// @model M\n// @returns brdf\n", "m.wgsl").expect("brdf");
        assert_eq!(brdf.returns, Returns::Brdf);
        let e = parse_header(
            "// @model M\n// @returns brdf\n// @returns brdf\n",
            "m.wgsl",
        )
        .expect_err("twice");
        assert_eq!(e.to_string(), "m.wgsl:3:4: a second `@returns` line");
        let many = |count: usize| {
            let mut text = "// @model M\n".to_owned();
            for i in 0..count {
                let _ = writeln!(text, "// @param p{i} 0..1 = 0.5 linear");
            }
            parse_header(&text, "m.wgsl")
        };
        assert_eq!(many(32).expect("32 parameters").params.len(), 32);
        let e = many(33).expect_err("33 parameters");
        assert_eq!(
            e.to_string(),
            "m.wgsl:34:4: more than 32 parameters; a model takes at most 32"
        );
        let e = parse_header("fn f() {}\n", "m.wgsl").expect_err("no model line");
        assert!(
            e.to_string()
                .starts_with("m.wgsl:1:1: no `// @model NAME` line"),
            "{e}"
        );
    }
}
