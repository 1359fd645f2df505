//! The option groups of the command line, each flattened into the commands it applies to
//! (so that `gimbal list --help` shows `--progress` but not `--fps`). The tutor's own
//! options also stand before a subcommand (`gimbal --lessons DIR list`); one given after
//! the subcommand wins.
//!
//! Not clap's `global = true`: a global option is listed in, and accepted by, every
//! subcommand, so `gimbal eval --help` would offer `--lessons` and `gimbal new --lessons
//! DIR` would take it and ignore it; flattened, each command lists and takes only what
//! it reads, at the price of one `or` per command (`LessonsArg::or`).

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use crate::session::caps::{Background, chosen_language, script_language};
use crate::session::host::{DEFAULT_FPS, FPS_RANGE};
use crate::text::Lang;

/// Where the lessons come from.
#[derive(Args, Debug, Clone, Default)]
pub struct LessonsArg {
    /// Load lessons from this directory instead of the shipped ones (also GIMBAL_LESSONS).
    #[arg(long, value_name = "DIR")]
    pub lessons: Option<PathBuf>,
}

/// Where progress is kept.
#[derive(Args, Debug, Clone, Default)]
pub struct ProgressArg {
    /// Keep progress in this file (also GIMBAL_PROGRESS; default: the platform data directory).
    #[arg(long, value_name = "FILE")]
    pub progress: Option<PathBuf>,
}

/// Whom the exercises' data are drawn for.
#[derive(Args, Debug, Clone, Default)]
pub struct StudentArgs {
    /// The student id the exercises' numbers are drawn for (also GIMBAL_STUDENT; default:
    /// the id the progress file names, else your login name). A file keeps the id it was
    /// first used with.
    #[arg(long, value_name = "ID")]
    pub student: Option<String>,
    /// A file whose contents are mixed into every draw, so that nobody without it can
    /// compute a classmate's numbers (also GIMBAL_CLASS_SECRET).
    #[arg(long, value_name = "FILE")]
    pub class_secret: Option<PathBuf>,
}

/// The student settings, resolved.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Whom {
    /// The id asked for (`--student`, `GIMBAL_STUDENT`), if any.
    pub asked: Option<String>,
    /// The class secret's bytes (empty when none is configured).
    pub secret: Vec<u8>,
}

impl StudentArgs {
    /// These settings, else the ones before the subcommand, else the environment. A
    /// secret file that cannot be read is an error (it must not silently be left out).
    pub fn or(&self, outer: &StudentArgs) -> Result<Whom, String> {
        let asked = self
            .student
            .clone()
            .or_else(|| outer.student.clone())
            .or_else(|| std::env::var("GIMBAL_STUDENT").ok())
            .filter(|s| !s.trim().is_empty());
        let secret_file = self
            .class_secret
            .clone()
            .or_else(|| outer.class_secret.clone())
            .or_else(|| std::env::var_os("GIMBAL_CLASS_SECRET").map(PathBuf::from));
        let secret = match secret_file {
            None => Vec::new(),
            Some(f) => crate::files::read_capped(&f, 1 << 16)
                .map_err(|e| format!("the class secret {}: {e}", f.display()))?,
        };
        Ok(Whom { asked, secret })
    }
}

/// The login name, for a progress file that names no student yet.
pub fn login_name() -> String {
    ["USER", "LOGNAME", "USERNAME"]
        .iter()
        .find_map(|v| std::env::var(v).ok().filter(|s| !s.trim().is_empty()))
        .unwrap_or_else(|| "student".to_string())
}

/// How the tutor draws.
#[derive(Args, Debug, Clone, Default)]
pub struct DrawingArgs {
    /// Draw with ASCII only (automatic when the locale is not UTF-8).
    #[arg(long)]
    pub ascii: bool,
    /// Frames per second of the interpolation explorer's animation (1 to 120, default 30;
    /// lower it over slow links). No frames are drawn while it is paused.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(fps_range()))]
    pub fps: Option<u32>,
    /// The terminal's background, for colours that read on it (default: what COLORFGBG
    /// says, else dark).
    #[arg(long, value_name = "SHADE")]
    pub background: Option<BackgroundArg>,
    /// The language of the lessons and the interface (also GIMBAL_LANG; default: the
    /// locale's, LC_ALL, LC_MESSAGES, LANG; `replay` uses English unless asked). ASCII mode
    /// is English.
    #[arg(long, value_name = "LANG")]
    pub lang: Option<LangArg>,
}

/// The languages the lessons are written in.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum LangArg {
    En,
    Ko,
}

impl LangArg {
    /// The language code (`en`, `ko`).
    pub fn code(self) -> &'static str {
        match self {
            LangArg::En => "en",
            LangArg::Ko => "ko",
        }
    }

    /// The language.
    pub fn lang(self) -> Lang {
        match self {
            LangArg::En => Lang::En,
            LangArg::Ko => Lang::Ko,
        }
    }
}

/// The language a person reads a command's text in (`gimbal list`, the table of `gimbal
/// class`): `asked` (`--lang`), else `GIMBAL_LANG`, else the locale's. A script's
/// commands (`replay`, `test`) never take the locale: see `caps::script_language`.
pub fn reader_language(asked: Option<LangArg>) -> Lang {
    let code = chosen_language(asked.map(LangArg::code), |n| std::env::var(n).ok());
    Lang::of(&code)
}

/// The language of a script's messages (`gimbal test`): `asked`, else `GIMBAL_LANG`, else
/// English — never the locale, so a CI log reads the same on every machine.
pub fn script_reader_language(asked: Option<LangArg>) -> Lang {
    let code = script_language(asked.map(LangArg::code), |n| std::env::var(n).ok());
    Lang::of(&code)
}

/// The frame rates `--fps` accepts, as clap takes a range.
fn fps_range() -> std::ops::RangeInclusive<i64> {
    i64::from(*FPS_RANGE.start())..=i64::from(*FPS_RANGE.end())
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum BackgroundArg {
    Dark,
    Light,
}

impl From<BackgroundArg> for Background {
    fn from(b: BackgroundArg) -> Self {
        match b {
            BackgroundArg::Dark => Background::Dark,
            BackgroundArg::Light => Background::Light,
        }
    }
}

impl LessonsArg {
    /// This directory, else the one before the subcommand, else `GIMBAL_LESSONS`.
    pub fn or(&self, outer: &LessonsArg) -> Option<PathBuf> {
        self.lessons
            .clone()
            .or_else(|| outer.lessons.clone())
            .or_else(|| std::env::var_os("GIMBAL_LESSONS").map(PathBuf::from))
    }
}

impl ProgressArg {
    /// This file, else the one before the subcommand (the environment is read later).
    pub fn or(&self, outer: &ProgressArg) -> Option<PathBuf> {
        self.progress.clone().or_else(|| outer.progress.clone())
    }
}

/// The drawing settings, resolved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Drawing {
    pub ascii: bool,
    pub fps: u32,
    pub background: Option<Background>,
    /// The language asked for with `--lang`, if any.
    pub lang: Option<&'static str>,
}

impl DrawingArgs {
    /// These settings, each falling back to the one before the subcommand, then the default.
    pub fn or(&self, outer: &DrawingArgs) -> Drawing {
        Drawing {
            ascii: self.ascii || outer.ascii,
            fps: self.fps.or(outer.fps).unwrap_or(DEFAULT_FPS),
            background: self.background.or(outer.background).map(Background::from),
            lang: self.lang.or(outer.lang).map(LangArg::code),
        }
    }
}
