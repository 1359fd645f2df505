//! `gimbal serve` over real SSH: the binary started on 127.0.0.1 (a free port, a
//! temporary data directory), driven by russh's client (and by OpenSSH's `ssh -tt` when
//! it is installed). The screen a client sees is read through a vt100 emulator (see
//! `ssh`). The waits are bounds against a hang, not speeds.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::SocketAddr;
use std::path::PathBuf;
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use russh::ChannelMsg;
use russh::client::KeyboardInteractiveAuthResponse;
use russh::keys::ssh_key::LineEnding;
use rustix::process::{Pid, Signal, kill_process};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpListener, TcpStream};

use crate::common::ssh::*;

/// A running `gimbal serve`, its data directory and its log.
struct Lab {
    dir: tempfile::TempDir,
    port: u16,
    child: Child,
    log: Arc<Mutex<String>>,
}

/// Sets `path`'s mode.
fn chmod(path: &std::path::Path, mode: u32) {
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(mode)).unwrap();
}

impl Lab {
    /// A server whose roster has `students` (id, key seed), with `extra` options.
    fn start(students: &[(&str, u8)], extra: &[&str]) -> Lab {
        let mut lab = Lab::spawn(&roster(students), extra);
        lab.listen();
        lab
    }

    /// A server with enrolment on (the class code made by the server in `code`).
    fn enrolling(students: &[(&str, u8)], extra: &[&str]) -> Lab {
        let mut args = vec!["--enrol-file", "@code"];
        args.extend_from_slice(extra);
        Lab::start(students, &args)
    }

    /// The class code the server made.
    fn code(&self) -> String {
        std::fs::read_to_string(self.dir.path().join("code"))
            .unwrap()
            .trim()
            .to_string()
    }

    /// A server started with `roster` as its roster file (an `@NAME` option is a path
    /// in the test's directory), not waited for: it listens on a port the system
    /// chooses, which its log tells (the port is 0 until [`Lab::listen`] reads it).
    fn spawn(roster: &str, extra: &[&str]) -> Lab {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let data = dir.path().join("lab");
        std::fs::create_dir_all(&data).unwrap();
        chmod(&data, 0o700);
        std::fs::write(data.join("students.toml"), roster).unwrap();
        let extra: Vec<String> = extra
            .iter()
            .map(|a| match a.strip_prefix('@') {
                Some(name) => dir.path().join(name).display().to_string(),
                None => a.to_string(),
            })
            .collect();
        let mut child = Command::new(env!("CARGO_BIN_EXE_gimbal"))
            .arg("serve")
            .args(["--listen", "127.0.0.1:0"])
            .arg("--data")
            .arg(&data)
            .arg("--lessons")
            .arg(lesson())
            .args(extra)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("gimbal serve starts");
        let log = Arc::new(Mutex::new(String::new()));
        let stderr = child.stderr.take().unwrap();
        let sink = log.clone();
        std::thread::spawn(move || {
            for line in BufReader::new(stderr).lines().map_while(Result::ok) {
                let mut log = sink.lock().unwrap();
                log.push_str(&line);
                log.push('\n');
            }
        });
        Lab {
            dir,
            port: 0,
            child,
            log,
        }
    }

    /// Waits until the server listens, and takes its port from its log.
    fn listen(&mut self) {
        assert!(self.wait_log("listening on", 1), "{}", self.log());
        self.port = listening_port(&self.log()).expect("the port in the log");
    }

    fn data(&self) -> PathBuf {
        self.dir.path().join("lab")
    }

    fn addr(&self) -> SocketAddr {
        assert_ne!(self.port, 0, "the server's port is known once it listens");
        SocketAddr::from(([127, 0, 0, 1], self.port))
    }

    fn log(&self) -> String {
        self.log.lock().unwrap().clone()
    }

    /// Waits until the log has `text` `times` times.
    fn wait_log(&self, text: &str, times: usize) -> bool {
        wait_log(&self.log, text, times)
    }

    /// The progress file of student `id`, if there is one.
    fn progress(&self, id: &str) -> Option<String> {
        std::fs::read_to_string(self.data().join("progress").join(format!("{id}.toml"))).ok()
    }

    fn signal(&self, signal: Signal) {
        kill_process(Pid::from_child(&self.child), signal).expect("the server is signalled");
    }

    fn wait_exit(&mut self) -> Option<ExitStatus> {
        let began = Instant::now();
        while began.elapsed() < PATIENCE {
            if let Some(status) = self.child.try_wait().unwrap() {
                return Some(status);
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        None
    }
}

impl Drop for Lab {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// A TCP relay between a client and the server that the test can freeze (it stops
/// passing bytes either way, as a network that is gone) or cut (both sockets closed, as
/// when the client's process is killed).
struct Relay {
    frozen: Arc<AtomicBool>,
    cut: Arc<AtomicBool>,
}

impl Relay {
    /// A relay to `server`; the stream the client uses.
    async fn start(server: SocketAddr) -> (Relay, TcpStream) {
        let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
        let addr = listener.local_addr().unwrap();
        let client = TcpStream::connect(addr).await.unwrap();
        let (near, _) = listener.accept().await.unwrap();
        let far = TcpStream::connect(server).await.unwrap();
        let relay = Relay {
            frozen: Arc::new(AtomicBool::new(false)),
            cut: Arc::new(AtomicBool::new(false)),
        };
        let (a_read, a_write) = near.into_split();
        let (b_read, b_write) = far.into_split();
        for (from, to) in [(a_read, b_write), (b_read, a_write)] {
            let (frozen, cut) = (relay.frozen.clone(), relay.cut.clone());
            tokio::spawn(async move {
                let (mut from, mut to) = (from, to);
                let mut buf = [0u8; 16384];
                loop {
                    if cut.load(Ordering::SeqCst) {
                        return;
                    }
                    if frozen.load(Ordering::SeqCst) {
                        tokio::time::sleep(Duration::from_millis(20)).await;
                        continue;
                    }
                    let read =
                        tokio::time::timeout(Duration::from_millis(50), from.read(&mut buf)).await;
                    match read {
                        Err(_) => continue,
                        Ok(Ok(0) | Err(_)) => return,
                        Ok(Ok(n)) => {
                            if frozen.load(Ordering::SeqCst)
                                || to.write_all(&buf[..n]).await.is_err()
                            {
                                return;
                            }
                        }
                    }
                }
            });
        }
        (relay, client)
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_unknown_key_is_refused_with_a_line_saying_why() {
    let lab = Lab::start(&[("kim", 1)], &[]);
    let (mut handle, ok) = connect(lab.addr(), "kim", 9).await;
    assert!(
        !ok,
        "a key not on the roster does not sign in, whatever the user name"
    );
    match handle
        .authenticate_keyboard_interactive_start("kim", None)
        .await
        .unwrap()
    {
        KeyboardInteractiveAuthResponse::InfoRequest {
            instructions,
            prompts,
            ..
        } => {
            assert!(prompts.is_empty(), "nothing is asked");
            assert!(
                instructions.contains("none of your SSH keys is on this class's roster"),
                "{instructions}"
            );
            assert_eq!(
                instructions.lines().count(),
                2,
                "English, then Korean: {instructions}"
            );
        }
        other => panic!("{other:?}"),
    }
    assert!(lab.wait_log("sign-in refused", 1), "{}", lab.log());
    assert!(
        lab.log().contains("host key SHA256:"),
        "the fingerprint is logged"
    );
    assert!(lab.progress("kim").is_none());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_roster_key_opens_the_tutor_and_the_answer_is_saved_across_connections() {
    let lab = Lab::start(&[("kim", 1)], &[]);
    let (handle, ok) = connect(lab.addr(), "whoever", 1).await;
    assert!(
        ok,
        "the roster's key signs in (the user name does not matter)"
    );
    let tty = Tty::open(&handle, (80, 24), "xterm-256color").await;
    assert!(tty.wait_for("Lesson map").await, "{}", tty.screen());
    answer_the_angle(&tty).await;
    // Resizing the client's window resizes the tutor.
    tty.resize((100, 30)).await;
    assert!(
        tty.wait(|s| s.lines().next().is_some_and(|l| l.trim_end().len() > 90))
            .await,
        "{}",
        tty.screen()
    );
    handle
        .disconnect(russh::Disconnect::ByApplication, "", "en")
        .await
        .unwrap();
    assert!(lab.wait_log("session end: kim", 1), "{}", lab.log());
    let saved = lab.progress("kim").expect("kim's progress file");
    assert!(saved.contains("student = \"kim\""), "{saved}");
    assert!(
        saved.contains("name = \"김민수\""),
        "the roster's name: {saved}"
    );
    assert!(saved.contains("rz-angle"), "{saved}");

    // Again: the map says the exercise is solved.
    let (handle, ok) = connect(lab.addr(), "kim", 1).await;
    assert!(ok);
    let tty = Tty::open(&handle, (80, 24), "xterm-256color").await;
    assert!(tty.wait_for("1/4").await, "{}", tty.screen());
    tty.send(b"q").await;
    assert_eq!(tty.wait_closed().await, Some(Some(0)));
    assert!(
        tty.text().contains("your progress is saved"),
        "{}",
        tty.text()
    );
}

/// The screens `gimbal replay` draws for `script` at `size` for student kim of `lab`
/// (`--every`): the first, then one after each key of the script.
fn replayed(lab: &Lab, script: &str, size: &str) -> Vec<String> {
    let mut replay = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .arg("--lessons")
        .arg(lesson())
        .args(["replay", "--every", "--size", size, "--keys", "-"])
        .args(["--student", "kim", "--class-secret"])
        .arg(lab.data().join("class-secret"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    replay
        .stdin
        .take()
        .unwrap()
        .write_all(script.as_bytes())
        .unwrap();
    let mut out = String::new();
    replay
        .stdout
        .take()
        .unwrap()
        .read_to_string(&mut out)
        .unwrap();
    assert!(replay.wait().unwrap().success(), "{out}");
    // Each screen follows a line "--- start ---" or "--- N after KEY ---".
    let mut screens: Vec<String> = Vec::new();
    for line in out.lines() {
        if line.starts_with("--- ") && line.ends_with(" ---") {
            screens.push(String::new());
        } else if let Some(screen) = screens.last_mut() {
            screen.push_str(line);
            screen.push('\n');
        }
    }
    screens
}

/// A screen's text to compare: each row without its trailing blanks, without the blank
/// rows at the bottom.
fn rows(screen: &str) -> Vec<String> {
    let mut rows: Vec<String> = screen.lines().map(|l| l.trim_end().to_string()).collect();
    while rows.last().is_some_and(|r| r.is_empty()) {
        rows.pop();
    }
    rows
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_screen_over_ssh_is_the_replays_key_after_key_and_after_a_resize() {
    let lab = Lab::start(&[("kim", 1)], &[]);
    let (handle, ok) = connect(lab.addr(), "kim", 1).await;
    assert!(ok);
    let tty = Tty::open(&handle, (80, 24), "xterm-256color").await;
    /// What the client does at a checkpoint: bytes typed, or a new window size.
    enum Act {
        Type(&'static [u8]),
        Resize(u16, u16),
    }
    // Each checkpoint: what the client does, and the same in the replay's key syntax.
    // (The tutor has no key that opens a lesson by its id; on this map of one lesson,
    // Enter opens it, as `<open rotation-z>` does in a replay.)
    let steps: &[(Act, &[&str])] = &[
        (Act::Type(b"\r"), &["Enter"]),
        (Act::Type(PAGE_DOWN), &["PgDn"]),
        (
            Act::Type(b"\x1b[6~\x1b[6~\x1b[6~"),
            &["PgDn", "PgDn", "PgDn"],
        ),
        (Act::Type(b"pi/"), &["p", "i", "/"]),
        (Act::Type(b"6"), &["6"]),
        (Act::Type(b"\r"), &["Enter"]),
        (Act::Resize(100, 30), &["<resize 100x30>"]),
        (Act::Type(b"\x1bOP"), &["F1"]),
        (Act::Type(b"\x1b[B\x1b[B"), &["Down", "Down"]),
        (Act::Resize(72, 20), &["<resize 72x20>"]),
        (Act::Type(b"\x1bOP"), &["F1"]),
        (Act::Type(b"\x1b[5~"), &["PgUp"]),
    ];
    // The replay's screens after each key (one key a token here), at the size the client
    // starts with; the checkpoints are the screens after each step's last key.
    let script: Vec<&str> = steps
        .iter()
        .flat_map(|(_, keys)| keys.iter().copied())
        .collect();
    let screens = replayed(&lab, &script.join("\n"), "80x24");
    let mut after = vec![0];
    for (_, keys) in steps {
        after.push(after.last().unwrap() + keys.len());
    }
    assert_eq!(screens.len(), after.last().unwrap() + 1, "one screen a key");
    let same = |n: usize, remote: String| {
        let (remote, local) = (rows(&remote), rows(&screens[after[n]]));
        (remote == local).then_some(()).ok_or(format!(
            "checkpoint {n}: over SSH\n{}\n--- replay\n{}",
            remote.join("\n"),
            local.join("\n")
        ))
    };
    let wait_same = |n: usize| {
        let tty = &tty;
        let same = &same;
        async move {
            let began = Instant::now();
            loop {
                match same(n, tty.screen()) {
                    Ok(()) => return Ok(()),
                    Err(e) if began.elapsed() > PATIENCE => return Err(e),
                    Err(_) => tokio::time::sleep(Duration::from_millis(20)).await,
                }
            }
        }
    };
    wait_same(0).await.unwrap();
    for (n, (act, _)) in steps.iter().enumerate() {
        match act {
            Act::Type(bytes) => tty.send(bytes).await,
            Act::Resize(w, h) => tty.resize((*w, *h)).await,
        }
        wait_same(n + 1).await.unwrap();
    }
    // The script went where it meant to: the help open after F1 (and its scrolling),
    // then closed again, one step back.
    assert!(
        screens[after[8]].contains("Keys: Answer"),
        "{}",
        screens[after[8]]
    );
    let screen = tty.screen();
    assert!(screen.contains("Step 4/5"), "{screen}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_instructor_key_gets_the_live_dashboard_and_a_student_key_the_tutor() {
    let lab = Lab::start(&[("kim", 1)], &[]);
    let prof = key(9).public_key().to_openssh().unwrap();
    let roster = lab.data().join("students.toml");
    let mut text = std::fs::read_to_string(&roster).unwrap();
    text.push_str(&format!(
        "[[student]]\nid = \"prof\"\ninstructor = true\nkeys = [\"{prof}\"]\n"
    ));
    std::fs::write(&roster, text).unwrap();
    // The user name does not count: "kim" with the instructor's key is the instructor.
    let (prof, ok) = connect(lab.addr(), "kim", 9).await;
    assert!(ok);
    let desk = Tty::open(&prof, (120, 30), "xterm-256color").await;
    assert!(
        desk.wait_for("lab dashboard · 0 connected").await,
        "{}",
        desk.screen()
    );
    // And "prof" with a student's key is that student, in the tutor.
    let (kim, ok) = connect(lab.addr(), "prof", 1).await;
    assert!(ok);
    let tty = Tty::open(&kim, (80, 24), "xterm-256color").await;
    assert!(tty.wait_for("Lesson map").await, "{}", tty.screen());
    assert!(!tty.screen().contains("dashboard"), "{}", tty.screen());
    assert!(
        desk.wait(|s| s.contains("1 connected") && s.contains("kim") && s.contains("on the map"))
            .await,
        "{}",
        desk.screen()
    );
    answer_the_angle(&tty).await;
    assert!(
        desk.wait_for("Rotation about z · step 5/5 Reading the angle back")
            .await,
        "{}",
        desk.screen()
    );
    desk.send(b"\r").await;
    assert!(
        desk.wait(|s| s.contains("Recent attempts of kim") && s.contains("“pi/6”"))
            .await,
        "{}",
        desk.screen()
    );
    desk.send(b"\x1b").await;
    assert!(desk.wait_for("Connected").await, "{}", desk.screen());
    kim.disconnect(russh::Disconnect::ByApplication, "", "en")
        .await
        .unwrap();
    assert!(
        desk.wait(|s| s.contains("0 connected") && !s.contains("kim"))
            .await,
        "{}",
        desk.screen()
    );
    desk.send(b"q").await;
    assert_eq!(desk.wait_closed().await, Some(Some(0)));
    assert!(
        desk.text().contains("the dashboard is closed"),
        "{}",
        desk.text()
    );
    assert!(lab.wait_log("dashboard end: prof", 1), "{}", lab.log());
}

/// What the keyboard-interactive round of a client whose keys were refused shows:
/// the instructions and the prompts.
async fn door(handle: &mut russh::client::Handle<Client>) -> (String, usize) {
    match handle
        .authenticate_keyboard_interactive_start("x", None)
        .await
        .unwrap()
    {
        KeyboardInteractiveAuthResponse::InfoRequest {
            instructions,
            prompts,
            ..
        } => (instructions, prompts.len()),
        other => panic!("{other:?}"),
    }
}

/// Answers the enrolment prompt: whether the client signed in, or the line it was shown.
async fn answer(
    handle: &mut russh::client::Handle<Client>,
    answers: &[&str],
) -> Result<(), String> {
    let answers = answers.iter().map(|a| a.to_string()).collect();
    match handle
        .authenticate_keyboard_interactive_respond(answers)
        .await
        .unwrap()
    {
        KeyboardInteractiveAuthResponse::Success => Ok(()),
        KeyboardInteractiveAuthResponse::InfoRequest {
            instructions,
            prompts,
            ..
        } => {
            assert!(prompts.is_empty(), "nothing more is asked");
            let end = handle
                .authenticate_keyboard_interactive_respond(Vec::new())
                .await
                .unwrap();
            assert!(
                matches!(end, KeyboardInteractiveAuthResponse::Failure { .. }),
                "{end:?}"
            );
            Err(instructions)
        }
        other => panic!("{other:?}"),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn enrolment_is_a_door_at_sign_in_refusing_alike_and_binding_a_key_with_the_right_code() {
    // lee and park are on the roster without a key; prof is an instructor without one.
    let lab = Lab::enrolling(&[("kim", 1)], &[]);
    let roster = lab.data().join("students.toml");
    let text = std::fs::read_to_string(&roster).unwrap();
    std::fs::write(
        &roster,
        format!("{text}[[student]]\nid = \"lee\"\n\n[[student]]\nid = \"park\"\n\n[[student]]\nid = \"prof\"\ninstructor = true\n"),
    )
    .unwrap();
    let code = lab.code();
    assert_eq!(code.split('-').count(), 5, "{code}");
    assert!(!lab.log().contains(&code), "the code is not logged");
    // An unknown key is refused (after it proved itself); the door asks three things.
    let (mut handle, ok) = connect(lab.addr(), "x", 5).await;
    assert!(!ok, "an unknown key does not sign in");
    let (welcome, prompts) = door(&mut handle).await;
    assert_eq!(prompts, 3, "class code, id, name");
    assert!(
        welcome.contains("SHA256:") && welcome.contains("수업 코드"),
        "{welcome}"
    );
    let wrong = answer(&mut handle, &["owl-owl-owl-owl-0000", "lee", "Lee"])
        .await
        .unwrap_err();
    assert!(wrong.contains("not the class code"), "{wrong}");
    assert!(lab.wait_log("enrolment refused", 1));
    assert!(lab.log().contains("wrong class code"), "{}", lab.log());
    // Taken, instructor's, made-up and bad ids are refused alike; the log says why.
    let mut refusals = Vec::new();
    for id in ["kim", "prof", "madeup", "Bad Id!"] {
        let (mut handle, _) = connect(lab.addr(), "x", 5).await;
        door(&mut handle).await;
        refusals.push(answer(&mut handle, &[&code, id, "X"]).await.unwrap_err());
    }
    assert!(refusals.iter().all(|r| r == &refusals[0]), "{refusals:?}");
    assert!(
        refusals[0].contains("that id cannot be enrolled"),
        "{}",
        refusals[0]
    );
    let log = lab.log();
    for why in [
        "has a key already",
        "instructor's id",
        "not on the roster",
        "not an id",
    ] {
        assert!(log.contains(why), "{why}: {log}");
    }
    // The right code and a free id: signed in, the tutor opens, the roster keeps its text.
    let (mut handle, _) = connect(lab.addr(), "x", 5).await;
    door(&mut handle).await;
    assert_eq!(
        answer(&mut handle, &[&code.to_uppercase(), "lee", "Lee Seo-yeon"]).await,
        Ok(())
    );
    let tty = Tty::open(&handle, (80, 24), "xterm").await;
    assert!(tty.wait_for("Lesson map").await, "{}", tty.screen());
    assert!(tty.wait_for("now lee's").await, "{}", tty.screen());
    tty.send(b"q").await;
    assert!(tty.wait_closed().await.is_some());
    let text = std::fs::read_to_string(&roster).unwrap();
    assert!(
        text.starts_with("# the class\n"),
        "the instructor's text is kept"
    );
    assert!(text.contains("name = \"Lee Seo-yeon\""), "{text}");
    handle
        .disconnect(russh::Disconnect::ByApplication, "", "en")
        .await
        .unwrap();
    assert!(lab.wait_log("connection end: lee", 1), "{}", lab.log());
    // The key now goes straight in, as lee.
    let (_handle, ok) = connect(lab.addr(), "x", 5).await;
    assert!(ok);
    // Deleting the code file closes enrolment: an unknown key's round asks nothing.
    std::fs::remove_file(lab.dir.path().join("code")).unwrap();
    let (mut handle, ok) = connect(lab.addr(), "x", 6).await;
    assert!(!ok);
    let (line, prompts) = door(&mut handle).await;
    assert_eq!(prompts, 0);
    assert!(line.contains("none of your SSH keys"), "{line}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_enrolled_key_signs_in_whatever_unknown_keys_come_first() {
    let lab = Lab::enrolling(&[("alice", 1)], &[]);
    let (mut handle, ok) = connect(lab.addr(), "x", 9).await;
    assert!(!ok);
    for seed in [8, 7] {
        let key = russh::keys::PrivateKeyWithHashAlg::new(std::sync::Arc::new(key(seed)), None);
        assert!(
            !handle
                .authenticate_publickey("x", key)
                .await
                .unwrap()
                .success()
        );
    }
    let alice = russh::keys::PrivateKeyWithHashAlg::new(std::sync::Arc::new(key(1)), None);
    assert!(
        handle
            .authenticate_publickey("x", alice)
            .await
            .unwrap()
            .success()
    );
    let mut channel = handle.channel_open_session().await.unwrap();
    channel.exec(true, "progress").await.unwrap();
    let mut out = String::new();
    while let Some(msg) = channel.wait().await {
        if let ChannelMsg::Data { data } = msg {
            out.push_str(&String::from_utf8_lossy(&data));
        }
    }
    assert!(out.contains("progress of alice"), "{out}");
    assert!(
        lab.wait_log("exec 'progress' by alice: accepted", 1),
        "{}",
        lab.log()
    );
    handle
        .disconnect(russh::Disconnect::ByApplication, "", "en")
        .await
        .unwrap();
    assert!(lab.wait_log("connection end: alice", 1), "{}", lab.log());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_pending_enrolment_takes_no_session_and_ends_at_the_sign_in_timeout() {
    let lab = Lab::enrolling(
        &[("kim", 1)],
        &["--max-sessions", "1", "--auth-timeout", "2"],
    );
    let mut pending = Vec::new();
    for seed in [5, 6, 7] {
        let (mut handle, _) = connect(lab.addr(), "x", seed).await;
        assert_eq!(door(&mut handle).await.1, 3);
        pending.push(handle);
    }
    let (handle, ok) = connect(lab.addr(), "kim", 1).await;
    assert!(ok);
    let tty = Tty::open(&handle, (80, 24), "xterm").await;
    assert!(
        tty.wait_for("Lesson map").await,
        "the prompts hold no session: {}",
        tty.screen()
    );
    assert!(
        lab.wait_log("not signed in after 2s, disconnected", 3),
        "{}",
        lab.log()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn exec_sftp_and_forwarding_are_refused_and_progress_is_the_students_own() {
    let lab = Lab::start(&[("kim", 1), ("lee", 2)], &[]);
    let (handle, ok) = connect(lab.addr(), "lee", 1).await;
    assert!(ok);
    let request = |what: &'static str| {
        let handle = &handle;
        async move {
            let mut channel = handle.channel_open_session().await.unwrap();
            match what {
                "sftp" => channel.request_subsystem(true, "sftp").await.unwrap(),
                command => channel.exec(true, command).await.unwrap(),
            }
            let mut out = String::new();
            loop {
                match channel.wait().await {
                    Some(ChannelMsg::Failure) => return (false, out),
                    Some(ChannelMsg::Data { data }) => {
                        out.push_str(&String::from_utf8_lossy(&data))
                    }
                    Some(ChannelMsg::Close) | None => return (true, out),
                    _ => {}
                }
            }
        }
    };
    assert!(!request("sh -c id").await.0, "exec is refused");
    assert!(!request("sftp").await.0, "sftp is refused");
    assert!(
        !request("progress lee").await.0,
        "no other student's progress"
    );
    let (ran, out) = request("progress").await;
    assert!(ran);
    assert!(
        out.contains("progress of kim") && out.contains("rotation-z"),
        "the key's student, not the user name's: {out}"
    );
    assert!(
        handle
            .channel_open_direct_tcpip("127.0.0.1", 22, "127.0.0.1", 4000)
            .await
            .is_err(),
        "local port forwarding is refused"
    );
    assert!(
        handle.tcpip_forward("127.0.0.1", 0).await.is_err(),
        "remote port forwarding is refused"
    );
    assert!(
        !request("class").await.0,
        "the class report is not a student's"
    );
    assert!(lab.log().contains("subsystem 'sftp' refused"));
    assert!(lab.progress("lee").is_none());

    // An instructor of the roster (edited while the server runs) gets the class report.
    let roster = lab.data().join("students.toml");
    let line = key(3).public_key().to_openssh().unwrap();
    let mut text = std::fs::read_to_string(&roster).unwrap();
    text.push_str(&format!(
        "[[student]]\nid = \"prof\"\ninstructor = true\nkeys = [\"{line}\"]\n\n\
         [[student]]\nid = \"eve\"\nname = \"Eve\\u001b]0;pwned\\u0007\\u001b[2J\"\n"
    ));
    std::fs::write(&roster, text).unwrap();
    let (prof, ok) = connect(lab.addr(), "prof", 3).await;
    assert!(ok, "the roster is read again when it changes");
    let mut channel = prof.channel_open_session().await.unwrap();
    channel.exec(true, "class").await.unwrap();
    let mut status = None;
    let mut report = String::new();
    while let Some(msg) = channel.wait().await {
        match msg {
            ChannelMsg::Failure => break,
            ChannelMsg::Data { data } => report.push_str(&String::from_utf8_lossy(&data)),
            ChannelMsg::ExitStatus { exit_status } => status = Some(exit_status),
            _ => {}
        }
    }
    assert_eq!(status, Some(0), "{}", lab.log());
    // Every roster student, those who never connected too; a name's escapes replaced.
    assert!(
        report.contains("eve,rotation-z,never_connected"),
        "{report}"
    );
    assert!(
        report.contains("lee,rotation-z,never_connected"),
        "{report}"
    );
    assert!(
        !report.contains('\x1b') && !report.contains('\x07'),
        "{report:?}"
    );
    assert!(
        lab.log().contains("exec 'class' by prof: accepted"),
        "{}",
        lab.log()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn terminals_that_cannot_draw_are_refused_and_vt100_draws_ascii() {
    let lab = Lab::start(&[("kim", 1)], &[]);
    let (handle, _) = connect(lab.addr(), "kim", 1).await;
    let dumb = Tty::open(&handle, (80, 24), "dumb").await;
    assert_eq!(dumb.wait_closed().await, Some(Some(1)));
    assert!(
        dumb.text().contains(
            "gimbal: the tutor needs an interactive terminal (TERM=dumb cannot draw the tutor)."
        ),
        "{}",
        dumb.text()
    );
    let (handle, _) = connect(lab.addr(), "kim", 1).await;
    let vt = Tty::open(&handle, (80, 24), "vt100").await;
    assert!(vt.wait_for("Lesson map").await);
    assert!(vt.screen().is_ascii(), "{}", vt.screen());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn input_above_the_rate_is_dropped_and_said_once_a_burst_and_a_paste_within_it_works() {
    let lab = Lab::start(&[("kim", 1)], &["--input-rate", "200"]);
    let (handle, _) = connect(lab.addr(), "kim", 1).await;
    let tty = Tty::open(&handle, (80, 24), "xterm-256color").await;
    assert!(tty.wait_for("Lesson map").await);
    tty.send(b"\r").await;
    assert!(tty.wait_for("Step 1/5").await);
    tty.send(&PAGE_DOWN.repeat(4)).await;
    assert!(
        tty.wait_for("What is θ, in radians?").await,
        "{}",
        tty.screen()
    );
    // A paste of 131 bytes (within the 200 a second): all of it arrives, so the long
    // answer is whole, and right.
    let answer = format!("pi/6 + 0*({}1)", "1+".repeat(50));
    let paste = format!("\x1b[200~{answer}\x1b[201~");
    assert!(paste.len() < 200);
    tty.send(paste.as_bytes()).await;
    tty.send(b"\r").await;
    assert!(tty.wait_for("Correct").await, "{}", tty.screen());
    const TOO_FAST: &str = "Typing too fast: some keys were dropped";
    const LOGGED: &str = "input faster than 200 bytes a second";
    assert!(!tty.screen().contains(TOO_FAST) && !lab.log().contains(LOGGED));
    // A flood in two pieces: one burst, said once in the log, and on the screen.
    let flood = "x".repeat(1000);
    tty.send(flood.as_bytes()).await;
    tty.send(flood.as_bytes()).await;
    assert!(tty.wait_for(TOO_FAST).await, "{}", tty.screen());
    assert!(lab.wait_log(LOGGED, 1), "{}", lab.log());
    // A key after the burst clears the notice (Ctrl-U: the line emptied).
    tokio::time::sleep(Duration::from_millis(1500)).await;
    tty.send(b"\x15").await;
    assert!(
        tty.wait(|s| !s.contains(TOO_FAST) && !s.contains("xxx"))
            .await,
        "{}",
        tty.screen()
    );
    assert_eq!(lab.log().matches(LOGGED).count(), 1, "{}", lab.log());
    // The next flood is a burst of its own.
    tty.send(flood.as_bytes()).await;
    assert!(tty.wait_for(TOO_FAST).await, "{}", tty.screen());
    assert!(lab.wait_log(LOGGED, 2), "{}", lab.log());
    assert!(lab.log().contains("#1 kim: input faster"), "{}", lab.log());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_limits_hold_per_student() {
    let lab = Lab::start(
        &[("kim", 1), ("prof", 3)],
        &[
            "--max-per-student",
            "1",
            "--idle-timeout",
            "3",
            "--max-connections-per-minute",
            "4",
        ],
    );
    let (first, _) = connect(lab.addr(), "kim", 1).await;
    let one = Tty::open(&first, (80, 24), "xterm").await;
    assert!(one.wait_for("Lesson map").await);
    let (second, _) = connect(lab.addr(), "kim", 1).await;
    let two = Tty::open(&second, (80, 24), "xterm").await;
    assert_eq!(two.wait_closed().await, Some(Some(1)));
    assert!(
        two.text().contains("sessions open already"),
        "{}",
        two.text()
    );
    assert!(
        lab.wait_log("session refused: kim has 1 sessions open", 1),
        "{}",
        lab.log()
    );
    // Idle: warned, then ended with progress saved.
    assert!(one.wait_for("No key for a while").await, "{}", one.screen());
    assert_eq!(one.wait_closed().await, Some(Some(0)));
    assert!(
        one.text().contains("without a key; your progress is saved"),
        "{}",
        one.text()
    );
    // Two sign-ins of kim so far; two more pass, the fifth in the minute is refused on
    // every channel, and another student from the same address is not.
    for _ in 0..2 {
        connect(lab.addr(), "kim", 1).await;
    }
    let (fifth, ok) = connect(lab.addr(), "kim", 1).await;
    assert!(ok);
    let refused = Tty::open(&fifth, (80, 24), "xterm").await;
    assert_eq!(refused.wait_closed().await, Some(Some(1)));
    assert!(
        refused.text().contains("4 times in the last minute"),
        "{}",
        refused.text()
    );
    assert!(
        lab.wait_log("kim: every channel refused", 1),
        "{}",
        lab.log()
    );
    let (prof, ok) = connect(lab.addr(), "prof", 3).await;
    assert!(ok);
    let tty = Tty::open(&prof, (80, 24), "xterm").await;
    assert!(tty.wait_for("Lesson map").await, "{}", tty.screen());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn forty_students_behind_one_address_sign_in_while_another_connection_guesses_codes() {
    let students: Vec<(String, u8)> = (0..40).map(|i| (format!("s{i}"), 100 + i as u8)).collect();
    let named: Vec<(&str, u8)> = students
        .iter()
        .map(|(id, seed)| (id.as_str(), *seed))
        .collect();
    let lab = Lab::enrolling(&named, &["--max-failed-auths", "3"]);
    let addr = lab.addr();
    let guesser = tokio::spawn(async move {
        let mut refused_unchecked = 0;
        for i in 0..12 {
            let (mut handle, _) = connect(addr, "x", 200).await;
            let (text, prompts) = door(&mut handle).await;
            if prompts == 0 {
                assert!(text.contains("too many failed sign-ins"), "{text}");
                refused_unchecked += 1;
                continue;
            }
            let guess = format!("owl-owl-owl-owl-{i:04}");
            assert!(answer(&mut handle, &[&guess, "s1", "x"]).await.is_err());
        }
        refused_unchecked
    });
    let began = Instant::now();
    let mut signed = 0;
    for (id, seed) in &named {
        let (handle, ok) = connect(lab.addr(), id, *seed).await;
        assert!(ok, "{id}: {}", lab.log());
        signed += 1;
        drop(handle);
    }
    assert_eq!(signed, 40);
    assert!(
        began.elapsed() < Duration::from_secs(60),
        "{:?}",
        began.elapsed()
    );
    let refused_unchecked = guesser.await.unwrap();
    assert!(
        refused_unchecked >= 8,
        "the guesses after the third wait: {refused_unchecked}"
    );
    assert_eq!(
        lab.log().matches("wrong class code").count(),
        12 - refused_unchecked
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_killed_client_ends_its_session_with_progress_saved() {
    let lab = Lab::start(&[("kim", 1)], &[]);
    let (relay, stream) = Relay::start(lab.addr()).await;
    let (handle, ok) = connect_over(stream, "kim", 1).await.unwrap();
    assert!(ok);
    let tty = Tty::open(&handle, (80, 24), "xterm").await;
    assert!(tty.wait_for("Lesson map").await);
    tty.send(b"\r").await;
    assert!(tty.wait_for("Step 1/5").await);
    relay.cut.store(true, Ordering::SeqCst);
    assert!(lab.wait_log("session end: kim", 1), "{}", lab.log());
    assert!(lab.log().contains("progress saved"), "{}", lab.log());
    assert!(
        lab.progress("kim")
            .unwrap()
            .contains("[lessons.rotation-z]")
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_silent_client_is_dropped_after_the_keep_alives() {
    let lab = Lab::start(&[("kim", 1)], &["--keepalive", "1"]);
    let (relay, stream) = Relay::start(lab.addr()).await;
    let (handle, _) = connect_over(stream, "kim", 1).await.unwrap();
    let tty = Tty::open(&handle, (80, 24), "xterm").await;
    assert!(tty.wait_for("Lesson map").await);
    let frozen = Instant::now();
    relay.frozen.store(true, Ordering::SeqCst);
    assert!(lab.wait_log("session end: kim", 1), "{}", lab.log());
    assert!(
        frozen.elapsed() < Duration::from_secs(15),
        "{:?}",
        frozen.elapsed()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sigterm_tells_every_session_saves_and_exits_0() {
    let mut lab = Lab::start(&[("kim", 1), ("lee", 2)], &[]);
    let mut ttys = Vec::new();
    let mut handles = Vec::new();
    for (id, seed) in [("kim", 1), ("lee", 2)] {
        let (handle, _) = connect(lab.addr(), id, seed).await;
        let tty = Tty::open(&handle, (80, 24), "xterm").await;
        assert!(tty.wait_for("Lesson map").await);
        tty.send(b"\r").await;
        assert!(tty.wait_for("Step 1/5").await);
        ttys.push(tty);
        handles.push(handle);
    }
    lab.signal(Signal::TERM);
    for tty in &ttys {
        assert!(
            tty.wait_text("the lab server is stopping").await,
            "{}",
            tty.text()
        );
    }
    let status = lab.wait_exit().expect("the server exits");
    assert_eq!(status.code(), Some(0), "{}", lab.log());
    assert!(lab.log().contains("every session saved"), "{}", lab.log());
    for id in ["kim", "lee"] {
        assert!(lab.progress(id).unwrap().contains("[lessons.rotation-z]"));
    }
}

#[test]
fn openssh_reaches_the_tutor_too() {
    if Command::new("ssh").arg("-V").output().is_err() {
        eprintln!("no OpenSSH client here: skipped");
        return;
    }
    let lab = Lab::start(&[("kim", 1)], &[]);
    let key_file = lab.dir.path().join("id_kim");
    std::fs::write(
        &key_file,
        key(1).to_openssh(LineEnding::LF).unwrap().as_bytes(),
    )
    .unwrap();
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&key_file, std::fs::Permissions::from_mode(0o600)).unwrap();
    }
    let mut ssh = Command::new("ssh")
        .args([
            "-tt",
            "-F",
            "/dev/null",
            "-p",
            &lab.addr().port().to_string(),
            "-i",
        ])
        .arg(&key_file)
        .args([
            "-o",
            "StrictHostKeyChecking=no",
            "-o",
            "UserKnownHostsFile=/dev/null",
            "-o",
            "IdentitiesOnly=yes",
            "-o",
            "BatchMode=yes",
            "kim@127.0.0.1",
        ])
        .env("TERM", "xterm-256color")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("ssh runs");
    let mut input = ssh.stdin.take().unwrap();
    let mut output = ssh.stdout.take().unwrap();
    let seen = Arc::new(Mutex::new(Vec::new()));
    let sink = seen.clone();
    std::thread::spawn(move || {
        let mut buf = [0u8; 4096];
        while let Ok(n) = output.read(&mut buf) {
            if n == 0 {
                break;
            }
            sink.lock().unwrap().extend_from_slice(&buf[..n]);
        }
    });
    let wait = |text: &str| {
        let began = Instant::now();
        while began.elapsed() < PATIENCE {
            if String::from_utf8_lossy(&seen.lock().unwrap()).contains(text) {
                return true;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        false
    };
    // Without a pty of its own, ssh -tt asks for 80x24 at least as its default size.
    assert!(wait("Lesson map"), "{}", lab.log());
    input.write_all(b"\r").unwrap();
    assert!(wait("Step 1/5"));
    input.write_all(b"q").unwrap();
    input.write_all(b"q").unwrap();
    assert!(wait("See you soon"));
    let began = Instant::now();
    while ssh.try_wait().unwrap().is_none() && began.elapsed() < PATIENCE {
        std::thread::sleep(Duration::from_millis(20));
    }
    assert_eq!(ssh.try_wait().unwrap().and_then(|s| s.code()), Some(0));
    assert!(
        lab.progress("kim")
            .unwrap()
            .contains("[lessons.rotation-z]")
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn failed_sign_ins_close_the_door_but_never_lock_out_a_roster_key() {
    let lab = Lab::enrolling(&[("kim", 1)], &["--max-failed-auths", "2"]);
    for _ in 0..2 {
        let (handle, ok) = connect(lab.addr(), "kim", 9).await;
        assert!(!ok);
        drop(handle);
    }
    assert!(
        lab.wait_log("connection end: (not signed in)", 2),
        "{}",
        lab.log()
    );
    // The right key still signs in; the door of the address waits.
    let (_kim, ok) = connect(lab.addr(), "kim", 1).await;
    assert!(ok, "{}", lab.log());
    let (mut handle, _) = connect(lab.addr(), "x", 9).await;
    let (text, prompts) = door(&mut handle).await;
    assert_eq!(prompts, 0, "{text}");
    assert!(text.contains("too many failed sign-ins"), "{text}");
    assert!(lab.wait_log("the address waits", 1), "{}", lab.log());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_bad_roster_stops_the_start_with_its_place_and_a_bad_edit_keeps_the_last_good_one() {
    let good = roster(&[("alice", 1), ("bob", 2)]);
    // Merged ids and shared keys are refused, naming both places.
    let twice = format!("{good}[[student]]\nid = \"alice\"\ninstructor = true\nkeys = []\n");
    let mut lab = Lab::spawn(&twice, &[]);
    assert_eq!(
        lab.wait_exit().and_then(|s| s.code()),
        Some(2),
        "{}",
        lab.log()
    );
    assert!(
        lab.log()
            .contains("students.toml:11:6: student id 'alice' is given twice: also at 3:6"),
        "{}",
        lab.log()
    );
    let line = key(1).public_key().to_openssh().unwrap();
    let shared = format!("{good}[[student]]\nid = \"carol\"\nkeys = [\"{line}\"]\n");
    let mut lab = Lab::spawn(&shared, &[]);
    assert_eq!(lab.wait_exit().and_then(|s| s.code()), Some(2));
    assert!(
        lab.log().contains("also student 'alice''s at 4:9"),
        "{}",
        lab.log()
    );
    let broken = "[[student]]\nid = \"alice\"\nname = \"Alice 20261234 alice@example.com\n";
    let mut lab = Lab::spawn(broken, &[]);
    assert_eq!(lab.wait_exit().and_then(|s| s.code()), Some(2));
    assert!(lab.log().contains("students.toml:3:"), "{}", lab.log());
    assert!(
        !lab.log().contains("20261234"),
        "the line is not quoted: {}",
        lab.log()
    );
    // While running: a broken edit keeps the last good roster, logged with its place.
    let lab = Lab::enrolling(&[("alice", 1)], &[]);
    std::fs::write(lab.data().join("students.toml"), broken).unwrap();
    let (mut handle, ok) = connect(lab.addr(), "x", 9).await;
    assert!(!ok);
    door(&mut handle).await;
    let said = answer(&mut handle, &[&lab.code(), "alice", "x"])
        .await
        .unwrap_err();
    assert!(
        !said.contains("20261234") && !said.contains("TOML"),
        "{said}"
    );
    assert!(
        lab.log().contains("the last good one (1 students) is kept"),
        "{}",
        lab.log()
    );
    let (_alice, ok) = connect(lab.addr(), "x", 1).await;
    assert!(ok, "the last good roster signs alice in");
}

#[test]
fn loose_modes_of_the_secrets_stop_the_start_with_the_chmod() {
    let mut lab = Lab::spawn(&roster(&[("kim", 1)]), &[]);
    lab.listen();
    lab.signal(Signal::TERM);
    lab.wait_exit();
    let data = lab.data();
    for (path, mode, fix) in [
        (data.clone(), 0o755, "chmod 700"),
        (data.join("class-secret"), 0o644, "chmod 600"),
        (data.join("host_ed25519_key"), 0o640, "chmod 600"),
    ] {
        chmod(&path, mode);
        let mut again = Command::new(env!("CARGO_BIN_EXE_gimbal"))
            .arg("serve")
            .args(["--listen", "127.0.0.1:0", "--data"])
            .arg(&data)
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut err = String::new();
        again
            .stderr
            .take()
            .unwrap()
            .read_to_string(&mut err)
            .unwrap();
        assert_eq!(again.wait().unwrap().code(), Some(2), "{err}");
        assert!(
            err.contains(fix) && err.contains(&path.display().to_string()),
            "{err}"
        );
        chmod(&path, if mode == 0o755 { 0o700 } else { 0o600 });
    }
    let refused = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(["serve", "--enrol", "owl-42", "--data"])
        .arg(&data)
        .output()
        .unwrap();
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--enrol-file"));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_log_cuts_client_strings_and_says_what_became_of_each_exec() {
    let lab = Lab::start(&[("carol", 1)], &[]);
    let user = format!("{}\x1b[2J", "u".repeat(3000));
    let (handle, ok) = connect(lab.addr(), &user, 1).await;
    assert!(ok);
    let mut channel = handle.channel_open_session().await.unwrap();
    channel.exec(true, "class").await.unwrap();
    while channel.wait().await.is_some() {}
    assert!(
        lab.wait_log("exec 'class' by carol: refused", 1),
        "{}",
        lab.log()
    );
    let longest = lab.log().lines().map(str::len).max().unwrap_or(0);
    assert!(longest < 400, "{longest}");
    assert!(!lab.log().contains('\x1b'));
}

/// A key made by `ssh-keygen -t kind -b bits` in `dir`: its private key file and its
/// public line.
fn keygen(dir: &std::path::Path, kind: &str, bits: &str) -> (PathBuf, String) {
    let path = dir.join(format!("id_{kind}_{bits}"));
    let made = Command::new("ssh-keygen")
        .args(["-q", "-t", kind, "-b", bits, "-N", "", "-C", "test", "-f"])
        .arg(&path)
        .status()
        .unwrap();
    assert!(made.success());
    let line = std::fs::read_to_string(path.with_extension("pub")).unwrap();
    (path, line.trim().to_string())
}

/// `ssh … HOST command` with OpenSSH, offering `keys` in order: exit code and output.
fn openssh(lab: &Lab, keys: &[&PathBuf], extra: &[&str], command: &str) -> (Option<i32>, String) {
    let mut ssh = Command::new("ssh");
    ssh.args(["-F", "/dev/null", "-p", &lab.addr().port().to_string()])
        .args([
            "-o",
            "StrictHostKeyChecking=no",
            "-o",
            "UserKnownHostsFile=/dev/null",
        ])
        .args([
            "-o",
            "IdentitiesOnly=yes",
            "-o",
            "BatchMode=yes",
            "-o",
            "IdentityAgent=none",
        ])
        .args(extra);
    for key in keys {
        ssh.arg("-i").arg(key);
    }
    let out = ssh
        .arg("x@127.0.0.1")
        .arg(command)
        .stdin(Stdio::null())
        .output()
        .expect("ssh runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.code(), text)
}

#[test]
fn rsa_and_ecdsa_keys_made_by_ssh_keygen_sign_in_and_ssh_rsa_with_sha1_does_not() {
    if Command::new("ssh-keygen").arg("-?").output().is_err() {
        eprintln!("no OpenSSH here: skipped");
        return;
    }
    let keys = tempfile::tempdir().unwrap();
    let made: Vec<(String, PathBuf, String)> = [
        ("rsa", "3072"),
        ("ecdsa", "256"),
        ("ecdsa", "384"),
        ("ecdsa", "521"),
        ("ed25519", "256"),
    ]
    .iter()
    .enumerate()
    .map(|(i, (kind, bits))| {
        let (path, line) = keygen(keys.path(), kind, bits);
        (format!("s{i}"), path, line)
    })
    .collect();
    let mut text = String::from("# keys of every type\n");
    for (id, _, line) in &made {
        text.push_str(&format!(
            "[[student]]\nid = \"{id}\"\nkeys = [\"{line}\"]\n\n"
        ));
    }
    let mut lab = Lab::spawn(&text, &[]);
    lab.listen();
    for (id, path, _) in &made {
        let (code, out) = openssh(&lab, &[path], &[], "progress");
        assert_eq!(code, Some(0), "{id}: {out}\n{}", lab.log());
        assert!(out.contains(&format!("progress of {id}")), "{out}");
    }
    assert!(
        lab.log().contains("(rsa-sha2-512)") || lab.log().contains("(rsa-sha2-256)"),
        "{}",
        lab.log()
    );
    // ssh-rsa (SHA-1) signatures are not taken.
    let (code, out) = openssh(
        &lab,
        &[&made[0].1],
        &["-o", "PubkeyAcceptedAlgorithms=ssh-rsa"],
        "progress",
    );
    assert_ne!(code, Some(0), "{out}");
    // The key order: an unknown key first, then an enrolled one (with enrolment on).
    let (unknown, _) = keygen(keys.path(), "ed25519", "255");
    let mut lab = Lab::spawn(&text, &["--enrol-file", "@code"]);
    lab.listen();
    let (code, out) = openssh(&lab, &[&unknown, &made[1].1], &[], "progress");
    assert_eq!(code, Some(0), "{out}\n{}", lab.log());
    assert!(out.contains("progress of s1"), "{out}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_storm_of_window_changes_costs_a_redraw_a_frame_and_escape_strings_are_no_keys() {
    let lab = Lab::start(&[("kim", 1)], &[]);
    let (handle, _) = connect(lab.addr(), "kim", 1).await;
    let tty = Tty::open(&handle, (80, 24), "xterm-256color").await;
    assert!(tty.wait_for("Lesson map").await);
    // What terminals send back to queries: a title report and a DCS answer, each with a
    // q inside (the quit key), and a colour report.
    tty.send(b"\x1b]0;q\x07\x1bP+q\x1b\\\x1b]11;rgb:ffff/ffff/ffff\x1b\\")
        .await;
    tty.send(b"j").await;
    tokio::time::sleep(Duration::from_millis(300)).await;
    assert!(
        tty.screen().contains("Lesson map"),
        "the tutor did not quit: {}",
        tty.text()
    );
    let before = tty.received();
    let began = Instant::now();
    for n in 0..5000u16 {
        tty.window_change((60 + n % 60, 20 + n % 20)).await;
    }
    tty.resize((100, 30)).await;
    let storm = began.elapsed();
    assert!(
        tty.wait(|s| s.lines().next().is_some_and(|l| l.trim_end().len() > 90))
            .await,
        "the last size wins: {}",
        tty.screen()
    );
    tokio::time::sleep(Duration::from_millis(300)).await;
    let bytes = tty.received() - before;
    // One redraw a frame at most (30 a second, a few kB each), not one a change.
    let frames = (storm.as_secs_f64() + 1.0) * 30.0;
    assert!(
        bytes as f64 <= frames * 12_000.0,
        "{bytes} bytes in {storm:?}"
    );
    assert!(bytes < 4_000_000, "{bytes} bytes in {storm:?}");
    tty.send(b"q").await;
    assert_eq!(tty.wait_closed().await, Some(Some(0)));
}
