//! Word wrapping of styled text to a width, breaking only at spaces (a word longer than
//! the width is cut), so that a formula and the punctuation after it stay together.

use ratatui::style::Style;
use ratatui::text::{Line, Span};
use unicode_width::UnicodeWidthStr;

/// A run of non-space text in pieces of one style each.
type Word = Vec<(String, Style)>;

fn width_of(word: &Word) -> usize {
    word.iter().map(|(t, _)| t.width()).sum()
}

/// The words of each paragraph; a `\n` in the text starts a new paragraph.
fn paragraphs(spans: &[Span<'_>]) -> Vec<Vec<Word>> {
    let mut paras = vec![Vec::new()];
    let mut word: Word = Vec::new();
    let flush = |word: &mut Word, paras: &mut Vec<Vec<Word>>| {
        if !word.is_empty()
            && let Some(p) = paras.last_mut()
        {
            p.push(std::mem::take(word));
        }
    };
    for span in spans {
        let mut piece = String::new();
        for c in span.content.chars() {
            if c == '\n' || c == ' ' || c == '\t' {
                if !piece.is_empty() {
                    word.push((std::mem::take(&mut piece), span.style));
                }
                flush(&mut word, &mut paras);
                if c == '\n' {
                    paras.push(Vec::new());
                }
            } else if !c.is_control() {
                piece.push(c);
            }
        }
        if !piece.is_empty() {
            word.push((piece, span.style));
        }
    }
    flush(&mut word, &mut paras);
    paras
}

/// Cuts a word into pieces at most `width` wide.
fn split_long(word: Word, width: usize) -> Vec<Word> {
    let mut out = Vec::new();
    let mut current: Word = Vec::new();
    let mut used = 0;
    for (text, style) in word {
        let mut buf = String::new();
        for c in text.chars() {
            let w = UnicodeWidthStr::width(c.encode_utf8(&mut [0; 4]) as &str);
            if used + w > width && used > 0 {
                if !buf.is_empty() {
                    current.push((std::mem::take(&mut buf), style));
                }
                out.push(std::mem::take(&mut current));
                used = 0;
            }
            buf.push(c);
            used += w;
        }
        if !buf.is_empty() {
            current.push((buf, style));
        }
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

/// `spans` wrapped to `width` cells; each `\n` breaks the line.
pub fn wrap(spans: &[Span<'_>], width: usize) -> Vec<Line<'static>> {
    let width = width.max(1);
    let mut lines = Vec::new();
    for para in paragraphs(spans) {
        let mut line: Vec<Span<'static>> = Vec::new();
        let mut used = 0;
        for word in para {
            for piece in split_long(word, width) {
                let w = width_of(&piece);
                if used > 0 && used + 1 + w > width {
                    lines.push(Line::from(std::mem::take(&mut line)));
                    used = 0;
                }
                if used > 0 {
                    line.push(Span::raw(" "));
                    used += 1;
                }
                used += w;
                line.extend(piece.into_iter().map(|(t, s)| Span::styled(t, s)));
            }
        }
        lines.push(Line::from(line));
    }
    lines
}

/// Plain text wrapped to `width`.
pub fn wrap_plain(text: &str, style: Style, width: usize) -> Vec<Line<'static>> {
    wrap(&[Span::styled(text.to_string(), style)], width)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn texts(lines: &[Line]) -> Vec<String> {
        lines.iter().map(|l| l.to_string()).collect()
    }

    #[test]
    fn wraps_at_spaces_and_keeps_styled_words_whole() {
        let bold = Style::new().add_modifier(ratatui::style::Modifier::BOLD);
        let spans = [
            Span::raw("turn by "),
            Span::styled("θ", bold),
            Span::raw(". Then the point moves"),
        ];
        assert_eq!(
            texts(&wrap(&spans, 10)),
            ["turn by θ.", "Then the", "point", "moves"]
        );
        assert_eq!(
            texts(&wrap(&[Span::raw("abcdefghij")], 4)),
            ["abcd", "efgh", "ij"]
        );
        assert_eq!(texts(&wrap(&[Span::raw("a\n\nb")], 4)), ["a", "", "b"]);
        assert_eq!(texts(&wrap(&[Span::raw("")], 0)), [""]);
        assert_eq!(texts(&wrap(&[Span::raw("θθθ")], 1)), ["θ", "θ", "θ"]);
    }
}
