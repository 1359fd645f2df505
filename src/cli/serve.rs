//! `gimbal serve`: the options of the lab server, turned into `serve::Options`.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use clap::Args;

use super::args::LessonsArg;
use super::output::warn;
use crate::serve::{self, Limits, Options};
use crate::session::host::DEFAULT_FPS;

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
    /// Let a key the roster does not know enrol at sign-in, with the class code kept in
    /// FILE (made by the server when FILE is missing; read at every use, so deleting it
    /// closes enrolment). GIMBAL_ENROL_CODE gives a code instead. Enrolment binds a key to
    /// a roster id without a key (see --enrol-new-ids).
    #[arg(long, value_name = "FILE")]
    pub enrol_file: Option<PathBuf>,
    /// Let enrolment make new ids, not only bind keys to the roster's ids.
    #[arg(long)]
    pub enrol_new_ids: bool,
    /// Refused: a class code on the command line is seen by every user of the host (ps).
    #[arg(long, value_name = "CODE", hide = true)]
    pub enrol: Option<String>,
    /// Tutor sessions open at once, over all students.
    #[arg(long, value_name = "N", default_value_t = Limits::default().sessions)]
    pub max_sessions: usize,
    /// Tutor sessions open at once for one student.
    #[arg(long, value_name = "N", default_value_t = Limits::default().per_student)]
    pub max_per_student: usize,
    /// Sign-ins of one student in any minute.
    #[arg(long, value_name = "N", default_value_t = Limits::default().connections_per_minute)]
    pub max_connections_per_minute: usize,
    /// Connections from one address open at once that have not signed in yet (a class
    /// behind one NAT address signs in one connection after another).
    #[arg(long, value_name = "N", default_value_t = Limits::default().pending_per_address)]
    pub max_pending_per_address: usize,
    /// Failed sign-ins (and wrong class codes) from one address before its enrolment
    /// waits (30 s, doubling each time); keys on the roster still sign in.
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
    if args.enrol.is_some() {
        warn(
            "gimbal serve: --enrol CODE is refused: every user of this host sees a command line (ps). \
             Use --enrol-file FILE (the server makes the code and writes it there) or GIMBAL_ENROL_CODE.",
        );
        return ExitCode::from(2);
    }
    let enrol = match (args.enrol_file.clone(), std::env::var("GIMBAL_ENROL_CODE")) {
        (Some(file), _) => Some(serve::CodeSource::File(file)),
        (None, Ok(code)) if !code.trim().is_empty() => Some(serve::CodeSource::Fixed(code)),
        _ => None,
    };
    let secs = |s: u64| Duration::from_secs(s.max(1));
    let limits = Limits {
        sessions: args.max_sessions.max(1),
        per_student: args.max_per_student.max(1),
        connections_per_minute: args.max_connections_per_minute.max(1),
        pending_per_address: args.max_pending_per_address.max(1),
        failed_auths: args.max_failed_auths.max(1),
        input_rate: args.input_rate.max(16),
        idle: secs(args.idle_timeout),
        auth_timeout: secs(args.auth_timeout),
        keepalive: secs(args.keepalive),
    };
    let options = Options {
        listen: args.listen,
        data,
        enrol,
        enrol_new_ids: args.enrol_new_ids,
        lessons: args.lessons.or(outer),
        limits,
        fps: args.fps,
        require_prereqs: args.require_prereqs || require_prereqs,
    };
    ExitCode::from(serve::run(options))
}
