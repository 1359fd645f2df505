//! The progress data itself, pure: what the file holds and how each event changes it.
//!
//! Every method here is one event of the tutor. The same methods replay a session's
//! unsaved events on top of the file when two sessions share it, so each rule below
//! is also a merge rule (see the module documentation of `progress`).

use std::collections::{BTreeMap, BTreeSet};
use std::fmt;

use serde::{Deserialize, Serialize};

use super::clock::Timestamp;
use crate::check::Status;

/// The newest `format_version` this build reads and the one it writes. A file with a
/// higher one is kept aside, never overwritten.
pub const FORMAT_VERSION: u32 = 2;

/// All progress of one student: one record per lesson id, and the lesson to resume.
/// (The file adds `format_version`; reading it is the codec's business.)
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize)]
pub struct Progress {
    /// The student this file belongs to (format 2): set by the first session, then fixed,
    /// so that every session of the file draws the same exercise data.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub student: Option<String>,
    /// The student's name, where it is known (the lab's roster): the latest one given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The lesson whose position was set last: where "resume" goes.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub last_lesson: Option<String>,
    /// The language the student switched the tutor to on the map (`en`, `ko`), if they
    /// did: it wins over the locale in the next session. Two sessions: the later switch.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lang: Option<String>,
    /// Per lesson id. A lesson without a record has not been started.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub lessons: BTreeMap<String, LessonRecord>,
}

/// One lesson's progress. Created by the first event in the lesson.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LessonRecord {
    /// Index of the step to resume at.
    #[serde(default)]
    pub step: u32,
    /// Time of the earliest event in the lesson.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub started: Option<Timestamp>,
    /// Time the lesson was first finished; `None` while it is not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub finished: Option<Timestamp>,
    /// Ids of the steps done.
    #[serde(default, skip_serializing_if = "BTreeSet::is_empty")]
    pub steps_done: BTreeSet<String>,
    /// Per exercise id.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub exercises: BTreeMap<String, ExerciseRecord>,
}

/// One exercise's record.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExerciseRecord {
    /// Graded attempts, right or wrong. Input that could not be graded (a syntax
    /// error, say) is not an attempt: the app does not record it.
    #[serde(default)]
    pub attempts: u32,
    /// Hints shown.
    #[serde(default)]
    pub hints: u32,
    /// Some graded attempt was right on numbers whose solution was not shown: solved on
    /// the student's own (what counts; files written before kept any right attempt here).
    #[serde(default)]
    pub solved: bool,
    /// The solution was shown (of some variant).
    #[serde(default)]
    pub revealed: bool,
    /// The variant whose solution was shown last (format 2; absent in files written before
    /// it was kept: the solution then counts as shown for the variant the record is on,
    /// until a fresh variant is asked for).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub revealed_variant: Option<u32>,
    /// When the solution of `revealed_variant` was first shown (format 2): a right
    /// attempt before it, replayed from another session, still solves.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub revealed_at: Option<Timestamp>,
    /// Solved after its solution was shown: an exercise without data of its own has no
    /// fresh numbers to offer, so showing its solution completes it this way (format 2).
    #[serde(default, skip_serializing_if = "is_false")]
    pub solved_after_solution: bool,
    /// Time of the earliest graded attempt.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub first_attempt: Option<Timestamp>,
    /// Time of the latest graded attempt.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub last_attempt: Option<Timestamp>,
    /// The variant of the exercise's data the student works on (format 2): 0 at first,
    /// one more for each fresh variant asked for (two sessions asking give two).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub variant: u32,
    /// The latest graded attempts, oldest first (format 2; at most [`MAX_LOGGED`]): what
    /// was typed and what the checker said, so an instructor can see a class's mistakes.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub log: Vec<Attempt>,
}

/// Graded attempts kept per exercise; older ones are dropped (the counts stay exact).
pub const MAX_LOGGED: usize = 50;

/// The most characters of a typed answer kept in the log.
pub const MAX_TYPED_CHARS: usize = 256;

/// One graded attempt, as logged.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Attempt {
    pub at: Timestamp,
    /// What was typed (cut at [`MAX_TYPED_CHARS`] characters).
    pub typed: String,
    /// Right or wrong (`"correct"` or `"incorrect"` in the file).
    pub verdict: Status,
    /// The built-in diagnosis's code, when one fired.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub diagnosis: Option<String>,
    /// The index (from 1) of the lesson's feedback rule that fired, when one did.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rule: Option<u32>,
    /// That rule's name: its `id`, else the first words of its message (what reports show,
    /// since a number says nothing and moves when rules are added).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rule_name: Option<String>,
    /// Hints shown before this attempt.
    #[serde(default)]
    pub hints: u32,
    /// The variant of the exercise's data it answered.
    #[serde(default)]
    pub variant: u32,
}

impl Attempt {
    /// What was said about the attempt, as reports name it: the diagnosis's code, else the
    /// feedback rule's name (a log written before rules had names: `rule N`).
    pub fn mistake(&self) -> Option<String> {
        self.diagnosis
            .clone()
            .or_else(|| self.rule_name.clone())
            .or_else(|| self.rule.map(|r| format!("rule {r}")))
    }
}

fn is_zero(n: &u32) -> bool {
    *n == 0
}

fn is_false(b: &bool) -> bool {
    !*b
}

/// Where an exercise stands: what the map, `gimbal list` and `gimbal class` tell apart.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExerciseStatus {
    /// Not solved (yet): no record, or only wrong tries, or right ones after the solution
    /// of those numbers was shown.
    Open,
    /// Solved on numbers whose solution was not shown.
    Solved,
    /// Its solution was shown and it has no fresh numbers to offer (no `given`).
    SolvedAfterSolution,
}

/// Where a student stands in a lesson, as `gimbal list` shows it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LessonStatus {
    /// No record: nothing happened in the lesson (or it was reset).
    NotStarted,
    /// A record without a finish time.
    InProgress,
    /// The lesson was finished at least once.
    Done,
}

impl fmt::Display for LessonStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(match self {
            Self::NotStarted => "not started",
            Self::InProgress => "in progress",
            Self::Done => "done",
        })
    }
}

/// Solved exercises out of the lesson's total.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Score {
    /// Exercises solved, at most `total`.
    pub solved: u32,
    /// Exercises in the lesson, as its definition says.
    pub total: u32,
}

impl Score {
    /// `solved / total` in `0..=1`; `None` for a lesson without exercises.
    pub fn fraction(self) -> Option<f64> {
        (self.total > 0).then(|| f64::from(self.solved) / f64::from(self.total))
    }
}

impl fmt::Display for Score {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(&format!("{}/{}", self.solved, self.total))
    }
}

impl Progress {
    /// The record of `lesson`, if it was started.
    pub fn lesson(&self, lesson: &str) -> Option<&LessonRecord> {
        self.lessons.get(lesson)
    }

    /// The record of one exercise, if it was touched.
    pub fn exercise(&self, lesson: &str, exercise: &str) -> Option<&ExerciseRecord> {
        self.lesson(lesson)?.exercises.get(exercise)
    }

    /// The variant of `exercise`'s data the student is on (0 when never asked for another).
    pub fn variant(&self, lesson: &str, exercise: &str) -> u32 {
        self.exercise(lesson, exercise).map_or(0, |r| r.variant)
    }

    /// A fresh variant of an exercise's data: the next one (the solved state stays). A
    /// solution shown before it was kept which variant stays shown for the old one.
    pub fn new_variant(&mut self, lesson: &str, exercise: &str, now: Timestamp) {
        let record = self.exercise_mut(lesson, exercise, now);
        if record.revealed && record.revealed_variant.is_none() {
            record.revealed_variant = Some(record.variant);
        }
        record.variant = record.variant.saturating_add(1);
    }

    /// The student's name as the roster gives it (a corrected name replaces the old).
    pub fn set_name(&mut self, name: &str) {
        self.name = Some(name.to_string());
    }

    /// The language switched to on the map (the later switch wins).
    pub fn set_lang(&mut self, lang: &str) {
        self.lang = Some(lang.to_string());
    }

    /// The file's student: the first one set stays (a second session's id does not
    /// replace it).
    pub fn set_student(&mut self, id: &str) {
        if self.student.is_none() {
            self.student = Some(id.to_string());
        }
    }

    /// The step index to resume `lesson` at: 0 for a lesson not started.
    pub fn resume_step(&self, lesson: &str) -> u32 {
        self.lesson(lesson).map_or(0, |record| record.step)
    }

    /// Not started without a record; done when every one of the lesson's `steps` (ids)
    /// is done (a finish time alone, or entries for steps the lesson no longer has, do not
    /// make it done); in progress otherwise. `gimbal list`, `class` and the map all ask here.
    pub fn status(&self, lesson: &str, steps: &[&str]) -> LessonStatus {
        match self.lesson(lesson) {
            None => LessonStatus::NotStarted,
            Some(r) if !steps.is_empty() && steps.iter().all(|s| r.steps_done.contains(*s)) => {
                LessonStatus::Done
            }
            Some(_) => LessonStatus::InProgress,
        }
    }

    /// A graded attempt: counts one attempt; a right one also marks the exercise
    /// solved (for good). The first attempt time is the earliest seen, the last the
    /// latest.
    pub fn record_attempt(&mut self, lesson: &str, exercise: &str, correct: bool, now: Timestamp) {
        self.record_logged(lesson, exercise, correct, now, None);
    }

    /// A graded attempt with what was typed and said (see [`Attempt`]): counted as
    /// [`Progress::record_attempt`] counts it, and logged, keeping the latest [`MAX_LOGGED`].
    pub fn record_logged(
        &mut self,
        lesson: &str,
        exercise: &str,
        correct: bool,
        now: Timestamp,
        attempt: Option<&Attempt>,
    ) {
        let record = self.exercise_mut(lesson, exercise, now);
        // Right on numbers whose solution was shown is a right answer, not a solve.
        let variant = attempt.map_or(record.variant, |a| a.variant);
        let counts = correct && !record.solution_shown_before(variant, now);
        if let Some(a) = attempt {
            let mut a = a.clone();
            a.typed = a.typed.chars().take(MAX_TYPED_CHARS).collect();
            record.log.push(a);
            let extra = record.log.len().saturating_sub(MAX_LOGGED);
            record.log.drain(..extra);
        }
        record.attempts = record.attempts.saturating_add(1);
        record.solved |= counts;
        record.first_attempt = Some(record.first_attempt.map_or(now, |t| t.min(now)));
        record.last_attempt = Some(record.last_attempt.map_or(now, |t| t.max(now)));
    }

    /// A hint shown: counts one hint.
    pub fn record_hint(&mut self, lesson: &str, exercise: &str, now: Timestamp) {
        let record = self.exercise_mut(lesson, exercise, now);
        record.hints = record.hints.saturating_add(1);
    }

    /// The solution shown, of the variant the record is on: marks the exercise revealed
    /// (for good).
    pub fn record_reveal(&mut self, lesson: &str, exercise: &str, now: Timestamp) {
        let variant = self.variant(lesson, exercise);
        self.record_solution_shown(lesson, exercise, now, variant, false);
    }

    /// The solution of variant `variant` shown: the exercise is revealed (for good), and
    /// right answers to those numbers do not solve it. With `completes` (an exercise that
    /// cannot offer fresh numbers) it is solved after the solution.
    pub fn record_solution_shown(
        &mut self,
        lesson: &str,
        exercise: &str,
        now: Timestamp,
        variant: u32,
        completes: bool,
    ) {
        let record = self.exercise_mut(lesson, exercise, now);
        record.revealed = true;
        match record.revealed_variant {
            Some(v) if v > variant => {}
            Some(v) if v == variant => {
                record.revealed_at = Some(record.revealed_at.map_or(now, |t| t.min(now)));
            }
            _ => {
                record.revealed_variant = Some(variant);
                record.revealed_at = Some(now);
            }
        }
        record.solved_after_solution |= completes;
    }

    /// The student is at step index `step` of `lesson`: that is where the lesson
    /// resumes, and `lesson` becomes the last lesson.
    pub fn set_position(&mut self, lesson: &str, step: u32, now: Timestamp) {
        self.lesson_mut(lesson, now).step = step;
        self.last_lesson = Some(lesson.to_owned());
    }

    /// Step `step` (its id) of `lesson` is done. Done steps stay done.
    pub fn mark_step_done(&mut self, lesson: &str, step: &str, now: Timestamp) {
        self.lesson_mut(lesson, now)
            .steps_done
            .insert(step.to_owned());
    }

    /// The student reached the end of `lesson`. The finish time kept is the earliest.
    pub fn finish_lesson(&mut self, lesson: &str, now: Timestamp) {
        let record = self.lesson_mut(lesson, now);
        record.finished = Some(record.finished.map_or(now, |t| t.min(now)));
    }

    /// Forgets everything about `lesson`: it is not started again. The last lesson
    /// is kept, so "resume" opens it at its first step.
    pub fn reset_lesson(&mut self, lesson: &str) {
        self.lessons.remove(lesson);
    }

    /// Forgets everything.
    pub fn reset_all(&mut self) {
        *self = Self::default();
    }

    /// The record of `lesson`, created at `now` if missing; `started` is the
    /// earliest time of any event in it.
    fn lesson_mut(&mut self, lesson: &str, now: Timestamp) -> &mut LessonRecord {
        let record = self.lessons.entry(lesson.to_owned()).or_default();
        record.started = Some(record.started.map_or(now, |t| t.min(now)));
        record
    }

    fn exercise_mut(
        &mut self,
        lesson: &str,
        exercise: &str,
        now: Timestamp,
    ) -> &mut ExerciseRecord {
        self.lesson_mut(lesson, now)
            .exercises
            .entry(exercise.to_owned())
            .or_default()
    }
}

impl ExerciseRecord {
    /// Solved on its own, solved after the solution, or open. A file written before the
    /// distinction keeps what it said: a right attempt there stays solved.
    pub fn status(&self) -> ExerciseStatus {
        if self.solved {
            ExerciseStatus::Solved
        } else if self.solved_after_solution {
            ExerciseStatus::SolvedAfterSolution
        } else {
            ExerciseStatus::Open
        }
    }

    /// Whether the solution of variant `variant` was shown.
    pub fn solution_shown_for(&self, variant: u32) -> bool {
        self.revealed && self.revealed_variant.unwrap_or(self.variant) == variant
    }

    /// Whether the solution of variant `variant` was shown at `at` or before (a file
    /// that does not say when: before anything).
    fn solution_shown_before(&self, variant: u32, at: Timestamp) -> bool {
        self.solution_shown_for(variant) && self.revealed_at.is_none_or(|t| t <= at)
    }

    /// Whether the student's tools (answer box, grid, scratchpad) must still refuse what
    /// the exercise asks to build: it is open and the solution of the numbers it is on was
    /// not shown.
    pub fn open_for_tools(&self) -> bool {
        self.status() == ExerciseStatus::Open && !self.solution_shown_for(self.variant)
    }
}

impl LessonRecord {
    /// Exercises solved out of `total_exercises` (the lesson definition's count).
    /// Exercise ids the definition no longer has cannot push it above the total.
    pub fn score(&self, total_exercises: u32) -> Score {
        let solved = count(self.exercises.values().filter(|e| e.solved));
        Score {
            solved: solved.min(total_exercises),
            total: total_exercises,
        }
    }

    /// Exercises whose solution was shown.
    pub fn revealed(&self) -> u32 {
        count(self.exercises.values().filter(|e| e.revealed))
    }

    /// Exercises solved after their solution was shown (not in the score).
    pub fn after_solution(&self) -> u32 {
        count(
            self.exercises
                .values()
                .filter(|e| e.status() == ExerciseStatus::SolvedAfterSolution),
        )
    }
}

fn count<T>(items: impl Iterator<Item = T>) -> u32 {
    u32::try_from(items.count()).unwrap_or(u32::MAX)
}

#[cfg(test)]
mod tests {

    #[test]
    fn a_logged_mistake_is_named_by_diagnosis_else_by_rule_name() {
        let a = Attempt {
            rule: Some(2),
            rule_name: Some("mirror".into()),
            ..Attempt::default()
        };
        assert_eq!(a.mistake().as_deref(), Some("mirror"));
        let old = Attempt {
            rule: Some(2),
            ..Attempt::default()
        };
        assert_eq!(
            old.mistake().as_deref(),
            Some("rule 2"),
            "a log from before names"
        );
        let diagnosed = Attempt {
            diagnosis: Some("transpose".into()),
            ..a
        };
        assert_eq!(diagnosed.mistake().as_deref(), Some("transpose"));
    }

    #[test]
    fn the_log_keeps_the_latest_attempts_and_cuts_long_text() {
        let mut p = Progress::default();
        for at in 0..(MAX_LOGGED as i64 + 7) {
            let a = Attempt {
                at,
                typed: "x".repeat(1000),
                verdict: Status::Incorrect,
                ..Attempt::default()
            };
            p.record_logged("l", "e", false, at, Some(&a));
        }
        let r = p.exercise("l", "e").unwrap();
        assert_eq!(r.log.len(), MAX_LOGGED);
        assert_eq!(r.log[0].at, 7, "the oldest went first");
        assert_eq!(r.log[0].typed.chars().count(), MAX_TYPED_CHARS);
        assert_eq!(r.attempts, MAX_LOGGED as u32 + 7, "the count stays exact");
    }
    use super::*;

    #[test]
    fn attempts_count_and_a_right_one_solves_for_good() {
        let mut p = Progress::default();
        p.record_attempt("l", "e", false, 20);
        p.record_attempt("l", "e", true, 10);
        p.record_attempt("l", "e", false, 30);
        let e = p.exercise("l", "e").cloned().unwrap_or_default();
        assert_eq!(e.attempts, 3);
        assert!(e.solved);
        assert_eq!((e.first_attempt, e.last_attempt), (Some(10), Some(30)));
        assert_eq!(p.lesson("l").and_then(|l| l.started), Some(10));
    }

    fn right(p: &mut Progress, at: Timestamp, variant: u32) {
        let a = Attempt {
            at,
            typed: "x".into(),
            verdict: Status::Correct,
            variant,
            ..Attempt::default()
        };
        p.record_logged("l", "e", true, at, Some(&a));
    }

    #[test]
    fn solved_counts_only_without_the_solution_of_those_numbers() {
        let mut p = Progress::default();
        p.record_solution_shown("l", "e", 10, 0, false);
        right(&mut p, 11, 0);
        let e = p.exercise("l", "e").cloned().unwrap_or_default();
        assert_eq!(e.status(), ExerciseStatus::Open, "the shown answer typed");
        assert!(
            !e.open_for_tools(),
            "the scratchpad is free while it is shown"
        );
        // Fresh numbers: open again, for the tools too, until solved.
        p.new_variant("l", "e", 12);
        let e = p.exercise("l", "e").cloned().unwrap_or_default();
        assert!(!e.solution_shown_for(1) && e.open_for_tools());
        right(&mut p, 13, 1);
        let e = p.exercise("l", "e").cloned().unwrap_or_default();
        assert_eq!(e.status(), ExerciseStatus::Solved);
        assert_eq!(
            e.log.iter().map(|a| a.variant).collect::<Vec<_>>(),
            [0, 1],
            "the log keeps both"
        );
        // A right attempt made before the solution was shown (replayed after it from
        // another session) still solves.
        let mut q = Progress::default();
        q.record_solution_shown("l", "e", 20, 0, false);
        right(&mut q, 15, 0);
        assert_eq!(
            q.exercise("l", "e").map(ExerciseRecord::status),
            Some(ExerciseStatus::Solved)
        );
    }

    #[test]
    fn an_exercise_without_fresh_numbers_is_solved_after_the_solution() {
        let mut p = Progress::default();
        p.record_solution_shown("l", "e", 10, 0, true);
        let e = p.exercise("l", "e").cloned().unwrap_or_default();
        assert_eq!(e.status(), ExerciseStatus::SolvedAfterSolution);
        assert!(!e.open_for_tools());
        let r = p.lesson("l").cloned().unwrap_or_default();
        assert_eq!((r.score(1).solved, r.after_solution()), (0, 1));
    }

    #[test]
    fn a_file_written_before_keeps_its_statuses() {
        // Solved and revealed, without saying which variant was shown: solved it stays.
        let old = ExerciseRecord {
            attempts: 4,
            solved: true,
            revealed: true,
            ..ExerciseRecord::default()
        };
        assert_eq!(old.status(), ExerciseStatus::Solved);
        // Revealed, not solved: the solution counts as shown for the numbers it is on, and
        // a fresh variant frees them.
        let mut p = Progress::default();
        p.lessons.entry("l".into()).or_default().exercises.insert(
            "e".into(),
            ExerciseRecord {
                revealed: true,
                ..ExerciseRecord::default()
            },
        );
        right(&mut p, 5, 0);
        assert_eq!(
            p.exercise("l", "e").map(ExerciseRecord::status),
            Some(ExerciseStatus::Open)
        );
        p.new_variant("l", "e", 6);
        right(&mut p, 7, 1);
        assert_eq!(
            p.exercise("l", "e").map(ExerciseRecord::status),
            Some(ExerciseStatus::Solved)
        );
    }

    #[test]
    fn hints_and_reveals_are_not_attempts() {
        let mut p = Progress::default();
        p.record_hint("l", "e", 1);
        p.record_hint("l", "e", 2);
        p.record_reveal("l", "e", 3);
        let e = p.exercise("l", "e").cloned().unwrap_or_default();
        assert_eq!(
            (e.attempts, e.hints, e.revealed, e.solved),
            (0, 2, true, false)
        );
        assert_eq!(e.first_attempt, None);
    }

    #[test]
    fn status_follows_the_record() {
        let steps = ["a", "b"];
        let mut p = Progress::default();
        assert_eq!(p.status("l", &steps), LessonStatus::NotStarted);
        p.set_position("l", 2, 5);
        assert_eq!(p.status("l", &steps), LessonStatus::InProgress);
        assert_eq!(p.resume_step("l"), 2);
        assert_eq!(p.last_lesson.as_deref(), Some("l"));
        p.finish_lesson("l", 9);
        p.finish_lesson("l", 12);
        assert_eq!(
            p.status("l", &steps),
            LessonStatus::InProgress,
            "a finish time alone"
        );
        assert_eq!(p.lesson("l").and_then(|l| l.finished), Some(9));
        p.mark_step_done("l", "a", 13);
        p.mark_step_done("l", "b", 14);
        assert_eq!(p.status("l", &steps), LessonStatus::Done);
        p.reset_lesson("l");
        assert_eq!(p.status("l", &steps), LessonStatus::NotStarted);
        assert_eq!(p.resume_step("l"), 0);
    }

    #[test]
    fn score_counts_solved_and_is_capped_by_the_total() {
        let mut p = Progress::default();
        for (ex, ok) in [("a", true), ("b", false), ("c", true)] {
            p.record_attempt("l", ex, ok, 1);
        }
        p.record_reveal("l", "b", 2);
        let record = p.lesson("l").cloned().unwrap_or_default();
        assert_eq!(
            record.score(4),
            Score {
                solved: 2,
                total: 4
            }
        );
        assert_eq!(record.score(4).fraction(), Some(0.5));
        assert_eq!(
            record.score(1),
            Score {
                solved: 1,
                total: 1
            }
        );
        assert_eq!(record.score(0).fraction(), None);
        assert_eq!(record.revealed(), 1);
        assert_eq!(record.score(4).to_string(), "2/4");
    }

    #[test]
    fn counters_saturate_instead_of_overflowing() {
        let mut p = Progress::default();
        p.record_attempt("l", "e", false, 0);
        if let Some(e) = p
            .lessons
            .get_mut("l")
            .and_then(|l| l.exercises.get_mut("e"))
        {
            e.attempts = u32::MAX;
        }
        p.record_attempt("l", "e", false, 0);
        assert_eq!(p.exercise("l", "e").map(|e| e.attempts), Some(u32::MAX));
    }

    #[test]
    fn reset_all_forgets_everything() {
        let mut p = Progress::default();
        p.set_position("l", 1, 1);
        p.mark_step_done("l", "s", 1);
        p.reset_all();
        assert_eq!(p, Progress::default());
    }
}
