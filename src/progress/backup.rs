//! The one backup `gimbal reset` keeps: `<file>.bak`, a copy of the progress file as it
//! was before the reset, readable by its owner only.

use std::fs::File;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use super::error::Error;
use super::load::MAX_PROGRESS_BYTES;
use super::owner;
use super::path::{parent_dir, with_suffix};
use crate::files::open_regular;

/// Copies the progress file at `path` to `<path>.bak` (mode 0600), replacing an earlier
/// backup, and returns the backup's path; `None` when there is no file to copy.
///
/// Only the student's own regular file is read (at most [`MAX_PROGRESS_BYTES`]). The
/// copy is written to a temporary created exclusively beside it, fsynced, then renamed
/// over `<path>.bak`, so a link planted at that name is replaced, never written through,
/// and a kill leaves the old backup or the new one. On error no backup was made (the
/// caller should then not reset).
pub fn back_up(path: &Path) -> Result<Option<PathBuf>, Error> {
    let read_error = |source| Error::Read {
        path: path.to_path_buf(),
        source,
    };
    let file = match open_regular(path) {
        Ok(file) => file,
        Err(e) if e.is_not_found() => return Ok(None),
        Err(e) => return Err(read_error(e)),
    };
    owner::check(path, file.metadata())?;
    let bytes = file.read(MAX_PROGRESS_BYTES).map_err(read_error)?;
    let backup = with_suffix(path, ".bak");
    write_private(&backup, &bytes).map_err(|source| Error::Write {
        path: backup.clone(),
        source,
    })?;
    Ok(Some(backup))
}

/// Replaces `path` with `bytes` in a new file of mode 0600 (what `tempfile` creates).
fn write_private(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let dir = parent_dir(path);
    let mut prefix = path.file_name().unwrap_or_default().to_owned();
    prefix.push(".");
    let mut temporary = tempfile::Builder::new()
        .prefix(&prefix)
        .suffix(".tmp")
        .tempfile_in(dir)?;
    temporary.write_all(bytes)?;
    temporary.as_file().sync_all()?;
    temporary.persist(path).map_err(|e| e.error)?;
    if let Ok(dir) = File::open(dir) {
        let _ = dir.sync_all();
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    fn mode(path: &Path) -> u32 {
        use std::os::unix::fs::PermissionsExt;
        std::fs::symlink_metadata(path)
            .map(|m| m.permissions().mode() & 0o777)
            .unwrap_or_default()
    }

    #[test]
    fn no_file_no_backup() {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let path = dir.path().join("p.toml");
        assert!(matches!(back_up(&path), Ok(None)));
        assert!(!with_suffix(&path, ".bak").exists());
    }

    #[cfg(unix)]
    #[test]
    fn the_backup_is_a_private_copy_that_replaces_the_last_one_and_no_planted_link() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().expect("a temporary directory");
        let path = dir.path().join("p.toml");
        std::fs::write(&path, "first").expect("written");
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o644)).expect("chmod");
        let backup = back_up(&path).ok().flatten().expect("a backup");
        assert_eq!(backup, dir.path().join("p.toml.bak"));
        assert_eq!(
            std::fs::read_to_string(&backup).ok().as_deref(),
            Some("first")
        );
        assert_eq!(mode(&backup), 0o600);

        // A link planted at the backup's name is replaced, not written through.
        let target = dir.path().join("target");
        std::fs::write(&target, "keep").expect("written");
        std::fs::remove_file(&backup).expect("removed");
        std::os::unix::fs::symlink(&target, &backup).expect("a link");
        std::fs::write(&path, "second").expect("written");
        assert!(back_up(&path).is_ok_and(|b| b.is_some()));
        assert_eq!(
            std::fs::read_to_string(&target).ok().as_deref(),
            Some("keep")
        );
        assert_eq!(
            std::fs::read_to_string(&backup).ok().as_deref(),
            Some("second")
        );
        assert_eq!(mode(&backup), 0o600);
        let names: Vec<_> = std::fs::read_dir(dir.path())
            .into_iter()
            .flatten()
            .filter_map(Result::ok)
            .map(|e| e.file_name())
            .collect();
        assert_eq!(names.len(), 3, "no temporary is left: {names:?}");
    }

    #[test]
    fn a_file_past_the_cap_is_not_copied() {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let path = dir.path().join("p.toml");
        let big = vec![b'#'; usize::try_from(MAX_PROGRESS_BYTES).unwrap_or(0) + 1];
        std::fs::write(&path, big).expect("written");
        assert!(matches!(back_up(&path), Err(Error::Read { .. })));
        assert!(!with_suffix(&path, ".bak").exists());
    }
}
