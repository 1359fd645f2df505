//! While an exercise is open, no value on its screen is its answer (issue 10, item 3):
//! every step with an exercise is opened in the real app, and every live value that is
//! drawn is compared numerically with the expected answer at the values on screen. Values
//! that equal the answer as a formula are drawn as `?`, and come back once it is solved.

use crate::common;

use gimbal::expr::{Value, eval};
use gimbal::lesson::context::param_env;
use gimbal::lesson::course::load;
use gimbal::lesson::exercise::prepare;
use gimbal::lesson::schema::Kind;
use gimbal::math::quat;
use gimbal::tui::app::App;

fn app(dir: &tempfile::TempDir) -> App {
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    common::app_with(courses, &dir.path().join("p.toml"), common::config())
}

/// The rotation part of a value, as a 3x3 matrix, for comparing rotations in any form.
fn rotation(v: &Value) -> Option<glam::DMat3> {
    match v {
        Value::Quat(q) => quat::to_mat3(*q).ok(),
        Value::Mat3(m) => Some(*m),
        Value::Mat4(m) => Some(glam::DMat3::from_mat4(*m)),
        _ => None,
    }
}

/// `a` and `b` agree to 1e-6 (as rotations, when `rotation_kind`).
fn same(a: &Value, b: &Value, rotation_kind: bool) -> bool {
    let close = |x: &[f64], y: &[f64]| {
        x.len() == y.len()
            && x.iter()
                .zip(y)
                .all(|(p, q)| (p - q).abs() <= 1e-6 * 1f64.max(p.abs()).max(q.abs()))
    };
    if rotation_kind && let (Some(x), Some(y)) = (rotation(a), rotation(b)) {
        return close(&x.to_cols_array(), &y.to_cols_array());
    }
    a.ty() == b.ty() && close(&a.components(), &b.components())
}

#[test]
fn no_drawn_value_is_the_answer_of_an_open_exercise() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app(&dir);
    let mut checked = 0;
    let steps: Vec<(String, String)> = a
        .courses
        .iter()
        .flat_map(|c| {
            c.lesson
                .steps
                .iter()
                .filter(|s| s.exercise.is_some())
                .map(|s| (c.lesson.id.clone(), s.id.clone()))
                .collect::<Vec<_>>()
        })
        .collect();
    let mut visible = Vec::new();
    for (lesson, step) in &steps {
        common::keys(&mut a, &format!("<open {lesson}/{step}>"));
        let view = a.lesson().unwrap();
        let course = &a.courses[view.course];
        let s = &course.lesson.steps[view.step];
        let ex = s.exercise.as_ref().unwrap();
        let env = param_env(&course.lesson.params, &view.values);
        let defs = course.defs.as_ref().unwrap();
        let prepared = prepare(&course.lesson, s, defs, ex, &env, &view.data).unwrap();
        let env = view.data.env(&env);
        // A formula answer has no one value on screen; its variables are sampled.
        if ex.kind == Kind::Formula {
            continue;
        }
        let Ok(expected) = eval(&prepared.expected, &env) else {
            continue;
        };
        for (i, live) in view.live.values.iter().enumerate() {
            checked += 1;
            if view.hides(i) {
                continue;
            }
            if let Ok(v) = &live.value
                && same(v, &expected, ex.kind == Kind::Rotation)
            {
                visible.push(format!(
                    "{lesson}/{step}: '{}' = the answer",
                    live.label.en()
                ));
            }
        }
        for size in [(80, 24), (200, 60)] {
            let screen = common::screen(&a, size.0, size.1);
            for i in view.answer_shows.iter() {
                let label = s.show[*i].label.en();
                let drawn = format!("{label} = ");
                assert!(
                    screen.contains(&format!("{label} = ?")) || !screen.contains(&drawn),
                    "{lesson}/{step} at {size:?}: '{label}' is drawn with its value:\n{screen}"
                );
            }
        }
    }
    // 61 exercises showed their answer before they drew their own data; now the answers
    // are the students' own, and no slider at its start shows one.
    assert!(checked >= 150, "only {checked} values checked");
    assert!(
        visible.is_empty(),
        "{} answers on screen:\n{}",
        visible.len(),
        visible.join("\n")
    );
}

/// Sets the open step's param `name` to `x` (in its unit) and recomputes the step.
fn set_param(a: &mut App, name: &str, x: f64) {
    let App { sheet, courses, .. } = a;
    let gimbal::tui::app::Sheet::Lesson(view) = sheet else {
        panic!("not in a lesson")
    };
    let course = &courses[view.course];
    let i = course
        .lesson
        .params
        .iter()
        .position(|p| p.name == name)
        .unwrap();
    view.values[i] = x;
    view.recompute(course);
}

/// The student's own angle `name` of the open exercise, in degrees.
fn given_degrees(a: &App, name: &str) -> f64 {
    match a.lesson().unwrap().data.values[name].value {
        Value::Scalar(r) => r.to_degrees().round(),
        ref other => panic!("{name} is {other:?}"),
    }
}

#[test]
fn a_hidden_value_comes_back_once_the_exercise_is_solved() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app(&dir);
    common::keys(&mut a, "<open shear/matrix>");
    let phi = given_degrees(&a, "phi");
    // The slider at another angle shows H_xy(θ); at the student's own φ it is the answer.
    assert!(!common::screen(&a, 80, 24).contains("H_xy(θ) = ?"));
    set_param(&mut a, "theta", phi);
    assert!(common::screen(&a, 80, 24).contains("H_xy(θ) = ?"));
    common::keys(
        &mut a,
        &format!("\"[[1, cot({phi}deg), 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]\" Enter"),
    );
    let screen = common::screen(&a, 80, 24);
    assert!(!screen.contains("H_xy(θ) = ?"), "{screen}");
    // And after a restart: the exercise is solved in the progress file.
    let mut b = common::app_with(load(None).0, &dir.path().join("p.toml"), common::config());
    common::keys(&mut b, "<open shear/matrix>");
    set_param(&mut b, "theta", phi);
    assert!(!common::screen(&b, 80, 24).contains("H_xy(θ) = ?"));
}

/// The open exercise as prepared (its formulas expanded) when its step opened.
fn prepared(a: &App) -> std::sync::Arc<gimbal::lesson::exercise::Prepared> {
    let view = a.lesson().expect("a lesson is open");
    view.prepared.clone().expect("the exercise is prepared")
}

#[test]
fn the_exercise_is_prepared_once_per_step_and_variant_not_per_slider_turn() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app(&dir);
    common::keys(&mut a, "<open shear/matrix>");
    let opened = prepared(&a);
    let phi = given_degrees(&a, "phi");
    // Turned by the keys and set straight to the student's own φ: the answer is hidden, by
    // the exercise prepared when the step opened.
    common::keys(&mut a, "<Tab> Right Right Left");
    set_param(&mut a, "theta", phi);
    assert!(common::screen(&a, 80, 24).contains("H_xy(θ) = ?"));
    assert!(
        std::sync::Arc::ptr_eq(&opened, &prepared(&a)),
        "a slider turn prepared the exercise again"
    );
    // The step opened again, and new numbers (Ctrl-N once solved): prepared anew.
    common::keys(&mut a, "<open shear/matrix>");
    let reopened = prepared(&a);
    assert!(!std::sync::Arc::ptr_eq(&opened, &reopened));
    common::keys(
        &mut a,
        &format!(
            "\"[[1, cot({phi}deg), 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]\" Enter <C-n>"
        ),
    );
    assert!(!std::sync::Arc::ptr_eq(&reopened, &prepared(&a)));
}

#[test]
fn the_solution_shows_the_value_not_the_function_the_exercise_asks_to_build() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app(&dir);
    common::keys(&mut a, "<open shear/matrix>");
    for wrong in ["2", "3", "4"] {
        common::keys(
            &mut a,
            &format!(
                "<C-u> \"[[1, {wrong}, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]\" Enter"
            ),
        );
    }
    common::keys(&mut a, "<C-s>");
    let screen = common::screen(&a, 120, 40);
    let phi = given_degrees(&a, "phi");
    assert!(screen.contains("Solution:"), "{screen}");
    assert!(
        screen.contains(&format!("{phi}°")),
        "the student's own φ:\n{screen}"
    );
    assert!(!screen.contains("shear_xy"), "{screen}");
}

#[test]
fn sliders_turned_to_the_students_own_numbers_do_not_show_the_answer() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app(&dir);
    common::keys(&mut a, "<open rodrigues/w>");
    let u = match a.lesson().unwrap().data.values["u"].value {
        Value::Vec3(u) => u,
        ref other => panic!("u is {other:?}"),
    };
    let label = "a × x";
    let hidden = |a: &App| {
        let view = a.lesson().unwrap();
        let i = view.live.values.iter().position(|v| v.label.en() == label);
        view.hides(i.unwrap())
    };
    assert!(
        !hidden(&a),
        "at the starting sliders, a × x is not the answer"
    );
    for (name, x) in [("ux", u.x), ("uy", u.y), ("uz", u.z)] {
        set_param(&mut a, name, x);
    }
    for (name, x) in [("px", 1.0), ("py", 0.0), ("pz", 0.0)] {
        set_param(&mut a, name, x);
    }
    assert!(
        hidden(&a),
        "the sliders at the student's own axis show the answer: it is hidden"
    );
    assert!(common::screen(&a, 100, 30).contains(&format!("{label} = ?")));
}

/// A value marked `until_solved` (SLERP's q1·q2 and θ = acos(q1·q2), which the sliders
/// set to the student's own keys would give away) is `?` until the exercise is solved.
#[test]
fn a_value_marked_until_solved_is_hidden_while_the_exercise_is_open() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app(&dir);
    common::keys(&mut a, "<open slerp/formula>");
    let at = |a: &App, label: &str| {
        let view = a.lesson().unwrap();
        let i = view.live.values.iter().position(|v| v.label.en() == label);
        view.hides(i.unwrap())
    };
    assert!(at(&a, "q1·q2") && at(&a, "acos(q1·q2)"));
    assert!(!at(&a, "slerp(q1, q2, t)"), "the other values are shown");
    let screen = common::screen(&a, 100, 30);
    assert!(screen.contains("q1·q2 = ?"), "{screen}");
    let (k1, k2) = (given_degrees(&a, "k1"), given_degrees(&a, "k2"));
    common::keys(
        &mut a,
        &format!("\"acos(cos({k1}deg/2)*cos({k2}deg/2))\" Enter"),
    );
    assert!(
        !at(&a, "q1·q2") && !at(&a, "acos(q1·q2)"),
        "solved: shown again"
    );
}
