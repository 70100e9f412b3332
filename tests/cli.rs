//! The headless CLI as a user runs it: real process, real files.

use std::path::Path;
use std::process::{Command, Output};

fn specular_lab(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_specular-lab"))
        .args(args)
        .current_dir(dir)
        // No display at all: the render must not need one.
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("the binary runs")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn render_writes_an_image_of_the_requested_size_that_is_not_blank() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = specular_lab(
        &[
            "render",
            "--out",
            "floor.png",
            "--width",
            "320",
            "--height",
            "200",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let image = image::open(dir.path().join("floor.png"))
        .expect("a PNG")
        .into_rgba8();
    assert_eq!(image.dimensions(), (320, 200));
    let distinct: std::collections::HashSet<[u8; 4]> = image.pixels().map(|p| p.0).collect();
    assert!(
        distinct.len() > 200,
        "only {} distinct colours",
        distinct.len()
    );
    // Only the output is left: no temporary file.
    assert_eq!(files_in(dir.path()), ["floor.png"]);
}

#[test]
fn render_defaults_to_800_by_600_and_honours_the_flags() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = specular_lab(&["render", "--out", "a.png"], dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    let a = image::open(dir.path().join("a.png"))
        .expect("png")
        .into_rgba8();
    assert_eq!(a.dimensions(), (800, 600));
    let out = specular_lab(
        &[
            "render",
            "--out",
            "b.png",
            "--model",
            "blinn-phong",
            "--shininess",
            "0.5",
            "--light",
            "1,-0.2,-1",
            "--gamma",
            "srgb",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let b = image::open(dir.path().join("b.png"))
        .expect("png")
        .into_rgba8();
    assert_ne!(a, b);
}

/// Each bad value: exit status 2, a one-line error naming the flag, and no file written.
#[test]
fn bad_values_exit_2_name_the_flag_and_write_nothing() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(dir.path().join("existing.png"), b"keep me").expect("write");
    std::fs::write(dir.path().join("not-a-folder"), b"x").expect("write");
    let cases: &[(&[&str], &str)] = &[
        (&["--shininess", "nan"], "--shininess"),
        (&["--shininess", "-1"], "--shininess"),
        (&["--shininess", "inf"], "--shininess"),
        (&["--shininess", "2e7"], "--shininess"),
        (&["--width", "0"], "--width"),
        (&["--height", "0"], "--height"),
        (&["--width", "-5"], "--width"),
        (&["--light", "1,nan,2"], "--light"),
        (&["--light", "1,2"], "--light"),
        (&["--texture", "missing.png"], "--texture"),
        (&["--gamma", "linear"], "--gamma"),
        (&["--model", "cook-torrance"], "--model"),
    ];
    for (extra, flag) in cases {
        let mut args = vec!["render", "--out", "out.png"];
        args.extend_from_slice(extra);
        let out = specular_lab(&args, dir.path());
        let message = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{extra:?}: {message}");
        assert_eq!(message.trim().lines().count(), 1, "{extra:?}: {message}");
        assert!(message.contains(flag), "{extra:?}: {message}");
        assert!(!message.contains("panicked"), "{message}");
    }
    // An existing output without --force, and unwritable destinations.
    for (out_path, expect) in [
        ("existing.png", "--out"),
        ("no-such-folder/out.png", "--out"),
        ("not-a-folder/out.png", "--out"),
    ] {
        let out = specular_lab(&["render", "--out", out_path], dir.path());
        let message = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{out_path}: {message}");
        assert!(message.contains(expect), "{message}");
        assert_eq!(message.trim().lines().count(), 1, "{message}");
    }
    assert_eq!(
        std::fs::read(dir.path().join("existing.png")).expect("read"),
        b"keep me"
    );
    assert_eq!(files_in(dir.path()), ["existing.png", "not-a-folder"]);
}

#[test]
fn force_overwrites_atomically() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(dir.path().join("out.png"), b"old").expect("write");
    let out = specular_lab(
        &[
            "render", "--out", "out.png", "--force", "--width", "64", "--height", "48",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let image = image::open(dir.path().join("out.png")).expect("png");
    assert_eq!((image.width(), image.height()), (64, 48));
    assert_eq!(files_in(dir.path()), ["out.png"]);
}

#[test]
fn a_corrupt_texture_is_a_named_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(dir.path().join("bad.png"), b"\x89PNG\r\n\x1a\nbroken").expect("write");
    let out = specular_lab(
        &["render", "--out", "o.png", "--texture", "bad.png"],
        dir.path(),
    );
    let message = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{message}");
    assert!(
        message.contains("--texture") && message.contains("bad.png"),
        "{message}"
    );
    assert_eq!(files_in(dir.path()), ["bad.png"]);
}

#[test]
fn the_chapter_texture_renders_through_texture() {
    // The chapter's own texture is not shipped (it is only for comparisons): `.ci/run` names it
    // in SPECULAR_LAB_CHAPTER_TEXTURE, so a lone clone runs without it and CI never does.
    let Some(chapter) = std::env::var_os("SPECULAR_LAB_CHAPTER_TEXTURE") else {
        eprintln!("SPECULAR_LAB_CHAPTER_TEXTURE is not set: the chapter's texture is not tried");
        return;
    };
    let chapter = std::path::PathBuf::from(chapter);
    assert!(chapter.is_file(), "{} is missing", chapter.display());
    let dir = tempfile::tempdir().expect("tempdir");
    let out = specular_lab(
        &[
            "render",
            "--out",
            "c.png",
            "--texture",
            chapter.to_str().expect("utf-8"),
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let out = specular_lab(&["render", "--out", "wood.png"], dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    // The floor shows the chapter's texture, not the embedded wood.
    let chapter_render = image::open(dir.path().join("c.png"))
        .expect("PNG")
        .into_rgba8();
    let wood_render = image::open(dir.path().join("wood.png"))
        .expect("PNG")
        .into_rgba8();
    let differing = chapter_render
        .pixels()
        .zip(wood_render.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert!(
        differing > chapter_render.pixels().len() / 4,
        "only {differing} pixels differ from the embedded wood's render"
    );
}

#[test]
fn an_unknown_backend_is_a_usage_error_and_no_adapter_names_the_fix() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = Command::new(env!("CARGO_BIN_EXE_specular-lab"))
        .args(["render", "--out", "x.png"])
        .current_dir(dir.path())
        .env("WGPU_BACKEND", "no-such-backend")
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("WGPU_BACKEND"));
    // Metal exists on no Linux machine: the search finds no adapter.
    let out = Command::new(env!("CARGO_BIN_EXE_specular-lab"))
        .args(["render", "--out", "x.png"])
        .current_dir(dir.path())
        .env("WGPU_BACKEND", "metal")
        .output()
        .expect("runs");
    let message = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{message}");
    assert!(
        message.contains("mesa-vulkan-drivers") && message.contains("WGPU_BACKEND=gl"),
        "{message}"
    );
    assert_eq!(message.trim().lines().count(), 1, "{message}");
    assert!(!message.contains("panicked"));
    assert!(files_in(dir.path()).is_empty());
}

/// The bad-input corpus through the CLI: every file gives its named error and exit 2, one line,
/// no panic, and no file written.
#[test]
fn the_bad_input_corpus_exits_2_with_named_errors() {
    let corpus = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/bad");
    let table = std::fs::read_to_string(corpus.join("README.md")).expect("corpus table");
    let mut checked = 0;
    for line in table.lines().filter(|l| l.starts_with("| `")) {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        let file = cells[1].trim_matches('`');
        let dir = tempfile::tempdir().expect("tempdir");
        let path = corpus.join(file);
        let out = specular_lab(
            &[
                "render",
                "--scene",
                path.to_str().expect("utf-8"),
                "--out",
                "out.png",
            ],
            dir.path(),
        );
        let message = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{file}: {message}");
        if cells[2] == "texture" {
            // The scene loads; its texture file is the one named.
            assert!(message.contains("--scene: texture '"), "{file}: {message}");
        } else {
            assert!(
                message.contains(file),
                "{file}: the error names the file: {message}"
            );
        }
        assert_eq!(message.trim().lines().count(), 1, "{file}: {message}");
        assert!(!message.contains("panicked"), "{file}: {message}");
        assert!(
            files_in(dir.path()).is_empty(),
            "{file}: wrote {:?}",
            files_in(dir.path())
        );
        checked += 1;
    }
    eprintln!("{checked} corpus files refused with exit 2");
    assert!(checked >= 30, "only {checked} corpus entries");
}

#[test]
fn exported_pngs_carry_their_scene_and_rerender_identically() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = specular_lab(
        &[
            "render",
            "--scene",
            "phong8-vs-blinn32",
            "--light",
            "0.5,0.3,-1",
            "--out",
            "a.png",
            "--width",
            "320",
            "--height",
            "200",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    // The PNG is a scene: render it again and get the same pixels.
    let out = specular_lab(
        &[
            "render", "--scene", "a.png", "--out", "b.png", "--width", "320", "--height", "200",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let a = image::open(dir.path().join("a.png"))
        .expect("a")
        .into_rgba8();
    let b = image::open(dir.path().join("b.png"))
        .expect("b")
        .into_rgba8();
    assert_eq!(a, b);
    let scene = specular_lab::scene_io::png_scene::load_scene_from_png(&dir.path().join("b.png"))
        .expect("a scene chunk");
    assert_eq!(scene.light.position, glam::Vec3::new(0.5, 0.3, -1.0));
}

#[test]
fn a_batch_renders_each_scene_into_the_folder() {
    let dir = tempfile::tempdir().expect("tempdir");
    let batch = [
        "render",
        "--scene",
        "chapter-default",
        "--scene",
        "cutoff",
        "--scene",
        "shininess-0.5",
        "--out-dir",
        "shots",
        "--width",
        "160",
        "--height",
        "100",
    ];
    // The folder must exist first: a batch into a missing folder is refused, nothing written.
    let out = specular_lab(&batch, dir.path());
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(files_in(dir.path()).is_empty());
    std::fs::create_dir(dir.path().join("shots")).expect("mkdir");
    let out = specular_lab(&batch, dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(
        files_in(&dir.path().join("shots")),
        ["chapter-default.png", "cutoff.png", "shininess-0.5.png"]
    );
}

#[test]
fn scene_check_prints_the_resolved_scene_and_names_errors() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(
        dir.path().join("s.toml"),
        "[light]\nposition = [1.0, 2.0, 3.0]\n",
    )
    .expect("w");
    let out = specular_lab(&["scene", "check", "s.toml"], dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("valid") && text.contains("[camera]"),
        "{text}"
    );
    std::fs::write(
        dir.path().join("bad.toml"),
        "[light]\nposition = [1.0, nan, 3.0]\n",
    )
    .expect("w");
    let out = specular_lab(&["scene", "check", "bad.toml"], dir.path());
    let message = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{message}");
    assert!(
        message.contains("bad.toml:2:") && message.contains("light.position.y"),
        "{message}"
    );
}

/// A write that fails after the data is written (here the rename onto a folder) leaves no
/// partial file and no temporary file behind.
#[test]
fn a_failed_export_leaves_nothing_behind() {
    let dir = tempfile::tempdir().expect("tempdir");
    let target = dir.path().join("taken.png");
    std::fs::create_dir(&target).expect("a folder where the file should go");
    let result = specular_lab::export::write_atomic(&target, b"bytes", true);
    assert!(result.is_err(), "renaming onto a folder fails");
    assert_eq!(files_in(dir.path()), ["taken.png"]);
    assert!(target.is_dir(), "the folder is untouched");
    // Through the CLI: the same failure is reported and nothing is left.
    let out = specular_lab(
        &[
            "render",
            "--out",
            "taken.png",
            "--force",
            "--width",
            "32",
            "--height",
            "24",
        ],
        dir.path(),
    );
    assert_ne!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(files_in(dir.path()), ["taken.png"]);
}

#[test]
fn the_readme_preset_renders_come_out_byte_identical() {
    // docs/presets/ holds the README's renders, each made by this very command. A refactor that
    // changes a pixel, the embedded scene or the PNG encoding shows here. The renders are
    // exact on the software rasterizers this suite runs on (lavapipe, llvmpipe): no tolerance.
    let dir = tempfile::tempdir().expect("tempdir");
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/presets");
    for name in [
        "chapter-default",
        "cutoff",
        "shininess-0.5",
        "phong8-vs-blinn32",
    ] {
        let out_name = format!("{name}.png");
        let out = specular_lab(
            &[
                "render", "--scene", name, "--out", &out_name, "--width", "800", "--height", "500",
            ],
            dir.path(),
        );
        assert!(out.status.success(), "{name}: {}", stderr(&out));
        let ours = std::fs::read(dir.path().join(&out_name)).expect("the render");
        let shipped = std::fs::read(docs.join(&out_name)).expect("the shipped render");
        if ours != shipped {
            let a = image::load_from_memory(&ours).expect("PNG").into_rgba8();
            let b = image::load_from_memory(&shipped).expect("PNG").into_rgba8();
            let differing = a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count();
            panic!("{name}: differs from docs/presets ({differing} pixels differ)");
        }
    }
}

/// `specular-lab ARGS` in `dir` with the CLI's GPU fault hook set to `fault`.
fn specular_lab_with_fault(args: &[&str], dir: &Path, fault: &str) -> Output {
    Command::new(env!("CARGO_BIN_EXE_specular-lab"))
        .args(args)
        .current_dir(dir)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env("SPECULAR_LAB_TEST_GPU_FAULT", fault)
        .output()
        .expect("the binary runs")
}

#[test]
fn a_lost_device_or_a_validation_error_is_one_line_and_exit_1() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (fault, expected) in [
        ("lose-device", "error: the GPU device was lost (destroyed)"),
        ("validation-error", "error: GPU validation error: "),
    ] {
        let out = specular_lab_with_fault(
            &[
                "render", "--out", "x.png", "--width", "64", "--height", "64",
            ],
            dir.path(),
            fault,
        );
        let message = stderr(&out);
        assert_eq!(out.status.code(), Some(1), "{fault}: {message}");
        assert_eq!(message.lines().count(), 1, "{fault}: {message}");
        assert!(message.starts_with(expected), "{fault}: {message}");
        assert!(!message.contains("panicked"), "{fault}: {message}");
        // Nothing is written from a device that failed.
        assert!(
            files_in(dir.path()).is_empty(),
            "{fault}: {:?}",
            files_in(dir.path())
        );
    }
}

/// The permission bits of the file a render writes when run under `umask`.
#[cfg(unix)]
fn written_mode(umask: u32, dir: &Path) -> u32 {
    use std::os::unix::fs::PermissionsExt as _;
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!("umask {umask:03o} && exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_specular-lab"))
        .args(["render", "--out", "m.png", "--width", "8", "--height", "8"])
        .args(["--force"])
        .current_dir(dir)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("sh runs");
    assert!(out.status.success(), "{}", stderr(&out));
    let mode = std::fs::metadata(dir.join("m.png"))
        .expect("written")
        .permissions()
        .mode();
    mode & 0o777
}

#[cfg(unix)]
#[test]
fn written_files_follow_the_users_umask() {
    let dir = tempfile::tempdir().expect("tempdir");
    // As any file the user creates: 0o666 less the umask, not the temporary file's 0o600.
    assert_eq!(written_mode(0o022, dir.path()), 0o644);
    assert_eq!(written_mode(0o027, dir.path()), 0o640);
    assert_eq!(written_mode(0o077, dir.path()), 0o600);
}

#[cfg(unix)]
#[test]
fn an_export_killed_mid_write_leaves_the_previous_file_untouched() {
    use std::time::{Duration, Instant};
    let dir = tempfile::tempdir().expect("tempdir");
    let target = dir.path().join("big.png");
    let previous = b"the previous export, which must survive".to_vec();
    std::fs::write(&target, &previous).expect("write");
    let mut child = Command::new(env!("CARGO_BIN_EXE_specular-lab"))
        .args(["render", "--out", "big.png", "--force"])
        .args(["--width", "8192", "--height", "8192"])
        .current_dir(dir.path())
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("the binary runs");
    // Kill it the moment its temporary file appears: the write is under way, the rename not.
    let is_temporary = |name: &str| {
        name.starts_with(".specular-lab-")
            && Path::new(name).extension().is_some_and(|e| e == "tmp")
    };
    let start = Instant::now();
    let temporary = loop {
        if let Some(name) = files_in(dir.path()).into_iter().find(|n| is_temporary(n)) {
            break name;
        }
        let exited = child.try_wait().expect("try_wait");
        assert!(
            exited.is_none(),
            "the export ended before it was killed: {exited:?}"
        );
        assert!(
            start.elapsed() < Duration::from_mins(2),
            "no temporary file appeared"
        );
        std::thread::sleep(Duration::from_millis(1));
    };
    child.kill().expect("SIGKILL");
    let status = child.wait().expect("wait");
    assert_eq!(
        std::os::unix::process::ExitStatusExt::signal(&status),
        Some(9),
        "killed by SIGKILL"
    );
    assert_eq!(std::fs::read(&target).expect("target"), previous);
    // Whatever is left besides the target is the clearly named temporary file.
    let left: Vec<String> = files_in(dir.path())
        .into_iter()
        .filter(|n| n != "big.png")
        .collect();
    assert!(left.iter().all(|n| is_temporary(n)), "{left:?}");
    eprintln!(
        "killed after {:.2} s while writing {temporary}; left {left:?}",
        start.elapsed().as_secs_f64()
    );
}
