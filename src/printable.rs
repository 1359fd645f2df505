//! Which characters show as themselves on a terminal, and text with the others replaced
//! by `?`: one rule for everything gimbal prints outside the tutor's screen (the caret
//! lines of expression errors and every line of the command line).
//!
//! Text from a lesson file, a progress file or the command line may hold escape
//! sequences (`ESC ]0;title BEL` retitles the window, `ESC [2J` clears the screen); the
//! tutor's screen drops them, and this keeps them from reaching a terminal elsewhere.

use std::borrow::Cow;

use unicode_width::UnicodeWidthChar;

/// Whether `c` shows as itself: not a control character (which can move the cursor,
/// retitle the window or clear the screen) and not a zero-width one (a joiner, a
/// direction mark, a combining mark, which change how their neighbours show).
pub fn shows_as_itself(c: char) -> bool {
    !c.is_control() && c.width().is_some_and(|w| w > 0)
}

/// Text of several lines for a terminal: every character that does not show as itself
/// becomes `?`, except line breaks and tabs.
pub fn lines(text: &str) -> Cow<'_, str> {
    replaced(text, |c| c == '\n' || c == '\t' || shows_as_itself(c))
}

/// One line for a terminal (a title, an id, a key): every character that does not show
/// as itself becomes `?`, line breaks and tabs too.
pub fn line(text: &str) -> Cow<'_, str> {
    replaced(text, shows_as_itself)
}

fn replaced(text: &str, keep: impl Fn(char) -> bool) -> Cow<'_, str> {
    if text.chars().all(&keep) {
        return Cow::Borrowed(text);
    }
    Cow::Owned(
        text.chars()
            .map(|c| if keep(c) { c } else { '?' })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escape_sequences_lose_their_escape() {
        let title = "\u{1b}]0;PWNED\u{7}\u{1b}[2JAffine";
        assert_eq!(line(title), "?]0;PWNED??[2JAffine");
        assert_eq!(lines("a\u{9b}31m\r\nb\tc"), "a?31m?\nb\tc");
        assert_eq!(line("a\nb\tc"), "a?b?c");
    }

    #[test]
    fn text_that_shows_as_itself_is_not_copied() {
        for text in ["Rz(θ)ᵀ = Rz(−θ)", "x, y, z축 회전", "30° ≈ π/6"] {
            assert!(matches!(line(text), Cow::Borrowed(t) if t == text));
        }
    }

    #[test]
    fn invisible_characters_are_replaced() {
        assert_eq!(line("a\u{200d}b\u{202e}c\u{301}"), "a?b?c?");
    }
}
