//! The scratchpad, one overlay in one folder: its state (the calculator, here), its keys
//! (`keys`), what its actions do (`update`) and how it is drawn (`view`).

pub mod keys;
pub mod update;
pub mod view;

use super::editor::Editor;

/// The calculator: a line and the results so far.
#[derive(Debug, Clone, Default)]
pub struct Scratch {
    /// The line being typed.
    pub editor: Editor,
    /// Each evaluated line and its result lines (or the error).
    pub log: Vec<(String, Result<Vec<String>, String>)>,
    /// What the open exercises refuse (functions and names), listed while it is open.
    pub refused: Vec<String>,
    /// How many exercises are open (see `tui::open`).
    pub open: usize,
}
