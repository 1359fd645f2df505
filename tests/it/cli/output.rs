//! What the command line prints: no escape sequence from a lesson, a progress file or an
//! argument reaches the terminal, and a reader that has gone (a closed stdout or stderr)
//! ends a command quietly with its usual status, never with a panic (exit 101).

#![cfg(unix)]

use std::fs;
use std::path::Path;
use std::process::{Command, Output, Stdio};

fn command(args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_gimbal"));
    c.args(args)
        .env_remove("GIMBAL_PROGRESS")
        .env_remove("GIMBAL_LESSONS")
        .stdin(Stdio::null());
    c
}

fn gimbal(args: &[&str]) -> Output {
    command(args).output().expect("gimbal runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Fails if `bytes` hold a character a terminal would act on (C0 but line break and
/// tab, DEL, C1).
fn assert_inert(what: &str, bytes: &[u8]) {
    let text = text(bytes);
    let bad: Vec<char> = text
        .chars()
        .filter(|&c| c.is_control() && c != '\n' && c != '\t')
        .collect();
    assert!(bad.is_empty(), "{what} holds {bad:?}:\n{text}");
}

const HOSTILE: &str = "\\u001b]0;PWNED\\u0007\\u001b[2J";
const SHOWN: &str = "?]0;PWNED??[2J";

/// The reference lesson with `edit` applied to its text, alone in a folder.
fn lesson_dir(edit: impl Fn(&str) -> String) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let reference = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/rotation-z.toml");
    let text = fs::read_to_string(reference).expect("the reference lesson");
    fs::write(dir.path().join("l.toml"), edit(&text)).expect("written");
    dir
}

#[test]
fn list_shows_a_hostile_title_inert() {
    let dir = lesson_dir(|t| {
        t.replace(
            "title = { en = \"Rotation about z\", ko = \"z축 회전\" }",
            &format!("title = \"{HOSTILE}\\nforged row\""),
        )
    });
    let progress = tempfile::tempdir().expect("a temporary directory");
    let p = progress.path().join("p.toml").display().to_string();
    let out = gimbal(&[
        "--lessons",
        &dir.path().display().to_string(),
        "--progress",
        &p,
        "list",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_inert("list", &out.stdout);
    let listed = text(&out.stdout);
    assert!(
        listed.contains(&format!("rotation-z  {SHOWN}?forged row  not started")),
        "{listed}"
    );
    assert_eq!(listed.lines().count(), 2, "one row per lesson: {listed}");
}

#[test]
fn check_echoes_a_hostile_key_inert() {
    let dir = lesson_dir(|t| t.replacen("order = 5", &format!("order = 5\n\"{HOSTILE}\" = 1"), 1));
    let out = gimbal(&["check", &dir.path().display().to_string()]);
    assert_eq!(out.status.code(), Some(1));
    assert_inert("check's stdout", &out.stdout);
    assert_inert("check's stderr", &out.stderr);
    assert!(text(&out.stderr).contains(SHOWN), "{}", text(&out.stderr));
}

#[test]
fn a_hostile_key_in_the_progress_file_is_quoted_inert() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("p.toml");
    fs::write(
        &path,
        format!("format_version = 1\n\"{HOSTILE}\" = 1\n# end of gimbal progress\n"),
    )
    .expect("written");
    let out = gimbal(&["--progress", &path.display().to_string(), "list"]);
    assert_eq!(out.status.code(), Some(1));
    assert_inert("list's stderr", &out.stderr);
    let stderr = text(&out.stderr);
    assert!(stderr.contains(SHOWN), "{stderr}");
    assert!(stderr.contains("left untouched"), "{stderr}");
}

#[test]
fn arguments_echoed_back_are_inert() {
    let hostile = "\u{1b}]0;PWNED\u{7}\u{1b}[2J";
    let progress = tempfile::tempdir().expect("a temporary directory");
    let p = progress.path().join("p.toml").display().to_string();
    let runs: [Vec<&str>; 5] = [
        vec!["eval", hostile],
        vec!["judge", "--expect", "1", hostile],
        vec!["judge", "--expect", hostile, "1"],
        vec!["--progress", &p, "reset", hostile],
        vec!["check", "--no-such-flag", hostile],
    ];
    for args in runs {
        let out = gimbal(&args);
        assert!(!out.status.success(), "{args:?}");
        assert_inert("stdout", &out.stdout);
        assert_inert("stderr", &out.stderr);
        let all = text(&out.stdout) + &text(&out.stderr);
        assert!(
            all.contains("gimbal") || all.contains("U+001B"),
            "{args:?}: {all}"
        );
    }
}

/// `command` run with its stdout (`closed_stdout`) or its stderr a pipe whose reading
/// end is already closed: every write to it fails with EPIPE.
fn with_a_closed_pipe(mut command: Command, closed_stdout: bool) -> Output {
    let (reader, writer) = std::io::pipe().expect("a pipe");
    drop(reader);
    if closed_stdout {
        command.stdout(writer).stderr(Stdio::piped());
    } else {
        command.stderr(writer).stdout(Stdio::piped());
    }
    command.output().expect("gimbal runs")
}

#[test]
fn reset_with_stdout_closed_resets_and_exits_quietly() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("p.toml");
    let p = path.display().to_string();
    let out = with_a_closed_pipe(command(&["--progress", &p, "reset", "--yes"]), true);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert_eq!(text(&out.stderr), "", "quietly");
    assert!(path.exists(), "the reset was saved");
}

#[test]
fn commands_with_stderr_closed_exit_with_their_usual_status() {
    let bad = tempfile::tempdir().expect("a temporary directory");
    fs::write(bad.path().join("bad.toml"), "format_version = \n").expect("written");
    let lessons = bad.path().display().to_string();
    let progress = bad.path().join("p.toml").display().to_string();
    let runs: [(Vec<&str>, i32); 5] = [
        (vec!["check", &lessons], 1),
        (vec!["eval", "1 +"], 1),
        (vec!["judge", "--expect", "1 +", "1"], 2),
        (
            vec!["--lessons", &lessons, "--progress", &progress, "list"],
            0,
        ),
        (vec!["--lessons", &lessons, "test"], 1),
    ];
    for (args, status) in runs {
        let out = with_a_closed_pipe(command(&args), false);
        assert_eq!(out.status.code(), Some(status), "{args:?}");
        // Both closed: still no panic.
        let (r1, w1) = std::io::pipe().expect("a pipe");
        let (r2, w2) = std::io::pipe().expect("a pipe");
        drop((r1, r2));
        let both = command(&args)
            .stdout(w1)
            .stderr(w2)
            .status()
            .expect("gimbal runs");
        assert_eq!(both.code(), Some(status), "{args:?} with both closed");
    }
}
