//! The lab as the instructor's dashboard shows it: the rows of the students connected
//! now, where each is, their recent graded attempts and who is stuck; and the attempts a
//! tutor grades, as it passes them on to the server. Plain data: the
//! server's hub (`serve::hub`) keeps it from the events the student sessions publish, and
//! the dashboard (`tui::desk`) draws a copy.

use std::collections::HashMap;
use std::net::SocketAddr;
use std::time::{Duration, Instant};

use crate::progress::Attempt;
use crate::text::Said;

/// Wrong tries on one exercise, within [`STUCK_WINDOW`], that make a student stuck.
pub const STUCK_TRIES: usize = 3;

/// How far back wrong tries count.
pub const STUCK_WINDOW: Duration = Duration::from_secs(10 * 60);

/// Where a student is: the indices of the lesson (in the server's courses) and of the
/// step (the dashboard shows their titles in the instructor's language).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Place {
    /// The course's index.
    pub course: usize,
    /// The step's index in the lesson.
    pub step: usize,
}

/// One graded attempt.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Try {
    /// The exercise, as `lesson-id/exercise-id` (what wrong tries are counted by).
    pub exercise: String,
    /// Where it was answered.
    pub place: Place,
    /// Right or wrong.
    pub correct: bool,
    /// What the student typed.
    pub typed: String,
    /// What the tutor said of a wrong answer, in words: the built-in diagnosis's text,
    /// or the first words of the lesson's feedback rule's message, if one fired.
    pub said: Option<Said>,
    /// When.
    pub at: Instant,
}

/// A student stuck on an exercise.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Stuck {
    /// The wrong tries within the window since the last right one.
    pub wrong: usize,
    /// The last of them.
    pub last: Try,
}

/// One open student session, as the dashboard lists it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Row {
    /// The session's number.
    pub seat: u64,
    /// The student's id.
    pub id: String,
    /// The student's name, when the roster gives one.
    pub name: Option<String>,
    /// Where from.
    pub peer: SocketAddr,
    /// Since when.
    pub since: Instant,
    /// Where in the lessons.
    pub place: Option<Place>,
    /// Stuck, if so.
    pub stuck: Option<Stuck>,
}

/// The state, copied for drawing.
#[derive(Debug, Clone, Default)]
pub struct Board {
    /// The open sessions, in the order they began.
    pub rows: Vec<Row>,
    /// The recent attempts of each student with a row, newest last.
    pub tries: HashMap<String, Vec<Try>>,
    /// When a stuck mark runs out of wrong tries in the window (the board changes then
    /// without an event).
    pub expires: Option<Instant>,
}

/// A graded attempt as the tutor recorded it, kept for an adapter that passes attempts
/// on (the lab server's dashboard): where it was answered, and the attempt as logged.
#[derive(Debug, Clone)]
pub struct Graded {
    /// The course's index in `App::courses`.
    pub course: usize,
    /// The step's index in the lesson.
    pub step: usize,
    /// The exercise's id.
    pub exercise: String,
    /// The attempt, as the progress log keeps it.
    pub attempt: Attempt,
}
