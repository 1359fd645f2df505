//! Every shipped lesson solved as a student would: `tests/replays/NN-id.keys` opens the
//! lesson from the map, walks each step and types a correct answer to each exercise;
//! `gimbal replay` runs it on the real app (writing `{u}` in typed text as the exercise's
//! own data) and the progress file must show every exercise solved at the first graded
//! attempt.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};

use gimbal::lesson::load::{embedded, parse_all};
use gimbal::progress::Store;

#[test]
fn every_lesson_is_solved_by_its_replay_script() {
    let (loaded, errors) = parse_all(embedded());
    assert_eq!(errors, vec![]);
    let dir = tempfile::tempdir().unwrap();
    for l in &loaded {
        let name = Path::new(&l.source.path)
            .file_stem()
            .unwrap()
            .to_str()
            .unwrap();
        let keys = Path::new("tests/replays").join(format!("{name}.keys"));
        assert!(
            keys.exists(),
            "{} has no replay script {}",
            l.lesson.id,
            keys.display()
        );
        let progress = dir.path().join(format!("{name}.toml"));
        // `gimbal replay` writes `{u}` in typed text as the open exercise's own data for
        // the replay's student, as a student answers their own numbers.
        let script = std::fs::read_to_string(&keys).unwrap();
        let mut child = Command::new(env!("CARGO_BIN_EXE_gimbal"))
            .args(["replay", "--size", "100x30", "--keys", "-"])
            .arg("--progress")
            .arg(&progress)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        child
            .stdin
            .take()
            .unwrap()
            .write_all(script.as_bytes())
            .unwrap();
        let out = child.wait_with_output().unwrap();
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let screen = String::from_utf8_lossy(&out.stdout);
        // The title bar shortens a long lesson name (to 12 cells at least) before the step's.
        let start: String = l.lesson.title.en().chars().take(11).collect();
        let title_bar = screen.lines().next().unwrap_or("");
        assert!(
            title_bar.contains(&start) && title_bar.contains(" Step "),
            "{name}: not in the lesson at the end: {title_bar}"
        );
        let (store, warning) = Store::open(&progress).unwrap();
        assert!(warning.is_none(), "{name}: {warning:?}");
        for step in &l.lesson.steps {
            let Some(ex) = &step.exercise else { continue };
            let record = store.progress().exercise(&l.lesson.id, &ex.id);
            let record = record.unwrap_or_else(|| panic!("{name}/{}: never answered", ex.id));
            assert!(record.solved, "{name}/{}: not solved", ex.id);
            assert_eq!(
                record.attempts, 1,
                "{name}/{}: solved at the first try",
                ex.id
            );
        }
    }
}

/// The screen `gimbal replay` ends on after `script`, at 80x24 (or the size its first line
/// asks for), in `lang`, on `progress`.
fn replay_screen(script: &str, progress: &Path, lang: &str) -> String {
    // A script may ask for another size on its first line (`# size: 120x40`).
    let size = script
        .lines()
        .next()
        .and_then(|l| l.strip_prefix("# size:"))
        .map_or("80x24", str::trim);
    let mut child = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(["replay", "--size", size, "--keys", "-", "--lang", lang])
        .arg("--progress")
        .arg(progress)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(script.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Runs `tests/replays/issue22/NAME.keys` up to each `# expect: TEXT` line (on a fresh
/// progress file each time) and requires TEXT on the screen it ends on.
fn replay_expecting(name: &str) {
    let path = Path::new("tests/replays/issue22").join(format!("{name}.keys"));
    let script = std::fs::read_to_string(&path).unwrap();
    let mut upto = String::new();
    let mut checked = 0;
    for line in script.lines() {
        if let Some(expected) = line.trim().strip_prefix("# expect:") {
            let dir = tempfile::tempdir().unwrap();
            let screen = replay_screen(&upto, &dir.path().join("p.toml"), "en");
            let flat: String = screen.split_whitespace().collect::<Vec<_>>().join(" ");
            let want: String = expected.split_whitespace().collect::<Vec<_>>().join(" ");
            assert!(
                flat.contains(&want),
                "{name}: after\n{upto}\nexpected {want:?} on\n{screen}"
            );
            checked += 1;
        }
        upto.push_str(line);
        upto.push('\n');
    }
    assert!(checked > 0, "{name} expects nothing");
}

#[test]
fn the_scratchpad_refuses_what_the_open_exercise_builds_until_it_is_solved() {
    replay_expecting("scratchpad");
}

/// The progress `tests/replays/issue22/NAME.keys` leaves, run whole on a fresh file.
fn progress_after(name: &str) -> gimbal::progress::Progress {
    let path = Path::new("tests/replays/issue22").join(format!("{name}.keys"));
    let script = std::fs::read_to_string(&path).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("p.toml");
    replay_screen(&script, &file, "en");
    let (store, warning) = Store::open(&file).unwrap();
    assert!(warning.is_none(), "{warning:?}");
    store.progress().clone()
}

#[test]
fn a_shown_solution_counts_once_fresh_numbers_are_solved() {
    use gimbal::progress::ExerciseStatus;
    replay_expecting("mastery");
    let p = progress_after("mastery");
    let e = p.exercise("shear", "h-matrix").unwrap();
    assert_eq!(e.status(), ExerciseStatus::Solved);
    assert_eq!(e.variant, 1, "solved on the fresh variant");
    let log: Vec<(u32, &str)> = e
        .log
        .iter()
        .map(|a| (a.variant, a.verdict.name()))
        .collect();
    assert_eq!(
        log,
        [
            (0, "incorrect"),
            (0, "incorrect"),
            (0, "incorrect"),
            (0, "correct"),
            (1, "correct")
        ],
        "the attempt log keeps both variants"
    );
    assert!(p.lesson("shear").unwrap().steps_done.contains("matrix"));
}

#[test]
fn a_shown_solution_without_fresh_numbers_is_solved_after_the_solution() {
    use gimbal::progress::ExerciseStatus;
    replay_expecting("after-solution");
    let p = progress_after("after-solution");
    let e = p.exercise("shear", "shift-formula").unwrap();
    assert_eq!(e.status(), ExerciseStatus::SolvedAfterSolution);
    assert!(
        p.lesson("shear").unwrap().steps_done.contains("angle"),
        "it completes its step"
    );
    let r = p.lesson("shear").unwrap();
    assert_eq!((r.score(5).solved, r.after_solution()), (0, 1));
}

#[test]
fn the_end_of_a_lesson_not_done_says_what_is_left() {
    replay_expecting("lesson-end");
    let p = progress_after("lesson-end");
    let steps: Vec<&str> = [
        "layers",
        "angle",
        "matrix",
        "upright",
        "flat",
        "inverse",
        "other-planes",
    ]
    .to_vec();
    assert_eq!(
        p.status("shear", &steps),
        gimbal::progress::LessonStatus::InProgress,
        "visiting is not enough"
    );
}

#[test]
fn the_flow_names_the_key_that_works_and_never_appends_to_an_old_answer() {
    replay_expecting("flow");
}
