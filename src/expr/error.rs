//! Errors of the expression language: a message a student can read, in every language,
//! and the byte span of the input it is about.

use std::fmt;

use crate::text::Said;

use unicode_width::UnicodeWidthChar;

use crate::printable::shows_as_itself;

/// A half-open byte range `[start, end)` into the source text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Span {
    pub start: usize,
    pub end: usize,
}

impl Span {
    pub fn new(start: usize, end: usize) -> Self {
        Span { start, end }
    }

    /// The smallest span covering both.
    pub fn to(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }
}

/// A parse or evaluation error.
#[derive(Debug, Clone, PartialEq)]
pub struct ExprError {
    /// The message in every language (from the catalogue `text::expr`).
    pub message: Said,
    pub span: Span,
}

impl ExprError {
    pub fn new(message: Said, span: Span) -> Self {
        ExprError { message, span }
    }

    /// The source line with a caret line under the offending span, e.g.
    ///
    /// ```text
    /// 1 + * 2
    ///     ^ missing operand after '+'
    /// ```
    /// Long inputs are shown as a window around the span, and a long span by its first
    /// 40 characters. Characters that would not show as themselves (control characters,
    /// zero-width and direction marks, combining marks) are shown as `?`, and the carets
    /// are placed by display width, so they stay under the span after wide characters
    /// (CJK, full-width digits, emoji). The message is the one of each language.
    pub fn render(&self, source: &str) -> Said {
        const WINDOW: usize = 30;
        const MARK: usize = 40;
        let start = floor_char_boundary(source, self.span.start.min(source.len()));
        let end = floor_char_boundary(source, self.span.end.clamp(start, source.len()));
        // A long span shows its first MARK characters, then '…'.
        let (end, clipped) = match source[start..end].char_indices().nth(MARK) {
            Some((k, _)) => (start + k, true),
            None => (end, false),
        };
        let from = floor_char_boundary(source, start.saturating_sub(WINDOW));
        let to = if clipped {
            end
        } else {
            floor_char_boundary(source, (end + WINDOW).min(source.len()))
        };
        // Each character as shown, with its width in columns.
        let shown = |s: &str| -> (String, usize) {
            let mut out = String::new();
            let mut width = 0;
            for c in s.chars() {
                if shows_as_itself(c) {
                    out.push(c);
                    width += c.width().unwrap_or(1);
                } else {
                    out.push('?');
                    width += 1;
                }
            }
            (out, width)
        };
        let prefix = if from > 0 { "…" } else { "" };
        let suffix = if to < source.len() { "…" } else { "" };
        let (before, before_width) = shown(&source[from..start]);
        let (marked, marked_width) = shown(&source[start..end]);
        let (after, _) = shown(&source[end..to]);
        let pad = prefix.chars().count() + before_width;
        let width = (marked_width + usize::from(clipped)).max(1);
        let caret = format!(
            "{prefix}{before}{marked}{after}{suffix}\n{}{}",
            " ".repeat(pad),
            "^".repeat(width)
        );
        self.message.map(|_, m| format!("{caret} {m}"))
    }
}

/// `'text'` for a message, shortened to its first 20 characters and `…` when it is
/// longer than 24 (a 4000-letter name does not make a 4000-letter message).
pub fn quote(text: &str) -> String {
    if text.chars().count() > 24 {
        let head: String = text.chars().take(20).collect();
        format!("'{head}…'")
    } else {
        format!("'{text}'")
    }
}

fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    while i > 0 && !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

impl fmt::Display for ExprError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message.en())
    }
}

impl std::error::Error for ExprError {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::text::Lang;

    fn m(text: &str) -> Said {
        Said::same(text)
    }

    #[test]
    fn caret_sits_under_the_span() {
        let e = ExprError::new(m("missing operand after '+'"), Span::new(2, 3));
        assert_eq!(e.render("1 + ").en(), "1 + \n  ^ missing operand after '+'");
    }

    #[test]
    fn each_language_has_the_caret_under_the_same_column() {
        let e = ExprError::new(crate::text::expr::INPUT_EMPTY.said(), Span::new(7, 8));
        // '각' and '도' are two columns each: the caret under '+' sits after five.
        let r = e.render("각도 + 1");
        assert_eq!(r.en(), "각도 + 1\n     ^ the input is empty");
        assert_eq!(r.get(Lang::Ko), "각도 + 1\n     ^ 입력이 비어 있습니다");
    }

    #[test]
    fn render_survives_spans_inside_multibyte_chars_and_past_the_end() {
        let e = ExprError::new(m("x"), Span::new(1, 99));
        let r = e.render("θθ");
        assert!(r.en().contains('^'));
        let long = "a".repeat(1000);
        assert!(
            ExprError::new(m("x"), Span::new(500, 501))
                .render(&long)
                .en()
                .len()
                < 200
        );
        assert!(
            ExprError::new(m("x"), Span::new(10, 1000))
                .render(&long)
                .en()
                .len()
                < 200
        );
    }

    #[test]
    fn carets_follow_display_width() {
        // '１' is two columns wide: the caret under '+' sits after four columns.
        let e = ExprError::new(m("m"), Span::new(7, 8));
        assert_eq!(e.render("１２ + ").en(), "１２ + \n     ^ m");
        // A zero-width joiner and a right-to-left override show as '?'.
        let e = ExprError::new(m("m"), Span::new(1, 4));
        assert_eq!(e.render("a\u{200d}b").en(), "a?b\n ^ m");
        let e = ExprError::new(m("m"), Span::new(0, 3));
        assert_eq!(e.render("\u{202e}1+2").en(), "?1+2\n^ m");
    }
}
