//! Another student on a shared host: the progress they cannot read, lock, plant or
//! redirect. The other student is `nobody`, played with `setpriv`; the student whose
//! progress it is, is this test process (root). Run as another user, these tests say so
//! and skip: only root can play a second uid.
//!
//! The shared folders are what a class folder is: one every student can write to.

#![cfg(unix)]

use std::fs;
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn gimbal(args: &[&str]) -> Output {
    Command::new("timeout")
        .arg("60")
        .arg(env!("CARGO_BIN_EXE_gimbal"))
        .args(args)
        .env_remove("GIMBAL_PROGRESS")
        .env_remove("GIMBAL_LESSONS")
        .stdin(Stdio::null())
        .output()
        .expect("gimbal runs")
}

/// `program args` run as `nobody`.
fn as_nobody(program: &str, args: &[&str]) -> Output {
    Command::new("setpriv")
        .args([
            "--reuid=nobody",
            "--regid=nogroup",
            "--clear-groups",
            program,
        ])
        .args(args)
        .stdin(Stdio::null())
        .output()
        .expect("setpriv runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Whether a second uid can be played; says why not when it cannot.
fn second_user_available(test: &str) -> bool {
    if rustix::process::geteuid().is_root() {
        return true;
    }
    println!("{test}: skipped, only root can run a command as a second user (nobody)");
    false
}

/// A folder every user can write to, without the sticky bit (a class folder).
fn shared_folder() -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("a temporary directory");
    fs::set_permissions(dir.path(), fs::Permissions::from_mode(0o777)).expect("chmod");
    dir
}

fn mode(path: &Path) -> u32 {
    fs::metadata(path).expect("exists").permissions().mode() & 0o7777
}

/// Progress written by `gimbal reset` as this student.
fn my_progress(dir: &Path) -> PathBuf {
    let path = dir.join("progress.toml");
    let out = gimbal(&["--progress", &path.display().to_string(), "reset", "--yes"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    path
}

#[test]
fn progress_is_private_and_its_lock_cannot_be_taken_by_another_user() {
    if !second_user_available("progress_is_private") {
        return;
    }
    let shared = shared_folder();
    let home = shared.path().join("student");
    let path = my_progress(&home.join("gimbal"));
    assert_eq!(mode(&home), 0o700, "the folders gimbal creates are private");
    assert_eq!(mode(&path), 0o600);
    let lock = path.with_file_name("progress.toml.lock");
    assert_eq!(mode(&lock), 0o600);

    // Even in a folder the other student can enter, the files stay closed to them.
    fs::set_permissions(&home, fs::Permissions::from_mode(0o755)).expect("chmod");
    fs::set_permissions(home.join("gimbal"), fs::Permissions::from_mode(0o755)).expect("chmod");
    let lock_arg = lock.display().to_string();
    let taken = as_nobody("flock", &["--nonblock", "--exclusive", &lock_arg, "true"]);
    assert!(!taken.status.success(), "nobody took the lock");
    assert!(
        text(&taken.stderr).contains("Permission denied"),
        "{}",
        text(&taken.stderr)
    );
    let read = as_nobody("cat", &[&path.display().to_string()]);
    assert!(!read.status.success(), "nobody read the progress");

    // And this student's commands are not held up.
    let p = path.display().to_string();
    assert!(gimbal(&["--progress", &p, "list"]).status.success());
    assert!(
        gimbal(&["--progress", &p, "reset", "--yes"])
            .status
            .success()
    );
}

#[test]
fn a_save_keeps_the_mode_the_student_chose() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = my_progress(dir.path());
    let p = path.display().to_string();
    for chosen in [0o400, 0o640] {
        fs::set_permissions(&path, fs::Permissions::from_mode(chosen)).expect("chmod");
        assert!(
            gimbal(&["--progress", &p, "reset", "--yes"])
                .status
                .success()
        );
        assert_eq!(mode(&path), chosen);
    }
}

#[test]
fn a_lock_file_planted_by_another_user_is_refused_by_name() {
    if !second_user_available("a_lock_file_planted") {
        return;
    }
    let shared = shared_folder();
    let path = my_progress(shared.path());
    let lock = path.with_file_name("progress.toml.lock");
    fs::remove_file(&lock).expect("the lock file goes");
    let planted = as_nobody("touch", &[&lock.display().to_string()]);
    assert!(planted.status.success(), "{}", text(&planted.stderr));

    let p = path.display().to_string();
    for args in [vec!["reset", "--yes"], vec!["replay", "--keys", "-"]] {
        let mut all = vec!["--progress", p.as_str()];
        all.extend(&args);
        let out = gimbal(&all);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let stderr = text(&out.stderr);
        assert!(
            stderr.contains("progress.toml.lock belongs to nobody (uid 65534), not to you"),
            "{args:?}: {stderr}"
        );
    }
}

#[test]
fn a_progress_file_planted_by_another_user_is_refused_by_name() {
    if !second_user_available("a_progress_file_planted") {
        return;
    }
    let shared = shared_folder();
    let path = shared.path().join("progress.toml");
    let p = path.display().to_string();
    let planted = as_nobody(
        "sh",
        &[
            "-c",
            "printf 'format_version = 1\\n[lessons.homogeneous]\\nstep = 3\\n# end of gimbal progress\\n' > \"$0\"",
            &p,
        ],
    );
    assert!(planted.status.success(), "{}", text(&planted.stderr));
    let before = fs::read(&path).expect("planted");
    for command in [&["list"][..], &["reset", "--yes"]] {
        let args: Vec<&str> = ["--progress", p.as_str()]
            .into_iter()
            .chain(command.iter().copied())
            .collect();
        let out = gimbal(&args);
        assert_eq!(out.status.code(), Some(1), "{command:?}");
        let stderr = text(&out.stderr);
        assert!(
            stderr.contains("progress.toml belongs to nobody (uid 65534), not to you"),
            "{command:?}: {stderr}"
        );
    }
    assert_eq!(
        fs::read(&path).expect("still there"),
        before,
        "left as it was"
    );
}

#[test]
fn a_planted_temporary_does_not_redirect_the_save() {
    if !second_user_available("a_planted_temporary") {
        return;
    }
    let shared = shared_folder();
    let path = my_progress(shared.path());
    let notes = shared.path().join("notes.txt");
    fs::write(&notes, "my own notes\n").expect("written");
    // The name the save used to write through, and a few others it might pick.
    for planted in [
        "progress.toml.tmp",
        ".progress.toml.tmp",
        "progress.toml.tmp.1",
    ] {
        let link = shared.path().join(planted).display().to_string();
        let out = as_nobody("ln", &["-s", &notes.display().to_string(), &link]);
        assert!(out.status.success(), "{}", text(&out.stderr));
    }
    let p = path.display().to_string();
    let out = gimbal(&["--progress", &p, "reset", "--yes"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(fs::read_to_string(&notes).expect("notes"), "my own notes\n");
    let saved = fs::read_to_string(&path).expect("progress");
    assert!(saved.ends_with("# end of gimbal progress\n"), "{saved}");
}
