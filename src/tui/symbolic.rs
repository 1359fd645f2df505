//! A lesson's `symbolic` form of a shown value: free text, laid out as a matrix when it
//! is written like one (`[[cos θ, −sin θ], [sin θ, cos θ]]`), or as a scalar times a
//! matrix (`(1 − cos θ) [[ax², ax ay, ax az], …]`, Rodrigues' third term).

use super::formula::{Glyphs, bracket_rows};

/// A symbolic form laid out: a factor written before a matrix, if any, and the rows.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Form {
    /// `(1 − cos θ)` in `(1 − cos θ) [[…]]`: the values panel puts it left of the matrix's
    /// first row, in the room the label leaves there, else on a line above.
    pub factor: Option<String>,
    /// Aligned rows in brackets, or the text on one line.
    pub rows: Vec<String>,
}

/// The layout of `text`: aligned rows in brackets when it is a list of two or more
/// equally long bracketed rows, with the factor written before such a matrix apart (so
/// that the form is as wide as the matrix: `sym(a)(1 − cos θ) =` beside a 3x3 fits the
/// text column at 80x24); else the text itself on one line.
pub fn lines(text: &str, glyphs: Glyphs) -> Form {
    let text = text.trim();
    if let Some(cells) = grid(text) {
        return Form {
            factor: None,
            rows: bracket_rows(&cells, glyphs),
        };
    }
    if let Some((factor, cells)) = scaled(text) {
        return Form {
            factor: Some(factor.to_string()),
            rows: bracket_rows(&cells, glyphs),
        };
    }
    Form {
        factor: None,
        rows: vec![text.to_string()],
    }
}

/// `factor [[…], …]`: the factor (no bracket in it) and the matrix's cells.
fn scaled(text: &str) -> Option<(&str, Vec<Vec<String>>)> {
    let start = text.find('[')?;
    let factor = text[..start].trim();
    (!factor.is_empty()).then_some(())?;
    Some((factor, grid(text[start..].trim())?))
}

/// The cells of `[[a, b], [c, d]]`, split at the commas that are not inside brackets or
/// parentheses; `None` when the text is not shaped like a matrix.
pub fn grid(text: &str) -> Option<Vec<Vec<String>>> {
    let inner = strip_brackets(text.trim())?;
    let rows: Vec<Vec<String>> = split_top(inner)
        .into_iter()
        .map(|row| {
            strip_brackets(row.trim()).map(|r| {
                split_top(r)
                    .into_iter()
                    .map(|c| c.trim().to_string())
                    .collect()
            })
        })
        .collect::<Option<_>>()?;
    let cols = rows.first()?.len();
    (rows.len() >= 2 && rows.iter().all(|r| r.len() == cols)).then_some(rows)
}

fn strip_brackets(s: &str) -> Option<&str> {
    s.strip_prefix('[')?.strip_suffix(']')
}

/// `s` split at the commas at nesting depth 0.
fn split_top(s: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut depth = 0i32;
    let mut start = 0;
    for (i, c) in s.char_indices() {
        match c {
            '[' | '(' => depth += 1,
            ']' | ')' => depth -= 1,
            ',' if depth == 0 => {
                out.push(&s[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(&s[start..]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrices_are_aligned_and_other_text_is_kept() {
        assert_eq!(
            lines("[[cos θ, −sin θ], [sin θ, cos θ]]", Glyphs::Unicode).rows,
            ["⎡ cos θ  −sin θ ⎤", "⎣ sin θ   cos θ ⎦"]
        );
        assert_eq!(
            grid("[[f(a, b), 1], [2, 3]]"),
            Some(vec![
                vec!["f(a, b)".to_string(), "1".into()],
                vec!["2".into(), "3".into()]
            ])
        );
        assert_eq!(
            lines("  x cos θ ", Glyphs::Unicode),
            Form {
                factor: None,
                rows: vec!["x cos θ".into()]
            }
        );
        // A text that only starts like a matrix stays one line.
        assert_eq!(lines("[1, 2] x", Glyphs::Unicode).rows, ["[1, 2] x"]);
        assert_eq!(grid("[[1, 2], [3]]"), None);
        assert_eq!(grid("[1, 2]"), None);
        assert_eq!(grid("[[1, 2], [3, 4]"), None);
    }

    #[test]
    fn a_factor_before_a_matrix_is_kept_apart() {
        let text = "(1 − cos θ) [[ax², ax ay, ax az], [ax ay, ay², ay az], [ax az, ay az, az²]]";
        let form = lines(text, Glyphs::Unicode);
        assert_eq!(form.factor.as_deref(), Some("(1 − cos θ)"));
        assert_eq!(
            form.rows,
            [
                "⎡   ax²  ax ay  ax az ⎤",
                "⎢ ax ay    ay²  ay az ⎥",
                "⎣ ax az  ay az    az² ⎦",
            ]
        );
        let ascii = lines("k [[1, 2], [3, 4]]", Glyphs::Ascii);
        assert_eq!(ascii.factor.as_deref(), Some("k"));
        assert_eq!(ascii.rows.len(), 2);
        // No factor, or a factor with a matrix that is not one: the text as it is.
        assert_eq!(
            lines(" [[1, 2], [3]]", Glyphs::Unicode).rows,
            ["[[1, 2], [3]]"]
        );
        let odd = lines("k [[1, 2], [3]]", Glyphs::Unicode);
        assert_eq!(
            (odd.factor, odd.rows),
            (None, vec!["k [[1, 2], [3]]".into()])
        );
    }
}
