//! Which key does what, per context. One table serves both the key handling and the
//! help screen, so the help always tells the truth. Each screen's tables are in its
//! component (`map::keys`, `lesson::keys`, `explorer::keys`, `help::keys`, `scratch::keys`);
//! here are the keys that work everywhere, the editing keys every typing context shares,
//! and which tables a context reads.

use crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

use super::action::Action;
use super::app::{App, Overlay, Sheet};
pub use super::binding::{Binding, Key};
use super::binding::{alt, bind, ctrl, key};
pub use super::context::Context;
use super::editor::EditOp;
use super::explorer::free::FreeFocus;
use super::explorer::keys::{EXPLORER, FREE, FREE_KEYS, KEY_ENTRY};
use super::formula::Glyphs;
use super::help::keys::HELP;
use super::lesson::keys::lesson_context;
use super::lesson::keys::{ANSWER, CAMERA, GRID, LESSON, PARAMS};
use super::map::keys::{CONFIRM, MAP, MAP_STEPS};
use super::scratch::keys::SCRATCH;
use crate::text::Msg;
use crate::text::keys as K;

/// The context the app is in.
pub fn context(app: &App) -> Context {
    match &app.overlay {
        Some(Overlay::Help(_)) => return Context::Help,
        Some(Overlay::Scratch(_)) => return Context::Scratch,
        None => {}
    }
    match &app.sheet {
        Sheet::Map if app.map.confirm_reset => Context::ConfirmReset,
        Sheet::Map if app.map.in_steps => Context::MapSteps,
        Sheet::Map => Context::Map,
        Sheet::Explorer(f) => match f.focus {
            FreeFocus::Keys => Context::FreeKeys,
            FreeFocus::Clock => Context::FreeClock,
            FreeFocus::Typing => Context::KeyEntry,
        },
        Sheet::Lesson(l) => lesson_context(l),
    }
}

use KeyCode::{
    BackTab, Backspace, Delete, Down, End, Enter, Esc, F, Home, Left, PageDown, PageUp, Right, Tab,
    Up,
};

const GLOBAL: &[Binding] = &[
    bind(&[ctrl('c')], Action::Quit, K::SAVE_AND_QUIT),
    bind(&[ctrl('l')], Action::Redraw, K::REDRAW),
];

const EDITING: &[Binding] = &[
    bind(&[key(Left)], Action::Edit(EditOp::Left), K::CURSOR_LEFT),
    bind(&[key(Right)], Action::Edit(EditOp::Right), K::CURSOR_RIGHT),
    bind(
        &[alt(Left), ctrl('b')],
        Action::Edit(EditOp::WordLeft),
        K::WORD_LEFT,
    ),
    bind(
        &[alt(Right), ctrl('f')],
        Action::Edit(EditOp::WordRight),
        K::WORD_RIGHT,
    ),
    bind(
        &[key(Home), ctrl('a')],
        Action::Edit(EditOp::Home),
        K::LINE_START,
    ),
    bind(
        &[key(End), ctrl('e')],
        Action::Edit(EditOp::End),
        K::LINE_END,
    ),
    bind(
        &[key(Backspace)],
        Action::Edit(EditOp::Backspace),
        K::DELETE_BEFORE,
    ),
    bind(
        &[key(Delete), ctrl('d')],
        Action::Edit(EditOp::Delete),
        K::DELETE_AT,
    ),
    bind(
        &[ctrl('w'), alt(Backspace)],
        Action::Edit(EditOp::DeleteWord),
        K::DELETE_WORD,
    ),
    bind(
        &[ctrl('u')],
        Action::Edit(EditOp::DeleteToStart),
        K::DELETE_TO_START,
    ),
    bind(
        &[ctrl('k')],
        Action::Edit(EditOp::DeleteToEnd),
        K::DELETE_TO_END,
    ),
];

/// The binding tables of a context, most specific first, each with its help title. A key
/// of an earlier table shadows the same key of a later one (Space plays the explorer
/// rather than stepping on), in the key handling and in the help alike.
pub fn tables(ctx: Context) -> Vec<(Msg, &'static [Binding])> {
    let own = (
        ctx.title(),
        match ctx {
            Context::Map => MAP,
            Context::MapSteps => MAP_STEPS,
            Context::ConfirmReset => CONFIRM,
            Context::Params => PARAMS,
            Context::Explorer | Context::FreeClock => EXPLORER,
            Context::Camera => CAMERA,
            Context::FreeKeys => FREE_KEYS,
            Context::KeyEntry => KEY_ENTRY,
            Context::Answer => ANSWER,
            Context::Grid => GRID,
            Context::Help => HELP,
            Context::Scratch => SCRATCH,
        },
    );
    let shared: &[(Msg, &'static [Binding])] = match ctx {
        Context::Params | Context::Explorer | Context::Camera => &[(K::SHARED_LESSON, LESSON)],
        Context::FreeKeys | Context::FreeClock => &[(K::SHARED_EXPLORER, FREE)],
        Context::Answer | Context::Grid | Context::Scratch | Context::KeyEntry => {
            &[(K::SHARED_EDITING, EDITING)]
        }
        _ => &[],
    };
    std::iter::once(own)
        .chain(shared.iter().copied())
        .chain([(K::SHARED_EVERYWHERE, GLOBAL)])
        .collect()
}

/// The key of an event, with Shift folded into characters.
fn normalise(event: KeyEvent) -> Key {
    let mut mods =
        event.modifiers & (KeyModifiers::CONTROL | KeyModifiers::ALT | KeyModifiers::SHIFT);
    if matches!(event.code, KeyCode::Char(_) | KeyCode::BackTab) {
        mods.remove(KeyModifiers::SHIFT);
    }
    let code = match (event.code, mods.contains(KeyModifiers::CONTROL)) {
        (KeyCode::Char(c), true) => KeyCode::Char(c.to_ascii_lowercase()),
        (code, _) => code,
    };
    Key { code, mods }
}

/// The action a key press asks for in `ctx`; `None` for keys that do nothing there.
/// In typing contexts, a character without Ctrl or Alt types itself.
pub fn action(ctx: Context, event: KeyEvent) -> Option<Action> {
    if event.kind == KeyEventKind::Release {
        return None;
    }
    let pressed = normalise(event);
    if let Some(b) = bound(ctx, pressed) {
        return Some(b.action.clone());
    }
    match pressed.code {
        KeyCode::Char(c) if ctx.is_typing() && pressed.mods.is_empty() => {
            Some(Action::Edit(EditOp::Insert(c)))
        }
        _ => None,
    }
}

/// The binding `key` takes in `ctx`: the first table's that holds it.
fn bound(ctx: Context, key: Key) -> Option<&'static Binding> {
    tables(ctx)
        .into_iter()
        .find_map(|(_, table)| table.iter().find(|b| b.keys.contains(&key)))
}

/// The status bar's hint for `action` in `ctx`: the label of the binding that asks for
/// it, with the first of its keys that does it there (not one an earlier table takes);
/// `None` when no binding there carries a label for it.
pub fn labelled(ctx: Context, action: &Action) -> Option<(Key, Msg)> {
    tables(ctx)
        .into_iter()
        .flat_map(|(_, t)| t.iter())
        .filter(|b| b.action == *action)
        .find_map(|b| {
            let short = b.short?;
            let key = b
                .keys
                .iter()
                .find(|k| bound(ctx, **k).is_some_and(|x| x.action == *action))?;
            Some((*key, short))
        })
}

/// The first key that asks for `action` in `ctx`, as the help writes it (`t` in the
/// lesson's commands, `Ctrl-T` while typing), so a message names the key that works there.
pub fn key_for(ctx: Context, action: &Action, glyphs: Glyphs) -> Option<String> {
    tables(ctx)
        .into_iter()
        .flat_map(|(_, t)| t.iter())
        .find(|b| b.action == *action)
        .and_then(|b| b.keys.first())
        .map(|k| key_name(k, glyphs))
}

/// A key as the help writes it: `j`, `Ctrl-C`, `Shift-←` (`Shift-Left` in ASCII).
pub fn key_name(k: &Key, glyphs: Glyphs) -> String {
    let uni = glyphs == Glyphs::Unicode;
    let arrow = |u: &str, a: &str| if uni { u.to_string() } else { a.to_string() };
    let base = match k.code {
        KeyCode::Char(' ') => "Space".to_string(),
        KeyCode::Char(c) => c.to_string(),
        Up => arrow("↑", "Up"),
        Down => arrow("↓", "Down"),
        Left => arrow("←", "Left"),
        Right => arrow("→", "Right"),
        Enter => "Enter".into(),
        Esc => "Esc".into(),
        Tab => "Tab".into(),
        BackTab => "Shift-Tab".into(),
        Backspace => "Backspace".into(),
        Delete => "Delete".into(),
        Home => "Home".into(),
        End => "End".into(),
        PageUp => "PgUp".into(),
        PageDown => "PgDn".into(),
        F(n) => format!("F{n}"),
        other => format!("{other:?}"),
    };
    let mut name = String::new();
    if k.mods.contains(KeyModifiers::CONTROL) {
        name.push_str("Ctrl-");
        return name + &base.to_uppercase();
    }
    if k.mods.contains(KeyModifiers::ALT) {
        name.push_str("Alt-");
    }
    if k.mods.contains(KeyModifiers::SHIFT) {
        name.push_str("Shift-");
    }
    name + &base
}

/// The help of a context: a section title and its lines (keys, what they do) per table.
pub fn help(ctx: Context, glyphs: Glyphs) -> Vec<(Msg, Vec<(String, Msg)>)> {
    let mut seen: Vec<Key> = Vec::new();
    tables(ctx)
        .into_iter()
        .map(|(title, t)| {
            let lines = t
                .iter()
                .filter_map(|b| {
                    let keys: Vec<String> = b
                        .keys
                        .iter()
                        .filter(|k| !seen.contains(k))
                        .map(|k| key_name(k, glyphs))
                        .collect();
                    (!keys.is_empty()).then(|| (keys.join(" "), b.help))
                })
                .collect();
            seen.extend(t.iter().flat_map(|b| b.keys.iter().copied()));
            (title, lines)
        })
        .collect()
}

/// Every context, for the tests that go through them all.
#[cfg(test)]
pub(crate) const CONTEXTS: [Context; 13] = [
    Context::Map,
    Context::MapSteps,
    Context::ConfirmReset,
    Context::Params,
    Context::Explorer,
    Context::Camera,
    Context::FreeKeys,
    Context::FreeClock,
    Context::KeyEntry,
    Context::Answer,
    Context::Grid,
    Context::Help,
    Context::Scratch,
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::binding::ch;

    fn press(code: KeyCode, mods: KeyModifiers) -> KeyEvent {
        KeyEvent::new(code, mods)
    }

    #[test]
    fn keys_map_per_context() {
        let j = press(KeyCode::Char('j'), KeyModifiers::NONE);
        assert_eq!(action(Context::Map, j), Some(Action::Select(1)));
        assert_eq!(action(Context::Params, j), Some(Action::SelectParam(1)));
        assert_eq!(
            action(Context::Camera, j),
            Some(Action::Orbit { yaw: 0, pitch: -1 })
        );
        assert_eq!(
            action(Context::Answer, j),
            Some(Action::Edit(EditOp::Insert('j')))
        );
        let shift_h = press(KeyCode::Char('H'), KeyModifiers::SHIFT);
        assert_eq!(
            action(Context::Params, shift_h),
            Some(Action::Turn {
                dir: -1,
                fine: true
            })
        );
        let ctrl_c = press(KeyCode::Char('c'), KeyModifiers::CONTROL);
        for ctx in [
            Context::Map,
            Context::Answer,
            Context::Help,
            Context::Scratch,
        ] {
            assert_eq!(action(ctx, ctrl_c), Some(Action::Quit));
        }
        let backtab = press(KeyCode::BackTab, KeyModifiers::SHIFT);
        assert_eq!(action(Context::Grid, backtab), Some(Action::Cell(-1)));
        assert_eq!(
            action(
                Context::Params,
                press(KeyCode::Char('x'), KeyModifiers::NONE)
            ),
            None
        );
        assert_eq!(
            action(
                Context::Answer,
                press(KeyCode::Char('x'), KeyModifiers::ALT)
            ),
            None
        );
        let mut release = j;
        release.kind = KeyEventKind::Release;
        assert_eq!(action(Context::Map, release), None);
    }

    #[test]
    fn no_key_is_bound_twice_in_one_table() {
        for ctx in CONTEXTS {
            for (_, table) in tables(ctx) {
                let mut seen = Vec::new();
                for b in table {
                    for k in b.keys {
                        assert!(!seen.contains(k), "{ctx:?}: {k:?} twice");
                        seen.push(*k);
                    }
                }
            }
        }
    }

    /// Shadowing is rare and deliberate: only the explorer's Space over the lesson's.
    #[test]
    fn only_the_explorer_shadows_a_shared_key() {
        for ctx in CONTEXTS {
            let mut seen: Vec<Key> = Vec::new();
            for (_, table) in tables(ctx) {
                for b in table {
                    for k in b.keys {
                        if seen.contains(k) {
                            assert_eq!((ctx, *k), (Context::Explorer, ch(' ')));
                        }
                    }
                }
                seen.extend(table.iter().flat_map(|b| b.keys.iter().copied()));
            }
        }
        let space = press(KeyCode::Char(' '), KeyModifiers::NONE);
        assert_eq!(action(Context::Explorer, space), Some(Action::Play));
        assert_eq!(action(Context::Params, space), Some(Action::Step(1)));
        let n = press(KeyCode::Char('n'), KeyModifiers::NONE);
        assert_eq!(action(Context::Explorer, n), Some(Action::Step(1)));
        let lesson = help(Context::Explorer, Glyphs::Ascii);
        let step = lesson[1].1.iter().find(|(_, what)| *what == K::NEXT_STEP);
        assert_eq!(step.map(|(k, _)| k.as_str()), Some("n PgDn"));
    }

    #[test]
    fn help_names_keys_readably() {
        let h = help(Context::Params, Glyphs::Ascii);
        assert_eq!(h[0].0.en, "Lesson: parameters");
        assert!(h[0].1.iter().any(|(k, _)| k == "Shift-Left H ,"));
        assert_eq!(h.last().map(|s| s.0), Some(K::SHARED_EVERYWHERE));
        assert_eq!(key_name(&ctrl('c'), Glyphs::Unicode), "Ctrl-C");
        assert!(
            help(Context::Grid, Glyphs::Unicode)
                .iter()
                .any(|(t, _)| *t == K::SHARED_EDITING)
        );
    }
}
