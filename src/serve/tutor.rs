//! One student's session over an SSH channel: the tutor on the session layer's host (the
//! third adapter beside the local terminal and `replay`), driven by the seat's loop
//! (`drive`). The connection's handler sends it what the client sent (`Msg`), and it sends
//! the screen back through the channel's handle. It blocks on its inbox and wakes by
//! itself only when the session asks (the explorer playing, an escape sequence waiting)
//! or the idle timeout comes, so an idle session costs no CPU.
//!
//! The session ends when the student quits, the channel closes or the connection drops
//! (keep-alives unanswered), the idle timeout passes (warned a minute before), the
//! server stops, or the session panics; in every case progress is saved and the student
//! is told why, in one line after the tutor's screen is gone.

use std::io;
use std::sync::mpsc::Receiver;
use std::time::{Duration, Instant};

use super::channel::{Msg, Out, Start};
use super::drive::{End, Role, drive};
use super::guard::guarded;
use super::hooks::Typing;
use super::hub::{Event, Hub};
use super::shared::Shared;
use crate::check::Status;
use crate::check::diagnose::Diagnosis;
use crate::lab::{Graded, Place, Try};
use crate::lesson::course::Course;
use crate::session::host::Session;
use crate::text::{Lang, Said, serve};
use crate::tui::app::{App, Config};
use crate::tui::assemble;

/// The tutor of `student`, until it ends.
pub(super) fn run(
    shared: &Shared,
    start: Start,
    student: String,
    out: &Out,
    inbox: &Receiver<Msg>,
) {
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
        let enrolled = serve::ENROLLED.fill(session.screen().lang(), &[("id", &student)]);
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
    let mut role = Tutor {
        typing: &shared.typing,
        report: Report {
            hub: &shared.hub,
            seat: start.number,
        },
        place: None,
    };
    let end = match guarded(|| drive(&mut session, &mut role, shared, &start.window, out, inbox)) {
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
    let saved = stopped.is_ok() && session.screen().store.is_saved();
    let bytes = std::mem::take(session.writer_mut());
    if end != End::Gone && out.send(bytes) {
        out.say(&farewell(
            &end,
            limits.idle,
            saved,
            session.journal().is_some(),
            session.screen().lang(),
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
    pub(super) fn tell(
        &self,
        session: &mut Session<App, Vec<u8>>,
        last: &mut Option<Option<Place>>,
    ) {
        let now = Instant::now();
        let place = session.screen().lesson().map(|v| Place {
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
        for g in session.screen_mut().take_graded() {
            let exercise = session
                .screen()
                .courses
                .get(g.course)
                .map_or(String::new(), |c| c.lesson.id.clone());
            let said = said_of(session.screen().courses.get(g.course), &g);
            let attempt = Try {
                exercise: format!("{exercise}/{}", g.exercise),
                place: Place {
                    course: g.course,
                    step: g.step,
                },
                correct: g.attempt.verdict == Status::Correct,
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

/// The tutor in a seat: what the student types goes through the server's typing hook,
/// where the student is and what they answered goes to the hub after each step.
struct Tutor<'a> {
    typing: &'a Typing,
    report: Report<'a>,
    /// Where the student was when last reported.
    place: Option<Option<Place>>,
}

impl Role for Tutor<'_> {
    type Screen = App;
    const IDLE: bool = true;

    fn typed(
        &mut self,
        session: &mut Session<App, Vec<u8>>,
        bytes: &[u8],
        now: Instant,
    ) -> io::Result<()> {
        self.typing.take(session, bytes, now)
    }

    fn due(&self, _: &Session<App, Vec<u8>>, _: Instant) -> Option<Instant> {
        None
    }

    fn board(&mut self, _: &mut Session<App, Vec<u8>>) {}

    fn dropped(&mut self, session: &mut Session<App, Vec<u8>>) {
        let too_fast = serve::TOO_FAST.get(session.screen().lang());
        if session.screen().notice_text() != Some(too_fast) {
            session.notify(too_fast.into(), true);
        }
    }

    fn woke(&mut self, _: &mut Session<App, Vec<u8>>, _: Instant) {}

    fn after(&mut self, session: &mut Session<App, Vec<u8>>) {
        self.report.tell(session, &mut self.place);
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
