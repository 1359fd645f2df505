//! `gimbal serve`: the tutor as an SSH server for a lab. Students connect with
//! `ssh -p 2222 HOST` and get the tutor at their terminal's size, TERM and locale, with
//! their own progress; no accounts on the host, no shell. Built on russh (with ring).
//!
//! The adapter of `session::host` for an SSH channel, in small parts:
//! - `data`: the data directory (host key, class secret, roster, progress files);
//! - `roster`: `students.toml`, the keys and ids; `edit`: the roster edited in place;
//!   `enrol`: the class code (the enrolment door is in `handler`);
//! - `handler`: one connection (sign-in, channel requests, what is refused);
//! - `channel`: what the handler and a session's thread pass (`Msg`, `Out`, `Start`);
//! - `seat`: one session's thread; `drive`: its loop, for either screen; `tutor`: the
//!   tutor's session; `terminal`: the client's terminal;
//! - `listen`: accepting, the sign-in timeout, stopping on a signal;
//! - `limits`, `rate`: the per-address limits and the input rate; `guard`: panics;
//! - `shared`: what the connections share; `commands`: `ssh HOST progress` (and `class`,
//!   for instructors); `log`; `hooks`: what a program running the server may replace;
//! - `hub`: the lab's live state from the sessions' events; `desk`: the instructor's
//!   dashboard session (the screen is `tui::desk`); `window`: window changes, coalesced.

mod channel;
mod commands;
mod data;
mod desk;
mod drive;
mod edit;
mod enrol;
mod guard;
mod handler;
mod hooks;
mod hub;
pub mod limits;
mod listen;
mod log;
mod rate;
pub(crate) mod roster;
mod seat;
mod shared;
mod terminal;
mod tutor;
mod window;

use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;

use std::borrow::Cow;

use russh::keys::ssh_key::{Algorithm, EcdsaCurve, HashAlg};
use russh::server::Config;

pub use enrol::CodeSource;
pub use hooks::{Hooks, Typing};
pub use limits::Limits;
pub use log::Log;
use shared::{Settings, Shared};

/// What `gimbal serve` was asked to do.
#[derive(Debug, Clone)]
pub struct Options {
    /// The address to listen on.
    pub listen: SocketAddr,
    /// The data directory.
    pub data: PathBuf,
    /// Where the class code that lets a new key enrol comes from (enrolment is off
    /// without one).
    pub enrol: Option<CodeSource>,
    /// Enrolment may make new ids (else it binds keys only to roster ids without one).
    pub enrol_new_ids: bool,
    /// The lessons' directory (the shipped lessons when `None`).
    pub lessons: Option<PathBuf>,
    /// The limits.
    pub limits: Limits,
    /// The explorer's frames per second.
    pub fps: u32,
    /// A lesson opens only once its prerequisites are done.
    pub require_prereqs: bool,
}

/// `text` (a roster) with the key `line` added to student `id` (a new block when there is
/// none), its comments kept; refused when the result would be a bad roster.
pub fn edit_add_key(text: &str, id: &str, line: &str) -> Result<String, String> {
    edit::add_key(text, id, line, None, None, true)
}

/// `text` (a roster) without the key `line`, and whose it was.
pub fn edit_remove_key(text: &str, line: &str) -> Result<(String, String), String> {
    edit::remove_key(text, line)
}

/// The default data directory: `<platform data directory>/gimbal/lab`.
pub fn default_data() -> Option<PathBuf> {
    dirs::data_dir().map(|d| d.join("gimbal").join("lab"))
}

/// Runs the server until SIGTERM, SIGINT or SIGHUP; the process's exit code (0 after such
/// a stop, every session told and given time to save; 2 when the roster is bad, or a
/// secret others may read; 1 when the server could not start otherwise).
pub fn run(options: Options) -> u8 {
    run_with(options, Hooks::default())
}

/// [`run`] with `hooks` in place of the defaults. It takes the process's panic hook over
/// (a panic is logged, and only ends the session it happened in).
pub fn run_with(options: Options, hooks: Hooks) -> u8 {
    let log = hooks.log.clone();
    let hook_log = log.clone();
    std::panic::set_hook(Box::new(move |info| {
        let thread = std::thread::current();
        hook_log.line(format_args!(
            "panic in {}: {info}",
            thread.name().unwrap_or("a thread")
        ));
    }));
    let runtime = match tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
    {
        Ok(r) => r,
        Err(e) => {
            log.line(format_args!("cannot start: {e}"));
            log.flush();
            return 1;
        }
    };
    let code = match runtime.block_on(start(options, hooks)) {
        Ok(()) => 0,
        Err((code, e)) => {
            log.line(format_args!("cannot serve: {e}"));
            code
        }
    };
    log.flush();
    code
}

/// What stops the server before it serves: the exit code and why.
type Stop = (u8, String);

/// Prepares the data directory (private, or refused), the class code, the roster (good,
/// or refused) and the lessons (off the async threads), then serves.
async fn start(options: Options, hooks: Hooks) -> Result<(), Stop> {
    let log = hooks.log.clone();
    let dir = options.data.clone();
    let lessons = options.lessons.clone();
    let enrol = options.enrol.clone();
    let prepared = tokio::task::spawn_blocking(move || {
        let data = data::DataDir::open(&dir).map_err(|e| (1, format!("{}: {e}", dir.display())))?;
        data.check_private().map_err(|e| (2, e))?;
        let key = data.host_key().map_err(|e| (1, e))?;
        let secret = data.class_secret().map_err(|e| (1, e))?;
        data.check_private().map_err(|e| (2, e))?;
        let made = match &enrol {
            Some(source) => {
                let made = source.prepare().map_err(|e| (2, e))?;
                if let CodeSource::File(path) = source {
                    data::private(path, false).map_err(|e| (2, e))?;
                }
                made
            }
            None => false,
        };
        let roster = roster::Roster::read(&data.roster())
            .map_err(|e| (2, format!("the roster is bad: {e}")))?;
        let loaded = crate::lesson::course::load(lessons.as_deref());
        Ok::<_, Stop>((data, key, secret, made, roster, loaded))
    })
    .await
    .map_err(|e| (1, e.to_string()))?;
    let (data, (host_key, made), secret, code_made, roster, loaded) = prepared?;
    for e in &loaded.1 {
        log.line(format_args!("lesson not loaded: {e}"));
    }
    let fingerprint = data::fingerprint(&host_key);
    log.line(format_args!(
        "host key {fingerprint} ({} {}); students check it on first connection",
        if made { "made now in" } else { "kept in" },
        data.root().display()
    ));
    let listener = tokio::net::TcpListener::bind(options.listen)
        .await
        .map_err(|e| (1, format!("cannot listen on {}: {e}", options.listen)))?;
    let local = listener.local_addr().map_err(|e| (1, e.to_string()))?;
    let limits = options.limits.clone();
    let config = Config {
        server_id: russh::SshId::Standard(
            format!("SSH-2.0-gimbal_{}", env!("CARGO_PKG_VERSION")).into(),
        ),
        methods: handler::methods(),
        keys: vec![host_key],
        // The keys students sign in with (and, from this list, the `server-sig-algs` a
        // client reads): ed25519, ECDSA, RSA with SHA-2; not `ssh-rsa` (SHA-1).
        preferred: russh::Preferred {
            key: Cow::Borrowed(STUDENT_KEYS),
            ..russh::Preferred::DEFAULT
        },
        auth_rejection_time: std::time::Duration::from_millis(100),
        auth_rejection_time_initial: Some(std::time::Duration::ZERO),
        // Each refused key counts: a client with more keys than this before its
        // enrolled one is disconnected (README: IdentitiesOnly).
        max_auth_attempts: MAX_REFUSED,
        keepalive_interval: Some(limits.keepalive),
        keepalive_max: 3,
        inactivity_timeout: Some(limits.idle + limits.keepalive * 4),
        nodelay: true,
        ..Config::default()
    };
    let settings = Settings {
        limits,
        enrol: options.enrol.clone(),
        enrol_new_ids: options.enrol_new_ids,
        fps: options.fps,
        require_prereqs: options.require_prereqs,
    };
    let shared = Arc::new(Shared::new(
        settings,
        data,
        loaded,
        secret,
        hooks,
        tokio::runtime::Handle::current(),
    ));
    log.line(format_args!(
        "roster: {} students in {}",
        roster.students.len(),
        shared.data.roster().display()
    ));
    shared.set_roster(roster);
    let door = match &options.enrol {
        None => "roster only".to_string(),
        Some(CodeSource::Fixed(_)) => "enrolment on (the class code from GIMBAL_ENROL_CODE)".into(),
        Some(CodeSource::File(path)) => format!(
            "enrolment on: the class code is in {} ({}; delete it to close enrolment)",
            path.display(),
            if code_made { "made now" } else { "kept" }
        ),
    };
    log.line(format_args!(
        "listening on {local}: {} lessons, {door}; students connect with: ssh -p {} HOST",
        shared.courses.len(),
        local.port()
    ));
    listen::serve(listener, Arc::new(config), shared)
        .await
        .map_err(|e| (1, e))
}

/// The most keys a client may have refused on one connection (before an enrolled one).
const MAX_REFUSED: usize = 10;

/// The key algorithms students sign in with.
const STUDENT_KEYS: &[Algorithm] = &[
    Algorithm::Ed25519,
    Algorithm::Ecdsa {
        curve: EcdsaCurve::NistP256,
    },
    Algorithm::Ecdsa {
        curve: EcdsaCurve::NistP384,
    },
    Algorithm::Ecdsa {
        curve: EcdsaCurve::NistP521,
    },
    Algorithm::Rsa {
        hash: Some(HashAlg::Sha512),
    },
    Algorithm::Rsa {
        hash: Some(HashAlg::Sha256),
    },
];
