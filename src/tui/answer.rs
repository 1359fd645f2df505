//! The answer being typed: one line, or a grid of cells for a matrix answer; its live
//! interpretation ("interpreted as …"), and what became of the last submission.

use super::editor::{EditOp, Editor};
use super::formula::{Glyphs, bracket_rows, echo, echo_inline};
use crate::check::Verdict;
use crate::expr::names::resolve;
use crate::expr::say::say;
use crate::expr::{ExprKind, parse};
use crate::text::Said;
use crate::text::answer as t;

/// A grid of cells, each holding one entry's expression.
#[derive(Debug, Clone)]
pub struct Grid {
    /// Rows of the matrix.
    pub rows: usize,
    /// Columns of the matrix.
    pub cols: usize,
    /// The cells, row by row.
    pub cells: Vec<Editor>,
    /// The cell being typed in.
    pub current: usize,
}

impl Grid {
    /// An empty `rows x cols` grid.
    pub fn new(rows: usize, cols: usize) -> Self {
        Grid {
            rows,
            cols,
            cells: vec![Editor::new(); rows * cols],
            current: 0,
        }
    }

    /// Moves `by` cells in reading order, wrapping around.
    pub fn step(&mut self, by: i32) {
        let n = self.cells.len().max(1) as i64;
        self.current = (self.current as i64 + i64::from(by)).rem_euclid(n) as usize;
    }

    /// Moves `by` rows, staying in the column, wrapping around.
    pub fn step_row(&mut self, by: i32) {
        let cols = self.cols.max(1) as i64;
        self.step((i64::from(by) * cols).clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32);
    }

    /// The cell being typed in.
    pub fn current_mut(&mut self) -> Option<&mut Editor> {
        self.cells.get_mut(self.current)
    }

    /// The matrix as one expression, or the first empty cell as (row, column).
    pub fn text(&self) -> Result<String, (usize, usize)> {
        let mut rows = Vec::new();
        for r in 0..self.rows {
            let mut row = Vec::new();
            for c in 0..self.cols {
                let cell = self
                    .cells
                    .get(r * self.cols + c)
                    .map_or("", Editor::value)
                    .trim();
                if cell.is_empty() {
                    return Err((r, c));
                }
                row.push(cell.to_string());
            }
            rows.push(format!("[{}]", row.join(", ")));
        }
        Ok(format!("[{}]", rows.join(", ")))
    }

    /// Fills the cells from a typed matrix of the grid's shape; false if it is not one.
    pub fn fill_from(&mut self, text: &str) -> bool {
        let Ok(e) = parse(text) else { return false };
        let ExprKind::List(rows) = &e.kind else {
            return false;
        };
        let mut cells = Vec::new();
        for row in rows {
            let ExprKind::List(items) = &row.kind else {
                return false;
            };
            if items.len() != self.cols {
                return false;
            }
            for item in items {
                cells.push(
                    text.get(item.span.start..item.span.end)
                        .unwrap_or("")
                        .to_string(),
                );
            }
        }
        if rows.len() != self.rows {
            return false;
        }
        for (cell, t) in self.cells.iter_mut().zip(cells) {
            cell.set(&t);
        }
        true
    }
}

/// What the answer typed so far reads as.
#[derive(Debug, Clone, PartialEq)]
pub enum Interpretation {
    /// Nothing typed.
    Empty,
    /// The parse, printed for a reader (several lines for a matrix).
    Parsed(Vec<String>),
    /// Why it does not parse, in every language.
    Error(Said),
}

/// The state of one exercise's answer entry.
#[derive(Debug, Clone)]
pub struct Answer {
    /// The grid, when the expected answer is a matrix.
    pub grid: Option<Grid>,
    /// Typing in the grid (else on one line).
    pub use_grid: bool,
    /// The one-line answer.
    pub line: Editor,
    /// The live reading of what is typed.
    pub interpretation: Interpretation,
    /// Per grid cell: it does not parse.
    pub cell_errors: Vec<bool>,
    /// The verdict on the last submission.
    pub verdict: Option<Verdict>,
    /// How many hints are shown.
    pub hints_shown: usize,
    /// The solution is shown.
    pub solution_shown: bool,
    /// The exercise is solved (now or in an earlier session).
    pub solved: bool,
    /// The names the step defines (params, defs, given data, the answer's variables): the
    /// echo reads `θx` as `θ_x` and `xz` as `x·z` against them, as the judge does.
    pub names: Vec<String>,
    /// How names of the line were read against [`Answer::names`] ("'θx' is read as θ_x").
    pub read_as: Vec<Said>,
    /// What is typed was graded: the line, then each cell. Typing into a graded line or
    /// cell starts it afresh (the old answer stays under ↑), so that nothing typed is
    /// appended to an old answer; a move or a deletion there edits it instead.
    graded: Vec<bool>,
}

impl Answer {
    /// A fresh answer; `grid` is the matrix shape when the answer is a matrix.
    pub fn new(grid: Option<(usize, usize)>) -> Self {
        Answer {
            grid: grid.map(|(r, c)| Grid::new(r, c)),
            use_grid: grid.is_some(),
            line: Editor::new(),
            interpretation: Interpretation::Empty,
            cell_errors: Vec::new(),
            verdict: None,
            hints_shown: 0,
            solution_shown: false,
            solved: false,
            names: Vec::new(),
            read_as: Vec::new(),
            graded: Vec::new(),
        }
    }

    /// What is typed was just graded: the next text typed into the line, or into a cell,
    /// replaces it there.
    pub fn mark_graded(&mut self) {
        let cells = self.grid.as_ref().map_or(0, |g| g.cells.len());
        self.graded = vec![true; 1 + cells];
    }

    /// The index into `graded` of the editor keys go to: 0 the line, 1 + i cell i.
    fn graded_index(&self) -> usize {
        match (&self.grid, self.use_grid) {
            (Some(g), true) if !g.cells.is_empty() => 1 + g.current.min(g.cells.len() - 1),
            _ => 0,
        }
    }

    /// Before an edit at the keys' editor: text typed into a graded line or cell replaces
    /// it; any edit there ends its graded state.
    fn before_edit(&mut self, inserts: bool) {
        let i = self.graded_index();
        if self.graded.get(i).copied().unwrap_or(false) {
            if inserts {
                self.editor_mut().clear();
            }
            self.graded[i] = false;
        }
    }

    /// The editor keys go to: the current cell, or the line.
    pub fn editor_mut(&mut self) -> &mut Editor {
        match (&mut self.grid, self.use_grid) {
            (Some(g), true) if !g.cells.is_empty() => {
                let i = g.current.min(g.cells.len() - 1);
                &mut g.cells[i]
            }
            _ => &mut self.line,
        }
    }

    /// Whether a grid is shown and every cell is empty.
    fn grid_is_empty(&self) -> bool {
        self.use_grid
            && self
                .grid
                .as_ref()
                .is_some_and(|g| g.cells.iter().all(|c| c.value().is_empty()))
    }

    /// Applies an edit and refreshes the interpretation. A `[` typed into an empty grid
    /// starts a whole matrix on one line instead (a cell holds a number, never a list).
    pub fn edit(&mut self, op: EditOp, glyphs: Glyphs) {
        let before = self.snapshot();
        self.before_edit(matches!(op, EditOp::Insert(_)));
        if op == EditOp::Insert('[') && self.grid_is_empty() {
            self.use_grid = false;
        }
        self.editor_mut().apply(op);
        self.refresh(glyphs);
        self.forget_if_changed(&before);
    }

    /// Inserts pasted text. A whole matrix of the grid's shape pasted into the grid fills
    /// its cells; other text starting with `[` pasted into an empty grid goes on one line.
    pub fn paste(&mut self, text: &str, glyphs: Glyphs) {
        let before = self.snapshot();
        self.before_edit(true);
        self.paste_text(text, glyphs);
        self.forget_if_changed(&before);
    }

    fn paste_text(&mut self, text: &str, glyphs: Glyphs) {
        let empty = self.grid_is_empty();
        if let (Some(g), true) = (&mut self.grid, self.use_grid) {
            if g.fill_from(text) {
                self.refresh(glyphs);
                return;
            }
            if empty && text.trim_start().starts_with('[') {
                self.use_grid = false;
            }
        }
        self.editor_mut().paste(text);
        self.refresh(glyphs);
    }

    /// Switches between the grid and the line, carrying what was typed across when it fits.
    pub fn toggle_grid(&mut self, glyphs: Glyphs) {
        self.graded.clear();
        let Some(grid) = &mut self.grid else { return };
        if self.use_grid {
            if let Ok(text) = grid.text() {
                self.line.set(&text);
            }
        } else {
            grid.fill_from(self.line.value());
        }
        self.use_grid = !self.use_grid;
        self.refresh(glyphs);
    }

    /// The text to judge, or why there is nothing to judge yet. A grid with only its
    /// first cell filled holds a whole answer (`rot_z(theta)`, a matrix, a quaternion).
    pub fn submission(&self) -> Result<String, Said> {
        match (&self.grid, self.use_grid) {
            (Some(g), true) if only_first_cell(g) => {
                Ok(g.cells.first().map_or("", Editor::value).trim().to_string())
            }
            (Some(g), true) => g
                .text()
                .map_err(|(r, c)| t::CELL_EMPTY.with(&[("row", &(r + 1)), ("col", &(c + 1))])),
            _ if self.line.value().trim().is_empty() => Err(t::TYPE_AN_ANSWER_FIRST.said()),
            _ => Ok(self.line.value().to_string()),
        }
    }

    /// Everything typed, line and cells, to tell an edit that changed it from a move.
    fn typed(&self) -> Vec<&str> {
        let cells = self.grid.iter().flat_map(|g| g.cells.iter());
        std::iter::once(&self.line)
            .chain(cells)
            .map(Editor::value)
            .collect()
    }

    /// A "not graded" verdict was about the text as it was: once the text changes, the
    /// new echo replaces it (a graded verdict stays, the record of the last try).
    fn forget_if_changed(&mut self, before: &[String]) {
        let invalid = self
            .verdict
            .as_ref()
            .is_some_and(|v| v.status == crate::check::Status::Invalid);
        if invalid && self.typed() != before {
            self.verdict = None;
        }
    }

    /// A copy of what is typed, for [`Answer::forget_if_changed`].
    fn snapshot(&self) -> Vec<String> {
        self.typed().into_iter().map(str::to_string).collect()
    }

    /// Puts an entry of the history on the line.
    pub fn recall(&mut self, text: &str, glyphs: Glyphs) {
        let before = self.snapshot();
        // Recalled to be edited: typing goes into it.
        if let Some(g) = self.graded.first_mut() {
            *g = false;
        }
        self.line.set(text);
        self.refresh(glyphs);
        self.forget_if_changed(&before);
    }

    /// Recomputes the interpretation and the cells in error from what is typed.
    pub fn refresh(&mut self, glyphs: Glyphs) {
        match (&self.grid, self.use_grid) {
            (Some(g), true) => {
                let (interp, errors) = grid_interpretation(g, glyphs);
                self.interpretation = interp;
                self.cell_errors = errors;
            }
            _ => {
                self.cell_errors.clear();
                self.read_as.clear();
                let text = self.line.value();
                self.interpretation = if text.trim().is_empty() {
                    Interpretation::Empty
                } else {
                    match parse(text) {
                        Ok(e) => {
                            let names: Vec<&str> = self.names.iter().map(String::as_str).collect();
                            let (e, read) = resolve(text, &e, &names);
                            self.read_as = read;
                            Interpretation::Parsed(echo(&e, glyphs))
                        }
                        Err(e) => {
                            let at = text.get(..e.span.start).map_or(0, |s| s.chars().count()) + 1;
                            Interpretation::Error(say(
                                t::AT_CHARACTER,
                                &[("n", &at)],
                                &[("message", &e.message)],
                            ))
                        }
                    }
                };
            }
        }
    }
}

/// Whether the first cell alone holds text.
fn only_first_cell(g: &Grid) -> bool {
    let mut cells = g.cells.iter().map(|c| c.value().trim().is_empty());
    cells.next() == Some(false) && cells.all(|empty| empty)
}

fn grid_interpretation(g: &Grid, glyphs: Glyphs) -> (Interpretation, Vec<bool>) {
    let mut errors = vec![false; g.cells.len()];
    let mut first_error = None;
    let mut printed = Vec::new();
    for (i, cell) in g.cells.iter().enumerate() {
        let text = cell.value().trim();
        if text.is_empty() {
            printed.push("?".to_string());
            continue;
        }
        match parse(text) {
            Ok(e) => printed.push(echo_inline(&e, glyphs)),
            Err(e) => {
                errors[i] = true;
                printed.push("?".to_string());
                let cols = g.cols.max(1);
                first_error.get_or_insert(say(
                    t::CELL_ERROR,
                    &[("row", &(i / cols + 1)), ("col", &(i % cols + 1))],
                    &[("message", &e.message)],
                ));
            }
        }
    }
    if let Some(message) = first_error {
        return (Interpretation::Error(message), errors);
    }
    if g.cells.iter().all(|c| c.value().trim().is_empty()) {
        return (Interpretation::Empty, errors);
    }
    let rows: Vec<Vec<String>> = printed
        .chunks(g.cols.max(1))
        .map(<[String]>::to_vec)
        .collect();
    (Interpretation::Parsed(bracket_rows(&rows, glyphs)), errors)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn typed(a: &mut Answer, s: &str) {
        for c in s.chars() {
            a.edit(EditOp::Insert(c), Glyphs::Unicode);
        }
    }

    #[test]
    fn a_line_is_echoed_as_it_is_read() {
        let mut a = Answer::new(None);
        assert_eq!(
            a.submission().map_err(|e| e.en().to_string()),
            Err("type an answer first".into())
        );
        typed(&mut a, "2*theta^2");
        assert_eq!(
            a.interpretation,
            Interpretation::Parsed(vec!["2·θ²".into()])
        );
        // An implicit product is echoed with its `·`, as it was read.
        let mut b = Answer::new(None);
        typed(&mut b, "2xz + 3π/4");
        assert_eq!(
            b.interpretation,
            Interpretation::Parsed(vec!["2·xz + 3·π/4".into()])
        );
        let mut c = Answer::new(None);
        c.names = vec!["theta_x".into(), "x".into(), "z".into()];
        typed(&mut c, "2θx + xz");
        assert_eq!(
            c.interpretation,
            Interpretation::Parsed(vec!["2·θ_x + x*z".into()])
        );
        let read: Vec<&str> = c.read_as.iter().map(Said::en).collect();
        assert_eq!(read, ["'θx' is read as θ_x", "'xz' is read as x·z"]);
        typed(&mut a, " +");
        assert!(
            matches!(&a.interpretation, Interpretation::Error(m) if m.en().contains("at character")
                && m.get(crate::text::Lang::Ko).contains("번째 문자"))
        );
        assert_eq!(a.submission(), Ok("2*theta^2 +".into()));
    }

    #[test]
    fn a_grid_collects_cells_and_names_the_empty_one() {
        let mut a = Answer::new(Some((2, 2)));
        typed(&mut a, "rot_z(30deg)");
        assert_eq!(
            a.submission(),
            Ok("rot_z(30deg)".into()),
            "a whole answer in the first cell"
        );
        a.edit(EditOp::DeleteToStart, Glyphs::Unicode);
        typed(&mut a, "cos(30deg)");
        for s in ["-1/2", "1/2"] {
            if let Some(g) = &mut a.grid {
                g.step(1);
            }
            typed(&mut a, s);
        }
        let empty = a.submission().unwrap_err();
        assert_eq!(
            empty.en(),
            "row 2, column 2 is empty: fill every cell (Tab moves on)"
        );
        assert!(
            empty
                .get(crate::text::Lang::Ko)
                .starts_with("2행 2열이 비어 있습니다")
        );
        let Interpretation::Parsed(lines) = &a.interpretation else {
            panic!("parsed")
        };
        assert_eq!(lines, &["⎡ cos(30°)  −1/2 ⎤", "⎣      1/2     ? ⎦"]);
        if let Some(g) = &mut a.grid {
            g.step(1);
        }
        typed(&mut a, "0.866+");
        assert_eq!(a.cell_errors, vec![false, false, false, true]);
        a.edit(EditOp::Backspace, Glyphs::Unicode);
        assert_eq!(
            a.submission(),
            Ok("[[cos(30deg), -1/2], [1/2, 0.866]]".into())
        );
        a.toggle_grid(Glyphs::Unicode);
        assert!(!a.use_grid);
        assert_eq!(a.line.value(), "[[cos(30deg), -1/2], [1/2, 0.866]]");
        a.line.set("[[1, 2], [3, 4]]");
        a.toggle_grid(Glyphs::Unicode);
        assert_eq!(a.submission(), Ok("[[1, 2], [3, 4]]".into()));
    }

    #[test]
    fn a_whole_matrix_can_be_typed_or_pasted_into_the_grid() {
        let mut a = Answer::new(Some((2, 2)));
        a.paste("[[1, 2], [3, 4]]", Glyphs::Unicode);
        assert!(a.use_grid);
        assert_eq!(a.submission(), Ok("[[1, 2], [3, 4]]".into()));
        let mut a = Answer::new(Some((2, 2)));
        typed(&mut a, "[[1, 2], [3, 4]]");
        assert!(!a.use_grid);
        assert_eq!(a.submission(), Ok("[[1, 2], [3, 4]]".into()));
        let mut a = Answer::new(Some((2, 2)));
        a.paste("[[1, 2, 3]]", Glyphs::Unicode);
        assert!(!a.use_grid, "a matrix of another shape goes on one line");
    }

    #[test]
    fn typing_after_a_graded_answer_starts_a_new_one_and_moves_edit_the_old() {
        let mut a = Answer::new(None);
        typed(&mut a, "2*x");
        a.mark_graded();
        typed(&mut a, "3*x");
        assert_eq!(a.line.value(), "3*x", "typed text is never appended");
        a.mark_graded();
        a.edit(EditOp::Backspace, Glyphs::Unicode);
        typed(&mut a, "y");
        assert_eq!(a.line.value(), "3*y", "a deletion edits the old answer");
        a.mark_graded();
        a.paste("4*x", Glyphs::Unicode);
        assert_eq!(a.line.value(), "4*x", "a paste too starts afresh");
        a.mark_graded();
        a.recall("5*x", Glyphs::Unicode);
        typed(&mut a, "+1");
        assert_eq!(a.line.value(), "5*x+1", "an answer put back is edited");
        // In a grid, cell by cell: typing into a graded cell replaces that cell only.
        let mut g = Answer::new(Some((1, 2)));
        typed(&mut g, "1");
        if let Some(grid) = &mut g.grid {
            grid.step(1);
        }
        typed(&mut g, "2");
        g.mark_graded();
        typed(&mut g, "7");
        assert_eq!(g.submission(), Ok("[[1, 7]]".into()));
    }

    #[test]
    fn grid_moves_wrap_around() {
        let mut g = Grid::new(4, 4);
        g.step(-1);
        assert_eq!(g.current, 15);
        g.step_row(1);
        assert_eq!(g.current, 3);
        g.step_row(-1);
        assert_eq!(g.current, 15);
        let mut empty = Grid::new(0, 0);
        empty.step(3);
        empty.step_row(-2);
        assert!(empty.current_mut().is_none());
    }
}
