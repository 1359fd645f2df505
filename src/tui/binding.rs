//! What a key table is made of: a key with its modifiers, and a binding of keys to an
//! action with its help text (every screen's table, see `keys`, is a list of them).

use crossterm::event::{KeyCode, KeyModifiers};

use super::action::Action;
use crate::text::Msg;

/// A key with its modifiers (Shift is part of the character for letters).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Key {
    /// The key.
    pub code: KeyCode,
    /// Ctrl, Alt, Shift (for keys other than characters).
    pub mods: KeyModifiers,
}

pub const fn key(code: KeyCode) -> Key {
    Key {
        code,
        mods: KeyModifiers::NONE,
    }
}

pub const fn ch(c: char) -> Key {
    key(KeyCode::Char(c))
}

pub const fn ctrl(c: char) -> Key {
    Key {
        code: KeyCode::Char(c),
        mods: KeyModifiers::CONTROL,
    }
}

pub const fn shift(code: KeyCode) -> Key {
    Key {
        code,
        mods: KeyModifiers::SHIFT,
    }
}

pub const fn alt(code: KeyCode) -> Key {
    Key {
        code,
        mods: KeyModifiers::ALT,
    }
}

/// Keys, what they do, the help text, and the status bar's short label, if the status
/// bar shows them.
#[derive(Debug)]
pub struct Binding {
    /// The keys (any of them).
    pub keys: &'static [Key],
    /// What they do.
    pub action: Action,
    /// The help line.
    pub help: Msg,
    /// A word or two for the status bar (`choose`, `step`); the status bar writes
    /// neighbouring bindings with the same label as one hint (`↑↓ choose`).
    pub short: Option<Msg>,
}

pub const fn bind(keys: &'static [Key], action: Action, help: Msg) -> Binding {
    Binding {
        keys,
        action,
        help,
        short: None,
    }
}

/// A binding the status bar shows, with its label `short`.
pub const fn hint(keys: &'static [Key], action: Action, help: Msg, short: Msg) -> Binding {
    Binding {
        keys,
        action,
        help,
        short: Some(short),
    }
}
