//! The server's log: one line per connection, sign-in, session start and end, each stamped
//! with the time in UTC. Text from clients (user names, ids typed at enrolment) is made
//! printable first, so a log line cannot carry an escape sequence.
//!
//! By default the lines go to standard error, written by a thread of their own: logging
//! only queues a line, so a slow or paused terminal (the instructor pressed Ctrl-S, or
//! scrolls back) never blocks the async threads, and with them every session. A program
//! that runs the server can give its own sink instead ([`Log::to`]).
//!
//! Hand-written rather than `tracing` with `tracing-appender`'s non-blocking writer:
//! that writer drops lines once its queue is full (or, set not to, blocks the logging
//! thread), and writes what is left only when its guard is dropped, where [`Log::flush`]
//! waits a bounded time at any moment; a program's own sink ([`Log::to`], which the
//! panic test reads) would be a `Layer` of its own; and eleven crates new to the build
//! (`tracing`, its core, attributes, subscriber, log bridge and appender,
//! `crossbeam-channel`, `sharded-slab`, `thread_local`, `nu-ansi-term`, `symlink`) would
//! be compiled in every clean CI run for one line format and one thread that this file
//! writes in forty lines.

use std::io::Write;
use std::sync::Arc;
use std::sync::mpsc::{self, Sender};
use std::time::Duration;

use crate::progress::{now, rfc3339};

/// How long [`Log::flush`] waits for the queued lines to be written.
const FLUSH_WAIT: Duration = Duration::from_secs(2);

/// What the writing thread is sent.
enum Queued {
    /// A line to write.
    Line(String),
    /// Everything before has been written: say so.
    Flushed(Sender<()>),
}

/// Where the lines go.
#[derive(Clone)]
enum Sink {
    /// The thread that writes standard error.
    Stderr(Sender<Queued>),
    /// A function given by the program running the server.
    To(Arc<dyn Fn(&str) + Send + Sync>),
}

/// The server's log (cheap to clone: every clone writes to the same place).
#[derive(Clone)]
pub struct Log {
    sink: Sink,
}

impl Log {
    /// A log on standard error, written by a thread of its own (or, when no thread can
    /// be started, written by the caller).
    pub fn stderr() -> Log {
        let (tx, rx) = mpsc::channel::<Queued>();
        let started = std::thread::Builder::new()
            .name("log".into())
            .spawn(move || {
                let mut err = std::io::stderr();
                for queued in rx {
                    match queued {
                        // Errors ignored: a closed stderr must not stop the server.
                        Queued::Line(line) => {
                            let _ = writeln!(err, "{line}");
                        }
                        Queued::Flushed(done) => {
                            let _ = err.flush();
                            let _ = done.send(());
                        }
                    }
                }
            });
        match started {
            Ok(_) => Log {
                sink: Sink::Stderr(tx),
            },
            Err(_) => Log::to(|line| {
                let _ = writeln!(std::io::stderr(), "{line}");
            }),
        }
    }

    /// A log whose lines (stamped and printable, without a line break) go to `sink`,
    /// called on the thread that logs.
    pub fn to(sink: impl Fn(&str) + Send + Sync + 'static) -> Log {
        Log {
            sink: Sink::To(Arc::new(sink)),
        }
    }

    /// Logs `what` as one line.
    pub fn line(&self, what: impl std::fmt::Display) {
        let what = what.to_string();
        let line = format!(
            "{} gimbal serve: {}",
            rfc3339(now()),
            crate::printable::line(&what)
        );
        match &self.sink {
            Sink::Stderr(tx) => {
                // The writing thread only ends with the process.
                let _ = tx.send(Queued::Line(line));
            }
            Sink::To(sink) => sink(&line),
        }
    }

    /// Waits (a little, at most) until every line logged so far is written, as before
    /// the process exits: whether they were.
    pub fn flush(&self) -> bool {
        match &self.sink {
            Sink::Stderr(tx) => {
                let (done, flushed) = mpsc::channel();
                tx.send(Queued::Flushed(done)).is_ok() && flushed.recv_timeout(FLUSH_WAIT).is_ok()
            }
            Sink::To(_) => true,
        }
    }
}

/// The longest client-supplied string a log line keeps (a user name, a command, an id).
pub const MAX_CLIENT: usize = 64;

/// `text` from a client as the log shows it: printable, and cut to [`MAX_CLIENT`]
/// characters (marked with `…`).
pub fn client(text: &str) -> String {
    let cut: String = text.chars().take(MAX_CLIENT).collect();
    let more = if text.chars().nth(MAX_CLIENT).is_some() {
        "…"
    } else {
        ""
    };
    format!("{}{more}", crate::printable::line(&cut))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn client_strings_are_cut_and_escaped() {
        assert_eq!(client("kim"), "kim");
        let long = client(&"x".repeat(3000));
        assert_eq!(long.chars().count(), MAX_CLIENT + 1);
        assert!(long.ends_with('…'));
        assert!(!client("a\x1b[2Jb\n").contains('\x1b'));
    }
    use std::sync::Mutex;

    #[test]
    fn a_line_is_stamped_printable_and_goes_to_the_sink() {
        let seen = Arc::new(Mutex::new(Vec::<String>::new()));
        let sink = seen.clone();
        let log = Log::to(move |line| sink.lock().unwrap().push(line.to_string()));
        log.clone()
            .line(format_args!("#1 signed in: {}", "kim\x1b[2J"));
        let seen = seen.lock().unwrap();
        assert_eq!(seen.len(), 1);
        assert!(
            seen[0].ends_with(" gimbal serve: #1 signed in: kim?[2J"),
            "{seen:?}"
        );
        assert!(!seen[0].contains('\x1b'));
    }

    #[test]
    fn the_stderr_log_is_written_by_its_thread() {
        let log = Log::stderr();
        log.line("a test line of the log");
        assert!(
            log.flush(),
            "the writing thread wrote the line and answered"
        );
    }
}
