//! The map's keys: the lesson list, the step list, and the question whether to reset.

use crossterm::event::KeyCode::{BackTab, Down, Enter, Esc, F, Left, Right, Tab, Up};

use crate::text::keys as K;
use crate::tui::action::Action;
use crate::tui::binding::{Binding, bind, ch, hint, key};

/// The lesson list.
pub const MAP: &[Binding] = &[
    hint(
        &[key(Up), ch('k')],
        Action::Select(-1),
        K::PREVIOUS_LESSON,
        K::SHORT_CHOOSE,
    ),
    hint(
        &[key(Down), ch('j')],
        Action::Select(1),
        K::NEXT_LESSON,
        K::SHORT_CHOOSE,
    ),
    hint(&[key(Enter)], Action::Open, K::OPEN_LESSON, K::SHORT_OPEN),
    hint(
        &[key(Right), ch('l'), key(Tab)],
        Action::StepList(true),
        K::CHOOSE_STEP,
        K::SHORT_STEPS,
    ),
    bind(&[ch('c')], Action::Continue, K::CONTINUE),
    hint(&[ch('r')], Action::AskReset, K::ASK_RESET, K::SHORT_RESET),
    hint(
        &[ch('x')],
        Action::FreeExplorer,
        K::FREE_EXPLORER,
        K::SHORT_EXPLORER,
    ),
    bind(&[ch(':')], Action::Scratchpad, K::SCRATCHPAD),
    bind(&[ch('L')], Action::SwitchLanguage, K::SWITCH_LANGUAGE),
    hint(
        &[ch('?'), key(F(1))],
        Action::Help,
        K::THIS_HELP,
        K::SHORT_HELP,
    ),
    // Not Esc: Esc leaves the lessons and the explorer for the map, and pressed once too
    // often it must not end the tutor.
    hint(&[ch('q')], Action::Quit, K::SAVE_AND_QUIT, K::SHORT_QUIT),
];

/// The step list of the selected lesson.
pub const MAP_STEPS: &[Binding] = &[
    hint(
        &[key(Up), ch('k')],
        Action::Select(-1),
        K::PREVIOUS_STEP,
        K::SHORT_CHOOSE,
    ),
    hint(
        &[key(Down), ch('j')],
        Action::Select(1),
        K::NEXT_STEP,
        K::SHORT_CHOOSE,
    ),
    hint(
        &[key(Enter), key(Right), ch('l')],
        Action::Open,
        K::OPEN_AT_STEP,
        K::SHORT_OPEN_AT_STEP,
    ),
    hint(
        &[key(Left), ch('h'), key(Esc), key(BackTab), key(Tab)],
        Action::StepList(false),
        K::BACK_TO_LESSONS,
        K::SHORT_LESSONS,
    ),
    bind(&[ch(':')], Action::Scratchpad, K::SCRATCHPAD),
    hint(
        &[ch('?'), key(F(1))],
        Action::Help,
        K::THIS_HELP,
        K::SHORT_HELP,
    ),
    hint(&[ch('q')], Action::Quit, K::SAVE_AND_QUIT, K::SHORT_QUIT),
];

/// The question whether to reset a lesson.
pub const CONFIRM: &[Binding] = &[
    hint(
        &[ch('y')],
        Action::ConfirmReset(true),
        K::CONFIRM_YES,
        K::SHORT_RESET,
    ),
    hint(
        &[ch('n'), key(Esc), ch('q')],
        Action::ConfirmReset(false),
        K::CONFIRM_NO,
        K::SHORT_KEEP,
    ),
];
