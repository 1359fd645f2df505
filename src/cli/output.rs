//! Everything the command line prints goes through here, so that two rules hold for all
//! of it:
//! - text from lesson files, progress files or arguments cannot reach the terminal as an
//!   escape sequence: every character that does not show as itself is printed as `?`
//!   ([`printable::lines`], the rule expression errors use too);
//! - a reader that has gone (`gimbal test | head`, a closed stderr) is not an error:
//!   output that cannot be delivered is dropped, and the exit code still tells the
//!   outcome (never a panic, never exit 101).

use std::fmt::Display;
use std::io::Write;

use crate::printable;

/// Print `s` and a newline to stdout.
pub fn say(s: impl Display) {
    let _ = writeln!(
        std::io::stdout().lock(),
        "{}",
        printable::lines(&s.to_string())
    );
}

/// Print `s` to stdout as it is (but for characters that do not show as themselves).
pub fn put(s: impl Display) {
    let _ = write!(
        std::io::stdout().lock(),
        "{}",
        printable::lines(&s.to_string())
    );
}

/// Print `s` and a newline to stderr.
pub fn warn(s: impl Display) {
    let _ = writeln!(
        std::io::stderr().lock(),
        "{}",
        printable::lines(&s.to_string())
    );
}
