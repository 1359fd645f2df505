//! Inverse and determinant of general 3x3 and 4x4 matrices, with singular input as an error.

use glam::{DMat3, DMat4};

use super::error::{MathError, MathResult};

/// Relative size below which a determinant counts as zero: `|det| < 1e-12 · ‖M‖ⁿ`
/// (n the dimension, ‖M‖ the largest entry), so the test does not depend on units.
pub const SINGULAR_DET: f64 = 1e-12;

/// `Ok(())` unless `|det| < 1e-12 · ‖M‖ⁿ` for a matrix with these `entries` (n = 3 or 4).
fn regular(det: f64, entries: &[f64], n: i32) -> MathResult<()> {
    let largest = entries.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if !(det.abs() > SINGULAR_DET * largest.powi(n)) {
        return Err(MathError::SingularMatrix { det });
    }
    Ok(())
}

/// `M⁻¹` of a 3x3 matrix; singular matrices (det ≈ 0 relative to the entries) are an error.
pub fn inverse3(m: DMat3) -> MathResult<DMat3> {
    regular(m.determinant(), &m.to_cols_array(), 3).map(|()| m.inverse())
}

/// `M⁻¹` of a 4x4 matrix; singular matrices (det ≈ 0 relative to the entries) are an error.
pub fn inverse4(m: DMat4) -> MathResult<DMat4> {
    regular(m.determinant(), &m.to_cols_array(), 4).map(|()| m.inverse())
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
}
