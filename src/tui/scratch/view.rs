//! The scratchpad window: a calculator on the expression language.

use ratatui::buffer::Buffer;
use ratatui::layout::{Position, Rect};
use ratatui::text::{Line, Span};

use crate::text::ui;
use crate::tui::scratch::Scratch;
use crate::tui::view::clip;
use crate::tui::view::theme::Theme;
use crate::tui::view::window::window;
use crate::tui::view::wrap::wrap_plain;

/// Draws the scratchpad over the lower part of `area`; returns the cursor position.
pub fn render(
    s: &Scratch,
    in_lesson: bool,
    theme: &Theme,
    area: Rect,
    buf: &mut Buffer,
) -> Option<Position> {
    let h = (area.height * 2 / 3).max(6);
    let inner = window(
        area,
        area.width.saturating_sub(4).max(20),
        h,
        theme.say(ui::SCRATCH_TITLE),
        theme,
        buf,
    );
    if inner.is_empty() {
        return None;
    }
    // The first line says what is known: wrapped, never cut.
    let known = if in_lesson {
        ui::SCRATCH_IN_LESSON.fill(theme.lang, &[("example", &"R * point(1, 0, 0)")])
    } else {
        ui::SCRATCH_ANYWHERE.fill(
            theme.lang,
            &[
                ("example", &"rot_z(30deg) * point(1, 0, 0)"),
                ("other", &"quat_axis_angle([0, 0, 1], pi/2)"),
            ],
        )
    };
    let mut lines: Vec<Line> = wrap_plain(&known, theme.dim(), usize::from(inner.width));
    if !s.refused.is_empty() {
        // In backticks, as the refusals write them: names of code, never words.
        let names = s
            .refused
            .iter()
            .map(|n| format!("`{n}`"))
            .collect::<Vec<_>>()
            .join(", ");
        let text =
            crate::text::open::SCRATCH_REFUSES.fill(theme.lang, s.open, &[("names", &names)]);
        lines.extend(wrap_plain(
            &theme.text(&text),
            theme.caution(),
            usize::from(inner.width),
        ));
    }
    for (input, result) in &s.log {
        lines.push(Line::from(vec![
            Span::styled(format!("{} ", theme.pick("›", ">")), theme.key()),
            Span::raw(theme.text(input).into_owned()),
        ]));
        match result {
            Ok(rows) => lines.extend(
                rows.iter()
                    .map(|r| Line::styled(format!("  {r}"), theme.formula())),
            ),
            // A long error is a sentence (a refusal says why): wrapped, not cut. A short
            // line stays as it is (a caret under the typed line keeps its column).
            Err(e) => {
                let room = usize::from(inner.width).saturating_sub(2).max(1);
                for r in e.lines() {
                    let r = theme.text(r);
                    if Span::raw(r.as_ref()).width() <= room {
                        lines.push(Line::styled(format!("  {r}"), theme.caution()));
                        continue;
                    }
                    let wrapped = crate::tui::view::wrap::wrap_plain(&r, theme.caution(), room);
                    lines.extend(wrapped.into_iter().map(|mut l| {
                        l.spans.insert(0, Span::raw("  "));
                        l
                    }));
                }
            }
        }
    }
    // The input line stays at the bottom; the log scrolls up above it, and once it has,
    // the top row says how many lines went by (never a silent cut).
    let log_rows = usize::from(inner.height - 1);
    let mut top = inner.y;
    let first = if lines.len() > log_rows && log_rows > 1 {
        let first = lines.len() - (log_rows - 1);
        let said = ui::SCRATCH_EARLIER.fill(theme.lang, first, &[("n", &first)]);
        let marker = Line::styled(format!("{} {said}", theme.pick("↑", "^")), theme.dim());
        clip::put(buf, inner.x, top, &marker, inner.width, theme.glyphs);
        top += 1;
        first
    } else {
        lines.len().saturating_sub(log_rows)
    };
    for (y, line) in (top..inner.bottom() - 1).zip(lines.iter().skip(first)) {
        clip::put(buf, inner.x, y, line, inner.width, theme.glyphs);
    }
    let y = inner.bottom() - 1;
    let (text, at) = s
        .editor
        .window(usize::from(inner.width).saturating_sub(3).max(1));
    let (text, at) = theme.typed(&text, at);
    let prompt = Line::from(vec![
        Span::styled(format!("{} ", theme.pick("›", ">")), theme.key()),
        Span::raw(text),
    ]);
    clip::put(buf, inner.x, y, &prompt, inner.width, theme.glyphs);
    let x = inner.x + u16::try_from(2 + at).unwrap_or(0);
    Some(Position::new(x.min(inner.right().saturating_sub(1)), y))
}
