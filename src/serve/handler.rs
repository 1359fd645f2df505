//! One SSH connection: sign-in by public key only (the identity comes from the key, never
//! from the user name), then one session channel whose pty request and shell request
//! start the tutor. Everything else a client may ask for is refused: exec (except the
//! read-only `progress`, and `class` for instructors), subsystems (sftp), X11, agent and
//! port forwarding, a second tutor on the connection (and more than a few channels at
//! once).
//!
//! Enrolment is a guarded door inside sign-in. While enrolment is open, a key the roster
//! does not know is accepted at its offer, so that the client proves it holds it by
//! signing; then it is refused and remembered, and the client goes on to its next keys
//! (an enrolled one among them signs in as its student, whatever came first). A client
//! with no known key falls back to keyboard-interactive, which asks the class code, the
//! id and the name, and on a right code and a free id binds the first proven key to the
//! id and signs in. So enrolment is bounded by the sign-in timeout, takes no session's
//! place, and a wrong code is a failed sign-in of the address (see `limits`). Every
//! refusal of an id reads the same; the log says why. With enrolment closed, or no key
//! proven, the keyboard-interactive round asks nothing and only says why the keys were
//! refused (`ssh` prints it). A client that allows no keyboard-interactive (`BatchMode`)
//! cannot enrol.

use std::borrow::Cow;
use std::collections::HashMap;
use std::net::SocketAddr;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Sender};
use std::time::Instant;

use russh::keys::{Algorithm, HashAlg, PublicKey};
use russh::server::{
    Auth, ChannelOpenHandle, Handler, Msg as RusshMsg, PublicKeyOffer, Response, Session,
    VerifiedPublicKey,
};
use russh::{Channel, ChannelId, ChannelOpenFailure, MethodKind, MethodSet, Pty};

use super::channel::{Msg, Out, Start};
use super::commands;
use super::log::client;
use super::rate::Bucket;
use super::roster::{Roster, Student, verifiable};
use super::seat;
use super::shared::Shared;
use super::terminal::{self, Terminal};
use super::window::Window;
use crate::text::{Lang, Msg as Text, serve};

/// The sign-in methods offered: public keys, and keyboard-interactive only to say why a
/// key was refused.
pub fn methods() -> MethodSet {
    MethodSet::from(&[MethodKind::PublicKey, MethodKind::KeyboardInteractive][..])
}

/// The most session channels open at once on one connection.
const MAX_CHANNELS: usize = 4;

/// The tutor session of a connection, once started.
struct Running {
    channel: ChannelId,
    tell: Sender<Msg>,
    bucket: Bucket,
    window: Arc<Window>,
}

/// Where the keyboard-interactive round is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Door {
    /// Not begun.
    Shut,
    /// The class code, id and name were asked.
    Asked,
    /// A line was shown: the next answer ends the round.
    Told,
}

/// The longest answer at the enrolment prompt taken.
const MAX_ANSWER: usize = 64;

/// One connection's state.
pub struct Connection {
    shared: Arc<Shared>,
    number: u64,
    peer: SocketAddr,
    began: Instant,
    /// Set once signed in (the listener's sign-in timeout reads it).
    signed_in: Arc<AtomicBool>,
    who: Option<Student>,
    /// Set when the student signed in, but beyond a per-student limit: the line every
    /// channel gets.
    limited: Option<String>,
    /// Whether the student enrolled on this connection.
    enrolled: bool,
    /// The fingerprints of the keys refused, for the log and the student's message.
    refused: Vec<String>,
    /// The first key the client proved it holds that the roster does not know.
    proven: Option<PublicKey>,
    /// Whether a class code was checked (and counted) on this connection.
    tried_code: bool,
    door: Door,
    /// The open session channels, each with the terminal it asked for.
    channels: HashMap<ChannelId, Terminal>,
    running: Option<Running>,
}

/// A text in both languages, English first: at sign-in the client's language is not
/// known yet.
fn both(text: Text, args: &[(&str, &dyn std::fmt::Display)]) -> String {
    format!(
        "{}\n{}",
        text.fill(Lang::En, args),
        text.fill(Lang::Ko, args)
    )
}

/// A prompt in both languages.
fn prompt(text: Text) -> Cow<'static, str> {
    Cow::Owned(format!("{} ({}): ", text.get(Lang::En), text.get(Lang::Ko)))
}

/// The line a student whose keys are all refused reads.
fn unknown_key_line(refused: &[String]) -> String {
    let example = "~/.ssh/id_ed25519.pub";
    match refused.first() {
        Some(first) => both(serve::NO_KEY, &[("first", first), ("example", &example)]),
        None => both(
            serve::NO_KEY_AT_ALL,
            &[("command", &"ssh-keygen -t ed25519"), ("example", &example)],
        ),
    }
}

/// A round that only shows `text`.
fn tell(text: String) -> Auth {
    Auth::Partial {
        name: Cow::Borrowed(""),
        instructions: Cow::Owned(text),
        prompts: Cow::Borrowed(&[]),
    }
}

/// Whether a signature of `algorithm` is taken (`ssh-rsa`, RSA with SHA-1, is not).
fn taken(algorithm: &Algorithm) -> bool {
    verifiable(algorithm) && !matches!(algorithm, Algorithm::Rsa { hash: None })
}

impl Connection {
    /// The state of connection `number` from `peer`; `signed_in` is set on sign-in.
    pub fn new(
        shared: Arc<Shared>,
        number: u64,
        peer: SocketAddr,
        signed_in: Arc<AtomicBool>,
    ) -> Self {
        Connection {
            shared,
            number,
            peer,
            began: Instant::now(),
            signed_in,
            who: None,
            limited: None,
            enrolled: false,
            refused: Vec::new(),
            proven: None,
            tried_code: false,
            door: Door::Shut,
            channels: HashMap::new(),
            running: None,
        }
    }

    /// The roster, and whether enrolment is open (the code file is there).
    async fn door(&self) -> (Arc<Roster>, bool) {
        let shared = self.shared.clone();
        tokio::task::spawn_blocking(move || (shared.roster(), shared.code().is_some()))
            .await
            .unwrap_or_default()
    }

    /// Signs in as `student`: counted for the student (a limit passed is said on every
    /// channel), logged.
    fn sign_in(&mut self, student: Student, how: &str, user: &str) {
        if let Err(why) = self.shared.signed_in(self.peer.ip(), &student.id) {
            self.shared.log.line(format_args!(
                "#{} {}: every channel refused: {why} (--max-connections-per-minute)",
                self.number, student.id
            ));
            let n = self.shared.settings.limits.connections_per_minute;
            self.limited = Some(serve::TOO_MANY_SIGN_INS.fill(Lang::En, &[("n", &n)]));
        }
        self.shared.log.line(format_args!(
            "#{} signed in: {} from {} with {how} (ssh user '{}')",
            self.number,
            student.id,
            self.peer,
            client(user)
        ));
        self.who = Some(student);
        self.signed_in.store(true, Ordering::SeqCst);
    }

    /// Whether `channel` is the tutor's.
    fn tutor(&self, channel: ChannelId) -> bool {
        self.running.as_ref().is_some_and(|r| r.channel == channel)
    }

    /// Writes `line` to the channel and ends it with exit status `status`.
    fn refuse(&mut self, session: &mut Session, channel: ChannelId, line: &str, status: u32) {
        self.channels.remove(&channel);
        let _ = session.data(channel, format!("{line}\r\n").into_bytes());
        let _ = session.exit_status_request(channel, status);
        let _ = session.eof(channel);
        let _ = session.close(channel);
    }

    /// Starts the tutor on the session channel.
    fn start(&mut self, channel: ChannelId, session: &mut Session) -> Result<(), russh::Error> {
        let (Some(who), Some(terminal), None) = (
            self.who.clone(),
            self.channels.get(&channel).cloned(),
            &self.running,
        ) else {
            return session.channel_failure(channel);
        };
        session.channel_success(channel)?;
        if let Some(line) = self.limited.clone() {
            self.refuse(session, channel, &line, 1);
            return Ok(());
        }
        let caps = match terminal.caps() {
            Ok(caps) => caps,
            Err(line) => {
                self.refuse(session, channel, &line, 1);
                return Ok(());
            }
        };
        let (tell, inbox) = mpsc::channel();
        if let Err(line) = self.shared.open_seat(self.number, tell.clone()) {
            self.shared
                .log
                .line(format_args!("#{} session refused: {line}", self.number));
            self.refuse(session, channel, &line, 1);
            return Ok(());
        }
        let window = Arc::new(Window::new(terminal.size));
        self.running = Some(Running {
            channel,
            tell,
            bucket: Bucket::new(self.shared.settings.limits.input_rate, Instant::now()),
            window: window.clone(),
        });
        let start = Start {
            number: self.number,
            who,
            window,
            enrolled: self.enrolled,
            terminal,
            caps,
            peer: self.peer,
        };
        let out = Out {
            handle: session.handle(),
            channel,
            runtime: self.shared.runtime.clone(),
        };
        seat::spawn(self.shared.clone(), start, out, inbox);
        Ok(())
    }

    /// Refuses what this server never allows (X11, port and socket forwarding): logs
    /// `what`, and rejects the channel that `reply` answers when one was opened.
    async fn prohibit(&self, what: String, reply: Option<ChannelOpenHandle>) {
        self.shared
            .log
            .line(format_args!("#{} {what} refused", self.number));
        if let Some(reply) = reply {
            reply
                .reject(ChannelOpenFailure::AdministrativelyProhibited)
                .await;
        }
    }

    /// Tells the running session something (nothing when none runs).
    fn tell(&self, msg: Msg) {
        if let Some(r) = &self.running {
            let _ = r.tell.send(msg);
        }
    }

    /// The log's name for whoever signed in.
    fn name(&self) -> String {
        match &self.who {
            Some(s) => s.id.clone(),
            None => "(not signed in)".into(),
        }
    }

    /// Logs an exec request and what became of it.
    fn log_exec(&self, command: &str, what: &str) {
        self.shared.log.line(format_args!(
            "#{} exec '{command}' by {}: {what}",
            self.number,
            self.name()
        ));
    }

    /// The answers to the enrolment prompt: class code, id, name. The round's next step.
    async fn enrol(&mut self, answers: Vec<String>) -> Auth {
        let Some(key) = self.proven.clone() else {
            return tell(unknown_key_line(&self.refused));
        };
        let fingerprint = key.fingerprint(HashAlg::Sha256);
        let mut answers = answers.into_iter();
        let (code, id, name) = (
            answers.next().unwrap_or_default(),
            answers.next().unwrap_or_default(),
            answers.next().unwrap_or_default(),
        );
        let shared = self.shared.clone();
        let ip = self.peer.ip();
        self.tried_code = true;
        let checked = tokio::task::spawn_blocking(move || shared.check_code(ip, &code)).await;
        let (log, number, peer) = (self.shared.log.clone(), self.number, self.peer);
        let refused = |why: String| {
            log.line(format_args!(
                "#{number} enrolment refused from {peer} ({fingerprint}, id '{}'): {why}",
                client(&id)
            ));
        };
        match checked {
            Ok(Ok(true)) => {}
            Ok(Ok(false)) => {
                refused("wrong class code".into());
                return tell(both(serve::WRONG_CODE, &[]));
            }
            Ok(Err(wait)) => {
                refused(wait.to_string());
                let secs = self.shared.waiting(ip).map_or(1, |d| d.as_secs().max(1));
                return tell(both(serve::ENROL_WAIT, &[("secs", &secs)]));
            }
            Err(e) => {
                refused(e.to_string());
                return tell(both(serve::CANNOT_ENROL, &[]));
            }
        }
        let shared = self.shared.clone();
        let (typed_id, typed_name) = (id.clone(), name.clone());
        let enrolled =
            tokio::task::spawn_blocking(move || shared.enrol(&typed_id, &typed_name, &key))
                .await
                .map_err(|e| e.to_string())
                .and_then(|r| r);
        match enrolled {
            Ok(student) => {
                self.shared.log.line(format_args!(
                    "#{} enrolled: {} (name '{}') from {} with {fingerprint}",
                    self.number,
                    student.id,
                    client(student.name.as_deref().unwrap_or("")),
                    self.peer
                ));
                self.enrolled = true;
                self.sign_in(student, &format!("{fingerprint}, enrolled now"), "");
                Auth::Accept
            }
            Err(why) => {
                refused(why);
                tell(both(serve::CANNOT_ENROL, &[]))
            }
        }
    }
}

impl Handler for Connection {
    type Error = russh::Error;

    async fn auth_publickey_offered(
        &mut self,
        _user: &str,
        offer: PublicKeyOffer<'_>,
    ) -> Result<Auth, Self::Error> {
        let fingerprint = offer.public_key.fingerprint(HashAlg::Sha256).to_string();
        if !taken(offer.algorithm) {
            self.shared.log.line(format_args!(
                "#{} key {fingerprint} refused: {} signatures are not taken",
                self.number, offer.algorithm
            ));
            return Ok(Auth::reject());
        }
        let (roster, open) = self.door().await;
        if roster.by_key(offer.public_key.key_data()).is_some() {
            return Ok(Auth::Accept);
        }
        if !self.refused.contains(&fingerprint) {
            self.refused.push(fingerprint);
        }
        // With enrolment open, the client is let to prove it holds the key (and refused
        // after: see the module's doc).
        Ok(if open && self.proven.is_none() {
            Auth::Accept
        } else {
            Auth::reject()
        })
    }

    async fn auth_publickey(
        &mut self,
        user: &str,
        key: VerifiedPublicKey<'_>,
    ) -> Result<Auth, Self::Error> {
        if !taken(key.algorithm) {
            return Ok(Auth::reject());
        }
        let fingerprint = key.public_key.fingerprint(HashAlg::Sha256);
        let (roster, _) = self.door().await;
        match roster.by_key(key.public_key.key_data()) {
            Some(student) => {
                let how = format!("{fingerprint} ({})", key.algorithm);
                self.sign_in(student.clone(), &how, user);
                Ok(Auth::Accept)
            }
            None => {
                if self.proven.is_none() {
                    self.proven = Some(key.public_key.clone());
                }
                Ok(Auth::reject())
            }
        }
    }

    async fn auth_keyboard_interactive<'a>(
        &'a mut self,
        _user: &str,
        _submethods: &str,
        response: Option<Response<'a>>,
    ) -> Result<Auth, Self::Error> {
        let end = Auth::Reject {
            proceed_with_methods: Some(MethodSet::from(&[MethodKind::PublicKey][..])),
            partial_success: false,
        };
        match (self.door, response) {
            (Door::Asked, Some(response)) => {
                let answers: Vec<String> = response
                    .take(3)
                    .map(|b| {
                        String::from_utf8_lossy(&b)
                            .trim()
                            .chars()
                            .take(MAX_ANSWER)
                            .collect()
                    })
                    .collect();
                self.door = Door::Told;
                return Ok(self.enrol(answers).await);
            }
            (_, Some(_)) => {
                self.door = Door::Shut;
                return Ok(end);
            }
            (_, None) => {}
        }
        self.door = Door::Told;
        let (_, open) = self.door().await;
        let Some(key) = self.proven.as_ref().filter(|_| open) else {
            self.shared.log.line(format_args!(
                "#{} sign-in refused from {}: no key on the roster (offered: {})",
                self.number,
                self.peer,
                if self.refused.is_empty() {
                    "none".to_string()
                } else {
                    self.refused.join(", ")
                }
            ));
            return Ok(tell(unknown_key_line(&self.refused)));
        };
        let fingerprint = key.fingerprint(HashAlg::Sha256).to_string();
        if let Some(wait) = self.shared.waiting(self.peer.ip()) {
            self.shared.log.line(format_args!(
                "#{} enrolment refused from {} ({fingerprint}): the address waits {} s after too many failed sign-ins",
                self.number,
                self.peer,
                wait.as_secs()
            ));
            let secs = wait.as_secs().max(1);
            return Ok(tell(both(serve::ENROL_WAIT, &[("secs", &secs)])));
        }
        self.door = Door::Asked;
        Ok(Auth::Partial {
            name: Cow::Borrowed("gimbal"),
            instructions: Cow::Owned(both(serve::ENROL_WELCOME, &[("fingerprint", &fingerprint)])),
            prompts: Cow::Owned(vec![
                (prompt(serve::CLASS_CODE), false),
                (prompt(serve::STUDENT_ID), true),
                (prompt(serve::YOUR_NAME), true),
            ]),
        })
    }

    async fn channel_open_session(
        &mut self,
        channel: Channel<RusshMsg>,
        reply: ChannelOpenHandle,
        _session: &mut Session,
    ) -> Result<(), Self::Error> {
        if self.channels.len() >= MAX_CHANNELS {
            reply.reject(ChannelOpenFailure::ResourceShortage).await;
        } else {
            self.channels.insert(channel.id(), Terminal::default());
            reply.accept().await;
        }
        Ok(())
    }

    async fn channel_open_x11(
        &mut self,
        _channel: Channel<RusshMsg>,
        _address: &str,
        _port: u32,
        reply: ChannelOpenHandle,
        _session: &mut Session,
    ) -> Result<(), Self::Error> {
        self.prohibit("X11 channel".into(), Some(reply)).await;
        Ok(())
    }

    async fn channel_open_direct_tcpip(
        &mut self,
        _channel: Channel<RusshMsg>,
        host: &str,
        port: u32,
        _from: &str,
        _from_port: u32,
        reply: ChannelOpenHandle,
        _session: &mut Session,
    ) -> Result<(), Self::Error> {
        let what = format!("port forwarding to {host}:{port}");
        self.prohibit(what, Some(reply)).await;
        Ok(())
    }

    async fn channel_open_direct_streamlocal(
        &mut self,
        _channel: Channel<RusshMsg>,
        _path: &str,
        reply: ChannelOpenHandle,
        _session: &mut Session,
    ) -> Result<(), Self::Error> {
        self.prohibit("socket forwarding".into(), Some(reply)).await;
        Ok(())
    }

    async fn tcpip_forward(
        &mut self,
        address: &str,
        port: &mut u32,
        _session: &mut Session,
    ) -> Result<bool, Self::Error> {
        let what = format!("remote port forwarding of {address}:{port}");
        self.prohibit(what, None).await;
        Ok(false)
    }

    async fn streamlocal_forward(
        &mut self,
        _path: &str,
        _session: &mut Session,
    ) -> Result<bool, Self::Error> {
        self.prohibit("remote socket forwarding".into(), None).await;
        Ok(false)
    }

    async fn agent_request(
        &mut self,
        _channel: ChannelId,
        _session: &mut Session,
    ) -> Result<bool, Self::Error> {
        Ok(false)
    }

    async fn x11_request(
        &mut self,
        channel: ChannelId,
        _single: bool,
        _protocol: &str,
        _cookie: &str,
        _screen: u32,
        session: &mut Session,
    ) -> Result<(), Self::Error> {
        session.channel_failure(channel)
    }

    async fn pty_request(
        &mut self,
        channel: ChannelId,
        term: &str,
        cols: u32,
        rows: u32,
        _pix_width: u32,
        _pix_height: u32,
        _modes: &[(Pty, u32)],
        session: &mut Session,
    ) -> Result<(), Self::Error> {
        match self.channels.get_mut(&channel) {
            Some(t) if self.running.is_none() => {
                t.term = Some(term.chars().take(terminal::MAX_TERM).collect());
                t.size = terminal::size(cols, rows);
                session.channel_success(channel)
            }
            _ => session.channel_failure(channel),
        }
    }

    async fn env_request(
        &mut self,
        channel: ChannelId,
        name: &str,
        value: &str,
        session: &mut Session,
    ) -> Result<(), Self::Error> {
        let taken = !self.tutor(channel)
            && self
                .channels
                .get_mut(&channel)
                .is_some_and(|t| t.set_env(name, value));
        if taken {
            session.channel_success(channel)
        } else {
            session.channel_failure(channel)
        }
    }

    async fn shell_request(
        &mut self,
        channel: ChannelId,
        session: &mut Session,
    ) -> Result<(), Self::Error> {
        self.start(channel, session)
    }

    async fn exec_request(
        &mut self,
        channel: ChannelId,
        data: &[u8],
        session: &mut Session,
    ) -> Result<(), Self::Error> {
        let command = String::from_utf8_lossy(data).trim().to_string();
        let shown = client(&command);
        let work: Box<dyn FnOnce(&Shared) -> String + Send> = match (&self.who, command.as_str()) {
            _ if self.tutor(channel) => {
                self.log_exec(&shown, "refused (the tutor runs on this channel)");
                return session.channel_failure(channel);
            }
            (Some(_), _) if self.limited.is_some() => {
                self.log_exec(&shown, "refused (per-student limit)");
                let line = self.limited.clone().unwrap_or_default();
                session.channel_success(channel)?;
                self.refuse(session, channel, &line, 1);
                return Ok(());
            }
            (Some(Student { id, .. }), commands::PROGRESS) => {
                let id = id.clone();
                Box::new(move |shared| commands::progress(shared, &id))
            }
            (Some(s), commands::CLASS) if s.instructor => Box::new(commands::class),
            _ => {
                self.log_exec(&shown, "refused");
                let line = format!("{}\r\n", commands::ONLY);
                let _ = session.extended_data(channel, 1, line.into_bytes());
                session.channel_failure(channel)?;
                // A refused channel is closed, so that it does not hold one of the few a
                // connection may have open.
                self.channels.remove(&channel);
                return session.close(channel);
            }
        };
        self.log_exec(&shown, "accepted");
        session.channel_success(channel)?;
        let shared = self.shared.clone();
        let text = tokio::task::spawn_blocking(move || work(&shared))
            .await
            .unwrap_or_else(|_| "gimbal: the command failed.\n".into());
        let _ = session.data(channel, text.into_bytes());
        let _ = session.exit_status_request(channel, 0);
        let _ = session.eof(channel);
        self.channels.remove(&channel);
        session.close(channel)
    }

    async fn subsystem_request(
        &mut self,
        channel: ChannelId,
        name: &str,
        session: &mut Session,
    ) -> Result<(), Self::Error> {
        self.shared.log.line(format_args!(
            "#{} subsystem '{}' refused",
            self.number,
            client(name)
        ));
        session.channel_failure(channel)?;
        self.channels.remove(&channel);
        session.close(channel)
    }

    async fn window_change_request(
        &mut self,
        channel: ChannelId,
        cols: u32,
        rows: u32,
        _pix_width: u32,
        _pix_height: u32,
        _session: &mut Session,
    ) -> Result<(), Self::Error> {
        if let Some(r) = self.running.as_ref().filter(|r| r.channel == channel)
            && r.window.set(terminal::size(cols, rows))
        {
            self.tell(Msg::Resize);
        }
        Ok(())
    }

    async fn data(
        &mut self,
        channel: ChannelId,
        data: &[u8],
        _session: &mut Session,
    ) -> Result<(), Self::Error> {
        let Some(r) = self.running.as_mut().filter(|r| r.channel == channel) else {
            return Ok(());
        };
        let taken = r.bucket.take(data.len(), Instant::now());
        if taken.passed > 0 {
            let _ = r.tell.send(Msg::Bytes(data[..taken.passed].to_vec()));
        }
        // The student is told while the burst lasts (keys that pass would clear the
        // notice), the log once a burst.
        if taken.began || (taken.flooding && taken.passed > 0) {
            let _ = r.tell.send(Msg::Dropped);
        }
        if taken.began {
            self.shared.log.line(format_args!(
                "#{} {}: input faster than {} bytes a second, the rest dropped (logged once a burst)",
                self.number,
                self.name(),
                self.shared.settings.limits.input_rate
            ));
        }
        Ok(())
    }

    async fn channel_eof(
        &mut self,
        channel: ChannelId,
        _session: &mut Session,
    ) -> Result<(), Self::Error> {
        if self.tutor(channel) {
            self.tell(Msg::Gone);
        }
        Ok(())
    }

    async fn channel_close(
        &mut self,
        channel: ChannelId,
        _session: &mut Session,
    ) -> Result<(), Self::Error> {
        if self.tutor(channel) {
            self.tell(Msg::Gone);
        }
        self.channels.remove(&channel);
        Ok(())
    }
}

impl Drop for Connection {
    /// The connection is gone (closed, dropped after unanswered keep-alives, timed out):
    /// its session is told, and a connection that never signed in counts as a failure
    /// (unless it tried a class code, counted then).
    fn drop(&mut self) {
        self.tell(Msg::Gone);
        if !self.signed_in.load(Ordering::SeqCst) {
            self.shared.ended_unsigned(self.peer.ip(), !self.tried_code);
        }
        self.shared.log.line(format_args!(
            "#{} connection end: {} from {} after {}s",
            self.number,
            self.name(),
            self.peer,
            self.began.elapsed().as_secs()
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_unknown_key_line_names_the_key_in_both_languages() {
        let line = unknown_key_line(&["SHA256:abc".into()]);
        assert!(line.contains("SHA256:abc") && line.contains("수업 명단"));
        assert_eq!(line.lines().count(), 2);
        assert!(unknown_key_line(&[]).contains("ssh-keygen"));
    }

    #[test]
    fn rsa_with_sha1_is_not_taken() {
        use russh::keys::ssh_key::HashAlg as H;
        assert!(!taken(&Algorithm::Rsa { hash: None }));
        assert!(taken(&Algorithm::Rsa {
            hash: Some(H::Sha256)
        }));
        assert!(taken(&Algorithm::Rsa {
            hash: Some(H::Sha512)
        }));
        assert!(taken(&Algorithm::Ed25519));
        assert!(!taken(&Algorithm::Dsa));
    }
}
