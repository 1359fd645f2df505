//! The wireframe panel: the step's model under its transform, seen by the orbit camera.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::Widget;

use super::focus_keys::presses_to;
use crate::text::ui;
use crate::tui::lesson::{Focus, LessonView};
use crate::tui::view::clip;
use crate::tui::view::section::heading;
use crate::tui::view::theme::Theme;
use crate::tui::view::wrap::wrap_plain;
use crate::tui::wireframe::{Mode, Wireframe};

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
        theme.say(ui::CAMERA_KEYS).to_string()
    } else {
        presses_to(view, Focus::Camera, theme.glyphs)
            .map(|keys| ui::CAMERA_TAB.fill(theme.lang, &[("keys", &keys)]))
            .unwrap_or_default()
    };
    let inner = heading(
        buf,
        area,
        theme.say(ui::WIREFRAME),
        &theme.text(&note),
        focused,
        theme,
    );
    match scene {
        Ok(scene) => {
            let widget = Wireframe {
                scene,
                camera: &view.camera,
                mode,
                colors: theme.colors,
            };
            (&widget).render(inner, buf);
        }
        Err(e) => {
            let msg = format!(
                "{} {}",
                theme.warning(),
                ui::CANNOT_DRAW.fill(theme.lang, &[("why", &theme.text(e))])
            );
            for (y, line) in (inner.y..inner.bottom()).zip(wrap_plain(
                &msg,
                theme.caution(),
                usize::from(inner.width),
            )) {
                clip::put(buf, inner.x, y, &line, inner.width, theme.glyphs);
            }
        }
    }
}
