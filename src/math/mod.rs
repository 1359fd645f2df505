//! The core math library: every transformation of the lecture on glam f64.
//!
//! Conventions: column vectors (`p' = M p`), points `[x, y, z, 1]` and directions
//! `[x, y, z, 0]`, right-handed axes, radians, quaternions `<x, y, z, w>` with the
//! Hamilton product, Euler angles `R = Rz(θz) Ry(θy) Rx(θx)`.
//! Degenerate input returns [`MathError`], never NaN.

pub mod affine;
pub mod axis;
pub mod error;
pub mod interp;
pub mod interp_path;
pub mod interp_sample;
pub mod matrix;
pub mod quat;
pub mod rotation;

pub use error::{MathError, MathResult};
