//! Counting the bytes a draw writes to a terminal, through ratatui's real
//! backends writing into memory — `GapFilling` over `ShortCodes` as the tutor draws,
//! or plain for comparison. Shared by the tutor and explorer benchmarks.

use std::cell::Cell;
use std::io::Write;
use std::rc::Rc;

use crossterm::terminal::{BeginSynchronizedUpdate, EndSynchronizedUpdate};
use crossterm::{execute, queue};
use gimbal::session::backend::gap_fill::GapFilling;
use gimbal::session::backend::short_codes::ShortCodes;
use gimbal::tui::action::Action;
use gimbal::tui::app::App;
use gimbal::tui::driver::apply;
use gimbal::tui::update::update;
use gimbal::tui::view::draw;
use ratatui::backend::{Backend, CrosstermBackend};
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

/// The tutor's backend, writing into memory.
pub type TutorBackend = GapFilling<ShortCodes<Sink>>;
pub type ByteTerminal<B = TutorBackend> = (Terminal<B>, Rc<Cell<usize>>);

fn terminal<B: Backend>(w: u16, h: u16, make: impl FnOnce(Sink) -> B) -> ByteTerminal<B> {
    let options = TerminalOptions {
        viewport: Viewport::Fixed(Rect::new(0, 0, w, h)),
    };
    let sink = Sink::default();
    let written = sink.written.clone();
    let t = Terminal::with_options(make(sink), options)
        .unwrap_or_else(|_| panic!("a terminal in memory"));
    (t, written)
}

/// A terminal in memory drawing as the tutor does (told its width, as the session does).
pub fn byte_terminal(w: u16, h: u16) -> ByteTerminal {
    terminal(w, h, |sink| {
        let mut codes = ShortCodes::new(sink);
        codes.set_columns(w);
        GapFilling::new(codes)
    })
}

/// A terminal in memory drawing through plain `CrosstermBackend`.
pub fn plain_byte_terminal(w: u16, h: u16) -> ByteTerminal<CrosstermBackend<Sink>> {
    terminal(w, h, CrosstermBackend::new)
}

/// Bytes of one draw as the tutor does it (inside a synchronized update).
pub fn draw_bytes<B: Backend + Write>((t, written): &mut ByteTerminal<B>, app: &App) -> usize {
    written.set(0);
    queue!(t.backend_mut(), BeginSynchronizedUpdate).expect("in memory");
    t.draw(|f| draw(app, f))
        .unwrap_or_else(|_| panic!("in memory"));
    execute!(t.backend_mut(), EndSynchronizedUpdate).expect("in memory");
    written.get()
}

/// `t` after a draw in which every cell differs from anything the tutor draws.
#[allow(clippy::disallowed_methods)] // fills whole rows of the bench's own buffer
fn scribbled<B: Backend>(mut t: ByteTerminal<B>) -> ByteTerminal<B> {
    t.0.draw(|f| {
        let area = f.area();
        for y in area.top()..area.bottom() {
            let row = "#".repeat(usize::from(area.width));
            f.buffer_mut()
                .set_string(0, y, row, ratatui::style::Style::new());
        }
    })
    .unwrap_or_else(|_| panic!("in memory"));
    t
}

/// The bytes of a run of updates, against the two full repaints of the first screen.
pub struct Measured {
    /// Mean bytes per update.
    pub mean: usize,
    pub largest: usize,
    /// The first screen drawn on a cleared screen (blank cells are not written).
    pub cleared: usize,
    /// The first screen drawn over one where every cell differs (every cell written).
    pub every_cell: usize,
}

impl Measured {
    /// `fresh()` drawn, `start` applied and drawn (not counted), then each of `updates`
    /// applied and drawn, on terminals of `w`x`h` made by `make`.
    pub fn run<B: Backend + Write>(
        make: impl Fn(u16, u16) -> ByteTerminal<B>,
        (w, h): (u16, u16),
        fresh: impl Fn() -> App,
        start: &[Action],
        updates: &[Action],
    ) -> Measured {
        let mut app = fresh();
        let every_cell = draw_bytes(&mut scribbled(make(w, h)), &app);
        let mut t = make(w, h);
        let cleared = draw_bytes(&mut t, &app);
        let act = |app: &mut App, t: &mut ByteTerminal<B>, a: &Action| {
            let fx = update(app, a.clone());
            apply(app, &fx);
            draw_bytes(t, app)
        };
        for a in start {
            act(&mut app, &mut t, a);
        }
        let sizes: Vec<usize> = updates.iter().map(|a| act(&mut app, &mut t, a)).collect();
        Measured {
            mean: sizes.iter().sum::<usize>() / sizes.len().max(1),
            largest: sizes.iter().copied().max().unwrap_or(0),
            cleared,
            every_cell,
        }
    }

    /// `per update 506 B (largest 796 B) = 15.4% of a repaint on a cleared screen (3288 B), …`
    pub fn describe(&self, update: &str) -> String {
        let pct = |n: usize, of: usize| 100.0 * n as f64 / of.max(1) as f64;
        format!(
            "per {update} {} B (largest {} B = {:.1}%) = {:.1}% of a repaint on a cleared screen ({} B), {:.1}% of a repaint of every cell ({} B)",
            self.mean,
            self.largest,
            pct(self.largest, self.cleared),
            pct(self.mean, self.cleared),
            self.cleared,
            pct(self.mean, self.every_cell),
            self.every_cell
        )
    }
}
