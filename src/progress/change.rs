//! One session's unsaved events, kept as a log so that a save can replay them on top
//! of whatever another session wrote meanwhile.
//!
//! Replaying events instead of merging two snapshots is what makes counts exact: two
//! sessions that each record one attempt end with two attempts on disk, where a merge
//! of snapshots (taking the maximum, say) would give one. The other merge rules follow
//! from the [`Progress`] methods each event calls: steps done are a union, solved and
//! revealed an "or", first times the earliest, last times the latest, and the position
//! the one replayed last, that is the one of the session that saved last.

use super::clock::Timestamp;
use super::model::Progress;

/// One event, with the owned ids it needs to be replayed later (or written to a journal,
/// see `journal`).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub(super) enum Change {
    Attempt {
        lesson: String,
        exercise: String,
        correct: bool,
        at: Timestamp,
        /// What was typed and said, for the log (format 2).
        #[serde(default)]
        logged: Option<super::model::Attempt>,
    },
    Hint {
        lesson: String,
        exercise: String,
        at: Timestamp,
    },
    Reveal {
        lesson: String,
        exercise: String,
        at: Timestamp,
        /// The variant whose solution was shown (absent in a journal written before it
        /// was kept: the variant the record is on).
        #[serde(default)]
        variant: Option<u32>,
        /// The exercise has no fresh numbers: showing its solution completes it.
        #[serde(default)]
        completes: bool,
    },
    Position {
        lesson: String,
        step: u32,
        at: Timestamp,
    },
    StepDone {
        lesson: String,
        step: String,
        at: Timestamp,
    },
    Finish {
        lesson: String,
        at: Timestamp,
    },
    ResetLesson {
        lesson: String,
    },
    ResetAll,
    /// A fresh variant of an exercise's data (format 2).
    NewVariant {
        lesson: String,
        exercise: String,
        at: Timestamp,
    },
    /// The file's student id, kept only if it has none yet (format 2).
    Student {
        id: String,
    },
    /// The student's name, from the lab's roster.
    Name {
        name: String,
    },
    /// The language switched to on the map.
    Lang {
        lang: String,
    },
}

impl Change {
    /// Applies the event to `progress` with the [`Progress`] method of the same name.
    pub(super) fn apply_to(&self, progress: &mut Progress) {
        match self {
            Self::Attempt {
                lesson,
                exercise,
                correct,
                at,
                logged,
            } => progress.record_logged(lesson, exercise, *correct, *at, logged.as_ref()),
            Self::Hint {
                lesson,
                exercise,
                at,
            } => progress.record_hint(lesson, exercise, *at),
            Self::Reveal {
                lesson,
                exercise,
                at,
                variant,
                completes,
            } => {
                let variant = variant.unwrap_or_else(|| progress.variant(lesson, exercise));
                progress.record_solution_shown(lesson, exercise, *at, variant, *completes);
            }
            Self::Position { lesson, step, at } => progress.set_position(lesson, *step, *at),
            Self::StepDone { lesson, step, at } => progress.mark_step_done(lesson, step, *at),
            Self::Finish { lesson, at } => progress.finish_lesson(lesson, *at),
            Self::ResetLesson { lesson } => progress.reset_lesson(lesson),
            Self::ResetAll => progress.reset_all(),
            Self::NewVariant {
                lesson,
                exercise,
                at,
            } => progress.new_variant(lesson, exercise, *at),
            Self::Student { id } => progress.set_student(id),
            Self::Lang { lang } => progress.set_lang(lang),
            Self::Name { name } => progress.set_name(name),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn attempt(exercise: &str, correct: bool, at: Timestamp) -> Change {
        Change::Attempt {
            lesson: "l".into(),
            exercise: exercise.into(),
            correct,
            at,
            logged: None,
        }
    }

    fn hint(at: Timestamp) -> Change {
        Change::Hint {
            lesson: "l".into(),
            exercise: "e".into(),
            at,
        }
    }

    fn step_done(step: &str) -> Change {
        Change::StepDone {
            lesson: "l".into(),
            step: step.into(),
            at: 1,
        }
    }

    fn position(step: u32, lesson: &str) -> Change {
        Change::Position {
            lesson: lesson.into(),
            step,
            at: 1,
        }
    }

    /// What the file holds after session `first` saves and then session `second`.
    fn saved_in_order(base: &Progress, first: &[Change], second: &[Change]) -> Progress {
        let mut file = base.clone();
        first
            .iter()
            .chain(second)
            .for_each(|c| c.apply_to(&mut file));
        file
    }

    fn base() -> Progress {
        let mut p = Progress::default();
        p.record_attempt("l", "e", false, 50);
        p.record_hint("l", "e", 50);
        p.mark_step_done("l", "intro", 50);
        p
    }

    #[test]
    fn attempts_and_hints_of_both_sessions_add_up() {
        let a = [attempt("e", false, 60), hint(61), attempt("e", false, 62)];
        let b = [attempt("e", false, 70), hint(71)];
        for file in [
            saved_in_order(&base(), &a, &b),
            saved_in_order(&base(), &b, &a),
        ] {
            let e = file.exercise("l", "e").cloned().unwrap_or_default();
            assert_eq!((e.attempts, e.hints), (1 + 2 + 1, 1 + 1 + 1));
        }
    }

    #[test]
    fn steps_done_are_a_union() {
        let a = [step_done("one")];
        let b = [step_done("two"), step_done("one")];
        let file = saved_in_order(&base(), &a, &b);
        let done: Vec<_> = file.lessons["l"].steps_done.iter().cloned().collect();
        assert_eq!(done, ["intro", "one", "two"]);
    }

    #[test]
    fn solved_and_revealed_are_or_ed() {
        let a = [attempt("e", true, 60)];
        let b = [
            attempt("e", false, 61),
            Change::Reveal {
                lesson: "l".into(),
                exercise: "e".into(),
                at: 62,
                variant: None,
                completes: false,
            },
        ];
        for file in [
            saved_in_order(&base(), &a, &b),
            saved_in_order(&base(), &b, &a),
        ] {
            let e = file.exercise("l", "e").cloned().unwrap_or_default();
            assert!(e.solved && e.revealed);
        }
    }

    #[test]
    fn first_time_is_the_earliest_and_last_the_latest() {
        let a = [attempt("x", false, 300)];
        let b = [attempt("x", false, 100), attempt("x", false, 200)];
        for file in [
            saved_in_order(&base(), &a, &b),
            saved_in_order(&base(), &b, &a),
        ] {
            let e = file.exercise("l", "x").cloned().unwrap_or_default();
            assert_eq!((e.first_attempt, e.last_attempt), (Some(100), Some(300)));
            assert_eq!(file.lessons["l"].started, Some(50));
        }
    }

    #[test]
    fn position_and_last_lesson_are_the_last_saved() {
        let a = [position(4, "l")];
        let b = [position(2, "m")];
        let file = saved_in_order(&base(), &a, &b);
        assert_eq!((file.resume_step("l"), file.resume_step("m")), (4, 2));
        assert_eq!(file.last_lesson.as_deref(), Some("m"));
        let file = saved_in_order(&base(), &b, &a);
        assert_eq!(file.last_lesson.as_deref(), Some("l"));
    }

    #[test]
    fn a_reset_clears_what_was_saved_before_it_but_not_after() {
        let reset = [Change::ResetLesson { lesson: "l".into() }];
        let other = [attempt("e", false, 60)];
        let after_other = saved_in_order(&base(), &other, &reset);
        assert_eq!(after_other.lesson("l"), None);
        let before_other = saved_in_order(&base(), &reset, &other);
        assert_eq!(before_other.exercise("l", "e").map(|e| e.attempts), Some(1));
        let all = saved_in_order(&base(), &other, &[Change::ResetAll]);
        assert_eq!(all, Progress::default());
    }
}
