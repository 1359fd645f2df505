//! The lines of `gimbal list`: each lesson's status, steps and score.

use super::model::{LessonStatus, Progress};

/// What the caller knows about a lesson from its definition, in the order to list.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LessonOutline<'a> {
    /// The lesson id, the key of its record.
    pub id: &'a str,
    /// The title to show.
    pub title: &'a str,
    /// How many exercises the lesson has: the score's denominator.
    pub exercises: u32,
    /// How many steps the lesson has.
    pub steps: u32,
}

/// One line per lesson of `lessons`, in their order, in aligned columns: id, title,
/// status, `steps done/total`, `score solved/total` (`score -` without exercises),
/// then notes: how many solutions were shown, and which lesson resumes. Records of
/// lessons not in `lessons` are not listed; counts above a total are capped at it.
pub fn summary(progress: &Progress, lessons: &[LessonOutline<'_>]) -> Vec<String> {
    let rows: Vec<[String; 6]> = lessons.iter().map(|l| row(progress, l)).collect();
    let mut widths = [0; 6];
    for row in &rows {
        for (width, cell) in widths.iter_mut().zip(row) {
            *width = (*width).max(cell.chars().count());
        }
    }
    rows.iter()
        .map(|row| {
            let cells: Vec<String> = row
                .iter()
                .zip(widths)
                .map(|(cell, width)| format!("{cell:<width$}"))
                .collect();
            cells.join("  ").trim_end().to_owned()
        })
        .collect()
}

fn row(progress: &Progress, lesson: &LessonOutline<'_>) -> [String; 6] {
    let record = progress.lesson(lesson.id);
    let steps_done = record.map_or(0, |r| u32::try_from(r.steps_done.len()).unwrap_or(u32::MAX));
    let score = match record.map(|r| r.score(lesson.exercises)) {
        _ if lesson.exercises == 0 => "score -".to_owned(),
        Some(score) => format!("score {score}"),
        None => format!("score 0/{}", lesson.exercises),
    };
    let mut notes = Vec::new();
    match record.map_or(0, |r| r.revealed()) {
        0 => {}
        1 => notes.push("1 solution shown".to_owned()),
        n => notes.push(format!("{n} solutions shown")),
    }
    if progress.last_lesson.as_deref() == Some(lesson.id)
        && progress.status(lesson.id) != LessonStatus::NotStarted
    {
        notes.push("resume here".to_owned());
    }
    [
        lesson.id.to_owned(),
        lesson.title.to_owned(),
        progress.status(lesson.id).to_string(),
        format!("steps {}/{}", steps_done.min(lesson.steps), lesson.steps),
        score,
        notes.join(", "),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    const LESSONS: [LessonOutline<'static>; 3] = [
        LessonOutline {
            id: "affine",
            title: "Affine maps",
            exercises: 2,
            steps: 3,
        },
        LessonOutline {
            id: "quaternions",
            title: "Quaternions",
            exercises: 4,
            steps: 12,
        },
        LessonOutline {
            id: "intro",
            title: "Welcome",
            exercises: 0,
            steps: 1,
        },
    ];

    #[test]
    fn lists_every_lesson_in_order_with_aligned_columns() {
        let mut p = Progress::default();
        for step in ["a", "b", "c", "gone"] {
            p.mark_step_done("affine", step, 1);
        }
        p.record_attempt("affine", "e1", true, 1);
        p.record_attempt("affine", "e2", true, 1);
        p.finish_lesson("affine", 2);
        p.set_position("quaternions", 2, 3);
        p.mark_step_done("quaternions", "q", 3);
        p.record_attempt("quaternions", "x", true, 3);
        p.record_reveal("quaternions", "y", 4);
        p.record_attempt("removed-lesson", "x", true, 3);
        assert_eq!(
            summary(&p, &LESSONS),
            [
                "affine       Affine maps  done         steps 3/3   score 2/2",
                "quaternions  Quaternions  in progress  steps 1/12  score 1/4  1 solution shown, resume here",
                "intro        Welcome      not started  steps 0/1   score -",
            ]
        );
    }

    #[test]
    fn a_reset_last_lesson_is_not_offered_for_resume() {
        let mut p = Progress::default();
        p.set_position("intro", 0, 1);
        p.reset_lesson("intro");
        assert_eq!(
            summary(&p, &LESSONS[2..]),
            ["intro  Welcome  not started  steps 0/1  score -"]
        );
    }

    #[test]
    fn no_lessons_no_lines() {
        assert!(summary(&Progress::default(), &[]).is_empty());
    }
}
