//! Drawing cells with the shortest escape sequences that say the same: the tutor's
//! backend under `GapFilling`.
//!
//! `CrosstermBackend` writes a colour as `ESC[38;5;1m` and resets fg, bg and background
//! before every colour change (`ESC[38;5;1;49m`), moves the cursor to an absolute
//! position (`ESC[12;45H`) and ends every draw with four resets. This backend writes:
//! - the sixteen basic colours as `30–37`, `90–97` (`40–47`, `100–107` for backgrounds),
//!   which 16-colour terminals know too, and only what changed, in one `ESC[…m` — or a
//!   reset and what the next cell has (`ESC[0;1m`, `ESC[m`) when that is shorter;
//! - the shortest move that lands on the next cell: absolute (`ESC[r;cH`, `ESC[rH`), or a
//!   move up or down (`ESC[B`, `ESC[nA`) and then along the row (`ESC[nC`, `ESC[nD`), to a
//!   column (`ESC[cG`) or to its start (`CR`);
//! - one `ESC[m` at the end of a draw, and only when something is left set.
//!
//! A relative move needs the cursor's exact place, and after a cell written in the
//! terminal's last column the cursor waits there (deferred wrap) instead of standing one
//! to its right. So the backend is told the width (`set_columns`): after a cell in the
//! last column, or a wide symbol (whose width terminals disagree on), the next cell is
//! placed absolutely. Not told the width, it moves relatively only to the right along the
//! row it just wrote on (no cell lies right of the last column).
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

/// The SGR parameters taking the terminal from `from` to `to`: each attribute unset and
/// set, each colour that differs.
fn change_params(from: Pen, to: Pen) -> Vec<String> {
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
    params
}

/// `ESC[…m` taking the terminal from `from` to `to`, or nothing when they are the same:
/// the changes, or a reset (`0`) and what `to` sets, whichever is shorter (`ESC[m` when
/// `to` sets nothing).
fn style_change(from: Pen, to: Pen, out: &mut Vec<u8>) {
    let changes = change_params(from, to);
    if changes.is_empty() {
        return;
    }
    let fresh = change_params(Pen::RESET, to);
    let sequence = |params: &[String]| format!("\x1b[{}m", params.join(";"));
    let changed = sequence(&changes);
    let reset = if fresh.is_empty() {
        "\x1b[m".to_string()
    } else {
        format!("\x1b[0;{}m", fresh.join(";"))
    };
    let shortest = if reset.len() < changed.len() {
        reset
    } else {
        changed
    };
    out.extend_from_slice(shortest.as_bytes());
}

/// `ESC[` `n` `letter`, `n` left out when it is 1.
fn relative(n: u16, letter: char) -> String {
    if n == 1 {
        format!("\x1b[{letter}")
    } else {
        format!("\x1b[{n}{letter}")
    }
}

/// The shortest sequence moving the cursor to `(x, y)` from `from`: where it is, when
/// known (`exact`: its column too; else only that no cell lies right of it on its row).
fn cursor_move(from: Option<(u16, u16)>, exact: bool, x: u16, y: u16, out: &mut Vec<u8>) {
    let absolute = if x == 0 {
        format!("\x1b[{}H", u32::from(y) + 1)
    } else {
        format!("\x1b[{};{}H", u32::from(y) + 1, u32::from(x) + 1)
    };
    let mut shortest = absolute;
    let mut consider = |candidate: String| {
        if candidate.len() < shortest.len() {
            shortest = candidate;
        }
    };
    match from {
        Some((fx, fy)) if exact => {
            let vertical = match y.cmp(&fy) {
                std::cmp::Ordering::Equal => String::new(),
                std::cmp::Ordering::Greater => relative(y - fy, 'B'),
                std::cmp::Ordering::Less => relative(fy - y, 'A'),
            };
            let along = match x.cmp(&fx) {
                std::cmp::Ordering::Equal => String::new(),
                std::cmp::Ordering::Greater => relative(x - fx, 'C'),
                std::cmp::Ordering::Less => relative(fx - x, 'D'),
            };
            let to_column = if x == 0 {
                "\r".to_string()
            } else {
                format!("\x1b[{}G", u32::from(x) + 1)
            };
            consider(format!("{vertical}{along}"));
            consider(format!("{vertical}{to_column}"));
        }
        Some((fx, fy)) if fy == y && x > fx => consider(relative(x - fx, 'C')),
        _ => {}
    }
    out.extend_from_slice(shortest.as_bytes());
}

/// The bytes drawing `cells` (in order) on a terminal `columns` wide (when known) whose
/// pen is reset.
fn encode<'a>(cells: impl Iterator<Item = (u16, u16, &'a Cell)>, columns: Option<u16>) -> Vec<u8> {
    let mut out = Vec::new();
    let mut pen = Pen::RESET;
    let mut cursor: Option<(u16, u16)> = None;
    let mut exact = false;
    for (x, y, cell) in cells {
        if cursor != Some((x, y)) {
            cursor_move(cursor, exact, x, y, &mut out);
        }
        let next = Pen::of(cell);
        style_change(pen, next, &mut out);
        pen = next;
        let symbol = cell.symbol();
        out.extend_from_slice(symbol.as_bytes());
        // After a wide symbol the terminal's idea of the cursor may differ from ours, and
        // after the last column it waits there: the next cell moves there absolutely.
        let after = x.saturating_add(1);
        let narrow = symbol.width() == 1;
        exact = narrow && columns.is_some_and(|c| after < c);
        let in_row = columns.is_none_or(|c| after < c);
        cursor = (narrow && in_row).then_some((after, y));
    }
    if pen != Pen::RESET {
        out.extend_from_slice(b"\x1b[m");
    }
    out
}

/// Crossterm's terminal on `W`, cells drawn with the shortest sequences.
pub struct ShortCodes<W: Write> {
    inner: CrosstermBackend<W>,
    /// The terminal's width, when told.
    columns: Option<u16>,
}

impl<W: Write> ShortCodes<W> {
    /// Drawing on `writer`, a terminal of unknown width.
    pub fn new(writer: W) -> Self {
        ShortCodes {
            inner: CrosstermBackend::new(writer),
            columns: None,
        }
    }

    /// From now on the terminal is `columns` wide (at least; the cells right of it are
    /// never drawn): relative moves may start from any column left of the last.
    pub fn set_columns(&mut self, columns: u16) {
        self.columns = Some(columns);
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
        let bytes = encode(content, self.columns);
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
        text_on(cells, None)
    }

    fn text_on(cells: &[(u16, u16, Cell)], columns: Option<u16>) -> String {
        String::from_utf8(encode(cells.iter().map(|(x, y, c)| (*x, *y, c)), columns)).unwrap()
    }

    #[test]
    fn basic_colours_take_their_short_codes() {
        let red = styled("a", Style::new().fg(Color::Red));
        let bright = styled("b", Style::new().fg(Color::LightCyan).bg(Color::Blue));
        let cells = [(0, 0, red), (1, 0, bright)];
        assert_eq!(text(&cells), "\x1b[1H\x1b[31ma\x1b[96;44mb\x1b[m");
        let indexed = styled("c", Style::new().fg(Color::Indexed(200)));
        assert_eq!(text(&[(4, 2, indexed)]), "\x1b[3;5H\x1b[38;5;200mc\x1b[m");
    }

    #[test]
    fn bold_off_keeps_dim_and_a_reset_is_taken_when_shorter() {
        let both = styled(
            "a",
            Style::new().add_modifier(Modifier::BOLD | Modifier::DIM),
        );
        let dim = styled("b", Style::new().add_modifier(Modifier::DIM));
        let plain = styled("c", Style::new());
        let cells = [(0, 0, both), (1, 0, dim), (2, 0, plain)];
        // `0;2` rather than `22;2`, `ESC[m` rather than `ESC[22m`.
        assert_eq!(text(&cells), "\x1b[1H\x1b[1;2ma\x1b[0;2mb\x1b[mc");
        let bold_red = styled(
            "d",
            Style::new()
                .fg(Color::Red)
                .bg(Color::Blue)
                .add_modifier(Modifier::BOLD),
        );
        let red = styled("e", Style::new().fg(Color::Red).bg(Color::Blue));
        assert_eq!(
            text(&[(0, 0, bold_red), (1, 0, red)]),
            "\x1b[1H\x1b[1;31;44md\x1b[22me\x1b[m"
        );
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

    #[test]
    fn on_a_terminal_of_known_width_moves_between_rows_are_relative() {
        let a = || styled("a", Style::new());
        let cells = [
            (130, 40, a()),
            (125, 41, a()),
            (128, 39, a()),
            (4, 39, a()),
            (0, 40, a()),
        ];
        // Down and 6 left; up 2 and 2 right; back to column 5 (`ESC[125D` would be three
        // bytes longer); down and to the row's start.
        assert_eq!(
            text_on(&cells, Some(200)),
            "\x1b[41;131Ha\x1b[B\x1b[6Da\x1b[2A\x1b[2Ca\x1b[5Ga\x1b[B\ra"
        );
        // Unknown width: the cursor may be waiting in the last column.
        assert_eq!(text(&cells[..2]), "\x1b[41;131Ha\x1b[42;126Ha");
        // After the last column the next cell is placed absolutely.
        let cells = [(199, 40, a()), (190, 41, a())];
        assert_eq!(text_on(&cells, Some(200)), "\x1b[41;200Ha\x1b[42;191Ha");
    }
}
