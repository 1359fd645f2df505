//! A backend wrapper that writes fewer bytes per update over slow links.
//!
//! ratatui sends the backend only the cells that changed, and the cursor must move
//! before every cell that does not follow the last one written (`ESC[nC` along a row,
//! 3–5 bytes, see `ShortCodes`; `CrosstermBackend` writes `ESC[row;colH`, 6–10). When a number changes from `0.866` to `0.867`, or a Braille wireframe
//! turns, the changed cells come in short runs with short unchanged gaps between them, and
//! most of the bytes are cursor moves. This wrapper keeps a copy of what is on the screen
//! (as ratatui believes it: blank after every clear, then every cell drawn) and, where a gap
//! is cheaper to write again than to jump over, writes its unchanged cells instead of the
//! move. The screen ends up the same, cell for cell; only the byte stream is shorter.
//!
//! A gap is written only when every cell in it is one column wide, has the same style as
//! the cell written just before it (so no colour or attribute sequence is added), and its
//! symbols take fewer bytes than the cursor move they replace.
//!
//! And a blank cell is written in the style of the cell before it where that looks the
//! same (a space shows its background, underline, strike-through and reversal, but not its
//! colour, bold, dim or italic): a Braille object in bold leaving a cell does not cost
//! "bold off, space, bold on".
//!
//! And the runs of adjacent cells, each of which costs one cursor move whatever the order,
//! are written grouped by style: a row holding cyan numbers on the left and a bold
//! wireframe on the right no longer switches colour twice per row.

use std::collections::{HashMap, VecDeque};
use std::io::{self, Write};
use std::ops::Range;

use ratatui::backend::{Backend, ClearType, WindowSize};
use ratatui::buffer::{Cell, CellDiffOption};
use ratatui::layout::{Position, Size};
use ratatui::style::{Modifier, Style};
use unicode_width::UnicodeWidthStr;

/// The cells on the screen, row by row; a cell never drawn since the last clear is blank.
#[derive(Debug, Default)]
struct Screen {
    rows: Vec<Vec<Cell>>,
}

impl Screen {
    fn get(&self, x: u16, y: u16) -> &Cell {
        self.rows
            .get(usize::from(y))
            .and_then(|r| r.get(usize::from(x)))
            .unwrap_or(&Cell::EMPTY)
    }

    /// A cell drawn at `(x, y)`; the cells a wide one covers are blank, as in ratatui's
    /// buffer (ratatui sends them no more, and the terminal shows the wide one there).
    fn set(&mut self, x: u16, y: u16, cell: &Cell) {
        let (x, y) = (usize::from(x), usize::from(y));
        let width = cell.symbol().width().max(1);
        if self.rows.len() <= y {
            self.rows.resize_with(y + 1, Vec::new);
        }
        let row = &mut self.rows[y];
        if row.len() < x + width {
            row.resize(x + width, Cell::EMPTY);
        }
        row[x] = cell.clone();
        row[x + 1..x + width].fill(Cell::EMPTY);
    }
}

/// Bytes of the move over a gap of `cells` along a row, as `ShortCodes` writes it:
/// `ESC[C`, or `ESC[nC`.
fn move_bytes(cells: usize) -> usize {
    if cells == 1 {
        3
    } else {
        3 + cells.to_string().len()
    }
}

/// A cell that takes exactly one column and is drawn as is.
fn narrow(cell: &Cell) -> bool {
    cell.diff_option == CellDiffOption::None && cell.symbol().width() == 1
}

/// Attributes that show on a blank cell.
const SEEN_ON_BLANK: Modifier = Modifier::UNDERLINED
    .union(Modifier::REVERSED)
    .union(Modifier::CROSSED_OUT);

/// `cell` as it may be written right after `last` without looking different: a blank
/// takes `last`'s colour and bold/dim/italic (none of which shows on a space) when its
/// background matches and neither shows lines or reversal; any other cell is itself.
fn as_written(cell: &Cell, last: &Cell) -> Cell {
    let blank = cell.symbol() == " "
        && cell.bg == last.bg
        && !cell.modifier.intersects(SEEN_ON_BLANK)
        && !last.modifier.intersects(SEEN_ON_BLANK)
        && narrow(cell);
    if blank {
        let mut c = last.clone();
        c.set_symbol(" ");
        c
    } else {
        cell.clone()
    }
}

/// Whether to write `gap` (the unchanged cells between `last`, written just before, and
/// the next changed cell) rather than move the cursor over it: each cell one column wide
/// and, as written, in `last`'s style, in fewer bytes than the move.
fn worth_writing(last: &Cell, gap: &[&Cell]) -> bool {
    let bytes: usize = gap.iter().map(|c| c.symbol().len()).sum();
    narrow(last)
        && bytes < move_bytes(gap.len())
        && gap
            .iter()
            .all(|c| narrow(c) && as_written(c, last).style() == last.style())
}

/// The cells to write, in ratatui's order (row by row), with the gaps worth writing
/// filled in from `screen`.
fn gap_filled<'a>(
    changed: &[(u16, u16, &'a Cell)],
    screen: &'a Screen,
) -> Vec<(u16, u16, &'a Cell)> {
    let mut plan: Vec<(u16, u16, &Cell)> = Vec::with_capacity(changed.len());
    for &(x, y, cell) in changed {
        if let Some(&(lx, ly, last)) = plan.last()
            && ly == y
            && x > lx.saturating_add(1)
        {
            let gap: Vec<&Cell> = (lx + 1..x).map(|gx| screen.get(gx, y)).collect();
            if worth_writing(last, &gap) {
                plan.extend((lx + 1..x).zip(gap).map(|(gx, c)| (gx, y, c)));
            }
        }
        plan.push((x, y, cell));
    }
    plan
}

/// The plan cut into runs of adjacent cells on one row: each run costs one cursor move,
/// in whatever order the runs are written.
fn runs(plan: &[(u16, u16, &Cell)]) -> Vec<Range<usize>> {
    let mut out: Vec<Range<usize>> = Vec::new();
    for (i, &(x, y, _)) in plan.iter().enumerate() {
        match out.last_mut() {
            Some(run) if i > 0 && plan[i - 1].1 == y && plan[i - 1].0.checked_add(1) == Some(x) => {
                run.end = i + 1
            }
            _ => out.push(i..i + 1),
        }
    }
    out
}

/// The style a run is entered with and the one it is left in: its first and last cells
/// that are not blanks (a blank can take any colour, see `as_written`).
fn ends(run: &[(u16, u16, &Cell)]) -> (Style, Style) {
    let inked = |c: &&(u16, u16, &Cell)| c.2.symbol() != " ";
    let first = run.iter().find(inked).unwrap_or(&run[0]).2.style();
    let last = run.iter().rev().find(inked).map_or(first, |c| c.2.style());
    (first, last)
}

/// The runs in the order to write them: after each run, the earliest run entered in the
/// style it was left in, else the earliest run left. Colour and attribute sequences are
/// then written once per style met, not once per row and panel.
fn style_order(plan: &[(u16, u16, &Cell)], runs: &[Range<usize>]) -> Vec<usize> {
    let ends: Vec<(Style, Style)> = runs.iter().map(|r| ends(&plan[r.clone()])).collect();
    let mut entered_in: HashMap<Style, VecDeque<usize>> = HashMap::new();
    for (i, (first, _)) in ends.iter().enumerate() {
        entered_in.entry(*first).or_default().push_back(i);
    }
    let mut written = vec![false; runs.len()];
    let mut order = Vec::with_capacity(runs.len());
    let mut earliest = 0;
    let mut style: Option<Style> = None;
    while order.len() < runs.len() {
        let same = style.and_then(|s| entered_in.get_mut(&s)).and_then(|q| {
            while q.front().is_some_and(|&i| written[i]) {
                q.pop_front();
            }
            q.pop_front()
        });
        let next = same.unwrap_or_else(|| {
            while written[earliest] {
                earliest += 1;
            }
            earliest
        });
        written[next] = true;
        order.push(next);
        style = Some(ends[next].1);
    }
    order
}

/// `B`, writing short unchanged gaps between changed cells instead of moving the cursor,
/// blanks in the style around them, and the runs of cells grouped by style.
#[derive(Debug)]
pub struct GapFilling<B> {
    inner: B,
    screen: Screen,
}

impl<B> GapFilling<B> {
    pub fn new(inner: B) -> Self {
        GapFilling {
            inner,
            screen: Screen::default(),
        }
    }

    /// The backend written to.
    pub fn inner_mut(&mut self) -> &mut B {
        &mut self.inner
    }
}

impl<B: Backend> Backend for GapFilling<B> {
    type Error = B::Error;

    fn draw<'a, I>(&mut self, content: I) -> Result<(), Self::Error>
    where
        I: Iterator<Item = (u16, u16, &'a Cell)>,
    {
        let changed: Vec<(u16, u16, &Cell)> = content.collect();
        let plan = gap_filled(&changed, &self.screen);
        let runs = runs(&plan);
        let mut written: Vec<(u16, u16, Cell)> = Vec::with_capacity(plan.len());
        for i in style_order(&plan, &runs) {
            for &(x, y, cell) in &plan[runs[i].clone()] {
                let cell = match written.last() {
                    Some((_, _, last)) => as_written(cell, last),
                    None => cell.clone(),
                };
                written.push((x, y, cell));
            }
        }
        self.inner
            .draw(written.iter().map(|(x, y, c)| (*x, *y, c)))?;
        for (x, y, cell) in changed {
            self.screen.set(x, y, cell);
        }
        Ok(())
    }

    fn append_lines(&mut self, n: u16) -> Result<(), Self::Error> {
        self.screen = Screen::default();
        self.inner.append_lines(n)
    }

    fn hide_cursor(&mut self) -> Result<(), Self::Error> {
        self.inner.hide_cursor()
    }

    fn show_cursor(&mut self) -> Result<(), Self::Error> {
        self.inner.show_cursor()
    }

    fn get_cursor_position(&mut self) -> Result<Position, Self::Error> {
        self.inner.get_cursor_position()
    }

    fn set_cursor_position<P: Into<Position>>(&mut self, position: P) -> Result<(), Self::Error> {
        self.inner.set_cursor_position(position)
    }

    /// ratatui blanks its copy of the screen after every clear; so does this one.
    fn clear(&mut self) -> Result<(), Self::Error> {
        self.screen = Screen::default();
        self.inner.clear()
    }

    fn clear_region(&mut self, clear_type: ClearType) -> Result<(), Self::Error> {
        self.screen = Screen::default();
        self.inner.clear_region(clear_type)
    }

    fn size(&self) -> Result<Size, Self::Error> {
        self.inner.size()
    }

    fn window_size(&mut self) -> Result<WindowSize, Self::Error> {
        self.inner.window_size()
    }

    fn flush(&mut self) -> Result<(), Self::Error> {
        self.inner.flush()
    }
}

/// Escape sequences queued around a draw (synchronized updates) go straight through.
impl<B: Write> Write for GapFilling<B> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.inner.write(buf)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.inner.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::style::{Color, Style};

    fn cell(symbol: &str) -> Cell {
        let mut c = Cell::EMPTY;
        c.set_symbol(symbol);
        c
    }

    #[test]
    fn runs_are_written_grouped_by_style() {
        let mut cyan = cell("0");
        cyan.set_style(Style::new().fg(Color::Cyan));
        let mut bold = cell("⣿");
        bold.set_style(Style::new().add_modifier(Modifier::BOLD));
        // Two rows, each: numbers at x 0..2, the wireframe at x 10..12.
        let plan: Vec<(u16, u16, &Cell)> = (0..2)
            .flat_map(|y| {
                let (cyan, bold) = (&cyan, &bold);
                (0..2)
                    .map(move |x| (x, y, cyan))
                    .chain((10..12).map(move |x| (x, y, bold)))
            })
            .collect();
        let runs = runs(&plan);
        assert_eq!(runs, vec![0..2, 2..4, 4..6, 6..8]);
        assert_eq!(style_order(&plan, &runs), vec![0, 2, 1, 3]);
    }

    #[test]
    fn a_move_along_the_row_is_three_bytes_and_the_digits() {
        assert_eq!(move_bytes(1), "\x1b[C".len());
        assert_eq!(move_bytes(12), "\x1b[12C".len());
    }

    #[test]
    fn short_gaps_of_the_same_style_are_written() {
        let (a, b) = (cell("0"), cell("."));
        assert!(worth_writing(&a, &[&b, &b, &b]));
        assert!(
            !worth_writing(&a, &[&b, &b, &b, &b]),
            "4 bytes, and so is ESC[4C"
        );
        // One Braille cell is 3 bytes, as much as `ESC[C`.
        let braille = cell("⣿");
        assert!(!worth_writing(&a, &[&braille]));
    }

    #[test]
    fn gaps_with_another_style_or_width_are_jumped() {
        let a = cell("0");
        let mut red = cell("1");
        red.set_style(Style::new().fg(Color::Red));
        assert!(!worth_writing(&a, &[&red]));
        assert!(!worth_writing(&a, &[&cell("界")]));
        assert!(!worth_writing(&cell("界"), &[&a]));
    }
}
