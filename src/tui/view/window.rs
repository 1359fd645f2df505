//! A bordered window drawn over the screen, centred, cleared underneath.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Block, Borders, Clear, Widget};

use super::clip;
use super::theme::Theme;

/// Clears a centred area of at most `width x height` inside `area`, draws a border
/// titled `title`, and returns the inside.
pub fn window(
    area: Rect,
    width: u16,
    height: u16,
    title: &str,
    theme: &Theme,
    buf: &mut Buffer,
) -> Rect {
    let w = width.min(area.width);
    let h = height.min(area.height);
    let r = Rect {
        x: area.x + (area.width - w) / 2,
        y: area.y + (area.height - h) / 2,
        width: w,
        height: h,
    };
    Clear.render(r, buf);
    clip::free_left_edge(buf, r);
    clip::cover(r);
    let block = Block::new()
        .borders(Borders::ALL)
        .border_set(theme.border());
    let inner = block.inner(r);
    block.render(r, buf);
    let title = Line::styled(format!(" {title} "), theme.heading());
    clip::put(
        buf,
        r.x + 1,
        r.y,
        &title,
        r.width.saturating_sub(2),
        theme.glyphs,
    );
    inner
}
