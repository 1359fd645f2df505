//! Changes that could not be saved when a session ended (the lock was busy), kept in a
//! journal beside the progress file until a later save replays them under the lock.
//!
//! A journal is `<progress file>.journal-<pid>-<nanos>`, created exclusively, mode 0600,
//! holding the session's unsaved events as JSON. Every save that holds the lock replays
//! this user's journals (oldest first) before its own events, writes the file, and then
//! removes them; so no solved exercise is lost to a lock that another program held at
//! exit. A crash between the write and the removal would replay a journal twice (one
//! attempt counted twice, nothing lost): the window is one `unlink`.

use std::fs::{self, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

use super::change::Change;
use super::path::parent_dir;

/// The largest journal read back (a session's events are far smaller).
const MAX_JOURNAL_BYTES: u64 = 1 << 20;

fn marker(path: &Path) -> Option<String> {
    Some(format!("{}.journal-", path.file_name()?.to_str()?))
}

/// Writes `changes` to a new journal beside `path`; returns its path.
pub(super) fn write(path: &Path, changes: &[Change]) -> std::io::Result<PathBuf> {
    let marker =
        marker(path).ok_or_else(|| std::io::Error::other("the progress path has no file name"))?;
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    let journal = parent_dir(path).join(format!("{marker}{}-{nanos}", std::process::id()));
    let mut options = OpenOptions::new();
    options.write(true).create_new(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        let nofollow = rustix::fs::OFlags::NOFOLLOW.bits() as i32;
        options.mode(0o600).custom_flags(nofollow);
    }
    let mut file = options.open(&journal)?;
    let text = serde_json::to_string(changes).map_err(std::io::Error::other)?;
    file.write_all(text.as_bytes())?;
    file.sync_all()?;
    Ok(journal)
}

/// This user's journals beside `path`, oldest first, with their events; unreadable or
/// malformed ones are left alone (and reported by name).
pub(super) fn pending(path: &Path) -> (Vec<(PathBuf, Vec<Change>)>, Vec<PathBuf>) {
    let (mut found, mut bad) = (Vec::new(), Vec::new());
    let Some(marker) = marker(path) else {
        return (found, bad);
    };
    let Ok(entries) = fs::read_dir(parent_dir(path)) else {
        return (found, bad);
    };
    let mut names: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .filter(|e| {
            e.file_name()
                .to_str()
                .is_some_and(|n| n.starts_with(&marker))
        })
        .map(|e| e.path())
        .filter(|p| fs::symlink_metadata(p).is_ok_and(|m| m.is_file() && owned_by_me(&m)))
        .collect();
    // pid-nanos: the nanos order them in time closely enough; sort by modification time.
    names.sort_by_key(|p| fs::metadata(p).and_then(|m| m.modified()).ok());
    for p in names {
        let events = crate::files::read_capped(&p, MAX_JOURNAL_BYTES)
            .ok()
            .and_then(|bytes| serde_json::from_slice::<Vec<Change>>(&bytes).ok());
        match events {
            Some(events) => found.push((p, events)),
            None => bad.push(p),
        }
    }
    (found, bad)
}

#[cfg(unix)]
fn owned_by_me(metadata: &fs::Metadata) -> bool {
    use std::os::unix::fs::MetadataExt;
    metadata.uid() == rustix::process::geteuid().as_raw()
}

#[cfg(not(unix))]
fn owned_by_me(_: &fs::Metadata) -> bool {
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn journals_are_found_in_order_and_malformed_ones_left_alone() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("progress.toml");
        let first = vec![Change::Hint {
            lesson: "l".into(),
            exercise: "e".into(),
            at: 1,
        }];
        let a = write(&path, &first).unwrap();
        std::thread::sleep(std::time::Duration::from_millis(20));
        let b = write(&path, &[Change::ResetAll]).unwrap();
        let bad = dir.path().join("progress.toml.journal-1-2");
        fs::write(&bad, "not json").unwrap();
        fs::write(dir.path().join("other.toml.journal-1-2"), "[]").unwrap();
        let (found, unreadable) = pending(&path);
        let paths: Vec<&PathBuf> = found.iter().map(|(p, _)| p).collect();
        assert_eq!(paths, [&a, &b]);
        assert_eq!(found[0].1, first);
        assert_eq!(unreadable, [bad]);
    }
}
