//! The help window's keys: scrolling it and closing it.

use super::Help;
use crate::tui::action::Action;
use crate::tui::app::{App, Overlay};
use crate::tui::update::common::moved;

/// The most help rows that can be scrolled.
const MAX_HELP_SCROLL: usize = 200;

pub fn update(app: &mut App, action: Action) {
    let Some(Overlay::Help(Help { scroll, .. })) = &mut app.overlay else {
        return;
    };
    match action {
        Action::Select(by) => *scroll = moved(*scroll, by, MAX_HELP_SCROLL + 1),
        Action::Back => app.overlay = None,
        _ => {}
    }
}
