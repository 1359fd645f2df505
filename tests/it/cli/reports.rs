//! The reports of `gimbal check` and `gimbal test` are never green on a broken lesson: a
//! lesson that does not load or that `check` rejects is an error in every format (with
//! file:line:col), a wrong verdict says what was expected and what was got, and the JUnit
//! XML validates against the common Ant/Jenkins schema (tests/fixtures/junit.xsd, with
//! `xmllint`, which `.ci/run` installs).

use std::path::Path;
use std::process::{Command, Output};

fn gimbal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(args)
        .output()
        .expect("gimbal runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Validates a JUnit document against the vendored schema; fails (never passes quietly)
/// when xmllint is missing.
fn assert_valid_junit(xml: &str) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let file = dir.path().join("report.xml");
    std::fs::write(&file, xml).expect("the report is written");
    let schema = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/junit.xsd");
    let o = Command::new("xmllint")
        .arg("--noout")
        .arg("--schema")
        .arg(&schema)
        .arg(&file)
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "xmllint is needed to validate the JUnit reports ({e}): install libxml2-utils \
                 (apt-get install -y libxml2-utils), as .ci/run does"
            )
        });
    assert!(
        o.status.success(),
        "the JUnit report does not validate:\n{}\n{xml}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// A lesson directory: a TOML syntax error, a lesson `check` rejects (a false claim), and
/// a lesson whose test expects a message the verdict does not have.
fn broken_dir(dir: &Path) -> (String, String, String) {
    let copy = |from: &str, to: &str| {
        let path = dir.join(to);
        std::fs::copy(Path::new("tests/broken_lessons").join(from), &path).expect("copied");
        path.display().to_string()
    };
    let bad = copy("bad_toml.toml", "a-bad-toml.toml");
    let claim = copy("false_claim.toml", "b-false-claim.toml");
    let text = gimbal::lesson::skeleton::lesson("wrong-message")
        .replace("message = \"the other way\"", "message = \"turn about y\"")
        .replace("order = 1000", "order = 1001");
    let message = dir.join("c-wrong-message.toml");
    std::fs::write(&message, text).expect("written");
    (bad, claim, message.display().to_string())
}

#[test]
fn test_reports_broken_lessons_as_errors_in_every_format() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (bad, claim, message) = broken_dir(dir.path());
    let d = dir.path().display().to_string();

    // JUnit: an <error> per lesson that fails to load or check, a <failure> that says
    // what was expected and what was got.
    let o = gimbal(&["test", "--format", "junit", &d]);
    assert_eq!(o.status.code(), Some(1));
    let x = stdout(&o);
    assert_valid_junit(&x);
    assert!(
        x.contains(&format!(
            "<error type=\"load\" message=\"unexpected key or value, expected newline, `#`\">{bad}:7:14: "
        )),
        "{x}"
    );
    assert!(
        x.contains(
            "<error type=\"check\" message=\"step &apos;first&apos; claim 1: claim does not hold"
        ),
        "{x}"
    );
    assert!(x.contains(&format!(">{claim}:39:21: step")), "{x}");
    assert!(
        x.contains(&format!(
            "expected: incorrect, a message containing &quot;turn about y&quot;\ngot: incorrect, the message &quot;Your formula differs from the answer at θ = -29.07°: yours gives [0, 0.873986, 0.485951, 0] there (component 3 is wrong). That turns the other way: a positive θ about x takes y towards z.&quot;\nat {message}:65</failure>"
        )),
        "{x}"
    );
    let head = x.lines().nth(1).expect("a testsuites line");
    assert!(
        head.starts_with("<testsuites name=\"gimbal\" tests=\""),
        "{head}"
    );
    assert!(
        head.contains(" failures=\"1\" errors=\"2\" time=\""),
        "{head}"
    );
    for suite in x
        .lines()
        .filter(|l| l.trim_start().starts_with("<testsuite "))
    {
        assert!(suite.contains(" skipped=\"0\" time=\""), "{suite}");
    }

    // JSON: the same, as "status": "error" entries.
    let o = gimbal(&["test", "--format", "json", &d]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON");
    assert_eq!(v["status"], "error");
    assert_eq!(
        (v["errors"].as_u64(), v["failed"].as_u64()),
        (Some(2), Some(1))
    );
    let tests = v["tests"].as_array().expect("tests");
    let errors: Vec<_> = tests.iter().filter(|t| t["status"] == "error").collect();
    assert_eq!(errors.len(), 2);
    assert_eq!(errors[0]["path"], bad.as_str());
    assert_eq!(
        (errors[0]["line"].as_u64(), errors[0]["col"].as_u64()),
        (Some(7), Some(14))
    );
    assert_eq!(errors[1]["path"], claim.as_str());
    assert_eq!(errors[1]["line"], 39);
    let failed: Vec<_> = tests.iter().filter(|t| t["status"] == "fail").collect();
    assert_eq!(failed.len(), 1);
    assert_ne!(failed[0]["expected"], failed[0]["got"]);
    assert_eq!(failed[0]["line"], 65);

    // Text: file:line:col for problems, file:line for failed tests, and the counts.
    let o = gimbal(&["test", &d]);
    assert_eq!(o.status.code(), Some(1));
    let out = stdout(&o);
    assert!(
        out.contains(&format!("{bad}:7:14: unexpected key or value")),
        "{out}"
    );
    assert!(
        out.contains(&format!("{claim}:39:21: step 'first' claim 1")),
        "{out}"
    );
    assert!(
        out.contains(&format!(
            "{message}:65: wrong-message/first/first-exercise: input `vector(0, cos(theta), -sin(theta))`: expected the message to contain \"turn about y\""
        )),
        "{out}"
    );
    let last = out.lines().last().expect("a summary");
    assert!(last.contains(" passed, 1 failed, 2 errors ("), "{last}");
}

#[test]
fn check_reports_in_text_json_and_junit() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (bad, claim, message) = broken_dir(dir.path());
    let d = dir.path().display().to_string();

    let o = gimbal(&["check", "--format", "junit", &d]);
    assert_eq!(o.status.code(), Some(1));
    let x = stdout(&o);
    assert_valid_junit(&x);
    assert!(x.contains(&format!(">{bad}:7:14: ")), "{x}");
    assert!(x.contains(&format!(">{claim}:39:21: ")), "{x}");
    // In `check`, a failing scripted test is a problem of its lesson.
    assert!(x.contains(&format!(">{message}:65:")), "{x}");
    assert!(x.contains(" failures=\"0\" errors=\"3\""), "{x}");

    let o = gimbal(&["check", "--format", "json", &d]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON");
    assert_eq!(v["status"], "error");
    assert_eq!(v["errors"], 3);

    let o = gimbal(&["check", "--format", "text", &d]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains(&format!("{bad}:7:14: ")), "{err}");
    assert!(
        err.ends_with("3 problems in 3 lessons in 1 folder\n"),
        "{err}"
    );
}

#[test]
fn a_file_that_is_not_utf8_is_an_error_in_the_report() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let file = dir.path().join("latin1.toml");
    std::fs::write(&file, b"id = \"x\"\ntitle = \"caf\xe9\"\n").expect("written");
    let f = file.display().to_string();
    let o = gimbal(&["test", "--format", "junit", &f]);
    assert_eq!(o.status.code(), Some(1));
    let x = stdout(&o);
    assert_valid_junit(&x);
    assert!(
        x.contains(&format!("<error type=\"load\" message=\"the file is not UTF-8 text here (lessons are UTF-8)\">{f}:2:13: ")),
        "{x}"
    );
}

#[test]
fn the_shipped_lessons_report_green_and_valid() {
    for command in ["check", "test"] {
        let o = gimbal(&[command, "--format", "junit"]);
        assert!(o.status.success(), "{command}");
        let x = stdout(&o);
        assert_valid_junit(&x);
        assert!(x.contains(" failures=\"0\" errors=\"0\""), "{command}");
        let o = gimbal(&[command, "--format", "json"]);
        let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON");
        assert_eq!(v["status"], "pass", "{command}");
        assert_eq!(v["errors"], 0);
    }
}

/// Control characters in a lesson (here a test input with ESC and BEL) cannot appear in
/// XML 1.0 even as character references: the JUnit report shows them as `\u{1b}` and
/// stays valid.
#[test]
fn control_characters_keep_the_junit_report_valid() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let text = gimbal::lesson::skeleton::lesson("controls").replace(
        "  { input = \"1\", expect = \"invalid\" },",
        "  { input = \"1\", expect = \"invalid\" },\n  { input = \"\\u001b]0;PWNED\\u0007\", expect = \"incorrect\" },",
    );
    let file = dir.path().join("controls.toml");
    std::fs::write(&file, text).expect("written");
    let o = gimbal(&["test", "--format", "junit", &file.display().to_string()]);
    let x = stdout(&o);
    assert_valid_junit(&x);
    assert!(x.contains("input: \\u{1b}]0;PWNED\\u{7}"), "{x}");
    assert!(!x.contains('\u{1b}'), "{x}");
}

#[test]
fn test_names_are_stable_and_carry_file_and_line() {
    // An exercise with its own data: the names and the JSON input carry no drawn numbers,
    // the line or decorations, and are the same under another class secret.
    let run = |secret: Option<&str>, format: &str| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_gimbal"));
        c.args(["test", "--format", format, "lessons/03-scale.toml"]);
        if let Some(s) = secret {
            c.env("GIMBAL_CLASS_SECRET", s);
        }
        stdout(&c.output().expect("gimbal runs"))
    };
    let x = run(None, "junit");
    assert_valid_junit(&x);
    assert!(
        x.contains(
            "name=\"scale/matrix/s-matrix test 1 variant 0\" file=\"lessons/03-scale.toml\" line=\""
        ),
        "{x}"
    );
    assert!(
        x.contains("name=\"check\" file=\"lessons/03-scale.toml\""),
        "{x}"
    );
    let names = |x: &str| -> Vec<String> {
        x.lines()
            .filter_map(|l| l.split("name=\"").nth(1))
            .map(|l| l.split('"').next().unwrap_or_default().to_string())
            .collect()
    };
    assert!(
        names(&x)
            .iter()
            .all(|n| !n.contains('[') && !n.contains(':')),
        "{x}"
    );
    let dir = tempfile::tempdir().expect("a temporary directory");
    let secret = dir.path().join("secret");
    std::fs::write(&secret, "another class").expect("written");
    assert_eq!(
        names(&run(Some(&secret.display().to_string()), "junit")),
        names(&x)
    );
    let v: serde_json::Value = serde_json::from_str(&run(None, "json")).expect("JSON");
    let tests = v["tests"].as_array().expect("tests");
    let drawn = tests
        .iter()
        .find(|t| t["exercise"] == "s-matrix")
        .expect("a test of s-matrix");
    assert_eq!(drawn["variant"], 0);
    assert_eq!(drawn["test"], 1);
    assert!(
        !drawn["input"].as_str().unwrap().contains("variant"),
        "{drawn}"
    );
}
