//! Writing to stdout without panicking when the reader has gone (`gimbal test | head`):
//! output that cannot be delivered is dropped, and the exit code still tells the outcome.

use std::fmt::Display;
use std::io::Write;

/// Print `s` and a newline to stdout; a closed pipe is not an error.
pub fn say(s: impl Display) {
    let _ = writeln!(std::io::stdout().lock(), "{s}");
}

/// Print `s` to stdout as it is; a closed pipe is not an error.
pub fn put(s: impl Display) {
    let _ = write!(std::io::stdout().lock(), "{s}");
}
