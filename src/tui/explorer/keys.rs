//! The explorer's keys: its clock (in a lesson step or the free explorer), and the free
//! explorer's keys, commands and typed quaternion.

use crossterm::event::KeyCode::{BackTab, Down, End, Enter, Esc, F, Home, Left, Right, Tab, Up};

use crate::text::keys as K;
use crate::tui::action::Action;
use crate::tui::binding::{Binding, bind, ch, hint, key, shift};

/// The explorer's clock: playing, scrubbing, the methods (a lesson step's explorer and the
/// free one's).
pub const EXPLORER: &[Binding] = &[
    hint(&[ch(' ')], Action::Play, K::PLAY_PAUSE, K::SHORT_PLAY),
    hint(
        &[key(Left), ch('h')],
        Action::Scrub(-1),
        K::SCRUB_BACK,
        K::SHORT_SCRUB,
    ),
    hint(
        &[key(Right), ch('l')],
        Action::Scrub(1),
        K::SCRUB_FORWARD,
        K::SHORT_SCRUB,
    ),
    bind(
        &[shift(Left), ch('H'), ch(',')],
        Action::Frame(-1),
        K::FRAME_BACK,
    ),
    bind(
        &[shift(Right), ch('L'), ch('.')],
        Action::Frame(1),
        K::FRAME_FORWARD,
    ),
    bind(&[key(Up), ch('k')], Action::Speed(1), K::FASTER),
    bind(&[key(Down), ch('j')], Action::Speed(-1), K::SLOWER),
    bind(&[key(Home)], Action::Jump(false), K::FIRST_KEY),
    bind(&[key(End)], Action::Jump(true), K::LAST_KEY),
    hint(
        &[ch('f')],
        Action::ToggleShortest,
        K::SHORTEST,
        K::SHORT_SHORTEST,
    ),
    hint(
        &[ch('m')],
        Action::NextMethod,
        K::NEXT_METHOD,
        K::SHORT_METHOD,
    ),
];

/// The free explorer's keys: choosing and turning their angles.
pub const FREE_KEYS: &[Binding] = &[
    hint(
        &[key(Up), ch('k')],
        Action::SelectParam(-1),
        K::PREVIOUS_ANGLE,
        K::SHORT_ANGLE,
    ),
    hint(
        &[key(Down), ch('j')],
        Action::SelectParam(1),
        K::NEXT_ANGLE,
        K::SHORT_ANGLE,
    ),
    hint(
        &[key(Left), ch('h')],
        Action::Turn {
            dir: -1,
            fine: false,
        },
        K::ANGLE_DOWN,
        K::SHORT_TURN,
    ),
    hint(
        &[key(Right), ch('l')],
        Action::Turn {
            dir: 1,
            fine: false,
        },
        K::ANGLE_UP,
        K::SHORT_TURN,
    ),
    bind(
        &[shift(Left), ch('H'), ch(',')],
        Action::Turn {
            dir: -1,
            fine: true,
        },
        K::ANGLE_DOWN_FINE,
    ),
    bind(
        &[shift(Right), ch('L'), ch('.')],
        Action::Turn { dir: 1, fine: true },
        K::ANGLE_UP_FINE,
    ),
    hint(
        &[key(Enter), ch('=')],
        Action::TypeKey,
        K::TYPE_KEY,
        K::SHORT_TYPE_Q,
    ),
];

/// The free explorer's commands, whichever panel has the keys (but typing a key).
pub const FREE: &[Binding] = &[
    hint(
        &[key(Tab), key(BackTab)],
        Action::Focus(true),
        K::KEYS_OR_PLAYING,
        K::SHORT_PANEL,
    ),
    hint(
        &[ch('a')],
        Action::AddKey(true),
        K::ADD_KEY,
        K::SHORT_ADD_DROP,
    ),
    hint(
        &[ch('d')],
        Action::AddKey(false),
        K::DROP_KEY,
        K::SHORT_ADD_DROP,
    ),
    bind(&[ch(':')], Action::Scratchpad, K::SCRATCHPAD),
    hint(
        &[ch('?'), key(F(1))],
        Action::Help,
        K::THIS_HELP,
        K::SHORT_HELP,
    ),
    hint(
        &[key(Esc), ch('q')],
        Action::Back,
        K::BACK_TO_MAP,
        K::SHORT_MAP,
    ),
];

/// Typing a key of the free explorer as a quaternion.
pub const KEY_ENTRY: &[Binding] = &[
    hint(&[key(F(1))], Action::Help, K::HELP_TYPING, K::SHORT_HELP),
    hint(&[key(Enter)], Action::Submit, K::TAKE_KEY, K::SHORT_TAKE),
    hint(&[key(Esc)], Action::Back, K::STOP_KEY, K::SHORT_CANCEL),
];
