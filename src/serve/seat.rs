//! One student's session over an SSH channel: the third adapter of `tui::session`
//! (beside the local terminal and `replay`). It runs on a thread of its own, so that the
//! tutor's blocking work (saving progress under its lock) never runs on the async
//! threads: the connection's handler sends it what the client sent (`Msg`), and it sends
//! the screen back through the channel's handle. It blocks on its inbox and wakes by
//! itself only when the session asks (the explorer playing, an escape sequence waiting)
//! or the idle timeout comes, so an idle session costs no CPU.
//!
//! The session ends when the student quits, the channel closes or the connection drops
//! (keep-alives unanswered), the idle timeout passes (warned a minute before), the
//! server stops, or the session panics; in every case progress is saved and the student
//! is told why, in one line after the tutor's screen is gone.

use std::net::SocketAddr;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

use crossterm::event::Event as CtEvent;
use russh::ChannelId;
use russh::server::Handle;

use super::desk;
use super::guard::guarded;
use super::hub::{Event, Hub, Place, Try};
use super::roster::Student;
use super::shared::Shared;
use super::terminal::Terminal;
use super::window::{Pacer, Window};
use crate::check::diagnose::Diagnosis;
use crate::text::{Lang, Said, serve};
use crate::tui::app::Config;
use crate::tui::app::Graded;
use crate::tui::assemble;
use crate::tui::caps::Caps;
use crate::tui::course::Course;
use crate::tui::keysyntax::Input;
use crate::tui::session::Session;

/// What the connection tells its session.
#[derive(Debug)]
pub enum Msg {
    /// Bytes the client typed (within the input rate).
    Bytes(Vec<u8>),
    /// The client's window changed (the size is in the session's [`Window`]).
    Resize,
    /// The channel or the connection is gone.
    Gone,
    /// The server is stopping.
    Stop,
    /// The lab changed (for a dashboard; see `hub`).
    Board,
    /// The client typed faster than the input rate, and some of it was dropped.
    Dropped,
}

/// How long one piece of output may wait for the client to take it; a client that
/// takes nothing for this long is gone.
const SEND_WAIT: Duration = Duration::from_secs(20);

/// How long before the idle timeout the student is warned.
const IDLE_WARNING: Duration = Duration::from_secs(60);

/// The channel's sending side, used from the session's thread.
pub struct Out {
    pub handle: Handle,
    pub channel: ChannelId,
    pub runtime: tokio::runtime::Handle,
}

impl Out {
    /// Sends `bytes`; false when the client is gone (or took nothing for `SEND_WAIT`).
    pub fn send(&self, bytes: Vec<u8>) -> bool {
        if bytes.is_empty() {
            return true;
        }
        let (handle, channel) = (&self.handle, self.channel);
        // The timer is made inside the runtime's context (in the block), not before it.
        let sent = self.runtime.block_on(async move {
            tokio::time::timeout(SEND_WAIT, handle.data(channel, bytes)).await
        });
        matches!(sent, Ok(Ok(())))
    }

    /// Sends a line of text (its line breaks as a terminal in raw mode needs them).
    pub fn say(&self, text: &str) -> bool {
        self.send(format!("{}\r\n", text.replace('\n', "\r\n")).into_bytes())
    }

    /// Ends the channel with the exit status `status`.
    pub fn close(&self, status: u32) {
        let (handle, channel) = (&self.handle, self.channel);
        self.runtime.block_on(async {
            let _ = tokio::time::timeout(SEND_WAIT, async {
                let _ = handle.exit_status_request(channel, status).await;
                let _ = handle.eof(channel).await;
                let _ = handle.close(channel).await;
            })
            .await;
        });
    }
}

/// What a session needs to start.
pub struct Start {
    /// The connection's number (the seat's, in `Shared`).
    pub number: u64,
    /// Who signed in.
    pub who: Student,
    /// The client's window size, as it changes.
    pub window: Arc<Window>,
    /// Whether the student enrolled on this connection (the tutor says so).
    pub enrolled: bool,
    /// The client's terminal.
    pub terminal: Terminal,
    /// The drawing rules for it.
    pub caps: Caps,
    /// The client's address.
    pub peer: SocketAddr,
}

/// Why a session ended.
#[derive(Debug, PartialEq, Eq)]
enum End {
    Quit,
    Gone,
    Idle,
    Stopping,
    Bug,
}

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
    let config = Config {
        student: student.clone(),
        secret: shared.secret.clone(),
        require_prereqs: shared.settings.require_prereqs,
        ..assemble::config(&start.caps, shared.settings.fps)
    };
    let path = shared.data.progress(&student);
    let app = match assemble::open_with(
        shared.courses.clone(),
        shared.load_errors.clone(),
        path,
        config,
        Some(&student),
    ) {
        Ok(mut app) => {
            // The language the student last chose on the map wins over the client's locale.
            app.use_saved_language();
            // The file names its student: the id, and the roster's name where it has one.
            if let Some(name) = &start.who.name {
                app.store.set_name(name);
            }
            app
        }
        Err(e) => {
            shared.log.line(format_args!(
                "#{} {student}: progress not opened: {e}",
                start.number
            ));
            out.say(serve::PROGRESS_UNOPENED.get(Lang::of(&start.caps.lang)));
            return out.close(1);
        }
    };
    let began = Instant::now();
    let (cols, rows) = start.terminal.size;
    shared.log.line(format_args!(
        "#{} session start: {student} from {} ({cols}x{rows}, TERM={}, {})",
        start.number,
        start.peer,
        start.terminal.term.as_deref().unwrap_or("?"),
        if start.caps.unicode {
            "unicode"
        } else {
            "ascii"
        },
    ));
    let mut session = match Session::new(app, Vec::new(), start.terminal.size) {
        Ok(s) => s,
        Err(e) => {
            shared
                .log
                .line(format_args!("#{}: no session: {e}", start.number));
            return out.close(1);
        }
    };
    if start.enrolled {
        let enrolled = serve::ENROLLED.fill(session.app().lang(), &[("id", &student)]);
        session.notify(enrolled, false);
    }
    let name = start.who.name.clone();
    shared.hub.publish(
        Event::Connected {
            seat: start.number,
            id: student.clone(),
            name,
            peer: start.peer,
            at: began,
        },
        Instant::now(),
    );
    let limits = &shared.settings.limits;
    let report = Report {
        hub: &shared.hub,
        seat: start.number,
    };
    let end = match guarded(|| drive(&mut session, shared, &start.window, out, inbox, &report)) {
        Ok(end) => end,
        Err(panic) => {
            shared.log.line(format_args!(
                "#{} {student}: the session panicked: {panic}",
                start.number
            ));
            End::Bug
        }
    };
    // The last save, and the terminal given back (also after a panic: the store saves
    // what it recorded, whatever the screen's state).
    let stopped = guarded(|| session.stop());
    let saved = stopped.is_ok() && session.app().store.is_saved();
    let bytes = std::mem::take(session.writer_mut());
    if end != End::Gone && out.send(bytes) {
        out.say(&farewell(
            &end,
            limits.idle,
            saved,
            session.journal().is_some(),
            session.app().lang(),
        ));
    }
    shared.log.line(format_args!(
        "#{} session end: {student} from {} after {}s ({end:?}{})",
        start.number,
        start.peer,
        began.elapsed().as_secs(),
        if saved {
            ", progress saved"
        } else {
            ", progress NOT saved"
        }
    ));
    out.close(if end == End::Bug { 1 } else { 0 });
}

/// What a student session tells the hub, after each step of its loop.
pub(super) struct Report<'a> {
    /// The hub.
    pub(super) hub: &'a Hub,
    /// The session's seat.
    pub(super) seat: u64,
}

impl Report<'_> {
    /// Where the student is now, when it changed since `last`; the attempts graded.
    pub(super) fn tell(&self, session: &mut Session<Vec<u8>>, last: &mut Option<Option<Place>>) {
        let now = Instant::now();
        let place = session.app().lesson().map(|v| Place {
            course: v.course,
            step: v.step,
        });
        if *last != Some(place) {
            *last = Some(place);
            self.hub.publish(
                Event::Opened {
                    seat: self.seat,
                    place,
                },
                now,
            );
        }
        for g in session.take_graded() {
            let exercise = session
                .app()
                .courses
                .get(g.course)
                .map_or(String::new(), |c| c.lesson.id.clone());
            let said = said_of(session.app().courses.get(g.course), &g);
            let attempt = Try {
                exercise: format!("{exercise}/{}", g.exercise),
                place: Place {
                    course: g.course,
                    step: g.step,
                },
                correct: g.attempt.verdict == "correct",
                typed: g.attempt.typed,
                said,
                at: now,
            };
            self.hub.publish(
                Event::Graded {
                    seat: self.seat,
                    attempt,
                },
                now,
            );
        }
    }
}

/// The most words of a feedback rule's message the dashboard shows.
const RULE_WORDS: usize = 10;

/// What the tutor said of graded attempt `g` (of a step of `course`), in words: the
/// built-in diagnosis's text from the catalogue, or the first words of the lesson's
/// feedback rule's message; never a bare code.
fn said_of(course: Option<&Course>, g: &Graded) -> Option<Said> {
    if let Some(code) = &g.attempt.diagnosis {
        return Some(match Diagnosis::from_code(code) {
            Some(d) => Said::from_fn(|lang| d.message().get(lang).to_string()),
            None => Said::same(code.replace('_', " ")),
        });
    }
    let rule = usize::try_from(g.attempt.rule?).ok()?.checked_sub(1)?;
    let exercise = course?
        .lesson
        .steps
        .get(g.step)?
        .exercise
        .as_ref()
        .filter(|e| e.id == g.exercise)?;
    let rule = exercise.feedback.get(rule)?;
    if let Some(id) = &rule.id {
        return Some(Said::same(id.clone()));
    }
    Some(Said::from_fn(|lang| {
        crate::lesson::schema::first_words(rule.message.get(lang.code()), RULE_WORDS)
    }))
}

/// The tutor's loop until it ends.
/// How long a frame lasts: the explorer's, at the server's frames per second.
pub(super) fn frame(shared: &Shared) -> Duration {
    Duration::from_secs(1) / shared.settings.fps.max(1)
}

fn drive(
    session: &mut Session<Vec<u8>>,
    shared: &Shared,
    window: &Window,
    out: &Out,
    inbox: &Receiver<Msg>,
    report: &Report<'_>,
) -> End {
    let idle = shared.settings.limits.idle;
    if session.start().is_err() || !out.send(std::mem::take(session.writer_mut())) {
        return End::Gone;
    }
    let mut place = None;
    report.tell(session, &mut place);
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
        let idle_due = if warned { idle_end } else { warn_at };
        let due = [session.deadline(now), pacer.due(), Some(idle_due)]
            .into_iter()
            .flatten()
            .min()
            .unwrap_or(idle_due);
        let step = match inbox.recv_timeout(due.saturating_duration_since(now)) {
            Ok(Msg::Bytes(b)) => {
                last_key = Instant::now();
                warned = false;
                shared.typing.take(session, &b, last_key)
            }
            Ok(Msg::Resize) => {
                pacer.want();
                Ok(())
            }
            Ok(Msg::Board) => Ok(()),
            Ok(Msg::Dropped) => {
                let too_fast = serve::TOO_FAST.get(session.app().lang());
                if session.app().notice.as_ref().map(|n| n.text.as_str()) != Some(too_fast) {
                    session.notify(too_fast.into(), true);
                }
                Ok(())
            }
            Ok(Msg::Stop) => return End::Stopping,
            Ok(Msg::Gone) | Err(RecvTimeoutError::Disconnected) => return End::Gone,
            Err(RecvTimeoutError::Timeout) => {
                let now = Instant::now();
                if now >= idle_end {
                    return End::Idle;
                }
                if now >= warn_at && !warned {
                    warned = true;
                    let left = idle_end.saturating_duration_since(now).as_secs();
                    let warning =
                        serve::IDLE_WARNING.fill(session.app().lang(), &[("left", &left)]);
                    session.notify(warning, true);
                }
                session.wake(now)
            }
        };
        if step.is_err() || session.draw().is_err() {
            return End::Gone;
        }
        report.tell(session, &mut place);
        if !out.send(std::mem::take(session.writer_mut())) {
            return End::Gone;
        }
    }
}

/// The line the student reads after the tutor's screen is gone.
fn farewell(end: &End, idle: Duration, saved: bool, journal: bool, lang: Lang) -> String {
    let progress = match (saved, journal) {
        (_, true) => serve::KEPT,
        (true, false) => serve::SAVED,
        (false, false) => serve::NOT_SAVED,
    }
    .get(lang);
    let minutes = idle.as_secs().div_ceil(60);
    let args: &[(&str, &dyn std::fmt::Display)] = &[("progress", &progress), ("minutes", &minutes)];
    match end {
        End::Quit | End::Gone => serve::BYE,
        End::Idle => serve::BYE_IDLE,
        End::Stopping => serve::BYE_STOPPING,
        End::Bug => serve::BYE_BUG,
    }
    .fill(lang, args)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn farewells_say_why_and_whether_progress_is_saved() {
        let idle = Duration::from_secs(1800);
        assert!(farewell(&End::Idle, idle, true, false, Lang::En).contains("30 minutes"));
        assert!(
            farewell(&End::Stopping, idle, true, false, Lang::En)
                .contains("stopping; your progress is saved")
        );
        assert!(farewell(&End::Bug, idle, true, false, Lang::En).contains("bug"));
        assert!(farewell(&End::Quit, idle, false, false, Lang::En).contains("could not be saved"));
        assert!(farewell(&End::Quit, idle, true, true, Lang::En).contains("next session"));
        // In Korean, as the session's language is.
        let idle_ko = farewell(&End::Idle, idle, true, false, Lang::Ko);
        assert!(idle_ko.contains("30분") && idle_ko.contains("진도는 저장되었습니다"));
        assert!(farewell(&End::Bug, idle, false, false, Lang::Ko).contains("저장하지 못했습니다"));
    }
}
