//! A virtual X display of the drag benchmark's own (Xvfb, its framebuffer kept in a file), and
//! a reader of that framebuffer: the benchmark counts the frames a window presents by watching
//! its pixels change there, from outside the window's process.

use std::fs::File;
use std::io::{BufRead as _, BufReader};
use std::os::unix::fs::FileExt as _;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::Duration;

use anyhow::Context as _;

/// How long Xvfb gets to say which display it took.
const START_TIMEOUT: Duration = Duration::from_secs(20);

/// A running Xvfb of the benchmark's own; stopped when dropped.
pub struct VirtualDisplay {
    child: Child,
    display: String,
    framebuffer: PathBuf,
    // The folder that holds the framebuffer file; removed after Xvfb stops.
    _folder: tempfile::TempDir,
}

impl VirtualDisplay {
    /// Starts Xvfb on a free display with one `width` × `height` screen of 24-bit colour.
    ///
    /// # Errors
    /// When Xvfb cannot be started or names no display in time.
    pub fn start(width: u32, height: u32) -> anyhow::Result<Self> {
        let folder = tempfile::tempdir().context("creating the framebuffer's folder")?;
        // -displayfd 1: Xvfb picks a free display and writes its number to our pipe.
        let mut child = Command::new("Xvfb")
            .args(["-displayfd", "1", "-nolisten", "tcp", "-screen", "0"])
            .arg(format!("{width}x{height}x24"))
            .arg("-fbdir")
            .arg(folder.path())
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .context("starting Xvfb (apt-get install xvfb)")?;
        let stdout = child.stdout.take().context("Xvfb's output")?;
        let (send, receive) = mpsc::channel();
        std::thread::spawn(move || {
            let mut line = String::new();
            let _ = BufReader::new(stdout).read_line(&mut line);
            let _ = send.send(line);
        });
        let number = receive
            .recv_timeout(START_TIMEOUT)
            .ok()
            .and_then(|line| line.trim().parse::<u32>().ok());
        let Some(number) = number else {
            let _ = child.kill();
            let _ = child.wait();
            anyhow::bail!("Xvfb named no display within {} s", START_TIMEOUT.as_secs());
        };
        Ok(Self {
            child,
            display: format!(":{number}"),
            framebuffer: folder.path().join("Xvfb_screen0"),
            _folder: folder,
        })
    }

    /// The display's name, for `DISPLAY`.
    #[must_use]
    pub fn display(&self) -> &str {
        &self.display
    }

    /// The screen's framebuffer.
    ///
    /// # Errors
    /// When the file is missing or not a 32-bit-per-pixel XWD image.
    pub fn framebuffer(&self) -> anyhow::Result<Framebuffer> {
        Framebuffer::open(&self.framebuffer)
    }
}

impl Drop for VirtualDisplay {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// A rectangle of whole pixels on the screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelRect {
    /// Left edge.
    pub x: u32,
    /// Top edge.
    pub y: u32,
    /// Width.
    pub width: u32,
    /// Height.
    pub height: u32,
}

/// Xvfb's screen as it writes it: an XWD image in a file, read in place.
pub struct Framebuffer {
    file: File,
    // Where the first row's pixels start.
    pixels_at: u64,
    bytes_per_line: u64,
    width: u32,
    height: u32,
}

impl Framebuffer {
    /// Opens the XWD file at `path`.
    ///
    /// # Errors
    /// When the file cannot be read or is not a 32-bit-per-pixel XWD image.
    pub fn open(path: &Path) -> anyhow::Result<Self> {
        let file = File::open(path).with_context(|| format!("{}", path.display()))?;
        // The XWD header: 25 big-endian 32-bit fields, then the colour map.
        let mut header = [0_u8; 100];
        file.read_exact_at(&mut header, 0)
            .with_context(|| format!("{}: no XWD header", path.display()))?;
        let field = |i: usize| {
            u32::from_be_bytes([
                header[4 * i],
                header[4 * i + 1],
                header[4 * i + 2],
                header[4 * i + 3],
            ])
        };
        let (header_size, width, height) = (field(0), field(4), field(5));
        let (bits_per_pixel, bytes_per_line, colours) = (field(11), field(12), field(19));
        if bits_per_pixel != 32 || u64::from(bytes_per_line) < 4 * u64::from(width) {
            anyhow::bail!(
                "{}: {bits_per_pixel} bits per pixel, {bytes_per_line} bytes per line: not the \
                 32-bit screen Xvfb was asked for",
                path.display()
            );
        }
        Ok(Self {
            file,
            // Each colour-map entry is 12 bytes.
            pixels_at: u64::from(header_size) + 12 * u64::from(colours),
            bytes_per_line: u64::from(bytes_per_line),
            width,
            height,
        })
    }

    /// The screen's size in pixels.
    #[must_use]
    pub fn size(&self) -> [u32; 2] {
        [self.width, self.height]
    }

    /// Reads the pixels of every `row_step`-th row of `rect` (clipped to the screen) into
    /// `into`, row after row.
    ///
    /// # Errors
    /// When the file cannot be read.
    pub fn read(&self, rect: PixelRect, row_step: u32, into: &mut Vec<u8>) -> std::io::Result<()> {
        let x0 = rect.x.min(self.width);
        let x1 = rect.x.saturating_add(rect.width).min(self.width);
        let y0 = rect.y.min(self.height);
        let y1 = rect.y.saturating_add(rect.height).min(self.height);
        let row = 4 * (x1 - x0) as usize;
        let rows = (y0..y1).step_by(row_step.max(1) as usize);
        into.resize(row * rows.len(), 0);
        for (i, y) in rows.enumerate() {
            let at = self.pixels_at + u64::from(y) * self.bytes_per_line + 4 * u64::from(x0);
            self.file
                .read_exact_at(&mut into[i * row..(i + 1) * row], at)?;
        }
        Ok(())
    }
}
