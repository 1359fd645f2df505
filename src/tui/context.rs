//! Where the keys go: the contexts the key tables (`keys`) are written for, and the help
//! window opens on.

use crate::text::Msg;
use crate::text::keys as K;

/// Where the keys go.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Context {
    /// The lesson list of the map.
    Map,
    /// The step list of the map.
    MapSteps,
    /// The question whether to reset a lesson.
    ConfirmReset,
    /// A lesson, turning parameters.
    Params,
    /// A lesson, playing the explorer.
    Explorer,
    /// A lesson, orbiting the camera.
    Camera,
    /// The free explorer, setting the keys.
    FreeKeys,
    /// The free explorer, playing.
    FreeClock,
    /// The free explorer, typing a quaternion for a key.
    KeyEntry,
    /// Typing an answer on one line.
    Answer,
    /// Typing a matrix answer cell by cell.
    Grid,
    /// The help window.
    Help,
    /// The calculator.
    Scratch,
}

impl Context {
    /// The context's name, as the help window titles it.
    pub fn title(self) -> Msg {
        match self {
            Context::Map => K::CTX_MAP,
            Context::MapSteps => K::CTX_MAP_STEPS,
            Context::ConfirmReset => K::CTX_CONFIRM,
            Context::Params => K::CTX_PARAMS,
            Context::Explorer => K::CTX_EXPLORER,
            Context::Camera => K::CTX_CAMERA,
            Context::FreeKeys => K::CTX_FREE_KEYS,
            Context::FreeClock => K::CTX_FREE_CLOCK,
            Context::KeyEntry => K::CTX_KEY_ENTRY,
            Context::Answer => K::CTX_ANSWER,
            Context::Grid => K::CTX_GRID,
            Context::Help => K::CTX_HELP,
            Context::Scratch => K::CTX_SCRATCH,
        }
    }

    /// Whether printable keys type text here.
    pub fn is_typing(self) -> bool {
        matches!(
            self,
            Context::Answer | Context::Grid | Context::Scratch | Context::KeyEntry
        )
    }
}
