//! `gimbal check --shortcuts`: the search finds the shortcuts planted back into shipped
//! exercises (each one's fix undone), reports them with their place in every format, takes
//! `shortcut_ok` declarations, and finds none in the shipped exercises.

use std::path::PathBuf;
use std::process::Output;

use crate::common::run::{self, text};

/// The fix of pure-product (forbidding the product it asks for by hand).
const PURE_PRODUCT_FIX: &str = "allow = [\"cross\", \"dot\"]\nforbid = [\"quat * quat\"]\n";

fn gimbal(args: &[&str]) -> Output {
    run::gimbal(args).output().expect("gimbal runs")
}

/// The shipped lesson `file` with `from` replaced by `to` (which must be there), written
/// into `dir`.
fn planted(dir: &tempfile::TempDir, file: &str, from: &str, to: &str) -> PathBuf {
    let source = std::fs::read_to_string(format!("lessons/{file}")).unwrap();
    assert!(source.contains(from), "{file} no longer has {from:?}");
    let path = dir.path().join(file);
    std::fs::write(&path, source.replacen(from, to, 1)).unwrap();
    path
}

/// The shortcut entries of a JSON report: (line, message).
fn shortcuts(o: &Output) -> Vec<(u64, String)> {
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).expect("a JSON report");
    report["tests"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|t| t["name"] == "shortcut")
        .map(|t| {
            (
                t["line"].as_u64().unwrap(),
                t["message"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

#[test]
fn the_planted_shortcuts_are_found_with_their_place() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (
            "08-arbitrary-axis.toml",
            "arbitrary-axis/undo-alignment",
            "forbid = [\"inverse\", \"transpose\"]\n",
            "`inverse(align({u}))`",
        ),
        (
            "10-quaternions.toml",
            "quaternions/pure-product",
            PURE_PRODUCT_FIX,
            "`quat({m}, 0) * quat({n}, 0)`",
        ),
    ];
    for (file, exercise, fix, shortcut) in cases {
        let path = planted(&dir, file, fix, "");
        let o = gimbal(&[
            "check",
            "--shortcuts",
            "--exercise",
            exercise,
            "--format",
            "json",
            path.to_str().unwrap(),
        ]);
        assert!(
            !o.status.success(),
            "{exercise}: a shortcut fails the check"
        );
        let found = shortcuts(&o);
        let hit = found
            .iter()
            .find(|(_, m)| m.contains(shortcut))
            .unwrap_or_else(|| panic!("{exercise}: {shortcut} not found in {found:?}"));
        // At the exercise's id, in every variant `gimbal test` runs, naming what it uses.
        let source = std::fs::read_to_string(&path).unwrap();
        let id = exercise.split('/').nth(1).unwrap();
        let line = source
            .lines()
            .position(|l| l == format!("id = \"{id}\""))
            .unwrap()
            + 1;
        assert_eq!(hit.0 as usize, line, "{exercise}: {}", hit.1);
        assert!(hit.1.contains("every variant (0 to 3)"), "{}", hit.1);
        assert!(hit.1.contains("shortcut_ok"), "{}", hit.1);
        let summary = text(&o.stderr);
        assert!(summary.contains("shortcut search: "), "{summary}");
        assert!(summary.contains("in 1 exercise,"), "{summary}");
    }
    // The answer's own product is the shortcut of pure-product; the operation is named.
    let path = planted(&dir, "10-quaternions.toml", PURE_PRODUCT_FIX, "");
    let o = gimbal(&[
        "check",
        "--shortcuts",
        "--exercise",
        "quaternions/pure-product",
        path.to_str().unwrap(),
    ]);
    let err = text(&o.stderr);
    assert!(
        err.contains("10-quaternions.toml:")
            && err.contains("exercise 'pure-product': shortcut `quat({m}, 0) * quat({n}, 0)` (the answer formula)")
            && err.contains("it uses quat * quat"),
        "{err}"
    );
}

/// A component read off the product of a builder and the data, three deep: with its
/// `forbid` taken out, shear/shift-formula accepts the shift read off H_xy(θ) applied to a
/// point at height py (found by hand as a student before the search built such candidates).
#[test]
fn a_component_of_a_builder_applied_to_the_data_is_found() {
    let dir = tempfile::tempdir().unwrap();
    let path = planted(
        &dir,
        "04-shear.toml",
        "# The matrix this step leads to would read the shift off for the student.\nforbid = [\"shear_xy\", \"shear\"]\n",
        "",
    );
    let o = gimbal(&[
        "check",
        "--shortcuts",
        "--exercise",
        "shear/shift-formula",
        "--format",
        "json",
        path.to_str().unwrap(),
    ]);
    assert!(!o.status.success(), "a shortcut fails the check");
    let found = shortcuts(&o);
    assert!(
        found.iter().any(|(_, m)| m
            .contains("shortcut `(shear_xy(θ) * point(0, py, 0)).x` (a component read off a function of the data)")
            && m.contains("it uses mat4 * vec4, shear_xy")),
        "{found:?}"
    );
    // The shipped exercise forbids the builder: nothing to read it off.
    let o = gimbal(&["check", "--shortcuts", "--exercise", "shear/shift-formula"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
}

#[test]
fn a_declared_shortcut_is_not_reported_and_a_stale_declaration_is() {
    let dir = tempfile::tempdir().unwrap();
    let declared = "forbid = [\"inverse\"]\nshortcut_ok = [{ input = \"transpose(align({u}))\", why = \"the transpose of a rotation is its inverse: knowing it is the point\" }, { input = \"align({u})\", why = \"stale\" }]\n";
    let path = planted(
        &dir,
        "08-arbitrary-axis.toml",
        "forbid = [\"inverse\", \"transpose\"]\n",
        declared,
    );
    let o = gimbal(&[
        "check",
        "--shortcuts",
        "--exercise",
        "arbitrary-axis/undo-alignment",
        "--format",
        "json",
        path.to_str().unwrap(),
    ]);
    let found = shortcuts(&o);
    assert!(
        !found.iter().any(|(_, m)| m.contains("shortcut `transpose")),
        "{found:?}"
    );
    assert!(
        found
            .iter()
            .any(|(_, m)| m.contains("shortcut_ok `align({u})` is not accepted by the grader")),
        "{found:?}"
    );
}

#[test]
fn the_shipped_exercises_have_none_and_junit_names_the_stage() {
    for exercise in ["arbitrary-axis/undo-alignment", "quaternions/pure-product"] {
        let o = gimbal(&["check", "--shortcuts", "--exercise", exercise]);
        let err = text(&o.stderr);
        assert!(o.status.success(), "{exercise}: {err}");
        assert!(
            err.contains("shortcut search: 0 findings in 1 exercise"),
            "{err}"
        );
    }
    let dir = tempfile::tempdir().unwrap();
    let path = planted(&dir, "10-quaternions.toml", PURE_PRODUCT_FIX, "");
    let o = gimbal(&[
        "check",
        "--shortcuts",
        "--exercise",
        "quaternions/pure-product",
        "--format",
        "junit",
        path.to_str().unwrap(),
    ]);
    let xml = text(&o.stdout);
    assert!(
        xml.contains("<testcase classname=\"quaternions\" name=\"shortcut: "),
        "{xml}"
    );
    assert!(xml.contains("<error type=\"shortcut\""), "{xml}");
}

#[test]
fn exercise_names_one_that_exists() {
    let o = gimbal(&["check", "--shortcuts", "--exercise", "quaternions"]);
    assert!(!o.status.success());
    assert!(text(&o.stderr).contains("--exercise takes LESSON/EXERCISE"));
    let o = gimbal(&["check", "--shortcuts", "--exercise", "quaternions/no-such"]);
    assert!(!o.status.success());
    assert!(
        text(&o.stderr).contains("no exercise quaternions/no-such to search"),
        "{}",
        text(&o.stderr)
    );
    // Without --shortcuts there is nothing to search.
    let o = gimbal(&["check", "--exercise", "quaternions/pure-product"]);
    assert!(!o.status.success());
}
