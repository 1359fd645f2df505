//! The explorer numbers its keys from 1, as the lessons do (q1, q2, …): the free
//! explorer's key list, its typing prompt, its scratchpad names, the clock line, the
//! formula and the marks on the paths.

mod common;

use gimbal::tui::app::Screen;
use gimbal::tui::course::load;

#[test]
fn the_free_explorer_numbers_its_keys_from_one() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let mut app = common::app_with(courses, &dir.path().join("p.toml"), common::config());
    common::keys(&mut app, "x");
    let screen = common::screen(&app, 120, 40);
    for line in [
        "q1 θx",
        "q4 θx",
        "q1 → q2, t 0.000",
        "p = slerp(q1, q2, t)",
        "a1 = ",
    ] {
        assert!(screen.contains(line), "no {line:?} in\n{screen}");
    }
    assert!(!screen.contains("q0"), "{screen}");
    // The scratchpad knows the keys by the same names.
    common::keys(&mut app, ": \"q1\" Enter \"q0\" Enter");
    let screen = common::screen(&app, 120, 40);
    assert!(screen.contains("<0, 0, 0, 1>"), "{screen}");
    assert!(screen.contains("variable 'q0' is not defined"), "{screen}");
    // Typing a key names it as the list does (the prompt starts its row).
    common::keys(&mut app, "Esc Tab Enter");
    let screen = common::screen(&app, 120, 40);
    assert!(screen.lines().any(|l| l.starts_with("q1 = ")), "{screen}");
}

/// Esc leaves the free explorer (and a lesson) for the map, and on the map it does not
/// end the tutor: an Esc too many loses nothing. `q` still quits there; the footer of the
/// explorer's keys says where Tab leads.
#[test]
fn esc_from_the_free_explorer_never_quits() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let mut app = common::app_with(courses, &dir.path().join("p.toml"), common::config());
    common::keys(&mut app, "x Tab");
    let footer = common::screen(&app, 80, 24)
        .lines()
        .last()
        .unwrap_or_default()
        .to_string();
    assert!(footer.contains("Tab explorer"), "{footer}");
    common::keys(&mut app, "Esc Esc Esc");
    assert!(matches!(app.screen, Screen::Map));
    assert!(!app.quit, "Esc on the map quit the tutor");
    common::keys(&mut app, "<open translation> Esc Esc Esc");
    assert!(matches!(app.screen, Screen::Map) && !app.quit);
    common::keys(&mut app, "q");
    assert!(app.quit, "q quits from the map");
}
