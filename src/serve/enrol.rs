//! Enrolment inside the session: a key the roster does not know, on a server started
//! with `--enrol CODE`, is asked for the class code and then a student id, on a plain
//! line-by-line screen before the tutor opens. A right code and a free id bind the key to
//! the id in the roster (later connections with that key go straight in); a wrong code
//! ends the connection and counts as a failed sign-in for the client's address.

use crate::text::{Lang, serve};
use crossterm::event::{Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

/// The longest answer typed.
const MAX_LINE: usize = 64;

/// How many ids may be tried before the connection ends.
pub const ID_TRIES: usize = 3;

/// One answer being typed: its text, and whether it is echoed as `*`.
#[derive(Debug, Default)]
pub struct Line {
    text: String,
    hidden: bool,
}

/// What a key did to a line.
#[derive(Debug, PartialEq, Eq)]
pub enum Typed {
    /// Bytes to echo (possibly none).
    Echo(String),
    /// Enter: the answer.
    Done(String),
    /// Esc, Ctrl-C or Ctrl-D: the student gave up.
    Cancel,
}

impl Line {
    /// An empty line, echoed as typed, or as `*` when `hidden`.
    pub fn new(hidden: bool) -> Self {
        Line {
            text: String::new(),
            hidden,
        }
    }

    /// One terminal event.
    pub fn event(&mut self, event: Event) -> Typed {
        match event {
            Event::Key(k) if k.kind != KeyEventKind::Release => self.key(k),
            Event::Paste(text) => {
                let mut echo = String::new();
                for c in text.chars() {
                    if let Typed::Echo(e) = self.push(c) {
                        echo.push_str(&e);
                    }
                }
                Typed::Echo(echo)
            }
            _ => Typed::Echo(String::new()),
        }
    }

    fn key(&mut self, k: KeyEvent) -> Typed {
        let ctrl = k.modifiers.contains(KeyModifiers::CONTROL);
        match k.code {
            KeyCode::Enter => Typed::Done(std::mem::take(&mut self.text)),
            KeyCode::Esc => Typed::Cancel,
            KeyCode::Char('c' | 'd') if ctrl => Typed::Cancel,
            KeyCode::Backspace => match self.text.pop() {
                Some(_) => Typed::Echo("\x08 \x08".into()),
                None => Typed::Echo(String::new()),
            },
            KeyCode::Char(c) if !ctrl => self.push(c),
            _ => Typed::Echo(String::new()),
        }
    }

    fn push(&mut self, c: char) -> Typed {
        // Only printable ASCII: ids and codes are ASCII, and each shows as one column.
        if !(' '..='~').contains(&c) || self.text.len() >= MAX_LINE {
            return Typed::Echo(String::new());
        }
        self.text.push(c);
        Typed::Echo(if self.hidden {
            "*".into()
        } else {
            c.to_string()
        })
    }
}

/// Whether `typed` is the class code `code` (compared in time independent of where they
/// differ, so the time taken does not tell how much of a guess was right).
pub fn code_matches(typed: &str, code: &str) -> bool {
    let (a, b) = (typed.trim().as_bytes(), code.as_bytes());
    let mut diff = a.len() ^ b.len();
    for (i, x) in a.iter().enumerate() {
        diff |= usize::from(x ^ b.get(i).copied().unwrap_or(0));
    }
    diff == 0
}

/// The screen's first lines, in `lang`.
pub fn welcome(fingerprint: &str, lang: Lang) -> String {
    let text = serve::ENROL_WELCOME.fill(lang, &[("fingerprint", &fingerprint)]);
    format!("{text}\r\n\r\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(code: KeyCode) -> Event {
        Event::Key(KeyEvent::new(code, KeyModifiers::NONE))
    }

    fn typed(line: &mut Line, s: &str) -> String {
        s.chars()
            .map(|c| match line.event(key(KeyCode::Char(c))) {
                Typed::Echo(e) => e,
                other => panic!("{other:?}"),
            })
            .collect()
    }

    #[test]
    fn a_line_is_typed_edited_and_entered() {
        let mut l = Line::new(false);
        assert_eq!(typed(&mut l, "kin"), "kin");
        assert_eq!(
            l.event(key(KeyCode::Backspace)),
            Typed::Echo("\x08 \x08".into())
        );
        assert_eq!(typed(&mut l, "m"), "m");
        assert_eq!(l.event(key(KeyCode::Enter)), Typed::Done("kim".into()));
        assert_eq!(l.event(key(KeyCode::Backspace)), Typed::Echo(String::new()));
    }

    #[test]
    fn a_code_is_hidden_and_control_bytes_are_not_taken() {
        let mut l = Line::new(true);
        assert_eq!(typed(&mut l, "ab"), "**");
        assert_eq!(
            l.event(Event::Paste("c\x1b[2J".into())),
            Typed::Echo("****".into())
        );
        assert_eq!(l.event(key(KeyCode::Enter)), Typed::Done("abc[2J".into()));
        let ctrl_c = Event::Key(KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL));
        assert_eq!(l.event(ctrl_c), Typed::Cancel);
        assert_eq!(l.event(key(KeyCode::Esc)), Typed::Cancel);
        assert_eq!(typed(&mut l, &"x".repeat(100)).len(), MAX_LINE);
    }

    #[test]
    fn codes() {
        assert!(code_matches("quat-2026", "quat-2026"));
        assert!(code_matches(" quat-2026 ", "quat-2026"));
        assert!(!code_matches("quat-202", "quat-2026"));
        assert!(!code_matches("quat-20266", "quat-2026"));
        assert!(!code_matches("", "quat-2026"));
    }
}
