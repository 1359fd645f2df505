//! An exercise opened again shows the feedback its last graded answer got, with that answer
//! named, and an empty box (the answer is under ↑): the progress file logs what was typed
//! and the verdict, and the feedback's sentences are judged again from the text, once, when
//! the step opens (never on a frame).

use super::answer::Answer;
use super::formula::Glyphs;
use crate::check::{Status, Verdict};
use crate::lesson::context::param_env;
use crate::lesson::course::Course;
use crate::lesson::exercise::prepare;
use crate::lesson::given::Instance;
use crate::lesson::schema::{Exercise, Step};
use crate::progress::Attempt;

/// Shows the verdict on `last` (the exercise's latest logged attempt) under an empty box,
/// judged again on `data` at `values`. Another variant's attempt is not this
/// exercise's any more and is left out; where judging again gives another verdict than
/// the logged one (the sliders moved, the lesson changed), the logged verdict is shown.
#[allow(clippy::too_many_arguments)]
pub fn restore(
    answer: &mut Answer,
    last: &Attempt,
    variant: u32,
    course: &Course,
    step: &Step,
    ex: &Exercise,
    data: &Instance,
    values: &[f64],
    glyphs: Glyphs,
) {
    if last.variant != variant || last.typed.trim().is_empty() {
        return;
    }
    let logged = match last.verdict {
        Status::Invalid => return,
        graded => graded,
    };
    let judged = course.defs.as_ref().ok().and_then(|defs| {
        let env = param_env(&course.lesson.params, values);
        let data = data.with_params(&course.lesson.params, values);
        prepare(&course.lesson, step, defs, ex, &env, &data)
            .and_then(|p| p.judge(&last.typed))
            .ok()
    });
    let mut verdict = match judged {
        Some(v) if v.status == logged => v,
        _ => Verdict::new(
            logged,
            None,
            match logged {
                Status::Correct => crate::text::check::CORRECT.said(),
                _ => crate::text::check::NOT_RIGHT.said(),
            },
        ),
    };
    // The box starts empty (typing never continues an old answer); the verdict says which
    // answer it was about, and ↑ puts it back.
    let shown = match crate::expr::parse(&last.typed) {
        Ok(e) => crate::tui::formula::inline(&e, glyphs),
        Err(_) => last.typed.clone(),
    };
    verdict
        .notes
        .push(crate::text::answer::FROM_BEFORE.with(&[("answer", &shown)]));
    // Its wrong entries were those of a grid no longer filled in.
    verdict.wrong_entries.clear();
    answer.refresh(glyphs);
    answer.verdict = Some(verdict);
}
