//! The terminal UI.
pub mod wireframe;
