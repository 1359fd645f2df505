//! A panic in one student's session ends that session only, end to end. The lab server
//! runs in this process, through the library (`serve::run_with`), with a log this test
//! reads and a typing function that panics when lee types `!`: the server's own code has
//! no such key; the test gives its own typing as any program running the server may.
//! Both students are connected; lee's session panics; kim's goes on (types, sees its
//! screens, the answer is saved); lee reads the short message and their progress is
//! saved; the server logs the panic and takes the next connection.
//!
//! A binary of its own (not a module of `tests/it`): the server takes the process's
//! panic hook over, which would turn every other test's panic into a session's.

use std::net::SocketAddr;
use std::sync::{Arc, Mutex};

use gimbal::serve::{Hooks, Limits, Log, Options, Typing};

#[path = "it/common/ssh.rs"]
mod ssh;
use ssh::*;

/// The key that makes lee's session panic.
const BUG_KEY: u8 = b'!';

/// A server running in this process: its data directory and its log.
struct InProcess {
    dir: tempfile::TempDir,
    addr: SocketAddr,
    log: Arc<Mutex<String>>,
}

impl InProcess {
    /// A server whose roster has `students`, on a port the system chose.
    fn start(students: &[(&str, u8)]) -> InProcess {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let data = dir.path().join("lab");
        std::fs::create_dir_all(&data).unwrap();
        {
            use std::os::unix::fs::PermissionsExt;
            std::fs::set_permissions(&data, std::fs::Permissions::from_mode(0o700)).unwrap();
        }
        std::fs::write(data.join("students.toml"), roster(students)).unwrap();
        let log = Arc::new(Mutex::new(String::new()));
        let sink = log.clone();
        let hooks = Hooks {
            log: Log::to(move |line| {
                eprintln!("{line}");
                let mut log = sink.lock().unwrap();
                log.push_str(line);
                log.push('\n');
            }),
            typing: Typing::new(|session, bytes, now| {
                if session.screen().config.student == "lee" && bytes.contains(&BUG_KEY) {
                    panic!("a bug on purpose: lee typed '!'");
                }
                session.bytes(bytes, now)
            }),
        };
        let options = Options {
            listen: SocketAddr::from(([127, 0, 0, 1], 0)),
            data,
            enrol: None,
            enrol_new_ids: false,
            lessons: Some(lesson()),
            limits: Limits::default(),
            fps: 30,
            require_prereqs: false,
        };
        std::thread::spawn(move || gimbal::serve::run_with(options, hooks));
        let mut lab = InProcess {
            dir,
            addr: SocketAddr::from(([127, 0, 0, 1], 0)),
            log,
        };
        assert!(lab.wait_log("listening on 127.0.0.1:", 1), "{}", lab.log());
        let port = listening_port(&lab.log()).expect("the port in the log");
        lab.addr.set_port(port);
        lab
    }

    fn log(&self) -> String {
        self.log.lock().unwrap().clone()
    }

    /// Waits until the log has `text` `times` times.
    fn wait_log(&self, text: &str, times: usize) -> bool {
        wait_log(&self.log, text, times)
    }

    /// The progress file of student `id`.
    fn progress(&self, id: &str) -> String {
        let path = self
            .dir
            .path()
            .join("lab/progress")
            .join(format!("{id}.toml"));
        std::fs::read_to_string(path).unwrap_or_default()
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_panicking_session_ends_alone_saved_and_the_server_goes_on() {
    let lab = InProcess::start(&[("kim", 1), ("lee", 2)]);
    let (kim_handle, ok) = connect(lab.addr, "kim", 1).await;
    assert!(ok);
    let kim = Tty::open(&kim_handle, (80, 24), "xterm-256color").await;
    let (lee_handle, ok) = connect(lab.addr, "lee", 2).await;
    assert!(ok);
    let lee = Tty::open(&lee_handle, (80, 24), "xterm-256color").await;
    // kim opens the lesson; lee answers its last step; then lee's session panics.
    assert!(kim.wait_for("Lesson map").await, "{}", kim.screen());
    kim.send(b"\r").await;
    assert!(kim.wait_for("Step 1/5").await, "{}", kim.screen());
    answer_the_angle(&lee).await;
    lee.send(&[BUG_KEY]).await;
    assert_eq!(
        lee.wait_closed().await,
        Some(Some(1)),
        "the panicking session ends with status 1: {}",
        lee.text()
    );
    assert!(
        lee.text().contains(
            "gimbal: this session stopped because of a bug; your progress is saved. \
             Please tell your instructor what you were doing."
        ),
        "{}",
        lee.text()
    );
    assert!(lab.wait_log("(Bug, progress saved)", 1), "{}", lab.log());
    let log = lab.log();
    let end = log.lines().find(|l| l.contains("(Bug")).unwrap_or_default();
    assert!(end.contains("session end: lee"), "{end}");
    assert!(
        log.contains("lee: the session panicked: a bug on purpose: lee typed '!'"),
        "{log}"
    );
    assert!(
        log.contains("panic in session-"),
        "the panic hook's line: {log}"
    );
    assert!(
        lab.progress("lee").contains("rz-angle"),
        "{}",
        lab.progress("lee")
    );

    // kim's session goes on: keys move it, its screens come, its answer is saved.
    for _ in 0..4 {
        kim.send(PAGE_DOWN).await;
    }
    assert!(kim.wait_for("Step 5/5").await, "{}", kim.screen());
    kim.send(b"pi/6").await;
    assert!(kim.wait_for("pi/6").await, "{}", kim.screen());
    kim.send(b"\r").await;
    assert!(kim.wait_for("(PgDn: next step)").await, "{}", kim.screen());
    assert!(
        !lab.log().contains("session end: kim"),
        "kim's session is still open: {}",
        lab.log()
    );

    // The server takes the next connection: lee again, whose answer was kept.
    let (again, ok) = connect(lab.addr, "lee", 2).await;
    assert!(ok);
    let lee = Tty::open(&again, (80, 24), "xterm-256color").await;
    assert!(lee.wait_for("1/4").await, "{}", lee.screen());
    assert!(lab.wait_log("session start: lee", 2), "{}", lab.log());

    kim_handle
        .disconnect(russh::Disconnect::ByApplication, "", "en")
        .await
        .unwrap();
    assert!(lab.wait_log("session end: kim", 1), "{}", lab.log());
    assert!(
        lab.progress("kim").contains("rz-angle"),
        "{}",
        lab.progress("kim")
    );
}
