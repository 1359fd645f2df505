//! The tutor's panic hook, in a process of its own: a panic restores the terminal (the
//! escape sequences leaving the alternate screen, bracketed paste and the hidden cursor
//! reach stdout) and prints a short report naming the progress file.

/// The child side: with `GIMBAL_PANIC_CHILD` set, installs the hook and panics.
#[test]
#[ignore = "the child process of the panic test; it runs it with --ignored"]
fn child_that_panics() {
    if std::env::var_os("GIMBAL_PANIC_CHILD").is_none() {
        return;
    }
    gimbal::tui::runtime::install_panic_hook("/home/student/progress.toml".into());
    panic!("a bug on purpose");
}

#[test]
fn a_panic_restores_the_terminal_and_says_where_the_progress_is() {
    let exe = std::env::current_exe().expect("test binary");
    let out = std::process::Command::new(exe)
        .args([
            "--exact",
            "child_that_panics",
            "--ignored",
            "--test-threads=1",
        ])
        .env("GIMBAL_PANIC_CHILD", "1")
        .stdin(std::process::Stdio::null())
        .output()
        .expect("the child runs");
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert!(!out.status.success());
    for (sequence, what) in [
        ("\x1b[?1049l", "leave the alternate screen"),
        ("\x1b[?2004l", "bracketed paste off"),
        ("\x1b[?25h", "show the cursor"),
    ] {
        assert!(stdout.contains(sequence), "{what}: {stdout:?}");
    }
    assert!(
        stderr.contains("gimbal stopped because of a bug: ")
            && stderr.contains("a bug on purpose")
            && stderr.contains(
                "Your progress up to your last action is saved in /home/student/progress.toml."
            ),
        "{stderr}"
    );
}
