//! The lesson map: choosing, opening and resetting lessons.

use crate::text::notice;
use crate::tui::action::{Action, Effect};
use crate::tui::app::{App, Sheet};
use crate::tui::lesson::{LessonView, Opening};
use crate::tui::prereqs;
use crate::tui::update::common::{moved, say, tell};

pub fn update(app: &mut App, action: Action, fx: &mut Vec<Effect>) {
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
        Action::SwitchLanguage => switch_language(app, fx),
        Action::FreeExplorer => {
            app.startup_warning = None;
            app.sheet = Sheet::Explorer(app.memory.free.take().unwrap_or_default());
        }
        Action::ConfirmReset(yes) => {
            app.map.confirm_reset = false;
            if let (true, Some(c)) = (yes, app.courses.get(app.map.selected)) {
                let id = c.lesson.id.clone();
                let title = c.title(&app.config.lang).to_string();
                app.store.reset_lesson(&id);
                app.memory.forget(&id);
                app.answers.forget(&id);
                app.map.step = 0;
                fx.push(Effect::Save);
                let said = notice::RESET_DONE.fill(app.lang(), &[("title", &title)]);
                tell(app, said);
            }
        }
        _ => {}
    }
}

/// Where lesson `index` resumes.
pub fn resume_step(app: &App, index: usize) -> usize {
    app.courses.get(index).map_or(0, |c| {
        let step = app.store.progress().resume_step(&c.lesson.id) as usize;
        step.min(c.lesson.steps.len().saturating_sub(1))
    })
}

/// Opens lesson `index` at `step` and records the position.
pub fn open(app: &mut App, index: usize, step: usize, fx: &mut Vec<Effect>) {
    let Some(course) = app.courses.get(index) else {
        return;
    };
    let blocking = prereqs::blocking(app, index);
    if !blocking.is_empty() {
        let (code, lang) = (&app.config.lang, app.lang());
        let names: Vec<String> = blocking
            .iter()
            .filter_map(|i| app.courses.get(*i))
            .map(|c| format!("“{}”", c.title(code)))
            .collect();
        let count = names.len();
        let names = names
            .into_iter()
            .reduce(|a, b| notice::AND.fill(lang, &[("a", &a), ("b", &b)]))
            .unwrap_or_default();
        let title = course.title(code).to_string();
        app.map.selected = index;
        let said = notice::LOCKED.fill(lang, count, &[("title", &title), ("names", &names)]);
        tell(app, said);
        return;
    }
    // The lesson on screen now (an `<open>` from inside one) is left as it is.
    if let Sheet::Lesson(v) = &app.sheet
        && let Some(c) = app.courses.get(v.course)
    {
        app.memory
            .keep(c, v.step_of(c), v.explorer.as_ref(), &v.values);
    }
    let Some(course) = app.courses.get(index) else {
        return;
    };
    let at = Opening::of(&app.store, &app.config, &app.memory);
    let view = LessonView::open(index, course, step, at);
    let id = course.lesson.id.clone();
    let now = app.now();
    app.store
        .set_position(&id, u32::try_from(view.step).unwrap_or(0), now);
    fx.push(Effect::Save);
    app.map.selected = index;
    app.map.in_steps = false;
    app.startup_warning = None;
    app.sheet = Sheet::Lesson(Box::new(view));
}

/// The languages the lessons are written in, in the order `L` cycles through them.
pub const LANGUAGES: [&str; 2] = ["en", "ko"];

/// Shows the lessons in the next language and keeps the choice in the progress file.
/// ASCII mode stays English: Hangul has no ASCII spelling.
fn switch_language(app: &mut App, fx: &mut Vec<Effect>) {
    if app.config.glyphs == crate::tui::formula::Glyphs::Ascii {
        say(app, notice::KOREAN_NEEDS_UNICODE);
        return;
    }
    let at = LANGUAGES
        .iter()
        .position(|l| *l == app.config.lang)
        .map_or(0, |i| (i + 1) % LANGUAGES.len());
    let lang = LANGUAGES[at];
    app.config.lang = lang.to_string();
    app.store.set_lang(lang);
    fx.push(Effect::Save);
    say(
        app,
        match lang {
            "ko" => notice::NOW_KOREAN,
            _ => notice::NOW_ENGLISH,
        },
    );
}
