//! The seat's loop, one for every screen the server hosts (the tutor, the dashboard): it
//! blocks on the session's inbox and wakes when the session asks (its frame clock, an
//! escape sequence waiting), when its window changed (paced), when the idle timeout comes
//! (for a screen that has one, warned before) and when its [`Role`] asks.

use std::io;
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

use crossterm::event::Event as CtEvent;

use super::channel::{Msg, Out};
use super::shared::Shared;
use super::window::{Pacer, Window};
use crate::session::Screen;
use crate::session::host::Session;
use crate::session::keysyntax::Input;
use crate::text::serve;

/// How long before the idle timeout the student is warned.
const IDLE_WARNING: Duration = Duration::from_secs(60);

/// Why a session ended.
#[derive(Debug, PartialEq, Eq)]
pub(super) enum End {
    Quit,
    Gone,
    Idle,
    Stopping,
    Bug,
}

/// What the loop does differently for the screen it hosts.
pub(super) trait Role {
    /// The screen.
    type Screen: Screen;
    /// Whether the idle timeout ends the session (an instructor watches without typing).
    const IDLE: bool;
    /// Gives the session the bytes the client typed at `now`.
    fn typed(
        &mut self,
        session: &mut Session<Self::Screen, Vec<u8>>,
        bytes: &[u8],
        now: Instant,
    ) -> io::Result<()>;
    /// When it wants the loop to wake, beside the session's own deadline.
    fn due(&self, session: &Session<Self::Screen, Vec<u8>>, now: Instant) -> Option<Instant>;
    /// The lab changed (see `hub`).
    fn board(&mut self, session: &mut Session<Self::Screen, Vec<u8>>);
    /// The client typed faster than the input rate, and some of it was dropped.
    fn dropped(&mut self, session: &mut Session<Self::Screen, Vec<u8>>);
    /// The loop woke by the time at `now`.
    fn woke(&mut self, session: &mut Session<Self::Screen, Vec<u8>>, now: Instant);
    /// After each step of the loop, once the screen is drawn.
    fn after(&mut self, session: &mut Session<Self::Screen, Vec<u8>>);
}

/// How long a frame lasts: the explorer's, at the server's frames per second.
fn frame(shared: &Shared) -> Duration {
    Duration::from_secs(1) / shared.settings.fps.max(1)
}

/// The session's loop until it ends.
pub(super) fn drive<R: Role>(
    session: &mut Session<R::Screen, Vec<u8>>,
    role: &mut R,
    shared: &Shared,
    window: &Window,
    out: &Out,
    inbox: &Receiver<Msg>,
) -> End {
    let idle = shared.settings.limits.idle;
    if session.start().is_err() || !out.send(std::mem::take(session.writer_mut())) {
        return End::Gone;
    }
    role.after(session);
    let mut last_key = Instant::now();
    let mut warned = false;
    let mut pacer = Pacer::new(frame(shared));
    loop {
        if session.quit() {
            return End::Quit;
        }
        let now = Instant::now();
        if pacer.ready(now) {
            let (w, h) = window.take();
            if session.feed(Input::Event(CtEvent::Resize(w, h))).is_err()
                || session.draw().is_err()
                || !out.send(std::mem::take(session.writer_mut()))
            {
                return End::Gone;
            }
        }
        let idle_end = last_key + idle;
        let warn_at = idle_end
            .checked_sub(IDLE_WARNING.min(idle / 2))
            .unwrap_or(now);
        let idle_due = R::IDLE.then_some(if warned { idle_end } else { warn_at });
        let due = [
            session.deadline(now),
            pacer.due(),
            idle_due,
            role.due(session, now),
        ]
        .into_iter()
        .flatten()
        .min();
        let msg = match due {
            Some(due) => inbox.recv_timeout(due.saturating_duration_since(now)),
            None => inbox.recv().map_err(|_| RecvTimeoutError::Disconnected),
        };
        let step = match msg {
            Ok(Msg::Bytes(b)) => {
                last_key = Instant::now();
                warned = false;
                role.typed(session, &b, last_key)
            }
            Ok(Msg::Resize) => {
                pacer.want();
                Ok(())
            }
            Ok(Msg::Board) => {
                role.board(session);
                Ok(())
            }
            Ok(Msg::Dropped) => {
                role.dropped(session);
                Ok(())
            }
            Ok(Msg::Stop) => return End::Stopping,
            Ok(Msg::Gone) | Err(RecvTimeoutError::Disconnected) => return End::Gone,
            Err(RecvTimeoutError::Timeout) => {
                let now = Instant::now();
                if R::IDLE && now >= idle_end {
                    return End::Idle;
                }
                if R::IDLE && now >= warn_at && !warned {
                    warned = true;
                    let left = idle_end.saturating_duration_since(now).as_secs();
                    let warning =
                        serve::IDLE_WARNING.fill(session.screen().lang(), &[("left", &left)]);
                    session.notify(warning, true);
                }
                let woke = session.wake(now);
                role.woke(session, now);
                woke
            }
        };
        if step.is_err() || session.draw().is_err() {
            return End::Gone;
        }
        role.after(session);
        if !out.send(std::mem::take(session.writer_mut())) {
            return End::Gone;
        }
    }
}
