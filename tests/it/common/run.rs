//! Set-up the command-line and progress tests share: `gimbal` run as a child with none
//! of the developer's own settings, its output as text, a progress file in a temporary
//! directory, and another program holding that file's lock.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};

use tempfile::TempDir;

/// `gimbal ARGS` as a child process, without the settings of the shell the tests run
/// in (`GIMBAL_PROGRESS`, `GIMBAL_LESSONS`, `GIMBAL_LANG`) and with no standard input;
/// the caller adds what its test is about.
pub fn gimbal(args: &[&str]) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_gimbal"));
    command
        .args(args)
        .env_remove("GIMBAL_PROGRESS")
        .env_remove("GIMBAL_LESSONS")
        .env_remove("GIMBAL_LANG")
        .stdin(Stdio::null());
    command
}

/// Bytes a child wrote, as text.
pub fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// All that a child wrote, standard output then standard error.
pub fn all_text(out: &Output) -> String {
    format!("{}{}", text(&out.stdout), text(&out.stderr))
}

/// A temporary directory and the path of a progress file in it (not created).
pub fn temp_progress() -> (TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("progress.toml");
    (dir, path)
}

/// Another program (`flock`) holding the lock of the progress file at `progress`, for
/// `seconds` at most, until dropped; it holds the lock when this returns.
pub struct LockHolder(Child);

impl LockHolder {
    pub fn hold(progress: &Path, seconds: u32) -> LockHolder {
        let lock = progress.with_file_name("progress.toml.lock");
        let lock = lock.display().to_string();
        let holder = Command::new("flock")
            .args([
                "--exclusive",
                "--no-fork",
                &lock,
                "sleep",
                &seconds.to_string(),
            ])
            .stdin(Stdio::null())
            .spawn()
            .expect("flock runs");
        // Wait until the holder has the lock (a save would otherwise take it first).
        while Command::new("flock")
            .args(["--nonblock", &lock, "true"])
            .status()
            .expect("flock runs")
            .success()
        {
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        LockHolder(holder)
    }

    /// The holder's process id (a busy lock names it).
    pub fn id(&self) -> u32 {
        self.0.id()
    }

    /// Stops holding: the lock is free when this returns.
    pub fn release(self) {}
}

impl Drop for LockHolder {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// The name of test `name` of module `module` (its `module_path!()`) as this binary's
/// harness knows it, for running that test alone in a child process (`--exact NAME`).
pub fn child_test(module: &str, name: &str) -> String {
    let path = module.split_once("::").map_or("", |(_, rest)| rest);
    format!("{path}::{name}")
}

/// Proptest's failures kept beside the test's file, as `NAME.proptest-regressions`
/// (its default looks for a `main.rs` above the file, finds `tests/it/main.rs`, and
/// would keep them in `tests/proptest-regressions/`).
pub fn regressions_beside() -> Option<Box<dyn proptest::test_runner::FailurePersistence>> {
    Some(Box::new(
        proptest::test_runner::FileFailurePersistence::WithSource("proptest-regressions"),
    ))
}
