//! The free explorer's screen: the keys (Euler angles, or a typed quaternion) and the
//! readout on the left, the explorer panel on the right.

use ratatui::buffer::Buffer;
use ratatui::layout::{Position, Rect};
use ratatui::text::{Line, Span};

use super::panel::PanelFocus;
use super::{panel, readout};
use crate::text::ui;
use crate::tui::explorer::free::{FreeFocus, FreeKey, FreeView, MAX_KEYS};
use crate::tui::view::clip;
use crate::tui::view::section::heading;
use crate::tui::view::theme::Theme;
use crate::tui::wireframe::Mode;

/// The left column's width: wide enough for the readout's lines, leaving the explorer
/// at least `MIN_RIGHT`.
const LEFT: u16 = 56;
const MIN_RIGHT: u16 = 40;

fn key_line(f: &FreeView, k: usize, key: &FreeKey, theme: &Theme) -> Line<'static> {
    let selected = f.focus != FreeFocus::Clock && f.key() == k;
    let mut spans = vec![Span::styled(
        format!(
            "{} q{} ",
            if selected { theme.pointer() } else { " " },
            k + 1
        ),
        theme.heading(),
    )];
    match key {
        FreeKey::Euler(angles) => {
            for (axis, a) in ["x", "y", "z"].iter().zip(angles) {
                let cell = format!(
                    "{}{axis} {:>4}{}",
                    theme.pick("θ", ""),
                    crate::expr::value::fmt_num(*a),
                    theme.pick("°", "deg")
                );
                let here = selected && f.focus == FreeFocus::Keys && f.row % 3 == axis_index(axis);
                let style = if here {
                    theme.selected()
                } else {
                    theme.plain()
                };
                spans.push(Span::styled(cell, style));
                spans.push(Span::raw(" "));
            }
        }
        FreeKey::Typed { text, .. } => {
            spans.push(Span::styled(
                format!("= {} {}", theme.text(text), theme.say(ui::FREE_TYPED)),
                theme.formula(),
            ));
        }
    }
    Line::from(spans)
}

fn axis_index(axis: &str) -> usize {
    match axis {
        "x" => 0,
        "y" => 1,
        _ => 2,
    }
}

/// Draws the screen; returns the cursor's place while a quaternion is typed.
pub fn render(
    f: &FreeView,
    mode: Mode,
    theme: &Theme,
    area: Rect,
    buf: &mut Buffer,
) -> Option<Position> {
    let left_w = LEFT.min(area.width.saturating_sub(MIN_RIGHT));
    let left = Rect {
        width: left_w.min(area.width),
        ..area
    };
    let right = Rect {
        x: area.x + left.width + 1,
        width: area.width.saturating_sub(left.width + 1),
        ..area
    };
    let focused = f.focus != FreeFocus::Clock;
    let note = if focused {
        theme.say(ui::FREE_KEYS_KEYS)
    } else {
        theme.say(ui::FREE_KEYS_TAB)
    };
    let inner = heading(buf, left, theme.say(ui::FREE_KEYS), note, focused, theme);
    let mut y = inner.y;
    let mut cursor = None;
    for (k, key) in f.keys.iter().enumerate() {
        if y >= inner.bottom() {
            break;
        }
        clip::put(
            buf,
            inner.x,
            y,
            &key_line(f, k, key, theme),
            inner.width,
            theme.glyphs,
        );
        y += 1;
    }
    let mut below = Vec::new();
    if f.focus == FreeFocus::Typing && y < inner.bottom() {
        let prompt = format!("q{} = ", f.key() + 1);
        let room = usize::from(inner.width).saturating_sub(prompt.len() + 1);
        let (text, at) = f.editor.window(room);
        let (text, at) = theme.typed(&text, at);
        let x = inner.x + u16::try_from(prompt.len() + at).unwrap_or(0);
        cursor = Some(Position::new(x.min(inner.right().saturating_sub(1)), y));
        below.push(Line::from(vec![
            Span::styled(prompt, theme.key()),
            Span::raw(text),
        ]));
    }
    below.push(match &f.error {
        Some(e) => Line::styled(
            format!("{} {}", theme.warning(), theme.text(e.get(theme.lang))),
            theme.caution(),
        ),
        None => Line::styled(
            ui::FREE_COUNT.fill(theme.lang, &[("n", &f.keys.len()), ("max", &MAX_KEYS)]),
            theme.dim(),
        ),
    });
    for line in below {
        if y < inner.bottom() {
            clip::put(buf, inner.x, y, &line, inner.width, theme.glyphs);
        }
        y += 1;
    }
    y += 1;
    if y < inner.bottom() {
        let rest = Rect {
            y,
            height: inner.bottom() - y,
            ..inner
        };
        readout::render(&f.explorer, theme, (0, ui::READOUT_MORE_BELOW), rest, buf);
    }
    if !right.is_empty() {
        let away = ui::EXPLORER_TAB.fill(theme.lang, &[("keys", &"Tab")]);
        let focus = if f.focus == FreeFocus::Clock {
            PanelFocus::Clock
        } else {
            PanelFocus::None(&away)
        };
        panel::render(&f.explorer, focus, mode, theme, right, buf);
    }
    cursor
}
