//! One session over an SSH channel, on a thread of its own so that the screen's blocking
//! work (saving progress under its lock) never runs on the async threads: the
//! per-student limit, then the tutor (`tutor`) or, for an instructor, the dashboard
//! (`desk`), both on the session layer's host driven by one loop (`drive`).

use std::sync::Arc;
use std::sync::mpsc::Receiver;
use std::time::Instant;

use super::channel::{Msg, Out, Start};
use super::desk;
use super::guard::guarded;
use super::hub::Event;
use super::shared::Shared;
use super::tutor;
use crate::text::{Lang, serve};

/// Starts the session's thread. The seat must be open in `shared`; the thread closes it.
pub fn spawn(shared: Arc<Shared>, start: Start, out: Out, inbox: Receiver<Msg>) {
    let number = start.number;
    let spawned = std::thread::Builder::new()
        .name(format!("session-{number}"))
        .spawn({
            let shared = shared.clone();
            move || {
                // A panic outside the tutor's own loop (which has its guard) still frees
                // the seat; the panic hook has logged it.
                let _ = guarded(|| run(&shared, start, &out, &inbox));
                shared.close_seat(number);
                shared.hub.unwatch(number);
                shared
                    .hub
                    .publish(Event::Disconnected { seat: number }, Instant::now());
            }
        });
    if let Err(e) = spawned {
        shared
            .log
            .line(format_args!("#{number}: no thread for the session: {e}"));
        shared.close_seat(number);
    }
}

/// The whole session: the per-student limit, then the tutor (or an instructor's
/// dashboard).
fn run(shared: &Shared, start: Start, out: &Out, inbox: &Receiver<Msg>) {
    let student = start.who.id.clone();
    if let Err(open) = shared.claim(start.number, &student) {
        let most = shared.settings.limits.per_student;
        shared.log.line(format_args!(
            "#{} session refused: {student} has {open} sessions open (--max-per-student {most})",
            start.number
        ));
        let args: &[(&str, &dyn std::fmt::Display)] = &[("open", &open), ("most", &most)];
        out.say(&serve::SESSIONS_OPEN.fill(Lang::of(&start.caps.lang), args));
        return out.close(1);
    }
    if start.who.instructor {
        return desk::run(shared, &start, &student, out, inbox);
    }
    tutor::run(shared, start, student, out, inbox);
}
