//! Which key does what, per context. One table serves both the key handling and the
//! help screen, so the help always tells the truth.

use crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

use super::action::Action;
use super::app::{App, Focus, LessonView, Overlay, Screen};
use super::editor::EditOp;
use super::explorer::free::FreeFocus;
use super::formula::Glyphs;

/// Where the keys go.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Context {
    /// The lesson list of the map.
    Map,
    /// The step list of the map.
    MapSteps,
    /// The question whether to reset a lesson.
    ConfirmReset,
    /// A lesson, turning parameters.
    Params,
    /// A lesson, playing the explorer.
    Explorer,
    /// A lesson, orbiting the camera.
    Camera,
    /// The free explorer, setting the keys.
    FreeKeys,
    /// The free explorer, playing.
    FreeClock,
    /// The free explorer, typing a quaternion for a key.
    KeyEntry,
    /// Typing an answer on one line.
    Answer,
    /// Typing a matrix answer cell by cell.
    Grid,
    /// The help window.
    Help,
    /// The calculator.
    Scratch,
}

impl Context {
    /// The context's name, as the help window titles it.
    pub fn title(self) -> &'static str {
        match self {
            Context::Map => "Lesson map",
            Context::MapSteps => "Lesson map: steps",
            Context::ConfirmReset => "Reset a lesson",
            Context::Params => "Lesson: parameters",
            Context::Explorer => "Lesson: explorer",
            Context::Camera => "Lesson: camera",
            Context::FreeKeys => "Explorer: keys",
            Context::FreeClock => "Explorer: playing",
            Context::KeyEntry => "Explorer: typing a key",
            Context::Answer => "Answer",
            Context::Grid => "Answer: matrix grid",
            Context::Help => "Help",
            Context::Scratch => "Scratchpad",
        }
    }

    /// Whether printable keys type text here.
    pub fn is_typing(self) -> bool {
        matches!(
            self,
            Context::Answer | Context::Grid | Context::Scratch | Context::KeyEntry
        )
    }
}

/// The context the app is in.
pub fn context(app: &App) -> Context {
    match &app.overlay {
        Some(Overlay::Help { .. }) => return Context::Help,
        Some(Overlay::Scratch(_)) => return Context::Scratch,
        None => {}
    }
    match &app.screen {
        Screen::Map if app.map.confirm_reset => Context::ConfirmReset,
        Screen::Map if app.map.in_steps => Context::MapSteps,
        Screen::Map => Context::Map,
        Screen::Explorer(f) => match f.focus {
            FreeFocus::Keys => Context::FreeKeys,
            FreeFocus::Clock => Context::FreeClock,
            FreeFocus::Typing => Context::KeyEntry,
        },
        Screen::Lesson(l) => lesson_context(l),
    }
}

/// Where the keys of a lesson step go, by the panel that has the focus.
pub fn lesson_context(l: &LessonView) -> Context {
    match l.focus {
        Focus::Params => Context::Params,
        Focus::Explorer => Context::Explorer,
        Focus::Camera => Context::Camera,
        Focus::Answer => match &l.answer {
            Some(a) if a.use_grid && a.grid.is_some() => Context::Grid,
            _ => Context::Answer,
        },
    }
}

/// A key with its modifiers (Shift is part of the character for letters).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Key {
    /// The key.
    pub code: KeyCode,
    /// Ctrl, Alt, Shift (for keys other than characters).
    pub mods: KeyModifiers,
}

const fn key(code: KeyCode) -> Key {
    Key {
        code,
        mods: KeyModifiers::NONE,
    }
}

const fn ch(c: char) -> Key {
    key(KeyCode::Char(c))
}

const fn ctrl(c: char) -> Key {
    Key {
        code: KeyCode::Char(c),
        mods: KeyModifiers::CONTROL,
    }
}

const fn shift(code: KeyCode) -> Key {
    Key {
        code,
        mods: KeyModifiers::SHIFT,
    }
}

const fn alt(code: KeyCode) -> Key {
    Key {
        code,
        mods: KeyModifiers::ALT,
    }
}

/// Keys, what they do, and the help text.
#[derive(Debug)]
pub struct Binding {
    /// The keys (any of them).
    pub keys: &'static [Key],
    /// What they do.
    pub action: Action,
    /// The help line.
    pub help: &'static str,
}

const fn bind(keys: &'static [Key], action: Action, help: &'static str) -> Binding {
    Binding { keys, action, help }
}

use KeyCode::{
    BackTab, Backspace, Delete, Down, End, Enter, Esc, F, Home, Left, PageDown, PageUp, Right, Tab,
    Up,
};

const GLOBAL: &[Binding] = &[
    bind(&[ctrl('c')], Action::Quit, "save and quit"),
    bind(
        &[ctrl('l')],
        Action::Redraw,
        "draw the whole screen again (if it looks garbled)",
    ),
];

const MAP: &[Binding] = &[
    bind(&[key(Up), ch('k')], Action::Select(-1), "previous lesson"),
    bind(&[key(Down), ch('j')], Action::Select(1), "next lesson"),
    bind(
        &[key(Enter)],
        Action::Open,
        "open the lesson where you left it",
    ),
    bind(
        &[key(Right), ch('l'), key(Tab)],
        Action::StepList(true),
        "choose a step of the lesson",
    ),
    bind(
        &[ch('c')],
        Action::Continue,
        "continue the lesson you were in last",
    ),
    bind(
        &[ch('r')],
        Action::AskReset,
        "reset the lesson's progress (asks first)",
    ),
    bind(
        &[ch('x')],
        Action::FreeExplorer,
        "the interpolation explorer: LERP, SLERP, SQUAD on your keys",
    ),
    bind(&[ch(':')], Action::Scratchpad, "scratchpad (calculator)"),
    bind(
        &[ch('L')],
        Action::SwitchLanguage,
        "lessons in English or Korean (kept for next time)",
    ),
    bind(&[ch('?'), key(F(1))], Action::Help, "this help"),
    // Not Esc: Esc leaves the lessons and the explorer for the map, and pressed once too
    // often it must not end the tutor.
    bind(&[ch('q')], Action::Quit, "save and quit"),
];

const MAP_STEPS: &[Binding] = &[
    bind(&[key(Up), ch('k')], Action::Select(-1), "previous step"),
    bind(&[key(Down), ch('j')], Action::Select(1), "next step"),
    bind(
        &[key(Enter), key(Right), ch('l')],
        Action::Open,
        "open the lesson at this step",
    ),
    bind(
        &[key(Left), ch('h'), key(Esc), key(BackTab), key(Tab)],
        Action::StepList(false),
        "back to the lessons",
    ),
    bind(&[ch(':')], Action::Scratchpad, "scratchpad (calculator)"),
    bind(&[ch('?'), key(F(1))], Action::Help, "this help"),
    bind(&[ch('q')], Action::Quit, "save and quit"),
];

const CONFIRM: &[Binding] = &[
    bind(
        &[ch('y')],
        Action::ConfirmReset(true),
        "yes, forget this lesson's progress",
    ),
    bind(
        &[ch('n'), key(Esc), ch('q')],
        Action::ConfirmReset(false),
        "no, keep it",
    ),
];

const LESSON: &[Binding] = &[
    bind(
        &[ch('n'), key(PageDown), ch(' ')],
        Action::Step(1),
        "next step",
    ),
    bind(&[ch('p'), key(PageUp)], Action::Step(-1), "previous step"),
    bind(
        &[key(Enter), ch('a')],
        Action::Answer,
        "answer the exercise",
    ),
    bind(&[ch('t')], Action::Hint, "next hint (tip)"),
    bind(
        &[ctrl('n')],
        Action::NewVariant,
        "new numbers to practise again (once solved)",
    ),
    bind(
        &[ch('S')],
        Action::Reveal,
        "show the solution (after enough tries)",
    ),
    bind(
        &[ch('s')],
        Action::ToggleSymbolic,
        "numbers / symbolic form",
    ),
    bind(
        &[key(Tab)],
        Action::Focus(true),
        "next panel: answer, parameters, explorer, camera",
    ),
    bind(&[key(BackTab)], Action::Focus(false), "previous panel"),
    bind(&[ch('+'), ch('=')], Action::Zoom(true), "camera closer"),
    bind(&[ch('-')], Action::Zoom(false), "camera farther"),
    bind(
        &[ch('0')],
        Action::ResetCamera,
        "camera to its starting view",
    ),
    bind(
        &[ch(']')],
        Action::ScrollValues(1),
        "scroll the values down",
    ),
    bind(&[ch('[')], Action::ScrollValues(-1), "scroll the values up"),
    bind(&[ch('}')], Action::ScrollProse(1), "scroll the text down"),
    bind(&[ch('{')], Action::ScrollProse(-1), "scroll the text up"),
    bind(&[ch(':')], Action::Scratchpad, "scratchpad (calculator)"),
    bind(&[ch('?'), key(F(1))], Action::Help, "this help"),
    bind(&[key(Esc), ch('q')], Action::Back, "back to the lesson map"),
];

const PARAMS: &[Binding] = &[
    bind(
        &[key(Up), ch('k')],
        Action::SelectParam(-1),
        "previous parameter",
    ),
    bind(
        &[key(Down), ch('j')],
        Action::SelectParam(1),
        "next parameter",
    ),
    bind(
        &[key(Left), ch('h')],
        Action::Turn {
            dir: -1,
            fine: false,
        },
        "turn down by a step",
    ),
    bind(
        &[key(Right), ch('l')],
        Action::Turn {
            dir: 1,
            fine: false,
        },
        "turn up by a step",
    ),
    bind(
        &[shift(Left), ch('H'), ch(',')],
        Action::Turn {
            dir: -1,
            fine: true,
        },
        "turn down by a fine step",
    ),
    bind(
        &[shift(Right), ch('L'), ch('.')],
        Action::Turn { dir: 1, fine: true },
        "turn up by a fine step",
    ),
];

const CAMERA: &[Binding] = &[
    bind(
        &[key(Left), ch('h')],
        Action::Orbit { yaw: -1, pitch: 0 },
        "orbit left",
    ),
    bind(
        &[key(Right), ch('l')],
        Action::Orbit { yaw: 1, pitch: 0 },
        "orbit right",
    ),
    bind(
        &[key(Up), ch('k')],
        Action::Orbit { yaw: 0, pitch: 1 },
        "orbit up",
    ),
    bind(
        &[key(Down), ch('j')],
        Action::Orbit { yaw: 0, pitch: -1 },
        "orbit down",
    ),
];

const EXPLORER: &[Binding] = &[
    bind(&[ch(' ')], Action::Play, "play / pause"),
    bind(&[key(Left), ch('h')], Action::Scrub(-1), "scrub back"),
    bind(&[key(Right), ch('l')], Action::Scrub(1), "scrub forward"),
    bind(
        &[shift(Left), ch('H'), ch(',')],
        Action::Frame(-1),
        "one frame back",
    ),
    bind(
        &[shift(Right), ch('L'), ch('.')],
        Action::Frame(1),
        "one frame forward",
    ),
    bind(&[key(Up), ch('k')], Action::Speed(1), "play faster"),
    bind(&[key(Down), ch('j')], Action::Speed(-1), "play slower"),
    bind(&[key(Home)], Action::Jump(false), "to the first key"),
    bind(&[key(End)], Action::Jump(true), "to the last key"),
    bind(
        &[ch('f')],
        Action::ToggleShortest,
        "shortest path on / off (flip keys to the near hemisphere)",
    ),
    bind(
        &[ch('m')],
        Action::NextMethod,
        "next method: turns the object, shows its formula",
    ),
];

const FREE_KEYS: &[Binding] = &[
    bind(
        &[key(Up), ch('k')],
        Action::SelectParam(-1),
        "previous angle",
    ),
    bind(&[key(Down), ch('j')], Action::SelectParam(1), "next angle"),
    bind(
        &[key(Left), ch('h')],
        Action::Turn {
            dir: -1,
            fine: false,
        },
        "turn the angle down by 15°",
    ),
    bind(
        &[key(Right), ch('l')],
        Action::Turn {
            dir: 1,
            fine: false,
        },
        "turn the angle up by 15°",
    ),
    bind(
        &[shift(Left), ch('H'), ch(',')],
        Action::Turn {
            dir: -1,
            fine: true,
        },
        "turn the angle down by 1°",
    ),
    bind(
        &[shift(Right), ch('L'), ch('.')],
        Action::Turn { dir: 1, fine: true },
        "turn the angle up by 1°",
    ),
    bind(
        &[key(Enter), ch('=')],
        Action::TypeKey,
        "type a quaternion for this key",
    ),
];

const FREE: &[Binding] = &[
    bind(
        &[key(Tab), key(BackTab)],
        Action::Focus(true),
        "keys / playing",
    ),
    bind(&[ch('a')], Action::AddKey(true), "add a key at the end"),
    bind(&[ch('d')], Action::AddKey(false), "drop the last key"),
    bind(&[ch(':')], Action::Scratchpad, "scratchpad (calculator)"),
    bind(&[ch('?'), key(F(1))], Action::Help, "this help"),
    bind(&[key(Esc), ch('q')], Action::Back, "back to the lesson map"),
];

const KEY_ENTRY: &[Binding] = &[
    bind(
        &[key(F(1))],
        Action::Help,
        "this help (? types a question mark)",
    ),
    bind(
        &[key(Enter)],
        Action::Submit,
        "take the quaternion for the key",
    ),
    bind(&[key(Esc)], Action::Back, "stop typing (the key stays)"),
];

const ANSWER: &[Binding] = &[
    bind(
        &[key(F(1))],
        Action::Help,
        "this help (? types a question mark)",
    ),
    bind(
        &[key(Enter)],
        Action::Submit,
        "submit the answer (invalid input costs nothing)",
    ),
    bind(
        &[key(Up)],
        Action::History(-1),
        "older answer from the history",
    ),
    bind(&[key(Down)], Action::History(1), "newer answer"),
    bind(
        &[ctrl('g')],
        Action::ToggleGrid,
        "matrix answers: grid / one line",
    ),
    bind(&[ctrl('t')], Action::Hint, "next hint"),
    bind(
        &[ctrl('s')],
        Action::Reveal,
        "show the solution (after enough tries)",
    ),
    bind(
        &[ctrl('n')],
        Action::NewVariant,
        "new numbers to practise again (once solved)",
    ),
    bind(
        &[key(PageDown)],
        Action::Step(1),
        "next step (the text is kept)",
    ),
    bind(&[key(PageUp)], Action::Step(-1), "previous step"),
    bind(
        &[key(Tab)],
        Action::Focus(true),
        "next panel: parameters, explorer, camera",
    ),
    bind(&[key(BackTab)], Action::Focus(false), "previous panel"),
    bind(
        &[key(Esc)],
        Action::Back,
        "stop typing: letters are commands again (the text is kept)",
    ),
];

const GRID: &[Binding] = &[
    bind(
        &[key(F(1))],
        Action::Help,
        "this help (? types a question mark)",
    ),
    bind(
        &[key(Enter)],
        Action::Submit,
        "submit the matrix (invalid input costs nothing)",
    ),
    bind(&[key(Tab)], Action::Cell(1), "next cell"),
    bind(&[key(BackTab)], Action::Cell(-1), "previous cell"),
    bind(&[key(Up)], Action::CellRow(-1), "cell above"),
    bind(&[key(Down)], Action::CellRow(1), "cell below"),
    bind(
        &[ctrl('g')],
        Action::ToggleGrid,
        "type the whole matrix on one line",
    ),
    bind(&[ctrl('t')], Action::Hint, "next hint"),
    bind(
        &[ctrl('s')],
        Action::Reveal,
        "show the solution (after enough tries)",
    ),
    bind(
        &[key(PageDown)],
        Action::Step(1),
        "next step (the cells are kept)",
    ),
    bind(&[key(PageUp)], Action::Step(-1), "previous step"),
    bind(
        &[key(Esc)],
        Action::Back,
        "stop typing: letters are commands again (the cells are kept)",
    ),
];

const EDITING: &[Binding] = &[
    bind(&[key(Left)], Action::Edit(EditOp::Left), "cursor left"),
    bind(&[key(Right)], Action::Edit(EditOp::Right), "cursor right"),
    bind(
        &[alt(Left), ctrl('b')],
        Action::Edit(EditOp::WordLeft),
        "word left",
    ),
    bind(
        &[alt(Right), ctrl('f')],
        Action::Edit(EditOp::WordRight),
        "word right",
    ),
    bind(
        &[key(Home), ctrl('a')],
        Action::Edit(EditOp::Home),
        "start of the line",
    ),
    bind(
        &[key(End), ctrl('e')],
        Action::Edit(EditOp::End),
        "end of the line",
    ),
    bind(
        &[key(Backspace)],
        Action::Edit(EditOp::Backspace),
        "delete before the cursor",
    ),
    bind(
        &[key(Delete), ctrl('d')],
        Action::Edit(EditOp::Delete),
        "delete at the cursor",
    ),
    bind(
        &[ctrl('w'), alt(Backspace)],
        Action::Edit(EditOp::DeleteWord),
        "delete the word before",
    ),
    bind(
        &[ctrl('u')],
        Action::Edit(EditOp::DeleteToStart),
        "delete to the start",
    ),
    bind(
        &[ctrl('k')],
        Action::Edit(EditOp::DeleteToEnd),
        "delete to the end",
    ),
];

const HELP: &[Binding] = &[
    bind(&[key(Up), ch('k')], Action::Select(-1), "scroll up"),
    bind(&[key(Down), ch('j')], Action::Select(1), "scroll down"),
    bind(
        &[key(Esc), ch('q'), ch('?'), key(F(1))],
        Action::Back,
        "close the help",
    ),
];

const SCRATCH: &[Binding] = &[
    bind(
        &[key(Enter)],
        Action::Submit,
        "evaluate (lesson params and defs are known)",
    ),
    bind(&[key(Up)], Action::History(-1), "older line"),
    bind(&[key(Down)], Action::History(1), "newer line"),
    bind(&[key(Esc)], Action::Back, "close the scratchpad"),
];

/// The binding tables of a context, most specific first, each with its help title. A key
/// of an earlier table shadows the same key of a later one (Space plays the explorer
/// rather than stepping on), in the key handling and in the help alike.
pub fn tables(ctx: Context) -> Vec<(&'static str, &'static [Binding])> {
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
    let shared: &[(&'static str, &'static [Binding])] = match ctx {
        Context::Params | Context::Explorer | Context::Camera => &[("Lesson", LESSON)],
        Context::FreeKeys | Context::FreeClock => &[("Explorer", FREE)],
        Context::Answer | Context::Grid | Context::Scratch | Context::KeyEntry => {
            &[("Editing", EDITING)]
        }
        _ => &[],
    };
    std::iter::once(own)
        .chain(shared.iter().copied())
        .chain([("Everywhere", GLOBAL)])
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
    for (_, table) in tables(ctx) {
        if let Some(b) = table.iter().find(|b| b.keys.contains(&pressed)) {
            return Some(b.action.clone());
        }
    }
    match pressed.code {
        KeyCode::Char(c) if ctx.is_typing() && pressed.mods.is_empty() => {
            Some(Action::Edit(EditOp::Insert(c)))
        }
        _ => None,
    }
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
pub fn help(ctx: Context, glyphs: Glyphs) -> Vec<(&'static str, Vec<(String, &'static str)>)> {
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

#[cfg(test)]
mod tests {
    use super::*;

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

    const CONTEXTS: [Context; 13] = [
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
        let step = lesson[1].1.iter().find(|(_, what)| *what == "next step");
        assert_eq!(step.map(|(k, _)| k.as_str()), Some("n PgDn"));
    }

    #[test]
    fn help_names_keys_readably() {
        let h = help(Context::Params, Glyphs::Ascii);
        assert_eq!(h[0].0, "Lesson: parameters");
        assert!(h[0].1.iter().any(|(k, _)| k == "Shift-Left H ,"));
        assert_eq!(h.last().map(|s| s.0), Some("Everywhere"));
        assert_eq!(key_name(&ctrl('c'), Glyphs::Unicode), "Ctrl-C");
        assert!(
            help(Context::Grid, Glyphs::Unicode)
                .iter()
                .any(|(t, _)| *t == "Editing")
        );
    }
}
