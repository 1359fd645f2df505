//! Replacing a file so that a kill at any moment leaves the old or the new contents.

use std::ffi::OsString;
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
pub fn replace(path: &Path, contents: &[u8]) -> io::Result<()> {
    let dir = parent_dir(path);
    let mut temporary = tempfile::Builder::new()
        .prefix(&prefix(path))
        .rand_bytes(RANDOM_CHARS)
        .suffix(SUFFIX)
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

/// How many random characters a temporary's name has, between [`prefix`] and [`SUFFIX`].
const RANDOM_CHARS: usize = 6;

const SUFFIX: &str = ".tmp";

/// `<file name>.`: a temporary of `progress.toml` is `progress.toml.XXXXXX.tmp`.
fn prefix(path: &Path) -> OsString {
    let mut prefix = path.file_name().unwrap_or_default().to_owned();
    prefix.push(".");
    prefix
}

/// Removes the temporaries of saves of `path` that were killed before their rename.
/// Only for a caller that holds the lock: then no save of `path` is under way, so each
/// such temporary is an orphan. Only this user's regular files of exactly that shape
/// are removed; anything else is left alone.
pub(super) fn clear_orphans(path: &Path) {
    let prefix = prefix(path);
    let Some(prefix) = prefix.to_str() else {
        return;
    };
    let Ok(entries) = fs::read_dir(parent_dir(path)) else {
        return;
    };
    for entry in entries.filter_map(Result::ok) {
        let name = entry.file_name();
        let is_orphan = name.to_str().is_some_and(|n| {
            n.strip_prefix(prefix)
                .and_then(|rest| rest.strip_suffix(SUFFIX))
                .is_some_and(|random| {
                    random.len() == RANDOM_CHARS
                        && random.chars().all(|c| c.is_ascii_alphanumeric())
                })
        });
        let mine =
            || fs::symlink_metadata(entry.path()).is_ok_and(|m| m.is_file() && owned_by_me(&m));
        if is_orphan && mine() {
            let _ = fs::remove_file(entry.path());
        }
    }
}

#[cfg(unix)]
fn owned_by_me(metadata: &fs::Metadata) -> bool {
    use std::os::unix::fs::MetadataExt;
    metadata.uid() == rustix::process::geteuid().as_raw()
}

#[cfg(not(unix))]
fn owned_by_me(_metadata: &fs::Metadata) -> bool {
    true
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
    fn orphans_of_killed_saves_are_cleared_and_nothing_else() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f.toml");
        let keep = [
            "f.toml.tmp",
            "f.toml.abc.tmp",
            "f.toml.x.toml.abcdef",
            "g.toml.abcdef.tmp",
        ];
        for name in ["f.toml.Ab3dE9.tmp", "f.toml.zzzzzz.tmp"]
            .iter()
            .chain(&keep)
        {
            fs::write(dir.path().join(name), "left").unwrap();
        }
        clear_orphans(&path);
        let mut names: Vec<String> = fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort_unstable();
        let mut expected = keep.to_vec();
        expected.sort_unstable();
        assert_eq!(names, expected);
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
