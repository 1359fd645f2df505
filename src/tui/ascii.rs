//! Plain-ASCII spellings of the Unicode a lesson's prose uses, for terminals whose
//! locale is not UTF-8: `θ` becomes `theta`, `−` `-`, `²` `^2`; anything else not in
//! ASCII becomes `?`, so nothing the terminal cannot show is ever written.

/// Characters and their ASCII spelling, besides the Greek letters of the expression
/// language (`expr::lexer::greek_name`).
use crate::expr::lexer::greek_name;

const TABLE: &[(char, &str)] = &[
    ('−', "-"),
    ('–', "-"),
    ('—', "--"),
    ('·', "*"),
    ('×', "x"),
    ('²', "^2"),
    ('³', "^3"),
    ('⁻', "^-"),
    ('¹', "1"),
    ('ᵀ', "^T"),
    ('√', "sqrt"),
    ('°', "deg"),
    ('≈', "~"),
    ('≤', "<="),
    ('≥', ">="),
    ('≠', "!="),
    ('→', "->"),
    ('←', "<-"),
    ('↑', "^"),
    ('↓', "v"),
    ('▶', ">"),
    ('●', "o"),
    ('↦', "|->"),
    ('′', "'"),
    ('’', "'"),
    ('‘', "'"),
    ('“', "\""),
    ('”', "\""),
    ('‖', "||"),
    ('…', "..."),
    ('⎡', "["),
    ('⎣', "["),
    ('⎢', "|"),
    ('⎤', "]"),
    ('⎦', "]"),
    ('⎥', "|"),
    ('₀', "0"),
    ('₁', "1"),
    ('₂', "2"),
    ('₃', "3"),
];

/// `s` with every character outside ASCII spelled in ASCII (or `?`).
pub fn ascii(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c.is_ascii() {
            out.push(c);
        } else if let Some(a) =
            greek_name(c).or_else(|| TABLE.iter().find(|(u, _)| *u == c).map(|(_, a)| *a))
        {
            out.push_str(a);
        } else {
            out.push('?');
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lesson_unicode_reads_in_ascii() {
        assert_eq!(
            ascii("Rz(θ)ᵀ = Rz(−θ), r₁₀"),
            "Rz(theta)^T = Rz(-theta), r10"
        );
        assert_eq!(ascii("30° ≈ π/6 · 한"), "30deg ~ pi/6 * ?");
        assert!(ascii("⎡ 1 ⎤ ✓ →").is_ascii());
    }
}
