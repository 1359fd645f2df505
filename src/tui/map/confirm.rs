//! The question before a lesson's progress is reset.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::Line;

use crate::text::ui;
use crate::tui::view::clip;
use crate::tui::view::theme::Theme;
use crate::tui::view::window::window;
use crate::tui::view::wrap::wrap_plain;

/// Draws the question about resetting the lesson titled `title`.
pub fn render(title: &str, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let text = ui::CONFIRM_TEXT.fill(theme.lang, &[("title", &theme.text(title))]);
    let w = area.width.saturating_sub(4).min(60);
    let body = wrap_plain(
        &theme.text(&text),
        theme.plain(),
        usize::from(w.saturating_sub(4)),
    );
    let h = u16::try_from(body.len() + 4).unwrap_or(u16::MAX);
    let inner = window(area, w, h, theme.say(ui::CONFIRM_TITLE), theme, buf);
    let mut lines = body;
    lines.push(Line::from(""));
    lines.push(Line::styled(theme.say(ui::CONFIRM_KEYS), theme.key()));
    for (y, line) in (inner.y..inner.bottom()).zip(&lines) {
        clip::put(
            buf,
            inner.x + 1,
            y,
            line,
            inner.width.saturating_sub(1),
            theme.glyphs,
        );
    }
}
