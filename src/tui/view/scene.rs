//! The wireframe panel: the step's model under its transform, seen by the orbit camera.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::Widget;

use super::section::heading;
use super::theme::Theme;
use super::wrap::wrap_plain;
use crate::tui::app::{Focus, LessonView};
use crate::tui::wireframe::{Mode, Wireframe};

/// The largest wireframe canvas, in cells (a square in Braille dots: 2 dots per column,
/// 4 per row). A larger one shows no more detail, and on a big terminal every parameter
/// keystroke would rewrite more of it — bytes a slow SSH link has to carry.
pub const MAX_CANVAS: (u16, u16) = (64, 32);

/// `area` shrunk to at most `MAX_CANVAS`, centred.
fn canvas(area: Rect) -> Rect {
    let (w, h) = (area.width.min(MAX_CANVAS.0), area.height.min(MAX_CANVAS.1));
    Rect {
        x: area.x + (area.width - w) / 2,
        y: area.y + (area.height - h) / 2,
        width: w,
        height: h,
    }
}

/// Draws the panel, or why the scene cannot be drawn.
pub fn render(view: &LessonView, mode: Mode, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let Some(scene) = &view.live.scene else {
        return;
    };
    if area.is_empty() {
        return;
    }
    let focused = view.focus == Focus::Camera;
    let note = if focused {
        "←→↑↓ orbit, +/- zoom"
    } else {
        "Tab: camera"
    };
    let inner = heading(buf, area, "Wireframe", &theme.text(note), focused, theme);
    match scene {
        Ok(scene) => {
            let widget = Wireframe {
                scene,
                camera: &view.camera,
                mode,
                colors: theme.colors,
            };
            (&widget).render(canvas(inner), buf);
        }
        Err(e) => {
            let msg = format!("{} cannot draw: {}", theme.warning(), theme.text(e));
            for (y, line) in (inner.y..inner.bottom()).zip(wrap_plain(
                &msg,
                theme.caution(),
                usize::from(inner.width),
            )) {
                buf.set_line(inner.x, y, &line, inner.width);
            }
        }
    }
}
