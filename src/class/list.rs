//! The table `gimbal list` (and `ssh HOST progress`) prints: one student's progress as
//! [`summarize`] made it, in aligned columns, in the student's language. The data stay
//! in `progress`; this is how they read.

use unicode_width::UnicodeWidthStr;

use crate::progress::{LessonStatus, LessonSummary, ScoreCount, Summary};
use crate::text::{Lang, cli};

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::progress::*;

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
