//! A lesson step's keys: the parameters, the camera, the answer box (a line or a grid), and
//! the commands every panel shares; and which of them the focused panel takes.

use crossterm::event::KeyCode::{
    BackTab, Down, Enter, Esc, F, Left, PageDown, PageUp, Right, Tab, Up,
};

use crate::text::keys as K;
use crate::tui::action::Action;
use crate::tui::binding::{Binding, bind, ch, ctrl, hint, key, shift};
use crate::tui::context::Context;
use crate::tui::lesson::{Focus, LessonView};

/// A lesson step's commands, whichever panel has the keys (but the answer box).
pub const LESSON: &[Binding] = &[
    hint(
        &[ch('n'), key(PageDown), ch(' ')],
        Action::Step(1),
        K::NEXT_STEP,
        K::SHORT_STEP,
    ),
    hint(
        &[ch('p'), key(PageUp)],
        Action::Step(-1),
        K::PREVIOUS_STEP,
        K::SHORT_STEP,
    ),
    hint(
        &[key(Enter), ch('a')],
        Action::Answer,
        K::ANSWER_EXERCISE,
        K::SHORT_ANSWER,
    ),
    bind(&[ch('t')], Action::Hint, K::NEXT_HINT_TIP),
    bind(&[ctrl('n')], Action::NewVariant, K::NEW_VARIANT),
    bind(&[ch('S')], Action::Reveal, K::REVEAL),
    bind(&[ch('s')], Action::ToggleSymbolic, K::TOGGLE_SYMBOLIC),
    hint(
        &[key(Tab)],
        Action::Focus(true),
        K::NEXT_PANEL_ALL,
        K::SHORT_PANEL,
    ),
    bind(&[key(BackTab)], Action::Focus(false), K::PREVIOUS_PANEL),
    hint(
        &[ch('+'), ch('=')],
        Action::Zoom(true),
        K::CAMERA_CLOSER,
        K::SHORT_ZOOM,
    ),
    hint(
        &[ch('-')],
        Action::Zoom(false),
        K::CAMERA_FARTHER,
        K::SHORT_ZOOM,
    ),
    hint(
        &[ch('0')],
        Action::ResetCamera,
        K::CAMERA_RESET,
        K::SHORT_RESET,
    ),
    bind(&[ch(']')], Action::ScrollValues(1), K::VALUES_DOWN),
    bind(&[ch('[')], Action::ScrollValues(-1), K::VALUES_UP),
    bind(&[ch('}')], Action::ScrollProse(1), K::PROSE_DOWN),
    bind(&[ch('{')], Action::ScrollProse(-1), K::PROSE_UP),
    hint(
        &[key(F(2)), ch('v')],
        Action::SwapPage,
        K::SWAP_PAGE,
        K::SHORT_PAGE,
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

/// The parameter panel.
pub const PARAMS: &[Binding] = &[
    hint(
        &[key(Up), ch('k')],
        Action::SelectParam(-1),
        K::PREVIOUS_PARAM,
        K::SHORT_PARAM,
    ),
    hint(
        &[key(Down), ch('j')],
        Action::SelectParam(1),
        K::NEXT_PARAM,
        K::SHORT_PARAM,
    ),
    hint(
        &[key(Left), ch('h')],
        Action::Turn {
            dir: -1,
            fine: false,
        },
        K::TURN_DOWN,
        K::SHORT_TURN,
    ),
    hint(
        &[key(Right), ch('l')],
        Action::Turn {
            dir: 1,
            fine: false,
        },
        K::TURN_UP,
        K::SHORT_TURN,
    ),
    bind(
        &[shift(Left), ch('H'), ch(',')],
        Action::Turn {
            dir: -1,
            fine: true,
        },
        K::TURN_DOWN_FINE,
    ),
    bind(
        &[shift(Right), ch('L'), ch('.')],
        Action::Turn { dir: 1, fine: true },
        K::TURN_UP_FINE,
    ),
];

/// The wireframe camera.
pub const CAMERA: &[Binding] = &[
    hint(
        &[key(Left), ch('h')],
        Action::Orbit { yaw: -1, pitch: 0 },
        K::ORBIT_LEFT,
        K::SHORT_ORBIT,
    ),
    hint(
        &[key(Right), ch('l')],
        Action::Orbit { yaw: 1, pitch: 0 },
        K::ORBIT_RIGHT,
        K::SHORT_ORBIT,
    ),
    hint(
        &[key(Up), ch('k')],
        Action::Orbit { yaw: 0, pitch: 1 },
        K::ORBIT_UP,
        K::SHORT_ORBIT,
    ),
    hint(
        &[key(Down), ch('j')],
        Action::Orbit { yaw: 0, pitch: -1 },
        K::ORBIT_DOWN,
        K::SHORT_ORBIT,
    ),
];

/// The answer box, one line.
pub const ANSWER: &[Binding] = &[
    hint(&[key(F(1))], Action::Help, K::HELP_TYPING, K::SHORT_HELP),
    hint(&[key(F(2))], Action::SwapPage, K::SWAP_PAGE, K::SHORT_PAGE),
    hint(&[key(Enter)], Action::Submit, K::SUBMIT, K::SHORT_SUBMIT),
    bind(&[key(Up)], Action::History(-1), K::OLDER_ANSWER),
    bind(&[key(Down)], Action::History(1), K::NEWER_ANSWER),
    bind(&[ctrl('g')], Action::ToggleGrid, K::GRID_OR_LINE),
    hint(&[ctrl('t')], Action::Hint, K::NEXT_HINT, K::SHORT_HINT),
    bind(&[ctrl('s')], Action::Reveal, K::REVEAL),
    bind(&[ctrl('n')], Action::NewVariant, K::NEW_VARIANT),
    hint(
        &[key(PageDown)],
        Action::Step(1),
        K::NEXT_STEP_TEXT_KEPT,
        K::SHORT_STEP,
    ),
    hint(
        &[key(PageUp)],
        Action::Step(-1),
        K::PREVIOUS_STEP,
        K::SHORT_STEP,
    ),
    hint(
        &[key(Tab)],
        Action::Focus(true),
        K::NEXT_PANEL,
        K::SHORT_PANEL,
    ),
    bind(&[key(BackTab)], Action::Focus(false), K::PREVIOUS_PANEL),
    hint(
        &[key(Esc)],
        Action::Back,
        K::STOP_TYPING_TEXT_KEPT,
        K::SHORT_COMMANDS,
    ),
];

/// The answer box, a grid of cells for a matrix.
pub const GRID: &[Binding] = &[
    hint(&[key(F(1))], Action::Help, K::HELP_TYPING, K::SHORT_HELP),
    hint(&[key(F(2))], Action::SwapPage, K::SWAP_PAGE, K::SHORT_PAGE),
    hint(
        &[key(Enter)],
        Action::Submit,
        K::SUBMIT_MATRIX,
        K::SHORT_SUBMIT,
    ),
    hint(&[key(Tab)], Action::Cell(1), K::NEXT_CELL, K::SHORT_CELL),
    bind(&[key(BackTab)], Action::Cell(-1), K::PREVIOUS_CELL),
    bind(&[key(Up)], Action::CellRow(-1), K::CELL_ABOVE),
    bind(&[key(Down)], Action::CellRow(1), K::CELL_BELOW),
    bind(&[ctrl('g')], Action::ToggleGrid, K::ONE_LINE),
    hint(&[ctrl('t')], Action::Hint, K::NEXT_HINT, K::SHORT_HINT),
    bind(&[ctrl('s')], Action::Reveal, K::REVEAL),
    bind(&[ctrl('n')], Action::NewVariant, K::NEW_VARIANT),
    hint(
        &[key(PageDown)],
        Action::Step(1),
        K::NEXT_STEP_CELLS_KEPT,
        K::SHORT_STEP,
    ),
    hint(
        &[key(PageUp)],
        Action::Step(-1),
        K::PREVIOUS_STEP,
        K::SHORT_STEP,
    ),
    hint(
        &[key(Esc)],
        Action::Back,
        K::STOP_TYPING_CELLS_KEPT,
        K::SHORT_COMMANDS,
    ),
];

/// Where the keys of a lesson step go, by the panel that has the focus.
pub fn lesson_context(l: &LessonView) -> Context {
    match l.focus {
        Focus::Params => Context::Params,
        Focus::Explorer => Context::Explorer,
        Focus::Camera => Context::Camera,
        Focus::Answer => match &l.answer {
            Some(a) if a.use_grid && a.grid.is_some() => Context::Grid,
            _ => Context::Answer,
        },
    }
}
