//! Finishing a lesson selects the next one on the map and says so; the last lesson
//! stays selected and the message says it was the last.

mod common;

use gimbal::tui::app::Screen;
use gimbal::tui::course::load;

#[test]
fn the_end_of_a_lesson_selects_the_next_and_says_so() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let index = |id: &str| {
        courses
            .iter()
            .position(|c| c.lesson.id == id)
            .expect("a shipped lesson")
    };
    let (translation, scale, last) = (index("translation"), index("scale"), courses.len() - 1);
    assert_eq!(
        scale,
        translation + 1,
        "scale follows translation on the map"
    );
    let last_id = courses[last].lesson.id.clone();
    let mut app = common::app_with(courses, &dir.path().join("p.toml"), common::config());
    // PgDn steps on from the answer box too; past the last step is the end.
    common::keys(
        &mut app,
        &format!("<open translation> {}", "PgDn ".repeat(8)),
    );
    assert!(matches!(app.screen, Screen::Map));
    assert_eq!(app.map.selected, scale);
    let screen = common::screen(&app, 80, 24);
    assert!(
        screen.contains("Well done: “Translation” is finished. Next: “Scale” (Enter)."),
        "{screen}"
    );
    common::keys(&mut app, "Enter");
    let view = app.lesson().expect("Enter opens the next lesson");
    assert_eq!(view.course, scale);
    common::keys(
        &mut app,
        &format!("<open {last_id}> {}", "PgDn ".repeat(20)),
    );
    assert!(matches!(app.screen, Screen::Map));
    assert_eq!(app.map.selected, last);
    let screen = common::screen(&app, 80, 24);
    assert!(screen.contains("the last lesson. Well done!"), "{screen}");
}
