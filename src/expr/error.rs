//! Errors of the expression language: a message a student can read and the byte span
//! of the input it is about.

use std::fmt;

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
    pub message: String,
    pub span: Span,
}

impl ExprError {
    pub fn new(message: impl Into<String>, span: Span) -> Self {
        ExprError {
            message: message.into(),
            span,
        }
    }

    /// The source line with a caret line under the offending span, e.g.
    ///
    /// ```text
    /// 1 + * 2
    ///     ^ missing operand after '+'
    /// ```
    /// Long inputs are shown as a window around the span; control characters as `?`.
    pub fn render(&self, source: &str) -> String {
        const WINDOW: usize = 60;
        let start = floor_char_boundary(source, self.span.start.min(source.len()));
        let end = floor_char_boundary(source, self.span.end.clamp(start, source.len()));
        let from = floor_char_boundary(source, start.saturating_sub(WINDOW / 2));
        let to = floor_char_boundary(source, (end + WINDOW / 2).min(source.len()));
        let shown = |s: &str| -> String {
            s.chars()
                .map(|c| if c.is_control() { '?' } else { c })
                .collect()
        };
        let prefix = if from > 0 { "…" } else { "" };
        let suffix = if to < source.len() { "…" } else { "" };
        let before = shown(&source[from..start]);
        let marked = shown(&source[start..end]);
        let pad = prefix.chars().count() + before.chars().count();
        let width = marked.chars().count().max(1);
        format!(
            "{prefix}{before}{marked}{}{suffix}\n{}{} {}",
            shown(&source[end..to]),
            " ".repeat(pad),
            "^".repeat(width),
            self.message
        )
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
        f.write_str(&self.message)
    }
}

impl std::error::Error for ExprError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn caret_sits_under_the_span() {
        let e = ExprError::new("missing operand after '+'", Span::new(2, 3));
        assert_eq!(e.render("1 + "), "1 + \n  ^ missing operand after '+'");
    }

    #[test]
    fn render_survives_spans_inside_multibyte_chars_and_past_the_end() {
        let e = ExprError::new("x", Span::new(1, 99));
        let r = e.render("θθ");
        assert!(r.contains('^'));
        let long = "a".repeat(1000);
        assert!(ExprError::new("x", Span::new(500, 501)).render(&long).len() < 200);
    }
}
