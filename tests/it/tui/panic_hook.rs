//! The tutor's panic hook, in a process of its own: a panic restores the terminal (the
//! escape sequences leaving the alternate screen, bracketed paste and the hidden cursor
//! reach stdout) and prints a short report naming the progress file.

/// The child side: with `GIMBAL_PANIC_CHILD` set, installs the hook and panics.
#[test]
#[ignore = "the child process of the panic test; it runs it with --ignored"]
fn child_that_panics() {
    let Ok(lang) = std::env::var("GIMBAL_PANIC_CHILD") else {
        return;
    };
    let lang = gimbal::text::Lang::of(&lang);
    gimbal::session::runtime::install_panic_hook("/home/student/progress.toml".into(), lang);
    panic!("a bug on purpose");
}

/// The child run with its hook in `lang`.
fn child(lang: &str) -> std::process::Output {
    let exe = std::env::current_exe().expect("test binary");
    std::process::Command::new(exe)
        .args([
            "--exact",
            &crate::common::run::child_test(module_path!(), "child_that_panics"),
            "--ignored",
            "--test-threads=1",
        ])
        .env("GIMBAL_PANIC_CHILD", lang)
        .stdin(std::process::Stdio::null())
        .output()
        .expect("the child runs")
}

#[test]
fn a_panic_restores_the_terminal_and_says_where_the_progress_is() {
    let out = child("en");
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

#[test]
fn a_korean_student_is_told_in_korean() {
    let out = child("ko");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        stderr.contains("gimbal이 버그로 멈췄습니다: ")
            && stderr.contains("a bug on purpose")
            && stderr.contains(
                "마지막 동작까지의 진행 기록은 /home/student/progress.toml에 저장되어 있습니다."
            ),
        "{stderr}"
    );
}
