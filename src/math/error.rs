//! The one error type of the math layer: degenerate input, worded for a student.

use thiserror::Error;

/// Why a transformation could not be computed. Every variant is an input the
/// formula has no answer for (it would otherwise produce NaN or infinity).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MathError {
    /// A rotation axis or direction of (near) zero length.
    #[error("{what} is a zero vector, so it has no direction")]
    ZeroVector { what: &'static str },
    /// The inverse or normalisation of the zero quaternion.
    #[error("the zero quaternion <0, 0, 0, 0> has no {what}")]
    ZeroQuaternion { what: &'static str },
    /// A matrix whose determinant is (near) zero.
    #[error("the matrix is singular ({}), so it has no inverse", determinant(*.det))]
    SingularMatrix { det: f64 },
    /// A scale factor of zero squashes space flat; it cannot be undone. A factor too close
    /// to zero for `1 / s` to be a finite f64 counts as zero.
    #[error(
        "scale factor {axis} is zero (or too close to zero to invert), so the scale cannot be undone"
    )]
    ZeroScale { axis: char },
    /// The identity rotation turns by 0 about every axis.
    #[error("the identity rotation has no axis (every axis works for angle 0)")]
    IdentityHasNoAxis,
    /// `log` is defined here for unit quaternions only.
    #[error("log needs a unit quaternion, but |q| = {}; normalise it first", short(*.norm))]
    NotUnit { norm: f64 },
    /// `log(−1)` has no single answer: `exp(<a π, 0>) = −1` for every unit axis a.
    #[error("log of <0, 0, 0, −1> is not unique: <a π, 0> works for every unit axis a")]
    LogOfMinusOne,
    /// A matrix that is not orthonormal with determinant 1.
    #[error("the matrix is not a rotation (its columns are not orthonormal with det 1)")]
    NotRotation,
    /// The raw SLERP of q and −q: the great circle between them is not unique.
    #[error(
        "the keys are antipodal (q1·q2 = {}): SLERP has no unique path; negate one key or use slerp_short",
        short(*.dot)
    )]
    AntipodalKeys { dot: f64 },
    /// An interpolation method over a chain of keys needs this many keys.
    #[error("{method} needs at least {needed} key orientations, but there are {got}")]
    TooFewKeys {
        method: &'static str,
        needed: usize,
        got: usize,
    },
    /// Keys `index` and `index + 1` (from 0) of a chain are `q` and `−q`, used as given.
    /// The message numbers them from 1, as the lessons and the explorer do.
    #[error(
        "keys {} and {} are antipodal (q·q' = {}): the same rotation, with no shorter way between them (LERP passes through zero, SLERP has no unique arc); negate one or enforce the shortest path",
        .index + 1,
        .index + 2,
        short(*.dot)
    )]
    AntipodalNeighbours { index: usize, dot: f64 },
    /// A NaN or infinite input.
    #[error("{what} is not a finite number")]
    NotFinite { what: &'static str },
    /// A spline needs at least one key.
    #[error("an interpolation needs at least one key orientation")]
    NoKeys,
    /// The lecture's shear `H_xy(θ)` needs `cot θ`, undefined where `sin θ = 0`.
    #[error("H_xy(θ) is undefined at θ = {}° (cot θ has a pole where sin θ = 0): the shear is infinite", short(theta.to_degrees()))]
    ShearUndefined { theta: f64 },
    /// `tan θ` where `cos θ = 0`, `cot θ` where `sin θ = 0`: a pole.
    #[error("{function} θ is undefined at θ = {}° ({zero} = 0, a pole)", short(theta.to_degrees()))]
    Pole {
        function: &'static str,
        theta: f64,
        zero: &'static str,
    },
}

/// A singular matrix's determinant for a message; one too large or small for f64 (of a
/// matrix with huge entries) is described relative to the entries.
fn determinant(det: f64) -> String {
    if det.is_finite() {
        format!("determinant {}", short(det))
    } else {
        "its determinant is zero relative to the size of its entries".into()
    }
}

/// A number in a message, in at most 15 characters: `0`, `1.5e-14`, `2`, `-123456.5`.
pub fn short(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        format!("{}", (x * 1e6).round() / 1e6)
    } else {
        format!("{x:.2e}")
    }
}

/// Result of a math-layer operation.
pub type MathResult<T> = Result<T, MathError>;

/// Below this length a vector counts as zero.
pub const ZERO_LENGTH: f64 = 1e-12;

/// How far `|q|` may be from 1 for `log` to accept `q` as a unit quaternion.
pub const UNIT_TOLERANCE: f64 = 1e-6;
