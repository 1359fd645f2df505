//! The server's log: one line on standard error per connection, sign-in, session start
//! and end, each stamped with the time in UTC. Text from clients (user names, ids typed
//! at enrolment) is made printable first, so a log line cannot carry an escape sequence.

use std::io::Write;

use crate::progress::{now, rfc3339};

/// Writes `what` as one log line (errors ignored: a closed stderr must not stop the
/// server).
pub fn line(what: impl std::fmt::Display) {
    let what = what.to_string();
    let text = crate::printable::line(&what);
    let _ = writeln!(std::io::stderr(), "{} gimbal serve: {text}", rfc3339(now()));
}
