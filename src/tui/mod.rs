//! The terminal UI.
pub mod matrix_view;
pub mod wireframe;
