//! Replacing a file so that a kill at any moment leaves the old or the new contents.

use std::fs::{self, File, Permissions};
use std::io::{self, Write};
use std::path::Path;

use tempfile::NamedTempFile;

use super::path::parent_dir;

/// Replaces `path` with `contents`: writes a temporary file in the same directory,
/// fsyncs it, renames it over `path` (atomic on one file system) and fsyncs the
/// directory so that the rename itself survives a power cut.
///
/// The temporary has an unpredictable name and is created exclusively (`O_EXCL`, so a
/// file or a symbolic link planted at any name is never opened), mode 0600; before
/// anything is written it gets the mode `path` has, so a save keeps a student's
/// `chmod`. On failure the temporary is removed and `path` is untouched.
///
/// The rename is the commit point: once it succeeded the new contents are what a
/// reader sees, so a failed directory fsync after it is not reported (the caller
/// would otherwise replay the same changes again and count them twice).
pub(super) fn replace(path: &Path, contents: &[u8]) -> io::Result<()> {
    let dir = parent_dir(path);
    let mut prefix = path.file_name().unwrap_or_default().to_owned();
    prefix.push(".");
    let mut temporary = tempfile::Builder::new()
        .prefix(&prefix)
        .suffix(".tmp")
        .tempfile_in(dir)?;
    if let Some(mode) = existing_mode(path) {
        temporary.as_file().set_permissions(mode)?;
    }
    temporary.write_all(contents)?;
    temporary.as_file().sync_all()?;
    persist(temporary, path)?;
    sync_dir(dir);
    Ok(())
}

/// Renames the temporary over `path`; dropping it on failure removes it.
fn persist(temporary: NamedTempFile, path: &Path) -> io::Result<()> {
    temporary.persist(path).map(drop).map_err(|e| e.error)
}

/// The permissions of the file now at `path`, if there is one.
fn existing_mode(path: &Path) -> Option<Permissions> {
    fs::metadata(path).ok().map(|m| m.permissions())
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
    use super::super::path::with_suffix;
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

    #[cfg(unix)]
    #[test]
    fn a_planted_temporary_is_not_written_through() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f.toml");
        let notes = dir.path().join("notes.txt");
        fs::write(&notes, "my notes").unwrap();
        std::os::unix::fs::symlink(&notes, with_suffix(&path, ".tmp")).unwrap();
        replace(&path, b"new").unwrap();
        assert_eq!(fs::read_to_string(&path).unwrap(), "new");
        assert_eq!(fs::read_to_string(&notes).unwrap(), "my notes");
    }

    #[cfg(unix)]
    #[test]
    fn a_new_file_is_private_and_an_old_one_keeps_its_mode() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f.toml");
        let mode = |p: &Path| fs::metadata(p).unwrap().permissions().mode() & 0o7777;
        replace(&path, b"first").unwrap();
        assert_eq!(mode(&path), 0o600);
        for kept in [0o400, 0o640] {
            fs::set_permissions(&path, Permissions::from_mode(kept)).unwrap();
            replace(&path, b"again").unwrap();
            assert_eq!(mode(&path), kept);
        }
    }

    #[test]
    fn failure_leaves_the_target_untouched() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f.toml");
        // A directory where the target is: the rename fails.
        fs::create_dir(&path).unwrap();
        assert!(replace(&path, b"new").is_err());
        assert!(path.is_dir());
        let names: Vec<_> = fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1, "the temporary is gone");
    }
}
