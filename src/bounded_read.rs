//! Reading a user's file without trusting it: only a regular file is opened (a FIFO would block
//! forever, `/dev/zero` never ends, a directory is no file), and never more than a stated number
//! of bytes is read. Every file the tool reads (scenes, textures, PNGs with a scene, dropped
//! files) comes through here.

use std::io::Read as _;
use std::path::Path;

/// A file that was not read. The messages say what the path is or what went wrong; the caller
/// names the file.
#[derive(Debug, thiserror::Error)]
pub enum BoundedReadError {
    /// The path does not exist or cannot be inspected.
    #[error("{0}")]
    Missing(std::io::Error),
    /// The path is something other than a regular file.
    #[error("not a regular file ({0})")]
    NotRegular(&'static str),
    /// The file is larger than the limit.
    #[error("larger than {limit} bytes ({size} bytes)")]
    TooLarge {
        /// The file's size (at least; it may have grown while being read).
        size: u64,
        /// The limit.
        limit: u64,
    },
    /// Opening or reading failed.
    #[error("{0}")]
    Read(std::io::Error),
}

/// What kind of non-regular file `kind` is, in words ("a directory", "a FIFO", ...).
#[must_use]
pub fn kind_name(kind: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if kind.is_fifo() {
            return "a FIFO";
        }
        if kind.is_char_device() {
            return "a character device";
        }
        if kind.is_block_device() {
            return "a block device";
        }
        if kind.is_socket() {
            return "a socket";
        }
    }
    if kind.is_dir() {
        "a directory"
    } else {
        "not a file"
    }
}

/// Checks that `path` is a regular file of at most `limit` bytes, without opening it.
///
/// # Errors
/// [`BoundedReadError::Missing`], [`BoundedReadError::NotRegular`] or
/// [`BoundedReadError::TooLarge`].
pub fn check_regular_file(path: &Path, limit: u64) -> Result<u64, BoundedReadError> {
    let meta = std::fs::metadata(path).map_err(BoundedReadError::Missing)?;
    regular_within(&meta, limit)
}

/// What [`check_regular_file`] and [`open_regular`] both ask of a file's metadata: a regular
/// file of at most `limit` bytes. Returns its size.
fn regular_within(meta: &std::fs::Metadata, limit: u64) -> Result<u64, BoundedReadError> {
    if !meta.is_file() {
        return Err(BoundedReadError::NotRegular(kind_name(meta.file_type())));
    }
    if meta.len() > limit {
        return Err(BoundedReadError::TooLarge {
            size: meta.len(),
            limit,
        });
    }
    Ok(meta.len())
}

/// Reads the regular file at `path` if it holds at most `limit` bytes.
///
/// The kind and the size are checked before the file is opened, so a device or FIFO is never
/// opened at all; the opened file is checked again (its path may have been replaced in between),
/// and the read itself stops one byte past the limit, so a file that grows meanwhile is refused
/// too.
///
/// # Errors
/// As [`check_regular_file`], and [`BoundedReadError::Read`].
pub fn read_bounded(path: &Path, limit: u64) -> Result<Vec<u8>, BoundedReadError> {
    check_regular_file(path, limit)?;
    let (file, size) = open_regular(path, limit)?;
    let mut bytes = Vec::with_capacity(usize::try_from(size).unwrap_or(0));
    // One byte past the limit tells a file of exactly `limit` bytes from a longer one.
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(BoundedReadError::Read)?;
    if bytes.len() as u64 > limit {
        return Err(BoundedReadError::TooLarge {
            size: bytes.len() as u64,
            limit,
        });
    }
    Ok(bytes)
}

/// The first `n` bytes of the regular file at `path` (fewer if it is shorter); None for anything
/// that is not a readable regular file.
#[must_use]
pub fn read_head(path: &Path, n: usize) -> Option<Vec<u8>> {
    check_regular_file(path, u64::MAX).ok()?;
    let (file, _) = open_regular(path, u64::MAX).ok()?;
    let mut head = Vec::with_capacity(n);
    file.take(n as u64).read_to_end(&mut head).ok()?;
    Some(head)
}

/// Opens `path` and checks what was opened, not what the path named a moment before: between
/// [`check_regular_file`] and the open, a file can be swapped for a FIFO or a device. The open
/// does not wait (`O_NONBLOCK`: opening a FIFO for reading would block until a writer came) and
/// the open file's own metadata decides; a regular file reads the same with the flag as without.
fn open_regular(path: &Path, limit: u64) -> Result<(std::fs::File, u64), BoundedReadError> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt as _;
        options.custom_flags(libc::O_NONBLOCK);
    }
    let file = options.open(path).map_err(|e| {
        if e.kind() == std::io::ErrorKind::NotFound {
            BoundedReadError::Missing(e)
        } else {
            BoundedReadError::Read(e)
        }
    })?;
    let meta = file.metadata().map_err(BoundedReadError::Read)?;
    let size = regular_within(&meta, limit)?;
    Ok((file, size))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_a_file_within_the_limit_and_refuses_one_beyond() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("f");
        std::fs::write(&path, [7_u8; 10]).expect("write");
        assert_eq!(read_bounded(&path, 10).expect("fits"), vec![7; 10]);
        let e = read_bounded(&path, 9).expect_err("too large");
        assert!(
            matches!(e, BoundedReadError::TooLarge { size: 10, limit: 9 }),
            "{e}"
        );
        assert_eq!(read_head(&path, 4), Some(vec![7; 4]));
    }

    #[test]
    fn refuses_what_is_not_a_regular_file_by_name() {
        let dir = tempfile::tempdir().expect("tempdir");
        let e = read_bounded(dir.path(), 1 << 20).expect_err("a directory");
        assert_eq!(e.to_string(), "not a regular file (a directory)");
        #[cfg(unix)]
        {
            let e = read_bounded(Path::new("/dev/zero"), 1 << 20).expect_err("a device");
            assert_eq!(e.to_string(), "not a regular file (a character device)");
        }
        let e = read_bounded(&dir.path().join("nothing"), 1).expect_err("missing");
        assert!(matches!(e, BoundedReadError::Missing(_)), "{e}");
        assert_eq!(read_head(dir.path(), 8), None);
    }

    /// The path's check passed and then the path became a FIFO: the open must neither block
    /// (no writer will come) nor read it.
    #[cfg(unix)]
    #[test]
    fn a_path_swapped_for_a_fifo_after_the_check_is_refused_without_blocking() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("swapped");
        std::fs::write(&path, b"a scene").expect("write");
        check_regular_file(&path, 1 << 20).expect("a regular file at first");
        std::fs::remove_file(&path).expect("remove");
        let made = std::process::Command::new("mkfifo")
            .arg(&path)
            .status()
            .expect("mkfifo runs");
        assert!(made.success(), "mkfifo");
        let started = std::time::Instant::now();
        let e = open_regular(&path, 1 << 20).expect_err("a FIFO");
        assert_eq!(e.to_string(), "not a regular file (a FIFO)");
        assert!(started.elapsed() < std::time::Duration::from_secs(1));
    }
}
