//! The command line, run as a student, an instructor or CI would: output and exit codes.

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn gimbal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(args)
        .env_remove("GIMBAL_LESSONS")
        .env_remove("TERM")
        .stdin(Stdio::null())
        .output()
        .expect("gimbal runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn eval_prints_values_readably_and_as_json() {
    let o = gimbal(&["eval", "rot_z(90deg) * point(1, 0, 0)"]);
    assert!(o.status.success());
    assert_eq!(stdout(&o), "[0, 1, 0, 1]\n");
    let o = gimbal(&["eval", "identity(3)"]);
    assert_eq!(stdout(&o), "⎡ 1  0  0 ⎤\n⎢ 0  1  0 ⎥\n⎣ 0  0  1 ⎦\n");
    let o = gimbal(&["eval", "--json", "translate(1, 2, 3)"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["type"], "mat4");
    assert_eq!(v["value"][0][3], 1.0);
    assert_eq!(v["value"][2][3], 3.0);
    let o = gimbal(&["eval", "--json", "quat_axis_angle([0, 0, 1], pi)"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["type"], "quat");
    assert_eq!(v["value"][3], (std::f64::consts::FRAC_PI_2).cos());
    let o = gimbal(&["eval", "--let", "theta=30deg", "sin(theta)"]);
    assert_eq!(stdout(&o), "0.5\n");
}

#[test]
fn eval_errors_show_a_caret_and_fail() {
    let o = gimbal(&["eval", "1 + * 2"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        String::from_utf8_lossy(&o.stderr),
        "1 + * 2\n  ^ missing operand after '+'\n"
    );
    let o = gimbal(&["eval", "--json", "1/0"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        stdout(&o),
        "{\"error\":\"division by zero\",\"span\":[0,3]}\n"
    );
}

#[test]
fn eval_reads_lines_from_stdin_and_continues_past_errors() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(["eval", "--json", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(b"1 + 1\nroz(1)\ndot([1, 0, 0], [0.5, 0, 0])\n")
        .unwrap();
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(1), "one line failed");
    let lines: Vec<serde_json::Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 3);
    assert_eq!(lines[0]["value"], 2.0);
    assert_eq!(
        lines[1]["error"],
        "unknown function 'roz' — did you mean rot_z?"
    );
    assert_eq!(lines[2]["value"], 0.5);
}

#[test]
fn judge_reports_verdict_interpretation_and_diagnosis() {
    let o = gimbal(&[
        "judge",
        "--expect",
        "rot_z(30deg)",
        "--json",
        "rot_z(-30deg)",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["status"], "incorrect");
    assert_eq!(v["interpreted"], "rot_z(-30°)");
    assert_eq!(v["diagnosis"], "rotation_transposed");
    assert_eq!(v["wrong_entries"], serde_json::json!([[0, 1], [1, 0]]));
    let o = gimbal(&[
        "judge",
        "--expect",
        "cos(theta)",
        "--kind",
        "formula",
        "--var",
        "theta=-3..3",
        "1 - 2*sin(theta/2)^2",
    ]);
    assert!(o.status.success());
    assert!(stdout(&o).starts_with("correct\ninterpreted as: 1 - 2 * sin(θ / 2) ^ 2\n"));
    let o = gimbal(&[
        "judge",
        "--expect",
        "quat(0, 0, 0.6, 0.8)",
        "--kind",
        "rotation",
        "quat(0, 0, -0.6, -0.8)",
    ]);
    assert!(o.status.success());
    let o = gimbal(&["judge", "--expect", "1 +", "2"]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "a broken --expect is a usage error"
    );
}

#[test]
fn check_and_test_pass_on_the_shipped_lessons() {
    // With `--require-lang ko` (everything `check` does, and every text a student sees in
    // Korean too): CI's one run of it (`.ci/run` no longer repeats it, nor `gimbal test`),
    // and one full check fewer (4–5 s of CPU in the debug build) than a plain `check` here
    // and the Korean one in the test below.
    let o = gimbal(&["check", "--require-lang", "ko"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        stdout(&o).trim(),
        "18 lessons in 1 folder checked, no problems"
    );
    let o = gimbal(&["test"]);
    assert!(o.status.success());
    let out = stdout(&o);
    let last = out.lines().last().unwrap();
    assert!(
        last.ends_with(" passed, 0 failed, 0 errors (18 lessons in 1 folder)"),
        "{last}"
    );
}

/// A CI step pointed at no lessons (an empty directory, a wrong path) fails: it must not
/// pass on nothing.
#[test]
fn check_and_test_fail_when_there_are_no_lessons() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let empty = dir.path().display().to_string();
    for command in ["check", "test"] {
        let o = gimbal(&[command, &empty]);
        assert_eq!(o.status.code(), Some(1), "{command}");
        assert_eq!(
            String::from_utf8_lossy(&o.stderr).trim(),
            "gimbal: no lessons found in the paths given: nothing to check"
        );
    }
}

#[test]
fn check_fails_with_compiler_style_output_on_broken_lessons() {
    let o = gimbal(&["check", "tests/broken_lessons"]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains(
        "tests/broken_lessons/false_claim.toml:39:21: step 'first' claim 1: claim does not hold"
    ));
    assert!(
        err.lines()
            .last()
            .unwrap()
            .ends_with("problems in 25 lessons in 2 folders"),
        "the subfolder same_order/ is read too"
    );
    // Forbidden functions: a name that is no function, a solution that uses what the answer
    // may not, and no test showing the refusal.
    for says in [
        "forbidden_in_solution.toml:27:11: step 'first' exercise 'build-rz' forbid: 'rotz_by_hand' is not a function",
        "solution: $rot_z(theta)$ uses rot_z, which the exercise does not take in an answer",
        "forbids rot_z, rotz_by_hand but no test shows it",
        // Texts of an exercise with its own data that write one student's numbers.
        "literal_data.toml:19:11: step 'first' exercise 'turn' prompt: writes 60°, one student's value of the given 'phi'; write {phi}",
        "hint 1: writes (2, 3, 6), one student's value of the given 'u'",
        "solution: writes 3, one student's value of the given 'w'",
        // In the same run as its texts' problems: the lesson's false claim.
        "literal_data.toml:14:21: step 'first' claim 1: claim does not hold",
    ] {
        assert!(err.contains(says), "{says}\n{err}");
    }
}

#[test]
fn check_require_lang_ko_refuses_a_text_without_korean_or_copied_from_the_english() {
    let fixture = "tests/broken_lessons/not_in_korean.toml";
    let o = gimbal(&["check", fixture]);
    assert!(
        o.status.success(),
        "it is a good lesson otherwise: {}",
        stderr(&o)
    );
    let o = gimbal(&["check", "--require-lang", "ko", fixture]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    for says in [
        "not_in_korean.toml:7:18: summary: the Korean text has no Hangul: \"One sentence on what the student learns.\"",
        "not_in_korean.toml:24:15: step 'first' text: the Korean text has English words outside formulas and `code`: the",
        "not_in_korean.toml:27:13: step 'first' show label: no Korean text (write { en = \"…\", ko = \"…\" })",
        "not_in_korean.toml:33:10: exercise 'first-exercise' prompt: no Korean text",
        "4 problems in 1 lesson in 1 folder",
    ] {
        assert!(err.contains(says), "{says}\n{err}");
    }
    assert!(
        !err.contains("title"),
        "the title is in Korean, the θ label needs none: {err}"
    );
    // The shipped lessons are in Korean throughout: check_and_test_pass_on_the_shipped_lessons.
}

#[test]
fn test_reports_failures_in_text_json_and_junit() {
    let o = gimbal(&["test", "tests/broken_lessons/wrong_verdict.toml"]);
    assert_eq!(o.status.code(), Some(1));
    let out = stdout(&o);
    assert!(out.contains("wrong-verdict/first/first-exercise: input `vector(1, 0, 0)`: expected incorrect, got correct"));
    // The lesson's `check` passes (one case), two of its three tests pass.
    assert_eq!(
        out.lines().last(),
        Some("3 passed, 1 failed, 0 errors (1 lesson in 1 folder)")
    );
    let o = gimbal(&[
        "test",
        "--format",
        "json",
        "tests/broken_lessons/wrong_verdict.toml",
    ]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["status"], "fail");
    assert_eq!(v["failed"], 1);
    let failed: Vec<_> = v["tests"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|t| t["status"] == "fail")
        .collect();
    assert_eq!(failed[0]["input"], "vector(1, 0, 0)");
    assert_eq!(failed[0]["expected"], "incorrect");
    assert_eq!(failed[0]["got"], "correct");
    let o = gimbal(&[
        "test",
        "--format",
        "junit",
        "tests/broken_lessons/wrong_verdict.toml",
    ]);
    let x = stdout(&o);
    assert!(x.starts_with("<?xml"));
    assert!(
        x.contains("<testsuites name=\"gimbal\" tests=\"4\" failures=\"1\" errors=\"0\" time=\"")
    );
    assert!(x.contains("<failure type=\"verdict\" message="));
}

#[test]
fn new_writes_a_skeleton_that_passes_check() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("my-topic.toml");
    let p = path.to_str().unwrap();
    let o = gimbal(&["new", "my-topic", "--output", p]);
    assert!(o.status.success());
    let o = gimbal(&["check", p]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(
        text.starts_with("#:schema ./lesson.schema.json\n"),
        "taplo finds the schema: {text}"
    );
    let schema = std::fs::read_to_string(dir.path().join("lesson.schema.json")).unwrap();
    assert_eq!(schema, stdout(&gimbal(&["schema"])), "written beside it");
    let again = gimbal(&["new", "my-topic", "--output", p]);
    assert_eq!(again.status.code(), Some(1), "never overwrites");
    assert_eq!(gimbal(&["new", "Bad Id"]).status.code(), Some(2));
}

#[test]
fn the_committed_json_schema_is_current() {
    let o = gimbal(&["schema"]);
    let committed = std::fs::read_to_string("lesson.schema.json").unwrap();
    assert_eq!(
        stdout(&o),
        committed,
        "regenerate with: cargo run -- schema > lesson.schema.json"
    );
    let v: serde_json::Value = serde_json::from_str(&committed).unwrap();
    assert_eq!(
        v["additionalProperties"], false,
        "unknown keys are rejected by editors too"
    );
}

#[test]
fn lessons_can_come_from_a_directory() {
    let o = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(["check"])
        .env("GIMBAL_LESSONS", "tests/broken_lessons")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    // One shipped lesson in a folder of its own: the option is what is tested, and a
    // `check` of all 18 lessons costs 4–5 s of CPU in the debug build (`gimbal check` and
    // `gimbal test` on the whole course run in `check_and_test_pass_on_the_shipped_lessons`).
    let dir = one_lesson();
    let o = gimbal(&["--lessons", &dir.path().display().to_string(), "check"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "1 lesson in 1 folder checked, no problems\n");
}

/// A temporary folder holding one shipped lesson (03-scale), for tests of where lessons
/// come from: a folder `check` reads in a tenth of a second where the whole course takes
/// seconds in the debug build.
fn one_lesson() -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("a temporary directory");
    std::fs::copy("lessons/03-scale.toml", dir.path().join("03-scale.toml")).unwrap();
    dir
}

#[test]
fn check_and_test_read_subfolders_and_fail_when_they_read_no_lesson() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let week2 = dir.path().join("week2");
    std::fs::create_dir_all(&week2).unwrap();
    let d = dir.path().display().to_string();
    for command in ["check", "test"] {
        let o = gimbal(&[command, &d]);
        assert_eq!(
            o.status.code(),
            Some(1),
            "{command}: nothing read is a failure"
        );
        assert!(stderr(&o).contains("no lessons found"), "{}", stderr(&o));
    }
    std::fs::copy("lessons/03-scale.toml", dir.path().join("03-scale.toml")).unwrap();
    std::fs::copy("lessons/04-shear.toml", week2.join("04-shear.toml")).unwrap();
    let o = gimbal(&["check", &d]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "2 lessons in 2 folders checked, no problems\n");
    let o = gimbal(&["test", &d]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).trim_end().ends_with("(2 lessons in 2 folders)"),
        "{}",
        stdout(&o)
    );
    // The tutor's `--lessons` reads the same way (the list shows both lessons).
    let o = gimbal(&["--lessons", &d, "check"]);
    assert_eq!(stdout(&o), "2 lessons in 2 folders checked, no problems\n");
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn eval_and_judge_take_a_leading_minus_as_part_of_the_expression() {
    let o = gimbal(&["eval", "-1+2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "1\n");
    let o = gimbal(&["eval", "-x", "--let", "x=2", "--json"]);
    assert_eq!(stdout(&o), "{\"type\":\"scalar\",\"value\":-2.0}\n");
    let o = gimbal(&[
        "judge",
        "-quat_axis_angle([0, 0, 1], 90deg)",
        "--expect",
        "quat_axis_angle([0, 0, 1], 90deg)",
        "--kind",
        "rotation",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = gimbal(&["judge", "--expect", "-1", "-1"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn eval_reads_the_notation_the_tutor_writes() {
    for (typed, value) in [
        ("√3/2", "0.866025"),
        ("1/√3", "0.57735"),
        ("|[3, 4, 0]|", "5"),
        ("‖[1, 2, 2]‖", "3"),
        ("3pi/4", "2.356194"),
        ("3π/4", "2.356194"),
        ("2(1 + 1)", "4"),
        ("2⁻¹", "0.5"),
        ("det(rot_z(1)ᵀ * rot_z(1)^T)", "1"),
        ("det(rot_x(2)⁻¹)", "1"),
        ("e", "2.718282"),
        ("2e-3", "0.002"),
        ("2e", "5.436564"),
        ("1 = 1", "true"),
    ] {
        let o = gimbal(&["eval", typed]);
        assert!(o.status.success(), "{typed}: {}", stderr(&o));
        assert_eq!(stdout(&o), format!("{value}\n"), "{typed}");
    }
}

#[test]
fn eval_messages_name_the_likely_mistake() {
    for (typed, says) in [
        ("cros([1, 0, 0], [0, 1, 0])", "did you mean cross?"),
        ("rotate_z(1)", "did you mean rot_z?"),
        ("ㅅ", "switch to English input (한/영)"),
        ("tan(90deg)", "tan θ is undefined at θ = 90°"),
    ] {
        let o = gimbal(&["eval", typed]);
        assert_eq!(o.status.code(), Some(1), "{typed}");
        assert!(stderr(&o).contains(says), "{typed}: {}", stderr(&o));
        assert!(!stderr(&o).contains("shear"), "{typed}: {}", stderr(&o));
    }
    // A variable named e (lessons 14, 16 and 17 have one) shadows Euler's number.
    let o = gimbal(&["eval", "--let", "e=2", "3e"]);
    assert_eq!(stdout(&o), "6\n");
    // Single letters written together are their product when each is a name (issue 27).
    let o = gimbal(&["eval", "--let", "x=1", "--let", "z=2", "2xz"]);
    assert_eq!(stdout(&o), "4\n");
    assert!(stderr(&o).contains("'xz' is read as x·z"), "{}", stderr(&o));
    let o = gimbal(&["eval", "--let", "x=1", "--let", "xy=2", "2xz"]);
    assert!(
        stderr(&o).contains("is not defined"),
        "xy is one edit away: {}",
        stderr(&o)
    );
    // A bare whole number as an angle: the result, and a note on stderr.
    let o = gimbal(&["eval", "rot_z(90) * point(1, 0, 0)"]);
    assert!(o.status.success());
    assert_eq!(stdout(&o), "[-0.448074, 0.893997, 0, 1]\n");
    assert_eq!(
        stderr(&o),
        "note: 90 is read as radians; did you mean 90deg?\n"
    );
    let o = gimbal(&["eval", "rot_z(90deg) * point(1, 0, 0)"]);
    assert_eq!(stderr(&o), "");
}

#[test]
fn judge_says_what_is_missing_and_points_at_the_error() {
    let o = gimbal(&["judge", "--kind", "formula", "x", "--expect", "cos(x)"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--kind formula needs the formula's variables: --var NAME=LO..HI"));
    let o = gimbal(&["judge", "1", "--expect", "2 + * 3"]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines[0], "gimbal judge: --expect does not parse:", "{err}");
    // The caret stands under the '+' of the expression, on the line below it.
    assert_eq!(lines[1], "2 + * 3");
    assert_eq!(lines[2].find('^'), Some(2), "{err}");
}

#[test]
fn each_subcommand_help_shows_only_its_own_options() {
    let help = |cmd: &str| stdout(&gimbal(&[cmd, "--help"]));
    let tutor_only = ["--fps", "--background", "--ascii"];
    for cmd in [
        "eval", "judge", "check", "test", "schema", "list", "reset", "new",
    ] {
        let h = help(cmd);
        for flag in tutor_only {
            assert!(!h.contains(flag), "{cmd} --help lists {flag}:\n{h}");
        }
    }
    for cmd in ["eval", "judge", "check", "test", "schema", "new"] {
        assert!(!help(cmd).contains("--progress"), "{cmd}");
    }
    for cmd in ["list", "reset", "replay"] {
        assert!(help(cmd).contains("--progress"), "{cmd}");
    }
    for flag in tutor_only {
        assert!(help("replay").contains(flag), "replay {flag}");
        assert!(stdout(&gimbal(&["--help"])).contains(flag), "gimbal {flag}");
    }
    for cmd in ["check", "test"] {
        assert!(
            help(cmd).contains("Lesson files (.toml) or directories"),
            "{cmd}"
        );
    }
    // The tutor's options still stand before a subcommand, and one after it wins (a folder
    // of one lesson: the whole course would cost 4–5 s of CPU for the same answer).
    let dir = one_lesson();
    let one = dir.path().display().to_string();
    let o = gimbal(&["--lessons", "no-such-dir", "check", "--lessons", &one]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "1 lesson in 1 folder checked, no problems\n");
}
