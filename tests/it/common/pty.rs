//! The tutor in a pseudo-terminal, for the tests that need a real terminal device. The
//! child gets the pty's slave as standard input and output, but not as its controlling
//! terminal (so no hang-up signal reaches it: it must notice lost input by itself), and
//! runs under `bash -c 'trap "" HUP; ulimit -v …; exec gimbal …'`. One thread owns the
//! master: it keeps reading what the tutor draws (so a large screen never blocks the
//! child), writes keys, resizes, and closes the master when told to.

#![allow(dead_code)]

use std::os::fd::OwnedFd;
use std::path::Path;
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::mpsc::{self, Sender, TryRecvError};
use std::sync::{Arc, Mutex};
use std::thread::{self, JoinHandle};
use std::time::{Duration, Instant};

use rustix::fs::{Mode, OFlags};
use rustix::pty::OpenptFlags;
use rustix::termios::Winsize;

/// What the master's thread is asked to do.
enum Cmd {
    Write(Vec<u8>),
    Resize(u16, u16),
    Close,
}

/// The tutor running in a pty.
pub struct Pty {
    pub child: Child,
    cmds: Sender<Cmd>,
    output: Arc<Mutex<Vec<u8>>>,
    master: Option<JoinHandle<()>>,
    /// The parent's copy of the slave, to read its terminal modes after the child ends.
    slave: OwnedFd,
    stderr: tempfile::NamedTempFile,
}

fn winsize((cols, rows): (u16, u16)) -> Winsize {
    Winsize {
        ws_row: rows,
        ws_col: cols,
        ws_xpixel: 0,
        ws_ypixel: 0,
    }
}

/// The master's thread: reads all the time, carries out commands between reads.
fn serve(master: OwnedFd, cmds: mpsc::Receiver<Cmd>, output: Arc<Mutex<Vec<u8>>>) {
    let mut buf = vec![0u8; 1 << 16];
    loop {
        // Nothing to read (EAGAIN) reads as nothing.
        let read = rustix::io::read(&master, &mut buf).unwrap_or_default();
        output
            .lock()
            .expect("the output lock")
            .extend_from_slice(&buf[..read]);
        match cmds.try_recv() {
            Ok(Cmd::Write(bytes)) => {
                let mut rest: &[u8] = &bytes;
                while !rest.is_empty() {
                    match rustix::io::write(&master, rest) {
                        Ok(n) => rest = &rest[n..],
                        Err(rustix::io::Errno::AGAIN) => thread::sleep(Duration::from_millis(5)),
                        Err(e) => panic!("writing to the pty: {e}"),
                    }
                }
            }
            Ok(Cmd::Resize(w, h)) => {
                rustix::termios::tcsetwinsize(&master, winsize((w, h))).expect("resize")
            }
            Ok(Cmd::Close) | Err(TryRecvError::Disconnected) => return,
            Err(TryRecvError::Empty) if read == 0 => thread::sleep(Duration::from_millis(5)),
            Err(TryRecvError::Empty) => {}
        }
    }
}

impl Pty {
    /// `gimbal ARGS` in a pty of `size` (columns, rows), its address space limited to
    /// `limit_kb` KiB when given.
    pub fn spawn(args: &[&str], size: (u16, u16), limit_kb: Option<u64>) -> Pty {
        let flags = OpenptFlags::RDWR | OpenptFlags::NOCTTY | OpenptFlags::CLOEXEC;
        let master = rustix::pty::openpt(flags).expect("a pty");
        rustix::pty::grantpt(&master).expect("grantpt");
        rustix::pty::unlockpt(&master).expect("unlockpt");
        let name = rustix::pty::ptsname(&master, Vec::new()).expect("ptsname");
        let slave_flags = OFlags::RDWR | OFlags::NOCTTY | OFlags::CLOEXEC;
        let slave = rustix::fs::open(name.as_c_str(), slave_flags, Mode::empty()).expect("slave");
        rustix::termios::tcsetwinsize(&master, winsize(size)).expect("the pty's size");
        rustix::fs::fcntl_setfl(&master, OFlags::NONBLOCK).expect("non-blocking master");

        let limit = limit_kb.map_or(String::new(), |kb| format!("ulimit -v {kb}; "));
        let stderr = tempfile::NamedTempFile::new().expect("a file for stderr");
        let child = Command::new("bash")
            .arg("-c")
            .arg(format!("trap '' HUP; {limit}exec \"$0\" \"$@\""))
            .arg(env!("CARGO_BIN_EXE_gimbal"))
            .args(args)
            .env_remove("GIMBAL_PROGRESS")
            .env_remove("GIMBAL_LESSONS")
            .env_remove("NO_COLOR")
            .env("TERM", "xterm-256color")
            .env("LANG", "C.UTF-8")
            .stdin(Stdio::from(slave.try_clone().expect("dup")))
            .stdout(Stdio::from(slave.try_clone().expect("dup")))
            .stderr(Stdio::from(stderr.reopen().expect("stderr file")))
            .spawn()
            .expect("bash runs gimbal");

        let (cmds, rx) = mpsc::channel();
        let output = Arc::new(Mutex::new(Vec::new()));
        let out = Arc::clone(&output);
        let master = Some(thread::spawn(move || serve(master, rx, out)));
        Pty {
            child,
            cmds,
            output,
            master,
            slave,
            stderr,
        }
    }

    pub fn send(&self, bytes: &[u8]) {
        self.cmds
            .send(Cmd::Write(bytes.to_vec()))
            .expect("the master's thread");
    }

    /// Resizes the pty and tells the child (the kernel signals only a controlling
    /// terminal's foreground, which the child is not).
    pub fn resize(&self, size: (u16, u16)) {
        self.cmds
            .send(Cmd::Resize(size.0, size.1))
            .expect("the master's thread");
        // Let the resize land before the signal.
        thread::sleep(Duration::from_millis(50));
        let pid = rustix::process::Pid::from_child(&self.child);
        rustix::process::kill_process(pid, rustix::process::Signal::WINCH).expect("SIGWINCH");
    }

    /// Closes the master, as a terminal window closing or an SSH connection dropping does.
    pub fn close(&mut self) {
        let _ = self.cmds.send(Cmd::Close);
        if let Some(t) = self.master.take() {
            t.join().expect("the master's thread");
        }
    }

    /// Everything the child wrote to the terminal so far.
    pub fn output(&self) -> String {
        String::from_utf8_lossy(&self.output.lock().expect("the output lock")).into_owned()
    }

    /// Waits (up to `limit`) until the terminal output contains `text`.
    pub fn wait_for(&self, text: &str, limit: Duration) -> bool {
        let end = Instant::now() + limit;
        while Instant::now() < end {
            if self.output().contains(text) {
                return true;
            }
            thread::sleep(Duration::from_millis(20));
        }
        false
    }

    /// Waits (up to `limit`) until `path` contains `text`.
    pub fn wait_for_file(&self, path: &Path, text: &str, limit: Duration) -> bool {
        let end = Instant::now() + limit;
        while Instant::now() < end {
            if std::fs::read_to_string(path).is_ok_and(|s| s.contains(text)) {
                return true;
            }
            thread::sleep(Duration::from_millis(20));
        }
        false
    }

    /// The child's exit status, waiting up to `limit`; `None` (and the child killed) when
    /// it had not ended by then.
    pub fn wait(&mut self, limit: Duration) -> Option<ExitStatus> {
        let end = Instant::now() + limit;
        while Instant::now() < end {
            if let Some(status) = self.child.try_wait().expect("the child's status") {
                self.settle();
                return Some(status);
            }
            thread::sleep(Duration::from_millis(20));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
        None
    }

    /// Lets the master's thread take what the child wrote before it exited: waits until
    /// the output has not grown for 100 ms (at most a second), so that a loaded machine
    /// does not cut the last line off.
    fn settle(&self) {
        let end = Instant::now() + Duration::from_secs(1);
        let mut seen = self.output().len();
        while Instant::now() < end {
            thread::sleep(Duration::from_millis(100));
            let now = self.output().len();
            if now == seen {
                return;
            }
            seen = now;
        }
    }

    pub fn stderr(&self) -> String {
        std::fs::read_to_string(self.stderr.path()).unwrap_or_default()
    }

    /// Whether the terminal is in its ordinary (cooked) mode: lines, echo.
    pub fn cooked(&self) -> bool {
        use rustix::termios::LocalModes;
        let t = rustix::termios::tcgetattr(&self.slave).expect("the terminal's modes");
        t.local_modes
            .contains(LocalModes::ICANON | LocalModes::ECHO)
    }
}

impl Drop for Pty {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        self.close();
    }
}
