//! From terminal events to actions, and from effects to I/O: the part of the loop that
//! the real terminal, the headless replay and the tests share.

use crossterm::event::{Event, KeyCode, KeyModifiers};

use super::action::{Action, Effect};
use super::app::{App, Notice};
use super::keys::{action, context};
use super::keysyntax::{Input, press};
use super::update::update;
use crate::lesson::given::Written;

/// Handles one terminal event; true when the screen should be drawn again.
pub fn handle(app: &mut App, event: Event) -> bool {
    let act = match event {
        Event::Key(k) => action(context(app), k),
        Event::Paste(text) => Some(Action::Paste(text)),
        Event::Resize(..) => return true,
        _ => None,
    };
    match act {
        Some(a) => {
            let fx = update(app, a);
            apply(app, &fx);
            true
        }
        None => false,
    }
}

/// One frame of the explorer's clock; true when it moved (the screen should be drawn).
pub fn tick(app: &mut App) -> bool {
    let playing = app.playing();
    let fx = update(app, Action::Tick);
    apply(app, &fx);
    playing
}

/// One input of a script: an event, a tick, or an opening by id (an error when the ids name
/// no lesson or step, with the closest ids there are).
pub fn feed(app: &mut App, input: Input) -> Result<bool, String> {
    match input {
        Input::Event(e) => Ok(handle(app, e)),
        Input::Tick => Ok(tick(app)),
        Input::Open { lesson, step } => {
            let (lesson, step) = app.locate(&lesson, step.as_deref())?;
            let fx = update(app, Action::OpenAt { lesson, step });
            apply(app, &fx);
            Ok(true)
        }
        Input::Typed(template) => {
            let text = match app.lesson() {
                Some(view) => {
                    let params = &app.courses[view.course].lesson.params;
                    view.data
                        .with_params(params, &view.values)
                        .render(&template, Written::Source)
                }
                None => template,
            };
            let mut drawn = false;
            for ch in text.chars() {
                let code = match ch {
                    '\n' => KeyCode::Enter,
                    '\t' => KeyCode::Tab,
                    c => KeyCode::Char(c),
                };
                drawn |= handle(app, press(code, KeyModifiers::NONE));
            }
            Ok(drawn)
        }
    }
}

/// Carries out the effects of an action.
pub fn apply(app: &mut App, effects: &[Effect]) {
    for e in effects {
        match e {
            Effect::Save => save(app),
            Effect::Quit => app.quit = true,
            Effect::Redraw => app.full_redraw = true,
        }
    }
}

/// The last save of a session that ends: with the lock busy, the unsaved events go to a
/// journal that the next save replays (its path is returned, to tell the student).
pub fn final_save(app: &mut App) -> Option<std::path::PathBuf> {
    app.store.save_or_journal().unwrap_or_default()
}

/// Saves the progress; a failure or a file kept aside shows in the status bar.
pub fn save(app: &mut App) {
    match app.store.save() {
        Ok(warnings) => {
            if let Some(w) = warnings.first() {
                app.notice = Some(Notice {
                    text: w.to_string(),
                    warning: true,
                });
            }
        }
        Err(e) => {
            app.notice = Some(Notice {
                text: crate::text::notice::NOT_SAVED.fill(app.lang(), &[("error", &e)]),
                warning: true,
            });
        }
    }
}
