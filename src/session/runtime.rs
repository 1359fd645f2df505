//! A screen (the tutor) in the process's own terminal: the adapter that gives a `Session` the
//! terminal's bytes, size and time. It checks the size before anything else, enters raw
//! mode, restores the terminal (also on a panic), and runs a loop that blocks on one
//! channel fed by an input thread (raw bytes from standard input) and a signal thread.
//! It wakes by itself only when the session asks (the explorer playing, a paste or an
//! escape sequence waiting), so an idle tutor uses no CPU. Input that ends (end of file,
//! a hang-up, an I/O error) ends the tutor as a SIGHUP does, progress saved.

use std::io::{self, IsTerminal, Read, Write};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::thread;
use std::time::Instant;

use crossterm::event::{DisableBracketedPaste, Event};
use crossterm::terminal::{LeaveAlternateScreen, disable_raw_mode, enable_raw_mode};
use crossterm::{cursor, execute};
use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGWINCH};
use signal_hook::iterator::Signals;

use super::Screen;
use super::caps::{is_dumb, refusal_in};
use super::host::Session;
use super::keysyntax::Input;
use crate::text::{Lang, notice};

/// A terminal wider or higher than this is refused at start: no screen has that many
/// cells, so the size is a misreport (`stty rows 65535 cols 65535`).
pub const SIZE_LIMIT: u16 = 10_000;

/// Why the tutor cannot start in this terminal, if it cannot, said in `lang`.
pub fn unusable_terminal(lang: Lang) -> Option<String> {
    let why = if !io::stdout().is_terminal() || !io::stdin().is_terminal() {
        notice::NOT_A_TERMINAL
    } else if is_dumb(std::env::var("TERM").ok().as_deref()) {
        notice::DUMB_TERMINAL
    } else {
        return None;
    };
    Some(format!(
        "{}\n{}",
        refusal_in(lang, why.get(lang)),
        notice::WITHOUT_TERMINAL.get(lang)
    ))
}

/// The size (columns, rows) of the terminal on standard output, or why it is unusable
/// (said in `lang`).
fn terminal_size(lang: Lang) -> Result<(u16, u16), String> {
    let ws = rustix::termios::tcgetwinsize(io::stdout())
        .map_err(|e| notice::NO_SIZE.fill(lang, &[("error", &e)]))?;
    let size = (ws.ws_col, ws.ws_row);
    if size.0 > SIZE_LIMIT || size.1 > SIZE_LIMIT {
        return Err(notice::HUGE_SIZE.fill(
            lang,
            &[
                ("width", &size.0),
                ("height", &size.1),
                ("limit", &SIZE_LIMIT),
            ],
        ));
    }
    Ok(size)
}

/// What reaches the main loop.
enum Msg {
    Bytes(Vec<u8>),
    InputGone,
    Resized,
    Signal(i32),
}

/// Leaves raw mode and the alternate screen; errors are ignored (the terminal may be gone).
fn restore() {
    let _ = disable_raw_mode();
    let _ = execute!(
        io::stdout(),
        DisableBracketedPaste,
        LeaveAlternateScreen,
        cursor::Show
    );
}

/// On a panic: the terminal restored (raw mode off, the main screen back, the cursor
/// shown), then a short report on stderr saying where the progress is.
pub fn install_panic_hook(progress_path: String, lang: Lang) {
    std::panic::set_hook(Box::new(move |info| {
        restore();
        let report = notice::CRASHED.fill(lang, &[("info", &info), ("path", &progress_path)]);
        let _ = writeln!(io::stderr(), "{report}");
    }));
}

/// Reads standard input until it ends, sending what it reads.
fn read_input(tx: mpsc::Sender<Msg>) {
    let mut stdin = io::stdin().lock();
    let mut buf = [0u8; 4096];
    loop {
        let msg = match stdin.read(&mut buf) {
            Ok(0) => Msg::InputGone,
            Ok(n) => Msg::Bytes(buf[..n].to_vec()),
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(_) => Msg::InputGone,
        };
        let gone = matches!(msg, Msg::InputGone);
        if tx.send(msg).is_err() || gone {
            return;
        }
    }
}

/// Runs `screen` (whose progress is kept at `path`) until the user quits, a signal
/// arrives or the terminal goes away. Returns the exit code: 0, or 128 + the signal's
/// number (SIGHUP's when the terminal went away without one); 2 when the terminal's size
/// is unusable.
pub fn run<S: Screen>(screen: S, path: String) -> u8 {
    let lang = screen.lang();
    let size = match terminal_size(lang) {
        Ok(s) => s,
        Err(why) => {
            let _ = writeln!(io::stderr(), "gimbal: {why}");
            return 2;
        }
    };
    install_panic_hook(path.clone(), lang);
    let mut session = match Session::new(screen, io::stdout(), size) {
        Ok(s) => s,
        Err(e) => {
            let said = notice::CANNOT_USE_TERMINAL.fill(lang, &[("error", &e)]);
            let _ = writeln!(io::stderr(), "{said}");
            return 1;
        }
    };
    if let Err(e) = enable_raw_mode().and_then(|()| session.start()) {
        restore();
        let said = notice::CANNOT_SET_UP_TERMINAL.fill(lang, &[("error", &e)]);
        let _ = writeln!(io::stderr(), "{said}");
        return 1;
    }

    let (tx, rx) = mpsc::channel();
    let input = tx.clone();
    thread::spawn(move || read_input(input));
    if let Ok(mut signals) = Signals::new([SIGTERM, SIGHUP, SIGINT, SIGQUIT, SIGWINCH]) {
        thread::spawn(move || {
            for s in signals.forever() {
                let msg = if s == SIGWINCH {
                    Msg::Resized
                } else {
                    Msg::Signal(s)
                };
                if tx.send(msg).is_err() {
                    return;
                }
            }
        });
    }

    let hang_up = 128 + SIGHUP as u8;
    let mut code = 0;
    let mut gone = false;
    while !session.quit() {
        let msg = match session.deadline(Instant::now()) {
            None => rx.recv().map_err(|_| RecvTimeoutError::Disconnected),
            Some(due) => rx.recv_timeout(due.saturating_duration_since(Instant::now())),
        };
        let done = match msg {
            Ok(Msg::Bytes(b)) => session.bytes(&b, Instant::now()),
            Ok(Msg::Resized) => match terminal_size(lang) {
                Ok((w, h)) => session.feed(Input::Event(Event::Resize(w, h))),
                // A misreported size keeps the last one.
                Err(_) => Ok(()),
            },
            Ok(Msg::Signal(s)) => {
                code = 128 + u8::try_from(s).unwrap_or(0);
                break;
            }
            Err(RecvTimeoutError::Timeout) => session.wake(Instant::now()),
            Ok(Msg::InputGone) | Err(RecvTimeoutError::Disconnected) => {
                gone = true;
                code = hang_up;
                break;
            }
        };
        let drawn = done.and_then(|()| {
            if session.quit() {
                Ok(())
            } else {
                session.draw()
            }
        });
        if drawn.is_err() {
            // The terminal took no more output: it is gone.
            gone = true;
            code = hang_up;
            break;
        }
    }
    // Everything was saved as it happened; this picks up anything a failed save left.
    let _ = session.stop();
    let _ = disable_raw_mode();
    let _ = std::panic::take_hook();
    if !gone {
        let lang = session.screen().lang();
        let unsaved = match (session.journal(), session.screen().is_saved()) {
            (Some(j), _) => notice::LOCKED_FILE.fill(lang, &[("journal", &j.display())]),
            (None, true) => String::new(),
            (None, false) => notice::PARTLY_UNSAVED.get(lang).to_string(),
        };
        let goodbye = notice::GOODBYE.fill(lang, &[("path", &path), ("unsaved", &unsaved)]);
        let _ = writeln!(io::stdout(), "{goodbye}");
    }
    code
}
