//! Rotation about an arbitrary axis, four ways that must agree: the lecture's alignment
//! product, Rodrigues, the quaternion's matrix, and glam (with nalgebra as a fifth).

use glam::{DMat3, DVec3, DVec4};
use nalgebra::{Rotation3, Unit, Vector3};
use proptest::prelude::*;

use gimbal::math::affine::about_pivot;
use gimbal::math::axis::{align, alignment_angles, rodrigues, rot_axis};
use gimbal::math::quat::{from_axis_angle, to_mat3};
use gimbal::math::rotation::{homogeneous, linear, rot_x, rot_y};

use super::strategies::{angle, axis, point};
use super::support::{
    config, mat3_from_nalgebra, mat3_near, mat4_near, near, vec3_near, vec4_near,
};

proptest! {
    #![proptest_config(config())]

    /// `linear(rot_axis(p0, p0 + a, θ)) = rodrigues(a, θ) = to_mat3(from_axis_angle(a, θ))
    /// = DMat3::from_axis_angle(â, θ)`. (p0 + a − p0 is a rounded a; with |a| ≥ 0.1 and
    /// |p0| ≤ 10√3 that moves the axis by ~1e-14 at most.)
    #[test]
    fn four_constructions_of_an_axis_rotation_agree(p0 in point(), a in axis(), theta in angle()) {
        let by_alignment = linear(rot_axis(p0, p0 + a, theta).unwrap());
        let by_rodrigues = rodrigues(a, theta).unwrap();
        let by_quaternion = to_mat3(from_axis_angle(a, theta).unwrap()).unwrap();
        let by_glam = DMat3::from_axis_angle(a.normalize(), theta);
        let na_axis = Unit::new_normalize(Vector3::new(a.x, a.y, a.z));
        let by_nalgebra = mat3_from_nalgebra(*Rotation3::from_axis_angle(&na_axis, theta).matrix());
        prop_assert!(mat3_near(by_alignment, by_glam), "alignment {by_alignment} vs glam {by_glam}");
        prop_assert!(mat3_near(by_rodrigues, by_glam), "Rodrigues {by_rodrigues} vs glam {by_glam}");
        prop_assert!(mat3_near(by_quaternion, by_glam), "quaternion {by_quaternion} vs glam {by_glam}");
        prop_assert!(mat3_near(by_nalgebra, by_glam), "nalgebra {by_nalgebra} vs glam {by_glam}");
    }

    /// The whole 4x4 `rot_axis` is `T(p0) R T(−p0)` and fixes every point of the axis line.
    #[test]
    fn rot_axis_turns_about_the_line_and_fixes_it(
        p0 in point(), a in axis(), theta in angle(), s in -2.0..=2.0f64,
    ) {
        let m = rot_axis(p0, p0 + a, theta).unwrap();
        let pivoted = about_pivot(p0, homogeneous(rodrigues(a, theta).unwrap()));
        prop_assert!(mat4_near(m, pivoted), "{m} vs {pivoted}");
        let on_axis = (p0 + a * s).extend(1.0);
        prop_assert!(vec4_near(m * on_axis, on_axis));
    }

    /// `R x = x cos θ + a (a · x)(1 − cos θ) + (a × x) sin θ` (the vector form in the doc).
    #[test]
    fn rodrigues_matrix_acts_as_its_vector_formula(a in axis(), theta in angle(), x in point()) {
        let u = a.normalize();
        let (s, c) = theta.sin_cos();
        let expected = x * c + u * u.dot(x) * (1.0 - c) + u.cross(x) * s;
        prop_assert!(vec3_near(rodrigues(a, theta).unwrap() * x, expected));
    }

    /// `align(v)` is a rotation taking v̂ to +z; its first step `Rx(θx)` puts v̂ into the
    /// xz-plane at `z = d = √(αy² + αz²) ≥ 0`.
    #[test]
    fn align_takes_the_direction_to_plus_z(v in axis()) {
        let u = v.normalize();
        let m = align(v).unwrap();
        prop_assert!(vec4_near(m * u.extend(0.0), DVec4::Z), "{v} went to {}", m * u.extend(0.0));
        let r = linear(m);
        prop_assert!(mat3_near(r * r.transpose(), DMat3::IDENTITY));
        prop_assert!(near(r.determinant(), 1.0));
        prop_assert_eq!(m.w_axis, DVec4::W);
        let (theta_x, theta_y) = alignment_angles(v).unwrap();
        let in_plane = linear(rot_x(theta_x)) * u;
        prop_assert!(near(in_plane.y, 0.0), "Rx(θx) v̂ = {in_plane}");
        prop_assert!(near(in_plane.z, u.y.hypot(u.z)), "Rx(θx) v̂ = {in_plane}");
        prop_assert!(vec3_near(linear(rot_y(theta_y)) * in_plane, DVec3::Z));
    }
}
