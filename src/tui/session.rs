//! One student's tutor, independent of any terminal device: the app and a ratatui
//! terminal over any writer (through `GapFilling` over `ShortCodes`), fed input (bytes
//! as a terminal sends them, or decoded events), told its size, and asked when it next
//! wants to wake (the explorer's frame clock, a paste's or an escape sequence's timeout).
//! It reads no clock, no standard input, no signal and no terminal size of the process:
//! the adapters do (`runtime` for the local terminal, `replay` for scripts, and a
//! network channel the same way), and give it what they found.
//!
//! An adapter's loop: `start`; then, for each thing that happens, `bytes` (what the
//! terminal sent), `feed` (a resize, or decoded input), or `wake` (when `deadline` came),
//! then `draw` and send on what `writer_mut` holds (a `Vec<u8>` to drain, or a writer
//! that sends as it writes); `stop` when `quit` says so or the terminal is gone. A
//! network channel (SSH's data, window-change and close) fits the same loop.
//!
//! The drawn area is capped at `DRAWN_MAX`: a larger terminal shows the tutor in its
//! top-left corner and is blank elsewhere, so the memory a session uses is bounded
//! whatever size its terminal claims.

use std::io::{self, Write};
use std::time::{Duration, Instant};

use crossterm::event::{DisableBracketedPaste, EnableBracketedPaste, Event};
use crossterm::terminal::{
    BeginSynchronizedUpdate, EndSynchronizedUpdate, EnterAlternateScreen, LeaveAlternateScreen,
};
use crossterm::{cursor, execute, queue};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::{Terminal, TerminalOptions, Viewport};

use super::app::{App, Graded, Notice};
use super::decode::Decoder;
use super::driver::{feed, final_save, tick};
use super::gap_fill::GapFilling;
use super::given_size::GivenSize;
use super::keysyntax::Input;
use super::short_codes::ShortCodes;
use super::view::draw;

/// The largest area drawn, in columns and rows; the rest of a larger terminal stays blank.
pub const DRAWN_MAX: (u16, u16) = (500, 200);

/// The session's terminal: the tutor's backend on `W`, of the size it was given.
type Screen<W> = Terminal<GivenSize<GapFilling<ShortCodes<W>>>>;

/// The area drawn on a terminal of `size`.
fn drawn(size: (u16, u16)) -> Rect {
    Rect::new(0, 0, size.0.min(DRAWN_MAX.0), size.1.min(DRAWN_MAX.1))
}

/// The app, its terminal and the input decoder between reads.
pub struct Session<W: Write> {
    app: App,
    terminal: Screen<W>,
    size: (u16, u16),
    decoder: Decoder,
    /// One frame of the explorer's clock.
    frame: Duration,
    /// When the next frame is due, while the explorer plays.
    next_frame: Option<Instant>,
    /// Whether the screen should be drawn again.
    dirty: bool,
    /// Where `stop` kept what the last save could not write (the lock was busy).
    journal: Option<std::path::PathBuf>,
}

impl<W: Write> Session<W> {
    /// A session of `app` on a terminal of `size` (columns, rows) that `writer` writes
    /// to. Nothing is written until `start`.
    pub fn new(app: App, writer: W, size: (u16, u16)) -> io::Result<Self> {
        let area = drawn(size);
        let backend = GivenSize::new(GapFilling::new(ShortCodes::new(writer)), area.as_size());
        let options = TerminalOptions {
            viewport: Viewport::Fixed(area),
        };
        let terminal = Terminal::with_options(backend, options)?;
        let frame = Duration::from_secs(1) / app.config.fps.max(1);
        Ok(Session {
            app,
            terminal,
            size,
            decoder: Decoder::new(),
            frame,
            next_frame: None,
            dirty: true,
            journal: None,
        })
    }

    /// The journal `stop` wrote this session's unsaved events to, when the lock was busy.
    pub fn journal(&self) -> Option<&std::path::Path> {
        self.journal.as_deref()
    }

    /// Takes the terminal over (the alternate screen, bracketed paste) and draws.
    pub fn start(&mut self) -> io::Result<()> {
        execute!(
            self.terminal.backend_mut(),
            EnterAlternateScreen,
            EnableBracketedPaste
        )?;
        self.dirty = true;
        self.draw()
    }

    /// Saves what is not saved yet and gives the terminal back (bracketed paste off, the
    /// main screen, the cursor shown).
    pub fn stop(&mut self) -> io::Result<()> {
        self.journal = final_save(&mut self.app);
        execute!(
            self.terminal.backend_mut(),
            DisableBracketedPaste,
            LeaveAlternateScreen,
            cursor::Show
        )
    }

    /// One input: a key, a paste, a resize of the terminal, a frame of the clock, or an
    /// opening by id (an `InvalidInput` error when the ids name no lesson or step).
    pub fn feed(&mut self, input: Input) -> io::Result<()> {
        if let Input::Event(Event::Resize(w, h)) = input {
            self.resize((w, h))?;
        }
        let redraw = feed(&mut self.app, input)
            .map_err(|e| io::Error::new(io::ErrorKind::InvalidInput, e))?;
        self.dirty |= redraw;
        Ok(())
    }

    /// Bytes from the terminal, received at `now`.
    pub fn bytes(&mut self, data: &[u8], now: Instant) -> io::Result<()> {
        for event in self.decoder.feed(data, now) {
            if self.app.quit {
                break;
            }
            self.feed(Input::Event(event))?;
        }
        Ok(())
    }

    /// When the session wants `wake` to be called, asked at `now`: the explorer's next
    /// frame while it plays, or the decoder's timeout. `None`: only input wakes it.
    pub fn deadline(&mut self, now: Instant) -> Option<Instant> {
        self.next_frame = match (self.app.playing(), self.next_frame) {
            (false, _) => None,
            (true, None) => Some(now + self.frame),
            (true, due) => due,
        };
        match (self.next_frame, self.decoder.deadline()) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// What is due at `now`: input whose wait ran out, the explorer's next frame.
    pub fn wake(&mut self, now: Instant) -> io::Result<()> {
        for event in self.decoder.expire(now) {
            self.feed(Input::Event(event))?;
        }
        if let Some(due) = self.next_frame.filter(|due| *due <= now) {
            // The next frame is one period after this one was due; after a late frame it
            // is one period from now, so frames never come faster than `--fps`.
            let next = due + self.frame;
            self.next_frame = Some(if next < now { now + self.frame } else { next });
            if tick(&mut self.app) {
                self.dirty = true;
            }
        }
        Ok(())
    }

    /// Draws the screen if anything changed since it was last drawn.
    pub fn draw(&mut self) -> io::Result<()> {
        if self.dirty {
            self.draw_then(|_| ())?;
        }
        Ok(())
    }

    /// Draws the screen and reads what was drawn (the area `DRAWN_MAX` caps). After
    /// Ctrl-L every cell is written anew on a cleared terminal, the clear inside the
    /// synchronized update (so a terminal that supports it never shows the blank screen).
    pub fn draw_then<T>(&mut self, read: impl FnOnce(&Buffer) -> T) -> io::Result<T> {
        queue!(self.terminal.backend_mut(), BeginSynchronizedUpdate)?;
        if std::mem::take(&mut self.app.full_redraw) {
            self.terminal.resize(drawn(self.size))?;
        }
        let app = &self.app;
        let seen = read(self.terminal.draw(|f| draw(app, f))?.buffer);
        execute!(self.terminal.backend_mut(), EndSynchronizedUpdate)?;
        self.dirty = false;
        Ok(seen)
    }

    /// The terminal is now `size` (columns, rows).
    fn resize(&mut self, size: (u16, u16)) -> io::Result<()> {
        self.size = size;
        let area = drawn(size);
        self.terminal.backend_mut().set_size(area.as_size());
        self.terminal.resize(area)?;
        self.dirty = true;
        Ok(())
    }

    /// The terminal's size as last given (columns, rows), which may exceed what is drawn.
    pub fn size(&self) -> (u16, u16) {
        self.size
    }

    /// Shows `text` in the status line until the next key (a warning when `warning`),
    /// drawn at the next `draw`: what an adapter has to say (an idle timeout coming).
    pub fn notify(&mut self, text: String, warning: bool) {
        self.app.notice = Some(Notice { text, warning });
        self.dirty = true;
    }

    /// Whether the student has quit.
    pub fn quit(&self) -> bool {
        self.app.quit
    }

    /// The app the session drives.
    pub fn app(&self) -> &App {
        &self.app
    }

    /// The attempts graded since the last call, oldest first (for an adapter that passes
    /// them on; the app keeps at most `GRADED_KEPT` untaken).
    pub fn take_graded(&mut self) -> Vec<Graded> {
        self.app.graded.drain(..).collect()
    }

    /// The writer the session's bytes went to (an adapter sends them on, a test reads them).
    pub fn writer_mut(&mut self) -> &mut W {
        self.terminal
            .backend_mut()
            .inner_mut()
            .inner_mut()
            .writer_mut()
    }
}
