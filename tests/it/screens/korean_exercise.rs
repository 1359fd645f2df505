//! The exercise panel in Korean, at 80x24 and 120x40, over a shipped lesson: a wrong
//! quaternion with its diagnosis, and a parse error whose caret sits under the right
//! column after Hangul.

use crate::common;

use gimbal::lesson::course::load;
use gimbal::tui::app::Config;
use unicode_width::UnicodeWidthStr;

use common::{app_with, keys, screen};

/// Each screen: a name and the keys that lead to it.
const SCREENS: &[(&str, &str)] = &[
    (
        "ko_wrong_quaternion",
        r#"<open quaternion-operations/order> "conj(quat_axis_angle([0, 1, 0], {pa}) * quat_axis_angle([1, 0, 0], {qb}))" Enter"#,
    ),
    (
        "ko_parse_error_after_hangul",
        r#"<open quaternion-operations/order> "quat(가나, 0, 0, 1)" Enter"#,
    ),
];

/// Korean, otherwise as every snapshot is taken.
fn korean() -> Config {
    Config {
        lang: "ko".into(),
        ..common::config()
    }
}

fn shot(script: &str, size: (u16, u16)) -> String {
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut a = app_with(courses, &dir.path().join("progress.toml"), korean());
    keys(&mut a, script);
    screen(&a, size.0, size.1)
}

#[test]
fn the_exercise_panel_in_korean() {
    for size in [(80, 24), (120, 40)] {
        for (name, script) in SCREENS {
            let text = shot(script, size);
            insta::assert_snapshot!(format!("{name}_{}x{}", size.0, size.1), text);
        }
    }
}

#[test]
fn the_verdict_is_korean_and_names_the_conjugate() {
    let text = shot(SCREENS[0].1, (120, 40));
    assert!(text.contains("답의 켤레 사원수 q*입니다"), "{text}");
    assert!(text.contains("─ ▶ 문제 · 시도 1회"), "{text}");
    assert!(
        !text.contains("Not right") && !text.contains("conjugate q*"),
        "{text}"
    );
}

#[test]
fn the_caret_sits_under_the_hangul_it_marks() {
    for size in [(80, 24), (120, 40)] {
        let text = shot(SCREENS[1].1, size);
        let lines: Vec<&str> = text.lines().collect();
        let at = lines
            .iter()
            .position(|l| l.trim_start().starts_with("^^ "))
            .unwrap_or_else(|| panic!("no caret line in\n{text}"));
        let source = lines[at - 1];
        let column = |line: &str, mark: &str| line.find(mark).map(|i| line[..i].width());
        assert_eq!(column(source, "가"), column(lines[at], "^^"), "{text}");
        assert!(lines[at].contains("알 수 없는 문자 '가'"), "{text}");
        assert!(text.contains("채점하지 않음, 시도로 세지 않음:"), "{text}");
    }
}
