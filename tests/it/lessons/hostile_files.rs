//! Files that are not what their names promise, in the lessons folder or at the
//! progress path: a bad lesson is listed with its error and the good ones still load;
//! a FIFO or a device is skipped instead of blocking or filling memory; a progress file
//! past the cap is kept aside by the tutor and left untouched by `gimbal list`.
//!
//! Every command runs under `timeout 60`, so a hang shows as a failure (status 124)
//! instead of a test that never ends.

#![cfg(unix)]

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use gimbal::lesson::load::MAX_LESSON_BYTES;
use gimbal::progress::MAX_PROGRESS_BYTES;

fn gimbal(args: &[&str], stdin: &str) -> Output {
    use std::io::Write;
    let mut child = Command::new("timeout")
        .arg("60")
        .arg(env!("CARGO_BIN_EXE_gimbal"))
        .args(args)
        .env_remove("GIMBAL_PROGRESS")
        .env_remove("GIMBAL_LESSONS")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("gimbal runs");
    if let Some(mut input) = child.stdin.take() {
        input.write_all(stdin.as_bytes()).expect("stdin is written");
    }
    let out = child.wait_with_output().expect("gimbal ends");
    assert_ne!(out.status.code(), Some(124), "gimbal hung: {args:?}");
    out
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

fn mkfifo(path: &Path) {
    let status = Command::new("mkfifo")
        .arg(path)
        .status()
        .expect("mkfifo runs");
    assert!(status.success());
}

/// Two good lessons and one of each kind of bad file.
fn course_with_bad_files() -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("lessons");
    for name in ["01-homogeneous.toml", "02-translation.toml"] {
        fs::copy(shipped.join(name), dir.path().join(name)).expect("a lesson is copied");
    }
    let d = dir.path();
    fs::write(d.join("latin1.toml"), b"title = \"caf\xe9\"\n").expect("written");
    std::os::unix::fs::symlink("loop.toml", d.join("loop.toml")).expect("a symlink loop");
    fs::create_dir(d.join("folder.toml")).expect("a folder named .toml");
    mkfifo(&d.join("pipe.toml"));
    std::os::unix::fs::symlink("/dev/zero", d.join("zero.toml")).expect("a link to /dev/zero");
    let big = vec![b'#'; usize::try_from(MAX_LESSON_BYTES).unwrap() + 1];
    fs::write(d.join("huge.toml"), big).expect("written");
    dir
}

const BAD: [(&str, &str); 6] = [
    ("latin1.toml", "not UTF-8"),
    ("loop.toml", "symbolic links"),
    (
        "folder.toml",
        "it is a directory, not a regular file; it was skipped",
    ),
    (
        "pipe.toml",
        "it is a named pipe (FIFO), not a regular file; it was skipped",
    ),
    (
        "zero.toml",
        "it is a device, not a regular file; it was skipped",
    ),
    (
        "huge.toml",
        "larger than 1048576 bytes, the most gimbal reads",
    ),
];

fn assert_each_bad_file_is_named(stderr: &str, dir: &Path) {
    for (name, why) in BAD {
        let line = stderr
            .lines()
            .find(|l| l.contains(&dir.join(name).display().to_string()))
            .unwrap_or_else(|| panic!("{name} is not reported:\n{stderr}"));
        assert!(line.contains(why), "{name}: {line}");
    }
}

#[test]
fn bad_lesson_files_do_not_hide_the_good_ones_from_list() {
    let dir = course_with_bad_files();
    let progress = tempfile::tempdir().expect("a temporary directory");
    let p = progress.path().join("p.toml");
    let lessons = dir.path().display().to_string();
    let out = gimbal(
        &[
            "--lessons",
            &lessons,
            "--progress",
            &p.display().to_string(),
            "list",
        ],
        "",
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let listed = text(&out.stdout);
    assert!(
        listed.contains("homogeneous  Homogeneous coordinates"),
        "{listed}"
    );
    assert!(listed.contains("translation  Translation"), "{listed}");
    assert_each_bad_file_is_named(&text(&out.stderr), dir.path());
}

#[test]
fn check_checks_the_good_lessons_and_names_each_bad_file() {
    let dir = course_with_bad_files();
    let out = gimbal(&["check", &dir.path().display().to_string()], "");
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert_each_bad_file_is_named(&stderr, dir.path());
    assert!(
        stderr.contains(&format!("{} problems in 8 lessons in 1 folder", BAD.len())),
        "only the bad files are problems:\n{stderr}"
    );
}

#[test]
fn the_tutor_map_shows_the_good_lessons_and_the_bad_files() {
    let dir = course_with_bad_files();
    let progress = tempfile::tempdir().expect("a temporary directory");
    let p = progress.path().join("p.toml").display().to_string();
    let lessons = dir.path().display().to_string();
    let out = gimbal(
        &[
            "--lessons",
            &lessons,
            "--progress",
            &p,
            "replay",
            "--size",
            "160x40",
            "--keys",
            "-",
        ],
        "",
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let screen = text(&out.stdout);
    for shown in [
        "Homogeneous coordinates",
        "Translation",
        "6 lesson files could not be loaded",
        "and 3 more",
    ] {
        assert!(screen.contains(shown), "{shown}:\n{screen}");
    }
    // The first three in name order, each with its error.
    assert!(
        screen.contains("folder.toml: cannot read the file: it is a directory"),
        "{screen}"
    );
    assert!(screen.contains("huge.toml"), "{screen}");
    assert!(screen.contains("latin1.toml"), "{screen}");
}

#[test]
fn a_fifo_or_a_device_at_the_progress_path_is_an_error_not_a_hang() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let fifo = dir.path().join("pipe.toml");
    mkfifo(&fifo);
    let zero = dir.path().join("zero.toml");
    std::os::unix::fs::symlink("/dev/zero", &zero).expect("a link to /dev/zero");
    for (path, why) in [(&fifo, "a named pipe (FIFO)"), (&zero, "a device")] {
        let p = path.display().to_string();
        for command in [&["list"][..], &["reset", "--yes"]] {
            let args: Vec<&str> = ["--progress", p.as_str()]
                .into_iter()
                .chain(command.iter().copied())
                .collect();
            let out = gimbal(&args, "");
            assert_eq!(out.status.code(), Some(1), "{command:?}");
            let stderr = text(&out.stderr);
            assert!(stderr.contains(why), "{command:?}: {stderr}");
        }
        let out = gimbal(&["--progress", &p, "replay", "--keys", "-"], "");
        assert_eq!(out.status.code(), Some(1));
        assert!(text(&out.stderr).contains(why));
    }
}

/// A progress file just past the cap: valid TOML all the way, so only its size is wrong.
fn oversized_progress(dir: &Path) -> (PathBuf, Vec<u8>) {
    let path = dir.join("p.toml");
    let mut body = String::from("format_version = 1\n");
    let mut n = 0;
    while u64::try_from(body.len()).unwrap() <= MAX_PROGRESS_BYTES {
        body.push_str(&format!("[lessons.l{n}]\nstep = 1\n"));
        n += 1;
    }
    body.push_str("# end of gimbal progress\n");
    fs::write(&path, &body).expect("written");
    (path, body.into_bytes())
}

#[test]
fn list_refuses_a_progress_file_past_the_cap_and_leaves_it_alone() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (path, bytes) = oversized_progress(dir.path());
    let out = gimbal(&["--progress", &path.display().to_string(), "list"], "");
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(stderr.contains("larger than 1048576 bytes"), "{stderr}");
    assert_eq!(fs::read(&path).expect("still there"), bytes);
    assert_eq!(
        fs::read_dir(dir.path()).expect("listed").count(),
        1,
        "nothing else written"
    );
}

#[test]
fn the_tutor_keeps_a_progress_file_past_the_cap_aside_and_starts_anew() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (path, bytes) = oversized_progress(dir.path());
    let p = path.display().to_string();
    let out = gimbal(
        &[
            "--progress",
            &p,
            "replay",
            "--size",
            "120x40",
            "--keys",
            "-",
        ],
        "",
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let screen = text(&out.stdout);
    assert!(screen.contains("is larger"), "{screen}");
    assert!(screen.contains("than 1048576 bytes"), "{screen}");
    let kept: Vec<PathBuf> = fs::read_dir(dir.path())
        .expect("listed")
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|e| e.display().to_string().contains("p.toml.too-large-"))
        .collect();
    assert_eq!(kept.len(), 1, "{kept:?}");
    assert_eq!(fs::read(&kept[0]).expect("kept"), bytes, "kept unchanged");
}
