//! A section heading: one line `─ Title ─────`, bold, marked `▶` when it takes the keys.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};

use super::clip;
use super::theme::Theme;

/// Draws the heading on the first row of `area` and returns the rows below it.
pub fn heading(
    buf: &mut Buffer,
    area: Rect,
    title: &str,
    note: &str,
    focused: bool,
    theme: &Theme,
) -> Rect {
    if area.is_empty() {
        return area;
    }
    let rule = theme.rule();
    let style = if focused {
        theme.focused()
    } else {
        theme.heading()
    };
    let mark = if focused {
        format!("{} ", theme.pointer())
    } else {
        String::new()
    };
    let mut spans = vec![
        Span::styled(format!("{rule} {mark}"), style),
        Span::styled(theme.text(title).into_owned(), style),
    ];
    if !note.is_empty() {
        let note = theme.text(note);
        spans.push(Span::styled(
            format!(" {} {note}", theme.pick("·", "-")),
            theme.dim(),
        ));
    }
    spans.push(Span::raw(" "));
    let used = Line::from(spans.clone()).width();
    let rest = usize::from(area.width).saturating_sub(used);
    spans.push(Span::styled(rule.repeat(rest), theme.dim()));
    clip::put(
        buf,
        area.x,
        area.y,
        &Line::from(spans),
        area.width,
        theme.glyphs,
    );
    Rect {
        y: area.y + 1,
        height: area.height - 1,
        ..area
    }
}
