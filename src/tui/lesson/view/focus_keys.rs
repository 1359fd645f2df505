//! The keys that bring the focus to a panel of a lesson step from the panel that has it,
//! named as the key table names them, so a heading's "Tab: …" is true wherever it shows.

use crate::tui::action::Action;
use crate::tui::formula::Glyphs;
use crate::tui::keys::key_for;
use crate::tui::lesson::keys::lesson_context;
use crate::tui::lesson::{Focus, LessonView};

/// The presses that move the focus to `target`: `Tab` or `Shift-Tab` (the fewer of forward
/// and backward, `Tab Tab` for two), or `Esc` from the answer when it leads there in one
/// press where Tab needs more or moves between cells instead (the matrix grid); `None`
/// when `target` has the focus or no key reaches it.
pub fn presses_to(view: &LessonView, target: Focus, glyphs: Glyphs) -> Option<String> {
    let ctx = lesson_context(view);
    let order = view.focus_order();
    let at = order.iter().position(|f| *f == view.focus)?;
    let to = order.iter().position(|f| *f == target)?;
    let n = order.len();
    let forward = (to + n - at) % n;
    if forward == 0 {
        return None;
    }
    let back = n - forward;
    let (times, action) = if forward <= back {
        (forward, Action::Focus(true))
    } else {
        (back, Action::Focus(false))
    };
    let esc = key_for(ctx, &Action::Back, glyphs)
        .filter(|_| view.focus == Focus::Answer && view.command_focus() == target);
    let tab = key_for(ctx, &action, glyphs).map(|key| vec![key; times].join(" "));
    match (esc, tab) {
        (Some(esc), _) if times > 1 => Some(esc),
        (_, Some(tab)) => Some(tab),
        (esc, None) => esc,
    }
}
