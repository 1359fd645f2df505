//! The explorer's actions: frames of its clock (in a lesson step or the free explorer),
//! and the free explorer's own keys, focus and typed quaternions.

use crate::tui::action::Action;
use crate::tui::app::{App, Sheet};
use crate::tui::explorer::free::FreeFocus;

/// One frame of whichever explorer is on screen.
pub fn tick(app: &mut App) {
    let fps = app.config.fps;
    match &mut app.sheet {
        Sheet::Lesson(view) => {
            if let Some(x) = &mut view.explorer {
                x.act(&Action::Tick, fps);
            }
        }
        Sheet::Explorer(free) => {
            free.explorer.act(&Action::Tick, fps);
        }
        Sheet::Map => {}
    }
}

/// The free explorer: typing a key, turning keys, or playing.
pub fn update(app: &mut App, action: Action) {
    let fps = app.config.fps;
    let Sheet::Explorer(free) = &mut app.sheet else {
        return;
    };
    if free.focus == FreeFocus::Typing {
        match action {
            Action::Submit => free.submit(),
            Action::Back => {
                free.focus = FreeFocus::Keys;
                free.error = None;
            }
            Action::Edit(op) => free.editor.apply(op),
            Action::Paste(text) => free.editor.paste(&text),
            _ => {}
        }
        return;
    }
    match action {
        Action::Back => {
            let left = std::mem::replace(&mut app.sheet, Sheet::Map);
            if let Sheet::Explorer(free) = left {
                app.memory.free = Some(free);
            }
        }
        Action::Focus(_) => {
            free.focus = match free.focus {
                FreeFocus::Keys => FreeFocus::Clock,
                _ => FreeFocus::Keys,
            };
        }
        action => {
            if !free.act(&action) {
                free.explorer.act(&action, fps);
            }
        }
    }
}
