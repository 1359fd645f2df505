//! The tutor in a real terminal: set-up and restore (also on a panic), the event loop
//! that blocks on one channel fed by an input thread and a signal thread, and draws
//! wrapped in synchronized updates. Only while the explorer plays does the loop wake
//! by itself, once per frame at `--fps`, to send a tick; paused (or anywhere else) it
//! blocks until input arrives, so an idle tutor uses no CPU.

use std::io::{self, IsTerminal, Stdout, Write};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::thread;
use std::time::{Duration, Instant};

use crossterm::event::{self, DisableBracketedPaste, EnableBracketedPaste, Event};
use crossterm::terminal::{
    BeginSynchronizedUpdate, EndSynchronizedUpdate, EnterAlternateScreen, LeaveAlternateScreen,
    disable_raw_mode, enable_raw_mode,
};
use crossterm::{cursor, execute, queue};
use ratatui::Terminal;
use ratatui::layout::Rect;
use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
use signal_hook::iterator::Signals;

use super::app::App;
use super::caps::is_dumb;
use super::driver::{handle, save, tick};
use super::gap_fill::GapFilling;
use super::short_codes::ShortCodes;
use super::view::draw;

/// Why the tutor cannot start in this terminal, if it cannot.
pub fn unusable_terminal() -> Option<String> {
    let why = if !io::stdout().is_terminal() || !io::stdin().is_terminal() {
        "standard input and output are not a terminal"
    } else if is_dumb(std::env::var("TERM").ok().as_deref()) {
        "TERM=dumb cannot draw the tutor"
    } else {
        return None;
    };
    Some(format!(
        "gimbal: the tutor needs an interactive terminal ({why}).\n\
         Without one, use: gimbal list (your progress), gimbal eval EXPR (the calculator),\n\
         gimbal check / gimbal test (lessons), gimbal replay --keys FILE (the tutor, scripted)."
    ))
}

/// What reaches the main loop.
enum Msg {
    Input(Event),
    InputGone,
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

/// The tutor's terminal: crossterm on stdout, with short unchanged gaps written, not
/// jumped, and the shortest escape sequences.
type Screen = Terminal<GapFilling<ShortCodes<Stdout>>>;

/// Draws a frame; after Ctrl-L, on a cleared terminal, every cell written anew. (Not
/// `Terminal::clear`: it asks the terminal where the cursor is, and the reply would wait
/// behind the input thread's blocking read until the next key.)
fn draw_frame(terminal: &mut Screen, app: &mut App) -> io::Result<()> {
    if std::mem::take(&mut app.full_redraw) {
        let size = terminal.size()?;
        terminal.resize(Rect::new(0, 0, size.width, size.height))?;
    }
    queue!(terminal.backend_mut(), BeginSynchronizedUpdate)?;
    terminal.draw(|f| draw(app, f))?;
    execute!(terminal.backend_mut(), EndSynchronizedUpdate)
}

/// On a panic: the terminal restored (raw mode off, the main screen back, the cursor
/// shown), then a short report on stderr saying where the progress is.
pub fn install_panic_hook(progress_path: String) {
    std::panic::set_hook(Box::new(move |info| {
        restore();
        let _ = writeln!(
            io::stderr(),
            "gimbal stopped because of a bug: {info}\n\
             Your progress up to your last action is saved in {progress_path}.\n\
             Please report this with what you were doing."
        );
    }));
}

/// Runs the tutor until the student quits, a signal arrives or the terminal goes away.
/// Returns the exit code: 0, or 128 + the signal's number.
pub fn run(mut app: App) -> u8 {
    let path = app.store.path().display().to_string();
    install_panic_hook(path.clone());

    if let Err(e) = setup() {
        restore();
        let _ = writeln!(io::stderr(), "gimbal: cannot set up the terminal: {e}");
        return 1;
    }
    let mut terminal = match Terminal::new(GapFilling::new(ShortCodes::new(io::stdout()))) {
        Ok(t) => t,
        Err(e) => {
            restore();
            let _ = writeln!(io::stderr(), "gimbal: cannot use the terminal: {e}");
            return 1;
        }
    };

    let (tx, rx) = mpsc::channel();
    let input = tx.clone();
    thread::spawn(move || {
        loop {
            match event::read() {
                Ok(e) => {
                    if input.send(Msg::Input(e)).is_err() {
                        return;
                    }
                }
                Err(_) => {
                    let _ = input.send(Msg::InputGone);
                    return;
                }
            }
        }
    });
    if let Ok(mut signals) = Signals::new([SIGTERM, SIGHUP, SIGINT, SIGQUIT]) {
        thread::spawn(move || {
            for s in signals.forever() {
                if tx.send(Msg::Signal(s)).is_err() {
                    return;
                }
            }
        });
    }

    let mut code = 0;
    let mut gone = draw_frame(&mut terminal, &mut app).is_err();
    let frame = Duration::from_secs(1) / app.config.fps.max(1);
    // When the next frame is due, while the explorer plays.
    let mut next_frame: Option<Instant> = None;
    while !gone && !app.quit {
        next_frame = match (app.playing(), next_frame) {
            (false, _) => None,
            (true, None) => Some(Instant::now() + frame),
            (true, due) => due,
        };
        let msg = match next_frame {
            None => rx.recv().map_err(|_| RecvTimeoutError::Disconnected),
            Some(due) => rx.recv_timeout(due.saturating_duration_since(Instant::now())),
        };
        match msg {
            Ok(Msg::Input(e)) => {
                if handle(&mut app, e) && !app.quit {
                    gone = draw_frame(&mut terminal, &mut app).is_err();
                }
            }
            Ok(Msg::Signal(s)) => {
                code = 128 + u8::try_from(s).unwrap_or(0);
                break;
            }
            Err(RecvTimeoutError::Timeout) => {
                // The next frame is one period after this one was due; after a late frame
                // it is one period from now, so frames never come faster than `--fps`.
                let now = Instant::now();
                next_frame = next_frame.map(|due| {
                    let next = due + frame;
                    if next < now { now + frame } else { next }
                });
                if tick(&mut app) {
                    gone = draw_frame(&mut terminal, &mut app).is_err();
                }
            }
            Ok(Msg::InputGone) | Err(RecvTimeoutError::Disconnected) => gone = true,
        }
    }
    // Everything was saved as it happened; this picks up anything a failed save left.
    save(&mut app);
    restore();
    let _ = std::panic::take_hook();
    if !gone {
        let unsaved = if app.store.is_saved() {
            ""
        } else {
            " (some of it could not be saved!)"
        };
        let _ = writeln!(
            io::stdout(),
            "gimbal: your progress is in {path}{unsaved}. See you soon."
        );
    }
    code
}

fn setup() -> io::Result<()> {
    enable_raw_mode()?;
    execute!(io::stdout(), EnterAlternateScreen, EnableBracketedPaste)
}
