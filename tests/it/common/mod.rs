//! Helpers shared by the integration tests (`tests/it`) and benchmarks: the app over the
//! reference lesson with a progress file of its own, keys in the replay syntax, screens
//! as text; and in its modules the English-word check, the student screens, the command
//! line as a child (`run`), the tutor in a pseudo-terminal (`pty`) and the lab server's
//! SSH client (`ssh`).

#![allow(dead_code)]

pub mod english;
pub mod pty;
pub mod run;
pub mod ssh;
pub mod student_screens;

use std::path::{Path, PathBuf};

use gimbal::lesson::course::{Course, load};
use gimbal::progress::Store;
use gimbal::session::caps::Background;
use gimbal::session::keysyntax;
use gimbal::session::replay::frame_text;
use gimbal::tui::app::{App, Config};
use gimbal::tui::driver;
use gimbal::tui::formula::Glyphs;
use gimbal::tui::wireframe::Mode;
use ratatui::Terminal;
use ratatui::backend::TestBackend;

/// The scripted tests of exercise `exercise` of the shipped lesson `lesson`, as its file
/// has them (the tutor's courses do not keep them: only `check` and `test` read them).
pub fn scripted(lesson: &str, exercise: &str) -> Vec<gimbal::lesson::schema::TestCase> {
    static SHIPPED: std::sync::OnceLock<Vec<gimbal::lesson::Loaded>> = std::sync::OnceLock::new();
    let shipped =
        SHIPPED.get_or_init(|| gimbal::lesson::load::parse_all(gimbal::lesson::load::embedded()).0);
    shipped
        .iter()
        .filter(|l| l.lesson.id == lesson)
        .flat_map(|l| &l.lesson.steps)
        .filter_map(|s| s.exercise.as_ref())
        .find(|e| e.id == exercise)
        .map(|e| e.tests.clone())
        .unwrap_or_default()
}

/// The reference lesson file.
pub fn reference_lesson() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/rotation-z.toml")
}

/// The reference lesson, loaded.
pub fn courses() -> Vec<Course> {
    let (courses, errors) = load(Some(&reference_lesson()));
    assert!(errors.is_empty(), "{errors:?}");
    courses
}

/// A fixed clock, so that progress files are the same on every run.
pub fn clock() -> i64 {
    1_767_225_600
}

/// Unicode, Braille, colours, English, the fixed clock.
pub fn config() -> Config {
    Config {
        glyphs: Glyphs::Unicode,
        wireframe: Mode::Braille,
        colors: true,
        lang: "en".into(),
        clock,
        fps: 30,
        background: Background::Dark,
        student: "replay".into(),
        secret: Vec::new(),
        require_prereqs: false,
    }
}

/// A new directory under `dir`, for one app's progress file.
pub fn numbered(dir: &Path) -> PathBuf {
    tempfile::tempdir_in(dir)
        .expect("a temporary directory")
        .keep()
}

/// The app over `courses` with its progress in `progress`.
pub fn app_with(courses: Vec<Course>, progress: &Path, config: Config) -> App {
    let (store, warning) = Store::open(progress).expect("the progress file opens");
    App::new(courses, Vec::new(), store, warning, config)
}

/// The app over the reference lesson with its progress in `progress`.
pub fn app(progress: &Path) -> App {
    app_with(courses(), progress, config())
}

/// Feeds keys (and `<tick>`s) in the replay syntax.
pub fn keys(app: &mut App, script: &str) {
    for (label, input) in keysyntax::parse(script).expect("a valid key script") {
        if let Err(e) = driver::feed(app, input) {
            panic!("{label}: {e}");
        }
    }
}

/// The screen at `width x height`, as text.
pub fn screen(app: &App, width: u16, height: u16) -> String {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).expect("a test terminal");
    frame_text(&mut terminal, app)
}
