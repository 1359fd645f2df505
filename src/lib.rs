//! gimbal: a terminal tutor for 3D transformations and quaternions.
//!
//! Layers, each depending only on those above it in this list: `math` → `expr` → `check`
//! → `lesson` → `tui`, plus `progress`.
pub mod check;
pub mod expr;
pub mod math;
pub mod progress;
pub mod tui;
