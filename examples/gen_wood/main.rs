//! Writes the procedural wood texture to a PNG file.
//!
//! Usage: `cargo run --release --example gen_wood -- [PATH] [--force]`
//!
//! PATH defaults to `assets/wood.png`. An existing file is left alone unless `--force` is
//! given. The PNG is written to a temporary file in the same folder and then moved into place,
//! so a reader never sees a half-written texture.

use std::fs::{self, File};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use image::ImageFormat;
mod wood;

use wood::{WOOD_SIZE, generate_wood};

/// Exit status for usage errors and for refusing to overwrite.
const EXIT_REFUSED: u8 = 2;

fn main() -> ExitCode {
    let mut path: Option<PathBuf> = None;
    let mut force = false;
    for arg in std::env::args_os().skip(1) {
        if arg == "--force" {
            force = true;
        } else if arg == "-h" || arg == "--help" {
            println!("usage: gen_wood [PATH] [--force]   (PATH defaults to assets/wood.png)");
            return ExitCode::SUCCESS;
        } else if arg.to_string_lossy().starts_with("--") || path.is_some() {
            eprintln!("error: unexpected argument {}", arg.to_string_lossy());
            eprintln!("usage: gen_wood [PATH] [--force]");
            return ExitCode::from(EXIT_REFUSED);
        } else {
            path = Some(PathBuf::from(arg));
        }
    }
    let path = path.unwrap_or_else(|| PathBuf::from("assets/wood.png"));

    // Check before the work so that a refusal is quick; the final link re-checks atomically.
    if !force && path.exists() {
        refuse(&path);
        return ExitCode::from(EXIT_REFUSED);
    }

    let started = Instant::now();
    let img = generate_wood(WOOD_SIZE);
    let generated = started.elapsed();

    match write_atomically(&path, &img, force) {
        Ok(()) => {
            println!(
                "wrote {} ({WOOD_SIZE}×{WOOD_SIZE}, generated in {:.0} ms)",
                path.display(),
                generated.as_secs_f64() * 1e3
            );
            ExitCode::SUCCESS
        }
        Err(e) if e.kind() == io::ErrorKind::AlreadyExists => {
            refuse(&path);
            ExitCode::from(EXIT_REFUSED)
        }
        Err(e) => {
            eprintln!("error: could not write {}: {e}", path.display());
            ExitCode::FAILURE
        }
    }
}

fn refuse(path: &Path) {
    eprintln!(
        "error: {} already exists; pass --force to overwrite it",
        path.display()
    );
}

/// Writes `img` as PNG to a temporary file beside `path`, then moves it into place.
///
/// Without `force` the move is a hard link, which fails with `AlreadyExists` if another
/// process created `path` meanwhile; on file systems without hard links it falls back to a
/// rename.
fn write_atomically(path: &Path, img: &image::RgbaImage, force: bool) -> io::Result<()> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    fs::create_dir_all(&dir)?;
    let name = path
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "the path names no file"))?;
    // Hidden, unique to this process, and ending in `.tmp` so that a crash leaves nothing
    // that git would pick up.
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = write_png(&tmp, img).and_then(|()| {
        if force {
            fs::rename(&tmp, path)
        } else {
            match fs::hard_link(&tmp, path) {
                Ok(()) => fs::remove_file(&tmp),
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists => Err(e),
                Err(_) => fs::rename(&tmp, path),
            }
        }
    });
    if result.is_err() {
        // Best effort: the temporary file may not exist, and the first error is what matters.
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// Encodes `img` as PNG into a new file at `tmp` and flushes it to disk.
fn write_png(tmp: &Path, img: &image::RgbaImage) -> io::Result<()> {
    let file = File::create_new(tmp)?;
    let mut out = BufWriter::new(file);
    img.write_to(&mut out, ImageFormat::Png)
        .map_err(io::Error::other)?;
    out.flush()?;
    out.get_ref().sync_all()
}
