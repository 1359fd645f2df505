//! Quaternions `q = <x, y, z, w> = xi + yj + zk + w` (scalar last, as the lecture and glam
//! write them), also `<v, s>` with `v = (x, y, z)`, `s = w`. Stored in glam's `DQuat`;
//! every operation here is written out from its formula so that non-unit quaternions
//! behave as the algebra says (glam assumes unit length in several places).

use glam::{DMat3, DQuat, DVec3, DVec4};

use super::axis::unit;
use super::error::{MathError, MathResult, UNIT_TOLERANCE, ZERO_LENGTH};

/// `<x, y, z, w>`.
pub fn quat(x: f64, y: f64, z: f64, w: f64) -> DQuat {
    DQuat::from_xyzw(x, y, z, w)
}

fn from_parts(v: DVec3, s: f64) -> DQuat {
    quat(v.x, v.y, v.z, s)
}

/// The vector part `v = (x, y, z)`.
pub fn vector_part(q: DQuat) -> DVec3 {
    DVec3::new(q.x, q.y, q.z)
}

/// The rotation by θ about `axis` (normalised first; zero is an error):
/// `q = <a sin(θ/2), cos(θ/2)>`. It is a unit quaternion: `|q|² = sin²(θ/2)|a|² + cos²(θ/2) = 1`.
pub fn from_axis_angle(axis: DVec3, theta: f64) -> MathResult<DQuat> {
    let a = unit(axis, "the rotation axis")?;
    let (s, c) = (theta / 2.0).sin_cos();
    Ok(from_parts(a * s, c))
}

/// The quaternion of the Euler rotation `Rz(θz) Ry(θy) Rx(θx)`: `q = qz · qy · qx`,
/// with `qx = <sin(θx/2), 0, 0, cos(θx/2)>` and so on.
pub fn from_euler(angles: DVec3) -> DQuat {
    let axis_quat = |a: DVec3, t: f64| {
        let (s, c) = (t / 2.0).sin_cos();
        from_parts(a * s, c)
    };
    mul(
        mul(axis_quat(DVec3::Z, angles.z), axis_quat(DVec3::Y, angles.y)),
        axis_quat(DVec3::X, angles.x),
    )
}

/// `p · q = xp xq + yp yq + zp zq + wp wq = |p||q| cos φ`.
pub fn dot(p: DQuat, q: DQuat) -> f64 {
    DVec4::from(p).dot(DVec4::from(q))
}

/// The Hamilton product `q q' = <s v' + s' v + v × v', s s' − v · v'>`.
/// Not commutative: only the cross term changes sign when the factors swap.
/// (The lecture prints the cross term as `v' × v`, which is the product `q' q`.)
pub fn mul(q: DQuat, r: DQuat) -> DQuat {
    let (v, s) = (vector_part(q), q.w);
    let (v2, s2) = (vector_part(r), r.w);
    from_parts(v2 * s + v * s2 + v.cross(v2), s * s2 - v.dot(v2))
}

/// `−q = <−x, −y, −z, −w>`: the same rotation as `q`.
pub fn neg(q: DQuat) -> DQuat {
    scale(q, -1.0)
}

/// `p + q`, component by component.
pub fn add(p: DQuat, q: DQuat) -> DQuat {
    DQuat::from_vec4(DVec4::from(p) + DVec4::from(q))
}

/// `k q`, every component times `k`.
pub fn scale(q: DQuat, k: f64) -> DQuat {
    DQuat::from_vec4(DVec4::from(q) * k)
}

/// `|q| = √(x² + y² + z² + w²)`.
pub fn norm(q: DQuat) -> f64 {
    dot(q, q).sqrt()
}

/// `q / |q|`; the zero quaternion is an error.
pub fn normalize(q: DQuat) -> MathResult<DQuat> {
    let n = norm(q);
    if !(n > ZERO_LENGTH) {
        return Err(MathError::ZeroQuaternion {
            what: "direction to normalise",
        });
    }
    Ok(scale(q, 1.0 / n))
}

/// The conjugate `q* = <−v, s> = <−x, −y, −z, w>`.
pub fn conj(q: DQuat) -> DQuat {
    quat(-q.x, -q.y, -q.z, q.w)
}

/// The inverse `q⁻¹ = q* / |q|²`, so that `q q⁻¹ = q⁻¹ q = 1` for every non-zero q.
/// For a unit quaternion it is the conjugate. (The lecture prints `q* / |q|`, which is
/// only right when `|q| = 1`.)
pub fn inverse(q: DQuat) -> MathResult<DQuat> {
    let n2 = dot(q, q);
    if !(n2 > ZERO_LENGTH * ZERO_LENGTH) {
        return Err(MathError::ZeroQuaternion { what: "inverse" });
    }
    Ok(scale(conj(q), 1.0 / n2))
}

/// `exp(q)` for `q = <v, s>`: `e^s <v̂ sin|v|, cos|v|>`. For a pure quaternion
/// `<a θ, 0>` with unit a this is the lecture's `exp(<a θ, 0>) = <a sin θ, cos θ>`.
pub fn exp(q: DQuat) -> DQuat {
    let v = vector_part(q);
    let theta = v.length();
    let k = q.w.exp();
    // sin θ / θ → 1 as θ → 0.
    let sinc = if theta < 1e-8 {
        1.0 - theta * theta / 6.0
    } else {
        theta.sin() / theta
    };
    from_parts(v * (k * sinc), k * theta.cos())
}

/// `log(q)` of a unit quaternion `q = <a sin θ, cos θ>`: the pure quaternion `<a θ, 0>`,
/// with `a = v / |v|` and `θ = atan2(|v|, w)` in [0, π].
///
/// It does not normalise: a q further than 1e-6 from unit length is an error, because
/// `log` of a non-unit quaternion has a non-zero scalar part `ln|q|` that the lecture's
/// formula drops. Within the tolerance the result is that of `q / |q|`.
///
/// `log(1) = <0, 0, 0, 0>`. `log(−1)` is an error: `exp(<a π, 0>) = −1` for every unit
/// axis a, so no answer is the right one. Any q with a non-zero vector part, however near
/// −1, has its own axis and gets `θ` close to π.
pub fn log(q: DQuat) -> MathResult<DQuat> {
    let n = norm(q);
    if !((n - 1.0).abs() <= UNIT_TOLERANCE) {
        return Err(MathError::NotUnit { norm: n });
    }
    let (v, w) = (vector_part(q) / n, q.w / n);
    // |v| and a = v / |v| taken from v scaled by its largest component, so that neither
    // underflows for a tiny v; then `a θ` (θ / |v| itself would overflow near −1).
    let largest = v.abs().max_element();
    if largest == 0.0 {
        return if w > 0.0 {
            Ok(quat(0.0, 0.0, 0.0, 0.0))
        } else {
            Err(MathError::LogOfMinusOne)
        };
    }
    let scaled = v / largest;
    let len = largest * scaled.length();
    let theta = len.atan2(w);
    Ok(from_parts(scaled.normalize() * theta, 0.0))
}

/// The rotation matrix of q, `x ↦ q <x, 0> q⁻¹`, for any non-zero q:
/// the lecture's general form divided by `|q|²` (see [`to_mat3_homogeneous`]);
/// for a unit quaternion it equals [`to_mat3_reduced`].
pub fn to_mat3(q: DQuat) -> MathResult<DMat3> {
    let n2 = dot(q, q);
    if !(n2 > ZERO_LENGTH * ZERO_LENGTH) {
        return Err(MathError::ZeroQuaternion {
            what: "rotation matrix",
        });
    }
    Ok(to_mat3_homogeneous(q) * (1.0 / n2))
}

/// The lecture's general quaternion-to-matrix form (equal to `|q|² R` for non-unit q):
///
/// ```text
/// [x²−y²−z²+w²   2xy − 2wz    2xz + 2wy ]
/// [ 2xy + 2wz  −x²+y²−z²+w²   2yz − 2wx ]
/// [ 2xz − 2wy    2yz + 2wx  −x²−y²+z²+w²]
/// ```
pub fn to_mat3_homogeneous(q: DQuat) -> DMat3 {
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    rows(
        [
            x * x - y * y - z * z + w * w,
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            -x * x + y * y - z * z + w * w,
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            -x * x - y * y + z * z + w * w,
        ],
    )
}

/// The unit-quaternion reduction (using `x² + y² + z² + w² = 1`):
///
/// ```text
/// [1 − 2y² − 2z²   2xy − 2wz     2xz + 2wy  ]
/// [  2xy + 2wz   1 − 2x² − 2z²   2yz − 2wx  ]
/// [  2xz − 2wy     2yz + 2wx   1 − 2x² − 2y²]
/// ```
/// Only a rotation when `|q| = 1`.
pub fn to_mat3_reduced(q: DQuat) -> DMat3 {
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    rows(
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    )
}

/// A 3x3 matrix from its rows (glam stores columns).
pub fn rows(r0: [f64; 3], r1: [f64; 3], r2: [f64; 3]) -> DMat3 {
    DMat3::from_cols_array_2d(&[r0, r1, r2]).transpose()
}

/// How far a matrix may be from orthonormal (per entry of `RᵀR − I`) and still count as a rotation.
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// The unit quaternion of a rotation matrix (Shepperd's method: the largest of
/// `w, x, y, z` is found from the diagonal first, so no division by a small number).
/// Its scalar part is made ≥ 0. A matrix that is not a rotation is an error.
pub fn from_mat3(r: DMat3) -> MathResult<DQuat> {
    let orth = r.transpose() * r - DMat3::IDENTITY;
    let off = orth
        .to_cols_array()
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    if !(off <= ROTATION_TOLERANCE) || !((r.determinant() - 1.0).abs() <= ROTATION_TOLERANCE) {
        return Err(MathError::NotRotation);
    }
    let e = |row: usize, col: usize| r.col(col)[row];
    let trace = e(0, 0) + e(1, 1) + e(2, 2);
    let q = if trace > 0.0 {
        let s = 2.0 * (1.0 + trace).sqrt(); // s = 4w
        quat(
            (e(2, 1) - e(1, 2)) / s,
            (e(0, 2) - e(2, 0)) / s,
            (e(1, 0) - e(0, 1)) / s,
            s / 4.0,
        )
    } else if e(0, 0) >= e(1, 1) && e(0, 0) >= e(2, 2) {
        let s = 2.0 * (1.0 + e(0, 0) - e(1, 1) - e(2, 2)).sqrt(); // s = 4x
        quat(
            s / 4.0,
            (e(0, 1) + e(1, 0)) / s,
            (e(0, 2) + e(2, 0)) / s,
            (e(2, 1) - e(1, 2)) / s,
        )
    } else if e(1, 1) >= e(2, 2) {
        let s = 2.0 * (1.0 + e(1, 1) - e(0, 0) - e(2, 2)).sqrt(); // s = 4y
        quat(
            (e(0, 1) + e(1, 0)) / s,
            s / 4.0,
            (e(1, 2) + e(2, 1)) / s,
            (e(0, 2) - e(2, 0)) / s,
        )
    } else {
        let s = 2.0 * (1.0 + e(2, 2) - e(0, 0) - e(1, 1)).sqrt(); // s = 4z
        quat(
            (e(0, 2) + e(2, 0)) / s,
            (e(1, 2) + e(2, 1)) / s,
            s / 4.0,
            (e(1, 0) - e(0, 1)) / s,
        )
    };
    let q = if q.w < 0.0 { neg(q) } else { q };
    normalize(q)
}

/// Axis and angle of the rotation q (any non-zero q): `a = v / |v|`,
/// `θ = 2 atan2(|v|, w)` in [0, 2π] — never `2 acos(w)`, which loses all precision near
/// θ = 0 and fails when rounding makes `|w| > 1`. The identity (`v = 0`) has no axis: an error.
pub fn to_axis_angle(q: DQuat) -> MathResult<(DVec3, f64)> {
    if norm(q) <= ZERO_LENGTH {
        return Err(MathError::ZeroQuaternion {
            what: "rotation axis",
        });
    }
    let v = vector_part(q);
    let len = v.length();
    if len <= ZERO_LENGTH * norm(q) {
        return Err(MathError::IdentityHasNoAxis);
    }
    Ok((v / len, 2.0 * len.atan2(q.w)))
}

/// The angle alone, `2 atan2(|v|, w)`; 0 for the identity (where the axis is undefined).
pub fn angle(q: DQuat) -> f64 {
    2.0 * vector_part(q).length().atan2(q.w)
}

/// Rotate the vector x by q: the vector part of `q <x, 0> q⁻¹` (any non-zero q).
pub fn rotate(q: DQuat, x: DVec3) -> MathResult<DVec3> {
    let qi = inverse(q)?;
    Ok(vector_part(mul(mul(q, from_parts(x, 0.0)), qi)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn q_close(a: DQuat, b: DQuat) -> bool {
        DVec4::from(a).abs_diff_eq(DVec4::from(b), 1e-12)
    }

    #[test]
    fn imaginary_units_multiply_as_hamilton_wrote() {
        let (i, j, k, one) = (
            quat(1., 0., 0., 0.),
            quat(0., 1., 0., 0.),
            quat(0., 0., 1., 0.),
            DQuat::IDENTITY,
        );
        assert_eq!(mul(i, j), k);
        assert_eq!(mul(j, k), i);
        assert_eq!(mul(k, i), j);
        assert_eq!(mul(j, i), neg(k));
        for u in [i, j, k] {
            assert_eq!(mul(u, u), neg(one));
        }
        assert_eq!(mul(mul(i, j), k), neg(one));
    }

    #[test]
    fn product_cross_term_is_v_cross_v_prime() {
        // The lecture prints v' × v; that is q' q, not q q'.
        let q = quat(0.1, 0.2, 0.3, 0.9);
        let r = quat(-0.4, 0.5, 0.1, 0.7);
        let lecture = from_parts(
            vector_part(r) * q.w + vector_part(q) * r.w + vector_part(r).cross(vector_part(q)),
            q.w * r.w - vector_part(q).dot(vector_part(r)),
        );
        assert!(
            q_close(mul(q, r), q * r),
            "Hamilton product agrees with glam"
        );
        assert!(q_close(lecture, mul(r, q)));
        assert!(!q_close(lecture, mul(q, r)));
    }

    #[test]
    fn inverse_is_conjugate_over_norm_squared() {
        let q = quat(1.0, 2.0, -1.0, 3.0); // |q|² = 15
        let qi = inverse(q).unwrap();
        assert!(q_close(mul(q, qi), DQuat::IDENTITY));
        assert!(q_close(mul(qi, q), DQuat::IDENTITY));
        // The lecture's q*/|q| is off by the factor |q|.
        let lecture = scale(conj(q), 1.0 / norm(q));
        assert!(!q_close(mul(q, lecture), DQuat::IDENTITY));
        assert!(inverse(DQuat::from_xyzw(0., 0., 0., 0.)).is_err());
    }

    #[test]
    fn axis_angle_round_trip_and_identity() {
        let q = from_axis_angle(DVec3::new(0.0, 3.0, 4.0), 2.0).unwrap();
        let (a, t) = to_axis_angle(q).unwrap();
        assert!(a.abs_diff_eq(DVec3::new(0.0, 0.6, 0.8), 1e-15));
        assert!((t - 2.0).abs() < 1e-15);
        assert_eq!(
            to_axis_angle(DQuat::IDENTITY),
            Err(MathError::IdentityHasNoAxis)
        );
        // A tiny angle keeps its precision (acos would give ~1e-8 or 0 here).
        let tiny = from_axis_angle(DVec3::X, 1e-10).unwrap();
        assert!((to_axis_angle(tiny).unwrap().1 - 1e-10).abs() < 1e-24);
    }

    #[test]
    fn exp_and_log_are_inverse() {
        let q = from_axis_angle(DVec3::new(1.0, 1.0, 0.0), 1.2).unwrap();
        let l = log(q).unwrap();
        assert_eq!(l.w, 0.0);
        assert!((vector_part(l).length() - 0.6).abs() < 1e-15);
        assert!(q_close(exp(l), q));
        assert!(q_close(exp(quat(0., 0., 0., 0.)), DQuat::IDENTITY));
        assert!(matches!(
            log(quat(0., 0., 0., 2.)),
            Err(MathError::NotUnit { .. })
        ));
        // exp(<a θ, 0>) = <a sin θ, cos θ>
        assert!(q_close(
            exp(quat(0., 0., FRAC_PI_2, 0.)),
            quat(0., 0., 1., 0.)
        ));
    }

    #[test]
    fn log_near_minus_one_keeps_the_angle_near_pi() {
        // Regression: log used θ/|v| ≈ 1 whenever |v| < 1e-8, which is only right near +1;
        // near −1 (θ ≈ π) it returned v itself, and exp(log q) came back as ≈ +1.
        // Found by tests/it/math (exp_log).
        for q in [
            quat(0.0, 0.0, -1.0106430996148604e-15, -1.0),
            exp(quat(0.0, 0.0, PI - 1.1e-11, 0.0)),
            from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 2.0 * PI - 1e-9).unwrap(),
            quat(1e-320, 0.0, 0.0, -1.0),
        ] {
            let l = log(q).unwrap();
            assert!((vector_part(l).length() - PI).abs() < 1e-8, "log {q} = {l}");
            assert!(q_close(exp(l), q), "exp(log {q}) = {}", exp(l));
        }
        assert_eq!(log(neg(DQuat::IDENTITY)), Err(MathError::LogOfMinusOne));
        assert_eq!(log(DQuat::IDENTITY), Ok(quat(0.0, 0.0, 0.0, 0.0)));
    }

    #[test]
    fn matrix_forms_agree_for_unit_and_general_quaternions() {
        let q = from_axis_angle(DVec3::new(1.0, -2.0, 0.5), 0.8).unwrap();
        let r = to_mat3(q).unwrap();
        assert!(r.abs_diff_eq(DMat3::from_quat(q), 1e-14));
        assert!(r.abs_diff_eq(to_mat3_reduced(q), 1e-14));
        assert!(r.abs_diff_eq(to_mat3_homogeneous(q), 1e-14));
        let big = scale(q, 3.0);
        assert!(to_mat3(big).unwrap().abs_diff_eq(r, 1e-14));
        assert!(to_mat3_homogeneous(big).abs_diff_eq(r * 9.0, 1e-13));
        assert!(q_close(from_mat3(r).unwrap(), q));
        assert_eq!(
            from_mat3(DMat3::from_diagonal(DVec3::new(1., 1., 2.))),
            Err(MathError::NotRotation)
        );
    }

    #[test]
    fn from_mat3_handles_half_turns() {
        for axis in [DVec3::X, DVec3::Y, DVec3::Z, DVec3::new(1.0, 1.0, 0.0)] {
            let q = from_axis_angle(axis, PI).unwrap();
            let back = from_mat3(to_mat3(q).unwrap()).unwrap();
            assert!(q_close(back, q) || q_close(back, neg(q)), "{axis}");
        }
    }

    #[test]
    fn rotate_matches_the_matrix() {
        let q = quat(0.3, -0.2, 0.5, 1.7); // not unit on purpose
        let x = DVec3::new(1.0, 2.0, 3.0);
        let by_matrix = to_mat3(q).unwrap() * x;
        assert!(rotate(q, x).unwrap().abs_diff_eq(by_matrix, 1e-13));
        assert!(
            rotate(from_axis_angle(DVec3::Z, FRAC_PI_2).unwrap(), DVec3::X)
                .unwrap()
                .abs_diff_eq(DVec3::Y, 1e-15)
        );
    }

    #[test]
    fn euler_quaternion_matches_the_euler_matrix() {
        use crate::math::rotation::{euler, linear};
        let a = DVec3::new(0.3, -1.1, 2.0);
        assert!(
            to_mat3(from_euler(a))
                .unwrap()
                .abs_diff_eq(linear(euler(a)), 1e-14)
        );
    }
}
