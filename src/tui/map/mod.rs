//! The lesson map, one screen in one folder: its state (the selection, here), its keys
//! (`keys`), what its actions do (`update`) and how it is drawn (`view`).

pub mod confirm;
pub mod keys;
pub mod update;
pub mod view;

/// The lesson map's selection.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct MapState {
    /// The selected lesson.
    pub selected: usize,
    /// The keys move in the selected lesson's steps (else in the lessons).
    pub in_steps: bool,
    /// The selected step of the selected lesson.
    pub step: usize,
    /// Asking whether to reset the selected lesson.
    pub confirm_reset: bool,
}
