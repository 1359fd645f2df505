//! `gimbal check` and `gimbal test` over a set of lesson files: each loaded and validated
//! (and, for `test`, its scripted tests run), timed, into a [`Report`]. The lessons are
//! validated and tested on every core, one lesson at a time per core, and reported in
//! their order.

use std::sync::atomic::{AtomicUsize, Ordering};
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
    let examined = on_every_core(&loaded, |(_, l)| {
        let t = Instant::now();
        let mut found = match mode {
            Mode::Check => check_lesson(l),
            Mode::Test => check_lesson_but_tests(l),
        };
        for lang in required {
            found.extend(require_language(l, *lang));
        }
        let time = t.elapsed();
        let tests = match mode {
            Mode::Test => runner::run(l, lang),
            Mode::Check => Vec::new(),
        };
        (found, time, tests)
    });
    for ((i, _), (found, time, tests)) in loaded.iter().zip(examined) {
        let file = &mut files[*i];
        file.problems
            .extend(found.into_iter().map(|d| problem(Stage::Check, d)));
        file.time += time;
        file.tests = tests;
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

/// `f` of each of `items`, in their order, the items taken one at a time by a thread per
/// core (lessons differ in cost: each thread takes the next one when it is done).
fn on_every_core<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let threads = std::thread::available_parallelism()
        .map_or(1, std::num::NonZeroUsize::get)
        .min(items.len());
    if threads <= 1 {
        return items.iter().map(f).collect();
    }
    let next = AtomicUsize::new(0);
    let mut done: Vec<(usize, R)> = std::thread::scope(|s| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                s.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        let i = next.fetch_add(1, Ordering::Relaxed);
                        let Some(item) = items.get(i) else { break };
                        mine.push((i, f(item)));
                    }
                    mine
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .collect()
    });
    done.sort_by_key(|(i, _)| *i);
    done.into_iter().map(|(_, r)| r).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_item_is_done_once_in_order() {
        let items: Vec<u64> = (0..37).collect();
        let done = on_every_core(&items, |n| {
            // Items of unequal cost, as lessons are.
            std::thread::sleep(std::time::Duration::from_micros(50 * (n % 5)));
            n * n
        });
        assert_eq!(done, items.iter().map(|n| n * n).collect::<Vec<_>>());
        assert!(on_every_core(&[] as &[u64], |n| *n).is_empty());
    }
}
