//! The key syntax of `gimbal replay`: a readable list of keys, e.g.
//!
//! ```text
//! # open the lesson, go to step 2, turn θ twice, answer
//! Enter n l l a "0.866" Tab <C-c> <resize 100x30> <paste "[[1, 0], [0, 1]]">
//! ```
//!
//! - Tokens are separated by spaces or line breaks; `#` starts a comment to the end of
//!   the line.
//! - A single character is that key: `j`, `?`, `:`.
//! - A key name: `Enter`, `Esc`, `Tab`, `BackTab`, `Backspace`, `Delete`, `Up`, `Down`,
//!   `Left`, `Right`, `Home`, `End`, `PgUp`, `PgDn`, `Space`, `F1`…`F12` (any case).
//! - `"text"` types each character; `\"`, `\\`, `\n` (Enter) and `\t` (Tab) inside.
//! - `<C-c>`, `<A-Left>`, `<S-Tab>`, `<C-A-x>`: a key with Ctrl, Alt, Shift.
//! - `<resize WxH>` resizes the terminal; `<paste "text">` pastes text at once.
//! - `<tick>` is one frame of the explorer's clock (what the tutor's timer sends while the
//!   explorer plays); `<tick N>` is N frames. Nothing else moves the clock, so a script
//!   always shows the same frames.
//! - `<open LESSON>` opens a lesson by its id where the student left it (as `Enter` on the
//!   map does), from any screen; `<open LESSON/STEP>` opens it at a step, named by the step's
//!   id or by the id of its exercise. A script that names what it opens keeps working when
//!   lessons or steps are added before it.

use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};

use crate::expr::suggest::closest;

/// One input of a script: a terminal event, or a frame of the explorer's clock.
#[derive(Debug, Clone, PartialEq)]
pub enum Input {
    Event(Event),
    Tick,
    /// Open a lesson (by id) at a step (by step or exercise id), or where it was left.
    Open {
        lesson: String,
        step: Option<String>,
    },
    /// Quoted text with templates (`"[0, {u}.z, -{u}.y]"`): typed key by key once each
    /// `{name}` is written as the open exercise's own data (in the expression language),
    /// so a script answers the numbers the student it runs for is given.
    Typed(String),
}

/// A parsed script: each input with the text it came from.
pub type Script = Vec<(String, Input)>;

/// The most frames one `<tick N>` may ask for.
pub const MAX_TICKS: u32 = 100_000;

const NAMES: &[(&str, KeyCode)] = &[
    ("enter", KeyCode::Enter),
    ("esc", KeyCode::Esc),
    ("tab", KeyCode::Tab),
    ("backtab", KeyCode::BackTab),
    ("backspace", KeyCode::Backspace),
    ("bs", KeyCode::Backspace),
    ("delete", KeyCode::Delete),
    ("del", KeyCode::Delete),
    ("up", KeyCode::Up),
    ("down", KeyCode::Down),
    ("left", KeyCode::Left),
    ("right", KeyCode::Right),
    ("home", KeyCode::Home),
    ("end", KeyCode::End),
    ("pgup", KeyCode::PageUp),
    ("pageup", KeyCode::PageUp),
    ("pgdn", KeyCode::PageDown),
    ("pagedown", KeyCode::PageDown),
    ("space", KeyCode::Char(' ')),
];

/// Where a script is wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SyntaxError {
    /// 1-based line.
    pub line: usize,
    /// 1-based column (characters).
    pub col: usize,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for SyntaxError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "line {}, column {}: {}",
            self.line, self.col, self.message
        )
    }
}

pub(crate) fn press(code: KeyCode, mods: KeyModifiers) -> Event {
    Event::Key(KeyEvent::new(code, mods))
}

/// The key code of a name or a single character.
fn key_code(name: &str) -> Result<KeyCode, String> {
    let mut chars = name.chars();
    if let (Some(c), None) = (chars.next(), chars.next()) {
        return Ok(KeyCode::Char(c));
    }
    let lower = name.to_ascii_lowercase();
    if let Some((_, code)) = NAMES.iter().find(|(n, _)| *n == lower) {
        return Ok(*code);
    }
    if let Some(n) = lower.strip_prefix('f').and_then(|d| d.parse::<u8>().ok())
        && (1..=12).contains(&n)
    {
        return Ok(KeyCode::F(n));
    }
    let choices = NAMES.iter().map(|(n, _)| *n);
    Err(match closest(&lower, choices) {
        Some(c) => format!("unknown key '{name}' (did you mean {c}?)"),
        None => {
            format!("unknown key '{name}' (a single character, a key name like Enter, or <C-x>)")
        }
    })
}

/// The characters of a quoted string starting after its opening quote; returns the text
/// and the number of characters consumed including the closing quote.
fn quoted(chars: &[char]) -> Result<(String, usize), String> {
    let mut out = String::new();
    let mut i = 0;
    while i < chars.len() {
        match chars[i] {
            '"' => return Ok((out, i + 1)),
            '\\' => {
                let next = chars.get(i + 1).ok_or("a '\\' at the end of the text")?;
                out.push(match next {
                    'n' => '\n',
                    't' => '\t',
                    c => *c,
                });
                i += 2;
            }
            c => {
                out.push(c);
                i += 1;
            }
        }
    }
    Err("the text has no closing '\"'".into())
}

/// The inputs of `<…>` (without the angle brackets).
fn bracketed(inner: &str) -> Result<Vec<Input>, String> {
    let inner = inner.trim();
    if let Some(n) = inner.strip_prefix("tick") {
        let n = n.trim();
        let count = if n.is_empty() {
            1
        } else {
            n.parse::<u32>()
                .ok()
                .filter(|c| (1..=MAX_TICKS).contains(c))
                .ok_or_else(|| {
                    format!("write ticks as <tick> or <tick N>, N from 1 to {MAX_TICKS}")
                })?
        };
        return Ok(vec![Input::Tick; count as usize]);
    }
    if let Some(target) = inner
        .strip_prefix("open")
        .filter(|t| t.is_empty() || t.starts_with(char::is_whitespace))
    {
        let (lesson, step) = match target.trim().split_once('/') {
            Some((l, s)) => (l.trim(), Some(s.trim())),
            None => (target.trim(), None),
        };
        let ok = |s: &str| !s.is_empty() && !s.contains(char::is_whitespace);
        if !ok(lesson) || step.is_some_and(|s| !ok(s)) {
            return Err(
                "write an opening as <open LESSON> or <open LESSON/STEP>, ids without spaces"
                    .into(),
            );
        }
        return Ok(vec![Input::Open {
            lesson: lesson.to_string(),
            step: step.map(str::to_string),
        }]);
    }
    if let Some(size) = inner.strip_prefix("resize") {
        let (w, h) = size
            .trim()
            .split_once('x')
            .ok_or("write a size as <resize WxH>, e.g. <resize 100x30>")?;
        let parse = |s: &str| {
            s.trim()
                .parse::<u16>()
                .map_err(|_| format!("'{s}' is not a size"))
        };
        return Ok(vec![Input::Event(Event::Resize(parse(w)?, parse(h)?))]);
    }
    if let Some(rest) = inner.strip_prefix("paste") {
        let rest: Vec<char> = rest.trim().chars().collect();
        if rest.first() != Some(&'"') {
            return Err("write a paste as <paste \"text\">".into());
        }
        let (text, used) = quoted(&rest[1..])?;
        if used + 1 != rest.len() {
            return Err("nothing may follow the pasted text".into());
        }
        return Ok(vec![Input::Event(Event::Paste(text))]);
    }
    let mut mods = KeyModifiers::NONE;
    let mut rest = inner;
    loop {
        let (m, tail) = match rest.get(..2) {
            Some("C-") => (KeyModifiers::CONTROL, &rest[2..]),
            Some("A-") | Some("M-") => (KeyModifiers::ALT, &rest[2..]),
            Some("S-") => (KeyModifiers::SHIFT, &rest[2..]),
            _ => break,
        };
        if tail.is_empty() {
            break;
        }
        mods |= m;
        rest = tail;
    }
    let mut code = key_code(rest)?;
    if code == KeyCode::Tab && mods.contains(KeyModifiers::SHIFT) {
        code = KeyCode::BackTab;
    }
    Ok(vec![Input::Event(press(code, mods))])
}

/// Parses a script into events.
pub fn parse(src: &str) -> Result<Script, SyntaxError> {
    let mut out = Vec::new();
    for (line_no, line) in src.lines().enumerate() {
        let chars: Vec<char> = line.chars().collect();
        let mut i = 0;
        let err = |col: usize, message: String| SyntaxError {
            line: line_no + 1,
            col: col + 1,
            message,
        };
        while i < chars.len() {
            let c = chars[i];
            if c.is_whitespace() {
                i += 1;
                continue;
            }
            if c == '#' {
                break;
            }
            let start = i;
            let token_end = |from: usize| {
                (from..chars.len())
                    .find(|&j| chars[j].is_whitespace())
                    .unwrap_or(chars.len())
            };
            if c == '"' {
                let (text, used) = quoted(&chars[i + 1..]).map_err(|m| err(start, m))?;
                if text.contains('{') {
                    out.push((format!("\"{text}\""), Input::Typed(text)));
                    i += 1 + used;
                    continue;
                }
                for ch in text.chars() {
                    let ev = match ch {
                        '\n' => press(KeyCode::Enter, KeyModifiers::NONE),
                        '\t' => press(KeyCode::Tab, KeyModifiers::NONE),
                        c => press(KeyCode::Char(c), KeyModifiers::NONE),
                    };
                    out.push((ch.to_string(), Input::Event(ev)));
                }
                i += 1 + used;
                continue;
            }
            if c == '<' && chars.get(i + 1).is_some_and(|n| !n.is_whitespace()) {
                // Up to the matching '>', skipping quoted text.
                let mut j = i + 1;
                let mut in_quote = false;
                while j < chars.len() && (in_quote || chars[j] != '>') {
                    if chars[j] == '\\' && in_quote {
                        j += 1;
                    } else if chars[j] == '"' {
                        in_quote = !in_quote;
                    }
                    j += 1;
                }
                if j >= chars.len() {
                    return Err(err(start, "a '<' without its '>'".into()));
                }
                let inner: String = chars[i + 1..j].iter().collect();
                let label: String = chars[i..=j].iter().collect();
                for ev in bracketed(&inner).map_err(|m| err(start, m))? {
                    out.push((label.clone(), ev));
                }
                i = j + 1;
                continue;
            }
            let end = token_end(i);
            let token: String = chars[i..end].iter().collect();
            let code = key_code(&token).map_err(|m| err(start, m))?;
            out.push((token, Input::Event(press(code, KeyModifiers::NONE))));
            i = end;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn events(src: &str) -> Vec<Event> {
        parse(src)
            .unwrap()
            .into_iter()
            .filter_map(|(_, e)| match e {
                Input::Event(e) => Some(e),
                Input::Tick | Input::Open { .. } | Input::Typed(_) => None,
            })
            .collect()
    }

    #[test]
    fn quoted_text_with_templates_is_typed_once_the_data_are_known() {
        let s = parse("\"[0, {u}.z]\" Enter \"ab\"").unwrap();
        assert_eq!(s[0].1, Input::Typed("[0, {u}.z]".into()));
        assert_eq!(s.len(), 4, "the template, Enter, then a and b as keys");
    }

    #[test]
    fn ticks_are_frames_of_the_clock() {
        let s = parse("<tick> Space <tick 3>").unwrap();
        let ticks = s.iter().filter(|(_, i)| *i == Input::Tick).count();
        assert_eq!((s.len(), ticks), (5, 4));
        assert_eq!(s[2].0, "<tick 3>");
        assert!(parse("<tick 0>").unwrap_err().message.contains("<tick N>"));
        assert!(parse("<tick x>").is_err());
    }

    #[test]
    fn keys_text_modifiers_resizes_and_pastes() {
        let e = events(
            "j Enter \"0.5\" <C-c> <S-Tab> # a comment\n<resize 100x30> <paste \"a > b\"> < >",
        );
        assert_eq!(
            e,
            vec![
                press(KeyCode::Char('j'), KeyModifiers::NONE),
                press(KeyCode::Enter, KeyModifiers::NONE),
                press(KeyCode::Char('0'), KeyModifiers::NONE),
                press(KeyCode::Char('.'), KeyModifiers::NONE),
                press(KeyCode::Char('5'), KeyModifiers::NONE),
                press(KeyCode::Char('c'), KeyModifiers::CONTROL),
                press(KeyCode::BackTab, KeyModifiers::SHIFT),
                Event::Resize(100, 30),
                Event::Paste("a > b".into()),
                press(KeyCode::Char('<'), KeyModifiers::NONE),
                press(KeyCode::Char('>'), KeyModifiers::NONE),
            ]
        );
        assert_eq!(
            events("\"a\\\"\\n\""),
            vec![
                press(KeyCode::Char('a'), KeyModifiers::NONE),
                press(KeyCode::Char('"'), KeyModifiers::NONE),
                press(KeyCode::Enter, KeyModifiers::NONE),
            ]
        );
        assert_eq!(
            events("PGDN f3 <A-Left>"),
            vec![
                press(KeyCode::PageDown, KeyModifiers::NONE),
                press(KeyCode::F(3), KeyModifiers::NONE),
                press(KeyCode::Left, KeyModifiers::ALT),
            ]
        );
    }

    #[test]
    fn openings_name_a_lesson_and_maybe_a_step() {
        let s = parse("<open shear> <open shear/angle>").unwrap();
        let open = |l: &str, st: Option<&str>| Input::Open {
            lesson: l.into(),
            step: st.map(Into::into),
        };
        assert_eq!(s[0], ("<open shear>".into(), open("shear", None)));
        assert_eq!(s[1].1, open("shear", Some("angle")));
        // `< open` is the key '<', then "open", which is not a key name.
        assert!(parse("< open").is_err());
        for bad in ["<open >", "<open a/>", "<open /b>", "<open a b>"] {
            let e = parse(bad).unwrap_err();
            assert!(
                e.message.contains("<open LESSON/STEP>"),
                "{bad}: {}",
                e.message
            );
        }
    }

    #[test]
    fn mistakes_say_where_and_what() {
        let e = parse("j\n  Entr").unwrap_err();
        assert_eq!((e.line, e.col), (2, 3));
        assert!(e.message.contains("did you mean enter?"), "{}", e.message);
        assert!(parse("\"open").unwrap_err().message.contains("closing"));
        assert!(
            parse("<C-c")
                .unwrap_err()
                .message
                .contains("without its '>'")
        );
        assert!(parse("<resize 10>").unwrap_err().message.contains("WxH"));
        assert!(parse("<resize axb>").is_err());
    }
}
