//! The command line: `gimbal` (the tutor) and its subcommands. Wiring only; the work is
//! done by the layers below.

mod evaluate;
mod judging;
mod lessons;
mod output;
mod tutor;

use output::{put, say, warn};
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

use crate::tui::caps::Background;

#[derive(Parser, Debug)]
#[command(
    name = "gimbal",
    version,
    about = "A terminal tutor for 3D transformations and quaternions"
)]
pub struct Cli {
    /// Load lessons from this directory instead of the shipped ones (also GIMBAL_LESSONS).
    #[arg(long, global = true, value_name = "DIR")]
    pub lessons: Option<PathBuf>,
    /// Keep progress in this file (also GIMBAL_PROGRESS; default: the platform data directory).
    #[arg(long, global = true, value_name = "FILE")]
    pub progress: Option<PathBuf>,
    /// Draw with ASCII only (automatic when the locale is not UTF-8).
    #[arg(long, global = true)]
    pub ascii: bool,
    /// Frames per second of the interpolation explorer's animation (1 to 120; lower it over
    /// slow links). No frames are drawn while it is paused.
    #[arg(long, global = true, value_name = "N", default_value_t = crate::tui::explorer::clock::DEFAULT_FPS,
          value_parser = clap::value_parser!(u32).range(fps_range()))]
    pub fps: u32,
    /// The terminal's background, for colours that read on it (default: what COLORFGBG
    /// says, else dark).
    #[arg(long, global = true, value_name = "SHADE")]
    pub background: Option<BackgroundArg>,
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The frame rates `--fps` accepts, as clap takes a range.
fn fps_range() -> std::ops::RangeInclusive<i64> {
    let r = crate::tui::explorer::clock::FPS_RANGE;
    i64::from(*r.start())..=i64::from(*r.end())
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Evaluate an expression and print its value.
    Eval {
        /// The expression, or `-` to read one per line from stdin.
        expr: String,
        /// Set a variable: NAME=EXPR (repeatable).
        #[arg(long = "let", value_name = "NAME=VALUE")]
        lets: Vec<String>,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Judge one answer as a lesson exercise would.
    Judge {
        /// The typed answer.
        answer: String,
        /// The expected answer (an expression).
        #[arg(long)]
        expect: String,
        #[arg(long, value_enum, default_value_t = KindArg::Value)]
        kind: KindArg,
        /// A formula variable and its range: NAME=LO..HI (repeatable).
        #[arg(long = "var", value_name = "NAME=LO..HI")]
        vars: Vec<String>,
        /// Set a variable: NAME=EXPR (repeatable).
        #[arg(long = "let", value_name = "NAME=VALUE")]
        lets: Vec<String>,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Validate lessons: schema, expressions, claims, exercises and their tests.
    Check {
        /// Lesson files or directories (default: the shipped lessons).
        paths: Vec<PathBuf>,
    },
    /// Run every lesson's scripted tests through the checker.
    Test {
        paths: Vec<PathBuf>,
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
    /// Print the JSON Schema of the lesson format (the repository keeps it in lesson.schema.json).
    Schema,
    /// Print every lesson with your progress: status, steps done, score.
    List,
    /// Forget the progress of one lesson, or of all lessons (asks nothing).
    Reset {
        /// The lesson id (default: all lessons).
        id: Option<String>,
    },
    /// Run the tutor headless on a test terminal, fed keys from a script (see README).
    Replay {
        /// The terminal size, WIDTHxHEIGHT.
        #[arg(long, default_value = "80x24")]
        size: String,
        /// The key script, or `-` for standard input.
        #[arg(long, value_name = "FILE")]
        keys: PathBuf,
        /// Print the screen after every key, not only the last.
        #[arg(long)]
        every: bool,
    },
    /// Write a commented lesson skeleton that passes `gimbal check`.
    New {
        /// The lesson id (lowercase, digits, '-').
        id: String,
        /// Where to write it (default: ID.toml).
        #[arg(long)]
        output: Option<PathBuf>,
    },
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum KindArg {
    Value,
    Formula,
    Rotation,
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

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Text,
    Json,
    Junit,
}

/// This process's command line, or the exit code once clap's usage error, help or
/// version is printed, through [`output`] like everything else (an argument echoed in
/// an error cannot reach the terminal as an escape sequence).
pub fn parse() -> Result<Cli, ExitCode> {
    Cli::try_parse().map_err(|e| {
        let text = e.render().to_string();
        if e.use_stderr() {
            warn(text.trim_end());
        } else {
            say(text.trim_end());
        }
        ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2))
    })
}

/// Run the command line; the exit code says whether it succeeded.
pub fn run(cli: Cli) -> ExitCode {
    let lessons_dir = cli
        .lessons
        .clone()
        .or_else(|| std::env::var_os("GIMBAL_LESSONS").map(PathBuf::from));
    match cli.command {
        Some(Command::Eval { expr, lets, json }) => evaluate::run(&expr, &lets, json),
        Some(Command::Judge {
            answer,
            expect,
            kind,
            vars,
            lets,
            json,
        }) => judging::run(&answer, &expect, kind, &vars, &lets, json),
        Some(Command::Check { paths }) => lessons::check(&paths, lessons_dir.as_deref()),
        Some(Command::Test { paths, format }) => {
            lessons::test(&paths, lessons_dir.as_deref(), format)
        }
        Some(Command::New { id, output }) => lessons::new(&id, output),
        Some(Command::Schema) => {
            put(crate::lesson::json_schema::lesson_schema());
            ExitCode::SUCCESS
        }
        Some(Command::List) => tutor::list(lessons_dir.as_deref(), cli.progress.as_deref()),
        Some(Command::Reset { id }) => tutor::reset(
            lessons_dir.as_deref(),
            cli.progress.as_deref(),
            id.as_deref(),
        ),
        Some(Command::Replay { size, keys, every }) => tutor::replay(
            lessons_dir.as_deref(),
            cli.progress.as_deref(),
            &tutor::ReplayArgs {
                size: &size,
                keys: &keys,
                every,
                ascii: cli.ascii,
                fps: cli.fps,
                background: cli.background.map(Background::from),
            },
        ),
        None => tutor::tutor(
            lessons_dir.as_deref(),
            cli.progress.as_deref(),
            cli.ascii,
            cli.fps,
            cli.background.map(Background::from),
        ),
    }
}
