//! The help window's keys.

use crossterm::event::KeyCode::{Down, Esc, F, Up};

use crate::text::keys as K;
use crate::tui::action::Action;
use crate::tui::binding::{Binding, ch, hint, key};

/// The help window.
pub const HELP: &[Binding] = &[
    hint(
        &[key(Up), ch('k')],
        Action::Select(-1),
        K::SCROLL_UP,
        K::SHORT_SCROLL,
    ),
    hint(
        &[key(Down), ch('j')],
        Action::Select(1),
        K::SCROLL_DOWN,
        K::SHORT_SCROLL,
    ),
    hint(
        &[key(Esc), ch('q'), ch('?'), key(F(1))],
        Action::Back,
        K::CLOSE_HELP,
        K::SHORT_CLOSE,
    ),
];
