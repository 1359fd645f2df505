//! What `gimbal list` reports: each lesson's status, steps and score, counted against
//! the lesson's definition only, and a warning for every entry of the file that the
//! loaded lessons do not have (a lesson, a step or an exercise).

use std::collections::BTreeSet;

use serde::{Serialize, Serializer};

use super::model::{ExerciseRecord, ExerciseStatus, LessonRecord, LessonStatus, Progress};
use crate::lesson::Lesson;

/// What the caller knows about a lesson from its definition, in the order to list.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LessonOutline<'a> {
    /// The lesson id, the key of its record.
    pub id: &'a str,
    /// The title to show.
    pub title: &'a str,
    /// The ids of its steps, in order: what "steps done" counts and where it resumes.
    pub steps: Vec<&'a str>,
    /// The ids of its exercises: the score's denominator.
    pub exercises: Vec<&'a str>,
    /// Those of its exercises whose data are the same for everyone (no `given`), so that
    /// students' wrong answers can be compared as text.
    pub same_data: Vec<&'a str>,
    /// Each exercise's feedback rules by name (id, else the first words of the message),
    /// in order: a log that names a rule only by its number is read with it.
    pub rules: Vec<(&'a str, Vec<String>)>,
}

impl<'a> LessonOutline<'a> {
    /// What `gimbal list` needs to know of `lesson`, its title in `lang`.
    pub fn of(lesson: &'a Lesson, lang: &str) -> Self {
        LessonOutline {
            id: &lesson.id,
            title: lesson.title.get(lang),
            steps: lesson.steps.iter().map(|s| s.id.as_str()).collect(),
            exercises: (lesson.steps.iter())
                .filter_map(|s| Some(s.exercise.as_ref()?.id.as_str()))
                .collect(),
            same_data: (lesson.steps.iter())
                .filter_map(|s| s.exercise.as_ref().filter(|e| e.given.is_empty()))
                .map(|e| e.id.as_str())
                .collect(),
            rules: (lesson.steps.iter())
                .filter_map(|s| s.exercise.as_ref())
                .map(|e| {
                    let names = e.feedback.iter().map(|r| r.name()).collect();
                    (e.id.as_str(), names)
                })
                .collect(),
        }
    }
}

/// A count out of a total, both from the lesson's definition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct StepCount {
    /// Steps of the lesson that are done.
    pub done: u32,
    /// Steps the lesson has.
    pub total: u32,
}

/// Exercises of the lesson solved, out of the exercises it has.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct ScoreCount {
    /// Exercises of the lesson solved (on numbers whose solution was not shown).
    pub solved: u32,
    /// Exercises of the lesson solved after their solution was shown (not in the score).
    pub after_solution: u32,
    /// Exercises the lesson has (0: the lesson has none, and no score).
    pub total: u32,
}

/// The step a lesson opens at.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ResumeStep {
    /// Its number as the tutor shows it, from 1.
    pub number: u32,
    /// Its id (as `<open lesson/step>` in a replay names it).
    pub id: String,
}

/// One lesson as `gimbal list` shows it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct LessonSummary {
    /// The lesson id.
    pub id: String,
    /// Its title.
    pub title: String,
    /// Done only when every step of the lesson is done; in progress with any record;
    /// not started without one. (A finish time alone does not make a lesson done.)
    #[serde(serialize_with = "status_key")]
    pub status: LessonStatus,
    /// Steps of the lesson done.
    pub steps: StepCount,
    /// Exercises of the lesson solved.
    pub score: ScoreCount,
    /// Exercises of the lesson whose solution was shown.
    pub solutions_shown: u32,
    /// Where the lesson opens (as the tutor does: past the last step is the last
    /// step); `None` for a lesson not started.
    pub resume_step: Option<ResumeStep>,
    /// Whether this is the lesson "continue" resumes.
    pub last: bool,
}

/// What `gimbal list` reports of one progress file.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Summary {
    /// One entry per lesson outline, in their order.
    pub lessons: Vec<LessonSummary>,
    /// One sentence per entry of the file that was ignored, because the loaded lessons
    /// do not have its lesson, step or exercise.
    pub warnings: Vec<String>,
}

/// The summary of `progress` for `lessons`. Only the lessons' own steps and exercises
/// count; a record of a lesson not in `lessons`, a step done or an exercise that its
/// lesson does not have, and a resume position past its last step, are each named in
/// [`Summary::warnings`].
pub fn summarize(progress: &Progress, lessons: &[LessonOutline<'_>]) -> Summary {
    let mut warnings = Vec::new();
    let known: BTreeSet<&str> = lessons.iter().map(|l| l.id).collect();
    for id in progress.lessons.keys() {
        if !known.contains(id.as_str()) {
            warnings.push(format!(
                "the progress of lesson '{id}' is ignored: no loaded lesson has that id"
            ));
        }
    }
    let lessons = lessons
        .iter()
        .map(|l| lesson_summary(progress, l, &mut warnings))
        .collect();
    Summary { lessons, warnings }
}

fn lesson_summary(
    progress: &Progress,
    lesson: &LessonOutline<'_>,
    warnings: &mut Vec<String>,
) -> LessonSummary {
    let record = progress.lesson(lesson.id);
    if let Some(record) = record {
        warn_unknown(lesson, record, warnings);
    }
    let steps = StepCount {
        done: count(
            lesson
                .steps
                .iter()
                .filter(|s| record.is_some_and(|r| r.steps_done.contains(**s))),
        ),
        total: count(lesson.steps.iter()),
    };
    let exercises = |pick: fn(&ExerciseRecord) -> bool| {
        count(
            lesson
                .exercises
                .iter()
                .filter(|e| record.and_then(|r| r.exercises.get(**e)).is_some_and(pick)),
        )
    };
    let status = progress.status(lesson.id, &lesson.steps);
    let resume_step = record.and_then(|r| {
        let last = lesson.steps.len().checked_sub(1)?;
        let index = usize::try_from(r.step).unwrap_or(usize::MAX).min(last);
        Some(ResumeStep {
            number: u32::try_from(index + 1).unwrap_or(u32::MAX),
            id: lesson.steps[index].to_owned(),
        })
    });
    LessonSummary {
        id: lesson.id.to_owned(),
        title: lesson.title.to_owned(),
        status,
        steps,
        score: ScoreCount {
            solved: exercises(|e| e.status() == ExerciseStatus::Solved),
            after_solution: exercises(|e| e.status() == ExerciseStatus::SolvedAfterSolution),
            total: count(lesson.exercises.iter()),
        },
        solutions_shown: exercises(|e| e.revealed),
        resume_step,
        last: record.is_some() && progress.last_lesson.as_deref() == Some(lesson.id),
    }
}

/// A warning for each step done and each exercise in `record` that `lesson` does not
/// have, and for a resume position past its last step.
fn warn_unknown(lesson: &LessonOutline<'_>, record: &LessonRecord, warnings: &mut Vec<String>) {
    let id = lesson.id;
    for step in &record.steps_done {
        if !lesson.steps.contains(&step.as_str()) {
            warnings.push(format!(
                "lesson '{id}': step '{step}' is marked done but the lesson has no such step; \
                 it is ignored"
            ));
        }
    }
    for exercise in record.exercises.keys() {
        if !lesson.exercises.contains(&exercise.as_str()) {
            warnings.push(format!(
                "lesson '{id}': exercise '{exercise}' is recorded but the lesson has no such \
                 exercise; it is ignored"
            ));
        }
    }
    let steps = lesson.steps.len();
    if usize::try_from(record.step).is_ok_and(|s| s >= steps) && steps > 0 {
        warnings.push(format!(
            "lesson '{id}': the resume position is step {} but the lesson has {steps} steps; \
             it resumes at the last one",
            u64::from(record.step) + 1
        ));
    }
}

/// The status as a JSON key: `not_started`, `in_progress`, `done`.
fn status_key<S: Serializer>(status: &LessonStatus, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(match status {
        LessonStatus::NotStarted => "not_started",
        LessonStatus::InProgress => "in_progress",
        LessonStatus::Done => "done",
    })
}

fn count<T>(items: impl Iterator<Item = T>) -> u32 {
    u32::try_from(items.count()).unwrap_or(u32::MAX)
}
