//! The status bar: the last notice, or the most useful keys of the context.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};

use super::clip;
use super::theme::Theme;
use crate::text::{Msg, ui};
use crate::tui::app::App;
use crate::tui::keys::Context;

/// A few keys per context, the full list being one `?` away.
fn hints(ctx: Context) -> &'static [(&'static str, &'static str)] {
    match ctx {
        Context::Map => &[
            ("Enter", "open"),
            ("↑↓", "choose"),
            ("→", "steps"),
            ("r", "reset"),
            ("x", "explorer"),
            ("?", "help"),
            ("q", "quit"),
        ],
        Context::MapSteps => &[
            ("Enter", "open at step"),
            ("↑↓", "choose"),
            ("←", "lessons"),
            ("?", "help"),
        ],
        Context::ConfirmReset => &[("y", "reset"), ("n", "keep")],
        Context::Params => &[
            ("←→", "turn"),
            ("↑↓", "param"),
            ("n/p", "step"),
            ("Enter", "answer"),
            ("Tab", "panel"),
            ("?", "help"),
            ("Esc", "map"),
        ],
        Context::Explorer | Context::FreeClock => &[
            ("Space", "play"),
            ("←→", "scrub"),
            ("f", "shortest"),
            ("m", "method"),
            ("Tab", "panel"),
            ("?", "help"),
        ],
        Context::FreeKeys => &[
            ("↑↓", "angle"),
            ("←→", "turn"),
            ("Enter", "type q"),
            ("a/d", "add/drop"),
            ("Tab", "explorer"),
            ("Esc", "map"),
        ],
        Context::KeyEntry => &[("Enter", "take"), ("Esc", "cancel"), ("F1", "help")],
        Context::Camera => &[
            ("←→↑↓", "orbit"),
            ("+/-", "zoom"),
            ("0", "reset"),
            ("n/p", "step"),
            ("Tab", "panel"),
            ("?", "help"),
        ],
        Context::Answer => &[
            ("Enter", "submit"),
            ("Ctrl-T", "hint"),
            ("Tab", "panel"),
            ("PgUp/Dn", "step"),
            ("Esc", "commands"),
            ("F1", "help"),
        ],
        Context::Grid => &[
            ("Tab", "cell"),
            ("Enter", "submit"),
            ("Ctrl-T", "hint"),
            ("PgUp/Dn", "step"),
            ("Esc", "commands"),
            ("F1", "help"),
        ],
        Context::Help => &[("↑↓", "scroll"), ("Esc", "close")],
        Context::Scratch => &[("Enter", "evaluate"), ("↑↓", "history"), ("Esc", "close")],
    }
}

/// The mode a lesson is in, where letters could mean either: `COMMANDS` where they are
/// keys (n next step, t hint), `TYPING` where they are text in the answer.
fn mode(ctx: Context) -> Option<Msg> {
    match ctx {
        Context::Params | Context::Explorer | Context::Camera => Some(ui::MODE_COMMANDS),
        Context::Answer | Context::Grid => Some(ui::MODE_TYPING),
        _ => None,
    }
}

/// Draws the status bar on `area`'s first row.
pub fn render(app: &App, ctx: Context, theme: &Theme, area: Rect, buf: &mut Buffer) {
    if area.is_empty() {
        return;
    }
    let line = match &app.notice {
        Some(n) if n.warning => Line::styled(
            format!("{} {}", theme.warning(), theme.text(&n.text)),
            theme.caution(),
        ),
        Some(n) => Line::styled(
            format!("{} {}", theme.pick("•", "*"), theme.text(&n.text)),
            theme.heading(),
        ),
        None => {
            let mut spans = Vec::new();
            // Which way letters go, said plainly: typed into the answer, or taken as commands.
            if let Some(mode) = mode(ctx) {
                spans.push(Span::styled(
                    format!("{} ", theme.say(mode)),
                    theme.heading(),
                ));
            }
            for (i, (k, what)) in hints(ctx).iter().enumerate() {
                if i > 0 {
                    spans.push(Span::raw("  "));
                }
                spans.push(Span::styled(theme.key_name(k).into_owned(), theme.key()));
                spans.push(Span::styled(format!(" {what}"), theme.dim()));
            }
            Line::from(spans)
        }
    };
    clip::put(buf, area.x, area.y, &line, area.width, theme.glyphs);
}
