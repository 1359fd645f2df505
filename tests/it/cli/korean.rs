//! The command line in the student's language (issue 16): `gimbal list` and the table of
//! `gimbal class` follow `--lang`, `GIMBAL_LANG` or the locale; `gimbal replay` follows
//! `--lang` or `GIMBAL_LANG`, never the locale; machine formats keep their English keys.

use std::path::Path;
use std::process::{Command, Output, Stdio};

/// `gimbal ARGS` with `env` set and no language or locale of the machine's own.
fn gimbal(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_gimbal"));
    c.args(args).stdin(Stdio::null());
    for v in [
        "GIMBAL_LANG",
        "GIMBAL_LESSONS",
        "GIMBAL_PROGRESS",
        "LC_ALL",
        "LC_MESSAGES",
        "LANG",
    ] {
        c.env_remove(v);
    }
    c.envs(env.iter().copied());
    c.output().expect("gimbal runs")
}

fn out(o: &Output) -> String {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// A progress file with the first lesson started (its last step done by a replay).
fn started(dir: &Path) -> String {
    let progress = dir.join("p.toml").display().to_string();
    let keys = dir.join("keys");
    std::fs::write(&keys, "<open homogeneous/read-column> Esc n").unwrap();
    let keys = keys.display().to_string();
    out(&gimbal(
        &["replay", "--keys", &keys, "--progress", &progress],
        &[],
    ));
    progress
}

#[test]
fn list_follows_lang_gimbal_lang_or_the_locale_and_json_stays_english() {
    let dir = tempfile::tempdir().unwrap();
    let p = started(dir.path());
    let list = |extra: &[&str], env: &[(&str, &str)]| {
        let mut args = vec!["list", "--progress", &p];
        args.extend_from_slice(extra);
        out(&gimbal(&args, env))
    };
    let english = list(&[], &[]);
    assert!(english.starts_with("progress file: "), "{english}");
    assert!(
        english.contains("in progress  steps 0/5   score 0/3  resume here"),
        "{english}"
    );
    let korean = list(&["--lang", "ko"], &[]);
    assert!(korean.starts_with("진행 기록 파일: "), "{korean}");
    let first = korean.lines().nth(1).unwrap();
    assert!(
        first.starts_with("homogeneous") && first.contains("동차 좌표"),
        "{first}"
    );
    assert!(
        first.ends_with("진행 중  단계 0/5   점수 0/3  여기서 이어서"),
        "{first}"
    );
    // Columns line up by width on screen: every row's status starts in the same column.
    let column = |line: &str, at: usize| unicode_width::UnicodeWidthStr::width(&line[..at]);
    let starts: Vec<usize> = korean
        .lines()
        .skip(1)
        .map(|l| column(l, l.find(['진', '시', '완']).unwrap()))
        .collect();
    assert!(starts.windows(2).all(|w| w[0] == w[1]), "{korean}");
    assert_eq!(list(&[], &[("GIMBAL_LANG", "ko")]), korean);
    assert_eq!(list(&[], &[("LANG", "ko_KR.UTF-8")]), korean);
    assert_eq!(list(&["--lang", "en"], &[("LANG", "ko_KR.UTF-8")]), english);
    // JSON is for scripts: English titles and keys in any language.
    let json = list(&["--format", "json"], &[("LANG", "ko_KR.UTF-8")]);
    assert!(
        json.contains("\"title\": \"Homogeneous coordinates\""),
        "{json}"
    );
    assert!(json.contains("\"status\": \"in_progress\""), "{json}");
}

#[test]
fn class_writes_its_table_in_the_language_and_csv_keeps_its_columns() {
    let dir = tempfile::tempdir().unwrap();
    let p = started(dir.path());
    let table = out(&gimbal(
        &["class", &p, "--lesson", "homogeneous"],
        &[("GIMBAL_LANG", "ko")],
    ));
    let lines: Vec<&str> = table.lines().collect();
    assert_eq!(
        lines[0],
        "학생                 단원                          상태          혼자  힌트     풀이 미해결  시도    학습"
    );
    assert!(
        lines[1].starts_with("replay               homogeneous                   진행 중"),
        "{table}"
    );
    assert!(lines[1].ends_with(" 0분"), "{table}");
    assert!(
        table.contains("문제                                      푼 학생  시도 중앙값  흔한 실수"),
        "{table}"
    );
    let csv = out(&gimbal(
        &["class", &p, "--format", "csv"],
        &[("GIMBAL_LANG", "ko")],
    ));
    assert!(csv.starts_with("student,"), "{csv}");
    assert!(csv.contains("in_progress"), "{csv}");
}

#[test]
fn replay_follows_lang_or_gimbal_lang_but_never_the_locale() {
    let dir = tempfile::tempdir().unwrap();
    let keys = dir.path().join("keys");
    std::fs::write(
        &keys,
        "<open pivot/origin> Esc l l l l l l l l l l l l l l l l",
    )
    .unwrap();
    let keys = keys.display().to_string();
    let replay = |extra: &[&str], env: &[(&str, &str)]| {
        let mut args = vec!["replay", "--keys", &keys];
        args.extend_from_slice(extra);
        out(&gimbal(&args, env))
    };
    let english = replay(&[], &[("LANG", "ko_KR.UTF-8")]);
    assert!(
        english.contains("θ is at its highest value, 180°."),
        "{english}"
    );
    assert!(english.contains("pivot x ="), "{english}");
    let korean = replay(&[], &[("GIMBAL_LANG", "ko")]);
    assert!(korean.contains("θ: 최댓값 180°입니다."), "{korean}");
    assert!(korean.contains("고정점 x ="), "{korean}");
    assert_eq!(replay(&["--lang", "ko"], &[]), korean);
}

#[test]
fn another_students_file_is_refused_in_the_language() {
    let dir = tempfile::tempdir().unwrap();
    let progress = dir.path().join("kim.toml").display().to_string();
    let keys = dir.path().join("keys");
    std::fs::write(&keys, "<open homogeneous>").unwrap();
    let keys = keys.display().to_string();
    let run = |student: &str, lang: &str| {
        gimbal(
            &[
                "replay",
                "--keys",
                &keys,
                "--progress",
                &progress,
                "--student",
                student,
                "--lang",
                lang,
            ],
            &[],
        )
    };
    out(&run("kim", "en"));
    let refused = run("lee", "ko");
    assert_eq!(refused.status.code(), Some(1));
    let said = String::from_utf8_lossy(&refused.stderr);
    assert!(
        said.contains("kim.toml은 'lee' 학생이 아니라 'kim' 학생의 진행 기록입니다."),
        "{said}"
    );
    let english = String::from_utf8_lossy(&run("lee", "en").stderr).into_owned();
    assert!(
        english.contains("is the progress of student 'kim', not 'lee'"),
        "{english}"
    );
}

#[test]
fn reset_says_what_it_did_in_the_language() {
    let dir = tempfile::tempdir().unwrap();
    let p = started(dir.path());
    let said = out(&gimbal(
        &["reset", "homogeneous", "--progress", &p],
        &[("LANG", "ko_KR.UTF-8")],
    ));
    assert!(said.contains("지우기 전의 진행 기록 사본을 "), "{said}");
    assert!(
        said.contains("에서 'homogeneous' 단원의 진행 기록을 지웠습니다"),
        "{said}"
    );
    let unknown = gimbal(
        &["reset", "homogenous", "--progress", &p, "--lang", "ko"],
        &[],
    );
    assert_eq!(unknown.status.code(), Some(2));
    assert_eq!(
        String::from_utf8_lossy(&unknown.stderr).trim(),
        "gimbal reset: 'homogenous' 단원은 없습니다. 'homogeneous' 단원인가요?"
    );
    let all = gimbal(&["reset", "--progress", &p], &[("GIMBAL_LANG", "ko")]);
    assert_eq!(all.status.code(), Some(2), "no terminal to ask on");
    assert!(String::from_utf8_lossy(&all.stderr).contains("아무것도 지우지 않았습니다"));
}

#[test]
fn without_a_terminal_the_tutor_says_so_in_the_language() {
    let korean = gimbal(&[], &[("LANG", "ko_KR.UTF-8")]);
    assert_eq!(korean.status.code(), Some(2));
    let said = String::from_utf8_lossy(&korean.stderr);
    assert!(
        said.starts_with("gimbal: 이 튜터는 대화형 터미널에서만 돌아갑니다(표준 입력과 출력이 터미널이 아닙니다)."),
        "{said}"
    );
    assert!(said.contains("`gimbal list` (진행 기록)"), "{said}");
    let english = gimbal(&["--lang", "en"], &[("LANG", "ko_KR.UTF-8")]);
    let said = String::from_utf8_lossy(&english.stderr);
    assert!(
        said.starts_with("gimbal: the tutor needs an interactive terminal"),
        "{said}"
    );
}

/// `gimbal test` writes the verdicts' messages in `--lang` or `GIMBAL_LANG`, never the
/// locale's; a test's expected `message` is found in either language.
#[test]
fn test_reports_messages_in_lang_or_gimbal_lang_but_never_the_locale() {
    let lesson = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("lessons/03-scale.toml")
        .display()
        .to_string();
    let messages = |extra: &[&str], env: &[(&str, &str)]| -> Vec<String> {
        let mut args = vec!["test", "--format", "json"];
        args.extend_from_slice(extra);
        args.push(&lesson);
        let report: serde_json::Value = serde_json::from_str(&out(&gimbal(&args, env))).unwrap();
        report["tests"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|t| t["exercise"].is_string())
            .map(|t| t["message"].as_str().unwrap().to_string())
            .collect()
    };
    let hangul = |m: &Vec<String>| {
        m.iter()
            .any(|s| s.chars().any(|c| ('가'..='힣').contains(&c)))
    };
    let english = messages(&[], &[("LANG", "ko_KR.UTF-8")]);
    assert!(!english.is_empty() && !hangul(&english), "{english:?}");
    let korean = messages(&["--lang", "ko"], &[]);
    assert!(hangul(&korean), "{korean:?}");
    assert_eq!(messages(&[], &[("GIMBAL_LANG", "ko")]), korean);
}
