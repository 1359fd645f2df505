//! The instructor's session: the live dashboard instead of the tutor, for a key the
//! roster marks `instructor = true`. Read-only: it draws the hub's [`Board`] and has no
//! key that changes anything (↑↓ select a student, Enter shows their recent attempts,
//! Esc goes back, q leaves, Ctrl-L redraws).
//!
//! [`Desk`] is the screen over any terminal size, fed bytes and boards (what tests drive);
//! [`run`] is its loop on a session thread: it blocks on its inbox and wakes when the hub
//! says the lab changed, when a stuck mark runs out, when the durations shown move on,
//! or when an escape sequence is waiting. It has no idle timeout (an instructor watches
//! without typing); keep-alives end it when the connection is gone.

use std::io;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

use crossterm::event::{Event, KeyCode, KeyEventKind, KeyModifiers};
use crossterm::terminal::{
    BeginSynchronizedUpdate, EndSynchronizedUpdate, EnterAlternateScreen, LeaveAlternateScreen,
};
use crossterm::{cursor, execute, queue};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::{Terminal, TerminalOptions, Viewport};

use super::board::View;
use super::hub::{Board, Hub};
use super::seat::{Msg, Out, Start};
use super::shared::Shared;
use crate::tui::caps::Background;
use crate::tui::course::Course;
use crate::tui::decode::Decoder;
use crate::tui::gap_fill::GapFilling;
use crate::tui::given_size::GivenSize;
use crate::tui::session::DRAWN_MAX;
use crate::tui::short_codes::ShortCodes;
use crate::tui::view::theme::{Theme, on_light};

/// How often the durations shown are brought up to date with no event.
const TICK: Duration = Duration::from_secs(30);

/// The dashboard's terminal, over the bytes to send.
type Screen = Terminal<GivenSize<GapFilling<ShortCodes<Vec<u8>>>>>;

/// The area drawn on a terminal of `size`.
fn drawn(size: (u16, u16)) -> Rect {
    Rect::new(0, 0, size.0.min(DRAWN_MAX.0), size.1.min(DRAWN_MAX.1))
}

/// The dashboard's screen and selection.
pub struct Desk {
    terminal: Screen,
    size: (u16, u16),
    decoder: Decoder,
    theme: Theme,
    light: bool,
    lang: String,
    courses: Arc<[Course]>,
    board: Board,
    /// The selected student's session (kept when rows come and go).
    chosen: Option<u64>,
    detail: bool,
    quit: bool,
    clear: bool,
}

impl Desk {
    /// A dashboard on a terminal of `size` drawn with `theme` (on a light background
    /// when `light`), titles in `lang`.
    pub fn new(
        courses: Arc<[Course]>,
        theme: Theme,
        light: bool,
        lang: String,
        size: (u16, u16),
    ) -> io::Result<Self> {
        let area = drawn(size);
        let backend = GivenSize::new(GapFilling::new(ShortCodes::new(Vec::new())), area.as_size());
        let terminal = Terminal::with_options(
            backend,
            TerminalOptions {
                viewport: Viewport::Fixed(area),
            },
        )?;
        Ok(Desk {
            terminal,
            size,
            decoder: Decoder::new(),
            theme,
            light,
            lang,
            courses,
            board: Board::default(),
            chosen: None,
            detail: false,
            quit: false,
            clear: false,
        })
    }

    /// Takes the terminal over (the alternate screen).
    pub fn start(&mut self) -> io::Result<()> {
        execute!(self.terminal.backend_mut(), EnterAlternateScreen)
    }

    /// Gives the terminal back.
    pub fn stop(&mut self) -> io::Result<()> {
        execute!(
            self.terminal.backend_mut(),
            LeaveAlternateScreen,
            cursor::Show
        )
    }

    /// Whether the instructor left.
    pub fn quit(&self) -> bool {
        self.quit
    }

    /// The lab's state is now `board`.
    pub fn show(&mut self, board: Board) {
        let index = self.selected();
        self.board = board;
        if !self.board.rows.iter().any(|r| Some(r.seat) == self.chosen) {
            // The student left: the row now at that place, or the last one, and the
            // list (not another student's attempts under the first one's title).
            self.detail = false;
            let i = index.min(self.board.rows.len().saturating_sub(1));
            self.chosen = self.board.rows.get(i).map(|r| r.seat);
        }
    }

    /// When the board changes with no event (a stuck mark ends).
    pub fn expires(&self) -> Option<Instant> {
        self.board.expires
    }

    /// The index of the selected row.
    fn selected(&self) -> usize {
        self.board
            .rows
            .iter()
            .position(|r| Some(r.seat) == self.chosen)
            .unwrap_or(0)
    }

    /// Bytes from the terminal, received at `now`.
    pub fn bytes(&mut self, data: &[u8], now: Instant) {
        for event in self.decoder.feed(data, now) {
            self.event(event);
        }
    }

    /// When a waiting escape sequence should be taken as typed.
    pub fn deadline(&self) -> Option<Instant> {
        self.decoder.deadline()
    }

    /// What is due at `now` (an escape sequence that waited long enough).
    pub fn wake(&mut self, now: Instant) {
        for event in self.decoder.expire(now) {
            self.event(event);
        }
    }

    /// The terminal is now `size` (columns, rows).
    pub fn resize(&mut self, size: (u16, u16)) -> io::Result<()> {
        self.size = size;
        let area = drawn(size);
        self.terminal.backend_mut().set_size(area.as_size());
        self.terminal.resize(area)
    }

    fn event(&mut self, event: Event) {
        let Event::Key(key) = event else { return };
        if key.kind == KeyEventKind::Release {
            return;
        }
        let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
        match key.code {
            KeyCode::Char('c') if ctrl => self.quit = true,
            KeyCode::Char('l') if ctrl => self.clear = true,
            KeyCode::Char('q') => self.quit = true,
            KeyCode::Up | KeyCode::Char('k') if !self.detail => self.step(-1),
            KeyCode::Down | KeyCode::Char('j') if !self.detail => self.step(1),
            KeyCode::Enter if !self.board.rows.is_empty() => self.detail = !self.detail,
            KeyCode::Esc => self.detail = false,
            _ => {}
        }
    }

    /// Moves the selection by `by` rows (within the list).
    fn step(&mut self, by: isize) {
        let last = self.board.rows.len().saturating_sub(1);
        let i = self.selected().saturating_add_signed(by).min(last);
        self.chosen = self.board.rows.get(i).map(|r| r.seat);
    }

    /// Draws the screen as of `now`, and gives what was drawn to `read`.
    pub fn draw_then<T>(&mut self, now: Instant, read: impl FnOnce(&Buffer) -> T) -> io::Result<T> {
        queue!(self.terminal.backend_mut(), BeginSynchronizedUpdate)?;
        if std::mem::take(&mut self.clear) {
            self.terminal.clear()?;
        }
        let view = View {
            board: &self.board,
            courses: &self.courses,
            lang: &self.lang,
            theme: self.theme,
            selected: self.selected(),
            detail: self.detail,
            now,
        };
        let (theme, light) = (self.theme, self.light);
        let frame = self.terminal.draw(|f| {
            let area = f.area();
            view.render(area, f.buffer_mut());
            if theme.colors && light {
                for p in area.positions() {
                    if let Some(cell) = f.buffer_mut().cell_mut(p) {
                        cell.fg = on_light(cell.fg);
                    }
                }
            }
        })?;
        let seen = read(frame.buffer);
        execute!(self.terminal.backend_mut(), EndSynchronizedUpdate)?;
        Ok(seen)
    }

    /// The bytes to send.
    pub fn output(&mut self) -> Vec<u8> {
        std::mem::take(
            self.terminal
                .backend_mut()
                .inner_mut()
                .inner_mut()
                .writer_mut(),
        )
    }
}

/// Why a dashboard ended.
#[derive(Debug)]
enum End {
    Quit,
    Gone,
    Stopping,
}

/// The dashboard's session for instructor `id`, until it ends.
pub fn run(shared: &Shared, start: &Start, id: &str, out: &Out, inbox: &Receiver<Msg>) {
    let theme = Theme {
        colors: start.caps.colors,
        glyphs: start.caps.glyphs(),
        lang: crate::text::Lang::of(&start.caps.lang),
    };
    let light = start.caps.background == Background::Light;
    let desk = Desk::new(
        shared.courses.clone(),
        theme,
        light,
        start.caps.lang.clone(),
        start.terminal.size,
    );
    let Ok(mut desk) = desk else {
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
    let end = drive(&mut desk, &shared.hub, &waiting, out, inbox);
    shared.hub.unwatch(start.number);
    if desk.stop().is_ok() && out.send(desk.output()) {
        out.say(crate::text::board::CLOSED.get(crate::text::Lang::of(&start.caps.lang)));
    }
    shared.log.line(format_args!(
        "#{} dashboard end: {id} from {} after {}s ({end:?})",
        start.number,
        start.peer,
        began.elapsed().as_secs()
    ));
    out.close(0);
}

/// The dashboard's loop.
fn drive(
    desk: &mut Desk,
    hub: &Hub,
    waiting: &std::sync::atomic::AtomicBool,
    out: &Out,
    inbox: &Receiver<Msg>,
) -> End {
    desk.show(hub.board(Instant::now()));
    if desk.start().is_err() {
        return End::Gone;
    }
    loop {
        if desk.quit() {
            return End::Quit;
        }
        let now = Instant::now();
        if desk.draw_then(now, |_| ()).is_err() || !out.send(desk.output()) {
            return End::Gone;
        }
        let due = [desk.deadline(), desk.expires(), Some(now + TICK)]
            .into_iter()
            .flatten()
            .min()
            .unwrap_or(now + TICK);
        match inbox.recv_timeout(due.saturating_duration_since(now)) {
            Ok(Msg::Bytes(b)) => desk.bytes(&b, Instant::now()),
            Ok(Msg::Resize(w, h)) => {
                if desk.resize((w, h)).is_err() {
                    return End::Gone;
                }
            }
            Ok(Msg::Board) => {
                Hub::seen(waiting);
                desk.show(hub.board(Instant::now()));
            }
            // The log has it; the dashboard's keys only move its view.
            Ok(Msg::Dropped) => {}
            Ok(Msg::Stop) => return End::Stopping,
            Ok(Msg::Gone) | Err(RecvTimeoutError::Disconnected) => return End::Gone,
            Err(RecvTimeoutError::Timeout) => {
                let now = Instant::now();
                desk.wake(now);
                desk.show(hub.board(now));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    //! Replays: two students' tutor sessions (the real tutor, fed keys) report to a hub
    //! as the server's session adapter does, and the dashboard shows what they did.

    use std::net::SocketAddr;
    use std::path::Path;

    use super::*;
    use crate::serve::hub::Event;
    use crate::serve::seat::Report;
    use crate::tui::app::Config;
    use crate::tui::assemble;
    use crate::tui::caps::Caps;
    use crate::tui::formula::Glyphs;
    use crate::tui::session::Session;

    const PAGE_DOWN: &[u8] = b"\x1b[6~";

    fn courses() -> Arc<[Course]> {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/rotation-z.toml");
        crate::tui::course::load(Some(&path)).0.into()
    }

    /// A student's tutor over `courses`, its progress in `dir`.
    fn tutor(courses: &Arc<[Course]>, dir: &Path, id: &str) -> Session<Vec<u8>> {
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
        session: Session<Vec<u8>>,
        report: Report<'a>,
        place: Option<Option<super::super::hub::Place>>,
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

    fn desk(courses: &Arc<[Course]>, glyphs: Glyphs) -> Desk {
        let theme = Theme {
            colors: true,
            glyphs,
            lang: crate::text::Lang::En,
        };
        Desk::new(courses.clone(), theme, false, "en".into(), (130, 30)).unwrap()
    }

    /// The dashboard in Korean, for an instructor whose client sends a Korean `LANG`.
    #[test]
    fn the_dashboard_speaks_the_instructors_language() {
        let courses = courses();
        let hub = Hub::default();
        connect(&hub, 1, "kim", Some("김민준"));
        let theme = Theme {
            colors: true,
            glyphs: Glyphs::Unicode,
            lang: crate::text::Lang::Ko,
        };
        let mut desk = Desk::new(courses.clone(), theme, false, "ko".into(), (100, 30)).unwrap();
        desk.show(hub.board(Instant::now()));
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
    fn screen(desk: &mut Desk) -> String {
        desk.draw_then(Instant::now(), |buf| {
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
        let mut desk = desk(&courses, Glyphs::Unicode);
        desk.show(hub.board(Instant::now()));
        let s = screen(&mut desk);
        assert!(s.contains("2 connected · 0 stuck"), "{s}");
        assert!(
            s.contains("kim") && s.contains("Kim Min-jun") && s.contains("10.0.0.1:50000"),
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
        desk.show(hub.board(Instant::now()));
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
        desk.show(hub.board(Instant::now()));
        assert!(!screen(&mut desk).contains("Stuck"));
        kim.answer("30");
        assert_eq!(inbox.try_iter().count(), 1);
        desk.show(hub.board(Instant::now()));
        let s = screen(&mut desk);
        assert!(s.contains("1 stuck"), "{s}");
        let line = s
            .lines()
            .find(|l| l.contains("3 wrong"))
            .unwrap_or_else(|| panic!("a stuck line: {s}"));
        assert!(line.contains("kim · Rotation about z · step 5/5"), "{line}");
        let said = kim
            .session
            .app()
            .store
            .progress()
            .exercise("rotation-z", "rz-angle")
            .and_then(|r| r.log.last())
            .map(|a| a.mistake());
        let said = said.flatten().unwrap_or_else(|| "no diagnosis".into());
        assert!(line.contains(&format!("last “30” · {said}")), "{line}");
        assert_ne!(
            said, "no diagnosis",
            "30 for π/6 is degrees given as radians"
        );

        // Enter: kim's attempts, newest first; Esc back; ↓ Enter: lee has none.
        desk.bytes(b"\r", Instant::now());
        let s = screen(&mut desk);
        assert!(s.contains("Recent attempts of kim (Kim Min-jun)"), "{s}");
        let rows: Vec<&str> = s.lines().filter(|l| l.contains(" ago · ")).collect();
        assert_eq!(rows.len(), 3, "{s}");
        assert!(rows[0].contains("“30”") && rows[2].contains("“1/6”"), "{s}");
        desk.bytes(b"\x1b", Instant::now());
        desk.wake(Instant::now() + Duration::from_secs(1));
        desk.bytes(b"\x1b[B\r", Instant::now());
        let s = screen(&mut desk);
        assert!(
            s.contains("Recent attempts of lee") && s.contains("No graded attempt yet."),
            "{s}"
        );
        desk.bytes(b"\r", Instant::now());

        // A right answer ends the stuck mark.
        kim.answer("pi/6");
        desk.show(hub.board(Instant::now()));
        assert!(screen(&mut desk).contains("0 stuck"));

        // lee leaves: the row goes, and the selection falls back on kim.
        hub.publish(Event::Disconnected { seat: 2 }, Instant::now());
        desk.show(hub.board(Instant::now()));
        let s = screen(&mut desk);
        assert!(s.contains("1 connected") && !s.contains("lee"), "{s}");
        desk.bytes(b"q", Instant::now());
        assert!(desk.quit());
    }

    #[test]
    fn the_dashboard_draws_in_ascii_and_on_a_small_terminal() {
        let courses = courses();
        let hub = Hub::default();
        connect(&hub, 1, "kim", Some("\x1b[2J김"));
        let mut desk = desk(&courses, Glyphs::Ascii);
        desk.show(hub.board(Instant::now()));
        let s = screen(&mut desk);
        assert!(s.is_ascii(), "{s}");
        assert!(!s.contains('\x1b') && s.contains("?[2J<U+AE40>"), "{s}");
        assert!(s.contains("1 connected - 0 stuck"), "{s}");
        for size in [(20, 5), (1, 1), (60, 3)] {
            desk.resize(size).unwrap();
            let _ = screen(&mut desk);
        }
        let _ = desk.output();
    }
}
