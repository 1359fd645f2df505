//! Inverse of general 3x3 and 4x4 matrices, with singular input as an error.

use glam::{DMat3, DMat4};

use super::error::{MathError, MathResult};

/// Relative size below which a determinant counts as zero: `|det(D⁻¹M)| < 1e-12`, where
/// D scales each row of M by its largest entry, so the test depends neither on units nor
/// on how different the rows' sizes are.
pub const SINGULAR_DET: f64 = 1e-12;

/// `M⁻¹` for the column-major `entries` of an `n` x `n` matrix, through `A = D⁻¹M` (each
/// row divided by its largest entry; `M⁻¹ = A⁻¹D⁻¹`): A's determinant is at most n! in
/// size, so entries near either end of the f64 range neither overflow it (1e200³ is
/// infinite) nor underflow it. `det` and `inverse` are glam's, applied to A.
fn equilibrated_inverse<const N: usize>(
    entries: [f64; N],
    n: usize,
    det: impl Fn(&[f64; N]) -> f64,
    inverse: impl Fn(&[f64; N]) -> [f64; N],
) -> MathResult<[f64; N]> {
    if entries.iter().any(|v| !v.is_finite()) {
        return Err(MathError::NotFinite {
            what: "an entry of the matrix",
        });
    }
    let rows: Vec<f64> = (0..n)
        .map(|r| (0..n).fold(0.0f64, |m, c| m.max(entries[c * n + r].abs())))
        .collect();
    if rows.contains(&0.0) {
        return Err(MathError::SingularMatrix { det: 0.0 });
    }
    let mut scaled = entries;
    for (i, v) in scaled.iter_mut().enumerate() {
        *v /= rows[i % n];
    }
    let d = det(&scaled);
    if !(d.abs() > SINGULAR_DET) {
        return Err(MathError::SingularMatrix {
            det: rows.iter().fold(d, |p, r| p * r),
        });
    }
    let mut inv = inverse(&scaled);
    for (i, v) in inv.iter_mut().enumerate() {
        *v /= rows[i / n];
    }
    if inv.iter().any(|v| !v.is_finite()) {
        return Err(MathError::NotFinite {
            what: "an entry of the inverse",
        });
    }
    Ok(inv)
}

/// `M⁻¹` of a 3x3 matrix; singular matrices (det ≈ 0 relative to the entries) are an error.
pub fn inverse3(m: DMat3) -> MathResult<DMat3> {
    equilibrated_inverse(
        m.to_cols_array(),
        3,
        |a| DMat3::from_cols_array(a).determinant(),
        |a| DMat3::from_cols_array(a).inverse().to_cols_array(),
    )
    .map(|a| DMat3::from_cols_array(&a))
}

/// `M⁻¹` of a 4x4 matrix; singular matrices (det ≈ 0 relative to the entries) are an error.
pub fn inverse4(m: DMat4) -> MathResult<DMat4> {
    equilibrated_inverse(
        m.to_cols_array(),
        4,
        |a| DMat4::from_cols_array(a).determinant(),
        |a| DMat4::from_cols_array(a).inverse().to_cols_array(),
    )
    .map(|a| DMat4::from_cols_array(&a))
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn inverse_of_regular_and_singular() {
        let m = DMat3::from_cols(
            DVec3::new(2.0, 0.0, 1.0),
            DVec3::Y,
            DVec3::new(0.0, 3.0, 1.0),
        );
        assert!((m * inverse3(m).unwrap()).abs_diff_eq(DMat3::IDENTITY, 1e-14));
        let flat = DMat4::from_scale(DVec3::new(1.0, 0.0, 1.0));
        assert!(matches!(
            inverse4(flat),
            Err(MathError::SingularMatrix { .. })
        ));
        assert!(inverse3(DMat3::ZERO).is_err());
    }

    #[test]
    fn entries_near_the_ends_of_the_range_invert() {
        let big = DMat3::from_diagonal(DVec3::splat(1e200));
        let inv = inverse3(big).expect("invertible");
        assert_eq!(inv, DMat3::from_diagonal(DVec3::splat(1e-200)));
        let small = DMat4::from_diagonal(glam::DVec4::splat(1e-200));
        assert!((inverse4(small).unwrap().col(0).x / 1e200 - 1.0).abs() < 1e-15);
        // Singular however large: relative, and worded without an infinite determinant.
        let flat = DMat3::from_cols(DVec3::splat(1e200), DVec3::splat(1e200), DVec3::Z);
        let err = inverse3(flat).unwrap_err();
        assert!(matches!(err, MathError::SingularMatrix { .. }), "{err}");
        assert!(!err.to_string().contains("inf"), "{err}");
        // An inverse too large for f64 is said so.
        let tiny = DMat3::from_diagonal(DVec3::splat(5e-324));
        assert_eq!(
            inverse3(tiny).unwrap_err().to_string(),
            "an entry of the inverse is not a finite number"
        );
    }

    #[test]
    fn a_nan_determinant_is_not_called_singular() {
        let mut m = DMat3::IDENTITY;
        m.x_axis.y = f64::NAN;
        let err = inverse3(m).unwrap_err();
        assert_eq!(
            err.to_string(),
            "an entry of the matrix is not a finite number"
        );
        let mut m = DMat4::IDENTITY;
        m.w_axis.w = f64::INFINITY;
        assert!(matches!(inverse4(m), Err(MathError::NotFinite { .. })));
    }
}
