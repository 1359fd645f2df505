//! The lesson view: steps, parameters, camera, panels.

mod answer;

use crate::text::{Lang, notice, open as notice_open};
use crate::tui::action::{Action, Effect};
use crate::tui::app::{App, Sheet};
use crate::tui::explorer::readout;
use crate::tui::lesson::{Focus, Opening, PAGE_CYCLE, param_text};
use crate::tui::update::common::{moved, say, tell, warn};

/// Camera turn per key, in radians.
const ORBIT_STEP: f64 = 15.0 * std::f64::consts::PI / 180.0;
/// Camera zoom per key.
const ZOOM_FACTOR: f64 = 1.25;
/// The most lines the prose can be scrolled.
const MAX_PROSE_SCROLL: usize = 500;

pub fn update(app: &mut App, action: Action, fx: &mut Vec<Effect>) {
    let Sheet::Lesson(view) = &mut app.sheet else {
        return;
    };
    // Typing: only the keys that cannot be text leave the answer (steps, panels).
    if view.focus == Focus::Answer {
        match action {
            Action::Step(by) => step(app, by, fx),
            Action::NewVariant => new_variant(app, fx),
            Action::Focus(forward) => cycle_focus(app, forward),
            Action::SwapPage => swap_page(app),
            action => answer::update(app, action, fx),
        }
        return;
    }
    let Some(course) = app.courses.get(view.course) else {
        return;
    };
    match action {
        Action::Back => {
            app.memory.keep(
                course,
                view.step_of(course),
                view.explorer.as_ref(),
                &view.values,
            );
            app.map.selected = view.course;
            app.map.step = view.step;
            app.sheet = Sheet::Map;
        }
        Action::Step(by) => step(app, by, fx),
        Action::SelectParam(by) => {
            let n = view.step_params(course).len();
            view.param = moved(view.param, by, n);
        }
        Action::Turn { dir, fine } => turn(app, dir, fine),
        // An explorer step turns the explorer's own camera.
        Action::Orbit { yaw, pitch } => view
            .camera_mut()
            .orbit(f64::from(yaw) * ORBIT_STEP, f64::from(pitch) * ORBIT_STEP),
        Action::Zoom(closer) => view.camera_mut().zoom(if closer {
            ZOOM_FACTOR
        } else {
            1.0 / ZOOM_FACTOR
        }),
        Action::ResetCamera => match &mut view.explorer {
            Some(x) => x.camera = crate::tui::explorer::state::default_camera(),
            None => view.camera = crate::tui::lesson::step_camera(view.step_of(course)),
        },
        Action::ToggleSymbolic => {
            if view.live.values.iter().any(|v| v.symbolic.is_some()) {
                view.symbolic = !view.symbolic;
            } else {
                say(app, notice::NO_SYMBOLIC);
            }
        }
        Action::Focus(forward) => cycle_focus(app, forward),
        Action::Answer => {
            if view.answer.is_some() {
                view.focus = Focus::Answer;
            } else {
                say(app, notice::NO_EXERCISE_NEXT);
            }
        }
        Action::Paste(text) if view.answer.is_some() => {
            view.focus = Focus::Answer;
            answer::update(app, Action::Paste(text), fx);
        }
        Action::Hint => answer::hint(app, fx),
        Action::NewVariant => new_variant(app, fx),
        Action::Reveal => answer::reveal(app, fx),
        Action::ScrollValues(by) => {
            // An explorer step's readout: as many lines as it has at its narrowest.
            let count = match &view.explorer {
                Some(x) => {
                    let theme = crate::tui::view::Theme {
                        colors: app.config.colors,
                        glyphs: app.config.glyphs,
                        lang: Lang::of(&app.config.lang),
                    };
                    readout::lines(x, &theme, usize::from(readout::NARROWEST)).len()
                }
                None => view.live.values.len(),
            };
            view.values_scroll = moved(view.values_scroll, by, count);
        }
        Action::ScrollProse(by) => {
            view.prose_scroll = moved(view.prose_scroll, by, MAX_PROSE_SCROLL + 1);
        }
        Action::SwapPage => swap_page(app),
        action => {
            if let Some(x) = &mut view.explorer {
                x.act(&action, app.config.fps);
            }
        }
    }
}

/// The step's next page (see `LessonView::page`); a step without a picture says so.
fn swap_page(app: &mut App) {
    let Sheet::Lesson(view) = &mut app.sheet else {
        return;
    };
    if view.live.scene.is_some() || view.explorer.is_some() {
        view.page = (view.page + 1) % PAGE_CYCLE;
    } else {
        say(app, notice::NO_PICTURE);
    }
}

/// Fresh data for the open exercise, once it is solved or its solution shown: the next
/// variant, recorded (the solved state stays), with the answer box cleared.
fn new_variant(app: &mut App, fx: &mut Vec<Effect>) {
    let now = app.now();
    let Sheet::Lesson(view) = &mut app.sheet else {
        return;
    };
    let Some(course) = app.courses.get(view.course) else {
        return;
    };
    let Some(ex) = view.step_of(course).and_then(|s| s.exercise.as_ref()) else {
        say(app, notice::NO_EXERCISE);
        return;
    };
    if ex.given.is_empty() {
        say(app, notice::SAME_DATA);
        return;
    }
    let done = view
        .answer
        .as_ref()
        .is_some_and(|a| a.solved || a.solution_shown);
    if !done {
        say(app, notice::SOLVE_FIRST);
        return;
    }
    let (lesson, exercise, step) = (course.lesson.id.clone(), ex.id.clone(), view.step);
    app.store.new_variant(&lesson, &exercise, now);
    fx.push(Effect::Save);
    let at = Opening::of(&app.store, &app.config, &app.memory);
    view.enter_step(course, step, at);
    view.focus = Focus::Answer;
    // The new numbers are practice: their answer hides again until they are solved.
    if let Some(a) = &mut view.answer {
        a.solved = false;
        a.solution_shown = false;
    }
    let variant = app.store.progress().variant(&lesson, &exercise);
    let said = notice::NEW_NUMBERS.fill(app.lang(), &[("variant", &(variant + 1))]);
    tell(app, said);
}

/// The next (or previous) panel to take the keys: answer → parameters → explorer → camera.
fn cycle_focus(app: &mut App, forward: bool) {
    let Sheet::Lesson(view) = &mut app.sheet else {
        return;
    };
    let order = view.focus_order();
    let at = order.iter().position(|f| *f == view.focus).unwrap_or(0);
    let n = order.len();
    let next = if forward {
        (at + 1) % n
    } else {
        (at + n - 1) % n
    };
    view.focus = order[next];
}

/// Turns the selected parameter by one step (or fine step) in `dir`, within its range.
fn turn(app: &mut App, dir: i32, fine: bool) {
    let Sheet::Lesson(view) = &mut app.sheet else {
        return;
    };
    let Some(course) = app.courses.get(view.course) else {
        return;
    };
    let Some(&index) = view.step_params(course).get(view.param) else {
        say(app, notice::NO_PARAMS);
        return;
    };
    let (Some(p), Some(value)) = (view.ranged.get(index), view.values.get(index).copied()) else {
        return;
    };
    let by = if fine { p.fine() } else { p.step };
    let (lo, hi) = (p.min.min(p.max), p.max.max(p.min));
    let target = value + f64::from(dir.signum()) * by;
    let next = if target.is_finite() {
        ((target.clamp(lo, hi)) * 1e9).round() / 1e9
    } else {
        value
    };
    let at_limit = next == value;
    let label = p.label(Lang::of(&app.config.lang)).to_string();
    let shown = param_text(p, next);
    if let Some(v) = view.values.get_mut(index) {
        *v = next;
    }
    view.recompute(course);
    if at_limit {
        let end = if dir < 0 {
            notice::AT_LOWEST
        } else {
            notice::AT_HIGHEST
        };
        let said = end.fill(app.lang(), &[("label", &label), ("value", &shown)]);
        tell(app, said);
    }
}

/// What is left of lesson `index` (titled `title`) at its end, when it is not done: its
/// open exercises, else its steps not done; the first of them is selected on the map, so
/// that `Enter` opens it.
fn not_done(app: &mut App, index: usize, title: &str) -> Option<String> {
    let course = app.courses.get(index)?;
    let record = app.store.progress().lesson(&course.lesson.id);
    let done =
        |s: &crate::lesson::schema::Step| record.is_some_and(|r| r.steps_done.contains(&s.id));
    let steps = &course.lesson.steps;
    let open: Vec<usize> = (0..steps.len())
        .filter(|&i| {
            steps[i].exercise.as_ref().is_some_and(|e| {
                !done(&steps[i])
                    && record
                        .and_then(|r| r.exercises.get(&e.id))
                        .is_none_or(|r| r.status() == crate::progress::ExerciseStatus::Open)
            })
        })
        .collect();
    let left: Vec<usize> = (0..steps.len()).filter(|&i| !done(&steps[i])).collect();
    let (msg, list) = if open.is_empty() {
        (notice_open::LESSON_STEPS_LEFT, left)
    } else {
        (notice_open::LESSON_EXERCISES_OPEN, open)
    };
    let first = *list.first()?;
    let said = msg.fill(app.lang(), list.len(), &[("title", &title)]);
    app.map.selected = index;
    app.map.in_steps = true;
    app.map.step = first;
    Some(said)
}

/// Moves `by` steps; past the last step the lesson is finished and the map shows again.
fn step(app: &mut App, by: i32, fx: &mut Vec<Effect>) {
    let now = app.now();
    let Sheet::Lesson(view) = &mut app.sheet else {
        return;
    };
    let Some(course) = app.courses.get(view.course) else {
        return;
    };
    let id = course.lesson.id.clone();
    let steps = course.lesson.steps.len();
    let Some(current) = view.step_of(course) else {
        return;
    };
    if by > 0 {
        if current.exercise.is_none() {
            app.store.mark_step_done(&id, &current.id, now);
            fx.push(Effect::Save);
        }
        if view.step + 1 >= steps {
            app.store.finish_lesson(&id, now);
            fx.push(Effect::Save);
            let lang = Lang::of(&app.config.lang);
            let title = course.title(&app.config.lang).to_string();
            let next = app
                .courses
                .get(view.course + 1)
                .map(|c| c.title(&app.config.lang).to_string());
            let (course_index, step_index) = (view.course, view.step);
            app.memory.keep(
                course,
                view.step_of(course),
                view.explorer.as_ref(),
                &view.values,
            );
            app.sheet = Sheet::Map;
            app.map.in_steps = false;
            // "Well done" only for a lesson that is done; else what is left, the first
            // of it selected on the map.
            if let Some(said) = not_done(app, course_index, &title) {
                tell(app, said);
                return;
            }
            let said = match next {
                Some(next) => {
                    app.map.selected = course_index + 1;
                    app.map.step = crate::tui::map::update::resume_step(app, app.map.selected);
                    notice::LESSON_DONE.fill(lang, &[("title", &title), ("next", &next)])
                }
                None => {
                    app.map.selected = course_index;
                    app.map.step = step_index;
                    notice::COURSE_DONE.fill(lang, &[("title", &title)])
                }
            };
            tell(app, said);
            return;
        }
    } else if view.step == 0 {
        say(app, notice::FIRST_STEP);
        return;
    }
    let target = moved(view.step, by, steps);
    app.memory.keep(
        course,
        view.step_of(course),
        view.explorer.as_ref(),
        &view.values,
    );
    let at = Opening::of(&app.store, &app.config, &app.memory);
    view.enter_step(course, target, at);
    app.store
        .set_position(&id, u32::try_from(target).unwrap_or(0), now);
    fx.push(Effect::Save);
    if let Sheet::Lesson(view) = &app.sheet
        && view.live.values.iter().any(|v| v.value.is_err())
    {
        let said = notice::VALUES_BROKEN.get(app.lang());
        warn(app, said);
    }
}
