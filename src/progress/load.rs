//! Reading the file while holding the lock: its progress, or a warning after keeping
//! an unusable file aside.

use std::fs;
use std::io;
use std::path::Path;

use super::aside::keep_aside;
use super::clock;
use super::codec::{Decoded, decode};
use super::error::{Error, Warning};
use super::model::Progress;

/// The progress in the file at `path`, for a caller that holds the lock.
///
/// A missing file gives `fallback`. An unusable file (unreadable, or from a newer
/// gimbal) is renamed aside and gives `fallback` with a [`Warning`] naming the kept
/// file. Only I/O failures are errors; no file content is.
pub(super) fn load(path: &Path, fallback: &Progress) -> Result<(Progress, Option<Warning>), Error> {
    let bytes = match fs::read(path) {
        Ok(bytes) => bytes,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok((fallback.clone(), None)),
        Err(source) => {
            return Err(Error::Read {
                path: path.to_path_buf(),
                source,
            });
        }
    };
    let file = path.to_path_buf();
    let warning = match decode(&bytes) {
        Decoded::Progress(progress) => return Ok((progress, None)),
        Decoded::Unreadable(reason) => Warning::Unreadable {
            kept: keep_aside(path, "corrupt", clock::now())?,
            file,
            reason,
        },
        Decoded::Newer(found) => Warning::Newer {
            kept: keep_aside(path, "newer", clock::now())?,
            file,
            found,
        },
    };
    Ok((fallback.clone(), Some(warning)))
}
