//! How one number is written and when it counts as changed.

/// Decimals every number is shown with.
pub const DECIMALS: usize = 3;
/// The text shown for NaN and the infinities.
pub const UNDEFINED: &str = "undefined";
/// Two finite numbers further apart than this are a change worth highlighting.
pub const CHANGE_EPSILON: f64 = 1e-9;

/// `x` with [`DECIMALS`] decimals; a negative number that rounds to zero loses its sign
/// (`-0.000` is written `0.000`), and a non-finite one is [`UNDEFINED`].
pub fn format_number(x: f64) -> String {
    if !x.is_finite() {
        return UNDEFINED.to_string();
    }
    let text = format!("{x:.DECIMALS$}");
    match text.strip_prefix('-') {
        Some(magnitude) if magnitude.chars().all(|c| c == '0' || c == '.') => magnitude.to_string(),
        _ => text,
    }
}

/// Whether `now` differs from `before`: finite numbers by more than [`CHANGE_EPSILON`];
/// all non-finite numbers look alike ([`UNDEFINED`]), so only finiteness flipping counts.
pub fn number_changed(before: f64, now: f64) -> bool {
    match (before.is_finite(), now.is_finite()) {
        (true, true) => (now - before).abs() > CHANGE_EPSILON,
        (false, false) => false,
        _ => true,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_have_fixed_decimals_and_no_negative_zero() {
        assert_eq!(format_number(1.0), "1.000");
        assert_eq!(format_number(-2.5), "-2.500");
        assert_eq!(format_number(1.0 / 3.0), "0.333");
        assert_eq!(format_number(-0.0), "0.000");
        assert_eq!(format_number(-0.0001), "0.000");
        assert_eq!(format_number(-0.002), "-0.002");
        assert_eq!(format_number(1234.56789), "1234.568");
    }

    #[test]
    fn non_finite_numbers_are_undefined() {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(format_number(x), UNDEFINED);
        }
    }

    #[test]
    fn changes_beyond_the_epsilon_count() {
        assert!(!number_changed(1.0, 1.0 + 1e-10));
        assert!(number_changed(1.0, 1.0 + 1e-8));
        assert!(number_changed(0.0, f64::NAN));
        assert!(number_changed(f64::INFINITY, 0.0));
        assert!(!number_changed(f64::NAN, f64::NAN));
        assert!(!number_changed(f64::INFINITY, f64::NEG_INFINITY));
    }
}
