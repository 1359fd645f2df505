//! Rotations about the coordinate axes: `Rᵀ = R⁻¹ = R(−θ)`, `det R = 1`, and the closed
//! forms of their doc comments, against glam's general inverse and nalgebra's `Rotation3`.

use glam::{DMat3, DMat4, DVec3};
use nalgebra::{Rotation3, Unit, Vector3};
use proptest::prelude::*;

use gimbal::math::quat::rows;
use gimbal::math::rotation::{linear, rot_x, rot_y, rot_z};

use super::strategies::angle;
use super::support::{config, mat3_from_nalgebra, mat3_near, mat4_near, near};

/// The closed forms as the doc comments write them (row-major).
fn closed_form(axis: char, theta: f64) -> DMat3 {
    let (s, c) = theta.sin_cos();
    match axis {
        'x' => rows([1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]),
        'y' => rows([c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]),
        _ => rows([c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]),
    }
}

fn check(axis: char, rot: fn(f64) -> DMat4, unit: DVec3, theta: f64) -> Result<(), TestCaseError> {
    let m4 = rot(theta);
    let r = linear(m4);
    let back = rot(-theta);
    prop_assert!(
        mat3_near(r.transpose(), linear(back)),
        "R{axis}ᵀ ≠ R{axis}(−θ)"
    );
    prop_assert!(
        mat4_near(m4.inverse(), back),
        "R{axis}⁻¹ (glam) ≠ R{axis}(−θ)"
    );
    prop_assert!(
        mat4_near(m4 * back, DMat4::IDENTITY),
        "R{axis} R{axis}(−θ) ≠ I"
    );
    prop_assert!(
        mat3_near(r * r.transpose(), DMat3::IDENTITY),
        "R{axis} Rᵀ ≠ I"
    );
    prop_assert!(
        near(r.determinant(), 1.0),
        "det R{axis} = {}",
        r.determinant()
    );
    prop_assert!(
        mat3_near(r, closed_form(axis, theta)),
        "R{axis} ≠ its closed form"
    );
    let na = Rotation3::from_axis_angle(
        &Unit::new_normalize(Vector3::new(unit.x, unit.y, unit.z)),
        theta,
    );
    prop_assert!(
        mat3_near(r, mat3_from_nalgebra(*na.matrix())),
        "R{axis} ≠ nalgebra"
    );
    // A rotation is linear: the homogeneous matrix has no translation and keeps w.
    prop_assert_eq!(m4.w_axis, glam::DVec4::W);
    prop_assert_eq!(m4.row(3), glam::DVec4::W);
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn rot_x_is_orthogonal_with_inverse_at_minus_theta(theta in angle()) {
        check('x', rot_x, DVec3::X, theta)?;
    }

    #[test]
    fn rot_y_is_orthogonal_with_inverse_at_minus_theta(theta in angle()) {
        check('y', rot_y, DVec3::Y, theta)?;
    }

    #[test]
    fn rot_z_is_orthogonal_with_inverse_at_minus_theta(theta in angle()) {
        check('z', rot_z, DVec3::Z, theta)?;
    }
}
