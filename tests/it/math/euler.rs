//! Euler angles `R = Rz(θz) Ry(θy) Rx(θx)`: the matrix against glam and its closed form,
//! the quaternion against glam, and `euler(to_euler(R)) = R` including at gimbal lock.

use std::f64::consts::{FRAC_PI_2, PI};

use glam::{DMat3, DQuat, DVec3, EulerRot};
use proptest::prelude::*;

use gimbal::math::quat::{from_euler, rows, to_mat3};
use gimbal::math::rotation::{euler, linear, to_euler};

use super::strategies::{euler_angles, rotation_matrix};
use super::support::{angle_diff, config, mat3_near, near, same_rotation};

/// The closed form of `euler`'s doc comment (row-major).
fn closed_form(a: DVec3) -> DMat3 {
    let (sx, cx) = a.x.sin_cos();
    let (sy, cy) = a.y.sin_cos();
    let (sz, cz) = a.z.sin_cos();
    rows(
        [cy * cz, sx * sy * cz - cx * sz, cx * sy * cz + sx * sz],
        [cy * sz, sx * sy * sz + cx * cz, cx * sy * sz - sx * cz],
        [-sy, sx * cy, cx * cy],
    )
}

/// `to_euler`'s documented ranges: θy in [−π/2, π/2], θx and θz in [−π, π].
fn in_ranges(b: DVec3) -> bool {
    (-PI..=PI).contains(&b.x)
        && (-FRAC_PI_2..=FRAC_PI_2).contains(&b.y)
        && (-PI..=PI).contains(&b.z)
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn euler_matches_glam_and_its_closed_form(a in euler_angles()) {
        let r = linear(euler(a));
        let glam = DMat3::from_euler(EulerRot::ZYX, a.z, a.y, a.x);
        prop_assert!(mat3_near(r, glam), "{r} vs glam {glam}");
        prop_assert!(mat3_near(r, closed_form(a)));
    }

    #[test]
    fn euler_quaternion_matches_glam_and_the_matrix(a in euler_angles()) {
        let q = from_euler(a);
        let glam = DQuat::from_euler(EulerRot::ZYX, a.z, a.y, a.x);
        prop_assert!(same_rotation(q, glam), "{q} vs glam {glam}");
        prop_assert!(mat3_near(to_mat3(q).unwrap(), linear(euler(a))));
    }

    /// `euler(to_euler(R)) = R` for R = euler(a), θy at, near and away from ±π/2.
    #[test]
    fn to_euler_reproduces_the_euler_matrix(a in euler_angles()) {
        let r = linear(euler(a));
        let b = to_euler(r);
        prop_assert!(in_ranges(b), "{b} out of range");
        prop_assert!(mat3_near(linear(euler(b)), r), "{a} → {b}: {} vs {r}", linear(euler(b)));
    }

    /// The same for rotations that were never built from Euler angles.
    #[test]
    fn to_euler_reproduces_any_rotation(r in rotation_matrix()) {
        let b = to_euler(r);
        prop_assert!(in_ranges(b), "{b} out of range");
        prop_assert!(mat3_near(linear(euler(b)), r), "{b}: {} vs {r}", linear(euler(b)));
    }

    /// Exactly at gimbal lock only `θz ∓ θx` is determined; the documented choice is θx = 0.
    #[test]
    fn gimbal_lock_puts_the_turn_into_theta_z(
        up in any::<bool>(), x in -2.0 * PI..=2.0 * PI, z in -2.0 * PI..=2.0 * PI,
    ) {
        let (y, sign) = if up { (FRAC_PI_2, 1.0) } else { (-FRAC_PI_2, -1.0) };
        let b = to_euler(linear(euler(DVec3::new(x, y, z))));
        prop_assert_eq!(b.x, 0.0);
        prop_assert!(near(b.y, y), "θy = {}", b.y);
        prop_assert!(near(angle_diff(b.z, z - sign * x), 0.0), "θz = {} for {}", b.z, z - sign * x);
    }

    /// Away from lock (cos θy ≥ 1e-3) and inside the ranges, the angles themselves come back
    /// (compared as turns, so θx = π and −π count as equal).
    #[test]
    fn to_euler_recovers_principal_angles(
        x in -PI..=PI,
        y in (-FRAC_PI_2..=FRAC_PI_2).prop_filter("near gimbal lock", |y: &f64| y.cos() >= 1e-3),
        z in -PI..=PI,
    ) {
        let b = to_euler(linear(euler(DVec3::new(x, y, z))));
        prop_assert!(near(angle_diff(b.x, x), 0.0), "θx {} vs {x}", b.x);
        prop_assert!(near(b.y, y), "θy {} vs {y}", b.y);
        prop_assert!(near(angle_diff(b.z, z), 0.0), "θz {} vs {z}", b.z);
    }
}
