//! The one place the state changes: `update(app, action)` applies an action and returns
//! the effects the outside world must carry out (save the progress file, quit, redraw). It does
//! no I/O itself, so tests drive it with plain lists of actions. Each screen's own actions are
//! its component's `update` (`map`, `lesson`, `explorer`, `help`, `scratch`); `common` is
//! what they share.

pub mod common;

use super::action::{Action, Effect};
use super::app::{App, Overlay, Sheet};
use super::explorer::update as explorer;
use super::help::Help;
use super::help::update as help;
use super::keys;
use super::lesson::update as lesson;
use super::map::update as map;
use super::scratch::update as scratch;

/// Applies `action`; the effects say what to do next (in order).
pub fn update(app: &mut App, action: Action) -> Vec<Effect> {
    let mut fx = Vec::new();
    if action == Action::Tick {
        // A frame of animation, not a keystroke: notices and highlights stay.
        explorer::tick(app);
        return fx;
    }
    if action == Action::Redraw {
        // The same screen again, notices and highlights included.
        fx.push(Effect::Redraw);
        return fx;
    }
    app.notice = None;
    if let Sheet::Lesson(l) = &mut app.sheet {
        // Highlights show what the last keystroke changed, so each key starts afresh.
        l.previous = l.current_shown();
    }
    match action {
        Action::Quit => {
            app.quit = true;
            fx.push(Effect::Quit);
        }
        Action::Help if app.overlay.is_none() => {
            app.overlay = Some(Overlay::Help(Help {
                context: keys::context(app),
                scroll: 0,
            }));
        }
        Action::OpenAt { lesson, step } => {
            app.overlay = None;
            let step = step.unwrap_or_else(|| map::resume_step(app, lesson));
            map::open(app, lesson, step, &mut fx);
        }
        Action::Scratchpad if app.overlay.is_none() => {
            app.overlay = Some(Overlay::Scratch(scratch::opened_scratchpad(app)));
        }
        action => match (&app.overlay, &app.sheet) {
            (Some(Overlay::Help(_)), _) => help::update(app, action),
            (Some(Overlay::Scratch(_)), _) => scratch::update(app, action),
            (None, Sheet::Map) => map::update(app, action, &mut fx),
            (None, Sheet::Lesson(_)) => lesson::update(app, action, &mut fx),
            (None, Sheet::Explorer(_)) => explorer::update(app, action),
        },
    }
    note_opened(app);
    fx
}

/// The exercise on screen is one the student opened: it stays open for their tools (see
/// `tui::open`) until it is solved.
fn note_opened(app: &mut App) {
    if let Sheet::Lesson(view) = &app.sheet
        && let Some(course) = app.courses.get(view.course)
        && let Some(ex) = view.step_of(course).and_then(|s| s.exercise.as_ref())
    {
        app.memory.opened_exercise(&course.lesson.id, &ex.id);
    }
}
