//! The explorer's sampling of a key chain (`interp_path`, `interp_sample`): SLERP turns at
//! one speed per segment, SQUAD passes through its keys with a continuous speed, LERP is
//! fastest halfway and matches its derivative `sin θ / |lerp|²`, the marked point keeps its
//! distance, and no input gives NaN.
//!
//! Speeds come from finite differences (Richardson-extrapolated central differences with
//! h = 1e-3), good to about 1e-11; they are compared to `SPEED_TOL`, not to 1e-12.

use glam::{DQuat, DVec3};
use proptest::prelude::*;

use gimbal::math::interp::{angle_between, lerp};
use gimbal::math::interp_path::{Method, Spline};
use gimbal::math::interp_sample::{angular_speed, point_path, segment_speed, speed_curve};
use gimbal::math::quat::{dot, norm};

use super::strategies::{axis, point, rough_quat, unit_quat};
use super::support::{all_finite, config, quat_near, vec3_near};

/// Agreement asked of a finite-difference speed, scaled by `max(1, speed)`.
const SPEED_TOL: f64 = 1e-9;

fn speed_near(a: f64, b: f64) -> bool {
    (a - b).abs() <= SPEED_TOL * 1f64.max(a.abs()).max(b.abs())
}

/// 2 to 6 unit keys, each consecutive pair within 177° of each other on the quaternion
/// sphere (`q_i · q_{i+1} > −0.9986`): closer to antipodal, the keys as given have no
/// well-conditioned long way (at exactly antipodal it is an error, see `no_nan_anywhere`).
fn chain(min: usize) -> impl Strategy<Value = Vec<DQuat>> {
    prop::collection::vec(unit_quat(), min..=6).prop_filter("nearly antipodal neighbours", |k| {
        k.windows(2).all(|w| dot(w[0], w[1]) > -0.9986)
    })
}

fn method() -> impl Strategy<Value = Method> {
    prop::sample::select(Method::ALL.to_vec())
}

proptest! {
    #![proptest_config(config())]

    /// On every segment SLERP's speed is constant: the angle θ_i between its two keys
    /// (as the method uses them: aligned with the shortest path, as given without).
    #[test]
    fn slerp_speed_is_constant_within_a_segment(
        keys in chain(2), shortest in any::<bool>(), i in 0usize..5, t in 0.0..=1.0f64,
    ) {
        let spline = Spline::new(&keys, Method::Slerp, shortest).unwrap();
        let i = i % spline.segments();
        let k = spline.keys();
        let theta = angle_between(k[i], k[i + 1]);
        let v = segment_speed(&spline, i, t).unwrap();
        prop_assert!(speed_near(v, theta), "segment {i}, t = {t}: {v} vs θ = {theta}");
        if shortest {
            prop_assert!(theta <= std::f64::consts::FRAC_PI_2 + 1e-12);
        }
    }

    /// SQUAD passes through every key (aligned when the shortest path is enforced), and its
    /// speed is continuous there: the segment ending at a key and the one starting there
    /// turn at the same rate (SLERP's jumps from θ_{i−1} to θ_i).
    #[test]
    fn squad_passes_through_the_keys_with_continuous_speed(keys in chain(4)) {
        let spline = Spline::new(&keys, Method::Squad, true).unwrap();
        // Keys that swing back and forth can give neighbouring tangents a_i = −a_{i+1}: the
        // inner slerp(a_i, a_{i+1}, t) then has no unique arc and SQUAD picks one (see
        // `slerp_toward`), which keeps the path through the keys but not its speed at them.
        prop_assume!(spline.tangents().windows(2).all(|w| norm(w[0] + w[1]) > 1e-3));
        for (i, k) in spline.keys().iter().enumerate() {
            prop_assert!(quat_near(spline.value(i as f64).unwrap(), *k));
            let given = keys[i].normalize();
            prop_assert!(quat_near(*k, given) || quat_near(*k, -given));
        }
        for i in 1..spline.segments() {
            let left = segment_speed(&spline, i - 1, 1.0).unwrap();
            let right = segment_speed(&spline, i, 0.0).unwrap();
            prop_assert!(
                speed_near(left, right),
                "key {i}: {left} vs {right}"
            );
        }
    }

    /// LERP's orientation moves at `sin θ / |lerp|²` (the derivative of its angle from q_i,
    /// `atan2(t sin θ, 1 − t + t cos θ)`), which is largest at t = ½, where |lerp| is smallest.
    #[test]
    fn lerp_is_fastest_halfway(
        keys in chain(2), shortest in any::<bool>(), i in 0usize..5, t in 0.0..=1.0f64,
    ) {
        let spline = Spline::new(&keys, Method::Lerp, shortest).unwrap();
        let i = i % spline.segments();
        let (a, b) = (spline.keys()[i], spline.keys()[i + 1]);
        let theta = angle_between(a, b);
        let l = lerp(a, b, t);
        let v = segment_speed(&spline, i, t).unwrap();
        prop_assert!(speed_near(v, theta.sin() / dot(l, l)), "{v} vs {}", theta.sin() / dot(l, l));
        prop_assert!(v <= segment_speed(&spline, i, 0.5).unwrap() * (1.0 + SPEED_TOL));
    }

    /// The marked point turns rigidly: its distance from the origin stays |p|, and at each
    /// key it is where that key's rotation takes it.
    #[test]
    fn the_marked_point_keeps_its_distance(keys in chain(4), m in method(), p in point()) {
        let spline = Spline::new(&keys, m, true).unwrap();
        let path = point_path(&spline, p, 4 * spline.segments() + 1).unwrap();
        for (_, x) in &path {
            prop_assert!((x.length() - p.length()).abs() <= 1e-12 * 1f64.max(p.length()));
        }
        let last = path.last().unwrap().1;
        let key = gimbal::math::quat::rotate(*keys.last().unwrap(), p).unwrap();
        prop_assert!(vec3_near(last, key), "{last} vs {key}");
    }

    /// Keys that swing back and forth by half turns about one axis (`I, R(π), I, R(π), …`, as
    /// a student builds them in the free explorer), each given as q or −q and off by
    /// rounding-sized noise: with the shortest path enforced every method takes them (SQUAD's
    /// neighbouring tangents are then antipodal), and the marked point keeps its distance and
    /// ends where the last key takes it. CI once drew such keys at random (issue 13, 14b).
    #[test]
    fn keys_swinging_by_half_turns_are_taken(
        a in axis(),
        n in 4usize..=6,
        negate in prop::collection::vec(any::<bool>(), 6),
        noise in prop::collection::vec(-1e-11..=1e-11f64, 6),
        m in method(),
        p in point(),
    ) {
        let half = DQuat::from_axis_angle(a.normalize(), std::f64::consts::PI);
        let keys: Vec<DQuat> = (0..n)
            .map(|i| {
                let k = if i % 2 == 0 { DQuat::IDENTITY } else { half };
                let k = DQuat::from_xyzw(k.x + noise[i], k.y, k.z - noise[i], k.w + noise[i]).normalize();
                if negate[i] { -k } else { k }
            })
            .collect();
        let spline = Spline::new(&keys, m, true).unwrap();
        let path = point_path(&spline, p, 4 * spline.segments() + 1).unwrap();
        for (_, x) in &path {
            prop_assert!((x.length() - p.length()).abs() <= 1e-12 * 1f64.max(p.length()));
        }
        let key = gimbal::math::quat::rotate(*keys.last().unwrap(), p).unwrap();
        prop_assert!(vec3_near(path.last().unwrap().1, key));
    }

    /// Keys full of zeros, tiny, subnormal and antipodal values, any method, either setting,
    /// any s (NaN and infinities too): an error or finite numbers, never NaN.
    #[test]
    fn no_nan_anywhere(
        keys in prop::collection::vec(rough_quat(), 0..6),
        m in method(),
        shortest in any::<bool>(),
        s in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY), -1.0..=7.0f64],
    ) {
        let Ok(spline) = Spline::new(&keys, m, shortest) else { return Ok(()) };
        if let Ok(q) = spline.value(s) {
            prop_assert!(all_finite(&q.to_array()));
        }
        if let Ok(v) = angular_speed(&spline, s) {
            prop_assert!(v.is_finite() && v >= 0.0);
        }
        if let Ok(n) = spline.norm(s) {
            prop_assert!(n.is_finite());
        }
        if let Ok(c) = speed_curve(&spline, 5) {
            prop_assert!(c.iter().all(|(s, v)| s.is_finite() && v.is_finite()));
        }
        if let Ok(path) = point_path(&spline, DVec3::new(1.0, 0.2, 0.0), 9) {
            prop_assert!(path.iter().all(|(_, x)| all_finite(&x.to_array())));
        }
        prop_assert!(spline.keys().iter().all(|k| (norm(*k) - 1.0).abs() < 1e-12));
    }
}
