//! How wide a line of live numbers may get: the columns are laid out for it, so that a
//! number turning negative as the student turns a parameter (or the explorer plays)
//! never moves the layout — which would also rewrite every cell beside it.

use ratatui::text::Line;

/// The width of `line` plus one cell for each number in it without a sign: a number
/// starts at a digit that follows neither a letter, a digit, `.` nor `-` (so `q1` and
/// `-0.5` need nothing more, `0.5` one cell).
pub fn room(line: &Line) -> usize {
    let text: String = line.spans.iter().map(|s| s.content.as_ref()).collect();
    let mut unsigned = 0;
    let mut before: Option<char> = None;
    for c in text.chars() {
        let starts = c.is_ascii_digit()
            && !before.is_some_and(|b| b.is_alphanumeric() || b == '.' || b == '-' || b == '−');
        if starts {
            unsigned += 1;
        }
        before = Some(c);
    }
    line.width() + unsigned
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_unsigned_number_gets_a_cell_for_its_sign() {
        assert_eq!(room(&Line::raw("p = <0.000, -0.500, 1.5>")), 24 + 2);
        assert_eq!(room(&Line::raw("q1 = slerp(a2, q3, t)")), 21);
        assert_eq!(room(&Line::raw("⎡ -1.000  0.000 ⎤")), 17 + 1);
        assert_eq!(room(&Line::raw("")), 0);
    }
}
