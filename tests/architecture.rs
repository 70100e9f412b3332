//! The house rules of ARCHITECTURE.md, checked on the source itself: the library's top-level
//! modules import only layers below their own, no two files import each other (directly or
//! round a longer circle), and ARCHITECTURE.md names every file of `src/`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The layers of ARCHITECTURE.md: a module may import only modules of a lower rank.
const LAYERS: [(&str, u32); 14] = [
    ("shading", 0),
    ("bounded_read", 0),
    ("scene", 1),
    ("export", 1),
    ("texture", 2),
    ("scene_io", 2),
    ("model_file", 2),
    ("gpu", 3),
    ("cpu", 3),
    ("analysis", 4),
    ("experiments", 5),
    ("app", 6),
    ("cli", 7),
    ("invariants", 8),
];

fn src_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("src folder") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The module path of a library file: `src/gpu/floor/mod.rs` is `gpu::floor`.
fn module_of(file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src_dir()).expect("under src");
    let mut parts: Vec<String> = rel
        .with_extension("")
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    parts
}

/// The code of a file without its test module and comments: what the library itself imports.
fn library_code(file: &Path) -> String {
    let text = std::fs::read_to_string(file).expect("readable");
    let code = text.split("#[cfg(test)]").next().unwrap_or_default();
    code.lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Every `crate::a::b::…` and `super::…` path named in `code` by the file of `module`, as
/// absolute segments.
fn named_paths(code: &str, module: &[String]) -> Vec<Vec<String>> {
    let parent = &module[..module.len().saturating_sub(1)];
    let mut paths = Vec::new();
    for (prefix, base) in [("crate::", &[][..]), ("super::", parent)] {
        let mut rest = code;
        while let Some(at) = rest.find(prefix) {
            // `crate::` inside `…::crate::` or `super::` inside `super::super::` is not a start.
            let before = rest[..at].chars().next_back();
            rest = &rest[at + prefix.len()..];
            if before.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_' || c == ':') {
                continue;
            }
            let tail: String = rest
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_' || *c == ':')
                .collect();
            let mut path = base.to_vec();
            path.extend(
                tail.split("::")
                    .filter(|s| !s.is_empty())
                    .map(str::to_owned),
            );
            paths.push(path);
        }
    }
    paths
}

/// The library's files (the binary's `main.rs` is not part of it) by module.
fn library_modules() -> BTreeMap<Vec<String>, PathBuf> {
    let mut files = Vec::new();
    rust_files(&src_dir(), &mut files);
    files
        .into_iter()
        .filter(|f| {
            let m = module_of(f);
            !matches!(m.first().map(String::as_str), Some("main" | "lib"))
        })
        .map(|f| (module_of(&f), f))
        .collect()
}

/// For each library module, the other library modules (files) it imports through `crate::` or
/// `super::`. A folder's `mod.rs` declaring and re-exporting its own children is the folder's
/// face, not an import of them: edges to a module's descendants are left out.
fn imports() -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let modules = library_modules();
    modules
        .iter()
        .map(|(module, file)| {
            let targets = named_paths(&library_code(file), module)
                .into_iter()
                .filter_map(|path| {
                    // The longest prefix of the path that is a file of its own.
                    (1..=path.len())
                        .rev()
                        .map(|k| path[..k].to_vec())
                        .find(|prefix| modules.contains_key(prefix))
                })
                .filter(|target| !target.starts_with(module))
                .collect();
            (module.clone(), targets)
        })
        .collect()
}

#[test]
fn every_module_imports_only_lower_layers() {
    let rank = |name: &str| LAYERS.iter().find(|(n, _)| *n == name).map(|(_, r)| *r);
    let mut wrong = Vec::new();
    for (module, targets) in imports() {
        let own = &module[0];
        let own_rank = rank(own).unwrap_or_else(|| {
            panic!("src/{own} is in no layer: add it to ARCHITECTURE.md and to LAYERS here")
        });
        for target in targets {
            let other = &target[0];
            if other == own {
                continue;
            }
            match rank(other) {
                Some(r) if r < own_rank => {}
                _ => wrong.push(format!(
                    "{} imports {}",
                    module.join("::"),
                    target.join("::")
                )),
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "imports against the layers:\n{}",
        wrong.join("\n")
    );
}

/// Depth-first search from `node` for a back edge: the circle it closes, if any.
fn visit(
    node: &[String],
    graph: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
    state: &mut BTreeMap<Vec<String>, bool>,
    stack: &mut Vec<Vec<String>>,
) -> Option<Vec<String>> {
    match state.get(node) {
        Some(true) => {
            let from = stack.iter().position(|n| n == node).unwrap_or_default();
            let mut circle: Vec<String> = stack[from..].iter().map(|n| n.join("::")).collect();
            circle.push(node.join("::"));
            return Some(circle);
        }
        Some(false) => return None,
        None => {}
    }
    state.insert(node.to_vec(), true);
    stack.push(node.to_vec());
    for next in graph.get(node).into_iter().flatten() {
        if let Some(circle) = visit(next, graph, state, stack) {
            return Some(circle);
        }
    }
    stack.pop();
    state.insert(node.to_vec(), false);
    None
}

#[test]
fn no_import_circle_among_files() {
    let graph = imports();
    let mut state = BTreeMap::new();
    for node in graph.keys() {
        let circle = visit(node, &graph, &mut state, &mut Vec::new());
        assert!(
            circle.is_none(),
            "import circle: {}",
            circle.unwrap_or_default().join(" → ")
        );
    }
}

#[test]
fn architecture_md_names_every_source_file() {
    let doc =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("ARCHITECTURE.md"))
            .expect("ARCHITECTURE.md");
    let mut files = Vec::new();
    rust_files(&src_dir(), &mut files);
    let mut missing = Vec::new();
    for file in files {
        let name = file
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        // A folder's mod.rs is named by its folder ("floor/"), every other file by its name.
        let named = match name.as_str() {
            "mod.rs" => file
                .parent()
                .and_then(Path::file_name)
                .is_some_and(|d| doc.contains(&format!("{}/", d.to_string_lossy()))),
            "lib.rs" => true,
            _ => doc.contains(&name),
        };
        if !named {
            missing.push(file.display().to_string());
        }
    }
    assert!(
        missing.is_empty(),
        "ARCHITECTURE.md does not name: {missing:?}"
    );
}

#[test]
fn the_checks_see_real_imports() {
    // The scanner must find what is there, or the checks above would pass on nothing.
    let graph = imports();
    let floor = graph
        .get(&vec!["gpu".to_owned(), "floor".to_owned()])
        .expect("gpu::floor is a module");
    assert!(floor.contains(&vec!["scene".to_owned()]), "{floor:?}");
    assert!(graph.len() > 40, "only {} modules found", graph.len());
}
