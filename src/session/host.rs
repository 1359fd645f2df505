//! One screen (see [`Screen`]: the tutor, the instructor's dashboard), independent of any
//! terminal device: the screen and a ratatui terminal over any writer (through
//! `GapFilling` over `ShortCodes`), fed input (bytes as a terminal sends them, or decoded
//! events), told its size, and asked when it next wants to wake (the screen's frame clock,
//! a paste's or an escape sequence's timeout). It reads no clock, no standard input, no
//! signal and no terminal size of the process: the adapters do (`runtime` for the local
//! terminal, `replay` for scripts, and a network channel the same way), and give it what
//! they found.
//!
//! An adapter's loop: `start`; then, for each thing that happens, `bytes` (what the
//! terminal sent), `feed` (a resize, or decoded input), or `wake` (when `deadline` came),
//! then `draw` and send on what `writer_mut` holds (a `Vec<u8>` to drain, or a writer
//! that sends as it writes); `stop` when `quit` says so or the terminal is gone. A
//! network channel (SSH's data, window-change and close) fits the same loop.
//!
//! The drawn area is capped at `DRAWN_MAX`: a larger terminal shows the screen in its
//! top-left corner and is blank elsewhere, so the memory a session uses is bounded
//! whatever size its terminal claims.

use std::io::{self, Write};
use std::time::Instant;

use crossterm::event::{DisableBracketedPaste, EnableBracketedPaste, Event};
use crossterm::terminal::{
    BeginSynchronizedUpdate, EndSynchronizedUpdate, EnterAlternateScreen, LeaveAlternateScreen,
};
use crossterm::{cursor, execute, queue};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::{Terminal, TerminalOptions, Viewport};

use super::Screen;
use super::backend::gap_fill::GapFilling;
use super::backend::given_size::GivenSize;
use super::backend::short_codes::ShortCodes;
use super::decode::Decoder;
use super::keysyntax::Input;

/// The frame rate of a screen's clock (the explorer's) when none is given (`--fps`).
pub const DEFAULT_FPS: u32 = 30;
/// The frame rates `--fps` accepts.
pub const FPS_RANGE: std::ops::RangeInclusive<u32> = 1..=120;

/// `fps` within [`FPS_RANGE`].
pub fn clamp_fps(fps: u32) -> u32 {
    fps.clamp(*FPS_RANGE.start(), *FPS_RANGE.end())
}

/// The largest area drawn, in columns and rows; the rest of a larger terminal stays blank.
pub const DRAWN_MAX: (u16, u16) = (500, 200);

/// The session's terminal: the backends on `W`, of the size it was given.
type Term<W> = Terminal<GivenSize<GapFilling<ShortCodes<W>>>>;

/// The area drawn on a terminal of `size`.
fn drawn(size: (u16, u16)) -> Rect {
    Rect::new(0, 0, size.0.min(DRAWN_MAX.0), size.1.min(DRAWN_MAX.1))
}

/// The screen, its terminal and the input decoder between reads.
pub struct Session<S: Screen, W: Write> {
    screen: S,
    terminal: Term<W>,
    size: (u16, u16),
    decoder: Decoder,
    /// When the screen's next frame is due, while its clock runs.
    next_frame: Option<Instant>,
    /// Whether the screen should be drawn again.
    dirty: bool,
    /// Where `stop` kept what the last save could not write (the lock was busy).
    journal: Option<std::path::PathBuf>,
}

impl<S: Screen, W: Write> Session<S, W> {
    /// A session of `screen` on a terminal of `size` (columns, rows) that `writer` writes
    /// to. Nothing is written until `start`.
    pub fn new(screen: S, writer: W, size: (u16, u16)) -> io::Result<Self> {
        let area = drawn(size);
        let mut codes = ShortCodes::new(writer);
        codes.set_columns(area.width);
        let backend = GivenSize::new(GapFilling::new(codes), area.as_size());
        let options = TerminalOptions {
            viewport: Viewport::Fixed(area),
        };
        let terminal = Terminal::with_options(backend, options)?;
        Ok(Session {
            screen,
            terminal,
            size,
            decoder: Decoder::new(),
            next_frame: None,
            dirty: true,
            journal: None,
        })
    }

    /// The journal `stop` wrote this session's unsaved events to, when the lock was busy.
    pub fn journal(&self) -> Option<&std::path::Path> {
        self.journal.as_deref()
    }

    /// Takes the terminal over (the alternate screen, bracketed paste for a screen that
    /// takes pastes) and draws.
    pub fn start(&mut self) -> io::Result<()> {
        execute!(self.terminal.backend_mut(), EnterAlternateScreen)?;
        if S::PASTE {
            execute!(self.terminal.backend_mut(), EnableBracketedPaste)?;
        }
        self.dirty = true;
        self.draw()
    }

    /// Saves what is not saved yet and gives the terminal back (bracketed paste off, the
    /// main screen, the cursor shown).
    pub fn stop(&mut self) -> io::Result<()> {
        self.journal = self.screen.save();
        if S::PASTE {
            execute!(self.terminal.backend_mut(), DisableBracketedPaste)?;
        }
        execute!(
            self.terminal.backend_mut(),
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
        let redraw = self
            .screen
            .input(input)
            .map_err(|e| io::Error::new(io::ErrorKind::InvalidInput, e))?;
        self.dirty |= redraw;
        Ok(())
    }

    /// Bytes from the terminal, received at `now`.
    pub fn bytes(&mut self, data: &[u8], now: Instant) -> io::Result<()> {
        for event in self.decoder.feed(data, now) {
            if self.screen.ended() {
                break;
            }
            self.feed(Input::Event(event))?;
        }
        Ok(())
    }

    /// When the session wants `wake` to be called, asked at `now`: the screen's next
    /// frame while its clock runs, or the decoder's timeout. `None`: only input wakes it.
    pub fn deadline(&mut self, now: Instant) -> Option<Instant> {
        self.next_frame = match (self.screen.clock(), self.next_frame) {
            (None, _) => None,
            (Some(frame), None) => Some(now + frame),
            (Some(_), due) => due,
        };
        match (self.next_frame, self.decoder.deadline()) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// What is due at `now`: input whose wait ran out, the screen's next frame.
    pub fn wake(&mut self, now: Instant) -> io::Result<()> {
        for event in self.decoder.expire(now) {
            self.feed(Input::Event(event))?;
        }
        let due = self.next_frame.filter(|due| *due <= now);
        if let (Some(due), Some(frame)) = (due, self.screen.clock()) {
            // The next frame is one period after this one was due; after a late frame it
            // is one period from now, so frames never come faster than `--fps`.
            let next = due + frame;
            self.next_frame = Some(if next < now { now + frame } else { next });
            self.feed(Input::Tick)?;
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
        if self.screen.take_redraw() {
            self.terminal.resize(drawn(self.size))?;
        }
        let screen = &self.screen;
        let seen = read(self.terminal.draw(|f| screen.draw(f))?.buffer);
        execute!(self.terminal.backend_mut(), EndSynchronizedUpdate)?;
        self.dirty = false;
        Ok(seen)
    }

    /// The terminal is now `size` (columns, rows).
    fn resize(&mut self, size: (u16, u16)) -> io::Result<()> {
        self.size = size;
        let area = drawn(size);
        let backend = self.terminal.backend_mut();
        backend.set_size(area.as_size());
        backend.inner_mut().inner_mut().set_columns(area.width);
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
        self.screen.notify(text, warning);
        self.dirty = true;
    }

    /// Whether the user has quit.
    pub fn quit(&self) -> bool {
        self.screen.ended()
    }

    /// The screen the session drives.
    pub fn screen(&self) -> &S {
        &self.screen
    }

    /// The screen the session drives, to take what it holds (the attempts it graded);
    /// what changes what it shows goes through `change`.
    pub fn screen_mut(&mut self) -> &mut S {
        &mut self.screen
    }

    /// Changes the screen from outside (what an adapter has to show: the lab's board); it
    /// is drawn again at the next `draw`.
    pub fn change(&mut self, change: impl FnOnce(&mut S)) {
        change(&mut self.screen);
        self.dirty = true;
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
