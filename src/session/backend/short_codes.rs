//! Drawing cells with the shortest escape sequences that say the same: the tutor's
//! backend under `GapFilling`.
//!
//! `CrosstermBackend` writes a colour as `ESC[38;5;1m` and resets fg, bg and background
//! before every colour change (`ESC[38;5;1;49m`), moves the cursor to an absolute
//! position (`ESC[12;45H`) and ends every draw with four resets. This backend writes:
//! - the sixteen basic colours as `30–37`, `90–97` (`40–47`, `100–107` for backgrounds),
//!   which 16-colour terminals know too, and only what changed, in one `ESC[…m`;
//! - a move along the row as `ESC[nC`, to the start of a row as `ESC[rH`, else `ESC[r;cH`,
//!   whichever is shortest;
//! - one `ESC[0m` at the end of a draw, and only when something is left set.
//!
//! Everything else (the cursor, clearing, the size) is `CrosstermBackend`'s.

use std::io::{self, Write};

use ratatui::backend::{Backend, ClearType, CrosstermBackend, WindowSize};
use ratatui::buffer::Cell;
use ratatui::layout::{Position, Size};
use ratatui::style::{Color, Modifier};
use unicode_width::UnicodeWidthStr;

/// The colours and attributes the terminal draws with now.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Pen {
    fg: Color,
    bg: Color,
    underline: Color,
    modifier: Modifier,
}

impl Pen {
    const RESET: Pen = Pen {
        fg: Color::Reset,
        bg: Color::Reset,
        underline: Color::Reset,
        modifier: Modifier::empty(),
    };

    fn of(cell: &Cell) -> Pen {
        Pen {
            fg: cell.fg,
            bg: cell.bg,
            underline: cell.underline_color,
            modifier: cell.modifier,
        }
    }
}

/// The palette number of a named colour (ANSI order: black, red, green, yellow, blue,
/// magenta, cyan, gray; then their light versions).
fn ansi_index(c: Color) -> Option<u8> {
    Some(match c {
        Color::Black => 0,
        Color::Red => 1,
        Color::Green => 2,
        Color::Yellow => 3,
        Color::Blue => 4,
        Color::Magenta => 5,
        Color::Cyan => 6,
        Color::Gray => 7,
        Color::DarkGray => 8,
        Color::LightRed => 9,
        Color::LightGreen => 10,
        Color::LightYellow => 11,
        Color::LightBlue => 12,
        Color::LightMagenta => 13,
        Color::LightCyan => 14,
        Color::White => 15,
        _ => return None,
    })
}

/// The SGR parameters that set colour `c`: `base` is 30 for the foreground, 40 for the
/// background, 50 for the underline (which has no short codes).
fn color_params(c: Color, base: u8, out: &mut Vec<String>) {
    let extended = base + 8;
    match (c, ansi_index(c)) {
        (Color::Reset, _) => out.push((base + 9).to_string()),
        (_, Some(n)) if base != 50 && n < 8 => out.push((base + n).to_string()),
        (_, Some(n)) if base != 50 => out.push((base + 60 + n - 8).to_string()),
        (_, Some(n)) | (Color::Indexed(n), _) => out.push(format!("{extended};5;{n}")),
        (Color::Rgb(r, g, b), _) => out.push(format!("{extended};2;{r};{g};{b}")),
        _ => out.push((base + 9).to_string()),
    }
}

/// Attributes and the SGR numbers that set them (bold and dim are both unset by 22,
/// the two blinks by 25).
const ATTRIBUTES: [(Modifier, u8, u8); 9] = [
    (Modifier::BOLD, 1, 22),
    (Modifier::DIM, 2, 22),
    (Modifier::ITALIC, 3, 23),
    (Modifier::UNDERLINED, 4, 24),
    (Modifier::SLOW_BLINK, 5, 25),
    (Modifier::RAPID_BLINK, 6, 25),
    (Modifier::REVERSED, 7, 27),
    (Modifier::HIDDEN, 8, 28),
    (Modifier::CROSSED_OUT, 9, 29),
];

/// `ESC[…m` taking the terminal from `from` to `to`, or nothing when they are the same.
fn style_change(from: Pen, to: Pen, out: &mut Vec<u8>) {
    let mut params: Vec<String> = Vec::new();
    let removed = from.modifier - to.modifier;
    let mut unset: Vec<u8> = Vec::new();
    let mut set = to.modifier - from.modifier;
    for (m, _, off) in ATTRIBUTES {
        if removed.contains(m) && !unset.contains(&off) {
            unset.push(off);
        }
    }
    for off in &unset {
        params.push(off.to_string());
        // What the same code unset but `to` keeps is set again.
        for (m, _, o) in ATTRIBUTES {
            if o == *off && to.modifier.contains(m) {
                set |= m;
            }
        }
    }
    for (m, on, _) in ATTRIBUTES {
        if set.contains(m) {
            params.push(on.to_string());
        }
    }
    if from.fg != to.fg {
        color_params(to.fg, 30, &mut params);
    }
    if from.bg != to.bg {
        color_params(to.bg, 40, &mut params);
    }
    if from.underline != to.underline {
        color_params(to.underline, 50, &mut params);
    }
    if !params.is_empty() {
        out.extend_from_slice(format!("\x1b[{}m", params.join(";")).as_bytes());
    }
}

/// The shortest sequence moving the cursor from `from` (if known) to `(x, y)`.
fn cursor_move(from: Option<(u16, u16)>, x: u16, y: u16, out: &mut Vec<u8>) {
    let absolute = if x == 0 {
        format!("\x1b[{}H", u32::from(y) + 1)
    } else {
        format!("\x1b[{};{}H", u32::from(y) + 1, u32::from(x) + 1)
    };
    let along = match from {
        Some((fx, fy)) if fy == y && x > fx => Some(match x - fx {
            1 => "\x1b[C".to_string(),
            n => format!("\x1b[{n}C"),
        }),
        _ => None,
    };
    let shortest = match along {
        Some(a) if a.len() < absolute.len() => a,
        _ => absolute,
    };
    out.extend_from_slice(shortest.as_bytes());
}

/// The bytes drawing `cells` (in order) on a terminal whose pen is reset.
fn encode<'a>(cells: impl Iterator<Item = (u16, u16, &'a Cell)>) -> Vec<u8> {
    let mut out = Vec::new();
    let mut pen = Pen::RESET;
    let mut cursor: Option<(u16, u16)> = None;
    for (x, y, cell) in cells {
        if cursor != Some((x, y)) {
            cursor_move(cursor, x, y, &mut out);
        }
        let next = Pen::of(cell);
        style_change(pen, next, &mut out);
        pen = next;
        let symbol = cell.symbol();
        out.extend_from_slice(symbol.as_bytes());
        // After a wide symbol, or at the right edge, the terminal's idea of the cursor
        // may differ from ours: the next cell moves there absolutely.
        cursor = (symbol.width() == 1).then(|| (x.saturating_add(1), y));
    }
    if pen != Pen::RESET {
        out.extend_from_slice(b"\x1b[0m");
    }
    out
}

/// Crossterm's terminal on `W`, cells drawn with the shortest sequences.
pub struct ShortCodes<W: Write> {
    inner: CrosstermBackend<W>,
}

impl<W: Write> ShortCodes<W> {
    pub fn new(writer: W) -> Self {
        ShortCodes {
            inner: CrosstermBackend::new(writer),
        }
    }

    /// The writer the bytes go to.
    pub fn writer_mut(&mut self) -> &mut W {
        self.inner.writer_mut()
    }
}

impl<W: Write> Backend for ShortCodes<W> {
    type Error = io::Error;

    fn draw<'a, I>(&mut self, content: I) -> io::Result<()>
    where
        I: Iterator<Item = (u16, u16, &'a Cell)>,
    {
        let bytes = encode(content);
        self.inner.write_all(&bytes)
    }

    fn append_lines(&mut self, n: u16) -> io::Result<()> {
        self.inner.append_lines(n)
    }

    fn hide_cursor(&mut self) -> io::Result<()> {
        self.inner.hide_cursor()
    }

    fn show_cursor(&mut self) -> io::Result<()> {
        self.inner.show_cursor()
    }

    fn get_cursor_position(&mut self) -> io::Result<Position> {
        self.inner.get_cursor_position()
    }

    fn set_cursor_position<P: Into<Position>>(&mut self, position: P) -> io::Result<()> {
        self.inner.set_cursor_position(position)
    }

    fn clear(&mut self) -> io::Result<()> {
        self.inner.clear()
    }

    fn clear_region(&mut self, clear_type: ClearType) -> io::Result<()> {
        self.inner.clear_region(clear_type)
    }

    fn size(&self) -> io::Result<Size> {
        self.inner.size()
    }

    fn window_size(&mut self) -> io::Result<WindowSize> {
        self.inner.window_size()
    }

    fn flush(&mut self) -> io::Result<()> {
        Backend::flush(&mut self.inner)
    }
}

/// Escape sequences queued around a draw (synchronized updates) go straight through.
impl<W: Write> Write for ShortCodes<W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.inner.write(buf)
    }

    fn flush(&mut self) -> io::Result<()> {
        Write::flush(&mut self.inner)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::style::Style;

    fn styled(symbol: &str, style: Style) -> Cell {
        let mut c = Cell::EMPTY;
        c.set_symbol(symbol).set_style(style);
        c
    }

    fn text(cells: &[(u16, u16, Cell)]) -> String {
        String::from_utf8(encode(cells.iter().map(|(x, y, c)| (*x, *y, c)))).unwrap()
    }

    #[test]
    fn basic_colours_take_their_short_codes() {
        let red = styled("a", Style::new().fg(Color::Red));
        let bright = styled("b", Style::new().fg(Color::LightCyan).bg(Color::Blue));
        let cells = [(0, 0, red), (1, 0, bright)];
        assert_eq!(text(&cells), "\x1b[1H\x1b[31ma\x1b[96;44mb\x1b[0m");
        let indexed = styled("c", Style::new().fg(Color::Indexed(200)));
        assert_eq!(text(&[(4, 2, indexed)]), "\x1b[3;5H\x1b[38;5;200mc\x1b[0m");
    }

    #[test]
    fn bold_off_keeps_dim() {
        let both = styled(
            "a",
            Style::new().add_modifier(Modifier::BOLD | Modifier::DIM),
        );
        let dim = styled("b", Style::new().add_modifier(Modifier::DIM));
        let plain = styled("c", Style::new());
        let cells = [(0, 0, both), (1, 0, dim), (2, 0, plain)];
        assert_eq!(text(&cells), "\x1b[1H\x1b[1;2ma\x1b[22;2mb\x1b[22mc");
    }

    #[test]
    fn moves_along_a_row_are_relative() {
        let (a, b) = (styled("a", Style::new()), styled("b", Style::new()));
        let cells = [(3, 9, a.clone()), (20, 9, b), (0, 10, a)];
        assert_eq!(text(&cells), "\x1b[10;4Ha\x1b[16Cb\x1b[11Ha");
        // After a wide character the next cell is placed absolutely.
        let wide = styled("界", Style::new());
        let cells = [(0, 0, wide), (2, 0, styled("x", Style::new()))];
        assert_eq!(text(&cells), "\x1b[1H界\x1b[1;3Hx");
    }
}
