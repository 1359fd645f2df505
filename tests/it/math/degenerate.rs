//! Degenerate input gives `Err`, never NaN: on inputs full of zeros, tiny and subnormal
//! numbers, every fallible function returns `Err` exactly when its input is degenerate as
//! its doc comment says, and otherwise a finite result; the infallible ones stay finite.

// The conditions mirror the library's own `!(x > limit)` tests, which are true for NaN too.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use glam::{DMat3, DMat4, DQuat, DVec3};
use proptest::prelude::*;

use gimbal::math::MathResult;
use gimbal::math::affine::{cot, scale_inverse, shear_xy};
use gimbal::math::axis::{align, alignment_angles, rodrigues, rot_axis, unit};
use gimbal::math::error::{UNIT_TOLERANCE, ZERO_LENGTH};
use gimbal::math::interp::{
    angle_between, nlerp, slerp, slerp_short, squad, squad_spline, squad_tangent,
};
use gimbal::math::quat::{
    angle, exp, from_axis_angle, from_mat3, inverse, log, normalize, rotate, to_axis_angle, to_mat3,
};
use gimbal::math::rotation::to_euler;

use super::strategies::{angle as any_angle, rough_mat3, rough_quat, rough_scalar, rough_vec3};
use super::support::all_finite;

/// Values whose every number can be checked for finiteness.
trait Numbers {
    fn numbers(&self) -> Vec<f64>;
}

impl Numbers for f64 {
    fn numbers(&self) -> Vec<f64> {
        vec![*self]
    }
}

impl Numbers for DVec3 {
    fn numbers(&self) -> Vec<f64> {
        self.to_array().to_vec()
    }
}

impl Numbers for DQuat {
    fn numbers(&self) -> Vec<f64> {
        self.to_array().to_vec()
    }
}

impl Numbers for DMat3 {
    fn numbers(&self) -> Vec<f64> {
        self.to_cols_array().to_vec()
    }
}

impl Numbers for DMat4 {
    fn numbers(&self) -> Vec<f64> {
        self.to_cols_array().to_vec()
    }
}

impl<A: Numbers, B: Numbers> Numbers for (A, B) {
    fn numbers(&self) -> Vec<f64> {
        let mut v = self.0.numbers();
        v.extend(self.1.numbers());
        v
    }
}

/// `Err`, or `Ok` with every number finite.
fn err_or_finite<T: Numbers + std::fmt::Debug>(
    what: &str,
    r: &MathResult<T>,
) -> Result<(), TestCaseError> {
    if let Ok(v) = r {
        prop_assert!(all_finite(&v.numbers()), "{what} gave {v:?}");
    }
    Ok(())
}

/// `Err` exactly when `degenerate`, and a finite result otherwise.
fn err_iff<T: Numbers + std::fmt::Debug>(
    what: &str,
    degenerate: bool,
    r: &MathResult<T>,
) -> Result<(), TestCaseError> {
    prop_assert_eq!(r.is_err(), degenerate, "{}: {:?}", what, r);
    err_or_finite(what, r)
}

fn is_rotation(m: DMat3) -> bool {
    let off = (m.transpose() * m - DMat3::IDENTITY)
        .to_cols_array()
        .iter()
        .fold(0.0f64, |a, v| a.max(v.abs()));
    off <= 1e-6 && (m.determinant() - 1.0).abs() <= 1e-6
}

proptest! {
    #![proptest_config(super::support::config())]

    #[test]
    fn vector_inputs(v in rough_vec3(), p0 in rough_vec3(), theta in any_angle()) {
        let zero = !(v.length() > ZERO_LENGTH);
        err_iff("unit", zero, &unit(v, "v"))?;
        err_iff("alignment_angles", zero, &alignment_angles(v).map(|(a, b)| DVec3::new(a, b, 0.0)))?;
        err_iff("align", zero, &align(v))?;
        err_iff("rodrigues", zero, &rodrigues(v, theta))?;
        err_iff("from_axis_angle", zero, &from_axis_angle(v, theta))?;
        let p1 = p0 + v;
        err_iff("rot_axis", !((p1 - p0).length() > ZERO_LENGTH), &rot_axis(p0, p1, theta))?;
        // Zero, or so small (subnormal) that 1/s overflows.
        let flat = v.to_array().iter().any(|c| !(c.abs() >= f64::MIN_POSITIVE));
        err_iff("scale_inverse", flat, &scale_inverse(v))?;
    }

    #[test]
    fn scalar_inputs(x in prop_oneof![rough_scalar(), any_angle(), Just(std::f64::consts::PI)]) {
        err_iff("cot", x.sin().abs() < 1e-15, &cot(x))?;
        err_iff("shear_xy", x.sin().abs() < 1e-15, &shear_xy(x))?;
    }

    #[test]
    fn quaternion_inputs(q in rough_quat(), v in rough_vec3()) {
        let n = q.length();
        let zero = !(n > ZERO_LENGTH);
        err_iff("normalize", zero, &normalize(q))?;
        err_iff("inverse", zero, &inverse(q))?;
        err_iff("to_mat3", zero, &to_mat3(q))?;
        err_iff("rotate", zero, &rotate(q, v))?;
        err_or_finite("to_axis_angle", &to_axis_angle(q))?;
        prop_assert!(to_axis_angle(q).is_err() || !zero);
        let l = log(q);
        if !((n - 1.0).abs() <= UNIT_TOLERANCE) {
            prop_assert!(l.is_err(), "log of |q| = {n}: {l:?}");
        }
        err_or_finite("log", &l)?;
        prop_assert!(all_finite(&exp(q).numbers()), "exp({q})");
        prop_assert!(angle(q).is_finite(), "angle({q})");
    }

    #[test]
    fn matrix_inputs(m in rough_mat3()) {
        err_iff("from_mat3", !is_rotation(m), &from_mat3(m))?;
        prop_assert!(all_finite(&to_euler(m).numbers()), "to_euler({m})");
    }

    #[test]
    fn interpolation_inputs(
        q1 in rough_quat(), q2 in rough_quat(), a1 in rough_quat(), a2 in rough_quat(),
        t in prop_oneof![rough_scalar(), 0.0..=1.0f64],
        s in prop_oneof![rough_scalar(), -1.0..=4.0f64],
    ) {
        prop_assert!(angle_between(q1, q2).is_finite());
        err_or_finite("nlerp", &nlerp(q1, q2, t))?;
        err_or_finite("slerp", &slerp(q1, q2, t))?;
        err_or_finite("slerp_short", &slerp_short(q1, q2, t))?;
        err_or_finite("squad", &squad(q1, q2, a1, a2, t))?;
        err_or_finite("squad_tangent", &squad_tangent(q1, q2, a1))?;
        let keys = [q1, q2, a1, a2];
        for n in 0..=keys.len() {
            let r = squad_spline(&keys[..n], s);
            if n == 0 {
                prop_assert!(r.is_err());
            }
            err_or_finite("squad_spline", &r)?;
        }
    }
}
