//! `gimbal class PATH… [--format table|csv|json] [--lesson ID] [--bom]`: the class report
//! over students' progress files (files, or folders of them). Files are only read: one that
//! cannot be used is listed with the reason and skipped, never changed.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use super::output::{put, say, warn};
use crate::class::{Report, report};
use crate::printable;
use crate::progress::read_many;
use crate::tui::course::load;

/// How the report is written.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClassFormat {
    Table,
    Csv,
    Json,
}

/// The progress files named: each file as it is, each folder's `*.toml` files (sorted).
fn files(paths: &[PathBuf]) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for p in paths {
        match std::fs::read_dir(p) {
            Ok(entries) => {
                let mut found: Vec<PathBuf> = entries
                    .filter_map(Result::ok)
                    .map(|e| e.path())
                    .filter(|f| f.extension().is_some_and(|x| x == "toml"))
                    .collect();
                found.sort();
                out.extend(found);
            }
            Err(_) => out.push(p.clone()),
        }
    }
    out
}

fn name(p: &Path) -> String {
    p.file_stem().map_or_else(
        || p.display().to_string(),
        |s| s.to_string_lossy().into_owned(),
    )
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
    let found = files(paths);
    let read: Vec<(String, Result<_, String>)> = found
        .iter()
        .map(|p| name(p))
        .zip(read_many(&found))
        .collect();
    let r = report(&read, &outlines, lesson);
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
