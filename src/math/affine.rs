//! Translation, scale, shear and rotation about a pivot, as 4x4 homogeneous
//! matrices acting on column vectors (`p' = M p`, points `[x, y, z, 1]`).

use glam::{DMat4, DVec3, DVec4};

use super::error::{MathError, MathResult};

/// `T(d)`: the translation by `d`.
///
/// ```text
/// [1 0 0 dx]
/// [0 1 0 dy]      p' = p + d for a point (w = 1);
/// [0 0 1 dz]      a direction (w = 0) is unchanged.
/// [0 0 0  1]
/// ```
pub fn translation(d: DVec3) -> DMat4 {
    DMat4::from_translation(d)
}

/// `T(d)⁻¹ = T(−d)`: the translation back.
pub fn translation_inverse(d: DVec3) -> DMat4 {
    translation(-d)
}

/// `S(s)`: the scale by `sx, sy, sz` along the axes, `diag(sx, sy, sz, 1)`.
/// A negative factor mirrors; a zero factor flattens (and has no inverse).
pub fn scale(s: DVec3) -> DMat4 {
    DMat4::from_scale(s)
}

/// `S(s)⁻¹ = S(1/sx, 1/sy, 1/sz)`. A zero factor is an error, and so is one below
/// `f64::MIN_POSITIVE` (≈ 2.2e-308, a subnormal number) in size, whose reciprocal overflows.
pub fn scale_inverse(s: DVec3) -> MathResult<DMat4> {
    for (axis, v) in [('x', s.x), ('y', s.y), ('z', s.z)] {
        if !(v.abs() >= f64::MIN_POSITIVE) {
            return Err(MathError::ZeroScale { axis });
        }
    }
    Ok(scale(DVec3::ONE / s))
}

/// Below this `|sin θ|` (for cot) or `|cos θ|` (for tan) θ counts as a pole: the float
/// nearest to 90° has `cos = 6.1e-17`, where `tan` would return 1.6e16.
pub const POLE: f64 = 1e-15;

/// `cot θ = cos θ / sin θ`; an error where `sin θ = 0` (θ a multiple of π).
pub fn cot(theta: f64) -> MathResult<f64> {
    let (s, c) = theta.sin_cos();
    if s.abs() < POLE {
        return Err(MathError::Pole {
            function: "cot",
            theta,
            zero: "sin θ",
        });
    }
    Ok(c / s)
}

/// `tan θ = sin θ / cos θ`; an error where `cos θ = 0` (θ = 90° + a multiple of 180°).
pub fn tan(theta: f64) -> MathResult<f64> {
    let (s, c) = theta.sin_cos();
    if c.abs() < POLE {
        return Err(MathError::Pole {
            function: "tan",
            theta,
            zero: "cos θ",
        });
    }
    Ok(s / c)
}

/// The lecture's shear `H_xy(θ)`: `x' = x + y cot θ`, `y' = y`, `z' = z`.
///
/// θ is the angle the sheared y axis makes with the x axis (`tan θ = y / (x' − x)`),
/// so θ = 90° is the identity and θ → 0 shears without bound (an error at 0).
///
/// ```text
/// [1 cot θ 0 0]
/// [0   1   0 0]
/// [0   0   1 0]
/// [0   0   0 1]
/// ```
pub fn shear_xy(theta: f64) -> MathResult<DMat4> {
    Ok(shear(Shear {
        xy: cot(theta).map_err(|_| MathError::ShearUndefined { theta })?,
        ..Shear::default()
    }))
}

/// The coefficients of a general shear: `xy` is how much of `y` is added to `x`, and so on.
/// `x' = x + xy·y + xz·z`, `y' = y + yx·x + yz·z`, `z' = z + zx·x + zy·y`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Shear {
    pub xy: f64,
    pub xz: f64,
    pub yx: f64,
    pub yz: f64,
    pub zx: f64,
    pub zy: f64,
}

/// The general shear matrix (row-major as written):
///
/// ```text
/// [ 1  xy xz 0]
/// [yx  1  yz 0]
/// [zx zy  1  0]
/// [ 0  0  0  1]
/// ```
pub fn shear(h: Shear) -> DMat4 {
    // glam takes columns.
    DMat4::from_cols(
        DVec4::new(1.0, h.yx, h.zx, 0.0),
        DVec4::new(h.xy, 1.0, h.zy, 0.0),
        DVec4::new(h.xz, h.yz, 1.0, 0.0),
        DVec4::W,
    )
}

/// Rotation (or any transform) `m` about the pivot `p` instead of the origin:
/// `T(p) · m · T(−p)` — move the pivot to the origin, apply `m`, move back.
///
/// For `m = Rz(θ)` and `p = (xf, yf, zf)` this is the lecture's closed form
///
/// ```text
/// [cos θ  −sin θ  0  xf − xf cos θ + yf sin θ]
/// [sin θ   cos θ  0  yf − xf sin θ − yf cos θ]
/// [  0       0    1             0            ]
/// [  0       0    0             1            ]
/// ```
pub fn about_pivot(p: DVec3, m: DMat4) -> DMat4 {
    translation(p) * m * translation(-p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rotation::rot_z;

    fn close(a: DMat4, b: DMat4) -> bool {
        a.abs_diff_eq(b, 1e-12)
    }

    #[test]
    fn translation_moves_points_not_directions() {
        let t = translation(DVec3::new(1.0, 2.0, 3.0));
        assert_eq!(
            t * DVec4::new(1.0, 1.0, 1.0, 1.0),
            DVec4::new(2.0, 3.0, 4.0, 1.0)
        );
        assert_eq!(
            t * DVec4::new(1.0, 1.0, 1.0, 0.0),
            DVec4::new(1.0, 1.0, 1.0, 0.0)
        );
        assert!(close(
            t * translation_inverse(DVec3::new(1.0, 2.0, 3.0)),
            DMat4::IDENTITY
        ));
    }

    #[test]
    fn scale_inverse_undoes_scale_and_rejects_zero() {
        let s = DVec3::new(2.0, -4.0, 0.5);
        assert!(close(scale(s) * scale_inverse(s).unwrap(), DMat4::IDENTITY));
        assert_eq!(
            scale_inverse(DVec3::new(1.0, 0.0, 1.0)),
            Err(MathError::ZeroScale { axis: 'y' })
        );
    }

    #[test]
    fn scale_inverse_rejects_factors_whose_reciprocal_overflows() {
        // Regression: only exact zero was rejected, so a subnormal factor gave an infinite
        // entry. Found by tests/it/math (degenerate).
        assert_eq!(
            scale_inverse(DVec3::new(1.0, -1e-310, 1.0)),
            Err(MathError::ZeroScale { axis: 'y' })
        );
        let tiny = scale_inverse(DVec3::splat(f64::MIN_POSITIVE)).unwrap();
        assert!(tiny.is_finite());
    }

    #[test]
    fn shear_xy_adds_y_cot_theta_to_x() {
        let h = shear_xy(30f64.to_radians()).unwrap();
        let p = h * DVec4::new(1.0, 2.0, 3.0, 1.0);
        assert!((p.x - (1.0 + 2.0 * 3f64.sqrt())).abs() < 1e-12);
        assert_eq!((p.y, p.z, p.w), (2.0, 3.0, 1.0));
        // tan θ = y / (x' − x)
        assert!(((2.0 / (p.x - 1.0)) - 30f64.to_radians().tan()).abs() < 1e-12);
        // θ = 90°: no shear at all.
        assert!(close(
            shear_xy(90f64.to_radians()).unwrap(),
            DMat4::IDENTITY
        ));
        assert!(matches!(
            shear_xy(0.0),
            Err(MathError::ShearUndefined { .. })
        ));
        // The general poles carry no shear words, and tan has one at 90° as cot has at 0.
        let cot0 = cot(0.0).unwrap_err().to_string();
        assert_eq!(cot0, "cot θ is undefined at θ = 0° (sin θ = 0, a pole)");
        let tan90 = tan(90f64.to_radians()).unwrap_err().to_string();
        assert_eq!(tan90, "tan θ is undefined at θ = 90° (cos θ = 0, a pole)");
        assert!(tan(-270f64.to_radians()).is_err());
        assert!((tan(45f64.to_radians()).unwrap() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn general_shear_places_coefficients_row_major() {
        let h = shear(Shear {
            xz: 2.0,
            zy: 3.0,
            ..Shear::default()
        });
        let p = h * DVec4::new(1.0, 1.0, 1.0, 1.0);
        assert_eq!(p, DVec4::new(3.0, 1.0, 4.0, 1.0));
    }

    #[test]
    fn pivot_rotation_matches_the_lecture_closed_form() {
        let (xf, yf, th) = (2.0, -1.5, 0.7);
        let (s, c) = f64::sin_cos(th);
        let expected = DMat4::from_cols(
            DVec4::new(c, s, 0.0, 0.0),
            DVec4::new(-s, c, 0.0, 0.0),
            DVec4::Z,
            DVec4::new(xf - xf * c + yf * s, yf - xf * s - yf * c, 0.0, 1.0),
        );
        assert!(close(
            about_pivot(DVec3::new(xf, yf, 0.0), rot_z(th)),
            expected
        ));
        // The pivot itself does not move.
        let p = about_pivot(DVec3::new(xf, yf, 5.0), rot_z(th)) * DVec4::new(xf, yf, 5.0, 1.0);
        assert!(p.abs_diff_eq(DVec4::new(xf, yf, 5.0, 1.0), 1e-12));
    }
}
