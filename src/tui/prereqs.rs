//! A lesson's prerequisites as the map shows them, and the optional lock
//! (`--require-prereqs`): a lesson opens only once the lessons it names are done.

use super::app::App;
use crate::progress::LessonStatus;

/// Each prerequisite of lesson `index` that is loaded, with whether it is done.
pub fn of(app: &App, index: usize) -> Vec<(usize, bool)> {
    let Some(course) = app.courses.get(index) else {
        return Vec::new();
    };
    course
        .lesson
        .prerequisites
        .iter()
        .filter_map(|id| app.courses.iter().position(|c| &c.lesson.id == id))
        .map(|i| (i, done(app, i)))
        .collect()
}

/// Whether lesson `index` is done (every step).
pub fn done(app: &App, index: usize) -> bool {
    app.courses.get(index).is_some_and(|c| {
        let steps: Vec<&str> = c.lesson.steps.iter().map(|s| s.id.as_str()).collect();
        app.store.progress().status(&c.lesson.id, &steps) == LessonStatus::Done
    })
}

/// The prerequisites of lesson `index` that keep it closed: none unless the tutor was
/// started with `--require-prereqs`.
pub fn blocking(app: &App, index: usize) -> Vec<usize> {
    if !app.config.require_prereqs {
        return Vec::new();
    }
    of(app, index)
        .into_iter()
        .filter(|(_, done)| !done)
        .map(|(i, _)| i)
        .collect()
}
