//! `gimbal class PATH… [--format table|csv|json] [--lesson ID] [--bom]`: the class report
//! over students' progress files (files, or folders of them). Files are only read: one that
//! cannot be used is listed with the reason and skipped, never changed.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use super::output::{put, say, warn};
use crate::class::{NEVER_CONNECTED, Report, add_absent, csv, gather, report};
use crate::lesson::course::load;
use crate::printable;
use crate::progress::LessonOutline;
use crate::text::{Lang, Msg, cli};
use unicode_width::UnicodeWidthStr;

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
    roster: Option<&Path>,
    bom: bool,
    lang: Lang,
) -> ExitCode {
    let (courses, errors) = load(lessons);
    for e in &errors {
        warn(format!("gimbal class: {e}"));
    }
    let outlines: Vec<_> = courses
        .iter()
        .map(|c| LessonOutline::of(&c.lesson, "en"))
        .collect();
    if let Some(l) = lesson
        && !outlines.iter().any(|o| o.id == l)
    {
        let why = cli::CLASS_NO_LESSON.fill(lang, &[("id", &l)]);
        warn(format!("gimbal class: {why}"));
        return ExitCode::from(2);
    }
    let mut r = report(&gather(paths), &outlines, lesson);
    if let Some(path) = roster {
        let roster = match crate::serve::roster::Roster::read(path) {
            Ok(roster) => roster,
            Err(why) => {
                let why = cli::CLASS_BAD_ROSTER.fill(lang, &[("why", &why)]);
                warn(printable::line(&format!("gimbal class: {why}")));
                return ExitCode::from(2);
            }
        };
        let lessons: Vec<&str> = outlines
            .iter()
            .filter(|o| lesson.is_none_or(|l| l == o.id))
            .map(|o| o.id)
            .collect();
        add_absent(&mut r, &roster.class_list(), &lessons);
    }
    for u in &r.unreadable {
        let why = cli::CLASS_SKIPPED.fill(lang, &[("path", &u.path), ("reason", &u.reason)]);
        warn(printable::line(&format!("gimbal class: {why}")));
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
        ClassFormat::Table => {
            for line in table(&r, lang) {
                say(line);
            }
        }
    }
    ExitCode::SUCCESS
}

/// The report as a table for a person, in `lang`: the students, then the exercises. The
/// columns are aligned by display width (a Hangul syllable takes two columns).
fn table(r: &Report, lang: Lang) -> Vec<String> {
    let t = |m: Msg| m.get(lang);
    let mut out = vec![row(&[
        Cell::Left(t(cli::CLASS_STUDENT), 20),
        Cell::Left(t(cli::CLASS_LESSON), 29),
        Cell::Left(t(cli::CLASS_STATUS), 12),
        Cell::Right(t(cli::CLASS_ALONE).into(), 5),
        Cell::Right(t(cli::CLASS_HINTS).into(), 5),
        Cell::Right(t(cli::CLASS_SOLUTION).into(), 8),
        Cell::Right(t(crate::text::open::CLASS_OPEN).into(), 5),
        Cell::Right(t(cli::CLASS_TRIES).into(), 5),
        Cell::Right(t(cli::CLASS_ACTIVE).into(), 7),
    ])];
    for s in &r.students {
        let status = match s.status {
            "not_started" => t(cli::CLASS_NOT_STARTED),
            "in_progress" => t(cli::CLASS_IN_PROGRESS),
            "done" => t(cli::CLASS_DONE),
            NEVER_CONNECTED => t(cli::CLASS_NEVER_CONNECTED),
            other => other,
        };
        let minutes = cli::CLASS_MINUTES.fill(lang, &[("n", &(s.active_seconds / 60))]);
        out.push(
            printable::line(&row(&[
                Cell::Left(&s.student, 20),
                Cell::Left(&s.lesson, 29),
                Cell::Left(status, 12),
                Cell::Right(s.solved_alone.to_string(), 5),
                Cell::Right(s.solved_with_hints.to_string(), 5),
                Cell::Right(s.solved_after_solution.to_string(), 8),
                Cell::Right(s.open.to_string(), 5),
                Cell::Right(s.tries.to_string(), 5),
                Cell::Right(minutes, 7),
            ]))
            .into_owned(),
        );
    }
    out.push(String::new());
    out.push(row(&[
        Cell::Left(t(cli::CLASS_EXERCISE), 41),
        Cell::Left(t(cli::CLASS_SOLVED), 7),
        Cell::Right(t(cli::CLASS_MEDIAN).into(), 12),
        Cell::Left(&format!(" {}", t(cli::CLASS_MISTAKES)), 0),
    ]));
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
        out.push(
            printable::line(&format!(
                "{:<41} {:>3}/{:<3} {:>12}  {}",
                format!("{}/{}", e.lesson, e.exercise),
                e.solved,
                e.students,
                e.median_tries.map_or("-".to_string(), |m| format!("{m}")),
                mistakes.join(", ")
            ))
            .into_owned(),
        );
    }
    out
}

/// A cell of the table: text padded to a display width on the right (left-aligned) or
/// on the left (right-aligned).
enum Cell<'a> {
    Left(&'a str, usize),
    Right(String, usize),
}

/// The cells, one space apart, without trailing blanks.
fn row(cells: &[Cell<'_>]) -> String {
    let pad = |text: &str, width: usize| " ".repeat(width.saturating_sub(text.width()));
    let cells: Vec<String> = cells
        .iter()
        .map(|c| match c {
            Cell::Left(text, width) => format!("{text}{}", pad(text, *width)),
            Cell::Right(text, width) => format!("{}{text}", pad(text, *width)),
        })
        .collect();
    cells.join(" ").trim_end().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_headings_stay_as_they_were_in_english_and_align_in_korean() {
        let empty = Report {
            students: Vec::new(),
            exercises: Vec::new(),
            unreadable: Vec::new(),
        };
        assert_eq!(
            table(&empty, Lang::En),
            [
                "student              lesson                        status       alone hints solution  open tries  active",
                "",
                "exercise                                  solved  median tries  most common mistakes",
            ]
        );
        let korean = table(&empty, Lang::Ko);
        let at = |line: &str, word: &str| line[..line.find(word).unwrap()].width();
        assert_eq!(at(&korean[0], "단원"), 21, "{korean:?}");
        assert_eq!(at(&korean[0], "상태"), 51);
        assert_eq!(at(&korean[2], "푼 학생"), 42);
    }
}
