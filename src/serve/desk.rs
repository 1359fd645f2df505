//! The instructor's session: the live dashboard (`tui::desk`) instead of the tutor, for
//! a key the roster marks `instructor = true`, on the same host and loop (`drive`) as the
//! tutor's. It wakes when the hub says the lab changed, when a stuck mark runs out, when
//! the durations shown move on, or when an escape sequence is waiting. It has no idle
//! timeout (an instructor watches without typing); keep-alives end it when the
//! connection is gone.

use std::io;
use std::sync::atomic::AtomicBool;
use std::sync::mpsc::Receiver;
use std::time::{Duration, Instant};

use super::channel::{Msg, Out, Start};
use super::drive::{Role, drive};
use super::hub::Hub;
use super::shared::Shared;
use crate::session::Screen;
use crate::session::host::Session;
use crate::tui::desk::Desk;

/// How often the durations shown are brought up to date with no event.
const TICK: Duration = Duration::from_secs(30);

/// The dashboard in a seat: the hub's board, read again when it changed.
struct Watch<'a> {
    hub: &'a Hub,
    /// Whether a wake-up from the hub waits in the inbox.
    waiting: &'a AtomicBool,
}

impl Role for Watch<'_> {
    type Screen = Desk;
    const IDLE: bool = false;

    fn typed(
        &mut self,
        session: &mut Session<Desk, Vec<u8>>,
        bytes: &[u8],
        now: Instant,
    ) -> io::Result<()> {
        session.bytes(bytes, now)?;
        session.change(|desk| desk.at(now));
        Ok(())
    }

    fn due(&self, session: &Session<Desk, Vec<u8>>, now: Instant) -> Option<Instant> {
        let tick = now + TICK;
        Some(session.screen().expires().map_or(tick, |e| e.min(tick)))
    }

    fn board(&mut self, session: &mut Session<Desk, Vec<u8>>) {
        Hub::seen(self.waiting);
        let now = Instant::now();
        session.change(|desk| desk.show(self.hub.board(now), now));
    }

    // The log has it; the dashboard's keys only move its view.
    fn dropped(&mut self, _: &mut Session<Desk, Vec<u8>>) {}

    fn woke(&mut self, session: &mut Session<Desk, Vec<u8>>, now: Instant) {
        session.change(|desk| desk.show(self.hub.board(now), now));
    }

    fn after(&mut self, _: &mut Session<Desk, Vec<u8>>) {}
}

/// The dashboard's session for instructor `id`, until it ends.
pub fn run(shared: &Shared, start: &Start, id: &str, out: &Out, inbox: &Receiver<Msg>) {
    let desk = Desk::new(shared.courses.clone(), &start.caps);
    let Ok(mut session) = Session::new(desk, Vec::new(), start.terminal.size) else {
        return out.close(1);
    };
    let Some(waiting) = shared.watch(start.number) else {
        return out.close(1);
    };
    let began = Instant::now();
    shared.log.line(format_args!(
        "#{} dashboard start: {id} (instructor) from {}",
        start.number, start.peer
    ));
    let now = Instant::now();
    session.change(|desk| desk.show(shared.hub.board(now), now));
    let mut role = Watch {
        hub: &shared.hub,
        waiting: &waiting,
    };
    let end = drive(&mut session, &mut role, shared, &start.window, out, inbox);
    shared.hub.unwatch(start.number);
    if session.stop().is_ok() && out.send(std::mem::take(session.writer_mut())) {
        out.say(crate::text::board::CLOSED.get(session.screen().lang()));
    }
    shared.log.line(format_args!(
        "#{} dashboard end: {id} from {} after {}s ({end:?})",
        start.number,
        start.peer,
        began.elapsed().as_secs()
    ));
    out.close(0);
}

#[cfg(test)]
mod tests {
    //! Replays: two students' tutor sessions (the real tutor, fed keys) report to a hub
    //! as the server's session adapter does, and the dashboard shows what they did.

    use std::net::SocketAddr;
    use std::path::Path;
    use std::sync::Arc;

    use crossterm::event::Event as Key;

    use super::*;
    use crate::lab::Place;
    use crate::lesson::course::Course;
    use crate::serve::hub::Event;
    use crate::serve::tutor::Report;
    use crate::session::caps::Caps;
    use crate::session::keysyntax::Input;
    use crate::tui::app::{App, Config};
    use crate::tui::assemble;

    const PAGE_DOWN: &[u8] = b"\x1b[6~";

    fn courses() -> Arc<[Course]> {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/rotation-z.toml");
        crate::lesson::course::load(Some(&path)).0.into()
    }

    /// A student's tutor over `courses`, its progress in `dir`.
    fn tutor(courses: &Arc<[Course]>, dir: &Path, id: &str) -> Session<App, Vec<u8>> {
        let caps = Caps::decide(false, None, Some("en_US.UTF-8"));
        let config = Config {
            student: id.into(),
            ..assemble::config(&caps, 30)
        };
        let path = dir.join(format!("{id}.toml"));
        let app = assemble::open_with(courses.clone(), Vec::new(), path, config, Some(id))
            .expect("the tutor opens");
        let mut s = Session::new(app, Vec::new(), (80, 24)).unwrap();
        s.start().unwrap();
        s
    }

    /// A student session and what it last reported.
    struct Student<'a> {
        session: Session<App, Vec<u8>>,
        report: Report<'a>,
        place: Option<Option<Place>>,
    }

    impl Student<'_> {
        fn keys(&mut self, bytes: &[u8]) {
            self.session.bytes(bytes, Instant::now()).unwrap();
            self.session.draw().unwrap();
            self.report.tell(&mut self.session, &mut self.place);
        }

        /// Types `text` in an emptied answer box and submits it.
        fn answer(&mut self, text: &str) {
            self.keys(&[0x7f; 16]);
            self.keys(text.as_bytes());
            self.keys(b"\r");
        }
    }

    fn connect(hub: &Hub, seat: u64, id: &str, name: Option<&str>) {
        hub.publish(
            Event::Connected {
                seat,
                id: id.into(),
                name: name.map(str::to_string),
                peer: SocketAddr::from(([10, 0, 0, seat as u8], 50000)),
                at: Instant::now(),
            },
            Instant::now(),
        );
    }

    /// A dashboard on a 130x30 terminal, in ASCII when `ascii`.
    fn desk(courses: &Arc<[Course]>, ascii: bool) -> Session<Desk, Vec<u8>> {
        let caps = Caps::decide(ascii, None, Some("en_US.UTF-8"));
        Session::new(Desk::new(courses.clone(), &caps), Vec::new(), (130, 30)).unwrap()
    }

    /// The dashboard shows the hub's board as of now.
    fn show(desk: &mut Session<Desk, Vec<u8>>, hub: &Hub) {
        let now = Instant::now();
        desk.change(|d| d.show(hub.board(now), now));
    }

    /// The dashboard's terminal is now `size`.
    fn resize(desk: &mut Session<Desk, Vec<u8>>, size: (u16, u16)) {
        desk.feed(Input::Event(Key::Resize(size.0, size.1)))
            .unwrap();
    }

    /// The dashboard in Korean, for an instructor whose client sends a Korean `LANG`.
    #[test]
    fn the_dashboard_speaks_the_instructors_language() {
        let courses = courses();
        let hub = Hub::default();
        connect(&hub, 1, "kim", Some("김민준"));
        let caps = Caps::decide(false, None, Some("ko_KR.UTF-8"));
        let mut desk =
            Session::new(Desk::new(courses.clone(), &caps), Vec::new(), (100, 30)).unwrap();
        show(&mut desk, &hub);
        let s = screen(&mut desk);
        // A wide character's second cell reads as a blank here: compare without blanks.
        let tight = s.replace(' ', "");
        assert!(
            tight.contains("접속1명·막힘0명") && tight.contains("학번"),
            "{s}"
        );
        assert!(
            tight.contains("김민준") && tight.contains("단원목록"),
            "{s}"
        );
        assert!(!s.contains("connected") && !s.contains("on the map"), "{s}");
    }

    /// The dashboard's screen as text, one line per row.
    fn screen(desk: &mut Session<Desk, Vec<u8>>) -> String {
        desk.draw_then(|buf| {
            let mut text = String::new();
            for y in 0..buf.area.height {
                for x in 0..buf.area.width {
                    text.push_str(buf[(x, y)].symbol());
                }
                text.push('\n');
            }
            text
        })
        .unwrap()
    }

    #[test]
    fn two_students_show_where_they_are_and_who_is_stuck() {
        let courses = courses();
        let dir = tempfile::tempdir().unwrap();
        let hub = Hub::default();
        let (tell, inbox) = std::sync::mpsc::channel();
        let waiting = hub.watch(99, tell);
        connect(&hub, 1, "kim", Some("Kim Min-jun"));
        connect(&hub, 2, "lee", None);
        let mut kim = Student {
            session: tutor(&courses, dir.path(), "kim"),
            report: Report { hub: &hub, seat: 1 },
            place: None,
        };
        let mut lee = Student {
            session: tutor(&courses, dir.path(), "lee"),
            report: Report { hub: &hub, seat: 2 },
            place: None,
        };
        let mut desk = desk(&courses, false);
        show(&mut desk, &hub);
        let s = screen(&mut desk);
        assert!(s.contains("2 connected · 0 stuck"), "{s}");
        assert!(
            s.contains("kim") && s.contains("Kim Min-jun") && s.contains("10.0.0.1 "),
            "{s}"
        );
        assert!(s.contains("lee") && s.contains("on the map"), "{s}");

        // kim opens the lesson and goes to its last step; lee opens it at step 1.
        kim.keys(b"\r");
        for _ in 0..4 {
            kim.keys(PAGE_DOWN);
        }
        lee.keys(b"\r");
        // The hub woke the dashboard (once: a wake-up waits in its inbox at most once).
        assert_eq!(inbox.try_iter().count(), 1);
        Hub::seen(&waiting);
        show(&mut desk, &hub);
        let s = screen(&mut desk);
        assert!(
            s.contains("Rotation about z · step 5/5 Reading the angle back"),
            "{s}"
        );
        assert!(
            s.contains("Rotation about z · step 1/5 Start in the plane"),
            "{s}"
        );
        assert!(!s.contains("Stuck"), "{s}");

        // Three wrong answers: kim is stuck, with the last answer and its diagnosis.
        kim.answer("1/6");
        kim.answer("-pi/6");
        show(&mut desk, &hub);
        assert!(!screen(&mut desk).contains("Stuck"));
        kim.answer("30");
        assert_eq!(inbox.try_iter().count(), 1);
        show(&mut desk, &hub);
        let s = screen(&mut desk);
        assert!(s.contains("1 stuck"), "{s}");
        let line = s
            .lines()
            .find(|l| l.contains("3 wrong"))
            .unwrap_or_else(|| panic!("a stuck line: {s}"));
        assert!(line.contains("kim · Rotation about z · step 5/5"), "{line}");
        // The mistake in words, never a bare code.
        assert!(
            line.contains("last “30” · An angle in degrees was used as radians"),
            "{line}"
        );
        assert!(
            !line.contains("degrees_as_radians") && !line.contains("rule "),
            "{line}"
        );

        // At 80 columns every line fits, the place and the stuck line shortened with
        // “…”; Enter shows the mistake in full.
        resize(&mut desk, (80, 24));
        let s = screen(&mut desk);
        use unicode_width::UnicodeWidthStr;
        assert!(s.lines().all(|l| l.trim_end().width() <= 80), "{s}");
        let short = s.lines().find(|l| l.contains("3 wrong")).unwrap();
        assert!(short.trim_end().ends_with('…'), "{short}");
        assert!(s.contains("kim         Kim Min-jun"), "{s}");
        desk.bytes(b"\r", Instant::now()).unwrap();
        let s = screen(&mut desk);
        assert!(
            s.contains("Stuck: 3 wrong tries, at Rotation about z"),
            "{s}"
        );
        assert!(s.contains("Last answer: “30”"), "{s}");
        let tight = s.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(
            tight.contains(
                "An angle in degrees was used as radians: write 30deg (or 30°) for 30 degrees."
            ),
            "{s}"
        );
        desk.bytes(b"\x1b", Instant::now()).unwrap();
        desk.wake(Instant::now() + Duration::from_secs(1)).unwrap();
        resize(&mut desk, (130, 30));

        // Enter: kim's attempts, newest first; Esc back; ↓ Enter: lee has none.
        desk.bytes(b"\r", Instant::now()).unwrap();
        let s = screen(&mut desk);
        assert!(s.contains("Recent attempts of kim (Kim Min-jun)"), "{s}");
        let rows: Vec<&str> = s.lines().filter(|l| l.contains(" ago · ")).collect();
        assert_eq!(rows.len(), 3, "{s}");
        assert!(rows[0].contains("“30”") && rows[2].contains("“1/6”"), "{s}");
        desk.bytes(b"\x1b", Instant::now()).unwrap();
        desk.wake(Instant::now() + Duration::from_secs(1)).unwrap();
        desk.bytes(b"\x1b[B\r", Instant::now()).unwrap();
        let s = screen(&mut desk);
        assert!(
            s.contains("Recent attempts of lee") && s.contains("No graded attempt yet."),
            "{s}"
        );
        desk.bytes(b"\r", Instant::now()).unwrap();

        // A right answer ends the stuck mark.
        kim.answer("pi/6");
        show(&mut desk, &hub);
        assert!(screen(&mut desk).contains("0 stuck"));

        // lee leaves: the row goes, and the selection falls back on kim.
        hub.publish(Event::Disconnected { seat: 2 }, Instant::now());
        show(&mut desk, &hub);
        let s = screen(&mut desk);
        assert!(s.contains("1 connected") && !s.contains("lee"), "{s}");
        desk.bytes(b"q", Instant::now()).unwrap();
        assert!(desk.quit());
    }

    #[test]
    fn the_dashboard_draws_in_ascii_and_on_a_small_terminal() {
        let courses = courses();
        let hub = Hub::default();
        connect(&hub, 1, "kim", Some("\x1b[2J김"));
        let mut desk = desk(&courses, true);
        show(&mut desk, &hub);
        let s = screen(&mut desk);
        assert!(s.is_ascii(), "{s}");
        assert!(!s.contains('\x1b') && s.contains("?[2J<U+AE40>"), "{s}");
        assert!(s.contains("1 connected - 0 stuck"), "{s}");
        for size in [(20, 5), (1, 1), (60, 3)] {
            resize(&mut desk, size);
            let _ = screen(&mut desk);
        }
        assert!(!desk.writer_mut().is_empty());
    }
}
