//! The interpolation explorer in the tutor: snapshots of paused frames at 80x24 and 120x40
//! (a lesson step with all three methods, the long way with the shortest path off, the
//! free explorer, and one frame in ASCII without colours), and walks that pin the virtual
//! clock: only ticks move it, only while playing, and the same script gives the same frames.

use crate::common;

use std::path::{Path, PathBuf};

use common::{app_with, config, keys, screen};
use gimbal::lesson::course::{Course, load};
use gimbal::tui::app::{App, Config, Sheet};
use gimbal::tui::formula::Glyphs;
use gimbal::tui::wireframe::Mode;

fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/explorer.toml")
}

fn courses() -> Vec<Course> {
    let (courses, errors) = load(Some(&fixture()));
    assert!(errors.is_empty(), "{errors:?}");
    courses
}

fn app_in(dir: &Path, config: Config) -> App {
    app_with(courses(), &dir.join("progress.toml"), config)
}

fn ascii() -> Config {
    Config {
        glyphs: Glyphs::Ascii,
        wireframe: Mode::Ascii,
        colors: false,
        ..config()
    }
}

/// Each screen: a name and the keys that lead to it from the map.
const SCREENS: &[(&str, &str)] = &[
    // Played for 45 frames at 30 fps and half a segment per second: s = 0.75.
    ("explorer_paused", "Enter Space <tick 45> Space"),
    // The second step, scrubbed to the middle of its one segment; m: LERP turns the object
    // and shows its formula.
    (
        "explorer_long_way",
        "Enter n l l l l l l l l l l l l l l l l l l l l l l l l l m",
    ),
    // The free explorer: key 1 (q1) turned by 30° about z, then played a little.
    ("free_explorer", "x Tab j j l l Tab Space <tick 20> Space"),
];

#[test]
fn paused_frames_at_80x24_and_120x40() {
    for size in [(80, 24), (120, 40)] {
        for (name, script) in SCREENS {
            let dir = tempfile::tempdir().expect("a temporary directory");
            let mut a = app_in(dir.path(), config());
            keys(&mut a, script);
            assert!(!a.playing(), "{name}: paused");
            let shot = screen(&a, size.0, size.1);
            insta::assert_snapshot!(format!("{name}_{}x{}", size.0, size.1), shot);
        }
    }
}

#[test]
fn an_ascii_frame_without_colours() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut a = app_in(dir.path(), ascii());
    keys(&mut a, SCREENS[0].1);
    let shot = screen(&a, 80, 24);
    assert!(shot.is_ascii());
    insta::assert_snapshot!("explorer_paused_ascii_80x24", shot);
}

fn clock_s(app: &App) -> f64 {
    app.explorer().map_or(f64::NAN, |x| x.clock.s)
}

#[test]
fn only_ticks_while_playing_move_the_clock() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut a = app_in(dir.path(), config());
    keys(&mut a, "Enter");
    assert!(matches!(a.sheet, Sheet::Lesson(_)));
    let before = screen(&a, 120, 40);
    keys(&mut a, "<tick 30>");
    assert_eq!(screen(&a, 120, 40), before, "paused: ticks change nothing");
    keys(&mut a, "Space <tick 30>");
    assert!(a.playing());
    assert!((clock_s(&a) - 0.5).abs() < 1e-12, "{}", clock_s(&a));
    // Played to the end it stops there by itself: no more ticks are needed.
    keys(&mut a, "<tick 1000>");
    assert!(!a.playing());
    assert_eq!(clock_s(&a), 3.0);
    // Playing again starts from the first key.
    keys(&mut a, "Space <tick>");
    assert!(clock_s(&a) > 0.0 && clock_s(&a) < 0.1);
}

#[test]
fn the_same_script_gives_the_same_frames() {
    let script = "Enter Space <tick 17> k <tick 9> f <tick 3> m Space H H";
    let shots: Vec<String> = (0..2)
        .map(|_| {
            let dir = tempfile::tempdir().expect("a temporary directory");
            let mut a = app_in(dir.path(), config());
            keys(&mut a, script);
            screen(&a, 120, 40)
        })
        .collect();
    assert_eq!(shots[0], shots[1]);
}

#[test]
fn ticks_leave_notices_and_other_screens_alone() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut a = app_in(dir.path(), config());
    keys(&mut a, "<tick 5>");
    assert!(matches!(a.sheet, Sheet::Map));
    // The bend at its highest value says so; a playing explorer's ticks keep the notice.
    keys(&mut a, "Enter Space <S-Tab> l l l l <tick 3>");
    assert!(
        a.notice
            .as_ref()
            .is_some_and(|n| n.text.contains("highest"))
    );
    assert!(a.playing());
}

#[test]
fn the_free_explorer_takes_typed_keys() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut a = app_in(dir.path(), config());
    keys(
        &mut a,
        r#"x Tab j j j Enter "-quat_euler(0, 0, 90deg)" Enter"#,
    );
    let Sheet::Explorer(f) = &a.sheet else {
        panic!("the free explorer")
    };
    assert!(matches!(
        f.keys[1],
        gimbal::tui::explorer::free::FreeKey::Typed { .. }
    ));
    assert!(screen(&a, 120, 40).contains("(typed)"));
    // A typed key that is no quaternion is refused with the reason.
    keys(&mut a, r#"Enter <C-u> "[1, 2, 3]" Enter"#);
    assert!(screen(&a, 120, 40).contains("a vec3"));
    keys(&mut a, "Esc Esc");
    assert!(matches!(a.sheet, Sheet::Map));
}

mod random {
    //! Random explorer keys, ticks and resizes: no panic, and the clock stays in range.

    use super::*;
    use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};
    use gimbal::session::replay::frame_text;
    use gimbal::tui::driver::{handle, tick};
    use proptest::prelude::*;
    use ratatui::Terminal;
    use ratatui::backend::TestBackend;

    #[derive(Debug, Clone)]
    enum Step {
        Event(Event),
        Tick(u8),
    }

    fn step() -> impl Strategy<Value = Step> {
        let plain = prop::sample::select(" hlHLjkfmnpadx=q,.\"-1".chars().collect::<Vec<_>>())
            .prop_map(|c| {
                Step::Event(Event::Key(KeyEvent::new(
                    KeyCode::Char(c),
                    KeyModifiers::NONE,
                )))
            });
        let special = prop::sample::select(vec![
            KeyCode::Enter,
            KeyCode::Esc,
            KeyCode::Tab,
            KeyCode::BackTab,
            KeyCode::Up,
            KeyCode::Down,
            KeyCode::Left,
            KeyCode::Right,
            KeyCode::Home,
            KeyCode::End,
        ])
        .prop_map(|c| Step::Event(Event::Key(KeyEvent::new(c, KeyModifiers::NONE))));
        let resize = (1u16..140, 1u16..50).prop_map(|(w, h)| Step::Event(Event::Resize(w, h)));
        prop_oneof![
            6 => plain,
            4 => special,
            3 => (1u8..60).prop_map(Step::Tick),
            1 => resize,
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 400, failure_persistence: None, ..ProptestConfig::default() })]

        #[test]
        fn random_explorer_sessions_never_panic(steps in prop::collection::vec(step(), 1..=40)) {
            let dir = tempfile::tempdir().expect("a temporary directory");
            let mut a = app_in(dir.path(), config());
            let mut terminal = Terminal::new(TestBackend::new(100, 30)).expect("a test terminal");
            for (i, s) in steps.into_iter().enumerate() {
                match s {
                    Step::Event(e) => {
                        if let Event::Resize(w, h) = e {
                            terminal.backend_mut().resize(w, h);
                        }
                        handle(&mut a, e);
                    }
                    Step::Tick(n) => {
                        for _ in 0..n {
                            tick(&mut a);
                        }
                    }
                }
                if let Some(x) = a.explorer() {
                    prop_assert!((0.0..=x.clock.end).contains(&x.clock.s));
                }
                if i % 4 == 0 {
                    frame_text(&mut terminal, &a);
                }
                if a.quit {
                    break;
                }
            }
            frame_text(&mut terminal, &a);
        }
    }
}
