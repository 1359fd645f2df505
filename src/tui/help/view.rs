//! The help window: every key of the context it was opened from, from the key table.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};

use crate::text::ui;
use crate::tui::keys::{Context, help};
use crate::tui::view::clip;
use crate::tui::view::theme::Theme;
use crate::tui::view::window::window;

/// The help's lines for `ctx`.
pub fn lines(ctx: Context, theme: &Theme) -> Vec<Line<'static>> {
    let sections = help(ctx, theme.glyphs);
    let key_width = sections
        .iter()
        .flat_map(|(_, l)| l.iter().map(|(k, _)| Span::raw(k.as_str()).width()))
        .max()
        .unwrap_or(0)
        .min(24);
    let mut out = Vec::new();
    for (title, entries) in sections {
        if !out.is_empty() {
            out.push(Line::from(""));
        }
        out.push(Line::styled(theme.say(title), theme.heading()));
        for (keys, what) in entries {
            let pad = key_width.saturating_sub(Span::raw(keys.as_str()).width());
            out.push(Line::from(vec![
                Span::styled(format!("  {keys}{}", " ".repeat(pad)), theme.key()),
                Span::raw(format!("  {}", theme.say(what))),
            ]));
        }
    }
    out
}

/// Draws the help over `area`, scrolled by `scroll` rows.
pub fn render(ctx: Context, scroll: usize, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let lines = lines(ctx, theme);
    let widest = lines.iter().map(Line::width).max().unwrap_or(0);
    let w = u16::try_from(widest + 4).unwrap_or(u16::MAX).max(40);
    let h = u16::try_from(lines.len() + 2).unwrap_or(u16::MAX);
    let title = ui::HELP_TITLE.fill(theme.lang, &[("context", &theme.say(ctx.title()))]);
    let inner = window(area, w, h, &title, theme, buf);
    let rows = usize::from(inner.height);
    let first = scroll.min(lines.len().saturating_sub(rows));
    // The last row tells of the lines below, when there are any.
    let shown = if lines.len() > first + rows {
        rows.saturating_sub(1)
    } else {
        rows
    };
    for (y, line) in (inner.y..inner.bottom()).zip(lines.iter().skip(first).take(shown)) {
        clip::put(
            buf,
            inner.x + 1,
            y,
            line,
            inner.width.saturating_sub(1),
            theme.glyphs,
        );
    }
    if lines.len() > first + rows && !inner.is_empty() {
        let more = lines.len() - first - rows + 1;
        let more = ui::HELP_MORE.fill(theme.lang, &[("n", &more)]);
        let msg = format!("{} {more}", theme.pick("↓", "v"));
        let msg = theme.text(&msg).into_owned();
        let width = usize::from(inner.width.saturating_sub(1));
        let pad = width.saturating_sub(Span::raw(msg.as_str()).width());
        let line = Line::from(vec![
            Span::styled(msg, theme.dim()),
            Span::styled(" ".repeat(pad), theme.plain()),
        ]);
        clip::put(
            buf,
            inner.x + 1,
            inner.bottom() - 1,
            &line,
            inner.width.saturating_sub(1),
            theme.glyphs,
        );
    }
}
