//! Whole lesson walks through the app's actions, checking what is shown and what the
//! progress file records (graded attempts, hints, reveals, positions, steps done).

use crate::common;

use std::path::Path;

use gimbal::check::Status;
use gimbal::expr::Value;
use gimbal::progress::{LessonStatus, Store};
use gimbal::tui::action::{Action, Effect};
use gimbal::tui::app::{App, Overlay, Sheet};
use gimbal::tui::driver::apply;
use gimbal::tui::editor::EditOp;
use gimbal::tui::lesson::Focus;
use gimbal::tui::matrix_view::Layout;
use gimbal::tui::update::update;

const LESSON: &str = "rotation-z";

/// The reference lesson's step ids (a lesson is done when every one is).
const STEPS: &[&str] = &["plane", "matrix", "formula", "inverse", "angle"];

/// Applies the actions in order, carrying out their effects; returns all effects.
fn act(app: &mut App, actions: &[Action]) -> Vec<Effect> {
    let mut all = Vec::new();
    for a in actions {
        let fx = update(app, a.clone());
        apply(app, &fx);
        all.extend(fx);
    }
    all
}

fn typed(text: &str) -> Vec<Action> {
    text.chars()
        .map(|c| Action::Edit(EditOp::Insert(c)))
        .collect()
}

/// The progress as the file on disk has it.
fn on_disk(path: &Path) -> gimbal::progress::Progress {
    let (store, warning) = Store::open(path).expect("the progress file opens");
    assert!(warning.is_none(), "{warning:?}");
    store.progress().clone()
}

fn view(app: &App) -> &gimbal::tui::lesson::LessonView {
    app.lesson().expect("a lesson is open")
}

fn verdict(app: &App) -> Status {
    view(app)
        .answer
        .as_ref()
        .and_then(|a| a.verdict.as_ref())
        .map(|v| v.status)
        .expect("a verdict")
}

#[test]
fn turning_theta_updates_the_values_and_highlights_the_change() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut app = common::app(&dir.path().join("p.toml"));
    // Step 2 has an exercise, so it opens typing; Back gives the keys to the parameters.
    act(&mut app, &[Action::Open, Action::Step(1), Action::Back]);
    assert_eq!(view(&app).step, 1);
    let before = view(&app).live.values[0].value.clone();
    act(
        &mut app,
        &[Action::Turn {
            dir: 1,
            fine: false,
        }],
    );
    let now = view(&app).live.values[0]
        .value
        .clone()
        .expect("Rz is computed");
    let Value::Mat4(m) = now else {
        panic!("a mat4")
    };
    assert!((m.col(0).x - 45f64.to_radians().cos()).abs() < 1e-12);
    // The entries that changed since the last keystroke are the cos and sin ones.
    let changed = now.changed_entries(view(&app).previous[0].as_ref());
    assert_eq!(changed.iter().filter(|c| **c).count(), 4);
    assert_ne!(Some(now), before.ok());
    // Any other key clears the highlight.
    act(&mut app, &[Action::Orbit { yaw: 1, pitch: 0 }]);
    let changed = now.changed_entries(view(&app).previous[0].as_ref());
    assert!(changed.iter().all(|c| !c));
    // Fine steps and the range's end.
    act(
        &mut app,
        &[Action::Turn {
            dir: -1,
            fine: true,
        }],
    );
    assert_eq!(view(&app).values[0], 44.0);
    for _ in 0..30 {
        act(
            &mut app,
            &[Action::Turn {
                dir: 1,
                fine: false,
            }],
        );
    }
    assert_eq!(view(&app).values[0], 180.0);
    assert!(
        app.notice
            .as_ref()
            .is_some_and(|n| n.text.contains("highest"))
    );
}

#[test]
fn answering_wrong_then_right_records_attempts_hints_and_the_reveal() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("p.toml");
    let mut app = common::app(&path);
    act(&mut app, &[Action::Open, Action::Step(1), Action::Answer]);
    assert_eq!(view(&app).focus, Focus::Answer);
    assert!(
        view(&app).answer.as_ref().is_some_and(|a| a.use_grid),
        "a matrix answer starts as a grid"
    );

    // Submitting an empty grid, and too few digits, costs nothing.
    act(&mut app, &[Action::Submit]);
    assert_eq!(verdict(&app), Status::Invalid);
    act(
        &mut app,
        &[Action::Paste(
            "[[0.87, -0.5, 0, 0], [0.5, 0.87, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]".into(),
        )],
    );
    act(&mut app, &[Action::Submit]);
    assert_eq!(verdict(&app), Status::Invalid);
    assert!(on_disk(&path).exercise(LESSON, "rz-matrix").is_none());

    // A wrong answer (the transpose) is graded and marks the wrong entries.
    let transposed = "[[0.866, 0.5, 0, 0], [-0.5, 0.866, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]";
    act(&mut app, &[Action::Paste(transposed.into())]);
    let fx = act(&mut app, &[Action::Submit]);
    assert_eq!(fx, vec![Effect::Save]);
    assert_eq!(verdict(&app), Status::Incorrect);
    let wrong = view(&app)
        .answer
        .as_ref()
        .and_then(|a| a.verdict.clone())
        .map(|v| v.wrong_entries);
    assert_eq!(wrong, Some(vec![(0, 1), (1, 0)]));
    assert_eq!(
        on_disk(&path)
            .exercise(LESSON, "rz-matrix")
            .map(|e| e.attempts),
        Some(1)
    );

    // Hints escalate and are recorded; the solution waits for the third try.
    act(&mut app, &[Action::Hint, Action::Hint, Action::Hint]);
    assert_eq!(view(&app).answer.as_ref().map(|a| a.hints_shown), Some(2));
    assert_eq!(
        on_disk(&path)
            .exercise(LESSON, "rz-matrix")
            .map(|e| e.hints),
        Some(2)
    );
    act(&mut app, &[Action::Reveal]);
    assert!(!view(&app).answer.as_ref().is_some_and(|a| a.solution_shown));
    act(&mut app, &[Action::Submit, Action::Submit]);
    act(&mut app, &[Action::Reveal]);
    assert!(view(&app).answer.as_ref().is_some_and(|a| a.solution_shown));
    let record = on_disk(&path)
        .exercise(LESSON, "rz-matrix")
        .cloned()
        .unwrap_or_default();
    assert_eq!(
        (record.attempts, record.revealed, record.solved),
        (3, true, false)
    );

    // On one line, an exact form is right, and the box keeps the keys (what is typed next
    // is text, not a command). Its solution was shown, and the exercise has no numbers of
    // its own to vary: it is solved after the solution (which did its step), not solved.
    act(&mut app, &[Action::ToggleGrid]);
    let clear: Vec<Action> = vec![
        Action::Edit(EditOp::End),
        Action::Edit(EditOp::DeleteToStart),
    ];
    act(&mut app, &clear);
    act(&mut app, &typed("rot_z(theta)"));
    act(&mut app, &[Action::Submit]);
    assert_eq!(verdict(&app), Status::Correct);
    assert_eq!(view(&app).focus, Focus::Answer);
    let p = on_disk(&path);
    assert!(p.exercise(LESSON, "rz-matrix").is_some_and(|e| !e.solved
        && e.status() == gimbal::progress::ExerciseStatus::SolvedAfterSolution
        && e.attempts == 4));
    assert!(
        p.lesson(LESSON)
            .is_some_and(|l| l.steps_done.contains("matrix"))
    );
}

#[test]
fn a_formula_answer_and_the_history() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut app = common::app(&dir.path().join("p.toml"));
    act(
        &mut app,
        &[
            Action::Open,
            Action::Step(1),
            Action::Step(1),
            Action::Answer,
        ],
    );
    assert_eq!(view(&app).step, 2);
    act(&mut app, &typed("point(sin(theta), cos(theta), 0)"));
    act(&mut app, &[Action::Submit]);
    assert_eq!(verdict(&app), Status::Incorrect);
    let message = view(&app)
        .answer
        .as_ref()
        .and_then(|a| a.verdict.clone())
        .map(|v| v.message);
    assert!(message.is_some_and(|m| m.en().contains("The x coordinate is cos θ")));
    // ↑ brings the last answer back.
    act(
        &mut app,
        &[Action::Edit(EditOp::DeleteToStart), Action::History(-1)],
    );
    let line = view(&app)
        .answer
        .as_ref()
        .map(|a| a.line.value().to_string());
    assert_eq!(line.as_deref(), Some("point(sin(theta), cos(theta), 0)"));
    act(&mut app, &[Action::Edit(EditOp::DeleteToStart)]);
    act(&mut app, &typed("point(cos(θ), sin(θ), 0)"));
    act(&mut app, &[Action::Submit]);
    assert_eq!(verdict(&app), Status::Correct);
}

#[test]
fn walking_to_the_end_finishes_the_lesson_and_resume_returns_to_it() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("p.toml");
    let mut app = common::app(&path);
    act(&mut app, &[Action::Open, Action::Step(1), Action::Step(1)]);
    assert_eq!(on_disk(&path).resume_step(LESSON), 2);
    drop(app);

    // A new session selects the lesson and opens it where it was left.
    let mut app = common::app(&path);
    act(&mut app, &[Action::Open]);
    assert_eq!(view(&app).step, 2);
    act(
        &mut app,
        &[
            Action::Step(-1),
            Action::Step(1),
            Action::Step(1),
            Action::Step(1),
            Action::Step(1),
        ],
    );
    assert!(matches!(app.sheet, Sheet::Map));
    let p = on_disk(&path);
    // Walked to the end, but its exercises unsolved: finished, not done (done is every step).
    assert!(p.lesson(LESSON).is_some_and(|l| l.finished.is_some()));
    assert_eq!(p.status(LESSON, STEPS), LessonStatus::InProgress);
    assert!(
        p.lesson(LESSON)
            .is_some_and(|l| l.steps_done.contains("plane"))
    );

    // Jump to a step from the map.
    act(
        &mut app,
        &[
            Action::StepList(true),
            Action::Select(-10),
            Action::Select(3),
            Action::Open,
        ],
    );
    assert_eq!(view(&app).step, 3);

    // Reset, with confirmation.
    // The step's exercise is unsolved, so the first Back stops typing, the second leaves.
    act(
        &mut app,
        &[
            Action::Back,
            Action::Back,
            Action::AskReset,
            Action::ConfirmReset(false),
        ],
    );
    assert_eq!(
        on_disk(&path).status(LESSON, STEPS),
        LessonStatus::InProgress
    );
    act(&mut app, &[Action::AskReset, Action::ConfirmReset(true)]);
    assert_eq!(
        on_disk(&path).status(LESSON, STEPS),
        LessonStatus::NotStarted
    );
}

#[test]
fn the_scratchpad_knows_the_params_and_defs() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut app = common::app(&dir.path().join("p.toml"));
    act(&mut app, &[Action::Open, Action::Scratchpad]);
    act(&mut app, &typed("R * point(1, 0, 0)"));
    act(&mut app, &[Action::Submit]);
    act(&mut app, &typed("nope(1)"));
    act(&mut app, &[Action::Submit]);
    let Some(Overlay::Scratch(s)) = &app.overlay else {
        panic!("the scratchpad is open")
    };
    assert_eq!(s.log[0].1, Ok(vec!["[0.866025, 0.5, 0, 1]".to_string()]));
    assert!(s.log[1].1.as_ref().is_err_and(|e| e.contains('^')));
    // A bare whole-number angle: the value, then a note.
    act(&mut app, &typed("rot_z(90) * point(1, 0, 0)"));
    act(&mut app, &[Action::Submit]);
    let Some(Overlay::Scratch(s)) = &app.overlay else {
        panic!("the scratchpad is open")
    };
    assert_eq!(
        s.log[2].1,
        Ok(vec![
            "[-0.448074, 0.893997, 0, 1]".to_string(),
            "note: 90 is read as radians; did you mean 90deg?".to_string()
        ])
    );
    act(&mut app, &[Action::Back]);
    assert!(app.overlay.is_none());
}

#[test]
fn quitting_saves_and_says_so() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut app = common::app(&dir.path().join("p.toml"));
    assert_eq!(act(&mut app, &[Action::Quit]), vec![Effect::Quit]);
    assert!(app.quit);
}

/// The column where the right-hand panel (wireframe or explorer) starts on the top row.
fn right_panel_column(screen: &str) -> Option<usize> {
    let row = screen.lines().nth(1)?;
    let at = row.find("Wireframe ·").or_else(|| row.find("Explorer ·"))?;
    Some(row[..at].chars().count())
}

/// On to the step after `step`; false after the last one.
fn next_step(app: &mut App, step: usize) -> bool {
    act(app, &[Action::Step(1)]);
    app.lesson().is_some_and(|v| v.step != step)
}

/// Turning each of a step's parameters over its whole range never moves the layout (which
/// would rewrite every cell of the wireframe beside it), in every step of every shipped lesson.
#[test]
fn turning_a_parameter_never_moves_the_panels() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (courses, errors) = gimbal::lesson::course::load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let mut steps_turned = 0;
    for course in courses {
        let id = course.lesson.id.clone();
        let config = common::config();
        let mut app =
            common::app_with(vec![course], &dir.path().join(format!("{id}.toml")), config);
        act(&mut app, &[Action::Open]);
        loop {
            let (course, lesson) = (&app.courses[0], view(&app));
            let step = lesson.step;
            // For each parameter in turn, the steps from one end of its range to the other.
            let ranges: Vec<usize> = lesson
                .step_params(course)
                .iter()
                .map(|&i| &course.lesson.params[i])
                .map(|p| ((p.max - p.min) / p.step).ceil() as usize + 1)
                .collect();
            // A step without a wireframe has no panel beside the text to move.
            let Some(column) = right_panel_column(&common::screen(&app, 80, 24)) else {
                if !next_step(&mut app, step) {
                    break;
                }
                continue;
            };
            for (j, &turns) in ranges.iter().enumerate() {
                if j > 0 {
                    act(&mut app, &[Action::SelectParam(1)]);
                }
                for dir in [1, -1] {
                    for _ in 0..turns {
                        act(&mut app, &[Action::Turn { dir, fine: false }]);
                        let screen = common::screen(&app, 80, 24);
                        assert_eq!(
                            right_panel_column(&screen),
                            Some(column),
                            "{id} step {}, parameter {}:\n{screen}",
                            step + 1,
                            j + 1
                        );
                    }
                }
            }
            steps_turned += usize::from(!ranges.is_empty());
            if !next_step(&mut app, step) {
                break;
            }
        }
    }
    assert!(
        steps_turned > 40,
        "only {steps_turned} steps have a parameter to turn"
    );
}

/// Ctrl-L asks the terminal for a whole new screen (the runtime clears it first) and
/// changes nothing on it: the notice and the highlights of the last keystroke stay.
#[test]
fn ctrl_l_redraws_the_same_screen() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut app = common::app(&dir.path().join("p.toml"));
    common::keys(&mut app, "Enter n l");
    // Typing an answer, too: Ctrl-L is not a character to type.
    for script in ["", "Enter 1"] {
        common::keys(&mut app, script);
        let before = common::screen(&app, 80, 24);
        app.full_redraw = false;
        common::keys(&mut app, "<C-l>");
        assert!(app.full_redraw, "after {script:?}");
        assert_eq!(common::screen(&app, 80, 24), before, "after {script:?}");
    }
}

/// Issue 27: at 60x18 the map says that lessons are below the last row it shows, and stops
/// saying so at the end of the list.
#[test]
fn the_small_map_says_lessons_are_below() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (courses, errors) = gimbal::lesson::course::load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let n = courses.len();
    let mut app = common::app_with(courses, &dir.path().join("p.toml"), common::config());
    let top = common::screen(&app, 60, 18);
    assert!(top.contains("more below"), "{top}");
    for _ in 0..n {
        act(&mut app, &[Action::Select(1)]);
    }
    let bottom = common::screen(&app, 60, 18);
    assert!(!bottom.contains("more below"), "{bottom}");
    let big = common::screen(&app, 120, 40);
    assert!(!big.contains("more below"), "{big}");
}

#[test]
fn the_scratchpad_says_how_many_lines_scrolled_off_its_top() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut app = common::app(&dir.path().join("p.toml"));
    act(&mut app, &[Action::Open, Action::Scratchpad]);
    let first = common::screen(&app, 60, 18);
    assert!(!first.contains("earlier line"), "{first}");
    for i in 0..6 {
        act(&mut app, &typed(&format!("R * point({i}, 0, 0)")));
        act(&mut app, &[Action::Submit]);
    }
    let screen = common::screen(&app, 60, 18);
    let marker = screen
        .lines()
        .find(|l| l.contains("earlier lines above"))
        .unwrap_or_else(|| panic!("no sign of the lines above:\n{screen}"));
    assert!(marker.contains('↑'), "{screen}");
    // The last answer is still there, under the marker.
    assert!(screen.contains("R * point(5, 0, 0)"), "{screen}");
}
