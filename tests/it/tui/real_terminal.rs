//! The tutor in a real (pseudo-)terminal, in a child process: lost input ends it as a
//! hang-up does, with progress saved; a stray paste start does not swallow Ctrl-C; an
//! absurd terminal size is refused before raw mode; a huge terminal is drawn at the cap
//! under an address-space limit. The waits below are bounds against a hang, not speeds.

use crate::common::pty;

use std::path::Path;
use std::time::Duration;

use pty::Pty;

/// The address space the child may use, in KiB. The tutor at 80x24 or at the cap fits
/// (see BENCHMARKS.md); the uncapped 4000x2000 tutor (761 MB) would not.
const LIMIT_KB: u64 = 512 * 1024;

/// Long enough for a loaded machine; a tutor that hangs or spins never gets there.
const PATIENCE: Duration = Duration::from_secs(30);

fn lesson() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/rotation-z.toml")
        .display()
        .to_string()
}

fn tutor(progress: &Path, size: (u16, u16)) -> Pty {
    let progress = progress.display().to_string();
    let lesson = lesson();
    let args = [
        "--lessons",
        lesson.as_str(),
        "--progress",
        progress.as_str(),
    ];
    Pty::spawn(&args, size, Some(LIMIT_KB))
}

#[test]
fn lost_input_ends_the_tutor_as_a_hang_up_with_progress_saved() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let progress = dir.path().join("p.toml");
    let mut t = tutor(&progress, (80, 24));
    assert!(t.wait_for("Lesson map", PATIENCE), "{}", t.stderr());
    // Open the lesson, go to step 2: saved as it happens.
    t.send(b"\r");
    assert!(t.wait_for("Step 1/", PATIENCE), "the lesson opened");
    t.send(b"n");
    assert!(t.wait_for_file(&progress, "step = 1", PATIENCE));
    // The terminal goes away; SIGHUP is ignored and never sent to the child.
    t.close();
    let status = t
        .wait(PATIENCE)
        .expect("the tutor ends when its input is lost");
    assert_eq!(status.code(), Some(129), "as on SIGHUP; {}", t.stderr());
    let saved = std::fs::read_to_string(&progress).expect("the progress file");
    assert!(
        saved.contains("[lessons.rotation-z]") && saved.contains("step = 1"),
        "{saved}"
    );
}

#[test]
fn a_stray_paste_start_does_not_swallow_ctrl_c() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut t = tutor(&dir.path().join("p.toml"), (80, 24));
    assert!(t.wait_for("Lesson map", PATIENCE), "{}", t.stderr());
    t.send(b"\x1b[200~");
    t.send(b"j k ");
    t.send(b"\x03");
    let status = t.wait(PATIENCE).expect("Ctrl-C ends the tutor");
    assert_eq!(status.code(), Some(0), "{}", t.stderr());
    assert!(t.wait_for("See you soon", PATIENCE), "{}", t.output());
    assert!(t.cooked(), "the terminal is restored");
}

#[test]
fn an_absurd_size_is_refused_before_raw_mode() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut t = tutor(&dir.path().join("p.toml"), (65535, 65535));
    let status = t.wait(PATIENCE).expect("the tutor ends");
    assert_eq!(status.code(), Some(2), "{}", t.stderr());
    let err = t.stderr();
    assert!(err.contains("65535x65535"), "{err}");
    assert!(t.cooked(), "never entered raw mode");
    assert!(!t.output().contains("\x1b[?1049h"), "never took the screen");
}

#[test]
fn a_huge_terminal_is_drawn_at_the_cap_in_bounded_memory() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let progress = dir.path().join("p.toml");
    let mut t = tutor(&progress, (4000, 2000));
    assert!(t.wait_for("Lesson map", PATIENCE), "{}", t.stderr());
    // A window change to an absurd size keeps the last size; a large one is capped.
    t.resize((65535, 65535));
    t.resize((9000, 9000));
    t.send(b"\r");
    assert!(t.wait_for("Step 1/", PATIENCE), "{}", t.stderr());
    t.send(b"q");
    t.send(b"q");
    let status = t.wait(PATIENCE).expect("the tutor ends");
    assert_eq!(status.code(), Some(0), "{}", t.stderr());
    assert!(t.cooked(), "the terminal is restored");
}
