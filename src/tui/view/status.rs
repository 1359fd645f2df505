//! The status bar: the last notice, or the most useful keys of the context.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};

use super::clip;
use super::theme::Theme;
use super::wrap::wrap_plain;
use crate::text::keys as K;
use crate::text::{Msg, ui};
use crate::tui::action::Action;
use crate::tui::app::App;
use crate::tui::formula::Glyphs;
use crate::tui::keys::{self, Context, Key};

/// What the status bar offers per context, in its order: a few actions, the full list
/// being one `?` away. The keys and the words come from the key tables. Where the bar is
/// too narrow for all, hints give way from the end, whole — but never help, the way back
/// and the page key, without which a picture on its own page could not be found.
fn offered(ctx: Context) -> &'static [Action] {
    use Action as A;
    const TURN_DOWN: Action = A::Turn {
        dir: -1,
        fine: false,
    };
    const TURN_UP: Action = A::Turn {
        dir: 1,
        fine: false,
    };
    match ctx {
        Context::Map => &[
            A::Open,
            A::Select(-1),
            A::Select(1),
            A::StepList(true),
            A::AskReset,
            A::FreeExplorer,
            A::Help,
            A::Quit,
        ],
        Context::MapSteps => &[
            A::Open,
            A::Select(-1),
            A::Select(1),
            A::StepList(false),
            A::Help,
        ],
        Context::ConfirmReset => &[A::ConfirmReset(true), A::ConfirmReset(false)],
        Context::Params => &[
            TURN_DOWN,
            TURN_UP,
            A::SelectParam(-1),
            A::SelectParam(1),
            A::Step(1),
            A::Step(-1),
            A::Answer,
            A::Focus(true),
            A::SwapPage,
            A::Help,
            A::Back,
        ],
        Context::Explorer | Context::FreeClock => &[
            A::Play,
            A::Scrub(-1),
            A::Scrub(1),
            A::ToggleShortest,
            A::NextMethod,
            A::Focus(true),
            A::SwapPage,
            A::Help,
        ],
        Context::FreeKeys => &[
            A::SelectParam(-1),
            A::SelectParam(1),
            TURN_DOWN,
            TURN_UP,
            A::TypeKey,
            A::AddKey(true),
            A::AddKey(false),
            A::Focus(true),
            A::Back,
        ],
        Context::KeyEntry => &[A::Submit, A::Back, A::Help],
        Context::Camera => &[
            A::Orbit { yaw: -1, pitch: 0 },
            A::Orbit { yaw: 1, pitch: 0 },
            A::Orbit { yaw: 0, pitch: 1 },
            A::Orbit { yaw: 0, pitch: -1 },
            A::Zoom(true),
            A::Zoom(false),
            A::ResetCamera,
            A::Step(1),
            A::Step(-1),
            A::Focus(true),
            A::SwapPage,
            A::Help,
        ],
        Context::Answer => &[
            A::Submit,
            A::SwapPage,
            A::Focus(true),
            A::Back,
            A::Hint,
            A::Step(-1),
            A::Step(1),
            A::Help,
        ],
        Context::Grid => &[
            A::Cell(1),
            A::Submit,
            A::SwapPage,
            A::Back,
            A::Hint,
            A::Step(-1),
            A::Step(1),
            A::Help,
        ],
        Context::Help => &[A::Select(-1), A::Select(1), A::Back],
        Context::Scratch => &[A::Submit, A::History(-1), A::History(1), A::Back],
    }
}

/// A label the context gives a binding whose own label does not say where it leads
/// there: the free explorer's Tab, shared by its two panels, leads from the keys to the
/// explorer.
fn relabelled(ctx: Context, action: &Action) -> Option<Msg> {
    match (ctx, action) {
        (Context::FreeKeys, Action::Focus(true)) => Some(K::SHORT_EXPLORER),
        _ => None,
    }
}

/// One hint of the status bar: keys, the actions they ask for (one each), and the label.
#[derive(Debug)]
pub struct Hint {
    pub keys: Vec<Key>,
    pub actions: Vec<Action>,
    pub label: Msg,
}

/// The status bar's hints in `ctx`: the offered actions with a labelled binding there,
/// neighbours with the same label as one hint (`↑↓ choose`, `n/p step`).
pub fn hints(ctx: Context) -> Vec<Hint> {
    let mut out: Vec<Hint> = Vec::new();
    for action in offered(ctx) {
        let Some((key, label)) = keys::labelled(ctx, action) else {
            continue;
        };
        let label = relabelled(ctx, action).unwrap_or(label);
        match out.last_mut() {
            Some(last) if last.label == label => {
                last.keys.push(key);
                last.actions.push(action.clone());
            }
            _ => out.push(Hint {
                keys: vec![key],
                actions: vec![action.clone()],
                label,
            }),
        }
    }
    out
}

/// A hint's keys as the bar writes them: arrows side by side (`↑↓`), others with a slash
/// (`n/p`, `+/-`), and the page keys shortened (`PgUp/Dn`).
pub fn key_text(keys: &[Key]) -> String {
    let names: Vec<String> = keys
        .iter()
        .map(|k| keys::key_name(k, Glyphs::Unicode))
        .collect();
    let arrow = |n: &String| matches!(n.as_str(), "←" | "→" | "↑" | "↓");
    if names.iter().all(arrow) {
        names.concat()
    } else if names == ["PgUp", "PgDn"] {
        "PgUp/Dn".to_string()
    } else {
        names.join("/")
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

/// The most rows a notice takes above the screen's last row: an explanation wraps whole
/// rather than being cut at the edge (a longer one is cut on its last row, with `…`).
pub const MAX_NOTICE_ROWS: u16 = 3;

/// The notice, as its mark and text and the style it is drawn in.
fn notice(app: &App, theme: &Theme) -> Option<(String, Style)> {
    app.notice.as_ref().map(|n| {
        if n.warning {
            (
                format!("{} {}", theme.warning(), theme.text(&n.text)),
                theme.caution(),
            )
        } else {
            (
                format!("{} {}", theme.pick("•", "*"), theme.text(&n.text)),
                theme.heading(),
            )
        }
    })
}

/// The notice wrapped at the screen's width, once per frame: [`Notice::rows`] sizes the
/// bar, [`render`] draws the same lines.
#[derive(Debug)]
pub struct Notice(Option<Vec<Line<'static>>>);

impl Notice {
    /// The app's notice (if any) wrapped at `width`.
    pub fn wrap(app: &App, theme: &Theme, width: u16) -> Notice {
        Notice(
            notice(app, theme)
                .map(|(text, style)| wrap_plain(&text, style, usize::from(width).max(1))),
        )
    }

    /// How many rows the status bar takes: one, or as many as the notice needs to be read
    /// whole (at most [`MAX_NOTICE_ROWS`]).
    pub fn rows(&self) -> u16 {
        self.0.as_ref().map_or(1, |lines| {
            u16::try_from(lines.len())
                .unwrap_or(MAX_NOTICE_ROWS)
                .clamp(1, MAX_NOTICE_ROWS)
        })
    }
}

/// Draws the status bar on `area` (its rows: see [`Notice::rows`]; `notice` wrapped at
/// its width): the notice, else the context's hints.
pub fn render(notice: Notice, ctx: Context, theme: &Theme, area: Rect, buf: &mut Buffer) {
    if area.is_empty() {
        return;
    }
    if let Some(mut lines) = notice.0 {
        let room = usize::from(area.height).max(1);
        if lines.len() > room {
            // The rest joined on the last row, which `clip::put` ends with `…`.
            let rest: Vec<Span<'static>> = lines
                .drain(room - 1..)
                .flat_map(|l| {
                    let mut spans = l.spans;
                    spans.push(Span::raw(" "));
                    spans
                })
                .collect();
            lines.push(Line::from(rest));
        }
        for (row, line) in lines.iter().enumerate() {
            let y = area.y + u16::try_from(row).unwrap_or(u16::MAX);
            clip::put(buf, area.x, y, line, area.width, theme.glyphs);
        }
        return;
    }
    let mut spans = Vec::new();
    // Which way letters go, said plainly: typed into the answer, or taken as commands.
    if let Some(mode) = mode(ctx) {
        spans.push(Span::styled(
            format!("{} ", theme.say(mode)),
            theme.heading(),
        ));
    }
    let mut shown: Vec<(bool, [Span; 2])> = hints(ctx)
        .iter()
        .map(|hint| {
            let k = key_text(&hint.keys);
            let kept = hint
                .actions
                .iter()
                .any(|a| matches!(a, Action::Help | Action::Back | Action::SwapPage));
            let spans = [
                Span::styled(theme.key_name(&k).into_owned(), theme.key()),
                Span::styled(format!(" {}", theme.say(hint.label)), theme.dim()),
            ];
            (kept, spans)
        })
        .collect();
    let width = |shown: &[(bool, [Span; 2])]| {
        let mode: usize = spans.iter().map(Span::width).sum();
        let hints: usize = shown.iter().flat_map(|(_, h)| h).map(Span::width).sum();
        mode + hints + 2 * shown.len().saturating_sub(1)
    };
    while width(&shown) > usize::from(area.width) {
        let Some(last) = shown.iter().rposition(|(kept, _)| !kept) else {
            break;
        };
        shown.remove(last);
    }
    for (i, (_, hint)) in shown.into_iter().enumerate() {
        if i > 0 {
            spans.push(Span::raw("  "));
        }
        spans.extend(hint);
    }
    let line = Line::from(spans);
    clip::put(buf, area.x, area.y, &line, area.width, theme.glyphs);
}

#[cfg(test)]
mod tests {
    use crossterm::event::KeyEvent;

    use super::*;
    use crate::tui::keys::CONTEXTS;

    /// Every key the status bar names does, pressed in that context, what its label says:
    /// the action of the binding the label comes from.
    #[test]
    fn every_hint_is_a_key_that_does_that_action_there() {
        for ctx in CONTEXTS {
            let shown = hints(ctx);
            assert!(shown.len() >= 2, "{ctx:?}: {shown:?}");
            for hint in shown {
                assert_eq!(hint.keys.len(), hint.actions.len());
                for (key, wanted) in hint.keys.iter().zip(&hint.actions) {
                    let pressed = keys::action(ctx, KeyEvent::new(key.code, key.mods));
                    assert_eq!(pressed.as_ref(), Some(wanted), "{ctx:?}: {key:?}");
                    let binding = keys::tables(ctx)
                        .into_iter()
                        .flat_map(|(_, t)| t.iter())
                        .find(|b| b.keys.contains(key) && b.action == *wanted);
                    let label = relabelled(ctx, wanted).or(binding.and_then(|b| b.short));
                    assert_eq!(label, Some(hint.label));
                }
            }
        }
    }

    #[test]
    fn neighbours_with_one_label_are_one_hint() {
        let text = |ctx| -> Vec<String> {
            hints(ctx)
                .iter()
                .map(|h| format!("{} {}", key_text(&h.keys), h.label.en))
                .collect()
        };
        assert_eq!(
            text(Context::Map),
            [
                "Enter open",
                "↑↓ choose",
                "→ steps",
                "r reset",
                "x explorer",
                "? help",
                "q quit"
            ]
        );
        assert!(text(Context::Camera).contains(&"←→↑↓ orbit".to_string()));
        assert!(text(Context::Camera).contains(&"+/- zoom".to_string()));
        assert!(text(Context::Params).contains(&"n/p step".to_string()));
        assert!(text(Context::Answer).contains(&"PgUp/Dn step".to_string()));
        // In the explorer Space plays: the lesson's Space (next step) is shadowed.
        assert_eq!(text(Context::Explorer)[0], "Space play");
        // The free explorer's Tab says where it leads from each panel.
        assert!(text(Context::FreeKeys).contains(&"Tab explorer".to_string()));
        assert!(text(Context::FreeClock).contains(&"Tab panel".to_string()));
    }
}
