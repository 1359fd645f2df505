//! gimbal: a terminal tutor for 3D transformations and quaternions.
pub mod check;
pub mod expr;
pub mod math;
pub mod tui;
