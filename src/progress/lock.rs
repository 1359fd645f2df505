//! The exclusive advisory lock that makes read-merge-write one step between sessions.

use std::fs::{File, OpenOptions, TryLockError};
use std::io;
use std::path::Path;
use std::thread;
use std::time::{Duration, Instant};

use super::error::Error;
use super::owner;
use super::path::with_suffix;

/// How long a save waits for the lock when the last one got it. A save holds the lock
/// for a few milliseconds, so this is only reached when a process keeps holding it (a
/// session stopped with Ctrl-Z mid-save, say); a killed one releases it at once.
pub(super) const TIMEOUT: Duration = Duration::from_secs(10);

/// How long a save waits when the lock was already busy for the last one: long enough
/// for another session's save, short enough that the tutor does not freeze on every
/// key while the lock stays busy.
pub(super) const RETRY_TIMEOUT: Duration = Duration::from_millis(200);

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
///
/// The lock file is created readable and writable by its owner only (so no other user
/// can open it, and an advisory lock needs an open file), a symbolic link in its place
/// is not followed, and one that belongs to another user is refused, naming the owner.
pub(super) fn acquire(path: &Path, timeout: Duration) -> Result<Guard, Error> {
    let lock_path = with_suffix(path, ".lock");
    let fail = |source| Error::Lock {
        path: lock_path.clone(),
        source,
    };
    let file = open(&lock_path).map_err(fail)?;
    let metadata = file.metadata().map_err(fail)?;
    owner::check(&lock_path, &metadata)?;
    if !metadata.is_file() {
        return Err(fail(io::Error::other("it is not a regular file")));
    }
    let start = Instant::now();
    loop {
        match file.try_lock() {
            Ok(()) => return Ok(Guard { _file: file }),
            Err(TryLockError::Error(source)) => return Err(fail(source)),
            Err(TryLockError::WouldBlock) if start.elapsed() >= timeout => {
                return Err(Error::LockBusy {
                    holder: holder(&metadata),
                    path: lock_path.clone(),
                    waited: start.elapsed(),
                });
            }
            Err(TryLockError::WouldBlock) => thread::sleep(POLL),
        }
    }
}

/// Opens (or creates, mode 0600) the lock file without following a symbolic link and
/// without blocking on a FIFO.
#[cfg(unix)]
fn open(lock_path: &Path) -> io::Result<File> {
    use rustix::fs::OFlags;
    use std::os::unix::fs::OpenOptionsExt;
    OpenOptions::new()
        .read(true)
        .write(true)
        .create(true)
        .truncate(false)
        .mode(0o600)
        .custom_flags((OFlags::NOFOLLOW | OFlags::NONBLOCK).bits() as i32)
        .open(lock_path)
}

#[cfg(not(unix))]
fn open(lock_path: &Path) -> io::Result<File> {
    OpenOptions::new()
        .read(true)
        .write(true)
        .create(true)
        .truncate(false)
        .open(lock_path)
}

/// Who holds the lock, as far as the system tells: on Linux the process that
/// `/proc/locks` names for the lock file's inode, else "another process".
fn holder(metadata: &std::fs::Metadata) -> String {
    holding_process(metadata).unwrap_or_else(|| {
        "another process (another gimbal session, or any program that opened the lock file)"
            .to_owned()
    })
}

/// `process PID (NAME)` for the holder of an `flock` on the file, from `/proc/locks`.
#[cfg(target_os = "linux")]
fn holding_process(metadata: &std::fs::Metadata) -> Option<String> {
    use std::os::unix::fs::MetadataExt;
    let locks = std::fs::read_to_string("/proc/locks").ok()?;
    let pid = flock_holder(&locks, metadata.ino())?;
    let name = std::fs::read_to_string(format!("/proc/{pid}/comm")).unwrap_or_default();
    let name = crate::printable::line(name.trim());
    Some(if name.is_empty() {
        format!("process {pid}")
    } else {
        format!("process {pid} ({name})")
    })
}

#[cfg(not(target_os = "linux"))]
fn holding_process(_metadata: &std::fs::Metadata) -> Option<String> {
    None
}

/// The pid of the process holding an `flock` on inode `ino` in the text of
/// `/proc/locks` (lines like `1: FLOCK  ADVISORY  WRITE 4242 08:01:1234 0 EOF`; a
/// waiting request has `->` after the number and holds nothing).
#[cfg(any(target_os = "linux", test))]
fn flock_holder(locks: &str, ino: u64) -> Option<u32> {
    locks.lines().find_map(|line| {
        let mut fields = line.split_whitespace().skip(1);
        if fields.next()? != "FLOCK" {
            return None;
        }
        let pid = fields.nth(2)?.parse().ok()?;
        let file_ino = fields.next()?.rsplit(':').next()?.parse::<u64>().ok()?;
        (file_ino == ino).then_some(pid)
    })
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
        match blocked {
            Err(e @ Error::LockBusy { .. }) => {
                let message = e.to_string();
                // This very process holds it, and /proc/locks says so.
                #[cfg(target_os = "linux")]
                assert!(
                    message.contains(&format!("process {}", std::process::id())),
                    "{message}"
                );
                assert!(
                    !message.contains("another gimbal session kept"),
                    "{message}"
                );
            }
            other => panic!("{other:?}"),
        }
        drop(first);
        assert!(acquire(&path, Duration::from_millis(50)).is_ok());
    }

    #[test]
    fn a_missing_directory_is_a_lock_error() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("absent").join("p.toml");
        assert!(matches!(acquire(&path, TIMEOUT), Err(Error::Lock { .. })));
    }

    #[cfg(unix)]
    #[test]
    fn the_lock_file_is_private_and_a_link_in_its_place_is_not_followed() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("p.toml");
        drop(acquire(&path, TIMEOUT).unwrap());
        let mode = std::fs::metadata(with_suffix(&path, ".lock"))
            .unwrap()
            .permissions()
            .mode();
        assert_eq!(mode & 0o777, 0o600);
        let other = dir.path().join("q.toml");
        let target = dir.path().join("notes.txt");
        std::os::unix::fs::symlink(&target, with_suffix(&other, ".lock")).unwrap();
        assert!(matches!(acquire(&other, TIMEOUT), Err(Error::Lock { .. })));
        assert!(!target.exists(), "nothing was created through the link");
    }

    #[test]
    fn the_holder_is_read_from_proc_locks() {
        let locks = "1: FLOCK  ADVISORY  WRITE 4242 08:01:777 0 EOF\n\
                     1: -> FLOCK  ADVISORY  WRITE 5151 08:01:777 0 EOF\n\
                     2: POSIX  ADVISORY  WRITE 99 08:01:888 0 EOF\n";
        assert_eq!(flock_holder(locks, 777), Some(4242));
        assert_eq!(flock_holder(locks, 888), None);
        assert_eq!(flock_holder(locks, 1), None);
    }
}
