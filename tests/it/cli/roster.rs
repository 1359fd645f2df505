//! `gimbal roster` edits the lab's roster in place (comments kept, bad edits refused), and
//! `gimbal class --roster` lists every student of it, those without progress as never
//! connected.

use std::process::Output;

use crate::common::run::{self, all_text as text};
use crate::common::ssh::key;

fn gimbal(args: &[&str]) -> Output {
    run::gimbal(args)
        .env("LANG", "C.UTF-8")
        .output()
        .expect("gimbal runs")
}

/// The public key of seed `seed`, as a roster line writes it.
fn line(seed: u8) -> String {
    key(seed).public_key().to_openssh().unwrap()
}

#[test]
fn a_key_enrolled_under_the_wrong_id_is_moved_keeping_the_comments() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("students.toml");
    std::fs::write(
        &file,
        format!(
            "# class of 2026 (the instructor's notes)\n[[student]]\nid = \"kim\" # 김민수\nkeys = [\"{}\"]\n\n[[student]]\nid = \"lee\"\nname = \"Lee\"\n",
            line(1)
        ),
    )
    .unwrap();
    let f = file.display().to_string();
    let pub_file = dir.path().join("id.pub");
    std::fs::write(&pub_file, format!("{} lee@laptop\n", line(1))).unwrap();
    // The same key under a second id: refused, the file as it was.
    let before = std::fs::read_to_string(&file).unwrap();
    let refused = gimbal(&[
        "roster",
        "--file",
        &f,
        "add-key",
        "lee",
        &pub_file.display().to_string(),
    ]);
    assert_eq!(refused.status.code(), Some(2), "{}", text(&refused));
    assert!(
        text(&refused).contains("is not changed"),
        "{}",
        text(&refused)
    );
    assert_eq!(std::fs::read_to_string(&file).unwrap(), before);
    // Moved: removed from kim, added to lee.
    let removed = gimbal(&["roster", "--file", &f, "remove-key", &line(1)]);
    assert!(removed.status.success(), "{}", text(&removed));
    assert!(
        text(&removed).contains("removed from 'kim'"),
        "{}",
        text(&removed)
    );
    let added = gimbal(&[
        "roster",
        "--file",
        &f,
        "add-key",
        "lee",
        &pub_file.display().to_string(),
    ]);
    assert!(added.status.success(), "{}", text(&added));
    let after = std::fs::read_to_string(&file).unwrap();
    assert!(
        after.starts_with("# class of 2026 (the instructor's notes)\n"),
        "{after}"
    );
    assert!(after.contains("id = \"kim\" # 김민수"), "{after}");
    let list = gimbal(&["roster", "--file", &f, "list"]);
    let listed = text(&list);
    assert!(listed.contains("kim: 0 keys"), "{listed}");
    assert!(
        listed.contains("lee (Lee): 1 keys") && listed.contains("SHA256:"),
        "{listed}"
    );
    assert!(
        gimbal(&["roster", "--file", &f, "add-key", "Not An Id", &line(2)])
            .status
            .code()
            == Some(2)
    );
    // A bad roster is listed as bad, with its place.
    std::fs::write(&file, "[[student]]\nid = \"a\"\n[[student]]\nid = \"a\"\n").unwrap();
    let bad = gimbal(&["roster", "--file", &f, "list"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(text(&bad).contains("students.toml:4:6"), "{}", text(&bad));
}

#[test]
fn the_class_report_lists_every_roster_student() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("students.toml");
    std::fs::write(
        &file,
        "[[student]]\nid = \"kim\"\n\n[[student]]\nid = \"lee\"\nname = \"Lee\"\n\n[[student]]\nid = \"prof\"\ninstructor = true\n",
    )
    .unwrap();
    let progress = dir.path().join("progress");
    std::fs::create_dir(&progress).unwrap();
    let lesson =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/rotation-z.toml");
    let lesson = lesson.display().to_string();
    let out = gimbal(&[
        "--lessons",
        &lesson,
        "class",
        &progress.display().to_string(),
        "--roster",
        &file.display().to_string(),
    ]);
    let table = text(&out);
    assert!(out.status.success(), "{table}");
    assert!(table.contains("kim") && table.contains("lee"), "{table}");
    assert!(table.contains("never connected"), "{table}");
    assert!(
        !table.contains("prof"),
        "instructors are not students: {table}"
    );
    let csv = gimbal(&[
        "--lessons",
        &lesson,
        "class",
        &progress.display().to_string(),
        "--roster",
        &file.display().to_string(),
        "--format",
        "csv",
    ]);
    assert!(
        text(&csv).contains("lee,rotation-z,never_connected"),
        "{}",
        text(&csv)
    );
}
