//! `gimbal class` over a folder of progress files, as an instructor runs it: what each
//! student did, the class's common mistakes, CSV that spreadsheets read (Korean names too),
//! and files that cannot be used left exactly as they are.

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn gimbal(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(args)
        .env_remove("GIMBAL_STUDENT")
        .env_remove("GIMBAL_PROGRESS")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("gimbal runs");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(stdin.as_bytes())
        .unwrap();
    child.wait_with_output().unwrap()
}

/// The student's own answer to the shear angle exercise, in radians (the answer key's).
fn answer(student: &str) -> f64 {
    let o = gimbal(
        &[
            "exercise",
            "shear/slide-left",
            "--student",
            student,
            "--json",
        ],
        "",
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let key: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    key["answer"]["value"].as_f64().unwrap()
}

/// A student answers the shear angle exercise wrong (degrees as radians), then right.
fn session(dir: &std::path::Path, student: &str) {
    let file = dir.join(format!("{student}.toml"));
    let theta = answer(student);
    let keys = format!(
        "<open shear/slide-left> \"{:?}\" Enter <C-u> \"{theta:?}\" Enter",
        theta.to_degrees()
    );
    let keys = keys.as_str();
    let o = gimbal(
        &[
            "replay",
            "--keys",
            "-",
            "--progress",
            &file.display().to_string(),
            "--student",
            student,
        ],
        keys,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn the_report_shows_each_student_and_the_classs_mistakes() {
    let dir = tempfile::tempdir().unwrap();
    session(dir.path(), "kim");
    session(dir.path(), "김민수");
    let broken = dir.path().join("broken.toml");
    let bytes = b"format_version = 2\nattempts = \"three\"\n";
    std::fs::write(&broken, bytes).unwrap();
    let before: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();

    let path = dir.path().display().to_string();
    let o = gimbal(
        &["class", &path, "--format", "json", "--lesson", "shear"],
        "",
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let students: Vec<&str> = r["students"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["student"].as_str().unwrap())
        .collect();
    assert_eq!(students, ["kim", "김민수"]);
    assert_eq!(r["students"][0]["solved_alone"], 1);
    assert_eq!(r["students"][0]["tries"], 2);
    let slide = r["exercises"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["exercise"] == "slide-left")
        .unwrap();
    assert_eq!(
        (slide["solved"].as_u64(), slide["median_tries"].as_f64()),
        (Some(2), Some(2.0))
    );
    assert_eq!(slide["mistakes"][0]["mistake"], "degrees_as_radians");
    assert_eq!(slide["mistakes"][0]["count"], 2);
    assert_eq!(r["unreadable"][0]["path"], "broken");
    assert!(String::from_utf8_lossy(&o.stderr).contains("broken skipped"));

    // CSV (RFC 4180, the csv crate) reads back, Korean names and all; --bom for spreadsheets.
    let o = gimbal(
        &[
            "class", &path, "--format", "csv", "--lesson", "shear", "--bom",
        ],
        "",
    );
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.starts_with('\u{feff}'));
    let mut reader = csv::Reader::from_reader(text.trim_start_matches('\u{feff}').as_bytes());
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(&rows[1][0], "김민수");
    assert_eq!(&rows[1][1], "shear");

    // The table is the default.
    let o = gimbal(&["class", &path], "");
    assert!(String::from_utf8_lossy(&o.stdout).contains("degrees_as_radians ×2"));

    // Nothing was changed or added beside the files.
    assert_eq!(std::fs::read(&broken).unwrap(), bytes);
    let after: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(before, after);
}
