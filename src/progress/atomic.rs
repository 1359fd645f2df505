//! Replacing a file so that a kill at any moment leaves the old or the new contents.

use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::Path;

use super::path::{parent_dir, with_suffix};

/// Replaces `path` with `contents`: writes `<path>.tmp` in the same directory, fsyncs
/// it, renames it over `path` (atomic on one file system) and fsyncs the directory
/// so that the rename itself survives a power cut.
///
/// Callers hold the lock, so one fixed temporary name is enough: a temporary left by
/// a killed writer is simply truncated and reused by the next save. On failure the
/// temporary is removed and `path` is untouched.
///
/// The rename is the commit point: once it succeeded the new contents are what a
/// reader sees, so a failed directory fsync after it is not reported (the caller
/// would otherwise replay the same changes again and count them twice).
pub(super) fn replace(path: &Path, contents: &[u8]) -> io::Result<()> {
    let temporary = with_suffix(path, ".tmp");
    let written = write_synced(&temporary, contents).and_then(|()| fs::rename(&temporary, path));
    if let Err(e) = written {
        // Best effort: the error that matters is the one returned.
        let _ = fs::remove_file(&temporary);
        return Err(e);
    }
    sync_dir(parent_dir(path));
    Ok(())
}

fn write_synced(path: &Path, contents: &[u8]) -> io::Result<()> {
    let mut file = OpenOptions::new()
        .write(true)
        .create(true)
        .truncate(true)
        .open(path)?;
    file.write_all(contents)?;
    file.sync_all()
}

/// Makes a rename in `dir` durable. Only Unix can open a directory to fsync it.
#[cfg(unix)]
fn sync_dir(dir: &Path) {
    if let Ok(dir) = File::open(dir) {
        let _ = dir.sync_all();
    }
}

#[cfg(not(unix))]
fn sync_dir(_dir: &Path) {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replaces_and_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f.toml");
        fs::write(&path, "old").unwrap();
        replace(&path, b"new").unwrap();
        assert_eq!(fs::read_to_string(&path).unwrap(), "new");
        let names: Vec<_> = fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1);
    }

    #[test]
    fn a_stale_temporary_is_reused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f.toml");
        fs::write(
            with_suffix(&path, ".tmp"),
            "left by a killed writer, longer",
        )
        .unwrap();
        replace(&path, b"new").unwrap();
        assert_eq!(fs::read_to_string(&path).unwrap(), "new");
        assert!(!with_suffix(&path, ".tmp").exists());
    }

    #[test]
    fn failure_leaves_the_target_untouched() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f.toml");
        // A directory where the target is: the rename fails.
        fs::create_dir(&path).unwrap();
        assert!(replace(&path, b"new").is_err());
        assert!(path.is_dir());
        assert!(!with_suffix(&path, ".tmp").exists());
    }
}
