//! Quaternion ↔ matrix, rotating vectors, and axis/angle extraction.

use glam::{DMat3, DQuat};
use proptest::prelude::*;

use gimbal::math::MathError;
use gimbal::math::error::ZERO_LENGTH;
use gimbal::math::quat::{
    from_axis_angle, from_mat3, mul, norm, rotate, to_axis_angle, to_mat3, to_mat3_homogeneous,
    to_mat3_reduced, vector_part,
};

use super::strategies::{any_quat, point, rotation_matrix, unit_quat};
use super::support::{config, mat3_near, near, quat_near, same_rotation, vec3_near};

proptest! {
    #![proptest_config(config())]

    /// `to_mat3(from_mat3(R)) = R`; the quaternion is unit with w ≥ 0 and is glam's up to sign.
    #[test]
    fn matrix_to_quaternion_and_back(r in rotation_matrix()) {
        let q = from_mat3(r).unwrap();
        prop_assert!(near(norm(q), 1.0));
        prop_assert!(q.w >= 0.0, "scalar part {} < 0", q.w);
        prop_assert!(same_rotation(q, DQuat::from_mat3(&r)), "{q} vs glam {}", DQuat::from_mat3(&r));
        prop_assert!(mat3_near(to_mat3(q).unwrap(), r), "{} vs {r}", to_mat3(q).unwrap());
    }

    /// `from_mat3(to_mat3(q)) = ±q / |q|`, for unit and non-unit q.
    #[test]
    fn quaternion_to_matrix_and_back(q in prop_oneof![unit_quat(), any_quat()]) {
        let back = from_mat3(to_mat3(q).unwrap()).unwrap();
        let unit = q.normalize();
        prop_assert!(same_rotation(back, unit), "{back} vs ±{unit}");
    }

    /// `to_mat3(q)` is a rotation for any non-zero q, equal to glam's matrix of q/|q|; the
    /// lecture's general form is `|q|²` times it, and the reduced form equals it for unit q.
    #[test]
    fn matrix_forms_agree(q in any_quat(), u in unit_quat()) {
        let r = to_mat3(q).unwrap();
        prop_assert!(mat3_near(r, DMat3::from_quat(q.normalize())));
        prop_assert!(mat3_near(r * r.transpose(), DMat3::IDENTITY));
        prop_assert!(near(r.determinant(), 1.0));
        prop_assert!(mat3_near(to_mat3_homogeneous(q), r * q.length_squared()));
        prop_assert!(mat3_near(to_mat3_reduced(u), to_mat3(u).unwrap()));
    }

    /// `rotate(q, v) = to_mat3(q) v = glam (q/|q|) v` for non-unit q; lengths are kept and
    /// `q r` rotates by r first, then by q.
    #[test]
    fn rotate_matches_matrix_and_glam(q in any_quat(), r in any_quat(), v in point()) {
        let ours = rotate(q, v).unwrap();
        prop_assert!(vec3_near(ours, to_mat3(q).unwrap() * v), "{ours} vs matrix");
        prop_assert!(vec3_near(ours, q.normalize() * v), "{ours} vs glam {}", q.normalize() * v);
        prop_assert!(near(ours.length(), v.length()));
        let composed = rotate(mul(q, r), v).unwrap();
        prop_assert!(vec3_near(composed, rotate(q, rotate(r, v).unwrap()).unwrap()));
    }

    /// `from_axis_angle(to_axis_angle(q))` is q itself (θ in [0, 2π] keeps the sign of w);
    /// only a q whose vector part is below 1e-12 |q| is refused, as the identity.
    #[test]
    fn axis_angle_round_trip(q in unit_quat()) {
        match to_axis_angle(q) {
            Ok((a, theta)) => {
                prop_assert!(near(a.length(), 1.0));
                prop_assert!((0.0..=std::f64::consts::TAU).contains(&theta));
                prop_assert!(quat_near(from_axis_angle(a, theta).unwrap(), q));
            }
            Err(e) => {
                prop_assert_eq!(e, MathError::IdentityHasNoAxis);
                prop_assert!(vector_part(q).length() <= ZERO_LENGTH * norm(q));
            }
        }
    }
}
