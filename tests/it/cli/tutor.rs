//! The tutor's command line: no terminal, `replay`, `list`, `reset`.

use std::io::Write;
use std::path::Path;
use std::process::{Output, Stdio};

use crate::common::run::{self, LockHolder, temp_progress, text};

fn gimbal(args: &[&str], stdin: &str) -> Output {
    let mut child = run::gimbal(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("gimbal runs");
    if let Some(mut input) = child.stdin.take() {
        input
            .write_all(stdin.as_bytes())
            .expect("stdin takes the keys");
    }
    child.wait_with_output().expect("gimbal ends")
}

fn lesson() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/rotation-z.toml")
        .display()
        .to_string()
}

#[test]
fn without_a_terminal_the_tutor_points_to_the_other_commands() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let progress = dir.path().join("p.toml").display().to_string();
    let out = gimbal(&["--progress", &progress], "");
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    for word in ["not a terminal", "list", "eval", "check", "test", "replay"] {
        assert!(err.contains(word), "{word}: {err}");
    }
    assert!(!dir.path().join("p.toml").exists(), "nothing is written");
}

#[test]
fn replay_prints_the_final_screen() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let keys = dir.path().join("walk.keys");
    std::fs::write(
        &keys,
        "# open the lesson, next step, stop typing, turn θ\nEnter n Esc l\n",
    )
    .expect("the key file is written");
    let out = gimbal(
        &[
            "--lessons",
            &lesson(),
            "replay",
            "--size",
            "80x24",
            "--keys",
            &keys.display().to_string(),
        ],
        "",
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let screen = text(&out.stdout);
    assert_eq!(screen.lines().count(), 24);
    assert!(screen.contains("Step 2/5 · The matrix Rz(θ)"), "{screen}");
    assert!(screen.contains("θ =   45°"), "{screen}");

    // Keys from stdin, every screen, and a resize.
    let out = gimbal(
        &[
            "--lessons",
            &lesson(),
            "replay",
            "--size",
            "100x30",
            "--keys",
            "-",
            "--every",
        ],
        "Enter <resize 40x10>",
    );
    assert!(out.status.success());
    let all = text(&out.stdout);
    assert!(
        all.contains("--- start ---") && all.contains("--- 2 after <resize 40x10> ---"),
        "{all}"
    );
    assert!(
        all.contains("The terminal is 40x10") && all.contains("60x18"),
        "{all}"
    );

    // A mistake in the script says where.
    let out = gimbal(&["replay", "--keys", "-"], "Enter Entr");
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("line 1, column 7"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn replay_opens_lessons_and_steps_by_id() {
    let lessons = lesson();
    let run = |keys: &str| {
        gimbal(
            &[
                "--lessons",
                &lessons,
                "replay",
                "--size",
                "80x24",
                "--keys",
                "-",
            ],
            keys,
        )
    };
    // By step id, by exercise id, and from inside another lesson's answer box.
    for keys in [
        "<open rotation-z/matrix>",
        "<open rotation-z/rz-matrix>",
        "<open rotation-z/angle> a \"1\" <open rotation-z/matrix>",
    ] {
        let out = run(keys);
        assert!(out.status.success(), "{keys}: {}", text(&out.stderr));
        let screen = text(&out.stdout);
        assert!(
            screen.contains("Step 2/5 · The matrix Rz(θ)"),
            "{keys}: {screen}"
        );
    }
    // Where the lesson was left, as Enter on the map.
    let out = run("<open rotation-z>");
    assert!(
        text(&out.stdout).contains("Step 1/5"),
        "{}",
        text(&out.stdout)
    );
    // Unknown ids stop the replay with the closest ids.
    for (keys, says) in [
        (
            "<open rotation-y>",
            "no lesson 'rotation-y' (did you mean rotation-z?)",
        ),
        (
            "<open rotation-z/matrx>",
            "lesson 'rotation-z' has no step or exercise 'matrx' (did you mean matrix?)",
        ),
    ] {
        let out = run(keys);
        assert_eq!(out.status.code(), Some(1), "{keys}");
        let err = text(&out.stderr);
        assert!(err.contains(says) && err.contains(keys), "{keys}: {err}");
    }
}

#[test]
fn list_and_reset_use_the_progress_file() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let progress = dir.path().join("p.toml").display().to_string();
    let l = lesson();
    let base = ["--lessons", l.as_str(), "--progress", progress.as_str()];
    let run = |extra: &[&str], stdin: &str| {
        let args: Vec<&str> = base.iter().copied().chain(extra.iter().copied()).collect();
        gimbal(&args, stdin)
    };

    let out = run(&["list"], "");
    assert!(out.status.success());
    assert!(
        text(&out.stdout)
            .contains("rotation-z  Rotation about z  not started  steps 0/5  score 0/4")
    );

    // Walk into the lesson with a replay that keeps its progress.
    let out = run(&["replay", "--keys", "-"], "Enter n \"rot_z(theta)\" Enter");
    assert!(out.status.success(), "{}", text(&out.stderr));
    let listed = text(&run(&["list"], "").stdout);
    assert!(
        listed.contains("in progress  steps 2/5  score 1/4  resume here"),
        "{listed}"
    );

    let out = run(&["reset", "rotation-x"], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("did you mean 'rotation-z'"));

    let out = run(&["reset", "rotation-z"], "");
    assert!(out.status.success());
    assert!(text(&run(&["list"], "").stdout).contains("not started"));

    run(&["replay", "--keys", "-"], "Enter");
    let out = run(&["reset", "--yes"], "");
    assert!(out.status.success());
    assert!(text(&out.stdout).contains("reset all progress"));
    assert!(text(&run(&["list"], "").stdout).contains("not started"));
}

#[test]
fn replay_without_progress_leaves_no_file_behind() {
    let tmp = tempfile::tempdir().expect("a temporary directory");
    let out = run::gimbal(&["--lessons", &lesson(), "replay", "--keys", "-"])
        .env("TMPDIR", tmp.path())
        .output()
        .expect("gimbal runs");
    assert!(out.status.success(), "{}", text(&out.stderr));
    let left: Vec<_> = std::fs::read_dir(tmp.path())
        .expect("readable")
        .filter_map(Result::ok)
        .map(|e| e.file_name())
        .collect();
    assert!(left.is_empty(), "{left:?}");
}

#[test]
fn replay_moves_the_explorer_by_ticks_at_the_frame_rate() {
    let lesson = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/explorer.toml")
        .display()
        .to_string();
    // 45 frames at half a key per second: s = 0.75 at 30 fps, 1.5 at 15 fps.
    for (fps, s) in [("30", "s 0.750"), ("15", "s 1.500")] {
        let out = gimbal(
            &[
                "--lessons",
                &lesson,
                "--fps",
                fps,
                "replay",
                "--size",
                "120x40",
                "--keys",
                "-",
            ],
            "Enter Space <tick 45> Space",
        );
        assert!(out.status.success(), "{}", text(&out.stderr));
        let screen = text(&out.stdout);
        assert!(screen.contains(s), "--fps {fps}: {screen}");
        assert!(screen.contains("paused"), "{screen}");
    }
    let bad = gimbal(&["--fps", "0", "list"], "");
    assert_eq!(bad.status.code(), Some(2));
}

/// `replay --progress FILE` ends its session as the tutor does: with the file's lock held
/// by another program, the solved exercise goes into the journal and stderr says so.
#[cfg(target_os = "linux")]
#[test]
fn replay_keeps_a_solved_exercise_in_the_journal_when_the_lock_stays_busy() {
    let (dir, progress) = temp_progress();
    let (lessons, file) = (lesson(), progress.display().to_string());
    let refs = [
        "--lessons",
        &lessons,
        "replay",
        "--progress",
        &file,
        "--keys",
        "-",
    ];
    // A first replay makes the file (and its lock file).
    assert!(gimbal(&refs, "Enter").status.success());
    let holder = LockHolder::hold(&progress, 60);
    let out = gimbal(&refs, "<open rotation-z/rz-angle> \"pi/6\" Enter");
    holder.release();
    let stderr = text(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("kept in"), "the journal is named: {stderr}");
    let journals: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n != "progress.toml" && n != "progress.toml.lock")
        .collect();
    assert!(!journals.is_empty(), "a journal is written");
    // The next session takes it into the file.
    assert!(gimbal(&refs, "Enter").status.success());
    let saved = std::fs::read_to_string(&progress).unwrap();
    assert!(saved.contains("rz-angle"), "{saved}");
}
