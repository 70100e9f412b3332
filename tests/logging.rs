//! Logging as a user sees it on the terminal: quiet by default, `RUST_LOG` opens it up.

use std::process::Output;

fn render(dir: &std::path::Path, rust_log: Option<&str>) -> Output {
    let mut command = crate::common::cli_command(
        &[
            "render", "--out", "x.png", "--width", "64", "--height", "48",
        ],
        dir,
    );
    command.env_remove("RUST_LOG");
    if let Some(filter) = rust_log {
        command.env("RUST_LOG", filter);
    }
    command.output().expect("the binary runs")
}

#[test]
fn a_render_prints_only_its_own_line_unless_rust_log_asks_for_more() {
    let dir = tempfile::tempdir().expect("tempdir");
    let quiet = render(dir.path(), None);
    assert!(quiet.status.success(), "{quiet:?}");
    let stdout = String::from_utf8_lossy(&quiet.stdout);
    let stderr = String::from_utf8_lossy(&quiet.stderr);
    // One line saying what was written, and no log lines from wgpu, naga or the drivers'
    // probes. (lavapipe itself may complain about XDG_RUNTIME_DIR when CI has not set it: that
    // is Mesa writing to stderr, not a log record.)
    assert_eq!(stdout.lines().count(), 1, "{stdout}");
    assert!(stdout.contains("x.png"), "{stdout}");
    let log_lines: Vec<&str> = stderr
        .lines()
        .filter(|l| l.starts_with('[') && !l.contains("XDG_RUNTIME_DIR"))
        .collect();
    assert!(
        log_lines.is_empty(),
        "log lines without RUST_LOG: {log_lines:?}"
    );

    std::fs::remove_file(dir.path().join("x.png")).expect("the first render wrote it");
    let verbose = render(dir.path(), Some("info"));
    assert!(verbose.status.success(), "{verbose:?}");
    let stderr = String::from_utf8_lossy(&verbose.stderr);
    // The adapters wgpu found, and the one chosen, at info level.
    assert!(
        stderr
            .lines()
            .any(|l| l.starts_with("[INFO ") && l.contains("adapter chosen: llvmpipe")),
        "no adapter line with RUST_LOG=info:\n{stderr}"
    );
    assert!(
        stderr.lines().any(|l| l.contains("adapter found: ")),
        "{stderr}"
    );
}
