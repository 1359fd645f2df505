//! The prompt and the grader agree wherever the sliders are (issue 10, "Done when"): for
//! every value and rotation exercise, the step's parameters are turned to their extremes
//! (all lowest, all highest, and alternating), the answer key `gimbal exercise --set …
//! --json` is asked for the answer there, and that answer, typed into the real app at the
//! same slider values, must be graded correct at the first try.

use crate::common;

use std::process::Command;

use gimbal::check::Status;
use gimbal::lesson::course::load;
use gimbal::lesson::schema::{Kind, Param};
use gimbal::tui::app::{App, Sheet};

/// The answer key's answer at `set`, as text the expression language reads, or the key's
/// error when there is no answer there.
fn keyed_answer(target: &str, set: &[String]) -> Result<String, String> {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_gimbal"));
    cmd.args(["exercise", target, "--student", "replay", "--json"])
        .env_remove("GIMBAL_STUDENT")
        .env_remove("GIMBAL_CLASS_SECRET")
        .env_remove("GIMBAL_LESSONS");
    for s in set {
        cmd.args(["--set", s]);
    }
    let out = cmd.output().expect("gimbal runs");
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).into_owned());
    }
    let key: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let answer = &key["answer"];
    let list = |v: &serde_json::Value| -> String {
        let items: Vec<String> = v
            .as_array()
            .expect("a list")
            .iter()
            .map(|x| match x.as_array() {
                Some(_) => format!("[{}]", inner(x)),
                None => format!("{:?}", x.as_f64().expect("a number")),
            })
            .collect();
        items.join(", ")
    };
    fn inner(v: &serde_json::Value) -> String {
        v.as_array()
            .expect("a row")
            .iter()
            .map(|x| format!("{:?}", x.as_f64().expect("a number")))
            .collect::<Vec<_>>()
            .join(", ")
    }
    let value = &answer["value"];
    Ok(match answer["type"].as_str().expect("a type") {
        "number" | "scalar" => format!("{:?}", value.as_f64().expect("a number")),
        "quat" => format!("quat({})", list(value)),
        "bool" => value.to_string(),
        _ => format!("[{}]", list(value)),
    })
}

/// The slider settings tried for a step's params: all lowest, all highest, alternating.
fn extremes(params: &[&Param]) -> Vec<Setting> {
    let lo = |p: &Param| p.min.min(p.max);
    let hi = |p: &Param| p.max.max(p.min);
    let pick = |f: &dyn Fn(usize, &Param) -> f64| -> Setting {
        params
            .iter()
            .enumerate()
            .map(|(i, p)| (p.name.clone(), f(i, p)))
            .collect()
    };
    vec![
        pick(&|_, p| lo(p)),
        pick(&|_, p| hi(p)),
        pick(&|i, p| if i % 2 == 0 { lo(p) } else { hi(p) }),
        pick(&|i, p| if i % 2 == 0 { hi(p) } else { lo(p) }),
    ]
}

/// Sets the open step's sliders to `at` (in the params' units) and recomputes it.
fn turn(app: &mut App, at: &[(String, f64)]) {
    let App { sheet, courses, .. } = app;
    let Sheet::Lesson(view) = sheet else {
        panic!("not in a lesson")
    };
    let course = &courses[view.course];
    for (name, x) in at {
        let i = course
            .lesson
            .params
            .iter()
            .position(|p| &p.name == name)
            .expect("a param");
        view.values[i] = *x;
    }
    view.recompute(course);
}

/// Slider values by param name, in the params' units.
type Setting = Vec<(String, f64)>;

/// An exercise to try: lesson, step and exercise ids, and the settings of its sliders.
type Case = (String, String, String, Vec<Setting>);

#[test]
fn the_answer_key_at_the_sliders_extremes_is_what_the_tutor_grades_correct() {
    let dir = tempfile::tempdir().unwrap();
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let cases: Vec<Case> = courses
        .iter()
        .flat_map(|c| {
            let l = &c.lesson;
            l.steps.iter().filter_map(move |s| {
                let ex = s.exercise.as_ref()?;
                if ex.kind == Kind::Formula {
                    return None;
                }
                let turned: Vec<&Param> = l
                    .params
                    .iter()
                    .filter(|p| {
                        s.params
                            .as_ref()
                            .is_none_or(|names| names.contains(&p.name))
                    })
                    .collect();
                if turned.is_empty() {
                    return None;
                }
                Some((l.id.clone(), s.id.clone(), ex.id.clone(), extremes(&turned)))
            })
        })
        .collect();
    assert!(
        cases.len() >= 40,
        "only {} exercises with sliders",
        cases.len()
    );
    let mut disagree = Vec::new();
    let mut tried = 0;
    for (lesson, step, exercise, settings) in &cases {
        for (n, at) in settings.iter().enumerate() {
            let set: Vec<String> = at.iter().map(|(n, x)| format!("{n}={x}")).collect();
            let target = format!("{lesson}/{exercise}");
            let Ok(answer) = keyed_answer(&target, &set) else {
                // No answer there (a pole): the tutor must not grade one correct either,
                // which the answer's own tests cover; nothing to type.
                continue;
            };
            tried += 1;
            let mut app = common::app_with(
                // A copy of the courses parsed above: the same lessons as a fresh
                // `load(None)`, without parsing the 18 lessons again for each of the ~200
                // settings (issue 26: the test alone took 44 s of CPU in the debug build,
                // 27 s with the one parse).
                courses.clone(),
                // A fresh file: the exercise is unsolved, and opens on its answer box.
                &dir.path().join(format!("{lesson}-{exercise}-{n}.toml")),
                common::config(),
            );
            common::keys(&mut app, &format!("<open {lesson}/{step}>"));
            turn(&mut app, at);
            common::keys(&mut app, &format!("{answer:?} Enter"));
            let verdict = app
                .lesson()
                .and_then(|v| v.answer.as_ref())
                .and_then(|a| a.verdict.clone());
            match verdict {
                Some(v) if v.status == Status::Correct => {}
                other => disagree.push(format!(
                    "{target} at {}: the key says {answer}, the tutor says {:?}",
                    set.join(" "),
                    other.map(|v| v.message.en().to_string())
                )),
            }
        }
    }
    assert!(tried >= 100, "only {tried} settings had an answer");
    assert!(
        disagree.is_empty(),
        "{} disagreements:\n{}",
        disagree.len(),
        disagree.join("\n")
    );
}
