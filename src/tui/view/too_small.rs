//! What shows when the terminal is smaller than the tutor needs.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;

use super::clip;
use super::theme::Theme;
use super::wrap::wrap_plain;
use crate::text::ui;

/// Draws the message, centred, in whatever room there is (even 1x1).
pub fn render(min: (u16, u16), theme: &Theme, area: Rect, buf: &mut Buffer) {
    let text = ui::TOO_SMALL.fill(
        theme.lang,
        &[
            ("w", &area.width),
            ("h", &area.height),
            ("min_w", &min.0),
            ("min_h", &min.1),
        ],
    );
    let lines = wrap_plain(&text, theme.heading(), usize::from(area.width));
    let top = area
        .height
        .saturating_sub(u16::try_from(lines.len()).unwrap_or(u16::MAX))
        / 2;
    for (y, line) in (area.y + top..area.bottom()).zip(&lines) {
        let w = u16::try_from(line.width())
            .unwrap_or(u16::MAX)
            .min(area.width);
        let left = (area.width - w) / 2;
        clip::put(buf, area.x + left, y, line, area.width - left, theme.glyphs);
    }
}
