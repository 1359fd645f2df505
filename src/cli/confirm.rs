//! Asking the person at the terminal a yes/no question before a command destroys
//! something (`gimbal reset` of all progress).

use std::io::{self, BufRead, IsTerminal, Write};

use crate::printable;

/// What the person at the terminal said.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Answer {
    /// `y` or `yes` (any case).
    Yes,
    /// Anything else, an empty line, or the end of input.
    No,
    /// Standard input is not a terminal: there is no one to ask.
    NoTerminal,
}

/// Asks `question` (printed on stderr, without a newline) and reads one line of the
/// answer from standard input, when that is a terminal.
pub fn ask(question: &str) -> Answer {
    let stdin = io::stdin();
    if !stdin.is_terminal() {
        return Answer::NoTerminal;
    }
    {
        let mut err = io::stderr().lock();
        let _ = write!(err, "{} ", printable::line(question));
        let _ = err.flush();
    }
    let mut line = String::new();
    match stdin.lock().read_line(&mut line) {
        Ok(_) => parse(&line),
        Err(_) => Answer::No,
    }
}

/// `Yes` for `y` or `yes` in any case, around spaces; `No` for anything else.
fn parse(line: &str) -> Answer {
    match line.trim().to_lowercase().as_str() {
        "y" | "yes" => Answer::Yes,
        _ => Answer::No,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_y_or_yes_is_yes() {
        for yes in ["y\n", "Y", " yes \n", "YES"] {
            assert_eq!(parse(yes), Answer::Yes, "{yes:?}");
        }
        for no in ["", "\n", "n", "no", "yep", "y y", "ja"] {
            assert_eq!(parse(no), Answer::No, "{no:?}");
        }
    }
}
