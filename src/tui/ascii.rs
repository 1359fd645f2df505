//! Plain-ASCII spellings of the Unicode that lessons and the interface use, for
//! terminals whose locale is not UTF-8 (and `--ascii`): `θx` becomes `theta_x`, `uᵢ`
//! `u_i`, `x⊥` `x_perp`, `M⁻¹` `M^-1`, `±1` `+-1`, `½` `1/2`, `√3` `sqrt(3)`, `⎡`
//! `[`. Every spelling of text lives in this file (formulas are printed in the expression
//! language's own ASCII syntax by `formula`). A character with no spelling is written as
//! its code point, `<U+2225>` — never `?`, so a `?` on an ASCII screen is always one
//! the text itself has — and [`spell`] says which characters those were.

use crate::expr::lexer::SUPERSCRIPTS;
use crate::expr::lexer::greek_name;

/// Characters spelled the same wherever they stand (Greek letters come from the
/// expression language, `expr::lexer::greek_name`; the characters whose spelling
/// depends on their neighbours are in [`in_context`]).
const TABLE: &[(char, &str)] = &[
    // Arithmetic and relations.
    ('−', "-"),
    ('·', "*"),
    ('÷', "/"),
    ('±', "+-"),
    ('∓', "-+"),
    ('≈', "~"),
    ('≤', "<="),
    ('≥', ">="),
    ('≠', "!="),
    ('≡', "=="),
    ('∞', "infinity"),
    ('°', "deg"),
    ('′', "'"),
    ('″', "''"),
    ('‖', "||"),
    ('⟨', "<"),
    ('⟩', ">"),
    ('ℝ', "R"),
    ('ℕ', "N"),
    ('ℤ', "Z"),
    ('ℂ', "C"),
    ('∂', "d"),
    ('∑', "sum"),
    ('∈', " in "),
    ('↦', "|->"),
    ('⇒', "=>"),
    ('ŷ', "y_hat"),
    ('ẑ', "z_hat"),
    // The combining circumflex of `x̂`: the letter before it is the base.
    ('\u{302}', "_hat"),
    // Names with accents (Bézier).
    ('é', "e"),
    ('è', "e"),
    ('ö', "o"),
    ('ü', "u"),
    // Punctuation.
    ('–', "-"),
    ('—', "--"),
    ('…', "..."),
    ('’', "'"),
    ('‘', "'"),
    ('“', "\""),
    ('”', "\""),
    ('›', ">"),
    ('‹', "<"),
    ('•', "*"),
    ('\u{a0}', " "),
    // Arrows standing alone (a run of arrows names keys: see `arrow_keys`).
    ('→', "->"),
    ('←', "<-"),
    ('↑', "^"),
    ('↓', "v"),
    // Matrix brackets, box drawing and the interface's marks.
    ('⎡', "["),
    ('⎢', "|"),
    ('⎣', "["),
    ('⎤', "]"),
    ('⎥', "|"),
    ('⎦', "]"),
    ('─', "-"),
    ('│', "|"),
    ('┌', "+"),
    ('┐', "+"),
    ('└', "+"),
    ('┘', "+"),
    ('├', "+"),
    ('┤', "+"),
    ('┬', "+"),
    ('┴', "+"),
    ('┼', "+"),
    ('▶', ">"),
    ('▸', ">"),
    ('●', "o"),
    ('○', "."),
    ('◐', "~"),
    ('◑', "~"),
    ('⊘', "x"),
    ('✓', "+"),
    ('✗', "x"),
    ('⚠', "!"),
    ('❚', "|"),
    // The Korean keyboard's input key, 한/영, which the message for Hangul input names
    // (ASCII mode shows the English texts: no other Hangul reaches it).
    ('한', "Han"),
    ('영', "Yeong"),
];

/// Subscripts and the characters they lower; a run of them is written after one `_`
/// (`r₁₀` → `r_10`, `uᵢ` → `u_i`).
const SUBSCRIPTS: &[(char, char)] = &[
    ('₀', '0'),
    ('₁', '1'),
    ('₂', '2'),
    ('₃', '3'),
    ('₄', '4'),
    ('₅', '5'),
    ('₆', '6'),
    ('₇', '7'),
    ('₈', '8'),
    ('₉', '9'),
    ('₊', '+'),
    ('₋', '-'),
    ('ᵢ', 'i'),
    ('ⱼ', 'j'),
    ('ₖ', 'k'),
    ('ₙ', 'n'),
    ('ₓ', 'x'),
];

/// Vulgar fractions, written with a slash.
const FRACTIONS: &[(char, &str)] = &[
    ('½', "1/2"),
    ('⅓', "1/3"),
    ('⅔', "2/3"),
    ('¼', "1/4"),
    ('¾', "3/4"),
];

/// The arrow keys as key names, for a run of arrows (`←→` is `Left/Right`).
const ARROW_KEYS: &[(char, &str)] = &[('←', "Left"), ('→', "Right"), ('↑', "Up"), ('↓', "Down")];

/// The ASCII spelling of a text and the characters it had no spelling for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Spelling {
    /// The text in ASCII; a character without a spelling is there as `<U+XXXX>`.
    pub text: String,
    /// The characters without a spelling, in the order they came.
    pub unknown: Vec<char>,
}

/// `s` with every character outside ASCII spelled in ASCII.
pub fn ascii(s: &str) -> String {
    spell(s).text
}

/// `s` spelled in ASCII, with the characters that have no spelling.
pub fn spell(s: &str) -> Spelling {
    let chars: Vec<char> = s.chars().collect();
    let mut out = Spelling {
        text: String::with_capacity(s.len()),
        unknown: Vec::new(),
    };
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_ascii() {
            out.text.push(c);
            i += 1;
        } else if let Some(n) = lowered_or_raised(&chars[i..], &mut out.text) {
            i += n;
        } else if let Some(n) = arrow_keys(&chars[i..], &mut out.text) {
            i += n;
        } else if let Some(n) = product(&chars[i..], &mut out.text) {
            i += n;
        } else {
            let at = |back: usize| i.checked_sub(back).map(|j| chars[j]);
            let n = in_context(at(2), at(1), &chars[i..], &mut out.text).unwrap_or_else(|| {
                match alone(c) {
                    Some(a) => out.text.push_str(a),
                    None => {
                        out.text.push_str(&format!("<U+{:04X}>", u32::from(c)));
                        out.unknown.push(c);
                    }
                }
                1
            });
            i += n;
        }
    }
    out
}

/// A key name as the status bar and the panels' hints write it: a lone arrow is the
/// key's name (`→` → `Right`), anything else as [`ascii`] spells it.
pub fn key(s: &str) -> String {
    match ARROW_KEYS.iter().find(|(a, _)| s.chars().eq([*a])) {
        Some((_, name)) => (*name).to_string(),
        None => ascii(s),
    }
}

/// The spelling of a character that needs no context.
fn alone(c: char) -> Option<&'static str> {
    greek_name(c)
        .or_else(|| TABLE.iter().find(|(u, _)| *u == c).map(|(_, a)| *a))
        .or_else(|| FRACTIONS.iter().find(|(u, _)| *u == c).map(|(_, a)| *a))
}

/// A run of superscripts or subscripts at the start of `rest`, written to `out`; the
/// number of characters taken.
fn lowered_or_raised(rest: &[char], out: &mut String) -> Option<usize> {
    for (table, mark) in [(SUPERSCRIPTS, '^'), (SUBSCRIPTS, '_')] {
        let of = |c: &char| table.iter().find(|(u, _)| u == c).map(|(_, a)| *a);
        let run: String = rest.iter().map_while(of).collect();
        if !run.is_empty() {
            out.push(mark);
            out.push_str(&run);
            return Some(run.chars().count());
        }
    }
    None
}

/// Two or more arrows in a row, which name keys (`←→ turn`, `↑↓ choose`): written as
/// the keys' names, `Left/Right`, or `arrows` for all four; the characters taken.
fn arrow_keys(rest: &[char], out: &mut String) -> Option<usize> {
    let name = |c: &char| ARROW_KEYS.iter().find(|(a, _)| a == c).map(|(_, n)| *n);
    let names: Vec<&str> = rest.iter().map_while(name).collect();
    match names.len() {
        0 | 1 => None,
        4 if ARROW_KEYS.iter().all(|(_, n)| names.contains(n)) => {
            out.push_str("arrows");
            Some(4)
        }
        n => {
            out.push_str(&names.join("/"));
            Some(n)
        }
    }
}

/// A character of a name as the prose writes it (`q1`, `x⊥`, `θ_x`, `uᵢ`).
fn in_name(c: char) -> bool {
    c.is_ascii_alphanumeric()
        || c == '_'
        || greek_name(c).is_some()
        || matches!(c, '⊥' | '∥' | '\u{302}')
        || SUBSCRIPTS.iter().any(|(s, _)| *s == c)
}

/// The operand at the start of `rest`: a name or a group in parentheses; its length.
fn operand_after(rest: &[char]) -> usize {
    if rest.first() == Some(&'(') {
        let mut depth = 0;
        for (k, c) in rest.iter().enumerate() {
            match c {
                '(' => depth += 1,
                ')' if depth == 1 => return k + 1,
                ')' => depth -= 1,
                _ => {}
            }
        }
        return 0;
    }
    rest.iter().take_while(|c| in_name(**c)).count()
}

/// The operand at the end of the ASCII `out`: a name or a group in parentheses; its byte
/// length.
fn operand_before(out: &str) -> usize {
    if out.ends_with(')') {
        let mut depth = 0;
        for (k, c) in out.char_indices().rev() {
            match c {
                ')' => depth += 1,
                '(' if depth == 1 => return out.len() - k,
                '(' => depth -= 1,
                _ => {}
            }
        }
        return 0;
    }
    out.len()
        - out
            .trim_end_matches(|c: char| c.is_ascii_alphanumeric() || c == '_')
            .len()
}

/// `·` and `×` as the lecture means them, spelled so that they cannot be read as a product:
/// between two names (or a name and a group) `a·x` is `dot(a, x)` and `a × x`
/// `cross(a, x)`; next to a number, or after a group (`(1 − t)·a2`), they multiply (`*`;
/// `3×3` is a size, `3x3`); a spaced `·` whose left operand is more than a name
/// (`R x⊥ · x⊥`) is the word `dot`. Written to `out`; the characters taken.
fn product(rest: &[char], out: &mut String) -> Option<usize> {
    let c = *rest.first()?;
    let call = match c {
        '·' => "dot",
        '×' => "cross",
        _ => return None,
    };
    let spaced_left = out.ends_with(' ');
    let spaced_right = rest.get(1) == Some(&' ');
    let left_end = out.trim_end_matches(' ').len();
    let left_len = operand_before(&out[..left_end]);
    let left = out[left_end - left_len..left_end].to_string();
    let skip = 1 + usize::from(spaced_right);
    let right_len = operand_after(rest.get(skip..).unwrap_or_default());
    let right: String = rest[skip..skip + right_len].iter().collect();
    let number = |s: &str| !s.is_empty() && s.chars().all(|c| c.is_ascii_digit() || c == '.');
    if left.is_empty() || right.is_empty() || number(&left) || number(&right) {
        let sized = c == '×' && !spaced_left && !spaced_right && number(&left) && number(&right);
        out.push(if sized { 'x' } else { '*' });
        return Some(1);
    }
    if c == '·' && left.starts_with('(') && !right.starts_with('(') {
        out.push('*');
        return Some(1);
    }
    let before_left = out[..left_end - left_len].trim_end();
    let more_than_a_name = spaced_left
        && before_left
            .chars()
            .last()
            .is_some_and(|b| b.is_ascii_alphanumeric() || b == ')');
    if c == '·' && more_than_a_name {
        out.push_str("dot");
        return Some(1);
    }
    out.truncate(left_end - left_len);
    out.push_str(&format!("{call}({left}, {})", spell(&right).text));
    Some(skip + right_len)
}

/// The characters whose spelling depends on the ones around them, written to `out`;
/// the number of characters taken, or `None` when the first of `rest` is not one of
/// them. `before` is the character before `rest`, `before2` the one before that.
fn in_context(
    before2: Option<char>,
    before: Option<char>,
    rest: &[char],
    out: &mut String,
) -> Option<usize> {
    let c = rest[0];
    let after = rest.get(1).copied();
    let letter_before = before.is_some_and(|b| b.is_ascii_alphabetic() || greek_name(b).is_some());
    let differential = before == Some('d') && !before2.is_some_and(|b| b.is_ascii_alphanumeric());
    let word_before = before.is_some_and(|b| b.is_ascii_alphanumeric());
    let digit_before = before.is_some_and(|b| b.is_ascii_digit());
    match c {
        // `θx` is `theta_x` (as the lessons' params are named), `tθ` is `t theta`, but the
        // differential `dθ` stays one word, `dtheta`.
        _ if greek_name(c).is_some() => {
            if letter_before && !differential {
                out.push(' ');
            }
            out.push_str(greek_name(c)?);
            if after.is_some_and(|a| a.is_ascii_alphanumeric()) {
                out.push('_');
            }
        }
        // `x⊥` and `x∥` are the parts of x; standing alone the signs read as words.
        '⊥' => out.push_str(if word_before { "_perp" } else { "perp" }),
        '∥' => out.push_str(if word_before { "_par" } else { "||" }),
        // `1½` must not read as `11/2`.
        _ if digit_before && FRACTIONS.iter().any(|(f, _)| *f == c) => {
            out.push(' ');
            out.push_str(alone(c)?);
        }
        // `√3/2` is `sqrt(3)/2`, `√θ` `sqrt(theta)`, `√(…)` `sqrt(…)`.
        '√' => {
            out.push_str("sqrt");
            let operand: String = rest[1..]
                .iter()
                .take_while(|a| a.is_ascii_alphanumeric() || **a == '.' || **a == '_')
                .collect();
            if !operand.is_empty() {
                out.push_str(&format!("({operand})"));
                return Some(1 + operand.chars().count());
            }
            if let Some(name) = after.and_then(greek_name) {
                out.push_str(&format!("({name})"));
                return Some(2);
            }
        }
        _ => return None,
    }
    Some(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lesson_unicode_reads_in_ascii() {
        assert_eq!(
            ascii("Rz(θ)ᵀ = Rz(−θ), r₁₀"),
            "Rz(theta)^T = Rz(-theta), r_10"
        );
        assert_eq!(ascii("30° ≈ π/6 · 2"), "30deg ~ pi/6 * 2");
        // The dot and the cross product cannot be read as a product.
        assert_eq!(ascii("x∥ = (a·x) a"), "x_par = (dot(a, x)) a");
        assert_eq!(
            ascii("q1·q2 = −0.5, q2·(−q3) < 0"),
            "dot(q1, q2) = -0.5, dot(q2, (-q3)) < 0"
        );
        assert_eq!(
            ascii("w = a × x⊥ − a × x∥"),
            "w = cross(a, x_perp) - cross(a, x_par)"
        );
        assert_eq!(
            ascii("(1 − t)·a2, 2·θ, θ·2"),
            "(1 - t)*a2, 2*theta, theta*2"
        );
        assert_eq!(ascii("(R x⊥ · x⊥) x⊥"), "(R x_perp dot x_perp) x_perp");
        assert_eq!(ascii("plus 2 uᵢ uⱼ from sym"), "plus 2 u_i u_j from sym");
        assert_eq!(ascii("x∥ + x⊥, u ⊥ q1"), "x_par + x_perp, u perp q1");
        assert_eq!(ascii("θy = ±90°, w = ±1"), "theta_y = +-90deg, w = +-1");
        assert_eq!(ascii("t = ½, 1½, 2·¼"), "t = 1/2, 1 1/2, 2*1/4");
        assert_eq!(ascii("M⁻¹ x², q_i⁻¹"), "M^-1 x^2, q_i^-1");
        assert_eq!(
            ascii("√3/2, √θ, √(1 + t)"),
            "sqrt(3)/2, sqrt(theta), sqrt(1 + t)"
        );
        assert_eq!(ascii("a × x, a 3×3 block"), "cross(a, x), a 3x3 block");
        assert_eq!(
            ascii("dθ/ds, sin(tθ), odθ"),
            "dtheta/ds, sin(t theta), od theta"
        );
        assert_eq!(ascii("x̂ and ŷ"), "x_hat and y_hat");
        assert_eq!(ascii("2 tan(θ/2) → ∞"), "2 tan(theta/2) -> infinity");
        assert_eq!(ascii("axis–angle — done…"), "axis-angle -- done...");
        assert_eq!(ascii("a map of ℝ⁴, q⟨v, 0⟩q*"), "a map of R^4, q<v, 0>q*");
        assert!(ascii("⎡ 1 ⎤ ✓ → ─│└").is_ascii());
    }

    #[test]
    fn runs_of_arrows_are_keys_and_a_lone_one_is_an_arrow() {
        assert_eq!(
            ascii("←→ turn, ↑↓ choose"),
            "Left/Right turn, Up/Down choose"
        );
        assert_eq!(ascii("←→↑↓ orbit"), "arrows orbit");
        assert_eq!(ascii("x → y"), "x -> y");
        assert_eq!(key("→"), "Right");
        assert_eq!(key("↑↓"), "Up/Down");
        assert_eq!(key("Enter"), "Enter");
    }

    #[test]
    fn a_character_without_a_spelling_is_named_and_reported_never_a_question_mark() {
        let s = spell("회 x ∮ y?");
        assert_eq!(s.text, "<U+D68C> x <U+222E> y?");
        assert_eq!(s.unknown, ['회', '∮']);
        assert_eq!(ascii("(한/영)"), "(Han/Yeong)");
        assert!(spell("θ ⊥ ½").unknown.is_empty());
    }

    #[test]
    fn every_table_entry_is_ascii_and_listed_once() {
        let mut seen = std::collections::HashSet::new();
        for (c, a) in TABLE.iter().chain(FRACTIONS).chain(ARROW_KEYS) {
            assert!(a.is_ascii(), "{c}");
            assert!(!c.is_ascii(), "{c}");
            assert!(seen.insert((*c, *a)), "{c} twice");
        }
        for (c, a) in SUPERSCRIPTS.iter().chain(SUBSCRIPTS) {
            assert!(a.is_ascii() && !c.is_ascii(), "{c}");
            assert!(spell(&c.to_string()).unknown.is_empty());
        }
    }
}
