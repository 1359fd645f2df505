//! The one way text reaches the screen: `put` writes a line into the room it has, cut by
//! display width and ended with `…` (`...` in ASCII mode) when it does not fit, so no
//! text is ever cut silently. Every view, the matrix grid and the explorer write through
//! it (clippy's `disallowed-methods` refuses ratatui's own text writes elsewhere).
//!
//! `audit` records every write and every window's cover while a closure draws, so a test
//! can check that what each widget wanted to write is what the screen shows, or a cut of
//! it ending in the ellipsis.

use std::cell::RefCell;

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};

use crate::tui::formula::Glyphs;

/// One thing drawn while an audit runs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Mark {
    /// A line written at `x`, `y`: the text the widget wanted and the text shown.
    Text {
        /// Column of the first cell.
        x: u16,
        /// Row.
        y: u16,
        /// The whole text the widget asked for.
        wanted: String,
        /// The text written (`wanted`, or a cut of it ending in the ellipsis).
        shown: String,
    },
    /// A window cleared this area: what was written under it before is hidden.
    Cover(Rect),
}

thread_local! {
    static AUDIT: RefCell<Option<Vec<Mark>>> = const { RefCell::new(None) };
}

/// Runs `draw` and returns what it drew through this module, in order.
pub fn audit<R>(draw: impl FnOnce() -> R) -> (R, Vec<Mark>) {
    let before = AUDIT.with(|a| a.replace(Some(Vec::new())));
    let out = draw();
    let marks = AUDIT.with(|a| a.replace(before)).unwrap_or_default();
    (out, marks)
}

fn record(mark: impl FnOnce() -> Mark) {
    AUDIT.with(|a| {
        if let Some(marks) = a.borrow_mut().as_mut() {
            marks.push(mark());
        }
    });
}

/// Notes that a window cleared `area` (for `audit`).
pub fn cover(area: Rect) {
    record(|| Mark::Cover(area));
}

/// A wide character (Hangul, CJK: two cells) just left of `area` whose right half lies
/// under it becomes a space, so the window's left border is not drawn over half a
/// character (a terminal would lose one or the other).
pub fn free_left_edge(buf: &mut Buffer, area: Rect) {
    if area.x <= buf.area.x {
        return;
    }
    for y in area.top()..area.bottom().min(buf.area.bottom()) {
        let cell = &mut buf[(area.x - 1, y)];
        if Span::raw(cell.symbol()).width() > 1 {
            cell.set_symbol(" ");
        }
    }
}

/// The ellipsis that ends a cut text.
pub fn ellipsis(glyphs: Glyphs) -> &'static str {
    match glyphs {
        Glyphs::Unicode => "…",
        Glyphs::Ascii => "...",
    }
}

/// `line` cut to at most `width` cells: unchanged when it fits, else as much of it as
/// leaves room for the ellipsis (in the style of the last character kept), then the
/// ellipsis. Trailing spaces before the ellipsis are dropped.
pub fn fit<'a>(line: &Line<'a>, width: u16, glyphs: Glyphs) -> Line<'a> {
    let width = usize::from(width);
    if line.width() <= width {
        return line.clone();
    }
    if width == 0 {
        return Line::default();
    }
    let ell = ellipsis(glyphs);
    let ell = if Span::raw(ell).width() > width {
        "."
    } else {
        ell
    };
    let room = width.saturating_sub(Span::raw(ell).width());
    let mut spans: Vec<Span<'a>> = Vec::new();
    let mut used = 0;
    let mut last_style = line.style;
    'spans: for span in &line.spans {
        let mut kept = String::new();
        for g in span.styled_graphemes(ratatui::style::Style::default()) {
            let w = Span::raw(g.symbol).width();
            if used + w > room {
                if !kept.is_empty() {
                    spans.push(Span::styled(kept, span.style));
                }
                break 'spans;
            }
            used += w;
            kept.push_str(g.symbol);
            last_style = span.style;
        }
        spans.push(Span::styled(kept, span.style));
    }
    // Drop trailing blanks so the ellipsis follows the text.
    while let Some(last) = spans.last_mut() {
        let trimmed = last.content.trim_end().to_string();
        if trimmed.is_empty() {
            spans.pop();
        } else {
            last.content = trimmed.into();
            break;
        }
    }
    spans.push(Span::styled(ell, last_style));
    let mut out = Line::from(spans).style(line.style);
    out.alignment = line.alignment;
    out
}

/// Writes `line` at `x`, `y` into at most `width` cells, cut with the ellipsis when it
/// does not fit; returns the cells used.
pub fn put(buf: &mut Buffer, x: u16, y: u16, line: &Line<'_>, width: u16, glyphs: Glyphs) -> u16 {
    let shown = fit(line, width, glyphs);
    record(|| Mark::Text {
        x,
        y,
        wanted: line.to_string(),
        shown: shown.to_string(),
    });
    #[allow(clippy::disallowed_methods)] // the one place text is written
    let (end, _) = buf.set_line(x, y, &shown, width);
    end.saturating_sub(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::style::{Color, Style};

    fn row(buf: &Buffer, y: u16) -> String {
        (0..buf.area.width)
            .map(|x| buf[(x, y)].symbol().to_string())
            .collect()
    }

    #[test]
    fn a_line_that_fits_is_written_whole() {
        let mut buf = Buffer::empty(Rect::new(0, 0, 10, 1));
        let used = put(&mut buf, 0, 0, &Line::from("abc"), 10, Glyphs::Unicode);
        assert_eq!(used, 3);
        assert_eq!(row(&buf, 0), "abc       ");
    }

    #[test]
    fn a_long_line_ends_in_the_ellipsis_by_display_width() {
        let mut buf = Buffer::empty(Rect::new(0, 0, 8, 1));
        let line = Line::from(vec![
            Span::raw("Rota "),
            Span::styled("tions", Style::new().fg(Color::Red)),
        ]);
        put(&mut buf, 0, 0, &line, 8, Glyphs::Unicode);
        assert_eq!(row(&buf, 0), "Rota ti…");
        assert_eq!(buf[(7, 0)].fg, Color::Red);
        // Wide characters count two cells; one that would straddle the edge is left out.
        let wide = Line::from("ab가나다");
        assert_eq!(fit(&wide, 6, Glyphs::Unicode).to_string(), "ab가…");
        assert_eq!(fit(&wide, 7, Glyphs::Unicode).to_string(), "ab가나…");
        // Blanks before the cut are dropped; ASCII mode uses three dots.
        assert_eq!(
            fit(&Line::from("ab   cdef"), 6, Glyphs::Unicode).to_string(),
            "ab…"
        );
        assert_eq!(
            fit(&Line::from("abcdefgh"), 6, Glyphs::Ascii).to_string(),
            "abc..."
        );
        assert_eq!(
            fit(&Line::from("abcdefgh"), 2, Glyphs::Ascii).to_string(),
            "a."
        );
        assert_eq!(fit(&Line::from("abc"), 1, Glyphs::Unicode).to_string(), "…");
        assert_eq!(fit(&Line::from("abc"), 0, Glyphs::Unicode).to_string(), "");
    }

    #[test]
    fn an_audit_records_what_was_wanted_and_shown() {
        let mut buf = Buffer::empty(Rect::new(0, 0, 5, 2));
        let ((), marks) = audit(|| {
            put(&mut buf, 0, 1, &Line::from("abcdefg"), 5, Glyphs::Unicode);
            cover(Rect::new(0, 0, 1, 1));
        });
        assert_eq!(
            marks,
            vec![
                Mark::Text {
                    x: 0,
                    y: 1,
                    wanted: "abcdefg".into(),
                    shown: "abcd…".into()
                },
                Mark::Cover(Rect::new(0, 0, 1, 1))
            ]
        );
        // Outside an audit nothing is kept.
        let ((), none) = audit(|| {});
        assert!(none.is_empty());
    }
}
