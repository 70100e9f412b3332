//! BRDF Explorer's `.brdf` files: the container (a first line `analytic`, a parameter block, a
//! GLSL shader block defining `vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)`) read into a
//! model's header and GLSL, which goes through the `.glsl` path ([`super::glsl`]).
//!
//! ```text
//! analytic
//! ::begin parameters
//! float n 1 1000 100        # NAME MIN MAX DEFAULT: a slider
//! bool divide_by_NdotL 1    # NAME DEFAULT: a checkbox
//! color Cs 1 1 1            # NAME R G B: a colour picker
//! ::end parameters
//! ::begin shader
//! vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { ... }
//! ::end shader
//! ```
//!
//! `#` starts a comment in the parameter block; lines outside the blocks are ignored, as BRDF
//! Explorer ignores them. A `float` becomes a slider over [MIN, MAX], a `bool` a checkbox (a
//! parameter of 0 or 1), a `color` a colour picker (three parameters `NAME_r`, `NAME_g`,
//! `NAME_b` in 0..1). The shader block goes through the GLSL path ([`super::brdf_glsl`]); the
//! model returns a BRDF ([`Returns::Brdf`]: the floor lights it f · N·L), its RGB reduced to
//! its luminance; X and Y are the tangent frame every model gets (`shared/vectors.wgsl`). Every
//! error names the place in the file.

use std::path::Path;

use super::brdf_glsl::{BRDF_SIGNATURE, blank_outside, translate_brdf};
use super::brdf_param::Declared;
use super::header::{Header, Returns, is_identifier};
use super::naga_messages::place_at;
use super::{MAX_PARAMS, ModelFileError, Place, RESERVED_PREFIX};

/// The first line of the files this tool reads.
const ANALYTIC: &str = "analytic";

/// What `::begin`/`::end` lines a file may hold.
const BLOCKS: [&str; 2] = ["parameters", "shader"];

/// The container read: the parameters and the shader block's byte range.
struct Container {
    params: Vec<Declared>,
    shader: std::ops::Range<usize>,
}

/// A problem at a line (1-based) and byte column (1-based) of the file.
type LineProblem = (usize, usize, String);

/// Reads a `.brdf` file's container and translates its shader: the model's header (named by the
/// file, `@returns brdf`) and WGSL.
///
/// # Errors
/// [`ModelFileError::Brdf`] for the container, [`ModelFileError::Glsl`] for the shader, at their
/// place in the file.
pub fn parse_brdf(source: &str, origin: &str) -> Result<(Header, String), ModelFileError> {
    let container = read_container(source).map_err(|(line, column, message)| {
        let text = source.lines().nth(line - 1).unwrap_or("");
        ModelFileError::Brdf {
            at: Place {
                origin: origin.to_owned(),
                line,
                column: text
                    .get(..column - 1)
                    .map_or(column, |p| p.chars().count() + 1),
            },
            message,
        }
    })?;
    let header = Header {
        name: Path::new(origin)
            .file_name()
            .map_or_else(|| origin.to_owned(), |n| n.to_string_lossy().into_owned()),
        normalized: false,
        bound: None,
        returns: Returns::Brdf,
        params: container.params.iter().flat_map(Declared::decls).collect(),
    };
    let blanked = blank_outside(source, &container.shader);
    let wgsl = translate_brdf(&blanked, container.shader.start, &header, &container.params)
        .map_err(|(offset, message)| ModelFileError::Glsl {
            at: place_at(&blanked, offset, origin),
            message,
        })?;
    Ok((header, wgsl))
}

/// Which block a line is in.
#[derive(Clone, Copy, PartialEq)]
enum State {
    Outside,
    Parameters,
    Shader,
}

/// The container as read so far.
struct Reader {
    state: State,
    params: Vec<Declared>,
    /// The line and column of the block last opened.
    opened: (usize, usize),
    shader: Option<std::ops::Range<usize>>,
}

/// One line of the file: its number, the byte offsets of its start and of the next line's,
/// and its text.
struct Line<'a> {
    number: usize,
    start: usize,
    next: usize,
    text: &'a str,
}

impl Line<'_> {
    /// The byte column of its first character that is not blank.
    fn indent(&self) -> usize {
        self.text.len() - self.text.trim_start().len() + 1
    }

    fn fail(&self, message: String) -> LineProblem {
        (self.number, self.indent(), message)
    }
}

impl Reader {
    /// A `::begin`/`::end` line.
    fn marker(&mut self, line: &Line<'_>, marker: &str) -> Result<(), LineProblem> {
        let trimmed = line.text.trim();
        let (word, block) = marker
            .split_once(char::is_whitespace)
            .map_or((marker, ""), |(w, b)| (w, b.trim()));
        if !BLOCKS.contains(&block) || !["begin", "end"].contains(&word) {
            return Err(line.fail(format!(
                "unknown line '{trimmed}': a .brdf file has '::begin parameters', \
                 '::end parameters', '::begin shader' and '::end shader'"
            )));
        }
        self.state = match (self.state, word, block) {
            (State::Outside, "begin", "parameters") => {
                self.opened = (line.number, line.indent());
                State::Parameters
            }
            (State::Outside, "begin", "shader") => {
                if self.shader.is_some() {
                    return Err(line.fail("a second shader block".to_owned()));
                }
                self.opened = (line.number, line.indent());
                self.shader = Some(line.next..line.next);
                State::Shader
            }
            (State::Parameters, "end", "parameters") => State::Outside,
            (State::Shader, "end", "shader") => {
                if let Some(range) = self.shader.as_mut() {
                    range.end = line.start;
                }
                State::Outside
            }
            (State::Shader, ..) => {
                return Err(line.fail(format!(
                    "'{trimmed}' inside the shader block opened at line {}: close it with \
                     '::end shader' first",
                    self.opened.0
                )));
            }
            (State::Parameters, ..) => {
                return Err(line.fail(format!(
                    "'{trimmed}': the parameter block opened at line {} is still open",
                    self.opened.0
                )));
            }
            (State::Outside, ..) => {
                return Err(line.fail(format!("'{trimmed}': no such block is open")));
            }
        };
        Ok(())
    }

    /// The container, once every line is read.
    fn finish(self, source: &str) -> Result<Container, LineProblem> {
        let (line, column) = self.opened;
        match self.state {
            State::Outside => {}
            State::Parameters => {
                return Err((
                    line,
                    column,
                    "'::begin parameters' has no '::end parameters'".to_owned(),
                ));
            }
            State::Shader => {
                return Err((
                    line,
                    column,
                    "'::begin shader' has no '::end shader': the shader block runs to the end \
                     of the file"
                        .to_owned(),
                ));
            }
        }
        let shader = self.shader.ok_or_else(|| {
            (
                source.lines().count().max(1),
                1,
                format!(
                    "no '::begin shader' block: a .brdf file defines `{BRDF_SIGNATURE}` in one"
                ),
            )
        })?;
        Ok(Container {
            params: self.params,
            shader,
        })
    }
}

/// Reads the container: the first line, the blocks, the parameters.
fn read_container(source: &str) -> Result<Container, LineProblem> {
    let first = source.lines().next().unwrap_or("").trim();
    if first != ANALYTIC {
        let shown: String = first.chars().take(40).collect();
        return Err((
            1,
            1,
            format!(
                "not an analytic .brdf file: the first line is '{shown}', not '{ANALYTIC}'; \
                 supported: BRDF Explorer's analytic .brdf files (a first line 'analytic', \
                 '::begin parameters' ... '::end parameters', '::begin shader' ... \
                 '::end shader' with `{BRDF_SIGNATURE}`), not measured data, .binary files or \
                 images"
            ),
        ));
    }
    let mut reader = Reader {
        state: State::Outside,
        params: Vec::new(),
        opened: (0, 0),
        shader: None,
    };
    let mut offset = 0;
    for (index, text) in source.split_inclusive('\n').enumerate() {
        let line = Line {
            number: index + 1,
            start: offset,
            next: offset + text.len(),
            text,
        };
        offset = line.next;
        if let Some(marker) = text.trim().strip_prefix("::") {
            reader.marker(&line, marker)?;
        } else if reader.state == State::Parameters
            && let Some(param) = read_param(text, line.number, &reader.params)?
        {
            reader.params.push(param);
            let count: usize = reader.params.iter().map(|p| p.decls().len()).sum();
            if count > MAX_PARAMS {
                return Err(line.fail(format!(
                    "{count} parameter values (a color counts 3); a model takes at most \
                     {MAX_PARAMS}"
                )));
            }
        }
    }
    reader.finish(source)
}

/// One line of the parameter block (`#` to the end is a comment), or nothing for a blank one.
fn read_param(
    line: &str,
    number: usize,
    before: &[Declared],
) -> Result<Option<Declared>, LineProblem> {
    let text = line.split('#').next().unwrap_or("");
    let words: Vec<(usize, &str)> = words_at(text);
    let Some(&(type_at, kind)) = words.first() else {
        return Ok(None);
    };
    let fail = |at: usize, message: String| Err((number, at + 1, message));
    let (usage, count) = match kind {
        "float" => ("float NAME MIN MAX DEFAULT", 5),
        "bool" => ("bool NAME DEFAULT", 3),
        "color" => ("color NAME R G B", 5),
        other => {
            return fail(
                type_at,
                format!("unknown parameter type '{other}' (known: float, bool, color)"),
            );
        }
    };
    if words.len() != count {
        return fail(
            type_at,
            format!("expected `{usage}`, found '{}'", text.trim()),
        );
    }
    let (name_at, name) = words[1];
    if !is_identifier(name) || name.starts_with(RESERVED_PREFIX) {
        return fail(
            name_at,
            format!("parameter name '{name}' is not an identifier of the file's own"),
        );
    }
    let param = read_value(kind, name, &words, number)?;
    // A colour's channels are parameters too: none may clash with another's name.
    let names = |p: &Declared| -> Vec<String> {
        std::iter::once(p.name().to_owned())
            .chain(p.decls().into_iter().map(|d| d.name))
            .collect()
    };
    let taken: Vec<String> = before.iter().flat_map(names).collect();
    if let Some(clash) = names(&param).into_iter().find(|n| taken.contains(n)) {
        return fail(name_at, format!("parameter '{clash}' is declared twice"));
    }
    Ok(Some(param))
}

/// The values after a parameter's name (`words` are the line's, with their byte offsets).
fn read_value(
    kind: &str,
    name: &str,
    words: &[(usize, &str)],
    number: usize,
) -> Result<Declared, LineProblem> {
    let fail = |index: usize, message: String| Err((number, words[index].0 + 1, message));
    let number_at = |index: usize| -> Result<f64, LineProblem> {
        let (at, word) = words[index];
        word.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or((
            number,
            at + 1,
            format!("'{name}': expected a finite number, found '{word}'"),
        ))
    };
    let name = name.to_owned();
    match kind {
        "float" => {
            let (min, max, default) = (number_at(2)?, number_at(3)?, number_at(4)?);
            if min >= max {
                return fail(2, format!("'{name}': min {min} is not below max {max}"));
            }
            if !(min..=max).contains(&default) {
                return fail(
                    4,
                    format!("'{name}': default {default} lies outside {min}..{max}"),
                );
            }
            Ok(Declared::Float {
                name,
                min,
                max,
                default,
            })
        }
        "bool" => {
            let default = match words[2].1 {
                "1" | "true" => true,
                "0" | "false" => false,
                word => {
                    return fail(
                        2,
                        format!("'{name}': a bool's default is 0 or 1, found '{word}'"),
                    );
                }
            };
            Ok(Declared::Bool { name, default })
        }
        _ => {
            let mut rgb = [0.0; 3];
            for (channel, value) in rgb.iter_mut().enumerate() {
                *value = number_at(2 + channel)?;
                if !(0.0..=1.0).contains(value) {
                    return fail(
                        2 + channel,
                        format!("'{name}': a colour channel lies in 0..1, found {value}"),
                    );
                }
            }
            Ok(Declared::Color { name, rgb })
        }
    }
}

/// The whitespace-separated words of `text` with their byte offsets.
fn words_at(text: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in text.char_indices() {
        match (c.is_whitespace(), start) {
            (false, None) => start = Some(i),
            (true, Some(s)) => {
                out.push((s, &text[s..i]));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((s, &text[s..]));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const LAMBERT: &str = "analytic\n# a comment\n::begin parameters\n\
        float albedo 0 1 .5   # reflectance\n\
        bool tint 1\n\
        color c 1 0.5 0.25\n\
        ::end parameters\n\
        ::begin shader\n\
        vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n\
        \x20   vec3 k = tint ? c : vec3(1.0);\n\
        \x20   return k * albedo / 3.14159265;\n\
        }\n\
        ::end shader\n";

    #[test]
    fn a_brdf_file_reads_into_parameters_and_wgsl() {
        let (header, wgsl) = parse_brdf(LAMBERT, "dir/lambert.brdf").expect("translates");
        assert_eq!(header.name, "lambert.brdf");
        assert_eq!(header.returns, Returns::Brdf);
        let names: Vec<&str> = header.params.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["albedo", "tint", "c_r", "c_g", "c_b"]);
        let defaults: Vec<f64> = header.params.iter().map(|p| p.default).collect();
        assert_eq!(format!("{defaults:?}"), "[0.5, 1.0, 1.0, 0.5, 0.25]");
        assert_eq!(header.params[1].kind, super::super::ParamKind::Bool);
        assert!(wgsl.contains("fn specular("), "{wgsl}");
        assert!(wgsl.contains("fn BRDF("), "{wgsl}");
    }

    #[test]
    fn container_errors_are_placed_in_the_file() {
        let cases = [
            ("measured\n", "x.brdf:1:1: not an analytic .brdf file"),
            (
                "analytic\n::begin parameters\n  int k 0 1 0\n::end parameters\n",
                "x.brdf:3:3: unknown parameter type 'int'",
            ),
            (
                "analytic\n::begin parameters\nfloat k 0 one 0\n::end parameters\n",
                "x.brdf:3:11: 'k': expected a finite number, found 'one'",
            ),
            (
                "analytic\n::begin shader\nvec3 BRDF() { return vec3(0.0); }\n",
                "x.brdf:2:1: '::begin shader' has no '::end shader'",
            ),
            (
                "analytic\n::begin parameters\nbool b 2\n::end parameters\n",
                "x.brdf:3:8: 'b': a bool's default is 0 or 1",
            ),
        ];
        for (text, wanted) in cases {
            let e = parse_brdf(text, "x.brdf").expect_err(text);
            assert!(e.to_string().starts_with(wanted), "{text}: {e}");
        }
    }
}
