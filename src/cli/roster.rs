//! `gimbal roster list | add-key ID KEY | remove-key KEY`: the lab server's roster
//! (`students.toml`) read and edited in place, keeping the instructor's comments and
//! layout, and refusing an edit that would make it a bad roster (a key under two ids, a
//! bad id or key). So a key enrolled under the wrong id is moved with `remove-key` and
//! `add-key`, without editing TOML by hand. The running server reads the file again.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::Subcommand;
use russh::keys::{HashAlg, PublicKey};

use super::output::{say, warn};
use crate::serve::roster::{self, Roster};
use crate::text::{Lang, cli};

/// What `gimbal roster` does.
#[derive(Subcommand, Debug, Clone)]
pub enum RosterAction {
    /// Every student: id, name, instructor mark and each key's type and fingerprint.
    List,
    /// Add a public key to student ID (a new block when ID is not on the roster yet).
    AddKey {
        /// The student id.
        id: String,
        /// The public key: its line (`ssh-ed25519 AAAA… comment`) or a .pub file.
        key: String,
    },
    /// Remove a public key from whichever student has it.
    RemoveKey {
        /// The public key: its line or a .pub file.
        key: String,
    },
}

/// The key `arg` names: a .pub file's first line, or the line itself.
fn key_line(arg: &str) -> Result<String, String> {
    let path = Path::new(arg);
    if !arg.starts_with("ssh-") && !arg.starts_with("ecdsa-") && path.is_file() {
        let bytes = crate::files::read_capped(path, 64 * 1024)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let text = String::from_utf8_lossy(&bytes);
        return Ok(text.lines().next().unwrap_or("").trim().to_string());
    }
    Ok(arg.trim().to_string())
}

/// The fingerprint of a key line (for the messages).
fn fingerprint(line: &str) -> String {
    PublicKey::from_openssh(line)
        .map(|k| k.fingerprint(HashAlg::Sha256).to_string())
        .unwrap_or_else(|_| "?".into())
}

/// Runs `gimbal roster` on `file`.
pub fn run(file: &Path, action: &RosterAction, lang: Lang) -> ExitCode {
    let text = match crate::files::read_capped(file, 4 << 20) {
        Ok(bytes) => String::from_utf8_lossy(&bytes).into_owned(),
        Err(e) if e.is_not_found() && !matches!(action, RosterAction::List) => String::new(),
        Err(e) => {
            warn(format!("gimbal roster: {}: {e}", file.display()));
            return ExitCode::FAILURE;
        }
    };
    let refused = |why: &str| {
        let why = cli::ROSTER_UNCHANGED.fill(lang, &[("path", &file.display()), ("why", &why)]);
        warn(format!("gimbal roster: {why}"));
        ExitCode::from(2)
    };
    let edited = match action {
        RosterAction::List => {
            return match Roster::parse(&text) {
                Ok(r) => {
                    list(&r, lang);
                    ExitCode::SUCCESS
                }
                Err(bad) => {
                    warn(format!("gimbal roster: {}", bad.in_file(file)));
                    ExitCode::from(2)
                }
            };
        }
        RosterAction::AddKey { id, key } => key_line(key).and_then(|line| {
            let done = crate::serve::edit_add_key(&text, id, &line)?;
            Ok((done, id.clone(), line, true))
        }),
        RosterAction::RemoveKey { key } => key_line(key).and_then(|line| {
            let (done, id) = crate::serve::edit_remove_key(&text, &line)?;
            Ok((done, id, line, false))
        }),
    };
    let (done, id, line, added) = match edited {
        Ok(e) => e,
        Err(why) => return refused(&why),
    };
    if let Err(e) = crate::progress::replace_file(file, done.as_bytes()) {
        return refused(&e.to_string());
    }
    let message = if added {
        cli::ROSTER_ADDED
    } else {
        cli::ROSTER_REMOVED
    };
    let args: &[(&str, &dyn std::fmt::Display)] = &[
        ("fingerprint", &fingerprint(&line)),
        ("id", &id),
        ("path", &file.display()),
    ];
    say(message.fill(lang, args));
    ExitCode::SUCCESS
}

/// The roster as a list: a line a student, a line a key under it.
fn list(r: &Roster, lang: Lang) {
    for s in &r.students {
        let mark = if s.instructor {
            format!(" [{}]", cli::ROSTER_INSTRUCTOR.get(lang))
        } else {
            String::new()
        };
        let name = s
            .name
            .as_deref()
            .map_or(String::new(), |n| format!(" ({n})"));
        let keys = cli::ROSTER_KEYS.fill(lang, &[("n", &s.keys.len())]);
        say(format!("{}{name}{mark}: {keys}", s.id));
        for k in &s.keys {
            let key = PublicKey::new(k.clone(), "");
            say(format!(
                "  {} {}",
                key.algorithm(),
                key.fingerprint(HashAlg::Sha256)
            ));
        }
    }
}

/// The roster file of `data` (the server's data directory), or of the default one.
pub fn default_file(data: Option<PathBuf>) -> Option<PathBuf> {
    data.or_else(crate::serve::default_data)
        .map(|d| d.join(roster::FILE))
}
