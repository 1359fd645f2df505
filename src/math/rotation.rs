//! Rotations about the coordinate axes and Euler angles `R = Rz(θz) Ry(θy) Rx(θx)`.
//!
//! Right-handed axes, column vectors, radians: a positive angle turns
//! counter-clockwise seen from the tip of the axis.

use glam::{DMat3, DMat4, DVec3};

/// `Rx(θ)`: `y' = y cos θ − z sin θ`, `z' = y sin θ + z cos θ`, `x' = x`.
///
/// ```text
/// [1   0      0    0]
/// [0 cos θ −sin θ  0]
/// [0 sin θ  cos θ  0]
/// [0   0      0    1]
/// ```
pub fn rot_x(theta: f64) -> DMat4 {
    DMat4::from_rotation_x(theta)
}

/// `Ry(θ)`: `x' = x cos θ + z sin θ`, `z' = −x sin θ + z cos θ`, `y' = y`.
///
/// ```text
/// [ cos θ 0 sin θ 0]
/// [   0   1   0   0]
/// [−sin θ 0 cos θ 0]
/// [   0   0   0   1]
/// ```
pub fn rot_y(theta: f64) -> DMat4 {
    DMat4::from_rotation_y(theta)
}

/// `Rz(θ)`: `x' = x cos θ − y sin θ`, `y' = x sin θ + y cos θ`, `z' = z`.
///
/// ```text
/// [cos θ −sin θ 0 0]
/// [sin θ  cos θ 0 0]
/// [  0      0   1 0]
/// [  0      0   0 1]
/// ```
pub fn rot_z(theta: f64) -> DMat4 {
    DMat4::from_rotation_z(theta)
}

/// The upper-left 3x3 block of a homogeneous matrix (its linear part).
pub fn linear(m: DMat4) -> DMat3 {
    DMat3::from_mat4(m)
}

/// A 3x3 linear map as a 4x4 homogeneous matrix (no translation).
pub fn homogeneous(m: DMat3) -> DMat4 {
    DMat4::from_mat3(m)
}

/// The lecture's Euler angles: `R = Rz(θz) Ry(θy) Rx(θx)` with `angles = (θx, θy, θz)`.
/// Applied to a column vector, x turns first, then y, then z (about the fixed axes).
///
/// ```text
/// [cy·cz  sx·sy·cz − cx·sz  cx·sy·cz + sx·sz]
/// [cy·sz  sx·sy·sz + cx·cz  cx·sy·sz − sx·cz]
/// [ −sy        sx·cy             cx·cy      ]
/// ```
pub fn euler(angles: DVec3) -> DMat4 {
    rot_z(angles.z) * rot_y(angles.y) * rot_x(angles.x)
}

/// Below this `cos θy` the extraction treats the matrix as gimbal-locked. It is a few hundred
/// ulps of 1: only where `r21`, `r22` (both `cos θy` times something) are down at rounding
/// noise is θx left undetermined; ignoring them costs at most `2 cos θy < 2e-14` per entry.
pub const GIMBAL_LOCK_COS: f64 = 1e-14;

/// Euler angles `(θx, θy, θz)` with `R = Rz(θz) Ry(θy) Rx(θx)`, for a rotation matrix `r`.
///
/// `θy = atan2(−r20, √(r00² + r10²))` lies in [−π/2, π/2]; `θx = atan2(r21, r22)`;
/// `θz` is then solved from the remaining entries with θx known
/// (`θz = atan2(sin θx·r02 − cos θx·r01, cos θx·r11 − sin θx·r12)`), so `euler(to_euler(R)) = R`
/// holds to rounding even near gimbal lock.
///
/// At gimbal lock (`cos θy < 1e-14`, θy = ±90°) only `θz ∓ θx` is determined; the documented
/// choice is `θx = 0`, with the whole turn about the vertical put into θz.
pub fn to_euler(r: DMat3) -> DVec3 {
    // glam indexes [column][row]; name entries by (row, column).
    let e = |row: usize, col: usize| r.col(col)[row];
    let cos_y = e(0, 0).hypot(e(1, 0));
    let theta_y = (-e(2, 0)).atan2(cos_y);
    let theta_x = if cos_y < GIMBAL_LOCK_COS {
        0.0
    } else {
        e(2, 1).atan2(e(2, 2))
    };
    let (sx, cx) = theta_x.sin_cos();
    let theta_z = (sx * e(0, 2) - cx * e(0, 1)).atan2(cx * e(1, 1) - sx * e(1, 2));
    DVec3::new(theta_x, theta_y, theta_z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec4;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn rz_90_takes_x_to_y() {
        let p = rot_z(FRAC_PI_2) * DVec4::new(1.0, 0.0, 0.0, 1.0);
        assert!(p.abs_diff_eq(DVec4::new(0.0, 1.0, 0.0, 1.0), 1e-15));
    }

    #[test]
    fn rx_90_takes_y_to_z_and_ry_90_takes_z_to_x() {
        let p = rot_x(FRAC_PI_2) * DVec4::Y;
        assert!(p.abs_diff_eq(DVec4::Z, 1e-15));
        let q = rot_y(FRAC_PI_2) * DVec4::Z;
        assert!(q.abs_diff_eq(DVec4::X, 1e-15));
    }

    #[test]
    fn euler_order_is_z_after_y_after_x() {
        let a = DVec3::new(0.3, -0.4, 1.1);
        let by_hand = rot_z(a.z) * rot_y(a.y) * rot_x(a.x);
        assert!(euler(a).abs_diff_eq(by_hand, 0.0));
        let reversed = rot_x(a.x) * rot_y(a.y) * rot_z(a.z);
        assert!(!euler(a).abs_diff_eq(reversed, 1e-3));
    }

    #[test]
    fn to_euler_inverts_euler_away_from_lock() {
        let a = DVec3::new(0.3, -0.4, 1.1);
        assert!(to_euler(linear(euler(a))).abs_diff_eq(a, 1e-12));
    }

    #[test]
    fn to_euler_reproduces_matrices_just_past_gimbal_lock() {
        // Regression: with the lock threshold at cos θy < 1e-12, θy = 90° + 5.8e-13 (cos θy < 0)
        // was forced to θx = 0 and came back as θy = 90° − 5.8e-13, so euler(to_euler(R))
        // missed R by 2 |cos θy| ≈ 1.2e-12. Found by tests/it/math (euler).
        for y in [
            FRAC_PI_2 + 5.8e-13,
            FRAC_PI_2 - 5e-13,
            -FRAC_PI_2 + 9e-13,
            -FRAC_PI_2 - 3e-13,
        ] {
            let r = linear(euler(DVec3::new(0.7, y, -0.3)));
            let back = to_euler(r);
            assert!(
                linear(euler(back)).abs_diff_eq(r, 1e-15),
                "θy = {y}: {back}"
            );
        }
    }

    #[test]
    fn gimbal_lock_puts_the_turn_into_theta_z() {
        for sign in [1.0, -1.0] {
            let a = DVec3::new(0.5, sign * FRAC_PI_2, 0.2);
            let r = linear(euler(a));
            let back = to_euler(r);
            assert_eq!(back.x, 0.0);
            assert!((back.y - a.y).abs() < 1e-7);
            assert!(linear(euler(back)).abs_diff_eq(r, 1e-12));
        }
    }
}
