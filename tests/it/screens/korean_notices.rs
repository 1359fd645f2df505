//! The tutor's notices and the lessons' labels in Korean (issue 16): what the status line
//! says after a key, and the parameters' and values' labels, at 80x24 and 120x40.

use crate::common;

use gimbal::tui::app::Config;

/// Korean, else as the other snapshot tests draw.
fn korean(require_prereqs: bool) -> Config {
    Config {
        lang: "ko".into(),
        require_prereqs,
        ..common::config()
    }
}

/// Each screen: a name, whether lessons wait for their prerequisites, and the keys.
const SCREENS: &[(&str, bool, &str)] = &[
    // Korean labels (고정점 x) and a parameter turned to its end.
    (
        "pivot_at_limit",
        false,
        "<open pivot/origin> Esc l l l l l l l l l l l l l l l l l l l l",
    ),
    // The last step done: the map, with the next lesson named.
    ("lesson_done", false, "<open homogeneous/read-column> Esc n"),
    // A lesson whose prerequisites are not done.
    ("locked", true, "<open pivot>"),
];

fn check(size: (u16, u16)) {
    let courses = gimbal::lesson::course::load(None).0;
    for (name, prereqs, script) in SCREENS {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let path = dir.path().join("progress.toml");
        let mut a = common::app_with(courses.clone(), &path, korean(*prereqs));
        common::keys(&mut a, script);
        let shot = common::screen(&a, size.0, size.1);
        insta::assert_snapshot!(format!("ko_{name}_{}x{}", size.0, size.1), shot);
    }
}

#[test]
fn notices_and_labels_at_80x24() {
    check((80, 24));
}

#[test]
fn notices_and_labels_at_120x40() {
    check((120, 40));
}

#[test]
fn the_notices_follow_the_language_and_english_stays_as_it_was() {
    let courses = gimbal::lesson::course::load(None).0;
    let dir = tempfile::tempdir().expect("a temporary directory");
    let notice = |config: Config, script: &str| {
        let path = common::numbered(dir.path()).join("p.toml");
        let mut a = common::app_with(courses.clone(), &path, config);
        common::keys(&mut a, script);
        a.notice.map(|n| n.text).unwrap_or_default()
    };
    let locked = "<open pivot>";
    assert_eq!(
        notice(korean(true), locked),
        "“고정점 기준 회전” 단원은 “이동 변환” 및 “x, y, z축 회전” 단원을 마치면 열립니다\
         (이 수업은 차례대로 배웁니다)."
    );
    let english = Config {
        require_prereqs: true,
        ..common::config()
    };
    assert_eq!(
        notice(english, locked),
        "“Rotation about a pivot” opens once “Translation” and “Rotations about x, y and z” \
         are done: the lessons are taken in order in this class."
    );
    // The language switched on the map: said in the new language.
    assert_eq!(
        notice(common::config(), "L"),
        "이제 한국어입니다. 다음에도 그대로(L: 영어)."
    );
}
