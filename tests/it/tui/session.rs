//! The terminal-independent session, driven as a network channel would drive it: its
//! bytes go to a plain `Vec<u8>`, are fed to a terminal emulator (vt100), and the
//! emulator shows what `gimbal replay` prints for the same keys and size — keys given as
//! events or as the bytes a terminal sends. Also: the drawn area's cap, the deadline of
//! the explorer's clock, and a stray paste start that cannot swallow Ctrl-C.

use crate::common;

use std::num::NonZeroU16;
use std::time::{Duration, Instant};

use crossterm::event::Event;
use gimbal::session::decode::PASTE_TIMEOUT;
use gimbal::session::host::{DRAWN_MAX, Session};
use gimbal::session::keysyntax::{self, Input};
use gimbal::session::replay;
use gimbal::tui::app::App;

fn nonzero(n: u16) -> NonZeroU16 {
    NonZeroU16::new(n).expect("a terminal of at least 1x1")
}

/// A session over a `Vec<u8>`, and the emulator its bytes go to.
struct Remote {
    session: Session<App, Vec<u8>>,
    screen: vt100::Parser,
}

impl Remote {
    fn new(progress: &std::path::Path, size: (u16, u16)) -> Remote {
        let app = common::app(progress);
        let mut session = Session::new(app, Vec::new(), size).expect("in memory");
        session.start().expect("in memory");
        let mut r = Remote {
            session,
            screen: vt100::Parser::new(nonzero(size.1), nonzero(size.0), 0),
        };
        r.flush();
        r
    }

    /// Sends what the session wrote to the emulator.
    fn flush(&mut self) {
        let bytes = std::mem::take(self.session.writer_mut());
        self.screen.process(&bytes);
    }

    /// One input, as an adapter handles it: the emulator resized with the terminal, the
    /// screen drawn after it.
    fn feed(&mut self, input: Input) {
        if let Input::Event(Event::Resize(w, h)) = input {
            self.screen.screen_mut().set_size(nonzero(h), nonzero(w));
        }
        self.session.feed(input).expect("in memory");
        self.draw();
    }

    fn draw(&mut self) {
        if !self.session.quit() {
            self.session.draw().expect("in memory");
        }
        self.flush();
    }

    /// The emulator's screen in `replay`'s form: one line per row, trailing spaces removed.
    fn text(&self) -> String {
        let (_, cols) = self.screen.screen().size();
        self.screen
            .screen()
            .rows(0, cols.get())
            .map(|r| r.trim_end().to_string() + "\n")
            .collect()
    }
}

/// What `gimbal replay` prints for `script` at `size`.
fn replayed(progress: &std::path::Path, script: &str, size: (u16, u16)) -> String {
    let script = keysyntax::parse(script).expect("a valid key script");
    let mut out = Vec::new();
    replay::run(common::app(progress), &script, size, false, &mut out).expect("in memory");
    String::from_utf8(out).expect("UTF-8")
}

const SCRIPTS: &[(&str, (u16, u16))] = &[
    ("Enter n l l", (80, 24)),
    ("Enter n n a \"rot_z(theta\" Enter", (80, 24)),
    ("Enter n <resize 120x40> l <resize 60x18> h", (100, 30)),
    ("Enter n <C-l> a <paste \"[[1, 0], [0, 1]]\"> Tab", (80, 24)),
    ("x Tab j l Tab Space <tick 20> Space", (120, 40)),
    ("? j j", (80, 24)),
];

#[test]
fn a_session_over_a_byte_buffer_shows_what_replay_shows() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    for (script, size) in SCRIPTS {
        let mut remote = Remote::new(&common::numbered(dir.path()).join("p.toml"), *size);
        for (_, input) in keysyntax::parse(script).expect("a valid key script") {
            remote.feed(input);
        }
        let expected = replayed(&common::numbered(dir.path()).join("p.toml"), script, *size);
        assert_eq!(remote.text(), expected, "{script} at {size:?}");
    }
}

#[test]
fn keys_as_a_terminal_sends_them_reach_the_session() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    // xterm's bytes for: Enter n Right Right Tab Shift-Tab a "θ" Esc.
    let bytes: &[&[u8]] = &[
        b"\r",
        b"n",
        b"\x1b[C",
        b"\x1bOC",
        b"\t\x1b[Z",
        b"a",
        "θ".as_bytes(),
    ];
    let mut remote = Remote::new(&common::numbered(dir.path()).join("p.toml"), (80, 24));
    let now = Instant::now();
    for b in bytes {
        remote.session.bytes(b, now).expect("in memory");
        remote.draw();
    }
    // A lone ESC is the Esc key once its wait is over.
    remote.session.bytes(b"\x1b", now).expect("in memory");
    let due = remote.session.deadline(now).expect("the ESC waits");
    remote.session.wake(due).expect("in memory");
    remote.draw();
    let expected = replayed(
        &common::numbered(dir.path()).join("p.toml"),
        "Enter n Right Right Tab BackTab a \"θ\" Esc",
        (80, 24),
    );
    assert_eq!(remote.text(), expected);
}

#[test]
fn a_paste_start_without_an_end_does_not_swallow_ctrl_c() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut remote = Remote::new(&common::numbered(dir.path()).join("p.toml"), (80, 24));
    let now = Instant::now();
    remote
        .session
        .bytes(b"\r\x1b[200~", now)
        .expect("in memory");
    assert_eq!(remote.session.deadline(now), Some(now + PASTE_TIMEOUT));
    remote.session.bytes(b"n n \x03", now).expect("in memory");
    assert!(remote.session.quit(), "Ctrl-C quits inside a paste");
}

#[test]
fn a_larger_terminal_is_drawn_up_to_the_cap_and_blank_beyond() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let size = (DRAWN_MAX.0 + 40, DRAWN_MAX.1 + 30);
    let mut remote = Remote::new(&common::numbered(dir.path()).join("p.toml"), size);
    remote.feed(Input::Event(Event::Resize(size.0 + 1, size.1)));
    let text = remote.text();
    let rows: Vec<&str> = text.lines().collect();
    assert_eq!(rows.len(), usize::from(size.1));
    assert!(rows[0].contains("Lesson map"), "{}", rows[0]);
    assert!(
        rows.iter()
            .all(|r| r.chars().count() <= usize::from(DRAWN_MAX.0)),
        "nothing right of the cap"
    );
    assert!(
        rows[usize::from(DRAWN_MAX.1)..]
            .iter()
            .all(|r| r.is_empty()),
        "nothing below the cap"
    );
    assert!(
        !rows[usize::from(DRAWN_MAX.1) - 1].is_empty(),
        "the status bar on the last drawn row"
    );
    // replay prints the same screen, with its blank rows.
    let script = format!("<resize {}x{}>", size.0 + 1, size.1);
    let expected = replayed(&common::numbered(dir.path()).join("p.toml"), &script, size);
    assert_eq!(text, expected);
}

#[test]
fn the_explorer_s_clock_sets_the_deadline_while_it_plays() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut remote = Remote::new(&common::numbered(dir.path()).join("p.toml"), (80, 24));
    let now = Instant::now();
    assert_eq!(
        remote.session.deadline(now),
        None,
        "the map waits for input"
    );
    for (_, input) in keysyntax::parse("x Space").expect("a valid key script") {
        remote.feed(input);
    }
    let frame = Duration::from_secs(1) / common::config().fps;
    let due = remote.session.deadline(now).expect("playing");
    assert_eq!(due, now + frame);
    let before = remote.text();
    remote.session.wake(due).expect("in memory");
    remote.draw();
    assert_ne!(remote.text(), before, "a frame moved the explorer");
    assert_eq!(remote.session.deadline(due), Some(due + frame));
    // Woken late, the next frame is one period from then.
    let late = due + frame * 5;
    remote.session.wake(late).expect("in memory");
    assert_eq!(remote.session.deadline(late), Some(late + frame));
    remote.feed(keysyntax::parse("Space").expect("valid").remove(0).1);
    assert_eq!(remote.session.deadline(late), None, "paused, nothing runs");
}

#[test]
fn start_and_stop_are_bytes_written_to_the_session_s_writer() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let progress = common::numbered(dir.path()).join("p.toml");
    let mut session = Session::new(common::app(&progress), Vec::new(), (80, 24)).expect("memory");
    assert!(session.writer_mut().is_empty(), "nothing before start");
    let mut emulator = vt100::Parser::new(nonzero(24), nonzero(80), 0);
    session.start().expect("in memory");
    emulator.process(&std::mem::take(session.writer_mut()));
    let screen = emulator.screen();
    assert!(screen.alternate_screen() && screen.bracketed_paste());
    assert!(screen.contents().contains("Lesson map"));
    for (_, input) in keysyntax::parse("Enter n").expect("a valid key script") {
        session.feed(input).expect("in memory");
    }
    session.stop().expect("in memory");
    emulator.process(&std::mem::take(session.writer_mut()));
    let screen = emulator.screen();
    assert!(!screen.alternate_screen() && !screen.bracketed_paste() && !screen.hide_cursor());
    let saved = std::fs::read_to_string(&progress).expect("saved");
    assert!(saved.contains("step = 1"), "{saved}");
}

/// A network adapter runs each session on a task or thread of its own.
#[test]
fn a_session_can_move_to_another_thread() {
    fn send<T: Send>(_: &T) {}
    let dir = tempfile::tempdir().expect("a temporary directory");
    let progress = common::numbered(dir.path()).join("p.toml");
    let session = Session::new(common::app(&progress), Vec::new(), (80, 24)).expect("memory");
    send(&session);
    let quit = std::thread::spawn(move || {
        let mut session = session;
        session.bytes(b"q", Instant::now()).expect("in memory");
        session.quit()
    });
    assert!(quit.join().expect("the thread"), "q on the map quits");
}

/// Ctrl-L clears the screen inside the synchronized update: the clear comes after the
/// update's start and before its end, so the terminal never shows the blank screen.
#[test]
fn ctrl_l_clears_inside_the_synchronized_update() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut r = Remote::new(&dir.path().join("p.toml"), (80, 24));
    r.flush();
    for (label, input) in keysyntax::parse("<C-l>").expect("a valid key script") {
        r.session
            .feed(input)
            .unwrap_or_else(|e| panic!("{label}: {e}"));
    }
    r.session.draw().expect("in memory");
    let bytes = std::mem::take(r.session.writer_mut());
    let find = |what: &[u8]| bytes.windows(what.len()).position(|w| w == what);
    let begin = find(b"\x1b[?2026h").expect("the update starts");
    let clear = find(b"\x1b[1;1H\x1b[J").expect("Ctrl-L clears the screen");
    let end = find(b"\x1b[?2026l").expect("the update ends");
    assert!(
        begin < clear && clear < end,
        "begin {begin}, clear {clear}, end {end}"
    );
}
