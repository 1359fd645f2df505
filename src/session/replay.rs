//! `gimbal replay`: a screen (the real tutor) in a session (see `host`) whose bytes go
//! nowhere, fed a key script (see `keysyntax`), printing the final screen (or every
//! screen) as text.
//! Also the screen-as-text helpers that tests draw with on ratatui's `TestBackend`.

use std::io::{self, Write};

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;

use super::Screen;
use super::host::Session;
use super::keysyntax::Script;

/// The screen as text: one line per row, trailing spaces removed. A wide character
/// (Hangul, most CJK) takes two cells on a terminal; the cell it covers is not written
/// again, so a Korean screen reads back as it looks.
pub fn screen_text(buf: &Buffer) -> String {
    let area = buf.area;
    let mut out = String::new();
    for y in area.top()..area.bottom() {
        let mut line = String::new();
        let mut covered = 0;
        for x in area.left()..area.right() {
            if covered > 0 {
                covered -= 1;
                continue;
            }
            let symbol = buf[(x, y)].symbol();
            covered = ratatui::text::Span::raw(symbol).width().saturating_sub(1);
            line.push_str(symbol);
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

/// Draws `screen` and returns what it drew as text.
pub fn frame_text(terminal: &mut Terminal<TestBackend>, screen: &impl Screen) -> String {
    match terminal.draw(|f| screen.draw(f)) {
        Ok(frame) => screen_text(frame.buffer),
        Err(never) => match never {},
    }
}

/// The screen of a terminal `rows` high whose top-left `buf` is: the rows below the
/// drawn area (see `host::DRAWN_MAX`) are blank.
fn terminal_text(buf: &Buffer, rows: u16) -> String {
    let mut text = screen_text(buf);
    let below = rows.saturating_sub(buf.area.height);
    text.extend(std::iter::repeat_n('\n', usize::from(below)));
    text
}

/// How a replay's session ended, as the tutor's does: the final save, or the journal the
/// work went into when the progress file stayed locked.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ended {
    /// Where the work is kept when the file could not take it.
    pub journal: Option<std::path::PathBuf>,
    /// Whether everything is in the progress file.
    pub saved: bool,
}

/// Runs `script` through a session of `screen` on a `width x height` terminal whose bytes
/// are dropped, writing the final screen to `out` (each screen, after the key that led
/// to it, with `every`). Stops early when the screen ends. The session is then stopped as
/// the tutor's is (the final save, or the journal).
pub fn run<S: Screen>(
    screen: S,
    script: &Script,
    size: (u16, u16),
    every: bool,
    out: &mut impl Write,
) -> io::Result<Ended> {
    let mut session = Session::new(screen, io::sink(), size)?;
    let screen = |s: &mut Session<S, io::Sink>| {
        let rows = s.size().1;
        s.draw_then(|buf| terminal_text(buf, rows))
    };
    if every {
        writeln!(out, "--- start ---")?;
        out.write_all(screen(&mut session)?.as_bytes())?;
    }
    for (n, (label, input)) in script.iter().enumerate() {
        session
            .feed(input.clone())
            .map_err(|e| io::Error::new(e.kind(), format!("{label}: {e}")))?;
        if every {
            writeln!(out, "--- {} after {label} ---", n + 1)?;
            out.write_all(screen(&mut session)?.as_bytes())?;
        }
        if session.quit() {
            break;
        }
    }
    if !every {
        out.write_all(screen(&mut session)?.as_bytes())?;
    }
    session.stop()?;
    Ok(Ended {
        journal: session.journal().map(std::path::Path::to_path_buf),
        saved: session.screen().is_saved(),
    })
}
