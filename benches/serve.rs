//! `gimbal serve` under a class: N SSH clients on loopback at 80x24, each typing a key
//! every 200 ms for 10 s (j and k on the lesson map, which moves the selection and redraws);
//! 10 of them have the free explorer playing instead (restarted whenever it stops). The
//! typing begins once every client has signed in and has its first screen (sign-ins cost
//! the server most), and a key a client could not send on time is skipped, not made up
//! in a burst. It reports the keystroke-to-screen latency of the typing clients (from a
//! key sent to the first screen bytes back), p50, p99 and the largest, and when the keys
//! over 30 ms were typed (in which 100 ms windows: many in one window is a stall of the
//! whole server or machine, not of one session), beside the windows in which the
//! explorers were played again (a burst of redraws) and how long the server's threads,
//! and its async threads among them, waited for a CPU while the clients typed (from each
//! thread's `/proc/PID/task/TID/schedstat`); the server's largest resident set size; and
//! the CPU the server's process used over 10 s once every session is idle (the explorers
//! back on the map, keep-alives every 60 s).
//!
//! Run: `cargo bench --bench serve` (N = 50, 100, 200), or `cargo bench --bench serve -- 20`.
//! The server is the bench profile's `gimbal`; the clients run in this process, on the
//! same machine, so they take CPU from the server as a real class's would not.

use std::io::{BufRead, BufReader};
use std::net::SocketAddr;
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use russh::ChannelMsg;
use russh::client;
use russh::keys::ssh_key::private::Ed25519Keypair;
use russh::keys::{PrivateKey, PrivateKeyWithHashAlg, PublicKeyOrCertificate};

/// How many clients have the explorer playing.
const EXPLORERS: usize = 10;
/// A key every this long.
const KEY_EVERY: Duration = Duration::from_millis(200);
/// How long the clients type, and how long the idle server is watched.
const PHASE: Duration = Duration::from_secs(10);
/// From the end of the typing to the idle measurement.
const SETTLE: Duration = Duration::from_secs(2);
/// A key slower than this is reported with when it was typed.
const SLOW: Duration = Duration::from_millis(30);

/// The key of client `i` (1-based, distinct for every i < 65536).
fn key(i: usize) -> PrivateKey {
    let mut seed = [7u8; 32];
    seed[..8].copy_from_slice(&(i as u64).to_le_bytes());
    PrivateKey::from(Ed25519Keypair::from_seed(&seed))
}

struct Client;

impl client::Handler for Client {
    type Error = russh::Error;

    async fn check_server_key(&mut self, _: &PublicKeyOrCertificate) -> Result<bool, Self::Error> {
        Ok(true)
    }
}

/// The server of one run: its process and its data directory.
struct Server {
    child: Child,
    port: u16,
    _dir: tempfile::TempDir,
}

impl Server {
    fn start(n: usize) -> Server {
        let dir = tempfile::tempdir().unwrap();
        let data = dir.path().join("lab");
        std::fs::create_dir_all(&data).unwrap();
        {
            use std::os::unix::fs::PermissionsExt;
            // The server refuses a data directory others may read.
            std::fs::set_permissions(&data, std::fs::Permissions::from_mode(0o700)).unwrap();
        }
        let mut roster = String::new();
        for i in 1..=n {
            let line = key(i).public_key().to_openssh().unwrap();
            roster.push_str(&format!(
                "[[student]]\nid = \"s{i}\"\nkeys = [\"{line}\"]\n"
            ));
        }
        std::fs::write(data.join("students.toml"), roster).unwrap();
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .unwrap()
            .local_addr()
            .unwrap()
            .port();
        let mut child = Command::new(env!("CARGO_BIN_EXE_gimbal"))
            .arg("serve")
            .args(["--listen", &format!("127.0.0.1:{port}")])
            .arg("--data")
            .arg(&data)
            .args(["--keepalive", "60", "--max-sessions", "10000"])
            .args(["--max-connections-per-minute", "100000"])
            .args(["--max-pending-per-address", "100000"])
            .stderr(Stdio::piped())
            .stdout(Stdio::null())
            .spawn()
            .expect("gimbal serve");
        let stderr = BufReader::new(child.stderr.take().unwrap());
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            for line in stderr.lines().map_while(Result::ok) {
                if line.contains("listening on") {
                    let _ = tx.send(());
                }
            }
        });
        rx.recv_timeout(Duration::from_secs(30))
            .expect("the server listens");
        Server {
            child,
            port,
            _dir: dir,
        }
    }

    /// Resident set size, in KiB.
    fn rss_kb(&self) -> u64 {
        let status = std::fs::read_to_string(format!("/proc/{}/status", self.child.id()))
            .unwrap_or_default();
        status
            .lines()
            .find_map(|l| l.strip_prefix("VmRSS:"))
            .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
            .unwrap_or(0)
    }

    /// How long the server's threads have waited for a CPU so far (runnable, not
    /// running: the second field of each thread's `schedstat`): all its threads, and
    /// its async threads (which carry every session's network traffic).
    fn waited_for_cpu(&self) -> (Duration, Duration) {
        let tasks = std::fs::read_dir(format!("/proc/{}/task", self.child.id()));
        let (mut all, mut runtime) = (0u64, 0u64);
        for task in tasks.into_iter().flatten().flatten() {
            let read = |f: &str| std::fs::read_to_string(task.path().join(f)).unwrap_or_default();
            let waited = read("schedstat")
                .split_whitespace()
                .nth(1)
                .and_then(|w| w.parse::<u64>().ok())
                .unwrap_or(0);
            all += waited;
            // tokio names its threads "tokio-rt-worker" (older versions "tokio-runtime-worker").
            if read("comm").starts_with("tokio-r") {
                runtime += waited;
            }
        }
        (Duration::from_nanos(all), Duration::from_nanos(runtime))
    }

    /// User plus system CPU time so far, in clock ticks.
    fn cpu_ticks(&self) -> u64 {
        let stat =
            std::fs::read_to_string(format!("/proc/{}/stat", self.child.id())).unwrap_or_default();
        // The fields after the command name (which is in parentheses): utime is the 12th.
        let after = stat.rsplit_once(')').map_or("", |(_, rest)| rest);
        let fields: Vec<&str> = after.split_whitespace().collect();
        let get = |i: usize| {
            fields
                .get(i)
                .and_then(|f| f.parse::<u64>().ok())
                .unwrap_or(0)
        };
        get(11) + get(12)
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// What one client measured.
#[derive(Default)]
struct Measured {
    /// Each measured key: when it was sent (since the typing began) and its latency.
    latencies: Vec<(Duration, Duration)>,
    /// Keys sent by the typing clients.
    sent: usize,
    /// When the explorers were played again (since the typing began).
    replays: Vec<Duration>,
    /// Screen updates the explorer clients received while typing (about 30 a second each
    /// while playing).
    frames: usize,
}

/// When the typing begins, for every client: once all are connected and drawn.
type Begin = tokio::sync::watch::Receiver<Option<Instant>>;

/// One client: connect, open the tutor, say it is `ready`; when the typing begins, type
/// (or play the explorer) for `PHASE`, then go idle (an explorer goes back to the map)
/// until `PHASE` after the settling time.
async fn client(
    addr: SocketAddr,
    i: usize,
    explorer: bool,
    ready: Arc<AtomicUsize>,
    mut begin: Begin,
    out: Arc<Mutex<Measured>>,
) {
    let config = Arc::new(client::Config::default());
    let mut handle = client::connect(config, addr, Client)
        .await
        .expect("connect");
    let key = PrivateKeyWithHashAlg::new(Arc::new(key(i)), None);
    assert!(
        handle
            .authenticate_publickey("s", key)
            .await
            .unwrap()
            .success()
    );
    let mut channel = handle.channel_open_session().await.unwrap();
    channel
        .request_pty(false, "xterm-256color", 80, 24, 0, 0, &[])
        .await
        .unwrap();
    channel.request_shell(false).await.unwrap();
    // The first screen.
    while let Some(msg) = channel.wait().await {
        if matches!(msg, ChannelMsg::Data { .. }) {
            break;
        }
    }
    ready.fetch_add(1, Ordering::SeqCst);
    let start = match begin.wait_for(Option::is_some).await {
        Ok(start) => start.unwrap_or_else(Instant::now),
        Err(_) => return,
    };
    let stop = start + PHASE;
    let end = stop + SETTLE + PHASE + Duration::from_secs(1);
    tokio::time::sleep_until(start.into()).await;
    if explorer {
        channel.data_bytes(&b"x "[..]).await.unwrap();
    }
    // Each client's keys fall at its own phase within the 200 ms.
    let phase = KEY_EVERY.mul_f64((i % 20) as f64 / 20.0);
    let mut ticks = tokio::time::interval_at((start + phase).into(), KEY_EVERY);
    // A tick missed (the client's own threads were busy) is skipped, not made up in a
    // burst of keys.
    ticks.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let mut keys = 0;
    let mut replays = Vec::new();
    let mut sent: Option<Instant> = None;
    let mut last_data = Instant::now();
    let mut down = true;
    let mut latencies = Vec::new();
    let mut frames = 0;
    loop {
        tokio::select! {
            _ = ticks.tick() => {
                let now = Instant::now();
                if now >= stop {
                    break;
                }
                if explorer {
                    // Played to its end, it pauses: play again.
                    if now - last_data > Duration::from_millis(300) {
                        replays.push(now - start);
                        channel.data_bytes(&b" "[..]).await.unwrap();
                    }
                } else {
                    let k: &[u8] = if down { b"j" } else { b"k" };
                    down = !down;
                    sent = Some(now);
                    keys += 1;
                    channel.data_bytes(k).await.unwrap();
                }
            }
            msg = channel.wait() => match msg {
                Some(ChannelMsg::Data { .. }) => {
                    last_data = Instant::now();
                    frames += usize::from(explorer);
                    if let Some(t0) = sent.take() {
                        latencies.push((t0 - start, t0.elapsed()));
                    }
                }
                Some(_) => {}
                None => break,
            },
        }
    }
    if explorer {
        channel.data_bytes(&b"q"[..]).await.unwrap();
    }
    // Idle: read whatever comes (the explorer's last frames, the map) until the end.
    let _ = tokio::time::timeout_at(end.into(), async {
        while channel.wait().await.is_some() {}
    })
    .await;
    {
        let mut out = out.lock().unwrap();
        out.latencies.extend(latencies);
        out.sent += keys;
        out.replays.extend(replays);
        out.frames += frames;
    }
    let _ = handle
        .disconnect(russh::Disconnect::ByApplication, "", "en")
        .await;
}

fn percentile(sorted: &[Duration], p: f64) -> Duration {
    if sorted.is_empty() {
        return Duration::ZERO;
    }
    let i = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[i]
}

/// The slow keys (over [`SLOW`]) of `measured` (when sent, latency): how many, and in
/// how many of the typing's 100 ms windows they fall (a stall of the whole server puts
/// many in one window; a session's own wait spreads them).
fn slow_keys(measured: &[(Duration, Duration)]) -> (usize, usize, Vec<u128>) {
    let slow: Vec<&(Duration, Duration)> = measured.iter().filter(|(_, l)| *l > SLOW).collect();
    let mut windows: Vec<u128> = slow.iter().map(|(at, _)| at.as_millis() / 100).collect();
    windows.sort_unstable();
    windows.dedup();
    (slow.len(), windows.len(), windows)
}

fn run(n: usize) {
    let server = Server::start(n);
    let addr = SocketAddr::from(([127, 0, 0, 1], server.port));
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap();
    let out = Arc::new(Mutex::new(Measured::default()));
    let ready = Arc::new(AtomicUsize::new(0));
    let (begin_tx, begin) = tokio::sync::watch::channel(None);
    let mut rss_max = 0;
    let (idle_before, idle_after, queued) = runtime.block_on(async {
        let mut tasks = Vec::new();
        for i in 1..=n {
            let explorer = i <= EXPLORERS;
            tasks.push(tokio::spawn(client(
                addr,
                i,
                explorer,
                ready.clone(),
                begin.clone(),
                out.clone(),
            )));
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
        // The typing begins once every client is connected and has its first screen, so
        // that no sign-in (the costly part of a connection) falls within it.
        let waited = Instant::now();
        while ready.load(Ordering::SeqCst) < n {
            assert!(
                waited.elapsed() < Duration::from_secs(300),
                "{} of {n} clients connected",
                ready.load(Ordering::SeqCst)
            );
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        let start = Instant::now() + Duration::from_secs(1);
        let stop = start + PHASE;
        begin_tx.send(Some(start)).unwrap();
        tokio::time::sleep_until(start.into()).await;
        let queued_before = server.waited_for_cpu();
        while Instant::now() < stop {
            rss_max = rss_max.max(server.rss_kb());
            tokio::time::sleep(Duration::from_millis(250)).await;
        }
        let queued_after = server.waited_for_cpu();
        let queued = (
            queued_after.0.saturating_sub(queued_before.0),
            queued_after.1.saturating_sub(queued_before.1),
        );
        tokio::time::sleep_until((stop + SETTLE).into()).await;
        let before = server.cpu_ticks();
        tokio::time::sleep(PHASE).await;
        let after = server.cpu_ticks();
        rss_max = rss_max.max(server.rss_kb());
        for t in tasks {
            let _ = t.await;
        }
        (before, after, queued)
    });
    let (measured, sent, frames, mut replays) = {
        let mut out = out.lock().unwrap();
        let replays = std::mem::take(&mut out.replays);
        (
            std::mem::take(&mut out.latencies),
            out.sent,
            out.frames,
            replays,
        )
    };
    replays.sort();
    let mut replay_windows: Vec<u128> = replays.iter().map(|t| t.as_millis() / 100).collect();
    replay_windows.dedup();
    let mut latencies: Vec<Duration> = measured.iter().map(|(_, l)| *l).collect();
    latencies.sort();
    let (slow, windows, which) = slow_keys(&measured);
    println!(
        "N = {n:3}: keystroke to screen p50 {:6.2} ms, p99 {:6.2} ms, max {:6.2} ms ({} of {sent} \
         keys measured; explorers drew {:.0} frames/s each); server RSS {:.0} MB at most; \
         server CPU over {} idle seconds: {} ticks",
        percentile(&latencies, 0.5).as_secs_f64() * 1e3,
        percentile(&latencies, 0.99).as_secs_f64() * 1e3,
        latencies.last().copied().unwrap_or_default().as_secs_f64() * 1e3,
        latencies.len(),
        frames as f64 / (EXPLORERS.min(n) as f64 * PHASE.as_secs_f64()),
        rss_max as f64 / 1024.0,
        PHASE.as_secs(),
        idle_after - idle_before
    );
    println!(
        "        keys over {} ms: {slow}, in {windows} of the typing's 100 ms windows {which:?}; \
         while the clients typed, the server's threads waited {:.0} ms for a CPU in all, \
         its async threads {:.0} ms; the explorers were played again in windows \
         {replay_windows:?}",
        SLOW.as_millis(),
        queued.0.as_secs_f64() * 1e3,
        queued.1.as_secs_f64() * 1e3
    );
}

fn main() {
    let asked: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let ns = if asked.is_empty() {
        vec![50, 100, 200]
    } else {
        asked
    };
    for n in ns {
        run(n);
    }
}
