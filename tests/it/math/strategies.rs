//! Input generators. Angles lie in [−2π, 2π], vectors and quaternions in bounded boxes;
//! each generator that filters says what it drops.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use glam::{DMat3, DQuat, DVec3, DVec4};
use proptest::prelude::*;

/// Any angle in [−2π, 2π].
pub fn angle() -> impl Strategy<Value = f64> {
    -TAU..=TAU
}

/// A point or vector in the box [−10, 10]³.
pub fn point() -> impl Strategy<Value = DVec3> {
    (-10.0..=10.0, -10.0..=10.0, -10.0..=10.0).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// A rotation axis (not normalised) of length in [0.1, ~17]: mostly general directions,
/// some along ±x, ±y, ±z, and some within 1e-14..1e-6 of the x axis, where the alignment
/// angles switch to their `d = 0` branch. Axes shorter than 0.1 are filtered out (they
/// are the degenerate inputs of `degenerate.rs`).
pub fn axis() -> impl Strategy<Value = DVec3> {
    let general = point().prop_filter("axis shorter than 0.1", |v| v.length() >= 0.1);
    let coordinate = (0usize..6, 0.1..=10.0).prop_map(|(i, len)| {
        [
            DVec3::X,
            DVec3::NEG_X,
            DVec3::Y,
            DVec3::NEG_Y,
            DVec3::Z,
            DVec3::NEG_Z,
        ][i] * len
    });
    let near_x = (
        prop::bool::ANY,
        -14.0..=-6.0f64,
        -1.0..=1.0f64,
        -1.0..=1.0f64,
    )
        .prop_map(|(neg, exponent, y, z)| {
            let tiny = 10f64.powf(exponent);
            DVec3::new(if neg { -1.0 } else { 1.0 }, y * tiny, z * tiny)
        });
    prop_oneof![6 => general, 2 => coordinate, 2 => near_x]
}

/// Any quaternion (not normalised) with components in [−5, 5] and |q| ≥ 0.1
/// (shorter ones are filtered out: they are the degenerate inputs).
pub fn any_quat() -> impl Strategy<Value = DQuat> {
    (-5.0..=5.0, -5.0..=5.0, -5.0..=5.0, -5.0..=5.0)
        .prop_map(|(x, y, z, w)| DQuat::from_xyzw(x, y, z, w))
        .prop_filter("|q| < 0.1", |q| q.length() >= 0.1)
}

/// A unit quaternion: mostly uniform directions, some rotations by an angle within
/// 1e-15..1e-1 of 0 or of 2π (q near +1 or −1), and some exact half turns (w = 0 up to
/// rounding).
pub fn unit_quat() -> impl Strategy<Value = DQuat> {
    let general = any_quat().prop_map(DQuat::normalize);
    let near_identity = (axis(), -15.0..=-1.0f64, prop::bool::ANY).prop_map(|(a, e, minus)| {
        let small = 10f64.powf(e);
        let theta = if minus { TAU - small } else { small };
        DQuat::from_axis_angle(a.normalize(), theta)
    });
    let half_turn = axis().prop_map(|a| DQuat::from_axis_angle(a.normalize(), PI));
    prop_oneof![6 => general, 3 => near_identity, 1 => half_turn]
}

/// A rotation matrix made by glam from a random axis and angle (an independent oracle).
pub fn rotation_matrix() -> impl Strategy<Value = DMat3> {
    (axis(), angle()).prop_map(|(a, t)| DMat3::from_axis_angle(a.normalize(), t))
}

/// Euler angles `(θx, θy, θz)`: θx, θz anywhere in [−2π, 2π]; θy anywhere in [−2π, 2π],
/// exactly ±π/2 (gimbal lock), or within 1e-15..1e-6 of ±π/2 (near lock).
pub fn euler_angles() -> impl Strategy<Value = DVec3> {
    let any_y = angle();
    let locked = prop::bool::ANY.prop_map(|up| if up { FRAC_PI_2 } else { -FRAC_PI_2 });
    let near_lock =
        (prop::bool::ANY, prop::bool::ANY, -15.0..=-6.0f64).prop_map(|(up, above, e)| {
            let off = if above { 1.0 } else { -1.0 } * 10f64.powf(e);
            if up {
                FRAC_PI_2 + off
            } else {
                -FRAC_PI_2 + off
            }
        });
    let theta_y = prop_oneof![6 => any_y, 2 => locked, 2 => near_lock];
    (angle(), theta_y, angle()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// A number for degenerate-input tests: exactly ±0 often, tiny, subnormal, or ordinary.
pub fn rough_scalar() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => Just(0.0),
        1 => Just(-0.0),
        1 => -1e-12..=1e-12,
        1 => Just(1e-300),
        1 => Just(-1e-310),
        3 => -10.0..=10.0,
    ]
}

pub fn rough_vec3() -> impl Strategy<Value = DVec3> {
    (rough_scalar(), rough_scalar(), rough_scalar()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// Zeros and tiny values as well as unit quaternions, their negatives, and arbitrary ones.
pub fn rough_quat() -> impl Strategy<Value = DQuat> {
    let raw = (
        rough_scalar(),
        rough_scalar(),
        rough_scalar(),
        rough_scalar(),
    )
        .prop_map(|(x, y, z, w)| DQuat::from_vec4(DVec4::new(x, y, z, w)));
    prop_oneof![
        4 => raw,
        2 => unit_quat(),
        1 => unit_quat().prop_map(|q| -q),
        1 => Just(DQuat::IDENTITY),
        1 => Just(-DQuat::IDENTITY),
    ]
}

/// A matrix with rough entries, or a rotation, or a rotation with one entry spoiled.
pub fn rough_mat3() -> impl Strategy<Value = DMat3> {
    let raw = prop::array::uniform9(rough_scalar()).prop_map(|m| DMat3::from_cols_array(&m));
    let spoiled = (rotation_matrix(), 0usize..9, rough_scalar()).prop_map(|(r, i, v)| {
        let mut m = r.to_cols_array();
        m[i] = v;
        DMat3::from_cols_array(&m)
    });
    prop_oneof![raw, rotation_matrix(), spoiled]
}
