//! Reading the progress file: only the student's own regular file, at most
//! [`MAX_PROGRESS_BYTES`] of it; an unusable one is kept aside (by a session, which
//! holds the lock) or reported untouched (by a command that only reads).

use std::fs;
use std::io;
use std::path::Path;

use super::aside::keep_aside;
use super::clock;
use super::codec::{Decoded, decode};
use super::error::{Error, Warning};
use super::model::FORMAT_VERSION;
use super::model::Progress;
use super::owner;
use crate::files::{ReadError, open_regular};

/// The most bytes a progress file may hold. A whole course of 18 lessons takes about
/// 20 KB; a file past the cap is not read (a session keeps it aside and starts anew, a
/// command that only reads reports it), so that no file makes gimbal slow or large.
pub const MAX_PROGRESS_BYTES: u64 = 1 << 20;

/// What to do with a file that cannot be used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum IfUnusable {
    /// Rename it aside and go on from the fallback, with a warning (the caller holds
    /// the lock).
    KeepAside,
    /// Leave it where it is and return [`Error::Unusable`].
    Refuse,
}

/// The progress in the file at `path`.
///
/// A missing file gives `fallback`. An unusable file (not gimbal progress, from a newer
/// gimbal, larger than the cap) is handled as `policy` says; with
/// [`IfUnusable::KeepAside`] it gives `fallback` with a [`Warning`] naming the kept
/// file. A file (or a link in its place) that belongs to another user, or that is not a
/// regular file, is an error and is never read.
pub(super) fn load(
    path: &Path,
    fallback: &Progress,
    policy: IfUnusable,
) -> Result<(Progress, Option<Warning>), Error> {
    let read_error = |source: ReadError| Error::Read {
        path: path.to_path_buf(),
        source,
    };
    match fs::symlink_metadata(path) {
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok((fallback.clone(), None)),
        Err(e) => return Err(read_error(e.into())),
        Ok(link) => owner::check(path, &link)?,
    }
    let file = match open_regular(path) {
        Ok(file) => file,
        Err(e) if e.is_not_found() => return Ok((fallback.clone(), None)),
        Err(e) => return Err(read_error(e)),
    };
    owner::check(path, file.metadata())?;
    let file_name = path.to_path_buf();
    let unusable = |reason: String| Error::Unusable {
        path: path.to_path_buf(),
        reason,
    };
    let bytes = match (file.read(MAX_PROGRESS_BYTES), policy) {
        (Ok(bytes), _) => bytes,
        (Err(ReadError::TooLarge { cap, .. }), IfUnusable::KeepAside) => {
            let warning = Warning::TooLarge {
                kept: keep_aside(path, "too-large", clock::now())?,
                file: file_name,
                cap,
            };
            return Ok((fallback.clone(), Some(warning)));
        }
        (Err(e), _) => return Err(read_error(e)),
    };
    let warning = match (decode(&bytes), policy) {
        (Decoded::Progress(progress), _) => return Ok((progress, None)),
        (Decoded::Unreadable(reason), IfUnusable::Refuse) => return Err(unusable(reason)),
        (Decoded::Newer(found), IfUnusable::Refuse) => {
            return Err(unusable(format!(
                "it was written by a newer gimbal (format version {found}; this one reads \
                 up to {FORMAT_VERSION})"
            )));
        }
        (Decoded::Unreadable(reason), IfUnusable::KeepAside) => Warning::Unreadable {
            kept: keep_aside(path, "corrupt", clock::now())?,
            file: file_name,
            reason,
        },
        (Decoded::Newer(found), IfUnusable::KeepAside) => Warning::Newer {
            kept: keep_aside(path, "newer", clock::now())?,
            file: file_name,
            found,
        },
    };
    Ok((fallback.clone(), Some(warning)))
}

/// The progress kept at `path`, for a command that only reads it (`gimbal list`): no
/// lock is taken (a save replaces the file in one rename, so a reader never sees half
/// of one) and nothing is written or renamed. A missing file is empty progress; an
/// unusable one is [`Error::Unusable`].
pub fn read(path: &Path) -> Result<Progress, Error> {
    load(path, &Progress::default(), IfUnusable::Refuse).map(|(progress, _)| progress)
}
