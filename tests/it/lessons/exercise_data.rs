//! Each student's own numbers (issue 10, items 1, 2 and 6): an exercise with `given` data
//! draws them per student and variant; the prompt shows them; the grader uses them; the
//! answer key prints them; Ctrl-N gives new ones once solved; a progress file keeps its
//! student.

use crate::common;

use std::process::Command;

use gimbal::lesson::context::{default_values, param_env};
use gimbal::lesson::exercise::{Student, instance};
use gimbal::tui::app::App;
use gimbal::tui::assemble;

fn gimbal(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(args)
        .env_remove("GIMBAL_STUDENT")
        .env_remove("GIMBAL_CLASS_SECRET")
        .output()
        .expect("gimbal runs")
}

fn key(student: &str, variant: u32) -> serde_json::Value {
    let v = variant.to_string();
    let o = gimbal(&[
        "exercise",
        "rodrigues/w-vector",
        "--student",
        student,
        "--variant",
        &v,
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("JSON")
}

#[test]
fn students_get_their_own_numbers_and_the_key_says_which() {
    let kim = key("kim", 0);
    assert_eq!(kim, key("kim", 0), "the same student, the same numbers");
    for field in [
        "lesson", "exercise", "student", "variant", "prompt", "given", "kind", "answer",
    ] {
        assert!(kim.get(field).is_some(), "{field}: {kim}");
    }
    let u = &kim["given"]["u"]["value"];
    let text = format!("[{}, {}, {}]", u[0], u[1], u[2]).replace(".0", "");
    assert!(kim["prompt"].as_str().unwrap().contains(&text), "{kim}");
    let answers: std::collections::BTreeSet<String> = (0..30)
        .map(|i| key(&format!("student{i}"), 0)["answer"]["value"].to_string())
        .collect();
    assert!(answers.len() >= 5, "{answers:?}");
    assert_ne!(
        kim["answer"],
        key("kim", 1)["answer"],
        "a variant is new numbers"
    );
}

#[test]
fn the_class_secret_changes_the_numbers() {
    let dir = tempfile::tempdir().unwrap();
    let secret = dir.path().join("secret");
    std::fs::write(&secret, "not in the repository").unwrap();
    let s = secret.display().to_string();
    let with: Vec<String> = (0..6)
        .map(|v| {
            let o = gimbal(&[
                "exercise",
                "rodrigues/w-vector",
                "--student",
                "kim",
                "--variant",
                &v.to_string(),
                "--class-secret",
                &s,
                "--json",
            ]);
            String::from_utf8_lossy(&o.stdout).into_owned()
        })
        .collect();
    let without: Vec<String> = (0..6).map(|v| key("kim", v).to_string()).collect();
    assert_ne!(with, without);
}

fn app_for(dir: &tempfile::TempDir, student: Option<&str>) -> Result<App, String> {
    let config = common::config();
    assemble::open(None, dir.path().join("p.toml"), config, student)
}

#[test]
fn the_tutor_grades_the_students_own_numbers_and_ctrl_n_gives_new_ones() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app_for(&dir, Some("kim")).unwrap();
    common::keys(&mut a, "<open rodrigues/w-vector>");
    let view = a.lesson().unwrap();
    let course = &a.courses[view.course];
    let ex = course.lesson.steps[view.step].exercise.as_ref().unwrap();
    let env = param_env(&course.lesson.params, &default_values(&course.lesson));
    let defs = course.defs.as_ref().unwrap();
    let kim = Student {
        id: "kim",
        secret: b"",
    };
    let data = instance(&course.lesson, defs, ex, &env, kim, 0).unwrap();
    assert_eq!(view.data, data);
    let u = &data.values["u"].source;
    // The prompt shows kim's axis.
    assert!(common::screen(&a, 100, 30).contains(u.as_str()));
    // Before solving, Ctrl-N says to solve first; the numbers stay.
    common::keys(&mut a, "<C-n>");
    assert_eq!(a.lesson().unwrap().data, data);
    common::keys(&mut a, &format!("\"[0, {u}.z, -{u}.y] / norm({u})\" Enter"));
    let verdict = a
        .lesson()
        .unwrap()
        .answer
        .as_ref()
        .unwrap()
        .verdict
        .clone()
        .unwrap();
    assert_eq!(
        verdict.status,
        gimbal::check::Status::Correct,
        "{}",
        verdict.message.en()
    );
    common::keys(&mut a, "<C-n>");
    let next = a.lesson().unwrap().data.clone();
    assert_eq!(
        next,
        instance(&course_of(&a).lesson, defs_of(&a), ex_of(&a), &env, kim, 1).unwrap()
    );
    assert_ne!(next, data);
    assert_eq!(a.store.progress().variant("rodrigues", "w-vector"), 1);
    assert!(
        a.store
            .progress()
            .exercise("rodrigues", "w-vector")
            .unwrap()
            .solved,
        "stays solved"
    );
    // After a restart, the same student is on the same variant.
    drop(a);
    let mut b = app_for(&dir, None).unwrap();
    assert_eq!(b.config.student, "kim", "the file's student wins");
    common::keys(&mut b, "<open rodrigues/w-vector>");
    assert_eq!(b.lesson().unwrap().data, next);
    // Another student's id for this file is refused.
    let refused = app_for(&dir, Some("lee")).map(|_| ()).expect_err("refused");
    assert!(refused.contains("student 'kim', not 'lee'"), "{refused}");
}

fn course_of(a: &App) -> &gimbal::lesson::course::Course {
    &a.courses[a.lesson().unwrap().course]
}

fn defs_of(a: &App) -> &gimbal::lesson::context::Defs {
    course_of(a).defs.as_ref().unwrap()
}

fn ex_of(a: &App) -> &gimbal::lesson::schema::Exercise {
    let v = a.lesson().unwrap();
    course_of(a).lesson.steps[v.step].exercise.as_ref().unwrap()
}

#[test]
fn every_graded_attempt_is_logged_with_what_was_typed_and_said() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app_for(&dir, Some("kim")).unwrap();
    common::keys(&mut a, "<open rodrigues/w-vector>");
    let u = a.lesson().unwrap().data.values["u"].source.clone();
    common::keys(&mut a, "<C-t>");
    common::keys(
        &mut a,
        &format!("\"[0, -2*{u}.z, 2*{u}.y] / norm({u})\" Enter"),
    );
    common::keys(
        &mut a,
        &format!("<C-u> \"[0, -{u}.z, {u}.y] / norm({u})\" Enter"),
    );
    common::keys(&mut a, "<C-u> \"nope(\" Enter");
    common::keys(
        &mut a,
        &format!("<C-u> \"[0, {u}.z, -{u}.y] / norm({u})\" Enter"),
    );
    drop(a);
    // Read back from the file, as a new session (or an instructor's tool) would.
    let (store, _) = gimbal::progress::Store::open(dir.path().join("p.toml")).unwrap();
    let record = store.progress().exercise("rodrigues", "w-vector").unwrap();
    let log = &record.log;
    assert_eq!(
        log.len(),
        3,
        "the invalid one is not graded, so not logged: {log:?}"
    );
    assert_eq!(log[0].typed, format!("[0, -2*{u}.z, 2*{u}.y] / norm({u})"));
    assert_eq!(
        (log[0].verdict.name(), log[0].diagnosis.as_deref()),
        ("incorrect", Some("opposite_multiple"))
    );
    assert_eq!(log[0].hints, 1, "the hint came before");
    assert_eq!(
        log[1].rule,
        Some(1),
        "the lesson's first feedback rule fired"
    );
    assert_eq!(log[2].verdict.name(), "correct");
    assert!(log.iter().all(|e| e.variant == 0));
    assert_eq!(record.attempts, 3);
}

/// The expected answer of `ex` (of `step`) for `student`, variant 0, at the starting sliders,
/// written to 6 decimals: two answers differ beyond the grading tolerance when these do.
fn answer_text(
    lesson: &gimbal::lesson::schema::Lesson,
    defs: &gimbal::lesson::context::Defs,
    step: &gimbal::lesson::schema::Step,
    ex: &gimbal::lesson::schema::Exercise,
    student: &str,
) -> String {
    let env = param_env(&lesson.params, &default_values(lesson));
    let whom = Student {
        id: student,
        secret: b"",
    };
    let data = instance(lesson, defs, ex, &env, whom, 0).expect("drawn");
    let prepared =
        gimbal::lesson::exercise::prepare(lesson, step, defs, ex, &env, &data).expect("prepared");
    let value = gimbal::expr::eval(&prepared.expected, &prepared.options.env).expect("evaluated");
    // A rotation's q and −q are one answer: written with a non-negative first component.
    let mut c = value.components();
    if ex.kind == gimbal::lesson::schema::Kind::Rotation
        && c.iter().find(|x| x.abs() > 1e-9).is_some_and(|x| *x < 0.0)
    {
        c.iter_mut().for_each(|x| *x = -*x);
    }
    c.iter()
        .map(|x| format!("{:.6}", x + 0.0))
        .collect::<Vec<_>>()
        .join(",")
}

#[test]
fn most_value_and_rotation_exercises_give_thirty_students_at_least_five_answers() {
    use gimbal::lesson::schema::Kind;
    let (courses, errors) = gimbal::lesson::course::load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let mut varied = 0;
    let mut same = Vec::new();
    for c in &courses {
        let (l, defs) = (&c.lesson, c.defs.as_ref().unwrap());
        for s in &l.steps {
            let Some(ex) = s.exercise.as_ref().filter(|e| e.kind != Kind::Formula) else {
                continue;
            };
            let answers: std::collections::BTreeSet<String> = (0..30)
                .map(|i| answer_text(l, defs, s, ex, &format!("student{i}")))
                .collect();
            // The same student, the same answer, call after call (the draw keeps no state;
            // that separate runs agree is held by the answer-key test above, two processes).
            assert_eq!(
                answer_text(l, defs, s, ex, "student0"),
                answer_text(l, defs, s, ex, "student0")
            );
            if answers.len() >= 5 {
                varied += 1;
            } else {
                same.push(format!("{}/{} ({})", l.id, ex.id, answers.len()));
            }
        }
    }
    let total = varied + same.len();
    assert!(
        varied * 5 >= total * 4,
        "only {varied} of {total} exercises vary; the same for everyone: {same:?}"
    );
    assert!(total >= 70, "{total} value and rotation exercises");
}
