//! `gimbal class PATH… [--format table|csv|json] [--lesson ID] [--bom]`: the class report
//! over students' progress files (files, or folders of them). Files are only read: one that
//! cannot be used is listed with the reason and skipped, never changed.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use super::output::{put, say, warn};
use crate::class::{Report, csv, gather, report};
use crate::printable;
use crate::tui::course::load;

/// How the report is written.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClassFormat {
    Table,
    Csv,
    Json,
}

pub fn run(
    lessons: Option<&Path>,
    paths: &[PathBuf],
    format: ClassFormat,
    lesson: Option<&str>,
    bom: bool,
) -> ExitCode {
    let (courses, errors) = load(lessons);
    for e in &errors {
        warn(format!("gimbal class: {e}"));
    }
    let outlines: Vec<_> = courses.iter().map(|c| c.outline("en")).collect();
    if let Some(l) = lesson
        && !outlines.iter().any(|o| o.id == l)
    {
        warn(format!("gimbal class: no lesson '{l}'"));
        return ExitCode::from(2);
    }
    let r = report(&gather(paths), &outlines, lesson);
    for u in &r.unreadable {
        warn(printable::line(&format!(
            "gimbal class: {} skipped: {}",
            u.path, u.reason
        )));
    }
    match format {
        ClassFormat::Json => say(serde_json::to_string_pretty(&r).unwrap_or_default()),
        ClassFormat::Csv => match csv(&r) {
            Ok(text) => {
                // The mark is written as it is (the output layer would escape it: it does
                // not show as itself); the rows go through it like every other output.
                if bom {
                    use std::io::Write;
                    let _ = std::io::stdout().write_all("\u{feff}".as_bytes());
                }
                put(text);
            }
            Err(e) => {
                warn(format!("gimbal class: {e}"));
                return ExitCode::FAILURE;
            }
        },
        ClassFormat::Table => table(&r),
    }
    ExitCode::SUCCESS
}

fn table(r: &Report) {
    say(
        "student              lesson                        status       alone hints solution tries  active",
    );
    for s in &r.students {
        say(printable::line(&format!(
            "{:<20} {:<29} {:<12} {:>5} {:>5} {:>8} {:>5} {:>6}m",
            s.student,
            s.lesson,
            s.status,
            s.solved_alone,
            s.solved_with_hints,
            s.solved_after_solution,
            s.tries,
            s.active_seconds / 60
        )));
    }
    say("");
    say("exercise                                  solved  median tries  most common mistakes");
    for e in &r.exercises {
        let mistakes: Vec<String> = e
            .mistakes
            .iter()
            .map(|m| format!("{} ×{}", m.mistake, m.count))
            .chain(
                e.wrong_answers
                    .iter()
                    .map(|a| format!("`{}` ×{}", a.answer, a.count)),
            )
            .collect();
        say(printable::line(&format!(
            "{:<41} {:>3}/{:<3} {:>12}  {}",
            format!("{}/{}", e.lesson, e.exercise),
            e.solved,
            e.students,
            e.median_tries.map_or("-".to_string(), |m| format!("{m}")),
            mistakes.join(", ")
        )));
    }
}
