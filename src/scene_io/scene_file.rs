//! Scene files: a [`Scene`] as TOML, read back with errors that point into the file.
//!
//! A scene file holds the fields of [`Scene`] under their own names (`[camera]`, `[light]`,
//! `[floor]`, `[material]`, `[view]` and the top-level `model`, `color_mode`,
//! `show_light_marker`). A field the file leaves out takes the chapter's default; a field the
//! tool does not know is an error, so that a typo never passes silently. Every value is then
//! checked by [`Scene::validate`], never clamped.
//!
//! Every error names the file, the line and column (1-based) and the dotted field, and says what
//! is allowed:
//!
//! ```text
//! scenes/a.toml:3:5: light.position.y: expected a finite number in [-10000, 10000], found NaN
//! ```
//!
//! A relative `floor.texture_path` in a file loaded by [`load_scene`] names a file beside the
//! scene file, not one in the working folder; [`save_scene`] writes it back the same way.

use std::io::Read as _;
use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::Serialize;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

use crate::export::ExportError;
use crate::scene::{ColorMode, Scene, SceneError, ViewMode};
use crate::shading::Model;

/// The largest scene file read, in bytes: a scene is well under 2 KiB, so anything this big is
/// not one.
pub const MAX_SCENE_FILE_BYTES: u64 = 1 << 20;

/// Where in a scene file a problem is: the file, the 1-based line and column, the dotted field.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    /// The file's name as the user gave it (or a description such as `shot.png[chunk]`).
    pub origin: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, counted in characters.
    pub column: usize,
    /// Dotted path of the field, e.g. `light.position.y`; empty where the problem lies outside
    /// any field (a broken table header at the top of the file, say).
    pub field: String,
}

impl std::fmt::Display for Location {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}:{}", self.origin, self.line, self.column)?;
        if !self.field.is_empty() {
            write!(f, ": {}", self.field)?;
        }
        Ok(())
    }
}

/// A scene file that could not be read, understood, accepted or written.
#[derive(Debug, thiserror::Error)]
pub enum SceneFileError {
    /// The file could not be read (missing, unreadable, a folder, too large).
    #[error("{origin}: cannot read the scene file: {reason}")]
    Read {
        /// The file.
        origin: String,
        /// The operating system's reason, or why the file was refused.
        reason: String,
    },
    /// The file is not UTF-8 text, as TOML must be.
    #[error(
        "{at}: not UTF-8 text (byte 0x{byte:02x}); a scene file is TOML, which is always UTF-8"
    )]
    NotUtf8 {
        /// Where the first byte that is not UTF-8 lies.
        at: Location,
        /// That byte.
        byte: u8,
    },
    /// The file is not valid TOML.
    #[error("{at}: invalid TOML: {problem}")]
    Syntax {
        /// Where the parser stopped, and the field it was reading if it knows.
        at: Location,
        /// The parser's account.
        problem: String,
    },
    /// A field the tool does not know, or a value of the wrong type.
    #[error("{at}: {problem}")]
    Field {
        /// Where the field or value is.
        at: Location,
        /// What is wrong and what is allowed.
        problem: String,
    },
    /// A value of the right type outside the accepted range ([`Scene::validate`]).
    #[error("{at}: {problem}")]
    Value {
        /// Where the value is (or the nearest enclosing table when the file leaves it out).
        at: Location,
        /// What is wrong and what is allowed.
        problem: String,
    },
    /// The scene to be written is not valid, so the file could not be read back.
    #[error("not saving an invalid scene: {0}")]
    Invalid(#[from] SceneError),
    /// The scene could not be expressed as TOML (a texture path that is not UTF-8, say).
    #[error("cannot write the scene as TOML: {reason}")]
    Serialize {
        /// The serializer's reason.
        reason: String,
    },
    /// Writing the file failed; nothing was left behind.
    #[error(transparent)]
    Save(#[from] ExportError),
}

impl SceneFileError {
    /// The place in the file the error points at, for errors that have one.
    #[must_use]
    pub fn location(&self) -> Option<&Location> {
        match self {
            Self::NotUtf8 { at, .. }
            | Self::Syntax { at, .. }
            | Self::Field { at, .. }
            | Self::Value { at, .. } => Some(at),
            _ => None,
        }
    }
}

/// Reads a scene from TOML `text`; `origin` names the text in errors (usually the file name).
///
/// Missing fields take the chapter's defaults; unknown fields, wrong types and values outside
/// the accepted ranges are errors. An empty text is the default scene. A relative
/// `floor.texture_path` is returned as written (see [`load_scene`] for file-relative paths).
///
/// # Errors
/// [`SceneFileError::Syntax`], [`SceneFileError::Field`] or [`SceneFileError::Value`], naming
/// `origin`, the line, the column and the field.
pub fn parse_scene(text: &str, origin: &str) -> Result<Scene, SceneFileError> {
    let doc = Document { text, origin };
    let root = match DeTable::parse(text) {
        Ok(root) => root,
        Err(e) => return Err(doc.syntax_error(&e)),
    };
    let scene: Scene = match toml::from_str(text) {
        Ok(scene) => scene,
        Err(e) => return Err(doc.field_error(root.get_ref(), &e)),
    };
    if let Err(e) = check_scene(&scene) {
        return Err(doc.value_error(root.get_ref(), &e));
    }
    Ok(scene)
}

/// [`Scene::validate`], and a texture path that is not empty: what every scene file must pass.
fn check_scene(scene: &Scene) -> Result<(), SceneError> {
    scene.validate()?;
    if let Some(path) = &scene.floor.texture_path
        && path.as_os_str().is_empty()
    {
        return Err(SceneError {
            field: "floor.texture_path".to_owned(),
            problem: "expected the path of a PNG or JPEG file, found an empty string \
                      (leave the field out to use the embedded wood)"
                .to_owned(),
        });
    }
    Ok(())
}

/// Reads the scene file at `path`. A relative `floor.texture_path` is resolved against the
/// scene file's folder.
///
/// # Errors
/// [`SceneFileError::Read`] when the file cannot be read (naming it and the operating system's
/// reason), [`SceneFileError::NotUtf8`], and the errors of [`parse_scene`].
pub fn load_scene(path: &Path) -> Result<Scene, SceneFileError> {
    let origin = path.display().to_string();
    let bytes =
        read_bounded(path, MAX_SCENE_FILE_BYTES).map_err(|reason| SceneFileError::Read {
            origin: origin.clone(),
            reason,
        })?;
    let text = match std::str::from_utf8(&bytes) {
        Ok(text) => text,
        Err(e) => {
            let valid = e.valid_up_to();
            // The prefix up to `valid` is UTF-8 by definition; the fallback is never taken.
            let prefix = std::str::from_utf8(&bytes[..valid]).unwrap_or_default();
            let (line, column) = line_column(prefix, prefix.len());
            return Err(SceneFileError::NotUtf8 {
                at: Location {
                    origin,
                    line,
                    column,
                    field: field_by_lines(prefix, prefix.len()),
                },
                byte: bytes[valid],
            });
        }
    };
    let mut scene = parse_scene(text, &origin)?;
    resolve_texture_path(&mut scene, path);
    Ok(scene)
}

/// Makes a relative `floor.texture_path` relative to the folder of `scene_file` instead of the
/// working folder.
pub(crate) fn resolve_texture_path(scene: &mut Scene, scene_file: &Path) {
    if let Some(texture) = &mut scene.floor.texture_path
        && texture.is_relative()
        && let Some(folder) = scene_file.parent()
    {
        *texture = folder.join(&*texture);
    }
}

/// Reads at most `limit` bytes of `path`; a longer file is refused rather than cut.
pub(crate) fn read_bounded(path: &Path, limit: u64) -> Result<Vec<u8>, String> {
    let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let mut bytes = Vec::new();
    // One byte past the limit tells a file of exactly `limit` bytes from a longer one.
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > limit {
        return Err(format!("larger than {limit} bytes: not a scene"));
    }
    Ok(bytes)
}

/// The scene as TOML text, every field written out (f32 values in their shortest form that
/// reads back to the same number).
///
/// # Errors
/// [`SceneFileError::Invalid`] if the scene fails [`Scene::validate`] or has an empty texture
/// path (such a file could not be read back), [`SceneFileError::Serialize`] if a texture path
/// is not UTF-8.
pub fn to_toml(scene: &Scene) -> Result<String, SceneFileError> {
    check_scene(scene)?;
    toml::to_string(scene).map_err(|e| SceneFileError::Serialize {
        reason: e.to_string(),
    })
}

/// Writes `scene` to `path` as TOML, atomically; an existing file is replaced only with
/// `overwrite`. A texture path is written relative to the scene file's folder when the texture
/// lies inside it, and absolute otherwise, so that [`load_scene`] finds the same file.
///
/// # Errors
/// As [`to_toml`], and [`SceneFileError::Save`] when the file cannot be written.
pub fn save_scene(path: &Path, scene: &Scene, overwrite: bool) -> Result<(), SceneFileError> {
    let mut scene = scene.clone();
    if let Some(texture) = &scene.floor.texture_path {
        scene.floor.texture_path = Some(texture_path_for_file(texture, path));
    }
    let text = to_toml(&scene)?;
    crate::export::write_atomic(path, text.as_bytes(), overwrite)?;
    Ok(())
}

/// `texture` (relative to the working folder, or absolute) as it should be written into the
/// scene file at `scene_file`.
fn texture_path_for_file(texture: &Path, scene_file: &Path) -> PathBuf {
    let folder = match scene_file.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let (Ok(texture_abs), Ok(folder_abs)) =
        (std::path::absolute(texture), std::path::absolute(folder))
    else {
        // No working folder to resolve against: keep the path as the user gave it.
        return texture.to_path_buf();
    };
    match texture_abs.strip_prefix(&folder_abs) {
        Ok(inside) if !inside.as_os_str().is_empty() => inside.to_path_buf(),
        _ => texture_abs,
    }
}

/// 1-based line and character column of byte `offset` in `text`.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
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
fn field_by_lines(text: &str, offset: usize) -> String {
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
struct Document<'a> {
    text: &'a str,
    origin: &'a str,
}

impl Document<'_> {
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

    fn syntax_error(&self, e: &toml::de::Error) -> SceneFileError {
        let offset = e.span().map_or(0, |s| s.start);
        SceneFileError::Syntax {
            at: self.location(offset, field_by_lines(self.text, offset)),
            problem: e.message().to_owned(),
        }
    }

    fn field_error(&self, root: &DeTable<'_>, e: &toml::de::Error) -> SceneFileError {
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

    fn value_error(&self, root: &DeTable<'_>, e: &SceneError) -> SceneFileError {
        let wanted: Vec<&str> = e.field.split('.').collect();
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
struct Schema {
    root: Option<toml::Value>,
}

impl Schema {
    fn new() -> Self {
        // Every field written out, the optional texture path included.
        let mut full = Scene::default();
        full.floor.texture_path = Some(PathBuf::from("texture.png"));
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
    fn describe(path: &str, expected: &toml::Value) -> String {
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
fn enum_choices(path: &str) -> Option<Vec<String>> {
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

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp)]

    use super::*;

    fn error(text: &str) -> SceneFileError {
        parse_scene(text, "t.toml").expect_err("the text is refused")
    }

    fn located(text: &str) -> (Location, String) {
        let e = error(text);
        let at = e.location().cloned().expect("a located error");
        (at, e.to_string())
    }

    #[test]
    fn line_and_column_are_one_based_characters() {
        assert_eq!(line_column("", 0), (1, 1));
        assert_eq!(line_column("ab\ncd", 4), (2, 2));
        assert_eq!(line_column("é = 1", 2), (1, 2));
        assert_eq!(line_column("\u{feff}a = 1", 3), (1, 1));
        // Past the end, or inside a character: clamped to a boundary.
        assert_eq!(line_column("ab", 10), (1, 3));
        assert_eq!(line_column("é", 1), (1, 1));
    }

    #[test]
    fn empty_text_is_the_default_scene() {
        assert_eq!(parse_scene("", "t.toml").expect("valid"), Scene::default());
        assert_eq!(
            parse_scene("# nothing\n\n", "t.toml").expect("valid"),
            Scene::default()
        );
    }

    #[test]
    fn missing_fields_take_the_defaults() {
        let s = parse_scene("[light]\nposition = [1, 2.5, -3]\n", "t.toml").expect("valid");
        assert_eq!(s.light.position, glam::Vec3::new(1.0, 2.5, -3.0));
        assert_eq!(s.camera, Scene::default().camera);
    }

    #[test]
    fn nan_is_refused_at_its_component() {
        let (at, msg) = located("[light]\nposition = [0, nan, 1]\n");
        assert_eq!((at.line, at.column), (2, 16));
        assert_eq!(at.field, "light.position.y");
        assert_eq!(
            msg,
            "t.toml:2:16: light.position.y: expected a finite number in [-10000, 10000], found NaN"
        );
    }

    #[test]
    fn dotted_and_inline_keys_are_found() {
        let (at, _) = located("light.position = [0, 0, 1e9]\n");
        assert_eq!(
            (at.line, at.column, at.field.as_str()),
            (1, 25, "light.position.z")
        );
        let (at, _) = located("\n\ncamera = { fov_y_deg = 0 }\n");
        assert_eq!(
            (at.line, at.column, at.field.as_str()),
            (3, 24, "camera.fov_y_deg")
        );
    }

    #[test]
    fn a_default_that_becomes_invalid_says_so() {
        let (at, msg) = located("# far stays 100\n[camera]\nnear = 200\n");
        assert_eq!(at.field, "camera.far");
        // Points at the table that should hold the field.
        assert_eq!((at.line, at.column), (2, 1));
        assert!(msg.contains("not set in the file"), "{msg}");
    }

    #[test]
    fn overflow_to_infinity_is_explained() {
        let (at, msg) = located("[floor]\nsize = 1e300\n");
        assert_eq!(
            (at.line, at.column, at.field.as_str()),
            (2, 8, "floor.size")
        );
        assert!(
            msg.contains("found inf (1e300 is beyond the range"),
            "{msg}"
        );
    }

    #[test]
    fn wrong_types_name_the_field_and_the_expected_kind() {
        let (at, msg) = located("[camera]\nnear = \"x\"\n");
        assert_eq!(
            (at.line, at.column, at.field.as_str()),
            (2, 8, "camera.near")
        );
        assert!(
            msg.ends_with("expected a number, found a string \"x\""),
            "{msg}"
        );
        let (at, msg) = located("light = [0, 1, 2]\n");
        assert_eq!(at.field, "light");
        assert!(msg.contains("expected a table"), "{msg}");
        let (at, msg) = located("[[light]]\nposition = [0, 1, 2]\n");
        assert_eq!((at.line, at.field.as_str()), (1, "light"));
        assert!(msg.contains("found an array of tables"), "{msg}");
        let (at, msg) = located("[light]\nposition = [0, 1]\n");
        assert_eq!(at.field, "light.position");
        assert!(
            msg.contains("array of 3 numbers [x, y, z], found 2 values"),
            "{msg}"
        );
        let (at, msg) = located("[light]\nposition = [0, true, 1]\n");
        assert_eq!(at.field, "light.position.y");
        assert!(msg.contains("found a boolean true"), "{msg}");
        let (at, msg) = located("model = 1\n");
        assert_eq!(at.field, "model");
        assert!(
            msg.contains(r#"expected one of "phong", "blinn-phong", found a number 1"#),
            "{msg}"
        );
    }

    #[test]
    fn unknown_fields_and_variants_list_what_is_allowed() {
        let (at, msg) = located("[light]\nposition = [0, 1, 2]\ncolour = 3\n");
        assert_eq!(
            (at.line, at.column, at.field.as_str()),
            (3, 1, "light.colour")
        );
        assert!(
            msg.contains("unknown field `colour`, expected `position`"),
            "{msg}"
        );
        let (at, msg) = located("[view]\nmode = \"wide\"\n");
        assert_eq!((at.line, at.column, at.field.as_str()), (2, 8, "view.mode"));
        assert!(msg.contains("unknown variant `wide`"), "{msg}");
        let (_, msg) = located("[view]\nmodel = \"phong\"\n");
        assert!(
            msg.contains("put it above the first [table] header"),
            "{msg}"
        );
    }

    #[test]
    fn syntax_errors_name_the_field_being_read() {
        let (at, msg) = located("[light]\nposition = [1, 2, 3\n");
        assert_eq!(at.field, "light.position");
        assert_eq!(at.line, 2);
        assert!(msg.contains("invalid TOML: unclosed array"), "{msg}");
        let (at, _) = located("[camera]\nnear = 0.1\nfar = = 3\n");
        assert_eq!((at.line, at.field.as_str()), (3, "camera.far"));
        let (at, _) = located("[camera]\nnear = 0.1\n\n!\n");
        assert_eq!((at.line, at.field.as_str()), (4, "camera"));
        let (at, msg) = located("[light\n");
        assert_eq!((at.line, at.field.as_str()), (1, "light"));
        assert!(msg.contains("unclosed table"), "{msg}");
        let (at, _) = located("[camera]\nnear = 0.1\nnear = 0.2\n");
        assert_eq!(
            (at.line, at.column, at.field.as_str()),
            (3, 1, "camera.near")
        );
        let (at, _) = located("[light]\n[light]\n");
        assert_eq!((at.line, at.field.as_str()), (2, "light"));
        let (at, _) = located("model = phong\n");
        assert_eq!((at.line, at.column, at.field.as_str()), (1, 9, "model"));
    }

    #[test]
    fn fields_are_read_from_the_lines() {
        assert_eq!(field_by_lines("a = 1", 4), "a");
        assert_eq!(field_by_lines("[x.y] # c\nb.c = [", 15), "x.y.b.c");
        assert_eq!(field_by_lines("[[x]]\n\"q\" = 1\n", 9), "x.q");
        assert_eq!(field_by_lines("[x]\n  1, 2]\n", 6), "x");
        assert_eq!(field_by_lines("\u{feff}[x\n", 3), "x");
        assert_eq!(field_by_lines("", 0), "");
    }

    #[test]
    fn an_empty_texture_path_is_refused() {
        let (at, msg) = located("[floor]\ntexture_path = \"\"\n");
        assert_eq!((at.line, at.field.as_str()), (2, "floor.texture_path"));
        assert!(msg.contains("found an empty string"), "{msg}");
    }

    #[test]
    fn enum_choices_cover_every_string_field() {
        let schema = Schema::new();
        let root = schema
            .root
            .as_ref()
            .and_then(toml::Value::as_table)
            .expect("a table");
        let mut strings = Vec::new();
        for (key, value) in root {
            match value {
                toml::Value::String(_) => strings.push(key.clone()),
                toml::Value::Table(t) => {
                    for (k, v) in t {
                        if v.is_str() {
                            strings.push(format!("{key}.{k}"));
                        }
                    }
                }
                _ => {}
            }
        }
        strings.sort();
        assert_eq!(
            strings,
            ["color_mode", "floor.texture_path", "model", "view.mode"]
        );
        for path in ["color_mode", "model", "view.mode"] {
            assert!(enum_choices(path).is_some_and(|c| c.len() >= 2), "{path}");
        }
    }

    #[test]
    fn texture_paths_are_written_relative_to_the_scene_file() {
        let dir = std::path::absolute("some/dir").expect("absolute");
        assert_eq!(
            texture_path_for_file(&dir.join("t.png"), &dir.join("a.toml")),
            PathBuf::from("t.png")
        );
        let elsewhere = std::path::absolute("other/t.png").expect("absolute");
        assert_eq!(
            texture_path_for_file(&elsewhere, &dir.join("a.toml")),
            elsewhere
        );
        // Relative to the working folder: made absolute unless it lies beside the file.
        assert_eq!(
            texture_path_for_file(Path::new("t.png"), Path::new("a.toml")),
            PathBuf::from("t.png")
        );
        assert!(texture_path_for_file(Path::new("t.png"), Path::new("sub/a.toml")).is_absolute());
    }
}
