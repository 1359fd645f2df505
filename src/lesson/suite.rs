//! `gimbal check` and `gimbal test` over a set of lesson files: each loaded and validated
//! (and, for `test`, its scripted tests run), timed, into a [`Report`].

use std::time::Instant;

use super::diagnostic::Diagnostic;
use super::load::{Loaded, Source, parse};
use super::report::{FileReport, Problem, Report, Stage};
use super::runner;
use super::validate::{check_lesson, check_lesson_but_tests, check_set, require_language};
use crate::text::Lang;

/// What to do with each lesson.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Validate it (`gimbal check`): a failing scripted test is a problem of the lesson.
    Check,
    /// Validate it and run its scripted tests (`gimbal test`), which are reported as tests.
    Test,
}

/// The report on `unreadable` files (each a load problem) and on `sources`, in that order.
/// Prerequisites may name `also_known` lessons besides those given; every text a student
/// sees must be written in each of the `required` languages too. The tests' verdicts
/// carry their messages in `lang`.
pub fn run(
    unreadable: Vec<Diagnostic>,
    sources: Vec<Source>,
    also_known: &[String],
    mode: Mode,
    required: &[Lang],
    lang: Lang,
) -> Report {
    let start = Instant::now();
    let problem = |stage, diagnostic| Problem { stage, diagnostic };
    let mut files: Vec<FileReport> = unreadable
        .into_iter()
        .map(|d| FileReport {
            path: d.path.clone(),
            lesson: None,
            problems: vec![problem(Stage::Load, d)],
            tests: Vec::new(),
            time: Default::default(),
        })
        .collect();
    let mut loaded: Vec<(usize, Loaded)> = Vec::new();
    for source in sources {
        let t = Instant::now();
        let mut file = FileReport {
            path: source.path.clone(),
            lesson: None,
            problems: Vec::new(),
            tests: Vec::new(),
            time: Default::default(),
        };
        match parse(&source) {
            Ok(lesson) => {
                file.lesson = Some(lesson.id.clone());
                loaded.push((files.len(), Loaded { source, lesson }));
            }
            Err(d) => file.problems.push(problem(Stage::Load, d)),
        }
        file.time = t.elapsed();
        files.push(file);
    }
    for (i, l) in &loaded {
        let t = Instant::now();
        let mut found = match mode {
            Mode::Check => check_lesson(l),
            Mode::Test => check_lesson_but_tests(l),
        };
        for lang in required {
            found.extend(require_language(l, *lang));
        }
        let file = &mut files[*i];
        file.problems
            .extend(found.into_iter().map(|d| problem(Stage::Check, d)));
        file.time += t.elapsed();
        if mode == Mode::Test {
            file.tests = runner::run(l, lang);
        }
    }
    let lessons: Vec<Loaded> = loaded.into_iter().map(|(_, l)| l).collect();
    for d in check_set(&lessons, also_known) {
        if let Some(file) = files.iter_mut().find(|f| f.path == d.path) {
            file.problems.push(problem(Stage::Check, d));
        }
    }
    Report {
        files,
        time: start.elapsed(),
    }
}
