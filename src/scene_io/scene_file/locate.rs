//! Where a scene file goes wrong: turning the TOML parser's and the validator's errors into
//! [`SceneFileError`]s that name the file, the 1-based line and column and the dotted field, and
//! say what is allowed there.

use std::ops::Range;
use std::path::PathBuf;

use serde::Serialize;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

use super::error::{Location, SceneFileError};
use crate::scene::{ColorMode, Scene, SceneError, ViewMode};
use crate::shading::Model;

/// 1-based line and character column of byte `offset` in `text`.
pub(crate) fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let line = before.matches('\n').count() + 1;
    let mut column = before[line_start..].chars().count() + 1;
    // A byte-order mark is not a column anyone can see.
    if line == 1 && text.starts_with('\u{feff}') && column > 1 {
        column -= 1;
    }
    (line, column)
}

/// The field at byte `offset` of a text that does not parse, read from the lines alone: on a
/// table header line, that table; else the key at the start of the line (if the line has
/// one), inside the table of the nearest header above; empty at the top level.
///
/// Multi-line values fool it (their later lines have no key), so it names the table then.
pub(crate) fn field_by_lines(text: &str, offset: usize) -> String {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let line = text[line_start..line_end]
        .trim_start_matches('\u{feff}')
        .trim();
    if line.starts_with('[') {
        return header_name(line);
    }
    let section = text[..line_start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .map(header_name)
        .unwrap_or_default();
    let key = line
        .split_once('=')
        .map(|(key, _)| key.trim())
        .filter(|key| {
            !key.is_empty()
                && key
                    .chars()
                    .all(|c| c.is_alphanumeric() || "_-.\"' ".contains(c))
        })
        .map(|key| {
            key.split('.')
                .map(|part| part.trim().trim_matches(['"', '\'']))
                .collect::<Vec<_>>()
                .join(".")
        });
    match (section.is_empty(), key) {
        (_, None) => section,
        (true, Some(key)) => key,
        (false, Some(key)) => format!("{section}.{key}"),
    }
}

/// The table a header line (`[a.b]`, `[[a]]`, possibly unclosed or with a comment) opens.
fn header_name(line: &str) -> String {
    let inner = line.trim_start_matches('[');
    let inner = inner.split([']', '#']).next().unwrap_or_default();
    inner
        .split('.')
        .map(|part| part.trim().trim_matches(['"', '\'']))
        .collect::<Vec<_>>()
        .join(".")
}

/// One step of a path into the document: a key of a table or an index into an array.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Segment {
    Key(String),
    Index(usize),
}

/// A step of a located path together with the value found there.
struct Step<'t, 'i> {
    segment: Segment,
    value: &'t Spanned<DeValue<'i>>,
}

/// The text being read and its name.
pub(crate) struct Document<'a> {
    text: &'a str,
    origin: &'a str,
}

impl<'a> Document<'a> {
    /// The text of a scene file and the name errors give it.
    pub(crate) fn new(text: &'a str, origin: &'a str) -> Self {
        Self { text, origin }
    }

    fn location(&self, offset: usize, field: String) -> Location {
        let (line, column) = line_column(self.text, offset);
        Location {
            origin: self.origin.to_owned(),
            line,
            column,
            field,
        }
    }

    /// The source text of `span`, if it is short and on one line (for quoting in messages).
    fn literal(&self, span: &Range<usize>) -> Option<&str> {
        let s = self.text.get(span.clone())?.trim();
        (!s.is_empty() && s.len() <= 40 && !s.contains('\n')).then_some(s)
    }

    pub(crate) fn syntax_error(&self, e: &toml::de::Error) -> SceneFileError {
        let offset = e.span().map_or(0, |s| s.start);
        SceneFileError::Syntax {
            at: self.location(offset, field_by_lines(self.text, offset)),
            problem: e.message().to_owned(),
        }
    }

    pub(crate) fn field_error(&self, root: &DeTable<'_>, e: &toml::de::Error) -> SceneFileError {
        let schema = Schema::new();
        let offset = e.span().map_or(0, |s| s.start);
        // Without a span there is nothing to locate: report at the top of the file.
        let steps = e
            .span()
            .and_then(|span| locate(root, span.start))
            .unwrap_or_default();
        // A value of the wrong kind anywhere along the path is the clearest account: report the
        // first one, in words the user can act on.
        let mut schema_node = schema.root.as_ref();
        for (depth, step) in steps.iter().enumerate() {
            let Some(expected) = schema_node.and_then(|node| child(node, &step.segment)) else {
                break;
            };
            let path = schema.display_path(&steps[..=depth]);
            if let Some(problem) = self.kind_mismatch(&path, expected, step.value) {
                return SceneFileError::Field {
                    at: self.location(step.value.span().start, path),
                    problem,
                };
            }
            schema_node = Some(expected);
        }
        let path = schema.display_path(&steps);
        let mut problem = e.message().replace("expected f32", "expected a number");
        if problem.starts_with("unknown field")
            && steps.len() > 1
            && let Some(Segment::Key(key)) = steps.last().map(|s| &s.segment)
            && schema
                .root
                .as_ref()
                .and_then(toml::Value::as_table)
                .is_some_and(|t| t.contains_key(key))
        {
            problem = format!(
                "{problem} (`{key}` is a top-level field: put it above the first [table] header)"
            );
        }
        SceneFileError::Field {
            at: self.location(offset, path),
            problem,
        }
    }

    /// Why `value` cannot be the schema's `expected` kind, if it cannot.
    fn kind_mismatch(
        &self,
        path: &str,
        expected: &toml::Value,
        value: &Spanned<DeValue<'_>>,
    ) -> Option<String> {
        let found = value.get_ref();
        let same_kind = match (expected, found) {
            (toml::Value::Float(_), DeValue::Float(_) | DeValue::Integer(_))
            | (toml::Value::Boolean(_), DeValue::Boolean(_))
            | (toml::Value::String(_), DeValue::String(_))
            | (toml::Value::Table(_), DeValue::Table(_)) => true,
            (toml::Value::Array(want), DeValue::Array(have)) => {
                if want.len() != have.len() {
                    return Some(format!(
                        "expected {}, found {} value{}",
                        Schema::describe(path, expected),
                        have.len(),
                        if have.len() == 1 { "" } else { "s" }
                    ));
                }
                true
            }
            _ => false,
        };
        if same_kind {
            return None;
        }
        let span = value.span();
        let kind = match found {
            DeValue::String(_) => "a string",
            DeValue::Integer(_) | DeValue::Float(_) => "a number",
            DeValue::Boolean(_) => "a boolean",
            DeValue::Datetime(_) => "a date-time",
            DeValue::Array(_)
                if self
                    .text
                    .get(span.clone())
                    .is_some_and(|s| s.starts_with("[[")) =>
            {
                "an array of tables"
            }
            DeValue::Array(_) => "an array",
            DeValue::Table(_) => "a table",
        };
        let literal = match found {
            DeValue::Array(_) | DeValue::Table(_) => None,
            _ => self.literal(&span),
        };
        Some(match literal {
            Some(lit) => format!(
                "expected {}, found {kind} {lit}",
                Schema::describe(path, expected)
            ),
            None => format!(
                "expected {}, found {kind}",
                Schema::describe(path, expected)
            ),
        })
    }

    pub(crate) fn value_error(&self, root: &DeTable<'_>, e: &SceneError) -> SceneFileError {
        // `model_files[0].path` steps through the array as `model_files.0.path` does.
        let dotted = e.field.replace('[', ".").replace(']', "");
        let wanted: Vec<&str> = dotted.split('.').collect();
        let mut table = Some(root);
        let mut found: Vec<&Spanned<DeValue<'_>>> = Vec::new();
        for segment in &wanted {
            let next = match (table, found.last().map(|v| v.get_ref())) {
                (_, Some(DeValue::Array(items))) => axis_index(segment).and_then(|i| items.get(i)),
                (Some(t), _) => t
                    .iter()
                    .find(|(k, _)| k.get_ref() == segment)
                    .map(|(_, v)| v),
                (None, _) => None,
            };
            let Some(next) = next else { break };
            table = next.get_ref().as_table();
            found.push(next);
        }
        let mut problem = e.problem.clone();
        let offset = found.last().map_or(0, |v| v.span().start);
        if found.len() == wanted.len() {
            if let Some(value) = found.last()
                && let DeValue::Float(float) = value.get_ref()
                && (problem.ends_with("found inf") || problem.ends_with("found -inf"))
                && float.as_str().parse::<f64>().is_ok_and(f64::is_finite)
            {
                problem = format!(
                    "{problem} ({} is beyond the range of a 32-bit float, about ±3.4e38)",
                    float.as_str()
                );
            }
        } else {
            problem = format!(
                "{problem} ({} is not set in the file, so this is its default value)",
                e.field
            );
        }
        SceneFileError::Value {
            at: self.location(offset, e.field.clone()),
            problem,
        }
    }
}

/// The index of a vector component named by `segment` (`x`, `y`, `z`) or written as a number.
fn axis_index(segment: &str) -> Option<usize> {
    match segment {
        "x" => Some(0),
        "y" => Some(1),
        "z" => Some(2),
        other => other.parse().ok(),
    }
}

/// The path to the innermost key or value of `table` at byte `offset`.
fn locate<'t, 'i>(table: &'t DeTable<'i>, offset: usize) -> Option<Vec<Step<'t, 'i>>> {
    for (key, value) in table {
        let step = Step {
            segment: Segment::Key(key.get_ref().to_string()),
            value,
        };
        if key.span().contains(&offset) {
            return Some(vec![step]);
        }
        if let Some(mut below) = locate_in_value(value, offset) {
            below.insert(0, step);
            return Some(below);
        }
    }
    None
}

/// The path below `value` to the innermost part at `offset`; empty if that is `value` itself.
fn locate_in_value<'t, 'i>(
    value: &'t Spanned<DeValue<'i>>,
    offset: usize,
) -> Option<Vec<Step<'t, 'i>>> {
    match value.get_ref() {
        // A table's own span may be only its header: look inside it first.
        DeValue::Table(inner) => {
            if let Some(below) = locate(inner, offset) {
                return Some(below);
            }
        }
        DeValue::Array(items) => {
            for (index, item) in items.iter().enumerate() {
                if let Some(mut below) = locate_in_value(item, offset) {
                    below.insert(
                        0,
                        Step {
                            segment: Segment::Index(index),
                            value: item,
                        },
                    );
                    return Some(below);
                }
            }
        }
        _ => {}
    }
    value.span().contains(&offset).then(Vec::new)
}

/// The shape of a scene file, taken from a full scene serialized: which fields are tables,
/// arrays, numbers, booleans or strings, and the names each enum field accepts.
pub(super) struct Schema {
    pub(super) root: Option<toml::Value>,
}

impl Schema {
    pub(super) fn new() -> Self {
        // Every field written out, the optional texture path included.
        let mut full = Scene::default();
        full.floor.texture_path = Some(PathBuf::from("texture.png"));
        full.model_files = vec![crate::scene::ModelFileRef {
            path: PathBuf::from("model.wgsl"),
            params: std::collections::BTreeMap::new(),
            source: None,
            // Not 1, so that the field is written out.
            specular_scale: 2.0,
        }];
        full.shown_model_file = Some(0);
        full.view.left = crate::scene::ModelChoice::File(0);
        full.view.right = crate::scene::ModelChoice::File(1);
        Self {
            root: toml::Value::try_from(&full).ok(),
        }
    }

    /// The node at `path` (already resolved segments).
    fn node(&self, steps: &[Step<'_, '_>]) -> Option<&toml::Value> {
        let mut node = self.root.as_ref()?;
        for step in steps {
            node = child(node, &step.segment)?;
        }
        Some(node)
    }

    /// The dotted path of `steps`: components of 3-vectors are named x, y and z.
    fn display_path(&self, steps: &[Step<'_, '_>]) -> String {
        let mut path = String::new();
        for (depth, step) in steps.iter().enumerate() {
            match &step.segment {
                Segment::Key(key) => {
                    if !path.is_empty() {
                        path.push('.');
                    }
                    path.push_str(key);
                }
                Segment::Index(index) => {
                    let is_vector = self
                        .node(&steps[..depth])
                        .and_then(toml::Value::as_array)
                        .is_some_and(|a| a.len() == 3);
                    match ["x", "y", "z"].get(*index) {
                        Some(axis) if is_vector => {
                            path.push('.');
                            path.push_str(axis);
                        }
                        _ => path = format!("{path}[{index}]"),
                    }
                }
            }
        }
        path
    }

    /// What the field at `path` accepts, in words.
    pub(super) fn describe(path: &str, expected: &toml::Value) -> String {
        match expected {
            toml::Value::Table(_) => format!("a table ([{path}] or {path} = {{ … }})"),
            toml::Value::Array(items) if items.len() == 3 => {
                "an array of 3 numbers [x, y, z]".to_owned()
            }
            toml::Value::Array(items) => format!("an array of {} values", items.len()),
            toml::Value::Float(_) | toml::Value::Integer(_) => "a number".to_owned(),
            toml::Value::Boolean(_) => "true or false".to_owned(),
            toml::Value::String(_) => match enum_choices(path) {
                Some(choices) => format!("one of {}", choices.join(", ")),
                None => "a quoted string".to_owned(),
            },
            toml::Value::Datetime(_) => "a date-time".to_owned(),
        }
    }
}

/// The child of schema `node` at `segment`.
fn child<'v>(node: &'v toml::Value, segment: &Segment) -> Option<&'v toml::Value> {
    match segment {
        Segment::Key(key) => node.as_table()?.get(key),
        Segment::Index(index) => node.as_array()?.get(*index),
    }
}

/// The quoted names an enum field accepts, as they are written in TOML.
pub(super) fn enum_choices(path: &str) -> Option<Vec<String>> {
    fn names<T: Serialize>(all: &[T]) -> Vec<String> {
        all.iter()
            .filter_map(|v| toml::Value::try_from(v).ok())
            .map(|v| v.to_string())
            .collect()
    }
    match path {
        "model" => Some(names(&Model::ALL)),
        "color_mode" => Some(names(&ColorMode::ALL)),
        "view.mode" => Some(names(&ViewMode::ALL)),
        _ => None,
    }
}
