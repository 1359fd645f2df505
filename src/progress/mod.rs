//! Per-student progress, kept on disk so that no kill and no second session loses it.
//!
//! The layer is split in two:
//! - [`Progress`] is pure data with pure methods (record an attempt, a hint, a reveal,
//!   a position, a finished step, a reset). It knows nothing about files.
//! - [`Store`] owns the file. Every change made through it is applied to the view at
//!   once and also kept in a log of this session's unsaved changes; [`Store::save`]
//!   persists them. The app calls `save` after every change.
//!
//! # The file
//! A small TOML file at the path given by [`resolve_path`]: `--progress FILE`, else
//! `GIMBAL_PROGRESS`, else the platform data directory
//! (`~/.local/share/gimbal/progress.toml` on Linux). Times are UNIX seconds (UTC). It
//! starts with `format_version` and ends with a fixed last line, so that a file cut
//! short is noticed:
//!
//! ```toml
//! # gimbal progress: ...
//! format_version = 1
//! last_lesson = "quaternions"
//!
//! [lessons.quaternions]
//! step = 3
//! started = 1767225600
//! steps_done = ["hamilton", "intro"]
//!
//! [lessons.quaternions.exercises.q1]
//! attempts = 3
//! hints = 1
//! solved = true
//! revealed = false
//! first_attempt = 1767225660
//! last_attempt = 1767225900
//! # end of gimbal progress
//! ```
//!
//! # Rules
//! - **Atomic writes**: a save writes a temporary file beside the target, fsyncs it,
//!   renames it over the target and fsyncs the directory. A kill at any moment leaves
//!   the old file or the new one, never a torn one.
//! - **Merge by replay**: a save takes an exclusive lock on the sidecar file
//!   `<file>.lock`, re-reads the file, replays this session's unsaved changes on top
//!   of what it read, writes the result and adopts it as the new view. So attempts and
//!   hints of two sessions add up exactly, steps done are the union, solved and
//!   revealed are or-ed, first times are the earliest and last times the latest, and
//!   the position and last lesson are those of the session that saved last. A reset
//!   clears what is on disk when it is saved, including what another session had
//!   saved before; changes saved after it survive.
//! - **Never overwrite what cannot be read**: a file that is not valid TOML, has wrong
//!   types, is cut short, or has a `format_version` newer than [`FORMAT_VERSION`] is
//!   renamed aside (`<file>.corrupt-<unix seconds>` or `<file>.newer-<unix seconds>`),
//!   a [`Warning`] naming it is returned, and the session goes on from fresh progress
//!   (on open) or from its own last known state (on save).
//! - **Missing is fresh**: a missing file or directory is empty progress; the
//!   directory is created by the first save.
//! - **Only the student's own files**: the directory gimbal creates is private (0700),
//!   a new progress or lock file is 0600, a save keeps the mode the file had (a
//!   student's `chmod 400` stays), the lock file is opened without following a link,
//!   and a progress or lock file that belongs to another user is refused, naming the
//!   owner. The temporary of a save has an unpredictable name, created exclusively.
//! - **Bounded**: only a regular file is read (a FIFO or a device at the path is an
//!   error, not a hang), and at most [`MAX_PROGRESS_BYTES`]; a larger file is kept aside
//!   by a session and reported untouched by [`read`] (`gimbal list`).
//! - **A busy lock loses nothing**: a session still opens a usable file (reading needs
//!   no lock: saves replace the file in one rename), keeps its changes and tries again
//!   at the next save; after one busy save the next ones wait only briefly.
//! - **One copy before a reset**: [`back_up`] copies the file to `<file>.bak` (0600,
//!   replacing the last copy) for `gimbal reset` to call before it forgets anything.
//! - **Errors are values**: an unreadable or unwritable location is an [`Error`];
//!   nothing in this layer panics on any file content.

mod aside;
mod atomic;
mod backup;
mod change;
mod clock;
mod codec;
mod error;
mod journal;
mod load;
mod lock;
mod model;
mod owner;
mod path;
mod read_many;
mod store;
mod summary;

pub use atomic::replace as replace_file;
pub use backup::back_up;
pub use clock::{Timestamp, now, rfc3339};
pub use error::{Error, Warning};
pub use load::{MAX_PROGRESS_BYTES, read};
pub use model::{
    Attempt, ExerciseRecord, ExerciseStatus, FORMAT_VERSION, LessonRecord, LessonStatus,
    MAX_LOGGED, MAX_TYPED_CHARS, Progress, Score,
};
pub use path::{ENV_VAR, default_path, locate, resolve_path};
pub use read_many::read_many;
pub use store::Store;
pub use summary::{
    LessonOutline, LessonSummary, ResumeStep, ScoreCount, StepCount, Summary, summarize,
};
