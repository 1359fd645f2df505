//! Counting the bytes a draw writes to a terminal, through ratatui's real
//! `CrosstermBackend` writing into memory. Shared by the tutor and explorer benchmarks.

use std::cell::Cell;
use std::io::Write;
use std::rc::Rc;

use crossterm::terminal::{BeginSynchronizedUpdate, EndSynchronizedUpdate};
use crossterm::{execute, queue};
use gimbal::tui::app::App;
use gimbal::tui::view::draw;
use ratatui::backend::CrosstermBackend;
use ratatui::layout::Rect;
use ratatui::{Terminal, TerminalOptions, Viewport};

/// Bytes written to it, kept in a `Vec<u8>` whose length is shared with the bench.
#[derive(Default)]
pub struct Sink {
    bytes: Vec<u8>,
    written: Rc<Cell<usize>>,
}

impl Write for Sink {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.bytes.clear();
        self.bytes.extend_from_slice(buf);
        self.written.set(self.written.get() + buf.len());
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

pub type ByteTerminal = (Terminal<CrosstermBackend<Sink>>, Rc<Cell<usize>>);

/// A terminal writing through the real crossterm backend into memory.
pub fn byte_terminal(w: u16, h: u16) -> ByteTerminal {
    let options = TerminalOptions {
        viewport: Viewport::Fixed(Rect::new(0, 0, w, h)),
    };
    let sink = Sink::default();
    let written = sink.written.clone();
    let t =
        Terminal::with_options(CrosstermBackend::new(sink), options).expect("a terminal in memory");
    (t, written)
}

/// Bytes of one draw as the tutor does it (inside a synchronized update).
pub fn draw_bytes((t, written): &mut ByteTerminal, app: &App) -> usize {
    written.set(0);
    queue!(t.backend_mut(), BeginSynchronizedUpdate).expect("in memory");
    t.draw(|f| draw(app, f)).expect("in memory");
    execute!(t.backend_mut(), EndSynchronizedUpdate).expect("in memory");
    written.get()
}
