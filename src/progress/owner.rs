//! Whose file it is: gimbal reads and locks only the student's own progress files, so
//! that another user of a shared host cannot plant one, read one or block one.

use std::fs::Metadata;
use std::path::Path;

use super::error::Error;

/// `Ok` when `metadata` (of the file at `path`) belongs to the user gimbal runs as;
/// else the error naming the owner.
#[cfg(unix)]
pub(super) fn check(path: &Path, metadata: &Metadata) -> Result<(), Error> {
    use std::os::unix::fs::MetadataExt;
    let me = rustix::process::geteuid().as_raw();
    if metadata.uid() == me {
        return Ok(());
    }
    Err(Error::ForeignOwner {
        path: path.to_path_buf(),
        owner: user_name(metadata.uid()),
    })
}

#[cfg(not(unix))]
pub(super) fn check(_path: &Path, _metadata: &Metadata) -> Result<(), Error> {
    Ok(())
}

/// `name (uid N)` from `/etc/passwd`, or `uid N` when it has no entry.
#[cfg(unix)]
fn user_name(uid: u32) -> String {
    let passwd = std::fs::read_to_string("/etc/passwd").unwrap_or_default();
    passwd
        .lines()
        .filter_map(|line| {
            let mut fields = line.split(':');
            let name = fields.next()?;
            let id = fields.nth(1)?.parse::<u32>().ok()?;
            (id == uid).then(|| format!("{} (uid {uid})", crate::printable::line(name)))
        })
        .next()
        .unwrap_or_else(|| format!("uid {uid}"))
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;

    #[test]
    fn my_own_file_passes() {
        let dir = tempfile::tempdir().unwrap();
        let metadata = std::fs::metadata(dir.path()).unwrap();
        assert!(check(dir.path(), &metadata).is_ok());
    }

    #[test]
    fn owners_are_named() {
        assert_eq!(user_name(0), "root (uid 0)");
        assert_eq!(user_name(4_000_000_000), "uid 4000000000");
    }
}
