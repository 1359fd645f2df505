//! SLERP against glam's `DQuat::slerp`, SLERP near parallel keys against the exact arc,
//! and SQUAD of evenly spaced keys about one axis against SLERP.

use glam::{DQuat, DVec3};
use proptest::prelude::*;

use gimbal::math::interp::{angle_between, slerp, slerp_short, squad, squad_spline, squad_tangent};
use gimbal::math::quat::{dot, from_axis_angle, mul};

use super::strategies::{angle, axis, unit_quat};
use super::support::{config, near, quat_near, same_rotation};

/// glam's `slerp` takes θ from `acos(q1 · q2)`, which loses precision as the keys become
/// parallel (an error of ~1e-16/θ in θ), and switches to normalised LERP above
/// `dot > 1 − ε`. Pairs with |q1 · q2| ≥ 0.9995 (keys within ~3.6° as rotations) are therefore
/// not compared with glam; `slerp_near_parallel_keys_follows_the_exact_arc` covers them.
const GLAM_DOT_LIMIT: f64 = 0.9995;

fn key_pair_for_glam() -> impl Strategy<Value = (DQuat, DQuat)> {
    (unit_quat(), unit_quat()).prop_filter("keys nearly parallel for glam's acos", |(a, b)| {
        dot(*a, *b).abs() < GLAM_DOT_LIMIT
    })
}

proptest! {
    #![proptest_config(config())]

    /// The lecture's raw SLERP equals glam's where glam does not flip (q1 · q2 ≥ 0).
    #[test]
    fn slerp_matches_glam_in_one_hemisphere((q1, q2) in key_pair_for_glam(), t in 0.0..=1.0f64) {
        let q2 = if dot(q1, q2) < 0.0 { -q2 } else { q2 };
        let ours = slerp(q1, q2, t).unwrap();
        let glam = q1.slerp(q2, t);
        prop_assert!(quat_near(ours, glam), "{ours} vs glam {glam}");
    }

    /// `slerp_short` equals glam's (which also takes the short arc) for any keys, up to sign.
    #[test]
    fn slerp_short_matches_glam_for_any_keys((q1, q2) in key_pair_for_glam(), t in 0.0..=1.0f64) {
        let ours = slerp_short(q1, q2, t).unwrap();
        let glam = q1.slerp(q2, t);
        prop_assert!(same_rotation(ours, glam), "{ours} vs glam {glam}");
    }

    /// Keys `q1` and `q1 · from_axis_angle(a, φ)` with φ from 1e-12 up to 0.1 (where glam is
    /// not compared) and down to where SLERP falls back to LERP: the result is
    /// `q1 · from_axis_angle(a, t φ)`, at constant angular speed.
    #[test]
    fn slerp_near_parallel_keys_follows_the_exact_arc(
        q1 in unit_quat(), a in axis(), e in -12.0..=-1.0f64, t in 0.0..=1.0f64,
    ) {
        let phi = 10f64.powf(e);
        let q2 = mul(q1, from_axis_angle(a, phi).unwrap());
        let expected = mul(q1, from_axis_angle(a, t * phi).unwrap());
        let ours = slerp(q1, q2, t).unwrap();
        prop_assert!(quat_near(ours, expected), "{ours} vs {expected}");
        prop_assert!(quat_near(slerp_short(q1, q2, t).unwrap(), expected));
    }

    /// SLERP turns at constant speed: the angle from q1 is t θ, the angle to q2 is (1 − t) θ.
    #[test]
    fn slerp_turns_at_constant_speed((q1, q2) in key_pair_for_glam(), t in 0.0..=1.0f64) {
        let q2 = if dot(q1, q2) < 0.0 { -q2 } else { q2 };
        let theta = angle_between(q1, q2);
        let m = slerp(q1, q2, t).unwrap();
        prop_assert!(near(angle_between(q1, m), t * theta));
        prop_assert!(near(angle_between(m, q2), (1.0 - t) * theta));
        prop_assert!(quat_near(slerp(q1, q2, 0.0).unwrap(), q1));
        prop_assert!(quat_near(slerp(q1, q2, 1.0).unwrap(), q2));
    }
}

/// Keys `from_axis_angle(a, θ0 + k Δ)`, k = 0..n, evenly spaced about one axis; |Δ| ≤ 3 < π
/// keeps consecutive keys in one hemisphere (q_k · q_{k+1} = cos(Δ/2) > 0).
fn even_keys() -> impl Strategy<Value = Vec<DQuat>> {
    (axis(), angle(), -3.0..=3.0f64, 4usize..=7).prop_map(|(a, theta0, delta, n)| {
        (0..n)
            .map(|k| from_axis_angle(a, theta0 + k as f64 * delta).unwrap())
            .collect()
    })
}

/// Keys about one axis at uneven angles `θ_k` (steps in [−3, 3], so consecutive keys stay in
/// one hemisphere), with the axis and the angles.
fn uneven_keys_about_one_axis() -> impl Strategy<Value = (DVec3, Vec<f64>, Vec<DQuat>)> {
    (axis(), angle(), prop::collection::vec(-3.0..=3.0f64, 3..=6)).prop_map(|(a, theta0, steps)| {
        let mut angles = vec![theta0];
        for d in steps {
            angles.push(angles.last().unwrap() + d);
        }
        let keys = angles
            .iter()
            .map(|&t| from_axis_angle(a, t).unwrap())
            .collect();
        (a, angles, keys)
    })
}

proptest! {
    #![proptest_config(config())]

    /// About one axis all the quaternions commute and each operation acts on the angle alone:
    /// `log(q_i⁻¹ q_j) = a (θ_j − θ_i)/2`, so the tangent of key i is the rotation by
    /// `α_i = θ_i − (θ_{i+1} − 2θ_i + θ_{i−1})/4` (the value that makes the spline's derivative
    /// continuous at the key), SLERP moves the angle linearly, and SQUAD is the rotation by
    /// `lerp(lerp(θ_i, θ_{i+1}, t), lerp(α_i, α_{i+1}, t), 2t(1 − t))`. Interior segments only.
    #[test]
    fn squad_about_one_axis_interpolates_the_angle(
        (a, th, keys) in uneven_keys_about_one_axis(), seg in 0.0..1.0f64, t in 0.0..=1.0f64,
    ) {
        let interior = keys.len() - 3;
        let i = 1 + ((seg * interior as f64) as usize).min(interior - 1);
        let alpha = |k: usize| th[k] - (th[k + 1] - 2.0 * th[k] + th[k - 1]) / 4.0;
        for k in [i, i + 1] {
            let tangent = squad_tangent(keys[k - 1], keys[k], keys[k + 1]).unwrap();
            let expected = from_axis_angle(a, alpha(k)).unwrap();
            prop_assert!(quat_near(tangent, expected), "tangent {k}: {tangent} vs {expected}");
        }
        let lerp = |x: f64, y: f64, u: f64| x + (y - x) * u;
        let phi = lerp(
            lerp(th[i], th[i + 1], t),
            lerp(alpha(i), alpha(i + 1), t),
            2.0 * t * (1.0 - t),
        );
        let expected = from_axis_angle(a, phi).unwrap();
        let spline = squad_spline(&keys, i as f64 + t).unwrap();
        prop_assert!(quat_near(spline, expected), "spline {spline} vs rotation by {phi}: {expected}");
    }

    /// On interior segments (both neighbours of both keys are true neighbours) the tangent of
    /// each key is the key itself, so SQUAD reduces to SLERP — through `squad` with tangents
    /// from `squad_tangent`, and through `squad_spline`. End segments use a key as its own
    /// missing neighbour and are not expected to equal SLERP, so they are not compared.
    #[test]
    fn squad_of_evenly_spaced_keys_is_slerp(keys in even_keys(), seg in 0.0..1.0f64, t in 0.0..=1.0f64) {
        let interior = keys.len() - 3; // segments 1..=n−3
        let i = 1 + ((seg * interior as f64) as usize).min(interior - 1);
        let a1 = squad_tangent(keys[i - 1], keys[i], keys[i + 1]).unwrap();
        let a2 = squad_tangent(keys[i], keys[i + 1], keys[i + 2]).unwrap();
        prop_assert!(quat_near(a1, keys[i]), "tangent {a1} vs key {}", keys[i]);
        prop_assert!(quat_near(a2, keys[i + 1]), "tangent {a2} vs key {}", keys[i + 1]);
        let expected = slerp(keys[i], keys[i + 1], t).unwrap();
        let direct = squad(keys[i], keys[i + 1], a1, a2, t).unwrap();
        prop_assert!(quat_near(direct, expected), "squad {direct} vs slerp {expected}");
        let spline = squad_spline(&keys, i as f64 + t).unwrap();
        prop_assert!(quat_near(spline, expected), "spline {spline} vs slerp {expected}");
    }

    /// SQUAD passes through its keys at t = 0 and t = 1, for keys up to ~180° apart (as
    /// rotations) and tangents within 1 rad (quaternion angle) of their keys, and stays unit.
    #[test]
    fn squad_passes_through_the_keys(
        q1 in unit_quat(), r in unit_quat(),
        b1 in axis(), phi1 in -2.0..=2.0f64, b2 in axis(), phi2 in -2.0..=2.0f64,
        t in 0.0..=1.0f64,
    ) {
        let r = if r.w < 0.0 { -r } else { r };
        let q2 = mul(q1, r);
        let a1 = mul(q1, from_axis_angle(b1, phi1).unwrap());
        let a2 = mul(q2, from_axis_angle(b2, phi2).unwrap());
        prop_assert!(quat_near(squad(q1, q2, a1, a2, 0.0).unwrap(), q1));
        prop_assert!(quat_near(squad(q1, q2, a1, a2, 1.0).unwrap(), q2));
        prop_assert!(near(squad(q1, q2, a1, a2, t).unwrap().length(), 1.0));
    }
}
