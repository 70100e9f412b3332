//! The app never blocks its UI thread on the GPU or on another thread: a scan of every source
//! file under `src/app/` for the direct blocking calls (a waiting device poll, `wait_idle`,
//! `.wait(…)`, `block_on`, a channel's `recv` without `try_`), each one allowed only where
//! [`ALLOWED`] names its file, its line and why. `tests/app.rs` counts
//! `GpuContext::wait` at run time during a drag; this catches every other kind, and any new
//! place, before it runs.

use std::path::{Path, PathBuf};

/// The calls that block the calling thread until something else is done.
const BLOCKING: [&str; 8] = [
    "PollType::Wait",
    // `PollType::wait_indefinitely()`.
    "PollType::wait",
    "wait_idle(",
    ".wait(",
    "block_on(",
    ".recv(",
    ".recv_timeout(",
    ".recv_deadline(",
];

/// The blocking calls the app may make: (file under `src/app/`, the line's code as written
/// (trimmed), why it may block).
const ALLOWED: [(&str, &str, &str); 2] = [
    (
        "gpu_slot.rs",
        "let _ = viewport.gpu().wait();",
        "GpuSlot::check_fault waits only on a device that has already failed, so that the \
         message names the cause: nothing more is drawn on it",
    ),
    (
        "mod.rs",
        "v.gpu().wait_idle();",
        "report_first_frame, only under SPECULAR_LAB_EXIT_AFTER_FIRST_FRAME (the benchmark): the \
         first frame's time includes the GPU finishing it, and the window closes next",
    ),
];

/// One blocking call found: the file (relative to the scanned folder), its 1-based line, the
/// call and the line's code (trimmed).
#[derive(Debug, PartialEq)]
struct Finding {
    file: String,
    line: usize,
    call: &'static str,
    code: String,
}

/// The code of `line` without its `//` comment (doc comments included). A `//` inside a string
/// literal would cut the line short; no blocking call in the app is written after one.
fn code_of(line: &str) -> &str {
    line.find("//").map_or(line, |i| &line[..i])
}

/// Every blocking call in `text`, the source of `file`.
fn blocking_calls(file: &str, text: &str) -> Vec<Finding> {
    let mut found = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let code = code_of(line);
        for call in BLOCKING {
            for (at, _) in code.match_indices(call) {
                // `try_recv(` and the like are the non-blocking forms; `.recv(` never matches
                // them, but a name that merely ends in `block_on` (`unblock_on(`) is no call.
                let before = code[..at].chars().next_back();
                if call == "block_on(" && before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
                    continue;
                }
                found.push(Finding {
                    file: file.to_owned(),
                    line: i + 1,
                    call,
                    code: code.trim().to_owned(),
                });
            }
        }
    }
    found
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("a source folder") {
        let path = entry.expect("an entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// Every blocking call in the files under `folder`, named relative to it.
fn scan(folder: &Path) -> Vec<Finding> {
    let mut files = Vec::new();
    rust_files(folder, &mut files);
    files.sort();
    assert!(
        !files.is_empty(),
        "no source files under {}",
        folder.display()
    );
    files
        .iter()
        .flat_map(|path| {
            let name = path
                .strip_prefix(folder)
                .expect("under the folder")
                .to_string_lossy()
                .replace('\\', "/");
            let text = std::fs::read_to_string(path).expect("readable source");
            blocking_calls(&name, &text)
        })
        .collect()
}

/// The findings [`ALLOWED`] does not name, and the allowances no finding uses (a stale one
/// would allow the next call written on that line).
fn against_allowed(findings: &[Finding]) -> (Vec<&Finding>, Vec<&'static str>) {
    let allowed = |f: &Finding| {
        ALLOWED
            .iter()
            .any(|(file, code, _)| f.file == *file && f.code == *code)
    };
    let unexpected = findings.iter().filter(|f| !allowed(f)).collect();
    let unused = ALLOWED
        .iter()
        .filter(|(file, code, _)| !findings.iter().any(|f| f.file == *file && f.code == *code))
        .map(|(_, code, _)| *code)
        .collect();
    (unexpected, unused)
}

#[test]
fn the_app_makes_no_blocking_call_but_the_allowed_ones() {
    let app = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/app");
    let findings = scan(&app);
    let (unexpected, unused) = against_allowed(&findings);
    assert!(
        unexpected.is_empty(),
        "blocking calls in src/app/ (the UI thread must never wait; if one must, name it in \
         ALLOWED with its reason): {unexpected:#?}"
    );
    assert!(
        unused.is_empty(),
        "ALLOWED names calls that are no longer there: {unused:?}"
    );
    // Each allowance is one call: a second copy of an allowed line is a new place.
    assert_eq!(findings.len(), ALLOWED.len(), "{findings:#?}");
}

/// A planted violation of every kind is found at its line, and nothing else is: the
/// non-blocking forms, comments and names that only contain a blocking call's name.
#[test]
fn the_scanner_finds_a_planted_blocking_call_of_every_kind() {
    let planted = "fn frame(gpu: &GpuContext, rx: &Receiver<u8>) {\n\
        let _ = gpu.device.poll(wgpu::PollType::Wait { submission_index: None, timeout: None });\n\
        gpu.wait_idle();\n\
        let _ = gpu.wait();\n\
        let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());\n\
        pollster::block_on(future);\n\
        let _ = rx.recv();\n\
        let _ = rx.recv_timeout(SECOND);\n\
        let _ = rx.recv_deadline(then);\n\
        let _ = rx.try_recv(); // never rx.recv() here\n\
        // gpu.wait_idle() in a comment\n\
        /// Doc: `PollType::Wait` is what this never does.\n\
        let _ = gpu.device.poll(wgpu::PollType::Poll);\n\
        unblock_on(x); wait_for(y); self.waiting();\n\
        }\n";
    let found = blocking_calls("planted.rs", planted);
    let lines: Vec<(usize, &str)> = found.iter().map(|f| (f.line, f.call)).collect();
    assert_eq!(
        lines,
        [
            (2, "PollType::Wait"),
            (3, "wait_idle("),
            (4, ".wait("),
            (5, "PollType::wait"),
            (6, "block_on("),
            (7, ".recv("),
            (8, ".recv_timeout("),
            (9, ".recv_deadline("),
        ]
    );
    // A planted call in an app file fails the allowance check; the allowed line in another
    // file, or a second copy of it, is no allowance either.
    let planted_in_app = blocking_calls("viewport.rs", "    v.gpu().wait_idle();\n");
    let (unexpected, _) = against_allowed(&planted_in_app);
    assert_eq!(unexpected.len(), 1, "{planted_in_app:?}");
    // The real folder with one planted file: the scan sees it.
    let dir = tempfile::tempdir().expect("tempdir");
    let app = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/app");
    let mut files = Vec::new();
    rust_files(&app, &mut files);
    for path in &files {
        let to = dir
            .path()
            .join(path.strip_prefix(&app).expect("under src/app"));
        std::fs::create_dir_all(to.parent().expect("a folder")).expect("mkdir");
        std::fs::copy(path, &to).expect("copy");
    }
    std::fs::write(
        dir.path().join("windows/planted.rs"),
        "fn f(rx: &Receiver<u8>) { let _ = rx.recv(); }\n",
    )
    .expect("plant");
    let findings = scan(dir.path());
    let (unexpected, unused) = against_allowed(&findings);
    assert!(unused.is_empty(), "{unused:?}");
    assert_eq!(
        unexpected
            .iter()
            .map(|f| (f.file.as_str(), f.line, f.call))
            .collect::<Vec<_>>(),
        [("windows/planted.rs", 1, ".recv(")]
    );
}
