//! The centrepiece derivations in Korean, as a student sees them at 80x24 and 120x40: a
//! step of shear, of Rodrigues, of quaternion → matrix and of SQUAD (with its explorer).
//! Each screen is a snapshot, and each must read as Korean: Hangul in the step's text and
//! in the interface's own words (the title bar's help key, the status bar).

use crate::common;

use common::{app_with, config, keys, screen};
use gimbal::lesson::course::load;
use gimbal::tui::app::Config;

/// Each screen: a name and the keys that lead to it from the map.
const SCREENS: &[(&str, &str)] = &[
    ("shear_matrix", "<open shear/matrix> Esc"),
    ("rodrigues_w", "<open rodrigues/w> Esc"),
    (
        "quaternion_matrix_entries",
        "<open quaternion-matrix/entries-22-33> Esc",
    ),
    ("squad_formula", "<open squad/formula> Esc"),
    (
        "squad_explore",
        "<open squad/explore> Esc Tab Space <tick 20>",
    ),
];

fn has_hangul(s: &str) -> bool {
    s.chars().any(|c| ('\u{AC00}'..='\u{D7A3}').contains(&c))
}

fn check(size: (u16, u16)) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    for (name, script) in SCREENS {
        let mut app = app_with(
            courses.clone(),
            &dir.path().join(format!("{name}-{}.toml", size.0)),
            Config {
                lang: "ko".into(),
                ..config()
            },
        );
        keys(&mut app, script);
        let text = screen(&app, size.0, size.1);
        let rows: Vec<&str> = text.lines().collect();
        assert!(
            rows.first().is_some_and(|r| has_hangul(r)),
            "{name}: the title bar is not Korean:\n{text}"
        );
        assert!(
            rows.last().is_some_and(|r| has_hangul(r)),
            "{name}: the status bar is not Korean:\n{text}"
        );
        insta::assert_snapshot!(format!("{name}_{}x{}", size.0, size.1), text);
    }
}

#[test]
fn centrepieces_in_korean_at_80x24() {
    check((80, 24));
}

#[test]
fn centrepieces_in_korean_at_120x40() {
    check((120, 40));
}
