//! A lesson's `symbolic` form of a shown value: free text, laid out as a matrix when it
//! is written like one (`[[cos θ, −sin θ], [sin θ, cos θ]]`).

use super::formula::{Glyphs, bracket_rows};

/// The lines to show for `text`: aligned rows in brackets when it is a list of two or
/// more equally long bracketed rows, else the text itself on one line.
pub fn lines(text: &str, glyphs: Glyphs) -> Vec<String> {
    match grid(text) {
        Some(cells) => bracket_rows(&cells, glyphs),
        None => vec![text.trim().to_string()],
    }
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
            lines("[[cos θ, −sin θ], [sin θ, cos θ]]", Glyphs::Unicode),
            ["⎡ cos θ  −sin θ ⎤", "⎣ sin θ   cos θ ⎦"]
        );
        assert_eq!(
            grid("[[f(a, b), 1], [2, 3]]"),
            Some(vec![
                vec!["f(a, b)".to_string(), "1".into()],
                vec!["2".into(), "3".into()]
            ])
        );
        assert_eq!(lines("  x cos θ ", Glyphs::Unicode), ["x cos θ"]);
        assert_eq!(grid("[[1, 2], [3]]"), None);
        assert_eq!(grid("[1, 2]"), None);
        assert_eq!(grid("[[1, 2], [3, 4]"), None);
    }
}
