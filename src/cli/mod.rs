//! The command line: `gimbal` (the tutor) and its subcommands. Wiring only; the work is
//! done by the layers below.

mod answer_key;
mod args;
mod class;
mod confirm;
mod evaluate;
mod functions;
mod judging;
mod lessons;
mod output;
mod roster;
mod serve;
mod tutor;

use output::{put, say, warn};
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

use args::{DrawingArgs, LessonsArg, ProgressArg, StudentArgs};

#[derive(Parser, Debug)]
#[command(
    name = "gimbal",
    version,
    about = "A terminal tutor for 3D transformations and quaternions"
)]
pub struct Cli {
    #[command(flatten)]
    pub lessons: LessonsArg,
    #[command(flatten)]
    pub progress: ProgressArg,
    #[command(flatten)]
    pub drawing: DrawingArgs,
    #[command(flatten)]
    pub student: StudentArgs,
    /// Open a lesson only once the lessons it names as prerequisites are done (for a class
    /// that takes them in order; the map shows every lesson's prerequisites either way).
    #[arg(long)]
    pub require_prereqs: bool,
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Evaluate an expression and print its value.
    Eval {
        /// The expression, or `-` to read one per line from stdin (a leading minus is
        /// part of it: `gimbal eval -1+2`).
        #[arg(allow_hyphen_values = true)]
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
        /// The typed answer (a leading minus is part of it: `-quat(0, 0, 0, 1)`).
        #[arg(allow_hyphen_values = true)]
        answer: String,
        /// The expected answer (an expression; `--expect=-x` or `--expect -x`).
        #[arg(long, allow_hyphen_values = true)]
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
        /// Lesson files (.toml) or directories of them (default: --lessons DIR, else the
        /// shipped lessons).
        paths: Vec<PathBuf>,
        /// Compiler-style lines on stderr (text), or a report on stdout: JSON, or JUnit XML
        /// with an `<error>` testcase per problem.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
        /// Also require every text a student sees to be written in this language (and
        /// in it: for `ko`, Hangul and no English words outside formulas and `code`).
        #[arg(long, value_name = "LANG")]
        require_lang: Vec<args::LangArg>,
        /// Also search every exercise for shortcuts: answers built from the library's
        /// functions over the exercise's data that its own grader accepts, in every variant
        /// `gimbal test` runs (slow: about a minute for the shipped lessons in a release build).
        #[arg(long)]
        shortcuts: bool,
        /// Search only this exercise: LESSON/EXERCISE (ids), with --shortcuts.
        #[arg(long, value_name = "LESSON/EXERCISE", requires = "shortcuts")]
        exercise: Option<String>,
        #[command(flatten)]
        lessons: LessonsArg,
    },
    /// Check every lesson, then run its scripted tests through the checker.
    Test {
        /// Lesson files (.toml) or directories of them (default: --lessons DIR, else the
        /// shipped lessons).
        paths: Vec<PathBuf>,
        /// Text (a line per problem and failure, then `N passed, N failed, N errors`),
        /// JSON, or JUnit XML (problems as `<error>`, wrong verdicts as `<failure>`).
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
        /// The language of the verdicts' messages in the report (also GIMBAL_LANG; default
        /// English, never the locale). A test's expected `message` may be in any language.
        #[arg(long, value_enum)]
        lang: Option<args::LangArg>,
        #[command(flatten)]
        lessons: LessonsArg,
    },
    /// List every function and operator of the expression language, with its signature
    /// and what it computes (in the reader's language).
    Functions {
        /// The language (also GIMBAL_LANG; default: the locale's).
        #[arg(long, value_name = "LANG")]
        lang: Option<args::LangArg>,
    },
    /// Print the JSON Schema of the lesson format (the repository keeps it in lesson.schema.json).
    Schema,
    /// Print every lesson with your progress: status, steps done, score (read only: the
    /// progress file is never changed; an unusable one is reported with exit 1).
    List {
        /// Text (aligned columns; warnings on stderr), or JSON on stdout: an object per
        /// lesson and a `warnings` array.
        #[arg(long, value_enum, default_value_t = ListFormat::Text)]
        format: ListFormat,
        /// The language of the text (also GIMBAL_LANG; default: the locale's). JSON keeps
        /// English titles and keys.
        #[arg(long, value_name = "LANG")]
        lang: Option<args::LangArg>,
        #[command(flatten)]
        lessons: LessonsArg,
        #[command(flatten)]
        progress: ProgressArg,
    },
    /// Forget the progress of one lesson (at once), or of all lessons (asks first on a
    /// terminal; without one it needs --yes). Keeps a copy of the file as FILE.bak first.
    Reset {
        /// The lesson id (default: all lessons).
        id: Option<String>,
        /// Reset all lessons without asking (needed without a terminal).
        #[arg(long, short)]
        yes: bool,
        /// The language of the messages (also GIMBAL_LANG; default: the locale's).
        #[arg(long, value_name = "LANG")]
        lang: Option<args::LangArg>,
        #[command(flatten)]
        lessons: LessonsArg,
        #[command(flatten)]
        progress: ProgressArg,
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
        #[command(flatten)]
        lessons: LessonsArg,
        #[command(flatten)]
        progress: ProgressArg,
        #[command(flatten)]
        drawing: DrawingArgs,
        #[command(flatten)]
        student: StudentArgs,
    },
    /// A class report over students' progress files: how each solved each lesson, and each
    /// exercise's most common mistakes.
    Class {
        /// Progress files, or folders of them (their `*.toml` files). They are only read.
        #[arg(required = true)]
        paths: Vec<PathBuf>,
        #[arg(long, value_enum, default_value_t = class::ClassFormat::Table)]
        format: class::ClassFormat,
        /// One lesson only.
        #[arg(long, value_name = "ID")]
        lesson: Option<String>,
        /// The lab's roster (students.toml): its students without a progress file are
        /// listed too, as never connected.
        #[arg(long, value_name = "FILE")]
        roster: Option<PathBuf>,
        /// Start CSV with a UTF-8 byte-order mark (for spreadsheets that need it).
        #[arg(long)]
        bom: bool,
        /// The language of the table (also GIMBAL_LANG; default: the locale's). CSV and
        /// JSON keep their English columns and keys.
        #[arg(long, value_name = "LANG")]
        lang: Option<args::LangArg>,
        #[command(flatten)]
        lessons: LessonsArg,
    },
    /// An instructor's answer key: one exercise's prompt, data and expected answer for a
    /// student and variant.
    Exercise {
        /// The exercise, as LESSON/EXERCISE (or LESSON/STEP).
        target: String,
        /// The variant of the student's data (0 is the first; Ctrl-N in the tutor moves on).
        #[arg(long, default_value_t = 0)]
        variant: u32,
        /// Set a param, in its own unit (degrees for an angle shown in degrees): PARAM=VALUE
        /// (repeatable; default: the params' starting values).
        #[arg(long = "set", value_name = "PARAM=VALUE")]
        sets: Vec<String>,
        /// Print JSON: lesson, exercise, student, variant, prompt, given, kind, answer, formula.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        lessons: LessonsArg,
        #[command(flatten)]
        student: StudentArgs,
    },
    /// Serve the tutor over SSH to a lab: students connect with `ssh -p 2222 HOST` (see
    /// README, "Running a lab"). Stops, saving every session, on SIGTERM, SIGINT or SIGHUP.
    Serve(serve::ServeArgs),
    /// The lab server's roster (students.toml): list it, or add or remove a key, keeping
    /// its comments and refusing an edit that would make it bad.
    Roster {
        /// The roster file (default: the default data directory's students.toml).
        #[arg(long, value_name = "FILE")]
        file: Option<PathBuf>,
        /// The server's data directory, whose students.toml is edited.
        #[arg(long, value_name = "DIR", conflicts_with = "file")]
        data: Option<PathBuf>,
        /// The language of the messages (also GIMBAL_LANG; default: the locale's).
        #[arg(long, value_name = "LANG")]
        lang: Option<args::LangArg>,
        #[command(subcommand)]
        action: roster::RosterAction,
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
pub enum ListFormat {
    Text,
    Json,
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
    let top = (&cli.lessons, &cli.progress, &cli.drawing);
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
        Some(Command::Check {
            paths,
            format,
            require_lang,
            shortcuts,
            exercise,
            lessons,
        }) => {
            let required: Vec<_> = require_lang.into_iter().map(args::LangArg::lang).collect();
            let search = shortcuts.then_some(lessons::Search {
                exercise: exercise.as_deref(),
            });
            lessons::check(
                &paths,
                lessons.or(top.0).as_deref(),
                format,
                &required,
                search,
            )
        }
        Some(Command::Test {
            paths,
            format,
            lang,
            lessons,
        }) => lessons::test(
            &paths,
            lessons.or(top.0).as_deref(),
            format,
            args::script_reader_language(lang.or(cli.drawing.lang)),
        ),
        Some(Command::New { id, output }) => lessons::new(&id, output),
        Some(Command::Serve(args)) => serve::run(args, top.0, cli.require_prereqs),
        Some(Command::Roster {
            file,
            data,
            lang,
            action,
        }) => match file.or_else(|| roster::default_file(data)) {
            Some(file) => roster::run(
                &file,
                &action,
                args::reader_language(lang.or(cli.drawing.lang)),
            ),
            None => {
                output::warn("gimbal roster: no platform data directory: give --file FILE");
                ExitCode::from(2)
            }
        },
        Some(Command::Class {
            paths,
            format,
            lesson,
            roster,
            bom,
            lang,
            lessons,
        }) => class::run(
            lessons.or(top.0).as_deref(),
            &paths,
            format,
            lesson.as_deref(),
            roster.as_deref(),
            bom,
            args::reader_language(lang.or(cli.drawing.lang)),
        ),
        Some(Command::Exercise {
            target,
            variant,
            sets,
            json,
            lessons,
            student,
        }) => match student.or(&cli.student) {
            Ok(whom) => answer_key::run(
                lessons.or(top.0).as_deref(),
                &answer_key::KeyArgs {
                    target: &target,
                    variant,
                    sets: &sets,
                    json,
                    whom,
                },
            ),
            Err(e) => {
                output::warn(format!("gimbal exercise: {e}"));
                ExitCode::from(2)
            }
        },
        Some(Command::Functions { lang }) => {
            functions::run(args::reader_language(lang.or(cli.drawing.lang)))
        }
        Some(Command::Schema) => {
            put(crate::lesson::json_schema::lesson_schema());
            ExitCode::SUCCESS
        }
        Some(Command::List {
            format,
            lang,
            lessons,
            progress,
        }) => tutor::list(
            lessons.or(top.0).as_deref(),
            progress.or(top.1).as_deref(),
            format,
            args::reader_language(lang.or(cli.drawing.lang)),
        ),
        Some(Command::Reset {
            id,
            yes,
            lang,
            lessons,
            progress,
        }) => tutor::reset(
            lessons.or(top.0).as_deref(),
            progress.or(top.1).as_deref(),
            id.as_deref(),
            yes,
            args::reader_language(lang.or(cli.drawing.lang)),
        ),
        Some(Command::Replay {
            size,
            keys,
            every,
            lessons,
            progress,
            drawing,
            student,
        }) => {
            let drawing = drawing.or(top.2);
            let whom = match student.or(&cli.student) {
                Ok(w) => w,
                Err(e) => {
                    output::warn(format!("gimbal replay: {e}"));
                    return ExitCode::from(2);
                }
            };
            tutor::replay(
                lessons.or(top.0).as_deref(),
                progress.or(top.1).as_deref(),
                &tutor::ReplayArgs {
                    size: &size,
                    keys: &keys,
                    every,
                    ascii: drawing.ascii,
                    fps: drawing.fps,
                    background: drawing.background,
                    whom,
                    lang: drawing.lang,
                },
            )
        }
        None => {
            let drawing = cli.drawing.or(&DrawingArgs::default());
            let whom = match cli.student.or(&StudentArgs::default()) {
                Ok(w) => w,
                Err(e) => {
                    output::warn(format!("gimbal: {e}"));
                    return ExitCode::from(2);
                }
            };
            tutor::tutor(
                cli.lessons.or(&LessonsArg::default()).as_deref(),
                cli.progress.progress.as_deref(),
                &drawing,
                whom,
                cli.require_prereqs,
            )
        }
    }
}
