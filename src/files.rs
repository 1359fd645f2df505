//! Reading a file that someone named or planted: a regular file only, at most a cap of
//! bytes, and never waiting on a named pipe. Lessons and progress both read through here.
//!
//! `std::fs::read` follows a name wherever it leads: a FIFO blocks the reader until a
//! writer comes (forever, if none does), `/dev/zero` never ends, and a file another
//! program keeps appending to grows without bound. Here the file is opened without
//! blocking, checked with `fstat` on the open descriptor (so it cannot be swapped after
//! the check) and read to at most `cap + 1` bytes.

use std::fs::{File, Metadata, OpenOptions};
use std::io::{self, Read};
use std::path::Path;

use thiserror::Error;

/// Why a file was not read, worded to follow "cannot read FILE: ".
#[derive(Debug, Error)]
pub enum ReadError {
    /// Opening or reading failed: missing, no permission, a symlink loop, ...
    #[error("{0}")]
    Io(#[from] io::Error),
    /// Something other than a regular file is at the name.
    #[error("it is {kind}, not a regular file; it was skipped")]
    NotRegular {
        /// What it is instead: "a directory", "a named pipe (FIFO)", "a device", ...
        kind: &'static str,
    },
    /// The file holds more than the reader accepts.
    #[error("it is larger than {cap} bytes, the most gimbal reads; it was skipped")]
    TooLarge {
        /// The file's size when opened, or `cap + 1` when it grew while being read.
        size: u64,
        /// The cap it exceeded.
        cap: u64,
    },
}

impl ReadError {
    /// Whether nothing is at the name at all (a missing file is often just "not yet").
    pub fn is_not_found(&self) -> bool {
        matches!(self, Self::Io(e) if e.kind() == io::ErrorKind::NotFound)
    }
}

/// A regular file, open for reading, with its metadata from the open descriptor.
#[derive(Debug)]
pub struct Regular {
    file: File,
    metadata: Metadata,
}

impl Regular {
    /// The metadata of the open file (its owner, mode and size), not of whatever the
    /// name points to now.
    pub fn metadata(&self) -> &Metadata {
        &self.metadata
    }

    /// The whole file, refused when it holds more than `cap` bytes (also when it grew
    /// past `cap` after it was opened).
    pub fn read(self, cap: u64) -> Result<Vec<u8>, ReadError> {
        let size = self.metadata.len();
        if size > cap {
            return Err(ReadError::TooLarge { size, cap });
        }
        let mut bytes = Vec::with_capacity(usize::try_from(size).unwrap_or(0));
        self.file
            .take(cap.saturating_add(1))
            .read_to_end(&mut bytes)?;
        let read = u64::try_from(bytes.len()).unwrap_or(u64::MAX);
        if read > cap {
            return Err(ReadError::TooLarge { size: read, cap });
        }
        Ok(bytes)
    }
}

/// Folders below a lesson folder that are searched, at most (a symbolic link loop ends here).
pub const MAX_FOLDER_DEPTH: usize = 8;

/// The `.toml` files inside `dir` and its subfolders (`week2/`), to
/// [`MAX_FOLDER_DEPTH`] levels, in path order; hidden folders (`.git`) are skipped. A
/// subfolder that cannot be read is skipped; `dir` itself must be readable.
pub fn toml_files_under(dir: &Path) -> std::io::Result<Vec<std::path::PathBuf>> {
    fn walk(dir: &Path, depth: usize, out: &mut Vec<std::path::PathBuf>) -> std::io::Result<()> {
        for e in std::fs::read_dir(dir)?.filter_map(Result::ok) {
            let path = e.path();
            let hidden = e.file_name().to_string_lossy().starts_with('.');
            // A folder named `x.toml` is listed as a file, so that reading it says why not.
            if path.extension().is_some_and(|x| x == "toml") {
                out.push(path);
            } else if path.is_dir() && !hidden && depth < MAX_FOLDER_DEPTH {
                let _ = walk(&path, depth + 1, out);
            }
        }
        Ok(())
    }
    let mut found = Vec::new();
    walk(dir, 0, &mut found)?;
    found.sort();
    Ok(found)
}

/// Opens `path` for reading if it is a regular file (following symbolic links), without
/// The `.toml` files directly inside `dir`, in name order (lessons, a class's progress).
pub fn toml_files_in(dir: &Path) -> std::io::Result<Vec<std::path::PathBuf>> {
    let mut found: Vec<std::path::PathBuf> = std::fs::read_dir(dir)?
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|f| f.extension().is_some_and(|x| x == "toml"))
        .collect();
    found.sort();
    Ok(found)
}

/// blocking on a FIFO or a device.
pub fn open_regular(path: &Path) -> Result<Regular, ReadError> {
    let file = open_nonblocking(path)?;
    let metadata = file.metadata()?;
    if let Some(kind) = not_regular(&metadata) {
        return Err(ReadError::NotRegular { kind });
    }
    Ok(Regular { file, metadata })
}

/// The bytes of the regular file at `path`, at most `cap` of them.
pub fn read_capped(path: &Path, cap: u64) -> Result<Vec<u8>, ReadError> {
    open_regular(path)?.read(cap)
}

/// `O_NONBLOCK` makes opening a FIFO with no writer return at once; reading a regular
/// file is not affected by it.
#[cfg(unix)]
fn open_nonblocking(path: &Path) -> io::Result<File> {
    use std::os::unix::fs::OpenOptionsExt;
    OpenOptions::new()
        .read(true)
        .custom_flags(rustix::fs::OFlags::NONBLOCK.bits() as i32)
        .open(path)
}

#[cfg(not(unix))]
fn open_nonblocking(path: &Path) -> io::Result<File> {
    OpenOptions::new().read(true).open(path)
}

/// What the file is, in words, when it is not a regular file.
fn not_regular(metadata: &Metadata) -> Option<&'static str> {
    let kind = metadata.file_type();
    if kind.is_file() {
        return None;
    }
    if kind.is_dir() {
        return Some("a directory");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if kind.is_fifo() {
            return Some("a named pipe (FIFO)");
        }
        if kind.is_char_device() || kind.is_block_device() {
            return Some("a device");
        }
        if kind.is_socket() {
            return Some("a socket");
        }
    }
    Some("not a plain file")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_regular_file_is_read_whole() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.toml");
        std::fs::write(&path, "twelve bytes").unwrap();
        assert_eq!(read_capped(&path, 12).unwrap(), b"twelve bytes");
    }

    #[test]
    fn a_file_over_the_cap_is_refused_before_reading() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.toml");
        std::fs::write(&path, "twelve bytes").unwrap();
        let e = read_capped(&path, 11).unwrap_err();
        assert!(
            matches!(e, ReadError::TooLarge { size: 12, cap: 11 }),
            "{e:?}"
        );
        assert!(e.to_string().contains("larger than 11 bytes"), "{e}");
    }

    #[test]
    fn a_directory_is_named_as_one() {
        let dir = tempfile::tempdir().unwrap();
        let e = read_capped(dir.path(), 100).unwrap_err();
        assert_eq!(
            e.to_string(),
            "it is a directory, not a regular file; it was skipped"
        );
    }

    #[cfg(unix)]
    #[test]
    fn dev_zero_is_a_device_and_never_read() {
        let e = read_capped(Path::new("/dev/zero"), 100).unwrap_err();
        assert!(
            matches!(e, ReadError::NotRegular { kind: "a device" }),
            "{e:?}"
        );
    }

    #[test]
    fn a_missing_file_is_not_found() {
        let dir = tempfile::tempdir().unwrap();
        let e = read_capped(&dir.path().join("none"), 100).unwrap_err();
        assert!(e.is_not_found());
    }
}
