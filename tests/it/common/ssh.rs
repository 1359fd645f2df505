//! What the lab server's tests share: the students' keys and roster, an SSH client
//! (russh's) that trusts the server, and a terminal session over a channel whose screen
//! is read through a vt100 emulator. The waits are bounds against a hang, not speeds.

#![allow(dead_code)]

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use russh::client;
use russh::keys::ssh_key::private::Ed25519Keypair;
use russh::keys::{PrivateKey, PrivateKeyWithHashAlg, PublicKeyOrCertificate};
use russh::{ChannelMsg, ChannelWriteHalf};
use tokio::net::TcpStream;

/// Long enough for a loaded machine.
pub const PATIENCE: Duration = Duration::from_secs(20);

/// Page Down: the tutor's next-step key while typing an answer.
pub const PAGE_DOWN: &[u8] = b"\x1b[6~";

/// The lesson the tests use (a frozen copy, so that shipped lessons can change).
pub fn lesson() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/rotation-z.toml")
}

/// Waits (at most [`PATIENCE`]) until the server's `log` has `text` `times` times:
/// whether it did.
pub fn wait_log(log: &Mutex<String>, text: &str, times: usize) -> bool {
    let began = Instant::now();
    while began.elapsed() < PATIENCE {
        if log.lock().unwrap().matches(text).count() >= times {
            return true;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    false
}

/// The port in the server's line "listening on 127.0.0.1:PORT: …".
pub fn listening_port(log: &str) -> Option<u16> {
    let rest = log.split("listening on 127.0.0.1:").nth(1)?;
    rest.split(':').next()?.parse().ok()
}

pub fn nonzero(n: u16) -> std::num::NonZeroU16 {
    std::num::NonZeroU16::new(n).expect("a size is not 0")
}

/// The ed25519 key made from `seed`.
pub fn key(seed: u8) -> PrivateKey {
    PrivateKey::from(Ed25519Keypair::from_seed(&[seed; 32]))
}

/// The roster of `students` (id, key seed): kim has a name on it (it goes into the
/// progress file); the others not.
pub fn roster(students: &[(&str, u8)]) -> String {
    let mut roster = String::from("# the class\n");
    for (id, seed) in students {
        let line = key(*seed).public_key().to_openssh().unwrap();
        let name = if *id == "kim" {
            "name = \"김민수\"\n"
        } else {
            ""
        };
        roster.push_str(&format!(
            "[[student]]\nid = \"{id}\"\n{name}keys = [\"{line}\"]\n\n"
        ));
    }
    roster
}

/// The test's SSH client: it trusts the server's key (the tests check the fingerprint
/// in the log instead).
pub struct Client;

impl client::Handler for Client {
    type Error = russh::Error;

    async fn check_server_key(&mut self, _: &PublicKeyOrCertificate) -> Result<bool, Self::Error> {
        Ok(true)
    }
}

/// A connection to `addr` (over `stream` when given), signed in as `user` with the key
/// of `seed`: the handle and whether the sign-in succeeded.
pub async fn connect_over(
    stream: TcpStream,
    user: &str,
    seed: u8,
) -> Result<(client::Handle<Client>, bool), russh::Error> {
    let config = Arc::new(client::Config::default());
    let mut handle = client::connect_stream(config, stream, Client).await?;
    let key = PrivateKeyWithHashAlg::new(Arc::new(key(seed)), None);
    let ok = handle.authenticate_publickey(user, key).await?.success();
    Ok((handle, ok))
}

pub async fn connect(addr: SocketAddr, user: &str, seed: u8) -> (client::Handle<Client>, bool) {
    let stream = TcpStream::connect(addr)
        .await
        .expect("the server takes connections");
    connect_over(stream, user, seed)
        .await
        .expect("an SSH connection")
}

/// What a terminal session received: the screen, and whether and how it ended.
pub struct Seen {
    screen: vt100::Parser,
    bytes: Vec<u8>,
    exit: Option<u32>,
    closed: bool,
}

/// A terminal session over a channel.
pub struct Tty {
    write: ChannelWriteHalf<client::Msg>,
    seen: Arc<Mutex<Seen>>,
}

impl Tty {
    /// A pty of `size` with `TERM=term` and the shell request: the tutor.
    pub async fn open(handle: &client::Handle<Client>, size: (u16, u16), term: &str) -> Tty {
        let channel = handle
            .channel_open_session()
            .await
            .expect("a session channel");
        channel
            .request_pty(false, term, size.0.into(), size.1.into(), 0, 0, &[])
            .await
            .unwrap();
        channel.request_shell(false).await.unwrap();
        let (mut read, write) = channel.split();
        let seen = Arc::new(Mutex::new(Seen {
            screen: vt100::Parser::new(nonzero(size.1), nonzero(size.0), 0),
            bytes: Vec::new(),
            exit: None,
            closed: false,
        }));
        let sink = seen.clone();
        tokio::spawn(async move {
            while let Some(msg) = read.wait().await {
                let mut seen = sink.lock().unwrap();
                match msg {
                    ChannelMsg::Data { data } => {
                        seen.screen.process(&data);
                        seen.bytes.extend_from_slice(&data);
                    }
                    ChannelMsg::ExitStatus { exit_status } => seen.exit = Some(exit_status),
                    ChannelMsg::Close => break,
                    _ => {}
                }
            }
            sink.lock().unwrap().closed = true;
        });
        Tty { write, seen }
    }

    pub async fn send(&self, bytes: &[u8]) {
        self.write.data_bytes(bytes.to_vec()).await.unwrap();
    }

    /// The screen's text.
    pub fn screen(&self) -> String {
        self.seen.lock().unwrap().screen.screen().contents()
    }

    /// Everything received, as text (what was written after the alternate screen too).
    pub fn text(&self) -> String {
        String::from_utf8_lossy(&self.seen.lock().unwrap().bytes).into_owned()
    }

    /// Waits until `check` holds of the screen.
    pub async fn wait(&self, check: impl Fn(&str) -> bool) -> bool {
        let began = Instant::now();
        while began.elapsed() < PATIENCE {
            if check(&self.screen()) {
                return true;
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        false
    }

    pub async fn wait_for(&self, text: &str) -> bool {
        self.wait(|s| s.contains(text)).await
    }

    /// Waits until everything received has `text`.
    pub async fn wait_text(&self, text: &str) -> bool {
        let began = Instant::now();
        while began.elapsed() < PATIENCE {
            if self.text().contains(text) {
                return true;
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        false
    }

    /// Waits until the server closed the channel; its exit status.
    pub async fn wait_closed(&self) -> Option<Option<u32>> {
        let began = Instant::now();
        while began.elapsed() < PATIENCE {
            let ended = {
                let seen = self.seen.lock().unwrap();
                seen.closed.then_some(seen.exit)
            };
            if ended.is_some() {
                return ended;
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        None
    }

    /// How many bytes were received so far.
    pub fn received(&self) -> usize {
        self.seen.lock().unwrap().bytes.len()
    }

    /// A window-change request alone (the emulator keeps its size).
    pub async fn window_change(&self, size: (u16, u16)) {
        self.write
            .window_change(size.0.into(), size.1.into(), 0, 0)
            .await
            .unwrap();
    }

    pub async fn resize(&self, size: (u16, u16)) {
        self.seen
            .lock()
            .unwrap()
            .screen
            .set_size(nonzero(size.1), nonzero(size.0));
        self.write
            .window_change(size.0.into(), size.1.into(), 0, 0)
            .await
            .unwrap();
    }
}

/// Opens the lesson, goes to its last step (an angle in radians) and answers it right.
pub async fn answer_the_angle(tty: &Tty) {
    assert!(tty.wait_for("Lesson map").await, "{}", tty.screen());
    tty.send(b"\r").await;
    assert!(tty.wait_for("Step 1/5").await, "{}", tty.screen());
    for _ in 0..4 {
        tty.send(PAGE_DOWN).await;
    }
    assert!(tty.wait_for("Step 5/5").await, "{}", tty.screen());
    assert!(tty.wait_for("What is θ, in radians?").await);
    tty.send(b"pi/6").await;
    assert!(tty.wait_for("pi/6").await, "{}", tty.screen());
    tty.send(b"\r").await;
    assert!(tty.wait_for("(PgDn: next step)").await, "{}", tty.screen());
}
