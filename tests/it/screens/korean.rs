//! The screens in Korean (issue 16): snapshots at 80x24 and 120x40 of the map, the help,
//! a lesson's explorer, the free explorer and a step of the shear lesson; and a screen of
//! every key context, none of which shows an English word outside the names the interface
//! keeps (keys, LERP/SLERP/SQUAD, the expression language in formulas).

use crate::common;

use common::english::english_words;
use common::{keys, screen};
use gimbal::lesson::course::load;
use gimbal::tui::app::{App, Config};
use gimbal::tui::keys::{Context, context};

/// Korean, otherwise the tests' usual configuration.
fn korean() -> Config {
    Config {
        lang: "ko".into(),
        ..common::config()
    }
}

/// The app over the shipped lessons, in Korean, with its progress in `dir`.
fn app(dir: &std::path::Path) -> App {
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    common::app_with(courses, &dir.join("progress.toml"), korean())
}

/// Each snapshot: a name and the keys that lead to it from the start.
const SCREENS: &[(&str, &str)] = &[
    ("map", ""),
    ("help", "<open shear/angle> Esc ?"),
    ("shear_step", "<open shear/matrix>"),
    (
        "lesson_explorer",
        "<open slerp/explore> Tab Tab Space <tick 20>",
    ),
    ("free_explorer", "x Right Right"),
];

fn snapshots(size: (u16, u16)) {
    for (name, script) in SCREENS {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let mut a = app(dir.path());
        keys(&mut a, script);
        let shot = screen(&a, size.0, size.1);
        insta::assert_snapshot!(format!("{name}_ko_{}x{}", size.0, size.1), shot);
    }
}

#[test]
fn korean_screens_at_80x24() {
    snapshots((80, 24));
}

#[test]
fn korean_screens_at_120x40() {
    snapshots((120, 40));
}

/// A screen of every context, with the keys that lead there.
const CONTEXTS: &[(Context, &str)] = &[
    (Context::Map, ""),
    (Context::MapSteps, "l"),
    (Context::ConfirmReset, "r"),
    (Context::Params, "<open shear/angle> Esc"),
    (Context::Explorer, "<open slerp/explore> Tab Tab"),
    (Context::Camera, "<open shear/angle> Esc Tab"),
    (Context::FreeKeys, "x Tab"),
    (Context::FreeClock, "x"),
    (Context::KeyEntry, "x Tab Enter"),
    (Context::Answer, "<open shear/angle>"),
    (Context::Grid, "<open shear/h-matrix>"),
    (Context::Help, "<open shear/angle> Esc ?"),
    (Context::Scratch, "<open shear/angle> Esc :"),
];

#[test]
fn no_korean_screen_shows_an_english_word() {
    let mut problems = Vec::new();
    for (ctx, script) in CONTEXTS {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let mut a = app(dir.path());
        keys(&mut a, script);
        assert_eq!(context(&a), *ctx, "{script:?} leads elsewhere");
        for size in [(60, 18), (80, 24), (120, 40)] {
            let shown = screen(&a, size.0, size.1);
            let words = english_words(&shown);
            if !words.is_empty() {
                problems.push(format!("{ctx:?} at {size:?}: {words:?}\n{shown}"));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n\n"));
}

#[test]
fn the_check_finds_english_and_keeps_code_and_key_names() {
    assert_eq!(
        english_words("키 Enter 열기 · slerp(p, r, h) · rot_z · cot θ · ooSLER · Next step"),
        ["Next", "step"]
    );
    assert_eq!(
        english_words("─ Exercise · 2 tries · hints 0/2 · solution aft… · Value"),
        ["Exercise", "tries", "hints", "solution", "aft", "Value"]
    );
}

/// At the smallest size, every step's title bar keeps `? 도움말` at its end and the step's
/// number, however long the Korean titles are.
#[test]
fn every_korean_title_bar_keeps_the_help_key_at_60_columns() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut a = app(dir.path());
    let steps: Vec<(String, String, usize)> = a
        .courses
        .iter()
        .flat_map(|c| {
            let n = c.lesson.steps.len();
            c.lesson
                .steps
                .iter()
                .map(move |s| (c.lesson.id.clone(), s.id.clone(), n))
        })
        .collect();
    assert!(steps.len() > 50, "only {} steps", steps.len());
    for (lesson, step, n) in &steps {
        keys(&mut a, &format!("Esc Esc <open {lesson}/{step}>"));
        let shown = screen(&a, 60, 18);
        let bar = shown.lines().next().unwrap_or_default().trim_end();
        assert!(bar.ends_with("? 도움말"), "{lesson}/{step}: {bar:?}");
        assert!(
            bar.contains(&format!("/{n}단계")),
            "{lesson}/{step}: {bar:?}"
        );
    }
}

/// The screens of issue 27 (see `common::student_screens`) in Korean, none with an
/// English word left on it.
#[test]
fn student_screens_in_korean() {
    use common::student_screens::{SCREENS, SIZES};
    for (name, script) in SCREENS {
        for (w, h) in SIZES {
            let dir = tempfile::tempdir().expect("a temporary directory");
            let mut a = common::student_screens::app(dir.path(), korean());
            keys(&mut a, script);
            let shot = screen(&a, w, h);
            // Names of the expression language (`vec3` in a prompt) are code, not English.
            let names: Vec<&str> = gimbal::expr::functions::all_names().collect();
            let words: Vec<String> = english_words(&shot)
                .into_iter()
                .filter(|w| !names.iter().any(|n| n.contains(w.as_str())))
                .collect();
            assert!(words.is_empty(), "{name} at {w}x{h}: {words:?}\n{shot}");
            insta::assert_snapshot!(format!("student_{name}_ko_{w}x{h}"), shot);
        }
    }
}
