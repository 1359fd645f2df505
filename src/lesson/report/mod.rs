//! What `gimbal check` and `gimbal test` found, per lesson file, and its forms: text
//! (compiler-style lines and a summary), JSON (like Exercism's results.json) and JUnit
//! XML for CI dashboards. Every file contributes cases: each problem loading or checking
//! it is an error; a file without problems is a passing `check`; each scripted test
//! passes, fails, or is an error when its exercise cannot judge.

mod json;
mod junit;

pub use json::json;
pub use junit::junit;

use std::time::Duration;

use super::diagnostic::Diagnostic;
use super::runner::Outcome;

/// Where a problem was found: reading or parsing the file, validating the lesson, or the
/// shortcut search (`gimbal check --shortcuts`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    Load,
    Check,
    Shortcut,
}

impl Stage {
    pub fn name(self) -> &'static str {
        match self {
            Stage::Load => "load",
            Stage::Check => "check",
            Stage::Shortcut => "shortcut",
        }
    }
}

/// A problem with a lesson file.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    pub stage: Stage,
    pub diagnostic: Diagnostic,
}

/// One lesson file's results.
#[derive(Debug, Clone)]
pub struct FileReport {
    pub path: String,
    /// The lesson's id, when the file loaded.
    pub lesson: Option<String>,
    pub problems: Vec<Problem>,
    /// Its scripted tests (`gimbal test` only).
    pub tests: Vec<Outcome>,
    /// How long loading and checking it took (its tests are timed each).
    pub time: Duration,
}

/// One case of a file's results.
#[derive(Debug, Clone, Copy)]
pub enum Case<'a> {
    /// The file has no problems.
    Checked,
    Problem(&'a Problem),
    Test(&'a Outcome),
}

impl Case<'_> {
    /// `"pass"`, `"fail"` or `"error"`.
    pub fn status(&self) -> &'static str {
        match self {
            Case::Checked => "pass",
            Case::Problem(_) => "error",
            Case::Test(o) => o.status(),
        }
    }
}

impl FileReport {
    /// The name reports group the file's cases under: its lesson id, else its path.
    pub fn name(&self) -> &str {
        self.lesson.as_deref().unwrap_or(&self.path)
    }

    /// The file's cases: its problems (or a passing check), then its tests.
    pub fn cases(&self) -> Vec<Case<'_>> {
        let mut out: Vec<Case<'_>> = if self.problems.is_empty() {
            vec![Case::Checked]
        } else {
            self.problems.iter().map(Case::Problem).collect()
        };
        out.extend(self.tests.iter().map(Case::Test));
        out
    }

    /// Loading and checking, and every test.
    pub fn total_time(&self) -> Duration {
        self.tests.iter().map(|t| t.time).sum::<Duration>() + self.time
    }
}

/// Cases counted by status.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Counts {
    pub passed: usize,
    pub failed: usize,
    pub errors: usize,
}

impl Counts {
    pub fn of<'a>(cases: impl IntoIterator<Item = Case<'a>>) -> Counts {
        let mut c = Counts::default();
        for case in cases {
            match case.status() {
                "pass" => c.passed += 1,
                "fail" => c.failed += 1,
                _ => c.errors += 1,
            }
        }
        c
    }

    pub fn total(&self) -> usize {
        self.passed + self.failed + self.errors
    }

    /// `"pass"`, `"fail"` when a case failed, `"error"` when one is an error.
    pub fn status(&self) -> &'static str {
        if self.errors > 0 {
            "error"
        } else if self.failed > 0 {
            "fail"
        } else {
            "pass"
        }
    }
}

/// Everything found in a set of lesson files.
#[derive(Debug, Clone, Default)]
pub struct Report {
    pub files: Vec<FileReport>,
    pub time: Duration,
}

impl Report {
    pub fn counts(&self) -> Counts {
        Counts::of(self.files.iter().flat_map(FileReport::cases))
    }

    /// True when nothing failed and nothing is an error.
    pub fn ok(&self) -> bool {
        self.counts().status() == "pass"
    }

    /// Every problem, file by file.
    pub fn problems(&self) -> impl Iterator<Item = &Problem> {
        self.files.iter().flat_map(|f| &f.problems)
    }
}

/// Where a test is: `path:line` (the line of its input), or the path when unknown.
pub fn test_place(o: &Outcome) -> String {
    if o.line == 0 {
        o.path.clone()
    } else {
        format!("{}:{}", o.path, o.line)
    }
}

/// `gimbal test` as text: each problem as `path:line:col: message`, each failed test as
/// `path:line: lesson/step/exercise: input `…`: why`, then `N passed, N failed, N errors`.
pub fn text(report: &Report) -> String {
    let mut s = String::new();
    for p in report.problems() {
        s.push_str(&format!("{}\n", p.diagnostic));
    }
    for f in &report.files {
        for o in f.tests.iter().filter(|o| !o.passed) {
            let why = if o.verdict.is_some() {
                o.message.clone()
            } else {
                format!("the exercise cannot judge answers: {}", o.message)
            };
            s.push_str(&format!(
                "{}: {}/{}/{}: input `{}`: {why}\n",
                test_place(o),
                o.lesson,
                o.step,
                o.exercise,
                o.shown_input()
            ));
        }
    }
    s.push_str(&summary(&report.counts(), &lessons_read(report)));
    s.push('\n');
    s
}

/// `N passed, N failed, N errors (18 lessons in 2 folders)`.
pub fn summary(c: &Counts, read: &str) -> String {
    format!(
        "{} passed, {} failed, {} errors ({read})",
        c.passed, c.failed, c.errors
    )
}

/// What a run read: `18 lessons in 2 folders` (every lesson file, loaded or not, and the
/// folders they are in), so that a CI log shows a run that read less than it should.
pub fn lessons_read(report: &Report) -> String {
    let folders: std::collections::BTreeSet<&str> = report
        .files
        .iter()
        .map(|f| f.path.rsplit_once('/').map_or(".", |(dir, _)| dir))
        .collect();
    let n = report.files.len();
    format!(
        "{n} {} in {} {}",
        if n == 1 { "lesson" } else { "lessons" },
        folders.len(),
        if folders.len() == 1 {
            "folder"
        } else {
            "folders"
        }
    )
}
