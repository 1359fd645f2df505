//! `gimbal replay` at sizes past the drawn area's cap, under an address-space limit: the
//! screen is printed at the terminal's size (rows past the cap blank), in bounded memory.

use std::path::Path;
use std::process::{Command, Stdio};

/// The address space the child may use, in KiB; the uncapped 4000x2000 replay took 1.13 GB.
const LIMIT_KB: u64 = 512 * 1024;

fn replay_limited(size: &str, keys: &str) -> std::process::Output {
    let lesson = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/rotation-z.toml");
    let mut child = Command::new("bash")
        .arg("-c")
        .arg(format!("ulimit -v {LIMIT_KB}; exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_gimbal"))
        .arg("--lessons")
        .arg(lesson)
        .args(["replay", "--size", size, "--keys", "-"])
        .env_remove("GIMBAL_PROGRESS")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("bash runs gimbal");
    use std::io::Write;
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(keys.as_bytes())
        .expect("the keys");
    child.wait_with_output().expect("gimbal ends")
}

#[test]
fn replay_at_huge_sizes_prints_the_capped_screen_in_bounded_memory() {
    for (size, rows) in [("4000x2000", 2000), ("65535x65535", 65535)] {
        let out = replay_limited(size, "Enter n <resize 65535x3000> l");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{size}: {stderr}");
        let screen = String::from_utf8_lossy(&out.stdout);
        let lines: Vec<&str> = screen.lines().collect();
        assert_eq!(lines.len(), 3000, "{size}: the last resize's rows");
        assert!(lines[0].contains("Step 2/5"), "{size}: {}", lines[0]);
        assert!(lines[200..].iter().all(|l| l.is_empty()), "{size}");
        let out = replay_limited(size, "");
        let screen = String::from_utf8_lossy(&out.stdout);
        assert_eq!(screen.lines().count(), rows, "{size}");
        assert!(screen.contains("Lesson map"), "{size}");
    }
}
