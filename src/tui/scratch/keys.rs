//! The scratchpad's keys (its line is edited with the shared editing keys).

use crossterm::event::KeyCode::{Down, Enter, Esc, Up};

use crate::text::keys as K;
use crate::tui::action::Action;
use crate::tui::binding::{Binding, hint, key};

/// The scratchpad.
pub const SCRATCH: &[Binding] = &[
    hint(
        &[key(Enter)],
        Action::Submit,
        K::EVALUATE,
        K::SHORT_EVALUATE,
    ),
    hint(
        &[key(Up)],
        Action::History(-1),
        K::OLDER_LINE,
        K::SHORT_HISTORY,
    ),
    hint(
        &[key(Down)],
        Action::History(1),
        K::NEWER_LINE,
        K::SHORT_HISTORY,
    ),
    hint(
        &[key(Esc)],
        Action::Back,
        K::CLOSE_SCRATCHPAD,
        K::SHORT_CLOSE,
    ),
];
