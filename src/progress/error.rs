//! What can go wrong with the progress file: errors stop a load or a save, warnings
//! report a file that was kept aside while the tutor goes on.

use std::fmt;
use std::io;
use std::path::PathBuf;
use std::time::Duration;

use thiserror::Error;

use super::model::FORMAT_VERSION;
use crate::files::ReadError;

/// Why progress could not be located, read or saved. Each message names the file and
/// is worded for a student; the session's unsaved changes are kept in memory, so a
/// later save may still succeed.
#[derive(Debug, Error)]
pub enum Error {
    /// No `--progress FILE`, no `GIMBAL_PROGRESS` and no platform data directory.
    #[error("there is no place to keep your progress: pass --progress FILE or set GIMBAL_PROGRESS")]
    NoLocation,
    /// The file exists but cannot be read (permissions, a folder or a FIFO in its place,
    /// larger than [`MAX_PROGRESS_BYTES`](super::MAX_PROGRESS_BYTES) for a command that
    /// only reads, ...).
    #[error("cannot read the progress file {}: {source}", path.display())]
    Read { path: PathBuf, source: ReadError },
    /// The progress file or its lock file belongs to another user: gimbal neither reads
    /// nor locks it, so that no one can plant progress or block a save.
    #[error(
        "{} belongs to {owner}, not to you; gimbal does not use another user's file \
         (move it away, or keep your progress elsewhere with --progress FILE)",
        path.display()
    )]
    ForeignOwner { path: PathBuf, owner: String },
    /// The folder for the file cannot be created.
    #[error("cannot create the folder {} for the progress file: {source}", path.display())]
    CreateDir { path: PathBuf, source: io::Error },
    /// The sidecar lock file cannot be opened or locked.
    #[error("cannot lock the progress file with {}: {source}", path.display())]
    Lock { path: PathBuf, source: io::Error },
    /// Someone held the lock for longer than a save ever takes. Nothing is lost: the
    /// session keeps its changes and the next save tries again.
    #[error(
        "{} is held by {holder} (waited {:.1} s); your progress is kept in this session \
         and saved again at the next change",
        path.display(),
        waited.as_secs_f64()
    )]
    LockBusy {
        path: PathBuf,
        waited: Duration,
        holder: String,
    },
    /// A command that only reads found a file the tutor would keep aside; it was left
    /// as it is.
    #[error(
        "the progress file {} cannot be used: {reason}; it was left untouched \
         (the tutor keeps such a file aside and starts a new one)",
        path.display()
    )]
    Unusable { path: PathBuf, reason: String },
    /// The new file cannot be written or put in place; the old one is untouched.
    #[error("cannot write the progress file {}: {source}", path.display())]
    Write { path: PathBuf, source: io::Error },
    /// An unreadable file could not be renamed aside, so it was left as it is and
    /// nothing was written over it.
    #[error(
        "cannot move the unreadable progress file {} aside to {}: {source}; it was left untouched",
        path.display(),
        to.display()
    )]
    KeepAside {
        path: PathBuf,
        to: PathBuf,
        source: io::Error,
    },
    /// The progress could not be turned into TOML.
    #[error("cannot encode the progress as TOML: {0}")]
    Encode(String),
}

/// A progress file that could not be used and was renamed aside, unchanged. The
/// tutor goes on with a new file; the student may want to tell a teacher.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Warning {
    /// Not TOML, wrong types, cut short, or no usable `format_version`.
    Unreadable {
        file: PathBuf,
        kept: PathBuf,
        reason: String,
    },
    /// Written by a newer gimbal, in a format this build does not know.
    Newer {
        file: PathBuf,
        kept: PathBuf,
        found: i64,
    },
    /// Larger than [`MAX_PROGRESS_BYTES`](super::MAX_PROGRESS_BYTES): not read at all.
    TooLarge {
        file: PathBuf,
        kept: PathBuf,
        cap: u64,
    },
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Unreadable { file, kept, reason } => write!(
                f,
                "Your progress file {} could not be read: {reason}. It was kept unchanged as {}, \
                 and gimbal starts a new progress file.",
                file.display(),
                kept.display()
            ),
            Self::Newer { file, kept, found } => write!(
                f,
                "Your progress file {} was written by a newer gimbal (format version {found}; \
                 this one reads up to {FORMAT_VERSION}). It was kept unchanged as {}, and gimbal \
                 starts a new progress file; a newer gimbal can still read the old one.",
                file.display(),
                kept.display()
            ),
            Self::TooLarge { file, kept, cap } => write!(
                f,
                "Your progress file {} is larger than {cap} bytes, the most gimbal reads. It \
                 was kept unchanged as {}, and gimbal starts a new progress file.",
                file.display(),
                kept.display()
            ),
        }
    }
}
