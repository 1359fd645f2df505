//! gimbal: a terminal tutor for 3D transformations and quaternions.
pub mod math;
pub mod progress;
