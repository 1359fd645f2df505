//! The help window, one overlay in one folder: its state (here), its keys (`keys`), what
//! its actions do (`update`) and how it is drawn (`view`).

pub mod keys;
pub mod update;
pub mod view;

use super::context::Context;

/// The help window: the keys of the context it was opened from.
#[derive(Debug, Clone)]
pub struct Help {
    /// The context whose keys are listed.
    pub context: Context,
    /// Rows scrolled.
    pub scroll: usize,
}
