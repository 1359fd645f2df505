//! `gimbal list` only reads and counts only what the lessons have; `gimbal reset` of all
//! progress asks (on a terminal) or needs `--yes`, and keeps `FILE.bak` first. Each
//! command runs as a child process, without a terminal, or in a pty where it must ask.
//! The waits below are bounds against a hang, not speeds.

use crate::common::pty;

use std::collections::BTreeSet;
use std::ffi::OsString;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use pty::Pty;

const PATIENCE: Duration = Duration::from_secs(30);

/// The fixture lesson `rotation-z`: steps plane, matrix, formula, inverse, angle; the
/// exercises rz-matrix, rz-entry-formula, rz-inverse, rz-angle.
fn lesson() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/rotation-z.toml")
        .display()
        .to_string()
}

/// `gimbal --lessons rotation-z --progress PROGRESS ARGS`, without a terminal.
fn gimbal(progress: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(["--lessons", &lesson(), "--progress"])
        .arg(progress)
        .args(args)
        .env_remove("GIMBAL_PROGRESS")
        .env_remove("GIMBAL_LESSONS")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .output()
        .expect("gimbal runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// A progress file of today's format with `body` between its first and last lines.
fn progress_file(body: &str) -> String {
    format!("format_version = 1\n{body}\n# end of gimbal progress\n")
}

/// The issue's example: a step the lesson does not have, a finish time, a solved
/// exercise it does not have, and a lesson no one loaded.
const FOREIGN_ENTRIES: &str = r#"last_lesson = "rotation-z"

[lessons.rotation-z]
step = 1
started = 1767225600
finished = 1767225700
steps_done = ["a"]

[lessons.rotation-z.exercises.anything]
attempts = 1
solved = true
revealed = true

[lessons.removed]
step = 0
started = 1767225600
"#;

fn names_in(dir: &Path) -> BTreeSet<OsString> {
    std::fs::read_dir(dir)
        .expect("the folder is readable")
        .map(|e| e.expect("an entry").file_name())
        .collect()
}

fn json(out: &Output) -> serde_json::Value {
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("JSON on stdout ({e}): {}", text(&out.stdout)))
}

#[test]
fn list_leaves_an_unusable_file_as_it_is_and_says_why() {
    let cases = [
        (
            "a hand-edited value",
            progress_file(
                "[lessons.rotation-z]\n[lessons.rotation-z.exercises.rz-matrix]\nattempts = \"three\"",
            ),
        ),
        (
            "a missing last line",
            "format_version = 1\n[lessons.rotation-z]\nstep = 1\n".to_owned(),
        ),
        ("not TOML at all", "\u{0}\u{1}garbage [[[".to_owned()),
        (
            "a newer format",
            "format_version = 99\n# end of gimbal progress\n".to_owned(),
        ),
    ];
    for (what, contents) in cases {
        for format in ["text", "json"] {
            let dir = tempfile::tempdir().expect("a temporary directory");
            let path = dir.path().join("p.toml");
            std::fs::write(&path, &contents).expect("written");
            let before = names_in(dir.path());
            let out = gimbal(&path, &["list", "--format", format]);
            assert_eq!(out.status.code(), Some(1), "{what} ({format})");
            let err = text(&out.stderr);
            assert!(
                err.contains("cannot be used") && err.contains("left untouched"),
                "{what} ({format}): {err}"
            );
            assert!(out.stdout.is_empty(), "{what} ({format}): nothing listed");
            assert_eq!(
                std::fs::read(&path).expect("the file is still there"),
                contents.as_bytes(),
                "{what} ({format}): the file is unchanged byte for byte"
            );
            assert_eq!(
                names_in(dir.path()),
                before,
                "{what} ({format}): no file appears beside it"
            );
        }
    }
}

#[test]
fn list_of_a_good_file_or_none_creates_nothing() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("p.toml");
    let out = gimbal(&path, &["list"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        names_in(dir.path()).is_empty(),
        "a missing file stays missing"
    );

    let contents = progress_file(FOREIGN_ENTRIES);
    std::fs::write(&path, &contents).expect("written");
    for format in ["text", "json"] {
        let out = gimbal(&path, &["list", "--format", format]);
        assert!(out.status.success(), "{}", text(&out.stderr));
    }
    assert_eq!(std::fs::read(&path).expect("read"), contents.as_bytes());
    assert_eq!(
        names_in(dir.path()),
        BTreeSet::from([OsString::from("p.toml")])
    );
}

#[test]
fn entries_the_lessons_do_not_have_are_not_counted_and_are_named_in_text() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("p.toml");
    std::fs::write(&path, progress_file(FOREIGN_ENTRIES)).expect("written");
    let out = gimbal(&path, &["list"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let listed = text(&out.stdout);
    assert!(
        listed.contains(
            "rotation-z  Rotation about z  in progress  steps 0/5  score 0/4  resume here"
        ),
        "{listed}"
    );
    assert!(!listed.contains("done") && !listed.contains("1/5") && !listed.contains("solution"));
    assert!(!listed.contains("removed"), "{listed}");
    let err = text(&out.stderr);
    for named in [
        "step 'a' is marked done but the lesson has no such step",
        "exercise 'anything' is recorded but the lesson has no such exercise",
        "the progress of lesson 'removed' is ignored",
    ] {
        assert!(err.contains(named), "{named}: {err}");
    }
}

#[test]
fn json_lists_each_lesson_and_the_warnings() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("p.toml");
    std::fs::write(&path, progress_file(FOREIGN_ENTRIES)).expect("written");
    let out = gimbal(&path, &["list", "--format", "json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        out.stderr.is_empty(),
        "warnings go in the JSON: {}",
        text(&out.stderr)
    );
    let report = json(&out);
    assert_eq!(report["progress_file"], path.display().to_string());
    assert_eq!(
        report["lessons"],
        serde_json::json!([{
            "id": "rotation-z",
            "title": "Rotation about z",
            "status": "in_progress",
            "steps": {"done": 0, "total": 5},
            "score": {"solved": 0, "after_solution": 0, "total": 4},
            "solutions_shown": 0,
            "resume_step": {"number": 2, "id": "matrix"},
            "last": true,
        }])
    );
    let warnings = report["warnings"].as_array().expect("a warnings array");
    assert_eq!(warnings.len(), 3, "{warnings:?}");
    let all = serde_json::to_string(warnings).expect("JSON");
    for named in ["step 'a'", "exercise 'anything'", "lesson 'removed'"] {
        assert!(all.contains(named), "{named}: {all}");
    }

    // With nothing foreign the array is there, empty.
    std::fs::remove_file(&path).expect("removed");
    let report = json(&gimbal(&path, &["list", "--format", "json"]));
    assert_eq!(report["warnings"], serde_json::json!([]));
    assert_eq!(report["lessons"][0]["status"], "not_started");
    assert_eq!(report["lessons"][0]["resume_step"], serde_json::Value::Null);
}

#[test]
fn a_lesson_is_done_only_when_all_its_steps_are() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("p.toml");
    let status = |steps: &str, finished: &str| {
        let body = format!(
            "[lessons.rotation-z]\nstep = 4\nstarted = 1767225600\n{finished}steps_done = [{steps}]"
        );
        std::fs::write(&path, progress_file(&body)).expect("written");
        let report = json(&gimbal(&path, &["list", "--format", "json"]));
        let lesson = &report["lessons"][0];
        (
            lesson["status"].as_str().unwrap_or_default().to_owned(),
            lesson["steps"]["done"].as_u64().unwrap_or_default(),
        )
    };
    let four = r#""plane", "matrix", "formula", "inverse""#;
    let five = r#""plane", "matrix", "formula", "inverse", "angle""#;
    let finished = "finished = 1767225700\n";
    assert_eq!(status(four, finished), ("in_progress".into(), 4));
    assert_eq!(status(five, ""), ("done".into(), 5));
    assert_eq!(status(five, finished), ("done".into(), 5));
    let out = gimbal(&path, &["list"]);
    assert!(text(&out.stdout).contains("done  steps 5/5  score 0/4"));
}

#[cfg(unix)]
fn mode(path: &Path) -> u32 {
    use std::os::unix::fs::PermissionsExt;
    std::fs::metadata(path)
        .expect("the file exists")
        .permissions()
        .mode()
        & 0o777
}

/// A file with a little progress in `rotation-z`.
fn started() -> String {
    progress_file(
        "last_lesson = \"rotation-z\"\n\n[lessons.rotation-z]\nstep = 2\nstarted = 1767225600\nsteps_done = [\"plane\"]",
    )
}

#[test]
fn reset_of_all_without_a_terminal_needs_yes() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("p.toml");
    let contents = started();
    std::fs::write(&path, &contents).expect("written");

    let out = gimbal(&path, &["reset"]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(
        err.contains("not a terminal")
            && err.contains("--yes")
            && err.contains("nothing was reset"),
        "{err}"
    );
    assert_eq!(std::fs::read(&path).expect("read"), contents.as_bytes());
    assert_eq!(
        names_in(dir.path()),
        BTreeSet::from([OsString::from("p.toml")])
    );

    let out = gimbal(&path, &["reset", "--yes"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let said = text(&out.stdout);
    let backup = dir.path().join("p.toml.bak");
    assert!(
        said.contains(&format!(
            "kept a copy of the progress before the reset in {}",
            backup.display()
        )) && said.contains("reset all progress"),
        "{said}"
    );
    assert_eq!(
        std::fs::read(&backup).expect("the backup"),
        contents.as_bytes()
    );
    #[cfg(unix)]
    assert_eq!(mode(&backup), 0o600);
    let report = json(&gimbal(&path, &["list", "--format", "json"]));
    assert_eq!(report["lessons"][0]["status"], "not_started");
}

#[test]
fn reset_of_one_lesson_asks_nothing_and_keeps_one_backup() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("p.toml");
    std::fs::write(&path, "stale backup").expect("written");
    let backup = dir.path().join("p.toml.bak");
    std::fs::rename(&path, &backup).expect("an older backup");
    let contents = started();
    std::fs::write(&path, &contents).expect("written");

    let out = gimbal(&path, &["reset", "rotation-z"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains("reset the progress of 'rotation-z'"));
    assert_eq!(
        std::fs::read(&backup).expect("the backup"),
        contents.as_bytes(),
        "the one backup is the file before this reset"
    );
    #[cfg(unix)]
    assert_eq!(mode(&backup), 0o600);
    let report = json(&gimbal(&path, &["list", "--format", "json"]));
    assert_eq!(report["lessons"][0]["status"], "not_started");

    // A reset with no file makes no backup and says none.
    std::fs::remove_file(&path).expect("removed");
    std::fs::remove_file(&backup).expect("removed");
    let out = gimbal(&path, &["reset", "--yes"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(!text(&out.stdout).contains("kept a copy"));
    assert!(!backup.exists());
}

#[test]
fn no_reset_without_a_backup() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("p.toml");
    let contents = started();
    std::fs::write(&path, &contents).expect("written");
    // A folder in the backup's place: the copy cannot be put there.
    std::fs::create_dir_all(dir.path().join("p.toml.bak/in-the-way")).expect("a folder");
    for args in [&["reset", "--yes"][..], &["reset", "rotation-z"]] {
        let out = gimbal(&path, args);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let err = text(&out.stderr);
        assert!(
            err.contains("no backup could be made, so nothing was reset"),
            "{err}"
        );
        assert_eq!(std::fs::read(&path).expect("read"), contents.as_bytes());
    }
}

/// Waits until the pty's stderr contains `text`.
fn wait_for_stderr(pty: &Pty, text: &str) -> bool {
    let end = Instant::now() + PATIENCE;
    while Instant::now() < end {
        if pty.stderr().contains(text) {
            return true;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    false
}

/// `gimbal reset` of all progress in a pty, answered with `answer`.
fn reset_at_a_terminal(path: &Path, answer: &str) -> (Option<i32>, String) {
    let progress = path.display().to_string();
    let lesson = lesson();
    let args = [
        "--lessons",
        lesson.as_str(),
        "--progress",
        progress.as_str(),
        "reset",
    ];
    let mut pty = Pty::spawn(&args, (80, 24), None);
    assert!(
        wait_for_stderr(&pty, "Forget all progress in"),
        "it asks: {}",
        pty.stderr()
    );
    let question = pty.stderr();
    assert!(question.contains(&format!("{progress}.bak")) && question.contains("[y/N]"));
    pty.send(answer.as_bytes());
    let status = pty.wait(PATIENCE).expect("reset ends after the answer");
    (status.code(), pty.output())
}

#[test]
fn reset_of_all_at_a_terminal_asks_first() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("p.toml");
    let contents = started();
    std::fs::write(&path, &contents).expect("written");

    for no in ["n\r", "\r", "yep\r"] {
        let (code, out) = reset_at_a_terminal(&path, no);
        assert_eq!(code, Some(1), "{no:?}: {out}");
        assert!(out.contains("nothing was reset"), "{no:?}: {out}");
        assert_eq!(std::fs::read(&path).expect("read"), contents.as_bytes());
        assert_eq!(
            names_in(dir.path()),
            BTreeSet::from([OsString::from("p.toml")])
        );
    }

    let (code, out) = reset_at_a_terminal(&path, "y\r");
    assert_eq!(code, Some(0), "{out}");
    assert!(
        out.contains("p.toml.bak") && out.contains("reset all progress"),
        "{out}"
    );
    let backup = dir.path().join("p.toml.bak");
    assert_eq!(
        std::fs::read(&backup).expect("the backup"),
        contents.as_bytes()
    );
    let report = json(&gimbal(&path, &["list", "--format", "json"]));
    assert_eq!(report["lessons"][0]["status"], "not_started");
}

#[test]
fn list_tells_solved_from_solved_after_the_solution_and_keeps_old_statuses() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("p.toml");
    // An old file's right answer after a shown solution (rz-matrix) stays solved; an
    // exercise solved after the solution (rz-angle) is not in the score.
    let body = r#"[lessons.rotation-z]
step = 1
started = 1767225600

[lessons.rotation-z.exercises.rz-matrix]
attempts = 4
solved = true
revealed = true

[lessons.rotation-z.exercises.rz-angle]
attempts = 3
revealed = true
revealed_variant = 0
solved_after_solution = true
"#;
    std::fs::write(&path, progress_file(body)).expect("written");
    let out = gimbal(&path, &["list"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let listed = text(&out.stdout);
    assert!(
        listed.contains("score 1/4  1 solved after the solution, 2 solutions shown"),
        "{listed}"
    );
    let out = gimbal(&path, &["list", "--format", "json"]);
    let report = json(&out);
    assert_eq!(
        report["lessons"][0]["score"],
        serde_json::json!({"solved": 1, "after_solution": 1, "total": 4})
    );
    let ko = gimbal(&path, &["list", "--lang", "ko"]);
    assert!(
        text(&ko.stdout).contains("풀이를 본 뒤 1개 해결"),
        "{}",
        text(&ko.stdout)
    );
}
