//! The house rules of ARCHITECTURE.md, checked on the source itself: the library's top-level
//! modules import only layers below their own, no two files import each other (directly or
//! round a longer circle), and ARCHITECTURE.md names every file of `src/` by its path.
//!
//! Every file is parsed with `syn`, so that every path of every item counts: `use` groups
//! (`use crate::{a, b::c}`), `super::super::` chains, paths in expressions, types, patterns and
//! macro arguments, test modules included wherever they sit in the file.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use proc_macro2::{TokenStream, TokenTree};
use syn::visit_mut::{self, VisitMut};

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

/// A module path, `["gpu", "floor"]` for `crate::gpu::floor`.
type ModulePath = Vec<String>;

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

/// The module path of a file under `src/`: `gpu/floor/mod.rs` is `gpu::floor`.
fn module_of(relative: &Path) -> ModulePath {
    let mut parts: ModulePath = relative
        .with_extension("")
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    parts
}

/// Collects every `crate::`, `super::` and `self::` path of a file, resolved to absolute module
/// segments from the module the path is written in (inline modules included).
struct PathCollector {
    /// The module the visitor is in: the file's, then each inline `mod` entered.
    module: ModulePath,
    paths: Vec<ModulePath>,
}

impl PathCollector {
    /// `segments` as absolute segments, if it starts at this crate.
    fn resolve(&mut self, segments: &[String]) {
        let Some(first) = segments.first() else {
            return;
        };
        let mut base = match first.as_str() {
            "crate" => Vec::new(),
            "self" | "super" => self.module.clone(),
            _ => return,
        };
        let mut rest = &segments[1..];
        if first == "super" {
            base.pop();
            while rest.first().is_some_and(|s| s == "super") {
                base.pop();
                rest = &rest[1..];
            }
        }
        base.extend(rest.iter().filter(|s| *s != "self").cloned());
        self.paths.push(base);
    }

    /// Every path a `use` tree names, with `prefix` before it.
    fn use_tree(&mut self, prefix: &mut Vec<String>, tree: &syn::UseTree) {
        match tree {
            syn::UseTree::Path(p) => {
                prefix.push(p.ident.to_string());
                self.use_tree(prefix, &p.tree);
                prefix.pop();
            }
            syn::UseTree::Name(n) => {
                prefix.push(n.ident.to_string());
                self.resolve(&prefix.clone());
                prefix.pop();
            }
            syn::UseTree::Rename(r) => {
                prefix.push(r.ident.to_string());
                self.resolve(&prefix.clone());
                prefix.pop();
            }
            syn::UseTree::Glob(_) => self.resolve(&prefix.clone()),
            syn::UseTree::Group(g) => {
                for item in &g.items {
                    self.use_tree(prefix, item);
                }
            }
        }
    }

    /// The paths inside a macro's arguments, which syn keeps as tokens: every run of
    /// `crate`/`super`/`self` followed by `::`-separated names.
    fn tokens(&mut self, tokens: TokenStream) {
        let flat: Vec<TokenTree> = tokens.into_iter().collect();
        let mut i = 0;
        while i < flat.len() {
            match &flat[i] {
                TokenTree::Group(g) => self.tokens(g.stream()),
                TokenTree::Ident(id) if ["crate", "super", "self"].contains(&&*id.to_string()) => {
                    let mut segments = vec![id.to_string()];
                    let mut j = i + 1;
                    while let (Some(TokenTree::Punct(a)), Some(TokenTree::Punct(b))) =
                        (flat.get(j), flat.get(j + 1))
                    {
                        if a.as_char() != ':' || b.as_char() != ':' {
                            break;
                        }
                        match flat.get(j + 2) {
                            Some(TokenTree::Ident(next)) => segments.push(next.to_string()),
                            _ => break,
                        }
                        j += 3;
                    }
                    if segments.len() > 1 {
                        self.resolve(&segments);
                    }
                    i = j;
                    continue;
                }
                _ => {}
            }
            i += 1;
        }
    }
}

impl VisitMut for PathCollector {
    fn visit_item_use_mut(&mut self, item: &mut syn::ItemUse) {
        self.use_tree(&mut Vec::new(), &item.tree);
    }

    fn visit_path_mut(&mut self, path: &mut syn::Path) {
        let segments: Vec<String> = path.segments.iter().map(|s| s.ident.to_string()).collect();
        self.resolve(&segments);
        visit_mut::visit_path_mut(self, path);
    }

    fn visit_item_mod_mut(&mut self, item: &mut syn::ItemMod) {
        // An inline module is a module of its own for `super::` and `self::`.
        if item.content.is_some() {
            self.module.push(item.ident.to_string());
            visit_mut::visit_item_mod_mut(self, item);
            self.module.pop();
        }
    }

    fn visit_macro_mut(&mut self, mac: &mut syn::Macro) {
        self.tokens(mac.tokens.clone());
        visit_mut::visit_macro_mut(self, mac);
    }
}

/// Every crate path named in `source`, the file of `module`, as absolute segments.
fn named_paths(source: &str, module: &[String]) -> Vec<ModulePath> {
    let mut file = syn::parse_file(source).unwrap_or_else(|e| panic!("{module:?}: {e}"));
    let mut collector = PathCollector {
        module: module.to_vec(),
        paths: Vec::new(),
    };
    collector.visit_file_mut(&mut file);
    collector.paths
}

/// The library's files (the binary's `main.rs` and the crate root are not modules of it), by
/// module, with their source.
fn library_modules() -> BTreeMap<ModulePath, String> {
    let mut files = Vec::new();
    rust_files(&src_dir(), &mut files);
    files
        .into_iter()
        .filter_map(|f| {
            let relative = f.strip_prefix(src_dir()).expect("under src").to_path_buf();
            let m = module_of(&relative);
            if matches!(m.first().map(String::as_str), Some("main" | "lib")) {
                return None;
            }
            Some((m, std::fs::read_to_string(&f).expect("readable")))
        })
        .collect()
}

/// For each module, the other modules (files) of `modules` it imports. A folder's `mod.rs`
/// declaring and re-exporting its own children is the folder's face, not an import of them:
/// edges to a module's descendants are left out.
fn imports_of(
    modules: &BTreeMap<ModulePath, String>,
) -> BTreeMap<ModulePath, BTreeSet<ModulePath>> {
    modules
        .iter()
        .map(|(module, source)| {
            let targets = named_paths(source, module)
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

/// The imports against the layers, as "`a::b` imports `c::d`".
fn layer_violations(graph: &BTreeMap<ModulePath, BTreeSet<ModulePath>>) -> Vec<String> {
    let rank = |name: &str| LAYERS.iter().find(|(n, _)| *n == name).map(|(_, r)| *r);
    let mut wrong = Vec::new();
    for (module, targets) in graph {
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
    wrong
}

#[test]
fn every_module_imports_only_lower_layers() {
    let wrong = layer_violations(&imports_of(&library_modules()));
    assert!(
        wrong.is_empty(),
        "imports against the layers:\n{}",
        wrong.join("\n")
    );
}

/// Depth-first search from `node` for a back edge: the circle it closes, if any.
fn visit(
    node: &[String],
    graph: &BTreeMap<ModulePath, BTreeSet<ModulePath>>,
    state: &mut BTreeMap<ModulePath, bool>,
    stack: &mut Vec<ModulePath>,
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
    let graph = imports_of(&library_modules());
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

/// The paths under `src/` that `doc` names, each as `` `src/a/b.rs` `` (or a folder's
/// `` `src/a/` `` for its `mod.rs`).
fn named_in(doc: &str) -> BTreeSet<String> {
    doc.split('`')
        .skip(1)
        .step_by(2)
        .filter_map(|quoted| quoted.strip_prefix("src/"))
        .map(str::to_owned)
        .collect()
}

/// The files of `relative` (paths under `src/`) that `doc` does not name by path.
fn unnamed(doc: &str, relative: &[String]) -> Vec<String> {
    let named = named_in(doc);
    relative
        .iter()
        .filter(|file| {
            let folder_face = file
                .strip_suffix("mod.rs")
                .is_some_and(|folder| named.contains(folder));
            !(named.contains(*file) || folder_face || *file == "lib.rs")
        })
        .cloned()
        .collect()
}

#[test]
fn architecture_md_names_every_source_file() {
    let doc =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("ARCHITECTURE.md"))
            .expect("ARCHITECTURE.md");
    let mut files = Vec::new();
    rust_files(&src_dir(), &mut files);
    let relative: Vec<String> = files
        .iter()
        .map(|f| {
            let r = f.strip_prefix(src_dir()).expect("under src");
            r.to_string_lossy().replace('\\', "/")
        })
        .collect();
    let missing = unnamed(&doc, &relative);
    assert!(
        missing.is_empty(),
        "ARCHITECTURE.md does not name by path: {missing:?}"
    );
    // And names no file that is not there.
    let stale: Vec<String> = named_in(&doc)
        .into_iter()
        .filter(|p| !src_dir().join(p).exists())
        .collect();
    assert!(
        stale.is_empty(),
        "ARCHITECTURE.md names missing files: {stale:?}"
    );
}

#[test]
fn the_checks_see_real_imports() {
    // The scanner must find what is there, or the checks above would pass on nothing.
    let graph = imports_of(&library_modules());
    let floor = graph
        .get(&vec!["gpu".to_owned(), "floor".to_owned()])
        .expect("gpu::floor is a module");
    assert!(floor.contains(&vec!["scene".to_owned()]), "{floor:?}");
    assert!(graph.len() > 40, "only {} modules found", graph.len());
}

/// A small library of `files` (module path as `a::b`, source) with the real layers.
fn planted(files: &[(&str, &str)]) -> Vec<String> {
    let modules: BTreeMap<ModulePath, String> = files
        .iter()
        .map(|(m, s)| (m.split("::").map(str::to_owned).collect(), (*s).to_owned()))
        .collect();
    layer_violations(&imports_of(&modules))
}

#[test]
fn a_use_group_against_the_layers_is_found() {
    let wrong = planted(&[
        ("scene", ""),
        ("app", ""),
        ("gpu::floor", "use crate::{scene, app::SpecularApp};\n"),
    ]);
    assert_eq!(wrong, ["gpu::floor imports app"]);
}

#[test]
fn a_super_super_chain_against_the_layers_is_found() {
    let wrong = planted(&[
        (
            "gpu::floor::draws",
            "fn f() { super::super::super::app::run(); }\n",
        ),
        ("app", ""),
    ]);
    assert_eq!(wrong, ["gpu::floor::draws imports app"]);
}

#[test]
fn an_import_after_a_test_module_is_found() {
    // A `#[cfg(test)] mod tests;` near the top, an inline test module, then library code.
    let source = "#[cfg(test)]\nmod tests;\n\n#[cfg(test)]\nmod more {\n    use super::*;\n}\n\n\
                  use crate::cli::Failure;\n\nfn f() -> Option<crate::experiments::Report> {\n    \
                  None\n}\n";
    let wrong = planted(&[
        ("analysis::profile", source),
        ("cli", ""),
        ("experiments", ""),
    ]);
    assert_eq!(
        wrong,
        [
            "analysis::profile imports cli",
            "analysis::profile imports experiments"
        ]
    );
}

#[test]
fn a_base_name_named_for_another_folder_does_not_document_a_file() {
    // `albedo.rs` is named under gpu/floor/, not under cpu/: the second file is undocumented,
    // though its base name occurs.
    let doc =
        "| `src/gpu/floor/albedo.rs` | the albedo texture |\n| `src/cpu/` | the reference |\n";
    let files = [
        "gpu/floor/albedo.rs".to_owned(),
        "cpu/albedo.rs".to_owned(),
        "cpu/mod.rs".to_owned(),
    ];
    assert_eq!(unnamed(doc, &files), ["cpu/albedo.rs"]);
}
