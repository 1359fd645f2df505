//! `gimbal serve`: the options of the lab server, turned into `serve::Options`.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use clap::Args;

use super::args::LessonsArg;
use super::output::warn;
use crate::serve::{self, Limits, Options};
use crate::tui::explorer::clock::DEFAULT_FPS;

/// The options of `gimbal serve`.
#[derive(Args, Debug, Clone)]
pub struct ServeArgs {
    /// The address and port to listen on.
    #[arg(long, value_name = "ADDR", default_value = "0.0.0.0:2222")]
    pub listen: SocketAddr,
    /// The data directory: host key, class secret, roster (students.toml), progress/
    /// (default: the platform data directory's gimbal/lab).
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
    /// Let a key the roster does not know enrol, inside the session, with this class code
    /// and a student id of its choice (an id that has a key already is refused).
    #[arg(long, value_name = "CODE")]
    pub enrol: Option<String>,
    /// Tutor sessions open at once, over all students.
    #[arg(long, value_name = "N", default_value_t = Limits::default().sessions)]
    pub max_sessions: usize,
    /// Tutor sessions open at once for one student.
    #[arg(long, value_name = "N", default_value_t = Limits::default().per_student)]
    pub max_per_student: usize,
    /// New connections from one address in any minute.
    #[arg(long, value_name = "N", default_value_t = Limits::default().connections_per_minute)]
    pub max_connections_per_minute: usize,
    /// Failed sign-ins from one address before it must wait (30 s, doubling each time).
    #[arg(long, value_name = "N", default_value_t = Limits::default().failed_auths)]
    pub max_failed_auths: u32,
    /// Input bytes per second of one session (more is dropped).
    #[arg(long, value_name = "BYTES", default_value_t = Limits::default().input_rate)]
    pub input_rate: u32,
    /// Seconds without a key before a session ends (warned a minute before; saved).
    #[arg(long, value_name = "SECS", default_value_t = Limits::default().idle.as_secs())]
    pub idle_timeout: u64,
    /// Seconds a connection has to sign in.
    #[arg(long, value_name = "SECS", default_value_t = Limits::default().auth_timeout.as_secs())]
    pub auth_timeout: u64,
    /// Seconds of silence before a client is asked whether it is alive; after three
    /// unanswered asks it is dropped (its progress saved).
    #[arg(long, value_name = "SECS", default_value_t = Limits::default().keepalive.as_secs())]
    pub keepalive: u64,
    /// Frames per second of the explorer's animation (lower it for many students).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_FPS,
          value_parser = clap::value_parser!(u32).range(1..=120))]
    pub fps: u32,
    /// Open a lesson only once the lessons it names as prerequisites are done (as for the
    /// local tutor; also `gimbal --require-prereqs serve`).
    #[arg(long)]
    pub require_prereqs: bool,
    #[command(flatten)]
    pub lessons: LessonsArg,
}

/// Runs `gimbal serve`.
pub fn run(args: ServeArgs, outer: &LessonsArg, require_prereqs: bool) -> ExitCode {
    let Some(data) = args.data.clone().or_else(serve::default_data) else {
        warn("gimbal serve: no platform data directory: give one with --data DIR");
        return ExitCode::from(2);
    };
    if args.enrol.as_deref().is_some_and(|c| c.trim().is_empty()) {
        warn("gimbal serve: --enrol needs a class code that is not empty");
        return ExitCode::from(2);
    }
    let secs = |s: u64| Duration::from_secs(s.max(1));
    let limits = Limits {
        sessions: args.max_sessions.max(1),
        per_student: args.max_per_student.max(1),
        connections_per_minute: args.max_connections_per_minute.max(1),
        failed_auths: args.max_failed_auths.max(1),
        input_rate: args.input_rate.max(16),
        idle: secs(args.idle_timeout),
        auth_timeout: secs(args.auth_timeout),
        keepalive: secs(args.keepalive),
    };
    let options = Options {
        listen: args.listen,
        data,
        enrol: args.enrol.map(|c| c.trim().to_string()),
        lessons: args.lessons.or(outer),
        limits,
        fps: args.fps,
        require_prereqs: args.require_prereqs || require_prereqs,
    };
    ExitCode::from(serve::run(options))
}
