//! From terminal events to actions, and from effects to I/O: the tutor as a [`Screen`]
//! of the session layer, the part of the loop that the real terminal, the headless replay,
//! the SSH server and the tests share.

use std::path::PathBuf;
use std::time::Duration;

use crossterm::event::{Event, KeyCode, KeyModifiers};
use ratatui::Frame;

use super::action::{Action, Effect};
use super::app::{App, Notice};
use super::keys::{action, context};
use super::update::update;
use super::view::draw;
use crate::lab::Graded;
use crate::lesson::given::Written;
use crate::session::Screen;
use crate::session::keysyntax::{Input, press};
use crate::text::Lang;

/// The tutor on a session's terminal.
impl Screen for App {
    const PASTE: bool = true;

    fn input(&mut self, input: Input) -> Result<bool, String> {
        feed(self, input)
    }

    fn draw(&self, frame: &mut Frame) {
        draw(self, frame);
    }

    /// The explorer's frame, at `--fps`, while it plays.
    fn clock(&self) -> Option<Duration> {
        self.playing()
            .then(|| Duration::from_secs(1) / self.config.fps.max(1))
    }

    fn ended(&self) -> bool {
        self.quit
    }

    fn take_redraw(&mut self) -> bool {
        std::mem::take(&mut self.full_redraw)
    }

    fn notify(&mut self, text: String, warning: bool) {
        self.notice = Some(Notice { text, warning });
    }

    fn lang(&self) -> Lang {
        App::lang(self)
    }

    fn save(&mut self) -> Option<PathBuf> {
        final_save(self)
    }

    fn is_saved(&self) -> bool {
        self.store.is_saved()
    }
}

impl App {
    /// The attempts graded since the last call, oldest first (for an adapter that passes
    /// them on; the app keeps at most `GRADED_KEPT` untaken).
    pub fn take_graded(&mut self) -> Vec<Graded> {
        self.graded.drain(..).collect()
    }

    /// The text of the notice the status line shows, if any.
    pub fn notice_text(&self) -> Option<&str> {
        self.notice.as_ref().map(|n| n.text.as_str())
    }
}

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
