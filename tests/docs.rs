//! Every command the docs show runs as written: each fenced `sh` block of README.md and docs/
//! runs in a scratch folder (the built binary as `specular-lab` on the PATH, the repository's
//! `assets/` beside it) and must exit 0. A block that builds with cargo, installs packages or
//! needs a display is left out, by the words below; a block may not mix the two kinds.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Words that mark a command this test cannot run headless: a cargo build (the README's run
/// command opens a window; its test command is this suite), a package install, a display.
const NOT_HEADLESS: [&str; 3] = ["cargo ", "apt-get ", "xvfb-run "];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// README.md and every page of docs/, sorted.
fn pages() -> Vec<PathBuf> {
    let mut pages: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .expect("docs/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    pages.sort();
    pages.insert(0, root().join("README.md"));
    pages
}

/// The fenced `sh` blocks of `text`, each with the line it starts on.
fn sh_blocks(text: &str) -> Vec<(usize, String)> {
    let mut blocks = Vec::new();
    let mut open: Option<(usize, String)> = None;
    for (number, line) in text.lines().enumerate() {
        match &mut open {
            None if line.trim_start() == "```sh" => open = Some((number + 1, String::new())),
            Some(_) if line.trim_start().starts_with("```") => blocks.extend(open.take()),
            Some((_, block)) => {
                block.push_str(line);
                block.push('\n');
            }
            None => {}
        }
    }
    blocks
}

fn not_headless(line: &str) -> bool {
    NOT_HEADLESS.iter().any(|word| line.contains(word))
}

#[cfg(unix)]
fn link(from: &Path, to: &Path) {
    std::os::unix::fs::symlink(from, to).expect("symlink");
}

#[test]
fn the_block_reader_finds_the_commands_and_tells_the_kinds_apart() {
    let text = "intro\n```sh\nspecular-lab scene presets\n```\n\n```text\nnot a command\n```\n\
                ```sh\ncargo run --release\n```\n";
    let blocks = sh_blocks(text);
    assert_eq!(
        blocks,
        [
            (2, "specular-lab scene presets\n".to_owned()),
            (9, "cargo run --release\n".to_owned())
        ]
    );
    assert!(!not_headless(&blocks[0].1));
    assert!(not_headless(&blocks[1].1));
}

#[cfg(unix)]
#[test]
fn every_shell_block_in_the_docs_runs_as_written() {
    let bin = tempfile::tempdir().expect("a folder for the binary");
    link(
        Path::new(env!("CARGO_BIN_EXE_specular-lab")),
        &bin.path().join("specular-lab"),
    );
    let path = format!(
        "{}:{}",
        bin.path().display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let (mut ran, mut left_out) = (Vec::new(), Vec::new());
    for page in pages() {
        let text = std::fs::read_to_string(&page).expect("readable");
        let name = page
            .strip_prefix(root())
            .expect("in the repository")
            .display()
            .to_string();
        for (line, block) in sh_blocks(&text) {
            let commands: Vec<&str> = block
                .lines()
                .map(str::trim)
                .filter(|l| !l.is_empty() && !l.starts_with('#'))
                .collect();
            let place = format!("{name}:{line}");
            if commands.iter().all(|c| not_headless(c)) {
                left_out.push(place);
                continue;
            }
            assert!(
                !commands.iter().any(|c| not_headless(c)),
                "{place}: a block mixes commands this test runs with ones it cannot:\n{block}"
            );
            let work = tempfile::tempdir().expect("a scratch folder");
            link(&root().join("assets"), &work.path().join("assets"));
            let out = Command::new("sh")
                .args(["-e", "-c", &block])
                .current_dir(work.path())
                .env("PATH", &path)
                .output()
                .expect("sh runs");
            assert!(
                out.status.success(),
                "{place} failed ({}):\n{block}\nstdout:\n{}\nstderr:\n{}",
                out.status,
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            );
            ran.push(place);
        }
    }
    println!("ran {} blocks: {ran:?}; left out {left_out:?}", ran.len());
    // The README's and the CLI page's commands are among them: a reader that found no block
    // would pass on nothing.
    assert!(ran.iter().any(|p| p.starts_with("README.md")), "{ran:?}");
    assert!(
        ran.iter().filter(|p| p.starts_with("docs/cli.md")).count() >= 5,
        "{ran:?}"
    );
}
