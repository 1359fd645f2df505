//! One SSH connection: sign-in by public key only (the identity comes from the key, never
//! from the user name), then one session channel whose pty request and shell request
//! start the tutor. Everything else a client may ask for is refused: exec (except the
//! read-only `progress`, and `class` for instructors), subsystems (sftp), X11, agent and port forwarding, a
//! second tutor on the connection (and more than a few channels at once).
//!
//! A key the roster does not know is refused (with enrolment on, it is let in to enrol).
//! So that the student learns why, the refusal is followed by a keyboard-interactive
//! round with no questions, whose text `ssh` prints: one line saying the key is unknown.

use std::borrow::Cow;
use std::collections::HashMap;
use std::net::SocketAddr;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Sender};
use std::time::Instant;

use russh::keys::{HashAlg, PublicKey};
use russh::server::{
    Auth, ChannelOpenHandle, Handler, Msg as RusshMsg, PublicKeyOffer, Session, VerifiedPublicKey,
};
use russh::{Channel, ChannelId, ChannelOpenFailure, MethodKind, MethodSet, Pty};

use super::commands;
use super::rate::Bucket;
use super::roster::Student;
use super::seat::{self, Msg, Out, Start, Who};
use super::shared::Shared;
use super::terminal::{self, Terminal};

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
}

/// One connection's state.
pub struct Connection {
    shared: Arc<Shared>,
    number: u64,
    peer: SocketAddr,
    began: Instant,
    /// Set once signed in (the listener's sign-in timeout reads it).
    signed_in: Arc<AtomicBool>,
    who: Option<Who>,
    /// The fingerprints of the keys refused, for the log and the student's message.
    refused: Vec<String>,
    /// The open session channels, each with the terminal it asked for.
    channels: HashMap<ChannelId, Terminal>,
    running: Option<Running>,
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
            refused: Vec::new(),
            channels: HashMap::new(),
            running: None,
        }
    }

    /// Who `key` is: a roster student, an enrolment (when enrolment is on), or nobody.
    async fn identify(&self, key: &PublicKey) -> Option<Who> {
        let shared = self.shared.clone();
        let roster = tokio::task::spawn_blocking(move || shared.roster())
            .await
            .ok()?;
        match roster.by_key(key.key_data()) {
            Some(student) => Some(Who::Student(student.clone())),
            None if self.shared.settings.enrol.is_some() => Some(Who::Enrol(key.clone())),
            None => None,
        }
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
        self.running = Some(Running {
            channel,
            tell,
            bucket: Bucket::new(self.shared.settings.limits.input_rate, Instant::now()),
        });
        let start = Start {
            number: self.number,
            who,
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
            Some(Who::Student(s)) => s.id.clone(),
            Some(Who::Enrol(_)) => "(enrolling)".into(),
            None => "(not signed in)".into(),
        }
    }
}

/// The line a student whose keys are all unknown reads.
fn unknown_key_line(refused: &[String]) -> String {
    let which = match refused.first() {
        Some(f) => format!(" (the first was {f})"),
        None => String::new(),
    };
    format!(
        "gimbal: none of your SSH keys is on this class's roster{which}. Send your \
         instructor your public key (the .pub file, e.g. ~/.ssh/id_ed25519.pub) to be added."
    )
}

impl Handler for Connection {
    type Error = russh::Error;

    async fn auth_publickey_offered(
        &mut self,
        _user: &str,
        offer: PublicKeyOffer<'_>,
    ) -> Result<Auth, Self::Error> {
        if self.identify(offer.public_key).await.is_some() {
            return Ok(Auth::Accept);
        }
        let fingerprint = offer.public_key.fingerprint(HashAlg::Sha256).to_string();
        if !self.refused.contains(&fingerprint) {
            self.refused.push(fingerprint);
        }
        Ok(Auth::reject())
    }

    async fn auth_publickey(
        &mut self,
        user: &str,
        key: VerifiedPublicKey<'_>,
    ) -> Result<Auth, Self::Error> {
        let fingerprint = key.public_key.fingerprint(HashAlg::Sha256);
        let Some(who) = self.identify(key.public_key).await else {
            return Ok(Auth::reject());
        };
        self.who = Some(who);
        self.signed_in.store(true, Ordering::SeqCst);
        self.shared.succeeded(self.peer.ip());
        self.shared.log.line(format_args!(
            "#{} signed in: {} from {} with {fingerprint} (ssh user '{user}')",
            self.number,
            self.name(),
            self.peer
        ));
        Ok(Auth::Accept)
    }

    async fn auth_keyboard_interactive<'a>(
        &'a mut self,
        _user: &str,
        _submethods: &str,
        response: Option<russh::server::Response<'a>>,
    ) -> Result<Auth, Self::Error> {
        if response.is_some() {
            return Ok(Auth::Reject {
                proceed_with_methods: Some(MethodSet::from(&[MethodKind::PublicKey][..])),
                partial_success: false,
            });
        }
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
        Ok(Auth::Partial {
            name: Cow::Borrowed(""),
            instructions: Cow::Owned(unknown_key_line(&self.refused)),
            prompts: Cow::Borrowed(&[]),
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
                t.term = Some(term.chars().take(64).collect());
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
        self.shared.log.line(format_args!(
            "#{} exec '{}' by {}",
            self.number,
            command.chars().take(80).collect::<String>(),
            self.name()
        ));
        let work: Box<dyn FnOnce(&Shared) -> String + Send> = match (&self.who, command.as_str()) {
            _ if self.tutor(channel) => return session.channel_failure(channel),
            (Some(Who::Student(Student { id, .. })), commands::PROGRESS) => {
                let id = id.clone();
                Box::new(move |shared| commands::progress(shared, &id))
            }
            (Some(Who::Student(s)), commands::CLASS) if s.instructor => Box::new(commands::class),
            (Some(Who::Enrol(_)), commands::PROGRESS) => {
                session.channel_success(channel)?;
                self.refuse(session, channel, commands::NOT_ENROLLED, 1);
                return Ok(());
            }
            _ => {
                let line = format!("{}\r\n", commands::ONLY);
                let _ = session.extended_data(channel, 1, line.into_bytes());
                session.channel_failure(channel)?;
                // A refused channel is closed, so that it does not hold one of the few a
                // connection may have open.
                self.channels.remove(&channel);
                return session.close(channel);
            }
        };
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
            name.chars().take(40).collect::<String>()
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
        if self.tutor(channel) {
            let size = terminal::size(cols, rows);
            self.tell(Msg::Resize(size.0, size.1));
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
    /// its session is told, and a connection that never signed in counts as a failure.
    fn drop(&mut self) {
        self.tell(Msg::Gone);
        let signed_in = self.signed_in.load(Ordering::SeqCst);
        if !signed_in {
            self.shared.failed(self.peer.ip());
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
    use super::unknown_key_line;

    #[test]
    fn the_unknown_key_line_is_one_line_naming_the_key() {
        let line = unknown_key_line(&["SHA256:abc".into()]);
        assert!(line.contains("SHA256:abc") && !line.contains('\n'));
        assert!(!unknown_key_line(&[]).contains("first"));
    }
}
