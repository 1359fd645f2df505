//! A small lesson whose defs multiply (16 defs, each using the one before 8 times: 8^16
//! nodes if expanded by copying) is refused with a clear error by `check`, `list` and the
//! tutor, each run under an address-space limit so that an unbounded expansion would
//! abort instead of passing.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Output, Stdio};

/// The address space each command gets (`ulimit -v`, in KiB): far above what gimbal needs,
/// far below what the copied expansion would ask for.
const LIMIT_KIB: u32 = 1_000_000;

/// Runs gimbal with `args` under the limit, `stdin` fed to it.
fn limited(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {LIMIT_KIB} && exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_gimbal"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("sh runs");
    child
        .stdin
        .take()
        .expect("a pipe")
        .write_all(stdin.as_bytes())
        .expect("the keys are written");
    child.wait_with_output().expect("gimbal finishes")
}

/// The skeleton lesson with the multiplying defs in place of its own.
fn write_lessons(dir: &Path) -> String {
    let mut defs = String::from("[defs]\nR = \"rot_x(theta)\"\nd0 = \"theta\"\n");
    for i in 1..16 {
        let uses = vec![format!("d{}", i - 1); 8].join(" + ");
        defs.push_str(&format!("d{i} = \"{uses}\"\n"));
    }
    let text = gimbal::lesson::skeleton::lesson("defs-multiply")
        .replace("[defs]\nR = \"rot_x(theta)\"\n", &defs);
    assert!(text.contains("d15 = "), "the defs are in place");
    assert!(text.len() < 8192, "a small lesson: {} bytes", text.len());
    let path = dir.join("defs-multiply.toml");
    std::fs::write(&path, text).expect("the lesson is written");
    path.display().to_string()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const REFUSED: &str =
    "def 'd5': the defs would expand to 74894 syntax-tree nodes, more than the 50000 allowed";

#[test]
fn defs_that_multiply_are_refused_under_a_memory_limit() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let file = write_lessons(dir.path());
    let lessons = dir.path().display().to_string();
    let progress = dir.path().join("progress.toml").display().to_string();

    // The limit leaves gimbal room for its ordinary work.
    // (In a folder of its own: `--lessons` reads subfolders too.)
    let skeleton = tempfile::tempdir().expect("a temporary directory");
    let ok = skeleton.path().join("ok.toml");
    std::fs::write(&ok, gimbal::lesson::skeleton::lesson("ok")).expect("written");
    let o = limited(&["check", &ok.display().to_string()], "");
    assert!(o.status.success(), "{}", stderr(&o));

    let o = limited(&["check", &file], "");
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).starts_with(&format!("{file}:36:6: {REFUSED}")),
        "{}",
        stderr(&o)
    );

    let o = limited(
        &["--lessons", &lessons, "--progress", &progress, "list"],
        "",
    );
    assert!(stderr(&o).contains(REFUSED), "{}", stderr(&o));
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));

    let o = limited(
        &[
            "--lessons",
            &lessons,
            "--progress",
            &progress,
            "replay",
            "--keys",
            "-",
        ],
        "Enter",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let screen = String::from_utf8_lossy(&o.stdout);
    // The tutor lists the lesson as one that could not be loaded, and does not open it.
    assert!(screen.contains("could not be"), "{screen}");
    assert!(screen.contains("There are no lessons to show"), "{screen}");
}
