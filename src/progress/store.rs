//! The progress of one session, bound to its file: record events, then save.

use std::fs;
use std::io;
use std::path::{Path, PathBuf};
use std::time::Duration;

use super::atomic;
use super::change::Change;
use super::clock::Timestamp;
use super::codec::encode;
use super::error::{Error, Warning};
use super::journal;
use super::load::{IfUnusable, load};
use super::lock;
use super::model::Attempt;
use super::model::Progress;
use super::path::parent_dir;

/// One session's progress and the file it is kept in.
///
/// Recording methods change the in-memory [`progress`](Store::progress) at once and
/// log the event; [`save`](Store::save) persists the log. The app calls `save` after
/// every change, so a kill loses at most the event being recorded. If a save fails
/// the log is kept and the next save writes it, so nothing is counted twice and
/// nothing is dropped while the process lives.
#[derive(Debug)]
pub struct Store {
    path: PathBuf,
    /// The file's progress as this session last read or wrote it.
    synced: Progress,
    /// `synced` with `pending` applied: what the student sees.
    view: Progress,
    /// Events recorded since the last successful save, in order.
    pending: Vec<Change>,
    /// Warnings from a save that then failed, handed out by the next save.
    unreported: Vec<Warning>,
    /// Whether the last save found the lock busy: the next one then waits only
    /// [`lock::RETRY_TIMEOUT`], so that a lock held for long does not freeze every key.
    lock_was_busy: bool,
}

impl Store {
    /// Opens the progress kept at `path`.
    ///
    /// A missing file or directory gives empty progress and creates nothing (the
    /// first save creates the directory). An unusable file is renamed aside and
    /// reported in the [`Warning`]; the store then starts empty. A lock that another
    /// process holds does not delay the start of a session on a usable file. Errors are
    /// I/O failures and files that are not the student's: a file that exists but
    /// cannot be read or locked, or cannot be renamed aside.
    pub fn open(path: impl Into<PathBuf>) -> Result<(Self, Option<Warning>), Error> {
        let path = path.into();
        let empty = Progress::default();
        let (synced, warning) = match fs::symlink_metadata(&path) {
            Err(e) if e.kind() == io::ErrorKind::NotFound => (empty, None),
            Err(source) => {
                return Err(Error::Read {
                    path,
                    source: source.into(),
                });
            }
            Ok(_) => read_at_open(&path)?,
        };
        let mut store = Self {
            path,
            view: synced.clone(),
            synced,
            pending: Vec::new(),
            unreported: Vec::new(),
            lock_was_busy: false,
        };
        // An earlier session's journal (its lock was busy at exit) goes into the file now,
        // so the student sees that work; with the lock still busy, waiting only briefly,
        // the next save does it.
        if !journal::pending(&store.path).0.is_empty() {
            store.lock_was_busy = true;
            let _ = store.save();
        }
        Ok((store, warning))
    }

    /// The file this store reads and writes.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The current progress: the file as of the last open or save, plus this
    /// session's events since.
    pub fn progress(&self) -> &Progress {
        &self.view
    }

    /// Whether every recorded event has been saved.
    pub fn is_saved(&self) -> bool {
        self.pending.is_empty()
    }

    /// Records a graded attempt (see [`Progress::record_attempt`]).
    pub fn record_attempt(&mut self, lesson: &str, exercise: &str, correct: bool, now: Timestamp) {
        self.record(Change::Attempt {
            lesson: lesson.into(),
            exercise: exercise.into(),
            correct,
            at: now,
            logged: None,
        });
    }

    /// Records a graded attempt with what was typed and said (see [`Progress::record_logged`]).
    pub fn record_logged(&mut self, lesson: &str, exercise: &str, correct: bool, attempt: Attempt) {
        self.record(Change::Attempt {
            lesson: lesson.into(),
            exercise: exercise.into(),
            correct,
            at: attempt.at,
            logged: Some(attempt),
        });
    }

    /// Records a hint shown (see [`Progress::record_hint`]).
    pub fn record_hint(&mut self, lesson: &str, exercise: &str, now: Timestamp) {
        self.record(Change::Hint {
            lesson: lesson.into(),
            exercise: exercise.into(),
            at: now,
        });
    }

    /// Records a fresh variant of an exercise's data (see [`Progress::new_variant`]).
    pub fn new_variant(&mut self, lesson: &str, exercise: &str, now: Timestamp) {
        self.record(Change::NewVariant {
            lesson: lesson.into(),
            exercise: exercise.into(),
            at: now,
        });
    }

    /// Records the student's name (from the lab's roster), when it is not the one kept.
    pub fn set_name(&mut self, name: &str) {
        if self.view.name.as_deref() != Some(name) {
            self.record(Change::Name { name: name.into() });
        }
    }

    /// Records a switch of language on the map.
    pub fn set_lang(&mut self, lang: &str) {
        self.record(Change::Lang { lang: lang.into() });
    }

    /// Names the file's student, if it has none yet.
    pub fn set_student(&mut self, id: &str) {
        if self.view.student.is_none() {
            self.record(Change::Student { id: id.into() });
        }
    }

    /// Records a solution shown, of the variant the record is on (see
    /// [`Progress::record_reveal`]).
    pub fn record_reveal(&mut self, lesson: &str, exercise: &str, now: Timestamp) {
        self.record(Change::Reveal {
            lesson: lesson.into(),
            exercise: exercise.into(),
            at: now,
            variant: None,
            completes: false,
        });
    }

    /// Records the solution of variant `variant` shown; `completes` when the exercise has
    /// no fresh numbers to offer (see [`Progress::record_solution_shown`]).
    pub fn record_solution_shown(
        &mut self,
        lesson: &str,
        exercise: &str,
        now: Timestamp,
        variant: u32,
        completes: bool,
    ) {
        self.record(Change::Reveal {
            lesson: lesson.into(),
            exercise: exercise.into(),
            at: now,
            variant: Some(variant),
            completes,
        });
    }

    /// Records where the student is (see [`Progress::set_position`]).
    pub fn set_position(&mut self, lesson: &str, step: u32, now: Timestamp) {
        self.record(Change::Position {
            lesson: lesson.into(),
            step,
            at: now,
        });
    }

    /// Records a step done (see [`Progress::mark_step_done`]).
    pub fn mark_step_done(&mut self, lesson: &str, step: &str, now: Timestamp) {
        self.record(Change::StepDone {
            lesson: lesson.into(),
            step: step.into(),
            at: now,
        });
    }

    /// Records the end of a lesson reached (see [`Progress::finish_lesson`]).
    pub fn finish_lesson(&mut self, lesson: &str, now: Timestamp) {
        self.record(Change::Finish {
            lesson: lesson.into(),
            at: now,
        });
    }

    /// Forgets a lesson (see [`Progress::reset_lesson`]). Once saved, this also
    /// clears what other sessions had saved for it before.
    pub fn reset_lesson(&mut self, lesson: &str) {
        self.record(Change::ResetLesson {
            lesson: lesson.into(),
        });
    }

    /// Forgets everything (see [`Progress::reset_all`]), with the same reach as
    /// [`reset_lesson`](Store::reset_lesson).
    pub fn reset_all(&mut self) {
        self.record(Change::ResetAll);
    }

    /// Writes this session's events to the file, merged with what other sessions
    /// saved meanwhile, and adopts the result as the current progress.
    ///
    /// Creates the directory if needed (0700), then under the lock: re-reads the file (a
    /// missing or unusable one is replaced by this session's last known state, an
    /// unusable one being renamed aside first), replays this session's unsaved
    /// events on it in order, and replaces the file atomically. With nothing to save
    /// it still does all this, so the view picks up what other sessions saved.
    /// Returns the warnings about files kept aside, usually none.
    ///
    /// On error the file is as before and the events stay unsaved, to be written by
    /// the next save.
    pub fn save(&mut self) -> Result<Vec<Warning>, Error> {
        let dir = parent_dir(&self.path);
        create_private_dir(dir).map_err(|source| Error::CreateDir {
            path: dir.to_path_buf(),
            source,
        })?;
        let wait = if self.lock_was_busy {
            lock::RETRY_TIMEOUT
        } else {
            lock::TIMEOUT
        };
        let locked = lock::acquire(&self.path, wait);
        self.lock_was_busy = matches!(locked, Err(Error::LockBusy { .. }));
        let _lock = locked?;
        atomic::clear_orphans(&self.path);
        let (mut merged, warning) = load(&self.path, &self.synced, IfUnusable::KeepAside)?;
        self.unreported.extend(warning);
        // What earlier sessions could not save (their lock was busy at exit) goes first.
        let (journals, _unreadable) = journal::pending(&self.path);
        for (_, events) in &journals {
            for change in events {
                change.apply_to(&mut merged);
            }
        }
        for change in &self.pending {
            change.apply_to(&mut merged);
        }
        let text = encode(&merged)?;
        atomic::replace(&self.path, text.as_bytes()).map_err(|source| Error::Write {
            path: self.path.clone(),
            source,
        })?;
        for (path, _) in &journals {
            let _ = fs::remove_file(path);
        }
        self.pending.clear();
        self.synced = merged.clone();
        self.view = merged;
        Ok(std::mem::take(&mut self.unreported))
    }

    /// Saves, or — when the lock is busy — keeps the unsaved events in a journal beside
    /// the file, for the next save (of any session) to replay. For a session that ends:
    /// `Ok(Some(journal))` says where they are. Other errors are as for [`Store::save`].
    pub fn save_or_journal(&mut self) -> Result<Option<PathBuf>, Error> {
        match self.save() {
            Ok(_) => Ok(None),
            Err(Error::LockBusy { .. }) if !self.pending.is_empty() => {
                let journal =
                    journal::write(&self.path, &self.pending).map_err(|source| Error::Write {
                        path: self.path.clone(),
                        source,
                    })?;
                self.pending.clear();
                Ok(Some(journal))
            }
            Err(e) => Err(e),
        }
    }

    fn record(&mut self, change: Change) {
        change.apply_to(&mut self.view);
        self.pending.push(change);
    }
}

/// The file's progress for [`Store::open`]. With the lock free (the usual case) it is
/// read under the lock, after clearing the temporaries of killed saves. With the lock
/// busy a usable file is read without it (a save replaces the file in one rename, so
/// no reader sees half of one); only an unusable file, which must be renamed aside
/// under the lock, waits for it.
fn read_at_open(path: &Path) -> Result<(Progress, Option<Warning>), Error> {
    let empty = Progress::default();
    match lock::acquire(path, Duration::ZERO) {
        Ok(_lock) => {
            atomic::clear_orphans(path);
            load(path, &empty, IfUnusable::KeepAside)
        }
        Err(Error::LockBusy { .. }) => match load(path, &empty, IfUnusable::Refuse) {
            Err(Error::Unusable { .. }) => {
                let _lock = lock::acquire(path, lock::TIMEOUT)?;
                load(path, &empty, IfUnusable::KeepAside)
            }
            read => read,
        },
        Err(e) => Err(e),
    }
}

/// Creates `dir` and its missing parents readable by their owner only (0700); a folder
/// that exists keeps its mode.
fn create_private_dir(dir: &Path) -> io::Result<()> {
    let mut builder = fs::DirBuilder::new();
    builder.recursive(true);
    #[cfg(unix)]
    std::os::unix::fs::DirBuilderExt::mode(&mut builder, 0o700);
    builder.create(dir)
}
