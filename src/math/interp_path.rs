//! One interpolation method run over a whole chain of key orientations, as the explorer
//! shows it: keys `q_0 … q_{n−1}`, a global parameter `s ∈ [0, n − 1]`, segment `i = ⌊s⌋`
//! (the last segment at `s = n − 1`) with local `t = s − i`.
//!
//! With the shortest path enforced, each key is first negated where its dot with the key
//! before it is negative ([`align_hemispheres`]), so every segment turns by at most 180°.
//! Without it the keys are used as given: raw LERP and SLERP go the long way round where
//! `q_i · q_{i+1} < 0`, and SQUAD's tangents are taken from the raw keys.

use glam::DQuat;

use super::error::{MathError, MathResult, ZERO_LENGTH};
use super::interp::{
    SLERP_PARALLEL_SIN, align_hemispheres, angle_between, lerp, slerp, slerp_weights, squad,
    squad_parts, squad_tangents, squad_tangents_printed,
};
use super::quat::{add, dot, norm, scale};

/// An interpolation method between consecutive keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Method {
    /// The lecture's LERP on each segment, `(1 − t) q_i + t q_{i+1}`, not unit between keys.
    Lerp,
    /// The lecture's SLERP on each segment (no flip of its own).
    Slerp,
    /// SQUAD on each segment, with Shoemake's tangents of all keys.
    Squad,
    /// SQUAD with the tangent as the lecture prints it (erratum E6): not in [`Method::ALL`],
    /// only where a lesson asks for it to show the mistake as motion.
    SquadPrinted,
}

impl Method {
    /// Every method, in the order the explorer lists them.
    pub const ALL: [Method; 3] = [Method::Lerp, Method::Slerp, Method::Squad];

    /// "LERP", "SLERP", "SQUAD".
    pub fn name(self) -> &'static str {
        match self {
            Method::Lerp => "LERP",
            Method::Slerp => "SLERP",
            Method::Squad => "SQUAD",
            Method::SquadPrinted => "SQUAD(lec)",
        }
    }

    /// The fewest keys the method runs on: 2 for LERP and SLERP; 4 for SQUAD, the fewest
    /// with a segment whose two ends both have a neighbour on either side (with fewer, every
    /// tangent uses an end key as its own neighbour).
    pub fn min_keys(self) -> usize {
        match self {
            Method::Lerp | Method::Slerp => 2,
            Method::Squad | Method::SquadPrinted => 4,
        }
    }
}

/// A method prepared over a chain of keys: keys normalised (and aligned when the shortest
/// path is enforced), SQUAD's tangents computed once.
#[derive(Debug, Clone, PartialEq)]
pub struct Spline {
    method: Method,
    keys: Vec<DQuat>,
    tangents: Vec<DQuat>,
}

impl Spline {
    /// Prepare `method` over `keys`. Each key is normalised, `q / |q|` (a key is an
    /// orientation; its length means nothing). Errors: fewer than [`Method::min_keys`] keys,
    /// a key that is zero or not finite, and — without the shortest path — two consecutive
    /// keys that are antipodal (`q' = −q`: no path between them is shorter than another).
    pub fn new(keys: &[DQuat], method: Method, shortest: bool) -> MathResult<Spline> {
        let needed = method.min_keys();
        if keys.len() < needed {
            return Err(MathError::TooFewKeys {
                method: method.name(),
                needed,
                got: keys.len(),
            });
        }
        let unit: Vec<DQuat> = keys
            .iter()
            .map(|&k| unit_key(k))
            .collect::<MathResult<_>>()?;
        let keys = if shortest {
            align_hemispheres(&unit)
        } else {
            if let Some(i) = first_antipodal(&unit) {
                return Err(MathError::AntipodalNeighbours {
                    index: i,
                    dot: dot(unit[i], unit[i + 1]),
                });
            }
            unit
        };
        let tangents = match method {
            Method::Squad => squad_tangents(&keys)?,
            Method::SquadPrinted => squad_tangents_printed(&keys)?,
            Method::Lerp | Method::Slerp => Vec::new(),
        };
        Ok(Spline {
            method,
            keys,
            tangents,
        })
    }

    /// The keys as the method uses them: unit, and aligned when the shortest path is enforced.
    pub fn keys(&self) -> &[DQuat] {
        &self.keys
    }

    /// SQUAD's tangent `a_i` of every key (empty for LERP and SLERP).
    pub fn tangents(&self) -> &[DQuat] {
        &self.tangents
    }

    /// The number of segments, `n − 1` (at least 1).
    pub fn segments(&self) -> usize {
        self.keys.len() - 1
    }

    /// The last value of s, `n − 1`.
    pub fn end(&self) -> f64 {
        self.segments() as f64
    }

    /// The segment `i = ⌊s⌋` and local `t = s − i` of `s`, clamped to `[0, n − 1]`; the last
    /// key belongs to the last segment (`t = 1`). NaN is an error.
    pub fn locate(&self, s: f64) -> MathResult<(usize, f64)> {
        if s.is_nan() {
            return Err(MathError::NotFinite {
                what: "the interpolation parameter",
            });
        }
        let s = s.clamp(0.0, self.end());
        let i = (s.floor() as usize).min(self.segments() - 1);
        Ok((i, s - i as f64))
    }

    /// The method's formula on segment `i` (clamped to the last) at local `t`, for any t:
    /// past `[0, 1]` it continues the same formula, so a derivative at a key is the one of
    /// the segment it belongs to.
    ///
    /// - LERP: `(1 − t) q_i + t q_{i+1}`
    /// - SLERP: `sin((1 − t)θ)/sin θ · q_i + sin(tθ)/sin θ · q_{i+1}`, `θ = acos(q_i · q_{i+1})`
    /// - SQUAD: `slerp(slerp(q_i, q_{i+1}, t), slerp(a_i, a_{i+1}, t), 2t(1 − t))`
    pub fn on_segment(&self, i: usize, t: f64) -> MathResult<DQuat> {
        let i = i.min(self.segments() - 1);
        let (a, b) = (self.keys[i], self.keys[i + 1]);
        match self.method {
            Method::Lerp => Ok(lerp(a, b, t)),
            Method::Slerp => slerp(a, b, t),
            Method::Squad | Method::SquadPrinted => {
                squad(a, b, self.tangents[i], self.tangents[i + 1], t)
            }
        }
    }

    /// `q(s)` as the method computes it (LERP's is shorter than 1 between distinct keys).
    pub fn value(&self, s: f64) -> MathResult<DQuat> {
        let (i, t) = self.locate(s)?;
        self.on_segment(i, t)
    }

    /// The orientation shown at `s`: `q(s) / |q(s)|`. Only LERP changes here (it becomes NLERP).
    pub fn orientation(&self, s: f64) -> MathResult<DQuat> {
        unit_key(self.value(s)?)
    }

    /// `|q(s)|`: LERP's length, 1 for SLERP and SQUAD (up to rounding).
    pub fn norm(&self, s: f64) -> MathResult<f64> {
        Ok(norm(self.value(s)?))
    }
}

/// The numbers in a method's formula at one `s`, to show the formula with its values put in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Terms {
    /// The segment `i` and the local `t`.
    pub segment: usize,
    pub t: f64,
    /// The segment's keys `(q_i, q_{i+1})` as the method uses them.
    pub keys: (DQuat, DQuat),
    /// `θ = angle_between(q_i, q_{i+1})`.
    pub theta: f64,
    /// The weights of the two keys: `(1 − t, t)` for LERP; [`slerp_weights`] for SLERP and
    /// for SQUAD's inner SLERP between the keys.
    pub weights: (f64, f64),
    /// SQUAD's further terms.
    pub squad: Option<SquadTerms>,
    /// `q(s)` as the method computes it.
    pub value: DQuat,
}

/// SQUAD's terms beyond the keys: `slerp(p, r, h)` with `p = slerp(q_i, q_{i+1}, t)`,
/// `r = slerp(a_i, a_{i+1}, t)` and `h = 2t(1 − t)` (see [`squad_parts`] for antipodal tangents).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SquadTerms {
    /// The tangents `(a_i, a_{i+1})`.
    pub tangents: (DQuat, DQuat),
    /// `p`, between the keys.
    pub between_keys: DQuat,
    /// `r`, between the tangents.
    pub between_tangents: DQuat,
    /// `h = 2t(1 − t)`.
    pub blend: f64,
}

impl Spline {
    /// The terms of the formula at `s` (see [`Terms`]).
    pub fn terms(&self, s: f64) -> MathResult<Terms> {
        let (i, t) = self.locate(s)?;
        let keys = (self.keys[i], self.keys[i + 1]);
        let weights = match self.method {
            Method::Lerp => (1.0 - t, t),
            Method::Slerp | Method::Squad | Method::SquadPrinted => {
                slerp_weights(keys.0, keys.1, t)?
            }
        };
        let squad = match self.method {
            Method::Squad | Method::SquadPrinted => {
                let tangents = (self.tangents[i], self.tangents[i + 1]);
                let (between_keys, between_tangents, blend) =
                    squad_parts(keys.0, keys.1, tangents.0, tangents.1, t)?;
                Some(SquadTerms {
                    tangents,
                    between_keys,
                    between_tangents,
                    blend,
                })
            }
            Method::Lerp | Method::Slerp => None,
        };
        Ok(Terms {
            segment: i,
            t,
            keys,
            theta: angle_between(keys.0, keys.1),
            weights,
            squad,
            value: self.on_segment(i, t)?,
        })
    }
}

/// `q / |q|` for a key or a sample: not finite or (near) zero is an error.
pub fn unit_key(q: DQuat) -> MathResult<DQuat> {
    if !q.is_finite() {
        return Err(MathError::NotFinite {
            what: "a key orientation",
        });
    }
    let n = norm(q);
    if !(n > ZERO_LENGTH) {
        return Err(MathError::ZeroQuaternion {
            what: "orientation",
        });
    }
    Ok(scale(q, 1.0 / n))
}

/// The first `i` with `q_{i+1} = −q_i` for unit keys: `|q_i + q_{i+1}| = 2 cos(θ/2)`, which
/// near θ = π is `sin θ` to first order, below SLERP's parallel threshold.
fn first_antipodal(keys: &[DQuat]) -> Option<usize> {
    keys.windows(2)
        .position(|w| norm(add(w[0], w[1])) < SLERP_PARALLEL_SIN)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::quat::{from_axis_angle, mul, neg};
    use glam::{DVec3, DVec4};

    fn q_close(a: DQuat, b: DQuat) -> bool {
        DVec4::from(a).abs_diff_eq(DVec4::from(b), 1e-12)
    }

    fn z(a: f64) -> DQuat {
        from_axis_angle(DVec3::Z, a).unwrap()
    }

    #[test]
    fn segments_and_local_parameter() {
        let s = Spline::new(&[z(0.0), z(1.0), z(2.0)], Method::Slerp, true).unwrap();
        assert_eq!(s.segments(), 2);
        assert_eq!(s.locate(0.0), Ok((0, 0.0)));
        assert_eq!(s.locate(1.25), Ok((1, 0.25)));
        assert_eq!(s.locate(2.0), Ok((1, 1.0)));
        assert_eq!(s.locate(9.0), Ok((1, 1.0)));
        assert_eq!(s.locate(-1.0), Ok((0, 0.0)));
        assert!(s.locate(f64::NAN).is_err());
        assert!(q_close(s.value(1.5).unwrap(), z(1.5)));
    }

    #[test]
    fn keys_are_normalised_and_aligned_only_when_asked() {
        let keys = [scale(z(0.0), 2.0), neg(z(1.0))];
        let short = Spline::new(&keys, Method::Lerp, true).unwrap();
        assert!(q_close(short.keys()[0], z(0.0)) && q_close(short.keys()[1], z(1.0)));
        let raw = Spline::new(&keys, Method::Lerp, false).unwrap();
        assert!(q_close(raw.keys()[1], neg(z(1.0))));
        // Raw LERP between q and a negated neighbour dips deep: |lerp(½)| = √((1 + q1·q2)/2).
        let expected = ((1.0 - (0.5f64).cos()) / 2.0).sqrt();
        assert!((raw.norm(0.5).unwrap() - expected).abs() < 1e-12);
        assert!((short.norm(0.5).unwrap() - ((1.0 + 0.5f64.cos()) / 2.0).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn degenerate_keys_are_errors() {
        let q = z(0.3);
        assert!(matches!(
            Spline::new(&[q], Method::Lerp, true),
            Err(MathError::TooFewKeys {
                needed: 2,
                got: 1,
                ..
            })
        ));
        assert!(matches!(
            Spline::new(&[q, q, q], Method::Squad, true),
            Err(MathError::TooFewKeys { needed: 4, .. })
        ));
        assert!(
            Spline::new(
                &[q, DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)],
                Method::Slerp,
                true
            )
            .is_err()
        );
        assert!(
            Spline::new(
                &[q, DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0)],
                Method::Slerp,
                true
            )
            .is_err()
        );
        for m in Method::ALL {
            let keys = [q, z(1.0), neg(z(1.0)), z(2.0)];
            assert!(matches!(
                Spline::new(&keys, m, false),
                Err(MathError::AntipodalNeighbours { index: 1, .. })
            ));
            assert!(Spline::new(&keys, m, true).is_ok());
        }
    }

    #[test]
    fn raw_slerp_goes_the_long_way() {
        let keys = [z(0.0), neg(z(1.0))];
        let raw = Spline::new(&keys, Method::Slerp, false).unwrap();
        let short = Spline::new(&keys, Method::Slerp, true).unwrap();
        // The long way: turning by 1 − 2π about z, through the rotation by π − ½ halfway.
        let mid = raw.orientation(0.5).unwrap();
        assert!(q_close(mid, z((1.0 - std::f64::consts::TAU) / 2.0)));
        assert!(q_close(short.orientation(0.5).unwrap(), z(0.5)));
    }

    #[test]
    fn terms_rebuild_the_value() {
        let keys = [
            z(0.0),
            z(1.0),
            mul(from_axis_angle(DVec3::X, 0.7).unwrap(), z(2.0)),
            z(3.0),
        ];
        for m in Method::ALL {
            let spline = Spline::new(&keys, m, true).unwrap();
            let terms = spline.terms(1.25).unwrap();
            assert_eq!((terms.segment, terms.t), (1, 0.25));
            let (w1, w2) = terms.weights;
            let between = add(scale(terms.keys.0, w1), scale(terms.keys.1, w2));
            match terms.squad {
                None => assert!(q_close(between, terms.value)),
                Some(sq) => {
                    assert!(q_close(between, sq.between_keys));
                    let outer = slerp(sq.between_keys, sq.between_tangents, sq.blend).unwrap();
                    assert!(q_close(outer, terms.value));
                }
            }
        }
    }

    #[test]
    fn squad_goes_through_every_key() {
        let keys = [
            z(0.0),
            z(1.0),
            mul(from_axis_angle(DVec3::X, 0.7).unwrap(), z(2.0)),
            z(3.0),
        ];
        for shortest in [true, false] {
            let s = Spline::new(&keys, Method::Squad, shortest).unwrap();
            assert_eq!(s.tangents().len(), 4);
            for (i, k) in s.keys().iter().enumerate() {
                assert!(q_close(s.value(i as f64).unwrap(), *k));
            }
        }
    }
}
