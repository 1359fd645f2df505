//! What the explorer draws that depends on the keys and the shortest-path setting but not
//! on the clock: for each method its spline, the path of the marked point and the curves of
//! the plot. Computed by the math layer once per change of keys, not once per frame.

use glam::{DQuat, DVec3};

use crate::math::MathError;
use crate::math::interp_path::{Method, Spline};
use crate::math::interp_sample::{norm_curve, point_path, speed_curve};
use crate::math::quat::rotate;

/// Points of the marked point's path per segment, at equal steps of s: their spacing on
/// screen shows the speed.
pub const PATH_SAMPLES: usize = 16;
/// Samples of the plot's curves per segment, both ends included.
pub const CURVE_SAMPLES: usize = 41;

/// One method over the keys, sampled.
#[derive(Debug, Clone, PartialEq)]
pub struct Sampled {
    pub spline: Spline,
    /// `(s, p(s))` of the marked point.
    pub path: Vec<(f64, DVec3)>,
    /// `(s, dθ/ds)`.
    pub speed: Vec<(f64, f64)>,
    /// `(s, |q(s)|)`, for LERP only (empty for the others, whose norm is 1).
    pub norm: Vec<(f64, f64)>,
}

/// A method and what it gives on the keys, or why it cannot run on them.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    pub method: Method,
    pub sampled: Result<Sampled, MathError>,
}

/// Every method's track, and the marked point at each key.
#[derive(Debug, Clone, PartialEq)]
pub struct Tracks {
    pub tracks: Vec<Track>,
    /// The marked point turned by each key (`None` for a key that is no rotation).
    pub key_points: Vec<Option<DVec3>>,
    /// The number of segments, `keys − 1` (0 for fewer than two keys).
    pub end: f64,
    /// The marked point, in model space.
    pub point: DVec3,
}

impl Tracks {
    /// Samples `methods` over `keys` for the marked `point`.
    pub fn compute(keys: &[DQuat], methods: &[Method], shortest: bool, point: DVec3) -> Self {
        let tracks = methods
            .iter()
            .map(|&method| Track {
                method,
                sampled: sample(keys, method, shortest, point),
            })
            .collect();
        Tracks {
            tracks,
            key_points: keys.iter().map(|&k| rotate(k, point).ok()).collect(),
            end: keys.len().saturating_sub(1) as f64,
            point,
        }
    }

    /// The track of `method`, if it is shown.
    pub fn get(&self, method: Method) -> Option<&Track> {
        self.tracks.iter().find(|t| t.method == method)
    }
}

fn sample(
    keys: &[DQuat],
    method: Method,
    shortest: bool,
    point: DVec3,
) -> Result<Sampled, MathError> {
    let spline = Spline::new(keys, method, shortest)?;
    let path = point_path(&spline, point, PATH_SAMPLES * spline.segments() + 1)?;
    let speed = speed_curve(&spline, CURVE_SAMPLES)?;
    let norm = match method {
        Method::Lerp => norm_curve(&spline, CURVE_SAMPLES)?,
        Method::Slerp | Method::Squad | Method::SquadPrinted => Vec::new(),
    };
    Ok(Sampled {
        spline,
        path,
        speed,
        norm,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::quat::from_axis_angle;

    fn z(a: f64) -> DQuat {
        from_axis_angle(DVec3::Z, a).unwrap()
    }

    #[test]
    fn every_method_is_sampled_or_says_why_not() {
        let keys = [z(0.0), z(1.0), z(2.0)];
        let t = Tracks::compute(&keys, &Method::ALL, true, DVec3::X);
        assert_eq!(t.end, 2.0);
        assert_eq!(t.key_points.len(), 3);
        let lerp = t.get(Method::Lerp).unwrap().sampled.as_ref().unwrap();
        assert_eq!(lerp.path.len(), 2 * PATH_SAMPLES + 1);
        assert_eq!(lerp.speed.len(), 2 * CURVE_SAMPLES);
        assert_eq!(lerp.norm.len(), 2 * CURVE_SAMPLES);
        let slerp = t.get(Method::Slerp).unwrap().sampled.as_ref().unwrap();
        assert!(slerp.norm.is_empty());
        // Three keys are too few for SQUAD.
        assert!(matches!(
            t.get(Method::Squad).unwrap().sampled,
            Err(MathError::TooFewKeys { .. })
        ));
        let none = Tracks::compute(&[], &[Method::Slerp], false, DVec3::X);
        assert_eq!(none.end, 0.0);
        assert!(none.tracks[0].sampled.is_err());
    }

    /// The plot's curves are sampled at every key exactly, from both sides: SLERP's speed
    /// steps there (a jump between two values at one s) and SQUAD's only bends (C¹: the
    /// same value from both sides, so the plot shows a corner, not a step).
    #[test]
    fn the_curves_are_sampled_at_each_key_from_both_sides() {
        let keys = [z(0.0), z(0.6), z(2.1), z(2.5)];
        let t = Tracks::compute(&keys, &[Method::Slerp, Method::Squad], true, DVec3::X);
        let at_key = |m: Method, k: f64| -> Vec<f64> {
            let sampled = t.get(m).unwrap().sampled.as_ref().unwrap();
            sampled
                .speed
                .iter()
                .filter(|(s, _)| *s == k)
                .map(|p| p.1)
                .collect()
        };
        for k in [1.0, 2.0] {
            let slerp = at_key(Method::Slerp, k);
            assert_eq!(slerp.len(), 2, "SLERP at s = {k}");
            assert!(
                (slerp[0] - slerp[1]).abs() > 0.1,
                "SLERP steps at s = {k}: {slerp:?}"
            );
            let squad = at_key(Method::Squad, k);
            assert_eq!(squad.len(), 2, "SQUAD at s = {k}");
            assert!(
                (squad[0] - squad[1]).abs() < 1e-6,
                "SQUAD is C¹ at s = {k}: {squad:?}"
            );
        }
    }
}
