//! What `gimbal list` reports: each lesson's status, steps and score, counted against
//! the lesson's definition only, and a warning for every entry of the file that the
//! loaded lessons do not have (a lesson, a step or an exercise).

use std::collections::BTreeSet;

use serde::{Serialize, Serializer};
use unicode_width::UnicodeWidthStr;

use super::model::{ExerciseRecord, ExerciseStatus, LessonRecord, LessonStatus, Progress};
use crate::text::{Lang, cli};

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

/// The text of `gimbal list`: one line per lesson, in aligned columns: id, title,
/// status, `steps done/total`, `score solved/total` (`score -` without exercises), then
/// notes: how many solutions were shown, and which lesson resumes.
pub fn summary_lines(summary: &Summary) -> Vec<String> {
    summary_lines_in(summary, Lang::En)
}

/// [`summary_lines`] in `lang` (the titles are the ones the summary was made with), its
/// columns aligned by display width (a Hangul syllable takes two columns).
pub fn summary_lines_in(summary: &Summary, lang: Lang) -> Vec<String> {
    let rows: Vec<[String; 6]> = summary.lessons.iter().map(|l| row(l, lang)).collect();
    let mut widths = [0; 6];
    for row in &rows {
        for (width, cell) in widths.iter_mut().zip(row) {
            *width = (*width).max(cell.width());
        }
    }
    rows.iter()
        .map(|row| {
            let cells: Vec<String> = row
                .iter()
                .zip(widths)
                .map(|(cell, width)| format!("{cell}{}", " ".repeat(width - cell.width())))
                .collect();
            cells.join("  ").trim_end().to_owned()
        })
        .collect()
}

fn row(lesson: &LessonSummary, lang: Lang) -> [String; 6] {
    let score = match lesson.score {
        ScoreCount { total: 0, .. } => cli::NO_SCORE.get(lang).to_owned(),
        ScoreCount { solved, total, .. } => {
            cli::SCORE.fill(lang, &[("solved", &solved), ("total", &total)])
        }
    };
    let mut notes = Vec::new();
    if lesson.score.after_solution > 0 {
        let n = lesson.score.after_solution as usize;
        notes.push(crate::text::open::MAP_AFTER_SOLUTION.fill(lang, n, &[]));
    }
    if lesson.solutions_shown > 0 {
        let n = lesson.solutions_shown as usize;
        notes.push(cli::SOLUTIONS_SHOWN.fill(lang, n, &[]));
    }
    if lesson.last {
        notes.push(cli::RESUME_HERE.get(lang).to_owned());
    }
    let status = match lesson.status {
        LessonStatus::NotStarted => cli::NOT_STARTED,
        LessonStatus::InProgress => cli::IN_PROGRESS,
        LessonStatus::Done => cli::DONE,
    };
    let steps = &lesson.steps;
    [
        lesson.id.clone(),
        lesson.title.clone(),
        status.get(lang).to_owned(),
        cli::STEPS.fill(lang, &[("done", &steps.done), ("total", &steps.total)]),
        score,
        notes.join(", "),
    ]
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

#[cfg(test)]
mod tests {
    use super::*;

    fn lessons() -> [LessonOutline<'static>; 3] {
        [
            LessonOutline {
                id: "affine",
                title: "Affine maps",
                steps: vec!["a", "b", "c"],
                exercises: vec!["e1", "e2"],
                same_data: vec![],
                rules: Vec::new(),
            },
            LessonOutline {
                id: "quaternions",
                title: "Quaternions",
                steps: vec!["q", "r", "s", "t"],
                exercises: vec!["x", "y", "z", "w"],
                same_data: vec![],
                rules: Vec::new(),
            },
            LessonOutline {
                id: "intro",
                title: "Welcome",
                steps: vec!["hello"],
                exercises: vec![],
                same_data: vec![],
                rules: Vec::new(),
            },
        ]
    }

    #[test]
    fn lists_every_lesson_in_order_with_aligned_columns() {
        let mut p = Progress::default();
        for step in ["a", "b", "c"] {
            p.mark_step_done("affine", step, 1);
        }
        p.record_attempt("affine", "e1", true, 1);
        p.record_attempt("affine", "e2", true, 1);
        p.set_position("quaternions", 2, 3);
        p.mark_step_done("quaternions", "q", 3);
        p.record_attempt("quaternions", "x", true, 3);
        p.record_reveal("quaternions", "y", 4);
        let summary = summarize(&p, &lessons());
        assert_eq!(
            summary_lines(&summary),
            [
                "affine       Affine maps  done         steps 3/3  score 2/2",
                "quaternions  Quaternions  in progress  steps 1/4  score 1/4  1 solution shown, resume here",
                "intro        Welcome      not started  steps 0/1  score -",
            ]
        );
        assert!(summary.warnings.is_empty(), "{:?}", summary.warnings);
    }

    #[test]
    fn entries_the_lessons_do_not_have_do_not_count_and_are_named() {
        // The issue's example: a step that is not the lesson's, a finish time, and a
        // solved exercise that is not the lesson's.
        let mut p = Progress::default();
        p.mark_step_done("affine", "gone", 1);
        p.finish_lesson("affine", 2);
        p.record_attempt("affine", "anything", true, 3);
        p.record_reveal("affine", "anything", 3);
        p.set_position("affine", 9, 4);
        p.record_attempt("removed-lesson", "x", true, 3);
        let summary = summarize(&p, &lessons());
        let affine = &summary.lessons[0];
        assert_eq!(affine.status, LessonStatus::InProgress);
        assert_eq!(affine.steps, StepCount { done: 0, total: 3 });
        assert_eq!(
            affine.score,
            ScoreCount {
                solved: 0,
                after_solution: 0,
                total: 2
            }
        );
        assert_eq!(affine.solutions_shown, 0);
        assert_eq!(
            affine.resume_step,
            Some(ResumeStep {
                number: 3,
                id: "c".into()
            })
        );
        assert_eq!(
            summary_lines(&summary)[0],
            "affine       Affine maps  in progress  steps 0/3  score 0/2  resume here"
        );
        let warnings = summary.warnings.join("\n");
        for named in [
            "lesson 'removed-lesson' is ignored",
            "step 'gone'",
            "exercise 'anything'",
            "step 10 but the lesson has 3 steps",
        ] {
            assert!(warnings.contains(named), "{named}: {warnings}");
        }
        assert_eq!(summary.warnings.len(), 4, "{warnings}");
    }

    #[test]
    fn a_lesson_is_done_when_all_its_steps_are_with_or_without_a_finish_time() {
        let mut p = Progress::default();
        p.mark_step_done("affine", "a", 1);
        p.mark_step_done("affine", "b", 1);
        p.finish_lesson("affine", 2);
        assert_eq!(
            summarize(&p, &lessons()).lessons[0].status,
            LessonStatus::InProgress
        );
        p.mark_step_done("affine", "c", 3);
        assert_eq!(
            summarize(&p, &lessons()).lessons[0].status,
            LessonStatus::Done
        );
        let mut q = Progress::default();
        q.mark_step_done("intro", "hello", 1);
        assert_eq!(
            summarize(&q, &lessons()).lessons[2].status,
            LessonStatus::Done
        );
    }

    #[test]
    fn a_reset_last_lesson_is_not_offered_for_resume() {
        let mut p = Progress::default();
        p.set_position("intro", 0, 1);
        p.reset_lesson("intro");
        let summary = summarize(&p, &lessons()[2..]);
        assert_eq!(
            summary_lines(&summary),
            ["intro  Welcome  not started  steps 0/1  score -"]
        );
        assert_eq!(summary.lessons[0].resume_step, None);
    }

    #[test]
    fn json_names_every_field() {
        let mut p = Progress::default();
        p.set_position("quaternions", 1, 3);
        p.record_attempt("quaternions", "x", true, 3);
        let summary = summarize(&p, &lessons()[1..2]);
        let json = serde_json::to_value(&summary).unwrap_or_default();
        assert_eq!(
            json,
            serde_json::json!({
                "lessons": [{
                    "id": "quaternions",
                    "title": "Quaternions",
                    "status": "in_progress",
                    "steps": {"done": 0, "total": 4},
                    "score": {"solved": 1, "after_solution": 0, "total": 4},
                    "solutions_shown": 0,
                    "resume_step": {"number": 2, "id": "r"},
                    "last": true,
                }],
                "warnings": [],
            })
        );
    }

    #[test]
    fn no_lessons_no_lines() {
        let summary = summarize(&Progress::default(), &[]);
        assert!(summary_lines(&summary).is_empty() && summary.warnings.is_empty());
    }
}
