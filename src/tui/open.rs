//! Which exercises are open for the student's tools (see `lesson::open_rule`): the one on
//! screen while it is neither solved nor its solution shown, and every other exercise the
//! student has opened (this session, or touched in an earlier one: tried, hinted) that is
//! still open — leaving an exercise's step does not free the scratchpad.

use super::app::{App, Sheet};
use crate::expr::ExprKind;
use crate::lesson::open_rule::{KnownDefs, OpenExercise};

/// The open exercises, the one on screen first.
pub fn open_exercises(app: &App) -> Vec<OpenExercise<'_>> {
    let progress = app.store.progress();
    let here = match &app.sheet {
        Sheet::Lesson(view) => Some((view.course, view.step)),
        Sheet::Map | Sheet::Explorer(_) => None,
    };
    let mut open: Vec<OpenExercise<'_>> = on_screen(app).into_iter().collect();
    for (ci, course) in app.courses.iter().enumerate() {
        let id = &course.lesson.id;
        for (si, step) in course.lesson.steps.iter().enumerate() {
            let Some(ex) = &step.exercise else { continue };
            if here == Some((ci, si)) {
                continue;
            }
            let record = progress.exercise(id, &ex.id);
            let touched = record.is_some_and(|r| r.attempts > 0 || r.hints > 0);
            let opened = touched || app.memory.was_opened(id, &ex.id);
            if opened && record.is_none_or(|r| r.open_for_tools()) {
                open.push(OpenExercise {
                    lesson: &course.lesson,
                    step,
                    exercise: ex,
                    on_screen: false,
                    hidden: Vec::new(),
                });
            }
        }
    }
    open
}

/// The exercise on screen, if it is open: what the answer box refuses (another
/// exercise's numbers are not computed by grading this one).
pub fn on_screen(app: &App) -> Option<OpenExercise<'_>> {
    let Sheet::Lesson(view) = &app.sheet else {
        return None;
    };
    let course = app.courses.get(view.course)?;
    let step = view.step_of(course)?;
    let ex = step.exercise.as_ref()?;
    if !view
        .answer
        .as_ref()
        .is_some_and(|a| !a.solved && !a.solution_shown)
    {
        return None;
    }
    // The names of the live values hidden as `?`: their value is the answer.
    let hidden = (0..step.show.len())
        .filter(|i| view.hides(*i))
        .filter_map(|i| match &step.show[i].expr.parsed {
            Ok(e) => match &e.kind {
                ExprKind::Var(name) => Some(name.clone()),
                _ => None,
            },
            Err(_) => None,
        })
        .collect();
    Some(OpenExercise {
        lesson: &course.lesson,
        step,
        exercise: ex,
        on_screen: true,
        hidden,
    })
}

/// The defs the scratchpad knows: the open lesson's.
pub fn known_defs(app: &App) -> Option<KnownDefs<'_>> {
    let Sheet::Lesson(view) = &app.sheet else {
        return None;
    };
    let course = app.courses.get(view.course)?;
    Some(KnownDefs {
        lesson: &course.lesson.id,
        defs: course.defs.as_ref().ok()?,
    })
}
