//! `gimbal replay`: the real app on ratatui's `TestBackend`, fed a key script (see
//! `keysyntax`), printing the final screen (or every screen) as text.

use std::io::{self, Write};

use crossterm::event::Event;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;

use super::app::App;
use super::driver::feed;
use super::keysyntax::{Input, Script};
use super::view::draw;

/// The screen as text: one line per row, trailing spaces removed.
pub fn screen_text(buf: &Buffer) -> String {
    let area = buf.area;
    let mut out = String::new();
    for y in area.top()..area.bottom() {
        let mut line = String::new();
        for x in area.left()..area.right() {
            line.push_str(buf[(x, y)].symbol());
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

/// Draws the app and returns the screen as text.
pub fn frame_text(terminal: &mut Terminal<TestBackend>, app: &App) -> String {
    match terminal.draw(|f| draw(app, f)) {
        Ok(frame) => screen_text(frame.buffer),
        Err(never) => match never {},
    }
}

/// Runs `script` through `app` on a `width x height` test terminal, writing the final
/// screen to `out` (each screen, after the key that led to it, with `every`). Stops early
/// when the app quits.
pub fn run(
    app: &mut App,
    script: &Script,
    size: (u16, u16),
    every: bool,
    out: &mut impl Write,
) -> io::Result<()> {
    let mut terminal = match Terminal::new(TestBackend::new(size.0, size.1)) {
        Ok(t) => t,
        Err(never) => match never {},
    };
    if every {
        writeln!(out, "--- start ---")?;
        out.write_all(frame_text(&mut terminal, app).as_bytes())?;
    }
    for (n, (label, input)) in script.iter().enumerate() {
        if let Input::Event(Event::Resize(w, h)) = input {
            terminal.backend_mut().resize(*w, *h);
        }
        feed(app, input.clone())
            .map_err(|e| io::Error::new(io::ErrorKind::InvalidInput, format!("{label}: {e}")))?;
        if every {
            writeln!(out, "--- {} after {label} ---", n + 1)?;
            out.write_all(frame_text(&mut terminal, app).as_bytes())?;
        }
        if app.quit {
            break;
        }
    }
    if !every {
        out.write_all(frame_text(&mut terminal, app).as_bytes())?;
    }
    Ok(())
}
