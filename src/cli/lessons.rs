//! `gimbal check`, `gimbal test` and `gimbal new`.

use super::output::{put, say, warn};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use super::Format;
use crate::lesson::load::{embedded, from_paths, parse_all};
use crate::lesson::report::{self, Report};
use crate::lesson::suite::{self, Mode};
use crate::lesson::{Diagnostic, Source, skeleton};
use crate::text::Lang;

/// The lesson sources to work on: the paths given, else `--lessons`/`GIMBAL_LESSONS`, else
/// the shipped ones; with a diagnostic for each file that could not be read (the others
/// are still worked on). No lessons at all is an error, so that a CI step that finds no
/// lessons (a wrong path, an empty directory) fails instead of passing on nothing.
fn sources(
    paths: &[PathBuf],
    dir: Option<&Path>,
) -> Result<(Vec<Source>, Vec<Diagnostic>), String> {
    let (found, place) = if !paths.is_empty() {
        (from_paths(paths), "the paths given".to_string())
    } else if let Some(d) = dir {
        (from_paths(&[d.to_path_buf()]), d.display().to_string())
    } else {
        (
            (embedded(), Vec::new()),
            "this build (no lessons were embedded)".to_string(),
        )
    };
    match found {
        (s, unreadable) if s.is_empty() && unreadable.is_empty() => Err(format!(
            "gimbal: no lessons found in {place}: nothing to check"
        )),
        found => Ok(found),
    }
}

/// Ids of lessons that prerequisites may name besides the ones checked: the shipped
/// lessons, and the other lesson files in the directory of each file named.
fn known_ids(paths: &[PathBuf]) -> Vec<String> {
    let mut sources = embedded();
    for p in paths.iter().filter(|p| p.is_file()) {
        let dir = p
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        sources.extend(from_paths(&[dir.to_path_buf()]).0);
    }
    let (loaded, _) = parse_all(sources);
    loaded.into_iter().map(|l| l.lesson.id).collect()
}

/// Loads, checks and (in `Mode::Test`) tests the lessons; `None` (after saying why) when
/// there are none.
/// `lang` is the language of the verdicts' messages in a test's report.
fn report(
    paths: &[PathBuf],
    dir: Option<&Path>,
    mode: Mode,
    required: &[Lang],
    lang: Lang,
) -> Option<Report> {
    match sources(paths, dir) {
        Ok((sources, unreadable)) => Some(suite::run(
            unreadable,
            sources,
            &known_ids(paths),
            mode,
            required,
            lang,
        )),
        Err(d) => {
            warn(d);
            None
        }
    }
}

/// The report in a machine format on stdout.
fn put_document(report: &Report, format: Format) {
    match format {
        Format::Text => put(report::text(report)),
        Format::Json => {
            put(report::json(report));
            say("");
        }
        Format::Junit => put(report::junit(report)),
    }
}

fn exit(report: &Report) -> ExitCode {
    if report.ok() {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// `gimbal check --shortcuts`: which exercises to search (all, or one `LESSON/EXERCISE`).
#[derive(Debug, Clone, Copy, Default)]
pub struct Search<'a> {
    pub exercise: Option<&'a str>,
}

/// The shortcut search over the lessons of `paths`/`dir`, its findings added to `report`
/// file by file; the summary line (exercises, candidates, graded, time) on stderr. An
/// `--exercise` that names no exercise is an error.
fn shortcuts(
    report: &mut Report,
    paths: &[PathBuf],
    dir: Option<&Path>,
    search: Search<'_>,
) -> Result<(), String> {
    let start = std::time::Instant::now();
    let (lesson_id, exercise_id) = match search.exercise {
        Some(s) => match s.split_once('/') {
            Some((l, e)) if !l.is_empty() && !e.is_empty() => (Some(l), Some(e)),
            _ => {
                return Err(format!(
                    "gimbal check: --exercise takes LESSON/EXERCISE, got {s:?}"
                ));
            }
        },
        None => (None, None),
    };
    let (sources, _) = sources(paths, dir)?;
    let (loaded, _) = parse_all(sources);
    let chosen: Vec<&crate::lesson::Loaded> = loaded
        .iter()
        .filter(|l| lesson_id.is_none_or(|id| id == l.lesson.id))
        .collect();
    // Lessons are searched on every core, each taking the next lesson; reported in order.
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let next = std::sync::atomic::AtomicUsize::new(0);
    let mut results: Vec<(usize, crate::lesson::shortcuts::Found)> = std::thread::scope(|s| {
        let workers: Vec<_> = (0..threads.min(chosen.len()).max(1))
            .map(|_| {
                s.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(l) = chosen.get(i) else { break };
                        mine.push((i, crate::lesson::shortcuts::search(l, exercise_id)));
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
    results.sort_by_key(|(i, _)| *i);
    let mut found = crate::lesson::shortcuts::Found::default();
    for (i, one) in results {
        let l = chosen[i];
        if let Some(file) = report.files.iter_mut().find(|f| f.path == l.source.path) {
            file.problems
                .extend(one.problems.iter().map(|d| report::Problem {
                    stage: report::Stage::Shortcut,
                    diagnostic: d.clone(),
                }));
        }
        found.add(one);
    }
    if found.exercises == 0 {
        return Err(format!(
            "gimbal check: no exercise {} to search for shortcuts",
            search.exercise.unwrap_or("at all")
        ));
    }
    warn(format!(
        "shortcut search: {} in {}, {} candidates built, {} graded in every variant, in {:.1} s",
        plural(found.problems.len(), "finding", "findings"),
        plural(found.exercises, "exercise", "exercises"),
        found.candidates,
        found.graded,
        start.elapsed().as_secs_f64()
    ));
    Ok(())
}

/// `gimbal check`: the lessons validated, and their texts in each of the `required`
/// languages; with `search`, the shortcut search too.
pub fn check(
    paths: &[PathBuf],
    dir: Option<&Path>,
    format: Format,
    required: &[Lang],
    search: Option<Search<'_>>,
) -> ExitCode {
    let Some(mut report) = report(paths, dir, Mode::Check, required, Lang::En) else {
        return ExitCode::FAILURE;
    };
    if let Some(search) = search
        && let Err(e) = shortcuts(&mut report, paths, dir, search)
    {
        warn(e);
        return ExitCode::FAILURE;
    }
    if format != Format::Text {
        put_document(&report, format);
        return exit(&report);
    }
    let problems: Vec<_> = report.problems().collect();
    for p in &problems {
        warn(&p.diagnostic);
    }
    let lessons = report::lessons_read(&report);
    if problems.is_empty() {
        say(format!("{lessons} checked, no problems"));
    } else {
        let found = plural(problems.len(), "problem", "problems");
        warn(format!("{found} in {lessons}"));
    }
    exit(&report)
}

pub fn test(paths: &[PathBuf], dir: Option<&Path>, format: Format, lang: Lang) -> ExitCode {
    let Some(report) = report(paths, dir, Mode::Test, &[], lang) else {
        return ExitCode::FAILURE;
    };
    put_document(&report, format);
    exit(&report)
}

pub fn new(id: &str, output: Option<PathBuf>) -> ExitCode {
    if id.is_empty()
        || !id
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
    {
        warn("gimbal new: the id must be lowercase letters, digits and '-', e.g. my-lesson");
        return ExitCode::from(2);
    }
    let path = output.unwrap_or_else(|| PathBuf::from(format!("{id}.toml")));
    if path.exists() {
        warn(format!(
            "gimbal new: {} already exists; not overwriting it",
            path.display()
        ));
        return ExitCode::FAILURE;
    }
    let (schema, write_schema) = schema_for(&path);
    let text = format!("#:schema {schema}\n{}", skeleton::lesson(id));
    match std::fs::write(&path, text) {
        Ok(()) => {
            say(format!(
                "wrote {}; check it with: gimbal check {}",
                path.display(),
                path.display()
            ));
            if let Some(file) = write_schema {
                match std::fs::write(&file, crate::lesson::json_schema::lesson_schema()) {
                    Ok(()) => say(format!(
                        "wrote {} for editor completion (the #:schema line names it)",
                        file.display()
                    )),
                    Err(e) => warn(format!("gimbal new: cannot write {}: {e}", file.display())),
                }
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            warn(format!("gimbal new: cannot write {}: {e}", path.display()));
            ExitCode::FAILURE
        }
    }
}

/// The `#:schema` path a new lesson at `path` names: a `lesson.schema.json` in its folder
/// or up to three folders above (`../lesson.schema.json` for `lessons/x.toml` here), else
/// one to write beside it.
fn schema_for(path: &Path) -> (String, Option<PathBuf>) {
    const NAME: &str = "lesson.schema.json";
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let mut up = String::from("./");
    let mut at = dir.to_path_buf();
    for _ in 0..4 {
        if at.join(NAME).is_file() {
            return (format!("{up}{NAME}"), None);
        }
        up = if up == "./" {
            "../".into()
        } else {
            format!("../{up}")
        };
        at = at.join("..");
    }
    (format!("./{NAME}"), Some(dir.join(NAME)))
}

/// `1 lesson`, `2 lessons`.
fn plural(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}
