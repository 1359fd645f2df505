//! A lesson's prose as styled text: `$…$` formulas printed in Unicode (see `formula`),
//! line breaks inside a paragraph read as spaces, blank lines separate paragraphs.

use ratatui::text::Span;

use crate::expr::parse;
use crate::lesson::text::formula_spans;
use crate::tui::formula::inline;
use crate::tui::view::theme::Theme;

/// The spans of `text`, ready for [`crate::tui::view::wrap::wrap`].
pub fn spans(text: &str, theme: &Theme) -> Vec<Span<'static>> {
    let text = reflow(text);
    let plain = |s: &str| Span::styled(theme.text(s).into_owned(), theme.plain());
    let Ok(formulas) = formula_spans(&text) else {
        return vec![plain(&text)];
    };
    let mut out = Vec::new();
    let mut at = 0;
    for (range, src) in formulas {
        // The `$` before the formula is the byte before its range.
        let open = range.start.saturating_sub(1);
        if let Some(before) = text.get(at..open) {
            out.push(plain(before));
        }
        let shown = match parse(src) {
            Ok(e) => inline(&e, theme.glyphs),
            Err(_) => theme.text(src).into_owned(),
        };
        out.push(Span::styled(shown, theme.formula()));
        at = range.end + 1;
    }
    if let Some(rest) = text.get(at..) {
        out.push(plain(rest));
    }
    out
}

/// Single line breaks become spaces; paragraphs are kept, separated by one blank line.
fn reflow(text: &str) -> String {
    text.trim()
        .split("\n\n")
        .map(|p| p.split('\n').map(str::trim).collect::<Vec<_>>().join(" "))
        .filter(|p| !p.is_empty())
        .collect::<Vec<_>>()
        .join("\n\n")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::formula::Glyphs;

    #[test]
    fn formulas_are_printed_and_styled() {
        let theme = Theme {
            colors: true,
            glyphs: Glyphs::Unicode,
            lang: crate::text::Lang::En,
        };
        let s = spans(
            "x becomes $x*cos(theta) - y*sin(theta)$ and\ny stays.\n\nNext $1 +$.",
            &theme,
        );
        let text: String = s.iter().map(|s| s.content.as_ref()).collect();
        assert_eq!(
            text,
            "x becomes x·cos(θ) − y·sin(θ) and y stays.\n\nNext 1 +."
        );
        assert_eq!(s[1].style, theme.formula());
        let ascii = Theme {
            colors: false,
            glyphs: Glyphs::Ascii,
            lang: crate::text::Lang::En,
        };
        let text: String = spans("θ is $theta^2$ $unclosed", &ascii)
            .iter()
            .map(|s| s.content.to_string())
            .collect();
        assert_eq!(text, "theta is $theta^2$ $unclosed");
    }
}
