//! `{` and `}` turn the step's text by a page (the panel's height less one line, which
//! stays in view), not by a line.

use crate::common;

use gimbal::lesson::course::load;

/// The first 30 characters of each screen row, where the text panel is at 80x24.
fn left(screen: &str) -> Vec<String> {
    screen
        .lines()
        .map(|l| l.chars().take(30).collect())
        .collect()
}

#[test]
fn braces_turn_the_text_by_a_page() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let mut app = common::app_with(courses, &dir.path().join("p.toml"), common::config());
    common::keys(&mut app, "<open rodrigues/sym-skew> Esc");
    let before = left(&common::screen(&app, 80, 24));
    let notice = before
        .iter()
        .position(|l| l.contains("} shows more text"))
        .expect("the text does not fit at 80x24");
    assert!(notice >= 4, "a page of at least 3 lines: {before:#?}");
    common::keys(&mut app, "}");
    let after = left(&common::screen(&app, 80, 24));
    // The last line of the first page is now the first one.
    assert_eq!(after[1], before[notice - 1], "{before:#?}\n{after:#?}");
    common::keys(&mut app, "{");
    assert_eq!(left(&common::screen(&app, 80, 24)), before);
}
