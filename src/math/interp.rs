//! Interpolating rotations: LERP, NLERP, SLERP (as the lecture writes it, and the
//! shortest-path variant) and SQUAD with its tangent quaternions.

use glam::DQuat;

use super::error::{MathError, MathResult};
use super::quat::{add, dot, exp, inverse, log, mul, neg, norm, normalize, scale};

/// The lecture's LERP `(1 − t) q1 + t q2 = q1 + t (q2 − q1)`, not normalised: its length
/// dips below 1 between unit keys.
pub fn lerp(q1: DQuat, q2: DQuat, t: f64) -> DQuat {
    add(scale(q1, 1.0 - t), scale(q2, t))
}

/// NLERP: LERP then normalise, `lerp / |lerp|`. Zero (antipodal keys at t = ½) is an error.
pub fn nlerp(q1: DQuat, q2: DQuat, t: f64) -> MathResult<DQuat> {
    normalize(lerp(q1, q2, t))
}

/// Below this `sin θ` two keys count as the same orientation (or as antipodal).
pub const SLERP_PARALLEL_SIN: f64 = 1e-9;

/// The angle θ between two unit quaternions, `θ = arccos(q1 · q2)`, computed as
/// `2 atan2(|q1 − q2|, |q1 + q2|)`, which keeps its precision near 0 and π.
pub fn angle_between(q1: DQuat, q2: DQuat) -> f64 {
    let (chord, span) = chord_and_span(q1, q2);
    2.0 * chord.atan2(span)
}

/// `(|q1 − q2|, |q1 + q2|)`: the half-angle θ/2 has these as opposite and adjacent sides.
fn chord_and_span(q1: DQuat, q2: DQuat) -> (f64, f64) {
    (norm(add(q1, neg(q2))), norm(add(q1, q2)))
}

/// The lecture's SLERP, without a hemisphere flip:
///
/// `slerp(q1, q2, t) = sin((1 − t)θ)/sin θ · q1 + sin(tθ)/sin θ · q2`, `θ = arccos(q1 · q2)`.
///
/// θ is [`angle_between`]'s `2 atan2(c, d)` with `c = |q1 − q2|`, `d = |q1 + q2|`, and
/// `sin θ = 2 sin(θ/2) cos(θ/2) = 2cd / (c² + d²)` comes from the same two lengths.
///
/// When θ is tiny (`sin θ < 1e-9`, the keys equal) it falls back to LERP, so
/// `slerp(q, q, t) = q` and never NaN. Antipodal keys (`q1 · q2 < 0` with `sin θ < 1e-9`)
/// have no unique great circle: an error. Keys are expected to be unit quaternions.
pub fn slerp(q1: DQuat, q2: DQuat, t: f64) -> MathResult<DQuat> {
    let (w1, w2) = slerp_weights(q1, q2, t)?;
    Ok(add(scale(q1, w1), scale(q2, w2)))
}

/// The weights [`slerp`] gives its keys, `(sin((1 − t)θ)/sin θ, sin(tθ)/sin θ)`, or LERP's
/// `(1 − t, t)` when the keys are equal; antipodal keys are an error.
pub fn slerp_weights(q1: DQuat, q2: DQuat, t: f64) -> MathResult<(f64, f64)> {
    let (chord, span) = chord_and_span(q1, q2);
    let theta = 2.0 * chord.atan2(span);
    // NaN (both keys zero, c = d = 0) takes the LERP branch too.
    let s = 2.0 * chord * span / (chord * chord + span * span);
    if !(s >= SLERP_PARALLEL_SIN) {
        if dot(q1, q2) < 0.0 {
            return Err(MathError::AntipodalKeys { dot: dot(q1, q2) });
        }
        return Ok((1.0 - t, t));
    }
    Ok((((1.0 - t) * theta).sin() / s, (t * theta).sin() / s))
}

/// SLERP along the shorter arc: when `q1 · q2 < 0`, `q2` is replaced by `−q2` (the same
/// rotation) first, so the path turns by at most 180°.
pub fn slerp_short(q1: DQuat, q2: DQuat, t: f64) -> MathResult<DQuat> {
    let q2 = if dot(q1, q2) < 0.0 { neg(q2) } else { q2 };
    slerp(q1, q2, t)
}

/// SQUAD between keys `q1`, `q2` with tangents `a1`, `a2`:
///
/// `squad(q1, q2, a1, a2, t) = slerp(slerp(q1, q2, t), slerp(a1, a2, t), 2t(1 − t))`.
///
/// It passes through q1 at t = 0 and q2 at t = 1. The keys' SLERP is the plain one (antipodal
/// keys are an error, as for [`slerp`]); the two SLERPs that involve the tangents go through
/// [`slerp_toward`] with the keys' sum as the direction, because keys that swing back and
/// forth by half turns (`I, Rx(π), I, …`, which a student builds in a few key presses) give
/// neighbouring tangents `a2 = −a1` exactly, and the tangents are not the student's to flip.
pub fn squad(q1: DQuat, q2: DQuat, a1: DQuat, a2: DQuat, t: f64) -> MathResult<DQuat> {
    let (between_keys, between_tangents, blend) = squad_parts(q1, q2, a1, a2, t)?;
    slerp_toward(between_keys, between_tangents, blend, add(q1, q2))
}

/// SQUAD's inner terms `(p, r, h)`: `p = slerp(q1, q2, t)`, `r = slerp(a1, a2, t)` (through
/// [`slerp_toward`] the keys' sum when the tangents are antipodal) and `h = 2t(1 − t)`.
pub fn squad_parts(
    q1: DQuat,
    q2: DQuat,
    a1: DQuat,
    a2: DQuat,
    t: f64,
) -> MathResult<(DQuat, DQuat, f64)> {
    Ok((
        slerp(q1, q2, t)?,
        slerp_toward(a1, a2, t, add(q1, q2))?,
        squad_blend(t),
    ))
}

/// [`slerp`], except that antipodal ends (`q2 ≈ −q1`, where every great circle through q1
/// reaches q2 and SLERP has no unique path) take the half circle through `toward`'s part
/// orthogonal to q1, `u = (toward − (toward·q1) q1) / |…|`:
///
/// `normalize(cos(tπ) q1 + sin(tπ) u + t (q1 + q2))`,
///
/// which is q1 at t = 0 and exactly q2 at t = 1 (the last term is q2's rounding away from −q1).
/// When `toward` is (nearly) parallel to q1, `u` is the fixed orthogonal `<−y, x, −w, z>` of q1.
/// Used inside SQUAD, where the tangents follow from the keys and the keys' own plane is the
/// natural choice (keys turning about x keep the path turning about x).
pub fn slerp_toward(q1: DQuat, q2: DQuat, t: f64, toward: DQuat) -> MathResult<DQuat> {
    match slerp(q1, q2, t) {
        Err(MathError::AntipodalKeys { .. }) => {}
        other => return other,
    }
    let across = add(toward, scale(q1, -dot(toward, q1)));
    let u = if norm(across) > 1e-6 * norm(toward) {
        normalize(across)?
    } else {
        DQuat::from_xyzw(-q1.y, q1.x, -q1.w, q1.z)
    };
    let (sin, cos) = (t * std::f64::consts::PI).sin_cos();
    normalize(add(
        add(scale(q1, cos), scale(u, sin)),
        scale(add(q1, q2), t),
    ))
}

/// The weight of SQUAD's outer SLERP, `h = 2t(1 − t)`: 0 at the keys, ½ halfway.
pub fn squad_blend(t: f64) -> f64 {
    2.0 * t * (1.0 - t)
}

/// The SQUAD tangent at key `q` between `prev` and `next` (Shoemake):
///
/// `a = q · exp(−(log(q⁻¹ next) + log(q⁻¹ prev)) / 4)`.
///
/// (The lecture prints `(−log(q⁻¹ prev) + log(q⁻¹ next)) / 4` inside the exp, with the sign
/// of the `next` term flipped.) The keys are unit quaternions in one hemisphere
/// (see [`align_hemispheres`]).
pub fn squad_tangent(prev: DQuat, q: DQuat, next: DQuat) -> MathResult<DQuat> {
    let qi = inverse(q)?;
    let sum = add(log(mul(qi, next))?, log(mul(qi, prev))?);
    Ok(mul(q, exp(scale(sum, -0.25))))
}

/// The SQUAD tangent as the lecture prints it, with the sign of the `next` term flipped:
///
/// `a = q · exp((−log(q⁻¹ prev) + log(q⁻¹ next)) / 4)` (erratum E6).
///
/// It still passes through every key, but it is not the value that makes the one-sided
/// derivatives at a key agree: evenly spaced keys about one axis slow down across each
/// segment instead of turning at one speed. Kept so the explorer can show that.
pub fn squad_tangent_printed(prev: DQuat, q: DQuat, next: DQuat) -> MathResult<DQuat> {
    let qi = inverse(q)?;
    let sum = add(log(mul(qi, next))?, neg(log(mul(qi, prev))?));
    Ok(mul(q, exp(scale(sum, 0.25))))
}

/// A copy of `keys` in which each key is negated where needed so that consecutive keys
/// have `q_i · q_{i+1} ≥ 0` (each key still the same rotation); SQUAD then takes the short way.
pub fn align_hemispheres(keys: &[DQuat]) -> Vec<DQuat> {
    let mut out: Vec<DQuat> = Vec::with_capacity(keys.len());
    for &k in keys {
        let k = match out.last() {
            Some(&prev) if dot(prev, k) < 0.0 => neg(k),
            _ => k,
        };
        out.push(k);
    }
    out
}

/// The tangent of every key; an end key uses itself as its missing neighbour.
pub fn squad_tangents(keys: &[DQuat]) -> MathResult<Vec<DQuat>> {
    tangents_by(keys, squad_tangent)
}

/// [`squad_tangents`] with the lecture's printed tangent ([`squad_tangent_printed`]).
pub fn squad_tangents_printed(keys: &[DQuat]) -> MathResult<Vec<DQuat>> {
    tangents_by(keys, squad_tangent_printed)
}

/// The tangent `f(prev, key, next)` of every key, an end key its own missing neighbour.
fn tangents_by(
    keys: &[DQuat],
    f: fn(DQuat, DQuat, DQuat) -> MathResult<DQuat>,
) -> MathResult<Vec<DQuat>> {
    let n = keys.len();
    (0..n)
        .map(|i| {
            let prev = keys[i.saturating_sub(1)];
            let next = keys[(i + 1).min(n - 1)];
            f(prev, keys[i], next)
        })
        .collect()
}

/// A whole SQUAD spline through `keys` (hemispheres aligned first) at `s` in `[0, n − 1]`:
/// segment `i = ⌊s⌋` with local `t = s − i`. `s` outside the range is clamped.
/// Fewer than one key is an error-free empty case handled by the caller: `keys` must not be empty.
pub fn squad_spline(keys: &[DQuat], s: f64) -> MathResult<DQuat> {
    let keys = align_hemispheres(keys);
    let Some(&last) = keys.last() else {
        return Err(MathError::NoKeys);
    };
    if keys.len() == 1 {
        return Ok(last);
    }
    let tangents = squad_tangents(&keys)?;
    let max = (keys.len() - 1) as f64;
    let s = if s.is_nan() { 0.0 } else { s.clamp(0.0, max) };
    let i = (s.floor() as usize).min(keys.len() - 2);
    let t = s - i as f64;
    squad(keys[i], keys[i + 1], tangents[i], tangents[i + 1], t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::quat::from_axis_angle;
    use glam::{DVec3, DVec4};

    fn q_close(a: DQuat, b: DQuat) -> bool {
        DVec4::from(a).abs_diff_eq(DVec4::from(b), 1e-12)
    }

    #[test]
    fn lerp_is_raw_and_shrinks() {
        let q1 = DQuat::IDENTITY;
        let q2 = from_axis_angle(DVec3::Z, 2.0).unwrap();
        let mid = lerp(q1, q2, 0.5);
        assert!(norm(mid) < 0.99);
        assert!(q_close(lerp(q1, q2, 0.0), q1) && q_close(lerp(q1, q2, 1.0), q2));
        assert!((norm(nlerp(q1, q2, 0.5).unwrap()) - 1.0).abs() < 1e-15);
        assert!(nlerp(q1, neg(q1), 0.5).is_err());
    }

    #[test]
    fn squad_joins_keys_that_swing_by_half_turns() {
        // CI's failing chain (issue 13, 14b): I, Rx(π), −I, Rx(π) up to rounding. Aligned, the
        // middle segment's tangents are exactly antipodal: a1 = i^(3/2), a2 = i^(−1/2).
        let keys = [
            DQuat::from_xyzw(0.0, 8.944833399007784e-12, 0.0, 1.0),
            DQuat::from_xyzw(1.0, 0.0, 0.0, 6.123233995736766e-17),
            DQuat::from_xyzw(-1.1668784136016363e-14, 0.0, 0.0, -1.0),
            DQuat::from_xyzw(1.0, 0.0, 0.0, 6.123233995736766e-17),
        ];
        let aligned = align_hemispheres(&keys);
        let a = squad_tangents(&aligned).unwrap();
        assert!(norm(add(a[1], a[2])) < 1e-9, "antipodal tangents: {a:?}");
        assert!(slerp(a[1], a[2], 0.5).is_err());
        for k in 0..=20 {
            let t = f64::from(k) / 20.0;
            let q = squad(aligned[1], aligned[2], a[1], a[2], t).unwrap();
            assert!((norm(q) - 1.0).abs() < 1e-12);
            // The keys all turn about x: so does the path.
            assert!(q.y.abs() < 1e-9 && q.z.abs() < 1e-9, "t = {t}: {q:?}");
        }
        assert!(q_close(
            squad(aligned[1], aligned[2], a[1], a[2], 0.0).unwrap(),
            aligned[1]
        ));
        assert!(q_close(
            squad(aligned[1], aligned[2], a[1], a[2], 1.0).unwrap(),
            aligned[2]
        ));
    }

    #[test]
    fn slerp_toward_is_slerp_unless_antipodal() {
        let q1 = from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 0.7).unwrap();
        let q2 = from_axis_angle(DVec3::Y, 2.5).unwrap();
        let toward = DQuat::from_xyzw(0.3, 0.1, -0.2, 0.9);
        for t in [0.0, 0.4, 1.0] {
            assert_eq!(
                slerp_toward(q1, q2, t, toward).unwrap(),
                slerp(q1, q2, t).unwrap()
            );
        }
        // Antipodal, with `toward` parallel to q1: the fixed orthogonal is used.
        let half = slerp_toward(q1, neg(q1), 0.5, q1).unwrap();
        assert!(dot(half, q1).abs() < 1e-12 && (norm(half) - 1.0).abs() < 1e-12);
        assert!(q_close(
            slerp_toward(q1, neg(q1), 1.0, q1).unwrap(),
            neg(q1)
        ));
    }

    #[test]
    fn slerp_of_equal_keys_is_the_key() {
        let q = from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 0.7).unwrap();
        for t in [0.0, 0.3, 1.0] {
            assert!(q_close(slerp(q, q, t).unwrap(), q));
        }
    }

    #[test]
    fn slerp_turns_at_constant_speed() {
        let q1 = DQuat::IDENTITY;
        let q2 = from_axis_angle(DVec3::Y, 1.5).unwrap();
        let m = slerp(q1, q2, 0.25).unwrap();
        assert!(q_close(m, from_axis_angle(DVec3::Y, 0.375).unwrap()));
    }

    #[test]
    fn raw_slerp_takes_the_long_way_and_short_does_not() {
        let q1 = DQuat::IDENTITY;
        let q2 = neg(from_axis_angle(DVec3::Z, 0.5).unwrap()); // dot < 0
        let long = slerp(q1, q2, 0.5).unwrap();
        let short = slerp_short(q1, q2, 0.5).unwrap();
        assert!(q_close(short, from_axis_angle(DVec3::Z, 0.25).unwrap()));
        assert!(!q_close(long, short) && !q_close(long, neg(short)));
        assert!(matches!(
            slerp(q1, neg(q1), 0.5),
            Err(MathError::AntipodalKeys { .. })
        ));
    }

    #[test]
    fn squad_tangent_sign_is_the_corrected_one() {
        // Evenly spaced keys about one axis: the correct tangent is the key itself.
        let k = |a: f64| from_axis_angle(DVec3::X, a).unwrap();
        assert!(q_close(
            squad_tangent(k(0.0), k(0.5), k(1.0)).unwrap(),
            k(0.5)
        ));
        // The lecture's form, exp((−log(q⁻¹ prev) + log(q⁻¹ next)) / 4), is not.
        let q = k(0.5);
        let qi = inverse(q).unwrap();
        let printed = add(
            neg(log(mul(qi, k(0.0))).unwrap()),
            log(mul(qi, k(1.0))).unwrap(),
        );
        assert!(!q_close(mul(q, exp(scale(printed, 0.25))), q));
    }

    #[test]
    fn squad_passes_through_its_keys() {
        let keys = [
            DQuat::IDENTITY,
            from_axis_angle(DVec3::X, 1.0).unwrap(),
            from_axis_angle(DVec3::Y, 2.0).unwrap(),
            neg(from_axis_angle(DVec3::new(1.0, 1.0, 1.0), 0.5).unwrap()),
        ];
        let aligned = align_hemispheres(&keys);
        for w in aligned.windows(2) {
            assert!(dot(w[0], w[1]) >= 0.0);
        }
        for (i, k) in aligned.iter().enumerate() {
            assert!(q_close(squad_spline(&keys, i as f64).unwrap(), *k));
        }
        assert!(squad_spline(&[], 0.0).is_err());
        assert!(q_close(squad_spline(&keys[..1], 0.5).unwrap(), keys[0]));
    }
}
