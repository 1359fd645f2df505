//! `exp` and `log` are inverse: `exp(log q) = q` for unit q, `log(exp p) = p` for pure p
//! with |p| < π (beyond π, `log` returns the equivalent angle in [0, π]).

use std::f64::consts::PI;

use glam::DQuat;
use proptest::prelude::*;

use gimbal::math::quat::{exp, from_axis_angle, log, mul, norm, vector_part};

use super::strategies::{axis, unit_quat};
use super::support::{config, near, quat_near};

/// A pure quaternion `<a r, 0>` with unit a and r in [0, π): uniform in r, or within
/// 1e-15..1e-1 of 0 or of π (just below π the vector part of `exp p` is tiny while w ≈ −1).
fn pure_below_pi() -> impl Strategy<Value = DQuat> {
    let r = prop_oneof![
        4 => 0.0..PI,
        3 => (-15.0..=-1.0f64).prop_map(|e| 10f64.powf(e)),
        3 => (-15.0..=-1.0f64).prop_map(|e| PI - 10f64.powf(e)),
    ];
    (axis(), r).prop_map(|(a, r)| {
        let v = a.normalize() * r;
        DQuat::from_xyzw(v.x, v.y, v.z, 0.0)
    })
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn exp_of_log_is_the_unit_quaternion(q in unit_quat()) {
        let l = log(q).unwrap();
        prop_assert_eq!(l.w, 0.0);
        prop_assert!(vector_part(l).length() <= PI * (1.0 + 1e-15), "|log q| = {}", vector_part(l).length());
        prop_assert!(quat_near(exp(l), q), "exp(log {q}) = {}", exp(l));
    }

    #[test]
    fn log_of_exp_is_the_pure_quaternion(p in pure_below_pi()) {
        let e = exp(p);
        prop_assert!(near(norm(e), 1.0));
        let back = log(e).unwrap();
        prop_assert!(quat_near(back, p), "log(exp {p}) = {back}");
    }

    /// The lecture's `exp(<a θ, 0>) = <a sin θ, cos θ>`: half of the axis-angle quaternion
    /// angle, `exp(<a θ/2, 0>) = from_axis_angle(a, θ)`, and a scalar part scales by `e^s`.
    #[test]
    fn exp_of_pure_half_angle_is_the_axis_angle_quaternion(
        a in axis(), theta in -2.0 * PI..=2.0 * PI, s in -2.0..=2.0f64,
    ) {
        let v = a.normalize() * (theta / 2.0);
        let q = from_axis_angle(a, theta).unwrap();
        prop_assert!(quat_near(exp(DQuat::from_xyzw(v.x, v.y, v.z, 0.0)), q));
        let scaled = exp(DQuat::from_xyzw(v.x, v.y, v.z, s));
        prop_assert!(quat_near(scaled, q * s.exp()));
        // exp(p + s) = e^s exp(p) because the scalar commutes with everything.
        prop_assert!(quat_near(scaled, mul(exp(DQuat::from_xyzw(0.0, 0.0, 0.0, s)), q)));
    }
}
