//! What a program that runs the server may put in place of the defaults: where the log
//! goes, and how a student's session takes the bytes their client typed. `gimbal serve`
//! ([`super::run`]) takes the defaults; the tests run a server of their own with a log
//! they read and a session that fails on purpose, to show that one session's panic
//! stops no other.

use std::io;
use std::sync::Arc;
use std::time::Instant;

use super::log::Log;
use crate::session::host::Session;
use crate::tui::app::App;

/// How a student's session takes the bytes their client typed, at the time they came: by
/// default the tutor's own [`Session::bytes`]. It runs on the session's thread, inside
/// the session's panic guard.
#[derive(Clone)]
pub struct Typing(Arc<TypingFn>);

/// The function of a [`Typing`].
type TypingFn = dyn Fn(&mut Session<App, Vec<u8>>, &[u8], Instant) -> io::Result<()> + Send + Sync;

impl Typing {
    /// Typing through `take`, which gets the session, the bytes and when they came.
    pub fn new(
        take: impl Fn(&mut Session<App, Vec<u8>>, &[u8], Instant) -> io::Result<()>
        + Send
        + Sync
        + 'static,
    ) -> Typing {
        Typing(Arc::new(take))
    }

    /// Gives `session` the `bytes` that came at `now`.
    pub fn take(
        &self,
        session: &mut Session<App, Vec<u8>>,
        bytes: &[u8],
        now: Instant,
    ) -> io::Result<()> {
        (self.0)(session, bytes, now)
    }
}

impl Default for Typing {
    /// The tutor's own.
    fn default() -> Self {
        Typing::new(|session, bytes, now| session.bytes(bytes, now))
    }
}

/// The log and the typing of a server.
#[derive(Clone)]
pub struct Hooks {
    /// Where the log goes.
    pub log: Log,
    /// How sessions take what students type.
    pub typing: Typing,
}

impl Default for Hooks {
    /// The log on standard error, the tutor's own typing.
    fn default() -> Self {
        Hooks {
            log: Log::stderr(),
            typing: Typing::default(),
        }
    }
}
