//! Prerequisites on the map (issue 15, item 3): every lesson shows the lessons it builds on
//! and whether they are done; with `--require-prereqs` a lesson opens only once they are.

use crate::common;

use gimbal::lesson::course::load;
use gimbal::tui::app::{App, Sheet};

fn app(dir: &tempfile::TempDir, require: bool) -> App {
    let config = gimbal::tui::app::Config {
        require_prereqs: require,
        ..common::config()
    };
    common::app_with(load(None).0, &dir.path().join("p.toml"), config)
}

fn select(a: &mut App, id: &str) {
    a.map.selected = a.courses.iter().position(|c| c.lesson.id == id).unwrap();
}

fn finish(a: &mut App, id: &str) {
    let c = a.courses.iter().find(|c| c.lesson.id == id).unwrap();
    let steps: Vec<String> = c.lesson.steps.iter().map(|s| s.id.clone()).collect();
    for s in steps {
        a.store.mark_step_done(id, &s, common::clock());
    }
}

#[test]
fn the_map_names_a_lessons_prerequisites_and_whether_they_are_done() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app(&dir, false);
    select(&mut a, "shear");
    let screen = common::screen(&a, 120, 40);
    assert!(screen.contains("First: Homogeneous"), "{screen}");
    assert!(screen.contains("Scale ○"), "{screen}");
    finish(&mut a, "scale");
    let screen = common::screen(&a, 120, 40);
    assert!(screen.contains("Scale ✓"), "{screen}");
    // Without the lock the lesson opens anyway.
    common::keys(&mut a, "Enter");
    assert!(matches!(a.sheet, Sheet::Lesson(_)));
}

#[test]
fn with_the_lock_a_lesson_opens_once_its_prerequisites_are_done() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app(&dir, true);
    select(&mut a, "shear");
    let screen = common::screen(&a, 120, 40);
    assert!(screen.contains("(opens once they are"), "{screen}");
    assert!(
        screen.contains("⊘ Shear"),
        "the list marks it closed:\n{screen}"
    );
    common::keys(&mut a, "Enter");
    assert!(matches!(a.sheet, Sheet::Map), "it stays closed");
    let said = a
        .notice
        .as_ref()
        .map(|n| n.text.clone())
        .unwrap_or_default();
    assert!(said.contains("opens once"), "{said}");
    assert!(said.contains("Scale"), "{said}");
    // The first lesson has none and opens.
    select(&mut a, "homogeneous");
    common::keys(&mut a, "Enter");
    assert!(matches!(a.sheet, Sheet::Lesson(_)));
    common::keys(&mut a, "Esc");
    for id in ["homogeneous", "translation", "scale"] {
        finish(&mut a, id);
    }
    select(&mut a, "shear");
    common::keys(&mut a, "Enter");
    assert!(
        matches!(a.sheet, Sheet::Lesson(_)),
        "open once they are done"
    );
}
