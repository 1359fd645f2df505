//! What a student types on a step with an exercise is the answer, never a command: the
//! answer box takes the keys as the step opens, stays in them after "Correct", and only
//! keys that cannot be text (PgUp/PgDn, Tab, Esc) leave it. Issue 10, item 5: typing
//! `tan(theta)` had taken a hint (`t`) and opened the box (`a`); `py*cot(theta)` had gone
//! back a step (`p`) and turned θ (`h`).

use crate::common;

use gimbal::lesson::course::load;
use gimbal::tui::app::App;
use gimbal::tui::lesson::Focus;

/// The shipped lessons, with progress in a fresh file.
fn app(dir: &tempfile::TempDir) -> App {
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    common::app_with(courses, &dir.path().join("p.toml"), common::config())
}

/// (step index, parameter values, answer text, hints taken).
fn state(app: &App) -> (usize, Vec<f64>, String, u32) {
    let view = app.lesson().expect("a lesson is open");
    let course = &app.courses[view.course];
    let ex = course.lesson.steps[view.step]
        .exercise
        .as_ref()
        .expect("an exercise");
    let hints = app
        .store
        .progress()
        .exercise(&course.lesson.id, &ex.id)
        .map_or(0, |r| r.hints);
    let text = view
        .answer
        .as_ref()
        .map(|a| a.line.value().to_string())
        .unwrap_or_default();
    (view.step, view.values.clone(), text, hints)
}

#[test]
fn letters_typed_as_a_step_opens_go_into_the_answer() {
    for typed in ["tan(theta)", "py*cot(theta)", "pshaln"] {
        let dir = tempfile::tempdir().unwrap();
        let mut a = app(&dir);
        common::keys(&mut a, "<open shear/angle>");
        let (step, values, text, hints) = state(&a);
        assert_eq!((text.as_str(), hints), ("", 0));
        common::keys(&mut a, &format!("\"{typed}\""));
        assert_eq!(a.lesson().unwrap().focus, Focus::Answer);
        assert_eq!(state(&a), (step, values, typed.to_string(), 0), "{typed}");
    }
}

#[test]
fn after_correct_typing_is_still_text_and_the_page_keys_move_on() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app(&dir);
    common::keys(&mut a, "<open shear/angle> \"py*cot(theta)\" Enter");
    let (step, values, _, _) = state(&a);
    let view = a.lesson().unwrap();
    let verdict = view
        .answer
        .as_ref()
        .and_then(|x| x.verdict.as_ref())
        .unwrap();
    assert_eq!(
        verdict.status,
        gimbal::check::Status::Correct,
        "{}",
        verdict.message.en()
    );
    // `2.4` after "Correct" had turned θ by the fine step; now it is text in the box.
    common::keys(&mut a, "<C-u> \"2.4\"");
    assert_eq!(state(&a), (step, values.clone(), "2.4".to_string(), 0));
    // The page keys change steps from inside the box; Esc gives letters back to commands.
    common::keys(&mut a, "PgDn");
    assert_eq!(a.lesson().unwrap().step, step + 1);
    common::keys(&mut a, "PgUp");
    assert_eq!(a.lesson().unwrap().step, step);
    // The exercise is solved now, so the step opens in command mode: n is "next step".
    assert_ne!(a.lesson().unwrap().focus, Focus::Answer);
    common::keys(&mut a, "n");
    assert_eq!(a.lesson().unwrap().step, step + 1);
}

#[test]
fn esc_gives_letters_back_to_commands_and_tab_cycles_the_panels() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app(&dir);
    common::keys(&mut a, "<open shear/angle> Esc");
    assert_eq!(a.lesson().unwrap().focus, Focus::Params);
    let theta = a.lesson().unwrap().values.clone();
    common::keys(&mut a, "l");
    assert_ne!(
        a.lesson().unwrap().values,
        theta,
        "l turns θ in command mode"
    );
    // Tab: answer → parameters → camera → answer.
    common::keys(&mut a, "Tab");
    assert_eq!(a.lesson().unwrap().focus, Focus::Camera);
    common::keys(&mut a, "Tab");
    assert_eq!(a.lesson().unwrap().focus, Focus::Answer);
    common::keys(&mut a, "Tab");
    assert_eq!(a.lesson().unwrap().focus, Focus::Params);
    // The key bar says which way letters go.
    let screen = common::screen(&a, 80, 24);
    assert!(
        screen.lines().last().unwrap().starts_with("COMMANDS"),
        "{screen}"
    );
    common::keys(&mut a, "BackTab");
    let screen = common::screen(&a, 80, 24);
    assert!(
        screen.lines().last().unwrap().starts_with("TYPING"),
        "{screen}"
    );
}
