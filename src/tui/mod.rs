//! The terminal UI.
pub mod explorer;
pub mod matrix_view;
pub mod wireframe;
