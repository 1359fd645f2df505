//! Snapshots of the tutor's main screens at 80x24 and 120x40, over the reference lesson.

use crate::common;

use common::{app, keys, screen};

/// Each screen: a name and the keys that lead to it from the start.
const SCREENS: &[(&str, &str)] = &[
    ("map", ""),
    ("map_steps", "l j"),
    ("lesson_matrix", "<open rotation-z/matrix> Esc l"),
    ("lesson_plane_camera", "Enter Tab l k +"),
    ("lesson_symbolic", "<open rotation-z/matrix> Esc s"),
    (
        "answer_wrong_grid",
        r#"<open rotation-z/matrix> "0.866" Tab "0.5" Tab "0" Tab "0" Tab "-0.5" Tab "0.866" Tab "0" Tab "0" Tab "0" Tab "0" Tab "1" Tab "0" Tab "0" Tab "0" Tab "0" Tab "1" Enter"#,
    ),
    (
        "answer_invalid_line",
        r#"<open rotation-z/matrix> "[[0.87, -0.5, 0, 0], [0.5, 0.87, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]" Enter"#,
    ),
    (
        "answer_typing_line",
        r#"<open rotation-z/formula> "point(cos(theta), sin(theta)""#,
    ),
    (
        "answer_right_with_hint",
        r#"<open rotation-z/formula> <C-t> "point(cos(theta), sin(theta), 0)" Enter"#,
    ),
    ("help_params", "Enter ?"),
    ("help_grid", "<open rotation-z/matrix> F1"),
    ("help_params_scrolled", "Enter ? j j j j j j j j j j j j"),
    (
        "scratchpad",
        r#"<open rotation-z/matrix> Esc : "R * point(1, 0, 0)" Enter "2*theta^2" Enter "1 +" Enter"#,
    ),
    ("confirm_reset", "r"),
];

fn check(size: (u16, u16)) {
    for (name, script) in SCREENS {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let mut a = app(&dir.path().join("progress.toml"));
        keys(&mut a, script);
        let shot = screen(&a, size.0, size.1);
        insta::assert_snapshot!(format!("{name}_{}x{}", size.0, size.1), shot);
    }
}

#[test]
fn screens_at_80x24() {
    check((80, 24));
}

#[test]
fn screens_at_120x40() {
    check((120, 40));
}

#[test]
fn too_small() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let a = app(&dir.path().join("progress.toml"));
    insta::assert_snapshot!("too_small_50x15", screen(&a, 50, 15));
    insta::assert_snapshot!("too_small_1x1", screen(&a, 1, 1));
}

/// Every colour drawn on a light background (`--background light`) is one that reads on
/// it, and the screen says the same as on a dark one.
#[test]
fn a_light_background_gets_colours_that_read_on_it() {
    use gimbal::session::caps::Background;
    use ratatui::style::Color;

    let dir = tempfile::tempdir().expect("a temporary directory");
    let light = gimbal::tui::app::Config {
        background: Background::Light,
        ..common::config()
    };
    let mut dark_app = app(&dir.path().join("dark.toml"));
    let mut light_app = common::app_with(common::courses(), &dir.path().join("light.toml"), light);
    let area = ratatui::layout::Rect::new(0, 0, 100, 30);
    let mut seen = std::collections::BTreeSet::new();
    for script in ["Enter", "Tab", "n"] {
        keys(&mut dark_app, script);
        keys(&mut light_app, script);
        assert_eq!(screen(&dark_app, 100, 30), screen(&light_app, 100, 30));
        let mut buf = ratatui::buffer::Buffer::empty(area);
        gimbal::tui::view::render(&light_app, area, &mut buf);
        seen.extend(buf.content().iter().map(|c| format!("{:?}", c.fg)));
    }
    let faint = [
        Color::Cyan,
        Color::LightCyan,
        Color::LightBlue,
        Color::LightYellow,
        Color::White,
        Color::Gray,
    ];
    for c in faint {
        assert!(
            !seen.contains(&format!("{c:?}")),
            "{c:?} drawn on a light background: {seen:?}"
        );
    }
    assert!(seen.contains(&format!("{:?}", Color::Blue)), "{seen:?}");
}

/// The screens of issue 27 (see `common::student_screens`) in English and in ASCII mode
/// (`--ascii`: ASCII glyphs and wireframe, no colours).
#[test]
fn student_screens_in_english_and_ascii() {
    use common::student_screens::{SCREENS, SIZES, app};
    use gimbal::tui::formula::Glyphs;
    use gimbal::tui::wireframe::Mode;
    let ascii = gimbal::tui::app::Config {
        glyphs: Glyphs::Ascii,
        wireframe: Mode::Ascii,
        colors: false,
        ..common::config()
    };
    for (mode, config) in [("en", common::config()), ("ascii", ascii)] {
        for (name, script) in SCREENS {
            for (w, h) in SIZES {
                let dir = tempfile::tempdir().expect("a temporary directory");
                let mut a = app(dir.path(), config.clone());
                keys(&mut a, script);
                let shot = screen(&a, w, h);
                if mode == "ascii" {
                    assert!(shot.is_ascii(), "{name} at {w}x{h}:\n{shot}");
                }
                insta::assert_snapshot!(format!("student_{name}_{mode}_{w}x{h}"), shot);
            }
        }
    }
}
