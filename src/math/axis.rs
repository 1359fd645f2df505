//! Rotation about an arbitrary axis: by alignment (the lecture's seven-matrix product),
//! and by the Rodrigues formula with its `sym` and `skew` matrices.

use glam::{DMat3, DMat4, DVec3};

use super::affine::translation;
use super::error::{MathError, MathResult, ZERO_LENGTH};
use super::rotation::{rot_x, rot_y, rot_z};

/// `v / |v|`, or an error naming `what` when `v` has (near) zero length.
///
/// The vector is first divided by its largest component, so `|v|` cannot overflow
/// (`[1e200, 1e200, 0]` has a direction). Zero means `|v| ≤ 1e-12`; a vector with an
/// infinite or NaN component has no direction either.
pub fn unit(v: DVec3, what: &'static str) -> MathResult<DVec3> {
    let largest = v.abs().max_element();
    if !(largest > 0.0) || !largest.is_finite() {
        return Err(MathError::ZeroVector { what });
    }
    let w = v / largest;
    let scaled = w.length();
    if !(largest * scaled > ZERO_LENGTH) {
        return Err(MathError::ZeroVector { what });
    }
    Ok(w / scaled)
}

/// The two alignment angles `(θx, θy)` for the direction `v` (normalised first):
/// `Rx(θx)` turns `v` into the xz-plane, then `Ry(θy)` turns it onto +z.
///
/// With `v = (αx, αy, αz)` unit and `d = √(αy² + αz²)`:
/// `cos θx = αz / d`, `sin θx = αy / d`, `cos θy = d`, `sin θy = −αx`.
/// (The lecture prints `cos θx = αx / d`, `d = √(αx² + αz²)` for the second angle and
/// `sin θy = αx`; those are wrong — its matrices are right.)
/// When `v` lies exactly on the x axis (`d = 0`), θx is 0 and `θy = ∓90°`. However small
/// a non-zero `d` is, `θx = atan2(αy, αz)` is still taken from it (it is exact to rounding),
/// so `Rx(θx)` really lands `v` on `+d` in the xz-plane and `align(v) v̂ = +z` holds to rounding.
pub fn alignment_angles(v: DVec3) -> MathResult<(f64, f64)> {
    let a = unit(v, "the axis direction")?;
    let d = a.y.hypot(a.z);
    let theta_x = if d == 0.0 { 0.0 } else { a.y.atan2(a.z) };
    let theta_y = (-a.x).atan2(d);
    Ok((theta_x, theta_y))
}

/// The alignment `Ry(θy) Rx(θx)`: the rotation that takes the direction `v` to +z.
pub fn align(v: DVec3) -> MathResult<DMat4> {
    let (theta_x, theta_y) = alignment_angles(v)?;
    Ok(rot_y(theta_y) * rot_x(theta_x))
}

/// Rotation by θ about the line through `p0` and `p1`, built as the lecture does:
///
/// `M = T(P0) Rx(−θx) Ry(−θy) Rz(θ) Ry(θy) Rx(θx) T(−P0)`, with θx, θy the
/// [`alignment_angles`] of `p1 − p0`. Positive θ is counter-clockwise seen from `p1`
/// looking back at `p0`.
pub fn rot_axis(p0: DVec3, p1: DVec3, theta: f64) -> MathResult<DMat4> {
    let (theta_x, theta_y) = alignment_angles(p1 - p0).map_err(|_| MathError::ZeroVector {
        what: "the axis p1 − p0 (the two points are the same)",
    })?;
    Ok(translation(p0)
        * rot_x(-theta_x)
        * rot_y(-theta_y)
        * rot_z(theta)
        * rot_y(theta_y)
        * rot_x(theta_x)
        * translation(-p0))
}

/// `sym(a) = a aᵀ`, the outer product: `sym(a) x = a (a · x)`, the part of x along a
/// (for unit a).
///
/// ```text
/// [ax²   ax·ay ax·az]
/// [ax·ay ay²   ay·az]
/// [ax·az ay·az az²  ]
/// ```
pub fn sym(a: DVec3) -> DMat3 {
    DMat3::from_cols(a * a.x, a * a.y, a * a.z)
}

/// `skew(a)`, the cross-product matrix: `skew(a) x = a × x`.
///
/// ```text
/// [  0  −az  ay]
/// [ az   0  −ax]
/// [−ay  ax   0 ]
/// ```
pub fn skew(a: DVec3) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(0.0, a.z, -a.y),
        DVec3::new(-a.z, 0.0, a.x),
        DVec3::new(a.y, -a.x, 0.0),
    )
}

/// Rodrigues: the rotation by θ about the axis `a` (normalised first; zero is an error),
///
/// `R = I cos θ + sym(a)(1 − cos θ) + skew(a) sin θ`,
///
/// so that `R x = x cos θ + a (a · x)(1 − cos θ) + (a × x) sin θ`.
pub fn rodrigues(axis: DVec3, theta: f64) -> MathResult<DMat3> {
    let a = unit(axis, "the rotation axis")?;
    let (s, c) = theta.sin_cos();
    Ok(DMat3::IDENTITY * c + sym(a) * (1.0 - c) + skew(a) * s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rotation::linear;
    use glam::DVec4;

    #[test]
    fn align_takes_the_direction_to_plus_z() {
        for v in [
            DVec3::new(1.0, 2.0, 3.0),
            DVec3::new(-1.0, 0.5, -2.0),
            DVec3::new(0.0, 0.0, -1.0),
            DVec3::X,
            DVec3::NEG_X,
            DVec3::Y,
        ] {
            let m = align(v).unwrap();
            let z = m * v.normalize().extend(0.0);
            assert!(z.abs_diff_eq(DVec4::Z, 1e-12), "{v} went to {z}");
        }
    }

    #[test]
    fn align_is_exact_for_directions_within_1e12_of_the_x_axis() {
        // Regression: θx used to be forced to 0 for d < 1e-12, leaving v at z = −d instead of
        // +d after Rx, so align(v) v̂ missed +z by 2d (1.2e-12 here) and rot_axis disagreed with
        // Rodrigues by as much. Found by tests/it/math (arbitrary_axis).
        for v in [
            DVec3::new(1.0, 0.0, -6.047904584060596e-13),
            DVec3::new(-1.0, 3e-13, -4e-13),
            DVec3::new(1.0, -1e-300, 0.0),
        ] {
            let z = align(v).unwrap() * v.normalize().extend(0.0);
            assert!(z.abs_diff_eq(DVec4::Z, 1e-15), "{v} went to {z}");
            let by_alignment = linear(rot_axis(DVec3::ZERO, v, 4.8).unwrap());
            let by_rodrigues = rodrigues(v, 4.8).unwrap();
            assert!(by_alignment.abs_diff_eq(by_rodrigues, 1e-15), "{v}");
        }
    }

    #[test]
    fn lecture_alignment_angles_are_the_corrected_ones() {
        // The lecture prints cos θx = αx/d and sin θy = αx; the right values are αz/d and −αx.
        let v = DVec3::new(2.0, 3.0, 6.0) / 7.0;
        let (tx, ty) = alignment_angles(v).unwrap();
        let d = (v.y * v.y + v.z * v.z).sqrt();
        assert!((tx.cos() - v.z / d).abs() < 1e-15);
        assert!((tx.sin() - v.y / d).abs() < 1e-15);
        assert!((ty.cos() - d).abs() < 1e-15);
        assert!((ty.sin() + v.x).abs() < 1e-15);
        assert!(
            (tx.cos() - v.x / d).abs() > 0.1,
            "the printed cos θx = αx/d must not hold"
        );
    }

    #[test]
    fn rot_axis_fixes_the_axis_and_matches_rodrigues() {
        let (p0, p1, th) = (DVec3::new(1.0, -2.0, 0.5), DVec3::new(2.0, 1.0, 3.0), 0.9);
        let m = rot_axis(p0, p1, th).unwrap();
        assert!((m * p0.extend(1.0)).abs_diff_eq(p0.extend(1.0), 1e-12));
        assert!((m * p1.extend(1.0)).abs_diff_eq(p1.extend(1.0), 1e-12));
        assert!(linear(m).abs_diff_eq(rodrigues(p1 - p0, th).unwrap(), 1e-12));
        assert!(rot_axis(p0, p0, th).is_err());
    }

    #[test]
    fn rodrigues_special_cases() {
        let th = 0.4;
        assert!(
            rodrigues(DVec3::X, th)
                .unwrap()
                .abs_diff_eq(linear(rot_x(th)), 1e-15)
        );
        assert!(
            rodrigues(DVec3::Y, th)
                .unwrap()
                .abs_diff_eq(linear(rot_y(th)), 1e-15)
        );
        assert!(
            rodrigues(DVec3::Z, th)
                .unwrap()
                .abs_diff_eq(linear(rot_z(th)), 1e-15)
        );
        assert!(
            rodrigues(DVec3::new(1.0, 2.0, 3.0), 0.0)
                .unwrap()
                .abs_diff_eq(DMat3::IDENTITY, 1e-15)
        );
        assert_eq!(
            rodrigues(DVec3::ZERO, th),
            Err(MathError::ZeroVector {
                what: "the rotation axis"
            })
        );
    }

    #[test]
    fn huge_vectors_keep_their_direction() {
        let u = unit(DVec3::new(1e200, 1e200, 0.0), "v").unwrap();
        assert!(u.abs_diff_eq(DVec3::new(1.0, 1.0, 0.0).normalize(), 1e-15));
        assert!(unit(DVec3::new(f64::INFINITY, 0.0, 0.0), "v").is_err());
    }

    #[test]
    fn sym_and_skew_act_as_projection_and_cross_product() {
        let a = DVec3::new(0.2, -0.7, 1.3);
        let x = DVec3::new(3.0, 1.0, -2.0);
        assert!((sym(a) * x).abs_diff_eq(a * a.dot(x), 1e-14));
        assert!((skew(a) * x).abs_diff_eq(a.cross(x), 1e-14));
    }
}
