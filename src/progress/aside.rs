//! Renaming an unusable progress file out of the way, so that nothing overwrites it.

use std::fs;
use std::io;
use std::path::{Path, PathBuf};

use super::clock::Timestamp;
use super::error::Error;
use super::path::with_suffix;

/// How many `-2`, `-3`, ... suffixes are tried when the same second already has one.
const MAX_TRIES: u32 = 100;

/// Renames `path` to `<path>.<tag>-<now>` (then `<path>.<tag>-<now>-2`, ... if that
/// name is taken) and returns the new name. Called with the lock held, so no other
/// gimbal session picks the same name meanwhile. If no rename is possible the file
/// stays where it is and the error says so.
pub(super) fn keep_aside(path: &Path, tag: &str, now: Timestamp) -> Result<PathBuf, Error> {
    let first = with_suffix(path, &format!(".{tag}-{now}"));
    let mut candidate = first.clone();
    for n in 2..=MAX_TRIES + 1 {
        match fs::symlink_metadata(&candidate) {
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                return fs::rename(path, &candidate)
                    .map(|()| candidate.clone())
                    .map_err(|source| Error::KeepAside {
                        path: path.to_path_buf(),
                        to: candidate,
                        source,
                    });
            }
            _ => candidate = with_suffix(&first, &format!("-{n}")),
        }
    }
    Err(Error::KeepAside {
        path: path.to_path_buf(),
        to: first,
        source: io::Error::new(io::ErrorKind::AlreadyExists, "every free name was taken"),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_second_file_aside_in_one_second_gets_a_number() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("p.toml");
        fs::write(&path, "one").unwrap();
        let first = keep_aside(&path, "corrupt", 7).unwrap();
        fs::write(&path, "two").unwrap();
        let second = keep_aside(&path, "corrupt", 7).unwrap();
        assert_eq!(first, dir.path().join("p.toml.corrupt-7"));
        assert_eq!(second, dir.path().join("p.toml.corrupt-7-2"));
        assert_eq!(fs::read_to_string(first).unwrap(), "one");
        assert_eq!(fs::read_to_string(second).unwrap(), "two");
        assert!(!path.exists());
    }
}
