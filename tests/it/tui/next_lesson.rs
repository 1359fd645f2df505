//! Finishing a lesson selects the next one on the map and says so; the last lesson
//! stays selected and the message says it was the last.

use crate::common;

use gimbal::lesson::course::load;
use gimbal::tui::app::Sheet;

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
    let steps = |i: usize| -> Vec<(String, String)> {
        let l = &courses[i].lesson;
        l.steps
            .iter()
            .map(|s| (l.id.clone(), s.id.clone()))
            .collect()
    };
    let (translation_steps, last_steps) = (steps(translation), steps(last));
    let first_exercise = courses[translation]
        .lesson
        .steps
        .iter()
        .position(|s| s.exercise.is_some())
        .expect("an exercise");
    let mut app = common::app_with(courses, &dir.path().join("p.toml"), common::config());
    // PgDn steps on from the answer box too; past the last step is the end. Paged
    // through, nothing solved, the lesson is not done: no "Well done", and the first open
    // exercise is selected.
    common::keys(
        &mut app,
        &format!("<open translation> {}", "PgDn ".repeat(8)),
    );
    assert!(matches!(app.sheet, Sheet::Map));
    let screen = common::screen(&app, 80, 24);
    assert!(
        screen.contains("“Translation” is not done: 5 exercises open (Enter opens the first)."),
        "{screen}"
    );
    assert!(!screen.contains("Well done"), "{screen}");
    assert_eq!(
        (app.map.selected, app.map.step),
        (translation, first_exercise)
    );
    common::keys(&mut app, "Enter");
    let view = app.lesson().expect("Enter opens the first open exercise");
    assert_eq!((view.course, view.step), (translation, first_exercise));
    // Every step done (its exercises solved), the end says so and names the next lesson.
    let done = |app: &mut gimbal::tui::app::App, steps: &[(String, String)]| {
        for (lesson, step) in steps {
            app.store.mark_step_done(lesson, step, 1);
        }
    };
    done(&mut app, &translation_steps);
    common::keys(&mut app, "Esc Esc");
    common::keys(
        &mut app,
        &format!("<open translation> {}", "PgDn ".repeat(8)),
    );
    assert!(matches!(app.sheet, Sheet::Map));
    assert_eq!(app.map.selected, scale);
    let screen = common::screen(&app, 80, 24);
    assert!(
        screen.contains("Well done: “Translation” is finished. Next: “Scale” (Enter)."),
        "{screen}"
    );
    common::keys(&mut app, "Enter");
    let view = app.lesson().expect("Enter opens the next lesson");
    assert_eq!(view.course, scale);
    done(&mut app, &last_steps);
    common::keys(
        &mut app,
        &format!("<open {last_id}> {}", "PgDn ".repeat(20)),
    );
    assert!(matches!(app.sheet, Sheet::Map));
    assert_eq!(app.map.selected, last);
    let screen = common::screen(&app, 80, 24);
    assert!(screen.contains("the last lesson. Well done!"), "{screen}");
}
