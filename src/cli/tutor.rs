//! The tutor and its companions: `gimbal` (interactive), `gimbal list`, `gimbal reset`,
//! `gimbal replay`.

use std::io::{self, Read};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use serde::Serialize;

use super::ListFormat;
use super::confirm::{self, Answer};
use super::output::{say, warn};
use crate::class::list::summary_lines_in;
use crate::expr::suggest::closest;
use crate::lesson::course::load;
use crate::printable;
use crate::progress::{LessonOutline, LessonSummary, Store, back_up, locate, read, summarize};
use crate::session::caps::{Background, Caps, chosen_language, script_language};
use crate::session::{keysyntax, replay, runtime};
use crate::text::{Lang, cli};
use crate::tui::app::Config;
use crate::tui::assemble;

use super::args::{Drawing, Whom, login_name};

/// Where the progress file is, or the message saying why there is none.
fn progress_path(cli: Option<&Path>) -> Result<PathBuf, ExitCode> {
    locate(cli).map_err(|e| {
        warn(format!("gimbal: {e}"));
        ExitCode::FAILURE
    })
}

/// `gimbal`: the interactive tutor.
pub fn tutor(
    lessons: Option<&Path>,
    progress: Option<&Path>,
    drawing: &Drawing,
    whom: Whom,
    require_prereqs: bool,
) -> ExitCode {
    let (ascii, fps, background) = (drawing.ascii, drawing.fps, drawing.background);
    // The language of a refusal: the tutor's, though there is no terminal to ask.
    let lang = Lang::of(&chosen_language(drawing.lang, |n| std::env::var(n).ok()));
    if let Some(why) = runtime::unusable_terminal(lang) {
        warn(why);
        return ExitCode::from(2);
    }
    let path = match progress_path(progress) {
        Ok(p) => p,
        Err(code) => return code,
    };
    let mut caps = Caps::from_env(ascii, background);
    if let (Some(lang), true) = (drawing.lang, caps.unicode) {
        caps.lang = lang.to_string();
    }
    let config = Config {
        student: login_name(),
        secret: whom.secret,
        require_prereqs,
        ..assemble::config(&caps, fps)
    };
    match assemble::open(lessons, path, config, whom.asked.as_deref()) {
        Ok(mut app) => {
            // `--lang` wins; else the language last chosen on the map; else the locale's.
            if drawing.lang.is_none() {
                app.use_saved_language();
            }
            let path = app.store.path().display().to_string();
            ExitCode::from(runtime::run(app, path))
        }
        Err(e) => {
            warn(format!("gimbal: {e}"));
            ExitCode::FAILURE
        }
    }
}

/// The JSON of `gimbal list --format json`.
#[derive(Serialize)]
struct ListReport<'a> {
    /// The progress file read.
    progress_file: String,
    /// One object per loaded lesson, in their order.
    lessons: &'a [LessonSummary],
    /// The lesson files that could not be loaded, then the file's entries that were
    /// ignored because the loaded lessons do not have them.
    warnings: Vec<&'a String>,
}

/// `gimbal list`: every lesson with the student's status, steps and score. It only
/// reads: no lock, no rename, nothing written beside the file; an unusable file is
/// reported with its reason and exit 1. Entries of the file that the loaded lessons do
/// not have are not counted and are named in warnings (on stderr for text, in the
/// `warnings` array for JSON, with the lesson files that could not be loaded).
pub fn list(
    lessons: Option<&Path>,
    progress: Option<&Path>,
    format: ListFormat,
    lang: Lang,
) -> ExitCode {
    let path = match progress_path(progress) {
        Ok(p) => p,
        Err(code) => return code,
    };
    let (courses, errors) = load(lessons);
    let progress = match read(&path) {
        Ok(progress) => progress,
        Err(e) => {
            for e in &errors {
                warn(format!("gimbal: {e}"));
            }
            warn(format!("gimbal list: {e}"));
            return ExitCode::FAILURE;
        }
    };
    let outlines: Vec<_> = courses
        .iter()
        .map(|c| LessonOutline::of(&c.lesson, "en"))
        .collect();
    let summary = summarize(&progress, &outlines);
    match format {
        ListFormat::Text => {
            for e in &errors {
                warn(format!("gimbal: {e}"));
            }
            say(cli::LIST_FILE.fill(lang, &[("path", &path.display())]));
            // The titles in the reader's language (JSON keeps the English ones).
            let outlines: Vec<_> = courses
                .iter()
                .map(|c| LessonOutline::of(&c.lesson, lang.code()))
                .collect();
            let shown = summarize(&progress, &outlines);
            // One row per lesson: a line break in a title cannot forge another row.
            for line in summary_lines_in(&shown, lang) {
                say(printable::line(&line));
            }
            for w in &summary.warnings {
                warn(format!("gimbal list: {}", printable::line(w)));
            }
        }
        ListFormat::Json => {
            let report = ListReport {
                progress_file: path.display().to_string(),
                lessons: &summary.lessons,
                warnings: errors.iter().chain(&summary.warnings).collect(),
            };
            say(serde_json::to_string_pretty(&report).unwrap_or_default());
        }
    }
    ExitCode::SUCCESS
}

/// `gimbal reset [ID]`: forget one lesson's progress (at once), or all of it (after a
/// yes at the terminal, or `--yes`; without a terminal and without `--yes` it refuses
/// with exit 2 and changes nothing). Before the reset the file is copied to
/// `FILE.bak`, and the command says so.
pub fn reset(
    lessons: Option<&Path>,
    progress: Option<&Path>,
    id: Option<&str>,
    yes: bool,
    lang: Lang,
) -> ExitCode {
    let path = match progress_path(progress) {
        Ok(p) => p,
        Err(code) => return code,
    };
    if id.is_none() && !yes {
        let backup = format!("{}.bak", path.display());
        let question = cli::RESET_ASK.fill(
            lang,
            &[
                ("path", &path.display()),
                ("backup", &backup),
                ("keys", &"[y/N]"),
            ],
        );
        match confirm::ask(&question) {
            Answer::Yes => {}
            Answer::No => {
                say(cli::RESET_NOTHING.get(lang));
                return ExitCode::FAILURE;
            }
            Answer::NoTerminal => {
                warn(format!("gimbal reset: {}", cli::RESET_NEEDS_YES.get(lang)));
                return ExitCode::from(2);
            }
        }
    }
    let (mut store, warning) = match Store::open(&path) {
        Ok(s) => s,
        Err(e) => {
            warn(format!("gimbal: {e}"));
            return ExitCode::FAILURE;
        }
    };
    if let Some(w) = warning {
        warn(format!("gimbal: {w}"));
    }
    if let Some(id) = id {
        let (courses, _) = load(lessons);
        let known =
            courses.iter().any(|c| c.lesson.id == id) || store.progress().lesson(id).is_some();
        if !known {
            let ids = courses.iter().map(|c| c.lesson.id.as_str());
            let why = match closest(id, ids) {
                Some(c) => cli::RESET_NO_LESSON_BUT.fill(lang, &[("id", &id), ("close", &c)]),
                None => cli::RESET_NO_LESSON.fill(lang, &[("id", &id)]),
            };
            warn(format!("gimbal reset: {why}"));
            return ExitCode::from(2);
        }
    }
    match back_up(&path) {
        Ok(Some(backup)) => say(cli::RESET_BACKUP.fill(lang, &[("path", &backup.display())])),
        Ok(None) => {}
        Err(e) => {
            let why = cli::RESET_NO_BACKUP.fill(lang, &[("error", &e)]);
            warn(format!("gimbal reset: {why}"));
            return ExitCode::FAILURE;
        }
    }
    match id {
        Some(id) => store.reset_lesson(id),
        None => store.reset_all(),
    }
    match store.save() {
        Ok(_) => {
            match id {
                Some(id) => {
                    say(cli::RESET_ONE.fill(lang, &[("id", &id), ("path", &path.display())]))
                }
                None => say(cli::RESET_ALL.fill(lang, &[("path", &path.display())])),
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            warn(format!("gimbal reset: {e}"));
            ExitCode::FAILURE
        }
    }
}

/// Options of `gimbal replay`.
pub struct ReplayArgs<'a> {
    /// `WxH`.
    pub size: &'a str,
    /// The key file, or `-` for standard input.
    pub keys: &'a Path,
    /// Print every screen.
    pub every: bool,
    /// ASCII only.
    pub ascii: bool,
    /// The explorer's frames per second (a `<tick>` moves its clock by one frame).
    pub fps: u32,
    /// The background to colour for (dark when not given: replays do not read the terminal).
    pub background: Option<Background>,
    /// Whom the exercises' data are drawn for (the id `replay` unless asked).
    pub whom: Whom,
    /// The language asked for (`--lang`), if any.
    pub lang: Option<&'static str>,
}

fn parse_size(s: &str) -> Option<(u16, u16)> {
    let (w, h) = s.split_once(['x', 'X'])?;
    let (w, h) = (w.trim().parse().ok()?, h.trim().parse().ok()?);
    (w > 0 && h > 0).then_some((w, h))
}

/// `gimbal replay`: the tutor on a test terminal, driven by a key script.
pub fn replay(lessons: Option<&Path>, progress: Option<&Path>, args: &ReplayArgs<'_>) -> ExitCode {
    let Some(size) = parse_size(args.size) else {
        warn(format!(
            "gimbal replay: --size must be WIDTHxHEIGHT, e.g. 80x24 (got '{}')",
            args.size
        ));
        return ExitCode::from(2);
    };
    let mut src = String::new();
    let read = if args.keys == Path::new("-") {
        io::stdin().read_to_string(&mut src).map(|_| ())
    } else {
        std::fs::read_to_string(args.keys).map(|s| src = s)
    };
    if let Err(e) = read {
        warn(format!(
            "gimbal replay: cannot read {}: {e}",
            args.keys.display()
        ));
        return ExitCode::FAILURE;
    }
    let script = match keysyntax::parse(&src) {
        Ok(s) => s,
        Err(e) => {
            warn(format!("gimbal replay: {}: {e}", args.keys.display()));
            return ExitCode::from(2);
        }
    };
    // Without --progress, a private folder of its own (removed with all in it when the
    // replay ends), so that no other user can plant or read the file.
    let (path, _temp) = match progress {
        Some(p) => (p.to_path_buf(), None),
        None => match tempfile::Builder::new().prefix("gimbal-replay-").tempdir() {
            Ok(dir) => (dir.path().join("progress.toml"), Some(dir)),
            Err(e) => {
                warn(format!(
                    "gimbal replay: cannot create a temporary folder: {e}"
                ));
                return ExitCode::FAILURE;
            }
        },
    };
    let caps = Caps {
        unicode: !args.ascii,
        colors: true,
        // A script's language is English unless asked (never the locale); ASCII is English.
        lang: if args.ascii {
            "en".into()
        } else {
            script_language(args.lang, |n| std::env::var(n).ok())
        },
        background: args.background.unwrap_or_default(),
    };
    let config = Config {
        secret: args.whom.secret.clone(),
        ..assemble::config(&caps, args.fps)
    };
    let app = match assemble::open(lessons, path, config, args.whom.asked.as_deref()) {
        Ok(app) => app,
        Err(e) => {
            warn(format!("gimbal replay: {e}"));
            return ExitCode::FAILURE;
        }
    };
    let lang = Lang::of(&caps.lang);
    let mut out = io::stdout().lock();
    match replay::run(app, &script, size, args.every, &mut out) {
        // As the tutor ends: the work kept in a journal, or not all saved, is said.
        Ok(ended) => match (ended.journal, ended.saved) {
            (Some(j), _) => {
                let kept =
                    crate::text::notice::LOCKED_FILE.fill(lang, &[("journal", &j.display())]);
                warn(format!("gimbal replay:{kept}"));
                ExitCode::SUCCESS
            }
            (None, true) => ExitCode::SUCCESS,
            (None, false) => {
                let lost = crate::text::notice::PARTLY_UNSAVED.get(lang);
                warn(format!("gimbal replay: progress{lost}"));
                ExitCode::FAILURE
            }
        },
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            warn(format!("gimbal replay: {e}"));
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::parse_size;

    #[test]
    fn sizes() {
        assert_eq!(parse_size("80x24"), Some((80, 24)));
        assert_eq!(parse_size("200X60"), Some((200, 60)));
        assert_eq!(parse_size("0x24"), None);
        assert_eq!(parse_size("80"), None);
    }
}
