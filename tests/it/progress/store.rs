//! The progress store against real files in temporary directories: round trips,
//! atomic replacement, files kept aside, two sessions on one file, kills mid-save,
//! and locations that cannot be written.

use std::fs;
use std::path::{Path, PathBuf};

use gimbal::progress::{Error, FORMAT_VERSION, Progress, Store, Warning};
use proptest::prelude::*;

use crate::common::run::{LockHolder, temp_progress as temp};

fn open(path: &Path) -> (Store, Option<Warning>) {
    Store::open(path).expect("open")
}

fn open_clean(path: &Path) -> Store {
    let (store, warning) = open(path);
    assert_eq!(warning, None);
    store
}

/// The progress on disk, read the way a new session reads it.
fn on_disk(path: &Path) -> Progress {
    open_clean(path).progress().clone()
}

fn names_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .expect("read dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

fn attempts(progress: &Progress, lesson: &str, exercise: &str) -> u32 {
    progress
        .exercise(lesson, exercise)
        .map_or(0, |e| e.attempts)
}

#[test]
fn round_trip_creates_the_directory_on_first_save() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let path = dir
        .path()
        .join("share")
        .join("gimbal")
        .join("progress.toml");
    let mut store = open_clean(&path);
    assert_eq!(store.progress(), &Progress::default());
    assert!(
        !path.parent().expect("parent").exists(),
        "open creates nothing"
    );

    store.set_position("quaternions", 4, 1000);
    store.mark_step_done("quaternions", "hamilton", 1001);
    store.record_attempt("quaternions", "q1", false, 1002);
    store.record_hint("quaternions", "q1", 1003);
    store.record_attempt("quaternions", "q1", true, 1004);
    store.record_reveal("quaternions", "q2", 1005);
    store.finish_lesson("quaternions", 1006);
    assert!(!store.is_saved());
    assert_eq!(store.save().expect("save"), []);
    assert!(store.is_saved());

    let again = on_disk(&path);
    assert_eq!(&again, store.progress());
    assert_eq!(again.last_lesson.as_deref(), Some("quaternions"));
    assert_eq!(again.resume_step("quaternions"), 4);
    let q1 = again
        .exercise("quaternions", "q1")
        .cloned()
        .unwrap_or_default();
    assert_eq!((q1.attempts, q1.hints, q1.solved), (2, 1, true));
    assert_eq!(
        (q1.first_attempt, q1.last_attempt),
        (Some(1002), Some(1004))
    );

    let text = fs::read_to_string(&path).expect("read");
    assert!(text.contains(&format!("format_version = {FORMAT_VERSION}")));
    assert!(text.contains("[lessons.quaternions.exercises.q1]"));
}

#[test]
fn saves_leave_no_temporary_files() {
    let (dir, path) = temp();
    let mut store = open_clean(&path);
    for i in 0..20 {
        store.record_attempt("l", "e", i % 3 == 0, i);
        store.save().expect("save");
    }
    assert_eq!(
        names_in(dir.path()),
        ["progress.toml", "progress.toml.lock"]
    );
}

fn assert_kept_aside(
    dir: &Path,
    path: &Path,
    tag: &str,
    contents: &[u8],
    warning: Option<Warning>,
) {
    let kept = match warning {
        Some(Warning::Unreadable { ref kept, .. }) if tag == "corrupt" => kept.clone(),
        Some(Warning::Newer { ref kept, .. }) if tag == "newer" => kept.clone(),
        other => panic!("expected a {tag} warning, got {other:?}"),
    };
    let message = warning.map(|w| w.to_string()).unwrap_or_default();
    assert!(message.contains(&kept.display().to_string()), "{message}");
    assert!(message.contains(&path.display().to_string()), "{message}");
    let name = kept
        .file_name()
        .expect("name")
        .to_string_lossy()
        .into_owned();
    assert!(name.starts_with(&format!("progress.toml.{tag}-")), "{name}");
    assert_eq!(kept.parent(), Some(dir));
    assert_eq!(
        fs::read(&kept).expect("kept file"),
        contents,
        "kept unchanged"
    );
    assert!(!path.exists(), "moved, not copied");
}

#[test]
fn a_corrupt_file_is_kept_aside_with_a_warning() {
    let (dir, path) = temp();
    let junk = b"format_version = 1\n[lessons.l\nstep = 3\n";
    fs::write(&path, junk).expect("write");
    let (mut store, warning) = open(&path);
    assert_kept_aside(dir.path(), &path, "corrupt", junk, warning);
    assert_eq!(store.progress(), &Progress::default());

    store.record_attempt("l", "e", true, 5);
    assert_eq!(store.save().expect("save"), []);
    assert_eq!(attempts(&on_disk(&path), "l", "e"), 1);
    assert_eq!(
        names_in(dir.path()).len(),
        3,
        "new file, lock and the kept one"
    );
}

#[test]
fn a_file_with_wrong_types_is_kept_aside() {
    let (dir, path) = temp();
    let wrong = b"format_version = 1\n[lessons.l]\nstep = \"three\"\n# end of gimbal progress\n";
    fs::write(&path, wrong).expect("write");
    let (_, warning) = open(&path);
    let message = warning.as_ref().map(|w| w.to_string()).unwrap_or_default();
    assert!(message.contains("does not match the format"), "{message}");
    assert_kept_aside(dir.path(), &path, "corrupt", wrong, warning);
}

#[test]
fn a_newer_version_is_kept_aside() {
    let (dir, path) = temp();
    let newer = format!(
        "format_version = {}\n[students.me]\nxp = 10\n",
        FORMAT_VERSION + 1
    );
    fs::write(&path, &newer).expect("write");
    let (store, warning) = open(&path);
    assert!(
        matches!(warning, Some(Warning::Newer { found, .. }) if found == i64::from(FORMAT_VERSION) + 1)
    );
    assert_kept_aside(dir.path(), &path, "newer", newer.as_bytes(), warning);
    assert_eq!(store.progress(), &Progress::default());
}

#[test]
fn a_truncated_file_is_kept_aside() {
    let (dir, path) = temp();
    let mut store = open_clean(&path);
    for (i, exercise) in ["a", "b", "c", "d"].into_iter().enumerate() {
        store.record_attempt("lesson", exercise, true, 100 + i as i64);
        store.mark_step_done("lesson", exercise, 100);
    }
    store.save().expect("save");
    let full = fs::read(&path).expect("read");
    let half = &full[..full.len() / 2];
    fs::write(&path, half).expect("write half");

    let (fresh, warning) = open(&path);
    assert_kept_aside(dir.path(), &path, "corrupt", half, warning);
    assert_eq!(fresh.progress(), &Progress::default());
}

#[test]
fn a_file_spoiled_during_a_session_is_kept_aside_and_the_session_goes_on() {
    let (dir, path) = temp();
    let mut store = open_clean(&path);
    store.record_attempt("l", "e", false, 1);
    store.save().expect("save");
    fs::write(&path, "garbage").expect("spoil");

    store.record_attempt("l", "e", false, 2);
    let warnings = store.save().expect("save");
    assert!(matches!(warnings.as_slice(), [Warning::Unreadable { .. }]));
    assert_eq!(
        attempts(&on_disk(&path), "l", "e"),
        2,
        "the session's own state survives"
    );
    assert_eq!(names_in(dir.path()).len(), 3);
}

#[test]
fn two_sessions_on_one_file_lose_nothing() {
    let (_dir, path) = temp();
    let mut a = open_clean(&path);
    let mut b = open_clean(&path);

    a.record_attempt("l", "e", false, 10);
    a.mark_step_done("l", "one", 10);
    a.set_position("l", 1, 10);
    b.record_attempt("l", "e", false, 5);
    b.record_hint("l", "e", 6);
    b.mark_step_done("l", "two", 6);
    b.set_position("m", 7, 6);
    a.save().expect("save a");
    b.save().expect("save b");

    // b now sees a's work too; a sees it after its next save.
    let disk = on_disk(&path);
    assert_eq!(b.progress(), &disk);
    let e = disk.exercise("l", "e").cloned().unwrap_or_default();
    assert_eq!((e.attempts, e.hints), (2, 1));
    assert_eq!((e.first_attempt, e.last_attempt), (Some(5), Some(10)));
    let done: Vec<_> = disk.lessons["l"].steps_done.iter().cloned().collect();
    assert_eq!(done, ["one", "two"]);
    assert_eq!(disk.last_lesson.as_deref(), Some("m"), "b saved last");

    a.record_attempt("l", "e", true, 20);
    b.record_reveal("l", "e", 21);
    b.save().expect("save b");
    a.save().expect("save a");
    let disk = on_disk(&path);
    assert_eq!(a.progress(), &disk);
    let e = disk.exercise("l", "e").cloned().unwrap_or_default();
    assert_eq!((e.attempts, e.solved, e.revealed), (3, true, true));
    assert_eq!(disk.resume_step("l"), 1);
    assert_eq!(disk.resume_step("m"), 7);
}

#[test]
fn a_reset_reaches_what_the_other_session_saved_before_it() {
    let (_dir, path) = temp();
    let mut a = open_clean(&path);
    let mut b = open_clean(&path);
    a.record_attempt("l", "e", true, 1);
    a.record_attempt("keep", "e", true, 1);
    a.save().expect("save a");
    b.reset_lesson("l");
    b.save().expect("save b");
    a.record_attempt("l", "e", false, 2);
    a.save().expect("save a");
    let disk = on_disk(&path);
    assert_eq!(
        attempts(&disk, "l", "e"),
        1,
        "only the attempt after the reset"
    );
    assert_eq!(disk.exercise("l", "e").map(|e| e.solved), Some(false));
    assert_eq!(attempts(&disk, "keep", "e"), 1);
}

#[test]
fn a_file_where_the_directory_should_be_is_an_error_not_a_panic() {
    let (dir, _) = temp();
    let blocker = dir.path().join("not-a-dir");
    fs::write(&blocker, "").expect("write");
    let path = blocker.join("progress.toml");
    assert!(matches!(Store::open(&path), Err(Error::Read { .. })));
}

#[test]
fn a_failed_save_is_an_error_and_keeps_the_changes_for_the_next_save() {
    let (dir, _) = temp();
    let sub = dir.path().join("sub");
    let path = sub.join("progress.toml");
    let mut store = open_clean(&path);
    store.record_attempt("l", "e", true, 1);
    fs::write(&sub, "a file where the directory should be").expect("write");
    let error = store.save().expect_err("the directory cannot be created");
    assert!(matches!(error, Error::CreateDir { .. }), "{error}");
    assert!(error.to_string().contains("sub"), "{error}");
    assert!(!store.is_saved());

    fs::remove_file(&sub).expect("remove");
    store.record_attempt("l", "e", false, 2);
    store.save().expect("save");
    assert_eq!(attempts(&on_disk(&path), "l", "e"), 2, "counted once each");
}

/// A lock held by another program (here `flock`, as a student might run by hand)
/// costs no solved exercise: the save says who holds the lock, the session keeps the
/// change, and the first save after the lock is free writes it.
#[cfg(target_os = "linux")]
#[test]
fn a_busy_lock_never_loses_a_solved_exercise() {
    let (_dir, path) = temp();
    let mut store = open_clean(&path);
    store.record_attempt("l", "e", false, 1);
    store.save().expect("the first save");
    let holder = LockHolder::hold(&path, 120);

    // A new session starts at once on what the file holds.
    let (other, _) = Store::open(&path).expect("opened while the lock is busy");
    assert_eq!(attempts(other.progress(), "l", "e"), 1);

    store.record_attempt("l", "e", true, 2);
    for _ in 0..2 {
        let error = store.save().expect_err("the lock is busy");
        let message = error.to_string();
        assert!(matches!(error, Error::LockBusy { .. }), "{message}");
        assert!(
            message.contains(&format!("held by process {}", holder.id())),
            "the holder is named: {message}"
        );
        assert!(message.contains("kept in this session"), "{message}");
        assert!(!message.contains("another gimbal session"), "{message}");
        assert!(!store.is_saved());
        assert!(
            store
                .progress()
                .exercise("l", "e")
                .is_some_and(|e| e.solved)
        );
    }

    // The session ends with the lock still busy: its work goes to a journal beside the file.
    store.record_hint("l", "e", 3);
    let journal = store
        .save_or_journal()
        .expect("kept in a journal")
        .expect("a journal was written");
    assert!(store.is_saved(), "nothing is left only in memory");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = std::fs::metadata(&journal).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o600, "the journal is private");
    }
    assert!(
        !on_disk(&path).exercise("l", "e").unwrap().solved,
        "not in the file yet"
    );

    holder.release();
    // The next session takes the journal into the file when it opens, once.
    let (next, _) = Store::open(&path).expect("opens");
    assert!(!journal.exists(), "the journal is replayed and removed");
    let saved = on_disk(&path);
    let e = saved.exercise("l", "e").expect("recorded");
    assert!(e.solved);
    assert_eq!((e.attempts, e.hints), (2, 1), "counted once each");
    assert!(next.progress().exercise("l", "e").is_some_and(|e| e.solved));
    let (_again, _) = Store::open(&path).expect("opens");
    assert_eq!(on_disk(&path).exercise("l", "e").unwrap().attempts, 2);
}

#[cfg(unix)]
/// The child side of the tests that run other processes: with `GIMBAL_CHILD_TARGET`
/// set, records an attempt and saves, `GIMBAL_CHILD_SAVES` times (or until killed,
/// for at most 20 s). Without it, does nothing.
#[test]
#[ignore = "the child process of the two-process tests; they run it with --ignored"]
fn child_session() {
    let Some(target) = std::env::var_os("GIMBAL_CHILD_TARGET") else {
        return;
    };
    let saves: Option<i64> = std::env::var("GIMBAL_CHILD_SAVES")
        .ok()
        .and_then(|n| n.parse().ok());
    let (mut store, _) = Store::open(PathBuf::from(target)).expect("open");
    let start = std::time::Instant::now();
    let mut i: i64 = 0;
    while saves.map_or(start.elapsed().as_secs() < 20, |n| i < n) {
        i += 1;
        store.record_attempt("l", &format!("exercise-{}", i % 50), i % 7 == 0, i);
        store.mark_step_done("l", &format!("step-{i}"), i);
        store.save().expect("save");
    }
}

fn spawn_child(path: &Path, saves: Option<u32>) -> std::process::Child {
    let exe = std::env::current_exe().expect("test binary");
    let mut command = std::process::Command::new(exe);
    command
        .args([
            "--exact",
            &crate::common::run::child_test(module_path!(), "child_session"),
            "--ignored",
            "--test-threads=1",
        ])
        .env("GIMBAL_CHILD_TARGET", path)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null());
    if let Some(saves) = saves {
        command.env("GIMBAL_CHILD_SAVES", saves.to_string());
    }
    command.spawn().expect("spawn")
}

fn total_attempts(progress: &Progress) -> u32 {
    progress
        .lesson("l")
        .map_or(0, |l| l.exercises.values().map(|e| e.attempts).sum())
}

#[test]
fn two_processes_saving_at_once_add_up() {
    let (_dir, path) = temp();
    let children = [spawn_child(&path, Some(150)), spawn_child(&path, Some(150))];
    for mut child in children {
        assert!(child.wait().expect("wait").success());
    }
    let disk = on_disk(&path);
    assert_eq!(total_attempts(&disk), 300);
    assert_eq!(
        disk.lessons["l"].steps_done.len(),
        150,
        "step-1 ..= step-150 from both"
    );
}

#[test]
fn a_kill_mid_save_leaves_a_whole_file() {
    let (dir, path) = temp();
    let mut total = 0;
    for round in 0..12u64 {
        let mut child = spawn_child(&path, None);
        std::thread::sleep(std::time::Duration::from_millis(60 + 37 * round));
        child.kill().expect("kill");
        child.wait().expect("wait");
        if !path.exists() {
            continue; // killed before its first save
        }
        let now = total_attempts(&on_disk(&path));
        assert!(now >= total, "round {round}: {now} attempts after {total}");
        total = now;
    }
    assert!(total > 0, "the child saved at least once");
    let names = names_in(dir.path());
    assert!(
        names
            .iter()
            .all(|n| n == "progress.toml" || n == "progress.toml.lock"),
        "the temporaries of killed saves are cleared: {names:?}"
    );
}

/// One step of the property test below: an event in session 0 or 1, or a save.
#[derive(Debug, Clone)]
enum Op {
    Attempt(usize, usize, usize, bool),
    Hint(usize, usize, usize),
    Reveal(usize, usize, usize),
    StepDone(usize, usize, usize),
    Position(usize, usize, u32),
    ResetLesson(usize, usize),
    Save(usize),
}

const LESSONS: [&str; 2] = ["affine", "quat"];
const EXERCISES: [&str; 3] = ["e0", "e1", "e2"];

fn op() -> impl Strategy<Value = Op> {
    let s = 0..2usize;
    let l = 0..LESSONS.len();
    let e = 0..EXERCISES.len();
    prop_oneof![
        6 => (s.clone(), l.clone(), e.clone(), any::<bool>()).prop_map(|(s, l, e, c)| Op::Attempt(s, l, e, c)),
        3 => (s.clone(), l.clone(), e.clone()).prop_map(|(s, l, e)| Op::Hint(s, l, e)),
        1 => (s.clone(), l.clone(), e.clone()).prop_map(|(s, l, e)| Op::Reveal(s, l, e)),
        2 => (s.clone(), l.clone(), 0..4usize).prop_map(|(s, l, st)| Op::StepDone(s, l, st)),
        2 => (s.clone(), l.clone(), 0..9u32).prop_map(|(s, l, st)| Op::Position(s, l, st)),
        1 => (s.clone(), l).prop_map(|(s, l)| Op::ResetLesson(s, l)),
        4 => s.prop_map(Op::Save),
    ]
}

/// What the file must hold: per (lesson, exercise) attempts, hints, solved, revealed,
/// built from each session's events (at their times) in the order the sessions saved them.
/// A right attempt solves unless the solution was shown at its time or before.
#[derive(Debug, Default, Clone, PartialEq)]
struct Expected {
    exercises: std::collections::BTreeMap<(usize, usize), (u32, u32, bool, bool)>,
    /// When each exercise's solution was first shown.
    shown: std::collections::BTreeMap<(usize, usize), i64>,
    steps: std::collections::BTreeSet<(usize, usize)>,
}

impl Expected {
    fn apply(&mut self, op: &Op, at: i64) {
        match *op {
            Op::Attempt(_, l, e, c) => {
                let shown = self.shown.get(&(l, e)).is_some_and(|t| *t <= at);
                let entry = self.exercises.entry((l, e)).or_default();
                entry.0 += 1;
                entry.2 |= c && !shown;
            }
            Op::Hint(_, l, e) => self.exercises.entry((l, e)).or_default().1 += 1,
            Op::Reveal(_, l, e) => {
                self.exercises.entry((l, e)).or_default().3 = true;
                let t = self.shown.entry((l, e)).or_insert(at);
                *t = (*t).min(at);
            }
            Op::StepDone(_, l, st) => {
                self.steps.insert((l, st));
            }
            Op::ResetLesson(_, l) => {
                self.exercises.retain(|&(lesson, _), _| lesson != l);
                self.shown.retain(|&(lesson, _), _| lesson != l);
                self.steps.retain(|&(lesson, _)| lesson != l);
            }
            Op::Position(..) | Op::Save(_) => {}
        }
    }

    fn check(&self, disk: &Progress) -> Result<(), TestCaseError> {
        for (l, lesson) in LESSONS.iter().enumerate() {
            for (e, exercise) in EXERCISES.iter().enumerate() {
                let want = self.exercises.get(&(l, e)).copied().unwrap_or_default();
                let got = disk
                    .exercise(lesson, exercise)
                    .map_or((0, 0, false, false), |r| {
                        (r.attempts, r.hints, r.solved, r.revealed)
                    });
                prop_assert_eq!(got, want, "{} {}", lesson, exercise);
            }
            let want: Vec<String> = (0..4)
                .filter(|st| self.steps.contains(&(l, *st)))
                .map(|st| format!("s{st}"))
                .collect();
            let got: Vec<String> = disk
                .lesson(lesson)
                .map(|r| r.steps_done.iter().cloned().collect())
                .unwrap_or_default();
            prop_assert_eq!(got, want);
        }
        Ok(())
    }
}

fn record(store: &mut Store, op: &Op, at: i64) {
    match *op {
        Op::Attempt(_, l, e, c) => store.record_attempt(LESSONS[l], EXERCISES[e], c, at),
        Op::Hint(_, l, e) => store.record_hint(LESSONS[l], EXERCISES[e], at),
        Op::Reveal(_, l, e) => store.record_reveal(LESSONS[l], EXERCISES[e], at),
        Op::StepDone(_, l, st) => store.mark_step_done(LESSONS[l], &format!("s{st}"), at),
        Op::Position(_, l, st) => store.set_position(LESSONS[l], st, at),
        Op::ResetLesson(_, l) => store.reset_lesson(LESSONS[l]),
        Op::Save(_) => {}
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        failure_persistence: crate::common::run::regressions_beside(),
        ..ProptestConfig::with_cases(48)
    })]

    #[test]
    fn two_interleaved_sessions_add_up(ops in proptest::collection::vec(op(), 1..40)) {
        let (dir, path) = temp();
        let mut stores = [open_clean(&path), open_clean(&path)];
        let mut pending: [Vec<(i64, Op)>; 2] = [Vec::new(), Vec::new()];
        let mut expected = Expected::default();
        let all_saves = [Op::Save(0), Op::Save(1)];
        for (at, op) in ops.iter().chain(&all_saves).enumerate() {
            let at = i64::try_from(at).unwrap_or(i64::MAX);
            match *op {
                Op::Save(s) => {
                    for (when, done) in pending[s].drain(..) {
                        expected.apply(&done, when);
                    }
                    let warnings = stores[s].save();
                    prop_assert_eq!(warnings.ok(), Some(Vec::new()));
                    let disk = on_disk(&path);
                    prop_assert_eq!(stores[s].progress(), &disk);
                    expected.check(&disk)?;
                    let names = names_in(dir.path());
                    prop_assert_eq!(names, ["progress.toml", "progress.toml.lock"]);
                }
                Op::Attempt(s, ..) | Op::Hint(s, ..) | Op::Reveal(s, ..) | Op::StepDone(s, ..)
                | Op::Position(s, ..) | Op::ResetLesson(s, _) => {
                    record(&mut stores[s], op, at);
                    pending[s].push((at, op.clone()));
                }
            }
        }
    }
}

#[test]
fn a_version_1_file_is_read_and_written_as_version_2_without_loss() {
    let (_dir, path) = temp();
    let v1 = "# gimbal progress\nformat_version = 1\nlast_lesson = \"l\"\n\n[lessons.l]\nstep = 2\nsteps_done = [\"a\"]\n\n[lessons.l.exercises.e]\nattempts = 3\nhints = 1\nsolved = true\n# end of gimbal progress\n";
    fs::write(&path, v1).unwrap();
    let mut store = open_clean(&path);
    let before = store.progress().clone();
    assert_eq!(
        before.exercise("l", "e").map(|e| (e.attempts, e.solved)),
        Some((3, true))
    );
    assert_eq!(before.student, None);
    store.set_student("kim");
    store.new_variant("l", "e", 5);
    store.save().unwrap();
    let text = fs::read_to_string(&path).unwrap();
    assert!(text.contains("format_version = 2"), "{text}");
    let after = on_disk(&path);
    assert_eq!(after.student.as_deref(), Some("kim"));
    let e = after.exercise("l", "e").unwrap();
    assert_eq!((e.attempts, e.hints, e.solved, e.variant), (3, 1, true, 1));
    assert_eq!(after.resume_step("l"), 2);
    // A file's student stays the first one set; two sessions' new variants add up.
    let mut other = open_clean(&path);
    other.set_student("lee");
    other.new_variant("l", "e", 6);
    store.new_variant("l", "e", 7);
    other.save().unwrap();
    store.save().unwrap();
    let merged = on_disk(&path);
    assert_eq!(merged.student.as_deref(), Some("kim"));
    assert_eq!(merged.variant("l", "e"), 3);
}
