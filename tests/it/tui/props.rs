//! Random key sequences with random resizes (down to 1x1) through the real app on a
//! test terminal: nothing panics, and the progress file is valid after every sequence.

use crate::common;

use std::path::PathBuf;

use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};
use gimbal::lesson::course::Course;
use gimbal::progress::Store;
use gimbal::session::replay::frame_text;
use gimbal::tui::driver::handle;
use proptest::prelude::*;
use ratatui::Terminal;
use ratatui::backend::TestBackend;

/// Sequences tried (each up to `MAX_KEYS` events).
const CASES: u32 = 10_000;
const MAX_KEYS: usize = 30;
/// A frame is drawn every this many events, after every resize, and at the end.
const DRAW_EVERY: usize = 6;

fn press(code: KeyCode, mods: KeyModifiers) -> Event {
    Event::Key(KeyEvent::new(code, mods))
}

fn key() -> impl Strategy<Value = Event> {
    let plain = prop::sample::select(
        "jklhnpqa?:stS0+-[]{}HL,.rcyx 1.5()*/^θ[],\"="
            .chars()
            .collect::<Vec<_>>(),
    )
    .prop_map(|c| press(KeyCode::Char(c), KeyModifiers::NONE));
    let special = prop::sample::select(vec![
        KeyCode::Enter,
        KeyCode::Esc,
        KeyCode::Tab,
        KeyCode::BackTab,
        KeyCode::Up,
        KeyCode::Down,
        KeyCode::Left,
        KeyCode::Right,
        KeyCode::Backspace,
        KeyCode::Delete,
        KeyCode::Home,
        KeyCode::End,
        KeyCode::PageUp,
        KeyCode::PageDown,
        KeyCode::F(1),
    ])
    .prop_map(|c| press(c, KeyModifiers::NONE));
    let ctrl = prop::sample::select("gtswukaebf".chars().collect::<Vec<_>>())
        .prop_map(|c| press(KeyCode::Char(c), KeyModifiers::CONTROL));
    let shifted = prop::sample::select(vec![KeyCode::Left, KeyCode::Right])
        .prop_map(|c| press(c, KeyModifiers::SHIFT));
    let paste = prop::sample::select(vec![
        "rot_z(theta)",
        "[[1, 0], [0, 1]]",
        "[[0.866, -0.5, 0, 0], [0.5, 0.866, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]",
        "pi/6",
        "1 +\n2",
        "",
        "θθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθθ",
    ])
    .prop_map(|s| Event::Paste(s.to_string()));
    let resize = (1u16..140, 1u16..50).prop_map(|(w, h)| Event::Resize(w, h));
    prop_oneof![
        10 => plain,
        6 => special,
        2 => ctrl,
        1 => shifted,
        1 => paste,
        1 => resize,
        1 => Just(press(KeyCode::Char('c'), KeyModifiers::CONTROL)),
    ]
}

struct Fixture {
    courses: Vec<Course>,
    dir: tempfile::TempDir,
}

fn fixture() -> Fixture {
    // tmpfs when there is one: every save fsyncs, and there are many saves.
    let shm = PathBuf::from("/dev/shm");
    let dir = if shm.is_dir() {
        tempfile::tempdir_in(shm)
    } else {
        tempfile::tempdir()
    };
    Fixture {
        courses: common::courses(),
        dir: dir.expect("a temporary directory"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: CASES, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn random_keys_never_panic_and_keep_the_progress_file_valid(
        events in prop::collection::vec(key(), 1..=MAX_KEYS),
        start in (1u16..140, 1u16..50),
    ) {
        thread_local!(static FIXTURE: Fixture = fixture());
        FIXTURE.with(|f| {
            let path = f.dir.path().join("progress.toml");
            let _ = std::fs::remove_file(&path);
            let mut app = common::app_with(f.courses.clone(), &path, common::config());
            let mut terminal = Terminal::new(TestBackend::new(start.0, start.1)).expect("a test terminal");
            for (i, e) in events.into_iter().enumerate() {
                let resized = if let Event::Resize(w, h) = e {
                    terminal.backend_mut().resize(w, h);
                    true
                } else {
                    false
                };
                handle(&mut app, e);
                if resized || i % DRAW_EVERY == 0 {
                    frame_text(&mut terminal, &app);
                }
                if app.quit {
                    break;
                }
            }
            frame_text(&mut terminal, &app);
            let (_, warning) = Store::open(&path).expect("the progress file opens");
            assert!(warning.is_none(), "the progress file was unreadable: {warning:?}");
        });
    }
}
