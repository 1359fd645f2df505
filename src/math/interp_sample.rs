//! Sampling a [`Spline`] for the explorer: the angular speed of its orientation, the path
//! of a marked point, and curves of speed and `|q|` against `s`.
//!
//! The angle between two unit orientations is the one of
//! [`angle_between`](super::interp::angle_between),
//! `θ = 2 atan2(|q1 − q2|, |q1 + q2|)` — the angle on the unit sphere of quaternions. The
//! object itself turns by twice it, so its turning rate is `2 dθ/ds`.

use glam::{DQuat, DVec3, DVec4};

use super::error::MathResult;
use super::interp::squad;
use super::interp_path::{Spline, unit_key};
use super::quat::{inverse, mul, norm, rotate};

/// The half-width `h` of the central differences, in units of `t`, for speeds up to 1;
/// faster motion (LERP between nearly antipodal keys) uses `h / speed`, so that `h` stays small
/// against the width of the speed's peak.
pub const SPEED_STEP: f64 = 1e-3;

/// The angular speed `dθ/dt` of segment `i`'s orientation at local `t` (per unit of `s`,
/// which is the same). For a unit quaternion path `q̂(t)`, the angle between consecutive
/// orientations, `θ = 2 atan2(|q̂1 − q̂2|, |q̂1 + q̂2|) = |q̂1 − q̂2| (1 + O(|q̂1 − q̂2|²))`,
/// so `dθ/dt = |dq̂/dt|`. The velocity comes from central differences on the segment's own
/// formula (see [`Spline::on_segment`]: a key's speed is the one of the segment it belongs to),
///
/// `V(h) = (q̂(t + h) − q̂(t − h)) / 2h`, estimate `|(4 V(h/2) − V(h)) / 3|`
///
/// (Richardson: `V(h) = q̂' + c h² + O(h⁴)`, so the `h²` terms cancel; the differences are of
/// vectors, not of angles, so a speed near 0 is not pushed below it).
pub fn segment_speed(spline: &Spline, i: usize, t: f64) -> MathResult<f64> {
    let velocity = |h: f64| -> MathResult<DVec4> {
        let before = DVec4::from(unit_key(spline.on_segment(i, t - h)?)?);
        let after = DVec4::from(unit_key(spline.on_segment(i, t + h)?)?);
        Ok((after - before) / (2.0 * h))
    };
    let rough = velocity(SPEED_STEP)?.length();
    let h = SPEED_STEP / rough.max(1.0);
    let fine = (4.0 * velocity(h / 2.0)? - velocity(h)?) / 3.0;
    Ok(fine.length())
}

/// SQUAD's velocity seen from its own orientation, `q(t)⁻¹ q'(t)` for
/// `q(t) = squad(q1, q2, a1, a2, t)`: a pure quaternion, `<ω/2, 0>` for the angular velocity ω.
/// At the ends it is exact in closed form — `log(q1⁻¹ q2) + 2 log(q1⁻¹ a1)` at t = 0 — which is
/// what a lesson equates at a key to derive the tangent. Computed by central differences of
/// the formula with two Richardson steps (`D(h)`, then `(4D(h/2) − D(h))/3`, then
/// `(16R(h/2) − R(h))/15`, error O(h⁶)), with `h` shrunk for fast motion as in
/// [`segment_speed`]; good to about 1e-12, so it holds for any t.
pub fn squad_velocity(q1: DQuat, q2: DQuat, a1: DQuat, a2: DQuat, t: f64) -> MathResult<DQuat> {
    let at = |t: f64| squad(q1, q2, a1, a2, t).map(DVec4::from);
    let d = |h: f64| -> MathResult<DVec4> { Ok((at(t + h)? - at(t - h)?) / (2.0 * h)) };
    let r = |h: f64| -> MathResult<DVec4> { Ok((4.0 * d(h / 2.0)? - d(h)?) / 3.0) };
    let h = SPEED_STEP / d(SPEED_STEP)?.length().max(1.0);
    let fine = (16.0 * r(h / 2.0)? - r(h)?) / 15.0;
    Ok(mul(
        inverse(squad(q1, q2, a1, a2, t)?)?,
        DQuat::from_vec4(fine),
    ))
}

/// The angular speed `dθ/ds` at `s` (see [`segment_speed`]).
pub fn angular_speed(spline: &Spline, s: f64) -> MathResult<f64> {
    let (i, t) = spline.locate(s)?;
    segment_speed(spline, i, t)
}

/// `count` evenly spaced values of s from 0 to `end`, both included (`[0]` for one).
pub fn parameters(end: f64, count: usize) -> Vec<f64> {
    match count {
        0 => Vec::new(),
        1 => vec![0.0],
        _ => {
            let last = (count - 1) as f64;
            (0..count).map(|k| end * k as f64 / last).collect()
        }
    }
}

/// The path of the marked point `p` turned by the orientation: `(s, q̂(s) p q̂(s)⁻¹)` at
/// `count` evenly spaced `s` over the whole chain.
pub fn point_path(spline: &Spline, p: DVec3, count: usize) -> MathResult<Vec<(f64, DVec3)>> {
    parameters(spline.end(), count)
        .into_iter()
        .map(|s| Ok((s, rotate(spline.orientation(s)?, p)?)))
        .collect()
}

/// `(s, dθ/ds)` at `per_segment` evenly spaced `t` on each segment, both ends included, so
/// each inner key appears twice: once as the end of the segment before it, once as the
/// start of the one after. A jump in speed at a key shows as a vertical step.
pub fn speed_curve(spline: &Spline, per_segment: usize) -> MathResult<Vec<(f64, f64)>> {
    segment_curve(spline, per_segment, |i, t| segment_speed(spline, i, t))
}

/// `(s, |q(s)|)` like [`speed_curve`]: LERP's length dips between keys, the others stay 1.
pub fn norm_curve(spline: &Spline, per_segment: usize) -> MathResult<Vec<(f64, f64)>> {
    segment_curve(spline, per_segment, |i, t| {
        Ok(norm(spline.on_segment(i, t)?))
    })
}

/// `f(i, t)` at `max(per_segment, 2)` evenly spaced `t ∈ [0, 1]` of every segment `i`.
fn segment_curve(
    spline: &Spline,
    per_segment: usize,
    f: impl Fn(usize, f64) -> MathResult<f64>,
) -> MathResult<Vec<(f64, f64)>> {
    let ts = parameters(1.0, per_segment.max(2));
    let mut out = Vec::with_capacity(ts.len() * spline.segments());
    for i in 0..spline.segments() {
        for &t in &ts {
            out.push((i as f64 + t, f(i, t)?));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::interp::{angle_between, lerp};
    use crate::math::interp_path::Method;
    use crate::math::quat::{dot, from_axis_angle, mul};
    use glam::DQuat;

    fn z(a: f64) -> DQuat {
        from_axis_angle(DVec3::Z, a).unwrap()
    }

    #[test]
    fn slerp_speed_is_the_segment_angle() {
        let spline = Spline::new(&[z(0.0), z(1.0), z(3.0)], Method::Slerp, true).unwrap();
        // θ between turns about one axis is half the difference of their angles.
        for (s, v) in [(0.0, 0.5), (0.7, 0.5), (1.0, 1.0), (1.9, 1.0), (2.0, 1.0)] {
            let got = angular_speed(&spline, s).unwrap();
            assert!((got - v).abs() < 1e-11, "s = {s}: {got}");
        }
    }

    #[test]
    fn lerp_speed_matches_its_derivative() {
        // The angle from q1 is atan2(t sin θ, 1 − t + t cos θ); its derivative is sin θ / |lerp|².
        let (q1, q2) = (z(0.0), mul(from_axis_angle(DVec3::X, 2.5).unwrap(), z(1.0)));
        let spline = Spline::new(&[q1, q2], Method::Lerp, false).unwrap();
        let theta = angle_between(q1, q2);
        for t in [0.0, 0.1, 0.5, 0.93, 1.0] {
            let exact = theta.sin() / dot(lerp(q1, q2, t), lerp(q1, q2, t));
            let got = angular_speed(&spline, t).unwrap();
            assert!(
                (got - exact).abs() < 1e-11 * exact,
                "t = {t}: {got} vs {exact}"
            );
        }
    }

    #[test]
    fn curves_list_each_inner_key_twice() {
        let spline = Spline::new(&[z(0.0), z(1.0), z(3.0)], Method::Slerp, true).unwrap();
        let c = speed_curve(&spline, 3).unwrap();
        let s: Vec<f64> = c.iter().map(|p| p.0).collect();
        assert_eq!(s, vec![0.0, 0.5, 1.0, 1.0, 1.5, 2.0]);
        assert!((c[2].1 - 0.5).abs() < 1e-11 && (c[3].1 - 1.0).abs() < 1e-11);
        let n = norm_curve(&spline, 2).unwrap();
        assert!(n.iter().all(|p| (p.1 - 1.0).abs() < 1e-12));
        assert_eq!(parameters(2.0, 0), Vec::<f64>::new());
        assert_eq!(parameters(2.0, 1), vec![0.0]);
        assert_eq!(parameters(2.0, 3), vec![0.0, 1.0, 2.0]);
    }

    #[test]
    fn the_marked_point_turns_with_the_object() {
        let spline = Spline::new(&[z(0.0), z(std::f64::consts::PI)], Method::Slerp, true).unwrap();
        let path = point_path(&spline, DVec3::X, 3).unwrap();
        assert!(path[1].1.abs_diff_eq(DVec3::Y, 1e-12));
        assert!(path[2].1.abs_diff_eq(-DVec3::X, 1e-12));
        assert_eq!(path[2].0, 1.0);
    }

    #[test]
    fn the_printed_tangent_slows_evenly_spaced_keys_across_a_segment() {
        // Keys turning 120° apart about z (60° apart on the sphere of quaternions, where the
        // speed is measured): Shoemake's SQUAD moves at 60° = 1.047 rad per unit s, the
        // lecture's printed tangent starts each segment at twice that, 2.094, and stops at its end.
        let keys: Vec<DQuat> = (0..4)
            .map(|k| {
                crate::math::quat::from_axis_angle(DVec3::Z, f64::from(k) * 120f64.to_radians())
                    .unwrap()
            })
            .collect();
        let right = Spline::new(&keys, Method::Squad, true).unwrap();
        let printed = Spline::new(&keys, Method::SquadPrinted, true).unwrap();
        for t in [0.0, 0.5, 1.0] {
            let v = segment_speed(&right, 1, t).unwrap();
            assert!((v - 60f64.to_radians()).abs() < 1e-6, "{v}");
        }
        let (start, end) = (
            segment_speed(&printed, 1, 0.0).unwrap(),
            segment_speed(&printed, 1, 1.0).unwrap(),
        );
        // Twice the even speed at the start of the segment, standing still at its end.
        assert!((start - 2.0 * 60f64.to_radians()).abs() < 1e-6, "{start}");
        assert!(end < 1e-6, "{end}");
    }
}
