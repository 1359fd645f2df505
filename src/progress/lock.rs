//! The exclusive advisory lock that makes read-merge-write one step between sessions.

use std::fs::{File, OpenOptions, TryLockError};
use std::path::Path;
use std::thread;
use std::time::{Duration, Instant};

use super::error::Error;
use super::path::with_suffix;

/// How long a save waits for another session. A save holds the lock for a few
/// milliseconds, so this is only reached when a session hangs while holding it
/// (stopped with Ctrl-Z mid-save, say); a killed one releases it at once.
pub(super) const TIMEOUT: Duration = Duration::from_secs(10);

const POLL: Duration = Duration::from_millis(10);

/// Held lock on `<file>.lock`; released when dropped (closing the file releases it,
/// also when the process is killed). The lock file is never deleted: deleting it
/// would let two sessions lock two different files.
#[derive(Debug)]
pub(super) struct Guard {
    _file: File,
}

/// Locks the sidecar of `path` exclusively, waiting at most `timeout`. The lock is
/// advisory: it excludes other gimbal sessions, which all take it before touching
/// the file, and works across processes and between two handles in one process.
pub(super) fn acquire(path: &Path, timeout: Duration) -> Result<Guard, Error> {
    let lock_path = with_suffix(path, ".lock");
    let fail = |source| Error::Lock {
        path: lock_path.clone(),
        source,
    };
    let file = OpenOptions::new()
        .read(true)
        .write(true)
        .create(true)
        .truncate(false)
        .open(&lock_path)
        .map_err(fail)?;
    let start = Instant::now();
    loop {
        match file.try_lock() {
            Ok(()) => return Ok(Guard { _file: file }),
            Err(TryLockError::Error(source)) => return Err(fail(source)),
            Err(TryLockError::WouldBlock) if start.elapsed() >= timeout => {
                return Err(Error::LockTimeout {
                    path: lock_path.clone(),
                    waited: start.elapsed(),
                });
            }
            Err(TryLockError::WouldBlock) => thread::sleep(POLL),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_holder_waits_until_the_first_lets_go() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("p.toml");
        let first = acquire(&path, TIMEOUT).unwrap();
        let blocked = acquire(&path, Duration::from_millis(50));
        assert!(matches!(blocked, Err(Error::LockTimeout { .. })));
        drop(first);
        assert!(acquire(&path, Duration::from_millis(50)).is_ok());
    }

    #[test]
    fn a_missing_directory_is_a_lock_error() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("absent").join("p.toml");
        assert!(matches!(acquire(&path, TIMEOUT), Err(Error::Lock { .. })));
    }
}
