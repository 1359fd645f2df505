//! The scratchpad, one overlay in one folder: what its actions do (`update`) and how it is
//! drawn (`view`).

pub mod update;
pub mod view;
