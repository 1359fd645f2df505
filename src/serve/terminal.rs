//! The student's terminal as the SSH client described it: the pty request's `TERM` and
//! size, the window changes, and the environment variables it sent (`SendEnv`). From
//! these the same rules as the local tutor's decide how to draw (`Caps::from_vars`), with
//! one difference: a client that sends no locale at all (many do not) is taken to be
//! UTF-8, as every current terminal is; one that sends a non-UTF-8 `LANG` draws in ASCII.

use crate::session::caps::{Caps, DUMB, is_dumb, refusal};
use crate::session::runtime::SIZE_LIMIT;

/// The environment variables a client may set (the others are refused).
pub const ACCEPTED_ENV: [&str; 5] = ["LANG", "LC_ALL", "LC_CTYPE", "NO_COLOR", "COLORFGBG"];

/// The longest `TERM` kept.
pub const MAX_TERM: usize = 64;

/// The longest value kept of an accepted variable.
const MAX_VALUE: usize = 128;

/// The terminal a client asked for.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Terminal {
    /// `TERM` from the pty request (`None` before one).
    pub term: Option<String>,
    /// Columns and rows.
    pub size: (u16, u16),
    /// The accepted variables the client sent, in order (a later one wins).
    pub env: Vec<(String, String)>,
}

/// A size from the client's numbers: 0 (unknown) is the classic 80x24, and the rest is
/// kept within the local tutor's limit.
pub fn size(cols: u32, rows: u32) -> (u16, u16) {
    let fit = |n: u32, unknown: u16| match n {
        0 => unknown,
        n => u16::try_from(n.min(u32::from(SIZE_LIMIT))).unwrap_or(SIZE_LIMIT),
    };
    (fit(cols, 80), fit(rows, 24))
}

impl Terminal {
    /// Keeps `name=value` when it is one of [`ACCEPTED_ENV`]; false when it is not.
    pub fn set_env(&mut self, name: &str, value: &str) -> bool {
        if !ACCEPTED_ENV.contains(&name) {
            return false;
        }
        let value: String = value.chars().take(MAX_VALUE).collect();
        self.env.push((name.to_string(), value));
        true
    }

    /// A variable as the client set it, `TERM` from the pty request.
    fn var(&self, name: &str) -> Option<String> {
        if name == "TERM" {
            return self.term.clone();
        }
        self.env
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.clone())
    }

    /// How to draw on this terminal, or the line that refuses it (no pty, `TERM=dumb`).
    pub fn caps(&self) -> Result<Caps, String> {
        let Some(term) = &self.term else {
            return Err(refusal(
                "no terminal was asked for: connect with ssh -t, or run: ssh HOST progress",
            ));
        };
        if is_dumb(Some(term)) {
            return Err(refusal(DUMB));
        }
        let no_locale = ["LC_ALL", "LC_CTYPE", "LANG"]
            .iter()
            .all(|n| self.var(n).is_none_or(|v| v.is_empty()));
        Ok(Caps::from_vars(
            false,
            |n| match n {
                "LANG" if no_locale => Some("C.UTF-8".to_string()),
                _ => self.var(n),
            },
            None,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn terminal(term: &str, env: &[(&str, &str)]) -> Terminal {
        let mut t = Terminal {
            term: Some(term.into()),
            size: (80, 24),
            env: Vec::new(),
        };
        for (n, v) in env {
            t.set_env(n, v);
        }
        t
    }

    #[test]
    fn the_locale_and_term_decide_the_glyphs() {
        assert!(terminal("xterm-256color", &[]).caps().unwrap().unicode);
        let latin1 = terminal("xterm", &[("LANG", "de_DE.ISO-8859-1")]);
        assert!(!latin1.caps().unwrap().unicode);
        assert!(!terminal("vt100", &[]).caps().unwrap().unicode);
        assert!(
            !terminal("linux", &[("LANG", "en_US.UTF-8")])
                .caps()
                .unwrap()
                .unicode
        );
        let korean = terminal("xterm", &[("LANG", "ko_KR.UTF-8")])
            .caps()
            .unwrap();
        assert_eq!(korean.lang, "ko");
        assert!(
            !terminal("xterm", &[("NO_COLOR", "1")])
                .caps()
                .unwrap()
                .colors
        );
    }

    #[test]
    fn dumb_and_missing_terminals_are_refused_with_the_local_line() {
        let dumb = terminal("dumb", &[]).caps().unwrap_err();
        assert_eq!(dumb, refusal(DUMB));
        assert!(Terminal::default().caps().unwrap_err().contains("ssh -t"));
    }

    #[test]
    fn only_the_drawing_variables_are_taken() {
        let mut t = Terminal::default();
        assert!(!t.set_env("LD_PRELOAD", "/tmp/x.so"));
        assert!(t.set_env("LANG", &"x".repeat(1000)));
        assert_eq!(t.env.len(), 1);
        assert_eq!(t.env[0].1.len(), MAX_VALUE);
    }

    #[test]
    fn sizes() {
        assert_eq!(size(0, 0), (80, 24));
        assert_eq!(size(120, 40), (120, 40));
        assert_eq!(size(u32::MAX, 50), (SIZE_LIMIT, 50));
    }
}
