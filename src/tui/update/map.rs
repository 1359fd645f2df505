//! The lesson map: choosing, opening and resetting lessons.

use super::{moved, tell};
use crate::lesson::exercise::Student;
use crate::tui::action::{Action, Effect};
use crate::tui::app::{App, LessonView, Screen};
use crate::tui::prereqs;

pub(super) fn update(app: &mut App, action: Action, fx: &mut Vec<Effect>) {
    let count = app.courses.len();
    match action {
        Action::Select(by) if app.map.in_steps => {
            let steps = app
                .courses
                .get(app.map.selected)
                .map_or(0, |c| c.lesson.steps.len());
            app.map.step = moved(app.map.step, by, steps);
        }
        Action::Select(by) => {
            app.map.selected = moved(app.map.selected, by, count);
            app.map.step = resume_step(app, app.map.selected);
        }
        Action::StepList(into) => {
            app.map.in_steps = into && count > 0;
            app.map.step = resume_step(app, app.map.selected);
        }
        Action::Open => {
            let step = if app.map.in_steps {
                app.map.step
            } else {
                resume_step(app, app.map.selected)
            };
            open(app, app.map.selected, step, fx);
        }
        Action::Continue => {
            let last = app.store.progress().last_lesson.clone();
            let index = last
                .and_then(|id| app.courses.iter().position(|c| c.lesson.id == id))
                .unwrap_or(0);
            open(app, index, resume_step(app, index), fx);
        }
        Action::AskReset if count > 0 => app.map.confirm_reset = true,
        Action::FreeExplorer => {
            app.startup_warning = None;
            app.screen = Screen::Explorer(Box::default());
        }
        Action::ConfirmReset(yes) => {
            app.map.confirm_reset = false;
            if let (true, Some(c)) = (yes, app.courses.get(app.map.selected)) {
                let id = c.lesson.id.clone();
                let title = c.title(&app.config.lang).to_string();
                app.store.reset_lesson(&id);
                app.map.step = 0;
                fx.push(Effect::Save);
                tell(app, format!("The progress of “{title}” was reset."));
            }
        }
        _ => {}
    }
}

/// Where lesson `index` resumes.
pub(super) fn resume_step(app: &App, index: usize) -> usize {
    app.courses.get(index).map_or(0, |c| {
        let step = app.store.progress().resume_step(&c.lesson.id) as usize;
        step.min(c.lesson.steps.len().saturating_sub(1))
    })
}

/// Opens lesson `index` at `step` and records the position.
pub(super) fn open(app: &mut App, index: usize, step: usize, fx: &mut Vec<Effect>) {
    let Some(course) = app.courses.get(index) else {
        return;
    };
    let blocking = prereqs::blocking(app, index);
    if !blocking.is_empty() {
        let lang = &app.config.lang;
        let names: Vec<String> = blocking
            .iter()
            .filter_map(|i| app.courses.get(*i))
            .map(|c| format!("“{}”", c.title(lang)))
            .collect();
        let title = course.title(lang).to_string();
        app.map.selected = index;
        tell(
            app,
            format!(
                "“{title}” opens once {} {} done: the lessons are taken in order in this class.",
                names.join(" and "),
                if names.len() == 1 { "is" } else { "are" }
            ),
        );
        return;
    }
    let student = Student {
        id: &app.config.student,
        secret: &app.config.secret,
    };
    let view = LessonView::open(index, course, step, &app.store, student);
    let id = course.lesson.id.clone();
    let now = app.now();
    app.store
        .set_position(&id, u32::try_from(view.step).unwrap_or(0), now);
    fx.push(Effect::Save);
    app.map.selected = index;
    app.map.in_steps = false;
    app.startup_warning = None;
    app.screen = Screen::Lesson(Box::new(view));
}
