//! A class's progress at a glance, from the students' progress files: per student and
//! lesson, how the exercises were solved (alone, after hints, after the solution), tries,
//! active time and when the student was last seen; per exercise, how many solved it, the
//! median tries to solve, and the most common mistakes — by the checker's diagnosis and by
//! the lesson's feedback rule — which is what tells an instructor the class's misconceptions.
//! Pure, except [`gather`], which reads the files (and never changes them). One student's
//! own table (`gimbal list`) is `list`.

pub mod list;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::check::Status;
use crate::progress::{
    ExerciseRecord, ExerciseStatus, LessonOutline, LessonStatus, Progress, Timestamp, read_many,
    summarize,
};

/// Gaps between a student's events longer than this are not counted as active time.
pub const IDLE_GAP: Timestamp = 5 * 60;

/// How many of the most common mistakes an exercise lists.
pub const TOP_MISTAKES: usize = 3;

/// One student's standing in one lesson.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StudentLesson {
    pub student: String,
    pub lesson: String,
    /// `not_started`, `in_progress` or `done` (every step done), or `never_connected`
    /// for a roster's student with no progress file ([`add_absent`]).
    pub status: &'static str,
    pub solved_alone: u32,
    pub solved_with_hints: u32,
    pub solved_after_solution: u32,
    /// Exercises of the lesson solved neither way.
    pub open: u32,
    pub exercises: u32,
    pub tries: u32,
    /// Seconds between logged events, gaps over [`IDLE_GAP`] left out.
    pub active_seconds: i64,
    /// The latest event's time (Unix seconds), if any.
    pub last_seen: Option<Timestamp>,
    /// The student's name, where the progress file has one (the lab's roster gives it).
    pub name: Option<String>,
}

/// A mistake and how many attempts made it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Mistake {
    /// A diagnosis code (`transpose`, `reversed_order`, …) or the name of the lesson's feedback rule (its id, else the first words of its message).
    pub mistake: String,
    pub count: u32,
}

/// A wrong answer, as typed (spaces left out), and how many attempts gave it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct WrongAnswer {
    pub answer: String,
    pub count: u32,
}

/// An answer written the way two students' answers compare: without spaces.
fn normalised(typed: &str) -> String {
    typed.chars().filter(|c| !c.is_whitespace()).collect()
}

/// One exercise across the class.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExerciseStats {
    pub lesson: String,
    pub exercise: String,
    pub students: u32,
    pub solved: u32,
    /// Median graded tries of those who solved it, over all their variants.
    pub median_tries: Option<f64>,
    pub mistakes: Vec<Mistake>,
    /// For an exercise whose data are the same for everyone, its most common wrong
    /// answers (empty when each student has their own numbers: answers do not compare).
    pub wrong_answers: Vec<WrongAnswer>,
}

/// A file that could not be used, and why (it is skipped, never changed).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Unreadable {
    pub path: String,
    pub reason: String,
}

/// The whole report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    pub students: Vec<StudentLesson>,
    pub exercises: Vec<ExerciseStats>,
    pub unreadable: Vec<Unreadable>,
}

fn status_key(s: LessonStatus) -> &'static str {
    match s {
        LessonStatus::NotStarted => "not_started",
        LessonStatus::InProgress => "in_progress",
        LessonStatus::Done => "done",
    }
}

/// Seconds of activity in sorted event times: the sum of gaps of at most [`IDLE_GAP`].
fn active(times: &[Timestamp]) -> i64 {
    times
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|g| (0..=IDLE_GAP).contains(g))
        .sum()
}

fn median(mut xs: Vec<u32>) -> Option<f64> {
    if xs.is_empty() {
        return None;
    }
    xs.sort_unstable();
    let n = xs.len();
    Some(if n % 2 == 1 {
        f64::from(xs[n / 2])
    } else {
        (f64::from(xs[n / 2 - 1]) + f64::from(xs[n / 2])) / 2.0
    })
}

/// The report over `files` (each a student's name for the report, and the file's progress
/// or why it could not be read), for the lessons `outlines` (only `lesson` when given).
pub fn report(
    files: &[(String, Result<Progress, String>)],
    outlines: &[LessonOutline<'_>],
    lesson: Option<&str>,
) -> Report {
    let outlines: Vec<&LessonOutline<'_>> = outlines
        .iter()
        .filter(|o| lesson.is_none_or(|l| l == o.id))
        .collect();
    let mut students = Vec::new();
    let mut unreadable = Vec::new();
    // (lesson, exercise) → (students with a record, solved, tries of solvers, mistakes,
    // wrong answers)
    type Tally = (
        u32,
        u32,
        Vec<u32>,
        BTreeMap<String, u32>,
        BTreeMap<String, u32>,
    );
    let mut tallies: BTreeMap<(String, String), Tally> = BTreeMap::new();
    for (name, file) in files {
        let progress = match file {
            Ok(p) => p,
            Err(reason) => {
                unreadable.push(Unreadable {
                    path: name.clone(),
                    reason: reason.clone(),
                });
                continue;
            }
        };
        let student = progress.student.clone().unwrap_or_else(|| name.clone());
        let owned: Vec<LessonOutline<'_>> = outlines.iter().map(|o| (*o).clone()).collect();
        let summary = summarize(progress, &owned);
        for (o, s) in outlines.iter().zip(&summary.lessons) {
            let record = progress.lesson(o.id);
            let exercises: Vec<(&str, Option<&ExerciseRecord>)> = o
                .exercises
                .iter()
                .map(|e| (*e, record.and_then(|r| r.exercises.get(*e))))
                .collect();
            let mut row = StudentLesson {
                student: student.clone(),
                lesson: o.id.to_string(),
                status: status_key(s.status),
                solved_alone: 0,
                solved_with_hints: 0,
                solved_after_solution: 0,
                open: 0,
                exercises: u32::try_from(o.exercises.len()).unwrap_or(u32::MAX),
                tries: 0,
                active_seconds: 0,
                last_seen: None,
                name: progress.name.clone(),
            };
            let mut times = Vec::new();
            for (id, e) in &exercises {
                let Some(e) = e else { continue };
                row.tries += e.attempts;
                // Solved on fresh numbers after another variant's solution is solved; a
                // file written before variants were told apart keeps its old reading.
                let legacy_after = e.revealed && e.revealed_variant.is_none();
                match (e.status(), legacy_after, e.hints > 0) {
                    (ExerciseStatus::SolvedAfterSolution, ..)
                    | (ExerciseStatus::Solved, true, _) => {
                        row.solved_after_solution += 1;
                    }
                    (ExerciseStatus::Solved, false, true) => row.solved_with_hints += 1,
                    (ExerciseStatus::Solved, false, false) => row.solved_alone += 1,
                    (ExerciseStatus::Open, ..) => {}
                }
                times.extend(e.log.iter().map(|a| a.at));
                times.extend(e.last_attempt);
                let t = tallies
                    .entry((o.id.to_string(), id.to_string()))
                    .or_default();
                t.0 += 1;
                if e.status() == ExerciseStatus::Solved {
                    t.1 += 1;
                    t.2.push(e.attempts);
                }
                for a in e.log.iter().filter(|a| a.verdict != Status::Correct) {
                    if o.same_data.contains(id) {
                        *t.4.entry(normalised(&a.typed)).or_default() += 1;
                    }
                    // A rule by its name; a log from before rules had names, by the
                    // lesson's rule of that number.
                    let legacy = || {
                        let r = a.rule? as usize;
                        o.rules
                            .iter()
                            .find(|(e, _)| e == id)?
                            .1
                            .get(r.checked_sub(1)?)
                            .cloned()
                    };
                    let key = match (&a.diagnosis, &a.rule_name) {
                        (Some(d), _) => d.clone(),
                        (None, Some(n)) => n.clone(),
                        (None, None) => match legacy().or_else(|| a.mistake()) {
                            Some(k) => k,
                            None => continue,
                        },
                    };
                    *t.3.entry(key).or_default() += 1;
                }
            }
            row.open = row.exercises.saturating_sub(
                row.solved_alone + row.solved_with_hints + row.solved_after_solution,
            );
            times.sort_unstable();
            times.dedup();
            row.active_seconds = active(&times);
            row.last_seen = times.last().copied();
            students.push(row);
        }
    }
    let exercises = outlines
        .iter()
        .flat_map(|o| o.exercises.iter().map(move |e| (o.id, *e)))
        .map(|(l, e)| {
            let (students, solved, tries, mistakes, answers) = tallies
                .remove(&(l.to_string(), e.to_string()))
                .unwrap_or_default();
            let mut mistakes: Vec<Mistake> = mistakes
                .into_iter()
                .map(|(mistake, count)| Mistake { mistake, count })
                .collect();
            mistakes.sort_by(|a, b| b.count.cmp(&a.count).then(a.mistake.cmp(&b.mistake)));
            mistakes.truncate(TOP_MISTAKES);
            let mut wrong_answers: Vec<WrongAnswer> = answers
                .into_iter()
                .map(|(answer, count)| WrongAnswer { answer, count })
                .collect();
            wrong_answers.sort_by(|a, b| b.count.cmp(&a.count).then(a.answer.cmp(&b.answer)));
            wrong_answers.truncate(TOP_MISTAKES);
            ExerciseStats {
                lesson: l.to_string(),
                exercise: e.to_string(),
                students,
                solved,
                median_tries: median(tries),
                mistakes,
                wrong_answers,
            }
        })
        .collect();
    Report {
        students,
        exercises,
        unreadable,
    }
}

/// Rows for the students of a roster (id and name) that have none in `r`: one a lesson
/// of `lessons`, `never_connected`, after the others (so the report lists the whole class).
pub fn add_absent(r: &mut Report, roster: &[(String, Option<String>)], lessons: &[&str]) {
    for (id, name) in roster {
        if r.students.iter().any(|s| &s.student == id) {
            continue;
        }
        for lesson in lessons {
            r.students.push(StudentLesson {
                student: id.clone(),
                lesson: lesson.to_string(),
                status: NEVER_CONNECTED,
                solved_alone: 0,
                solved_with_hints: 0,
                solved_after_solution: 0,
                open: 0,
                exercises: 0,
                tries: 0,
                active_seconds: 0,
                last_seen: None,
                name: name.clone(),
            });
        }
    }
}

/// The status of a roster's student who never connected.
pub const NEVER_CONNECTED: &str = "never_connected";

/// The progress files of `paths` (each file as it is, each folder's `*.toml` files,
/// sorted), read on every core (`read_many`): each with its student's name for the report (the file's stem) and its
/// progress, or why it could not be read.
pub fn gather(paths: &[PathBuf]) -> Vec<(String, Result<Progress, String>)> {
    let mut files = Vec::new();
    for p in paths {
        match crate::files::toml_files_in(p) {
            Ok(found) => files.extend(found),
            Err(_) => files.push(p.clone()),
        }
    }
    files
        .iter()
        .map(|p| name(p))
        .zip(read_many(&files))
        .collect()
}

/// A progress file's student name for the report: its stem.
fn name(p: &Path) -> String {
    p.file_stem().map_or_else(
        || p.display().to_string(),
        |s| s.to_string_lossy().into_owned(),
    )
}

/// One row per student and lesson, RFC 4180 quoting (the `csv` crate). (`--bom` puts a
/// UTF-8 byte-order mark before it, for spreadsheets that need one to read Korean names.)
pub fn csv(r: &Report) -> Result<String, csv::Error> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for row in &r.students {
        w.serialize(row)?;
    }
    let bytes = w.into_inner().map_err(|e| e.into_error())?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::progress::Attempt;

    #[test]
    fn a_roster_adds_its_students_who_never_connected() {
        let mut kim = Progress::default();
        kim.set_student("kim");
        let mut r = report(&[("kim".into(), Ok(kim))], &[outline()], None);
        let roster = [
            ("kim".to_string(), None),
            ("lee".to_string(), Some("Lee".to_string())),
        ];
        add_absent(&mut r, &roster, &["l"]);
        assert_eq!(r.students.len(), 2);
        assert_eq!(r.students[1].student, "lee");
        assert_eq!(r.students[1].status, NEVER_CONNECTED);
        assert_eq!(r.students[1].name.as_deref(), Some("Lee"));
    }

    fn outline() -> LessonOutline<'static> {
        LessonOutline {
            id: "l",
            title: "L",
            steps: vec!["a", "b"],
            exercises: vec!["e", "f"],
            same_data: vec!["f"],
            rules: vec![("e", vec!["mirror".into(), "swapped-rows".into()])],
        }
    }

    fn wrong(at: Timestamp, diagnosis: Option<&str>, rule: Option<u32>) -> Attempt {
        Attempt {
            at,
            typed: "x".into(),
            verdict: Status::Incorrect,
            diagnosis: diagnosis.map(str::to_string),
            rule,
            ..Attempt::default()
        }
    }

    #[test]
    fn the_report_separates_how_students_solved_and_names_the_common_mistakes() {
        let mut kim = Progress::default();
        kim.set_student("kim");
        kim.set_name("Kim Min-jun");
        kim.record_logged(
            "l",
            "e",
            false,
            100,
            Some(&wrong(100, Some("transpose"), None)),
        );
        kim.record_logged(
            "l",
            "e",
            true,
            160,
            Some(&Attempt {
                at: 160,
                verdict: Status::Correct,
                ..Attempt::default()
            }),
        );
        kim.record_hint("l", "f", 2000);
        kim.record_logged("l", "f", true, 2010, None);
        let mut lee = Progress::default();
        lee.record_logged(
            "l",
            "e",
            false,
            50,
            Some(&wrong(50, Some("transpose"), None)),
        );
        // A log from before rules had names: rule 2 of the lesson, by its name.
        lee.record_logged("l", "e", false, 60, Some(&wrong(60, None, Some(2))));
        // Shown (an exercise without numbers of its own: it completes), then typed.
        lee.record_solution_shown("l", "e", 70, 0, true);
        lee.record_logged("l", "e", true, 80, None);
        let files = vec![
            ("kim.toml".to_string(), Ok(kim)),
            ("lee.toml".to_string(), Ok(lee)),
            ("bad.toml".to_string(), Err("it is cut short".to_string())),
        ];
        let r = report(&files, &[outline()], None);
        assert_eq!(
            r.unreadable,
            [Unreadable {
                path: "bad.toml".into(),
                reason: "it is cut short".into()
            }]
        );
        let kim = &r.students[0];
        assert_eq!(kim.student, "kim", "the file's own student id");
        assert_eq!(kim.name.as_deref(), Some("Kim Min-jun"), "and its name");
        assert_eq!(
            (
                kim.solved_alone,
                kim.solved_with_hints,
                kim.solved_after_solution
            ),
            (1, 1, 0)
        );
        assert_eq!(kim.active_seconds, 60, "the 30-minute gap is idle");
        assert_eq!(kim.last_seen, Some(2010));
        let lee = &r.students[1];
        assert_eq!(lee.student, "lee.toml", "no id in the file: its name");
        assert_eq!((lee.solved_after_solution, lee.tries), (1, 3));
        assert_eq!((kim.open, lee.open), (0, 1), "lee never tried f");
        let e = &r.exercises[0];
        // Solved after the solution is not solved: only kim's counts, and her tries.
        assert_eq!((e.students, e.solved, e.median_tries), (2, 1, Some(2.0)));
        assert_eq!(
            e.mistakes[0],
            Mistake {
                mistake: "transpose".into(),
                count: 2
            }
        );
        assert_eq!(
            e.mistakes[1],
            Mistake {
                mistake: "swapped-rows".into(),
                count: 1
            }
        );
        // Answers compare only where everyone has the same data: f, not e.
        assert!(e.wrong_answers.is_empty());
        let mut kim = Progress::default();
        for (at, typed) in [(10, "[1, 2]"), (20, "[1,2]"), (30, "[2, 1]")] {
            let a = Attempt {
                typed: typed.into(),
                ..wrong(at, None, None)
            };
            kim.record_logged("l", "f", false, at, Some(&a));
        }
        let r = report(&[("kim".into(), Ok(kim))], &[outline()], None);
        assert_eq!(
            r.exercises[1].wrong_answers,
            [
                WrongAnswer {
                    answer: "[1,2]".into(),
                    count: 2
                },
                WrongAnswer {
                    answer: "[2,1]".into(),
                    count: 1
                }
            ]
        );
        // One lesson only.
        assert!(
            report(&files, &[outline()], Some("other"))
                .students
                .is_empty()
        );
    }
}
