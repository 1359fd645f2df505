//! Comparison helpers: agreement to `TOL`, scaled by the size of the values compared.

use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};
use proptest::test_runner::{Config, FileFailurePersistence};

/// The agreement every property asks for.
pub const TOL: f64 = 1e-12;

/// Cases per property: four times the required floor of 1000; the whole suite still runs
/// in a few seconds.
pub const CASES: u32 = 4096;

/// `CASES` cases for every property. Failing inputs are kept in
/// `tests/it/math/*.regressions` beside the property's file and tried first on the
/// next run (proptest's default would keep them under `tests/proptest-regressions/`,
/// beside the `main.rs` it finds above the file).
pub fn config() -> Config {
    Config {
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("regressions"))),
        ..Config::with_cases(CASES)
    }
}

/// Largest absolute entry of a slice.
fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Every entry of `a` within `TOL · max(1, max|a|, max|b|)` of `b`: absolute for values
/// of size ≤ 1 (rotation matrices, unit quaternions), relative to the whole object for
/// bigger ones (rounding in a sum of products is relative to its largest terms, not to
/// an entry that happens to cancel).
pub fn slices_near(a: &[f64], b: &[f64]) -> bool {
    assert_eq!(a.len(), b.len());
    let scale = 1f64.max(max_abs(a)).max(max_abs(b));
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= TOL * scale)
}

pub fn near(a: f64, b: f64) -> bool {
    slices_near(&[a], &[b])
}

pub fn vec3_near(a: DVec3, b: DVec3) -> bool {
    slices_near(&a.to_array(), &b.to_array())
}

pub fn vec4_near(a: DVec4, b: DVec4) -> bool {
    slices_near(&a.to_array(), &b.to_array())
}

pub fn mat3_near(a: DMat3, b: DMat3) -> bool {
    slices_near(&a.to_cols_array(), &b.to_cols_array())
}

pub fn mat4_near(a: DMat4, b: DMat4) -> bool {
    slices_near(&a.to_cols_array(), &b.to_cols_array())
}

pub fn quat_near(a: DQuat, b: DQuat) -> bool {
    vec4_near(DVec4::from(a), DVec4::from(b))
}

/// `a` equals `b` or `−b`: the same rotation.
pub fn same_rotation(a: DQuat, b: DQuat) -> bool {
    quat_near(a, b) || quat_near(a, -b)
}

/// `a − b` wrapped into (−π, π]: the difference of two angles as turns.
pub fn angle_diff(a: f64, b: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let d = (a - b).rem_euclid(TAU);
    if d > PI { d - TAU } else { d }
}

/// Every entry finite (no NaN, no infinity).
pub fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// A glam quaternion as nalgebra's (whose constructor is scalar-first: `new(w, i, j, k)`).
pub fn to_nalgebra(q: DQuat) -> nalgebra::Quaternion<f64> {
    nalgebra::Quaternion::new(q.w, q.x, q.y, q.z)
}

/// A nalgebra quaternion back as glam's `<x, y, z, w>`.
pub fn from_nalgebra(q: nalgebra::Quaternion<f64>) -> DQuat {
    DQuat::from_xyzw(q.i, q.j, q.k, q.w)
}

/// A nalgebra 3x3 matrix as glam's (both store columns; indexed here by row, column).
pub fn mat3_from_nalgebra(m: nalgebra::Matrix3<f64>) -> DMat3 {
    // Column-major index i: column i / 3, row i % 3.
    DMat3::from_cols_array(&std::array::from_fn(|i| m[(i % 3, i / 3)]))
}
