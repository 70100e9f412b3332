//! Inputs a hostile or careless user gives the CLI: a texture that is a device, a FIFO, a
//! directory or a huge file, and outputs that are not regular files. Each must be refused by
//! name, fast, without reading the input, and small: each command runs under GNU time
//! (`/usr/bin/time`, Debian's `time` package, which `.ci/run` installs), which reports its peak
//! resident memory.

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

/// What one command did: exit code, stderr, wall time and peak resident memory in KiB.
struct Run {
    code: Option<i32>,
    message: String,
    took: Duration,
    peak_kib: u64,
}

fn specular_lab(args: &[&str], dir: &Path) -> Run {
    let time = Path::new("/usr/bin/time");
    assert!(
        time.exists(),
        "GNU time is missing: apt-get install time (.ci/run does)"
    );
    let report = tempfile::NamedTempFile::new().expect("a file for the figures");
    let start = Instant::now();
    let out = Command::new(time)
        // -q: no "exited with status" line; the peak (%M, KiB) goes to its own file.
        .args(["-q", "-f", "%M", "-o"])
        .arg(report.path())
        .arg(env!("CARGO_BIN_EXE_specular-lab"))
        .args(args)
        .current_dir(dir)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("the binary runs");
    let took = start.elapsed();
    let figures = std::fs::read_to_string(report.path()).expect("GNU time's figures");
    Run {
        code: out.status.code(),
        message: String::from_utf8_lossy(&out.stderr).into_owned(),
        took,
        peak_kib: figures.trim().parse().expect("a peak in KiB"),
    }
}

#[test]
fn hostile_textures_and_outputs_are_refused_by_name_fast_and_small() {
    let dir = tempfile::tempdir().expect("tempdir");
    let fifo = dir.path().join("pipe");
    let made = Command::new("mkfifo").arg(&fifo).status().expect("mkfifo");
    assert!(made.success(), "mkfifo failed");
    let huge = dir.path().join("huge.png");
    // 300 MiB, sparse: the size is what the tool must refuse, before reading a byte.
    std::fs::File::create(&huge)
        .and_then(|f| f.set_len(300 << 20))
        .expect("a 300 MiB file");
    let folder = dir.path().join("folder");
    std::fs::create_dir(&folder).expect("folder");

    let mut peak = 0_u64;
    let cases: [(&Path, &str); 5] = [
        (
            Path::new("/dev/zero"),
            "not a regular file (a character device)",
        ),
        (
            Path::new("/dev/urandom"),
            "not a regular file (a character device)",
        ),
        (&fifo, "not a regular file (a FIFO)"),
        (&folder, "not a regular file (a directory)"),
        (&huge, "larger than 268435456 bytes"),
    ];
    for (texture, reason) in cases {
        let texture = texture.to_str().expect("UTF-8");
        let Run {
            code,
            message,
            took,
            peak_kib,
        } = specular_lab(
            &["render", "--texture", texture, "--out", "x.png"],
            dir.path(),
        );
        peak = peak.max(peak_kib);
        assert_eq!(code, Some(2), "{texture}: {message}");
        assert!(
            message.contains("--texture") && message.contains(texture) && message.contains(reason),
            "{texture}: {message}"
        );
        assert!(took < Duration::from_secs(1), "{texture}: took {took:?}");
        assert!(
            !dir.path().join("x.png").exists(),
            "{texture}: wrote an image"
        );
    }

    // Outputs: only a regular file is ever replaced, with or without --force.
    for force in [false, true] {
        for (target, kind) in [(&folder, "a directory"), (&fifo, "a FIFO")] {
            let target = target.to_str().expect("UTF-8");
            let mut args = vec!["render", "--out", target, "--width", "8", "--height", "8"];
            if force {
                args.push("--force");
            }
            let Run {
                code,
                message,
                took,
                peak_kib,
            } = specular_lab(&args, dir.path());
            peak = peak.max(peak_kib);
            assert_eq!(code, Some(2), "{target} (force {force}): {message}");
            assert!(
                message.contains(target) && message.contains(kind),
                "{target}: {message}"
            );
            assert!(took < Duration::from_secs(1), "{target}: took {took:?}");
        }
    }
    assert!(folder.is_dir(), "the folder is still there");

    // The largest of these processes stayed small: nothing was read into memory.
    eprintln!("peak memory of the refused commands: {peak} KiB");
    assert!(peak > 0, "GNU time reported no memory at all");
    assert!(peak < 100 * 1024, "peak {peak} KiB");
}
