//! The matrix panel: a labelled scalar, vector, matrix, quaternion or bool in aligned
//! columns, with the entries that changed since the panel's previous value highlighted.
//!
//! Matrices are shown row-major (row 0 on top, `M[0][3]` is the x translation) whatever
//! glam stores; vectors are columns, as in `p' = M p`; quaternions are `<x, y, z, w>`.
//! Every number has [`DECIMALS`] decimals and is right-aligned in its column, so the
//! decimal points line up; NaN and infinities read [`UNDEFINED`].

mod number;
mod shown;

pub use number::{CHANGE_EPSILON, DECIMALS, UNDEFINED, format_number, number_changed};
pub use shown::{Entry, Layout, Shape};

use crate::expr::Value;

use crate::tui::formula::Glyphs;
use crate::tui::view::clip;
use ratatui::{
    buffer::Buffer,
    layout::Rect,
    style::{Color, Modifier, Style},
    text::{Line, Span},
    widgets::Widget,
};

/// Which characters draw the brackets of a grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Brackets {
    /// `⎡ ⎢ ⎣` on the left, `⎤ ⎥ ⎦` on the right.
    Unicode,
    /// `[ ]` on the first and last row, `| |` between.
    Ascii,
}

impl Brackets {
    /// The left and right bracket pieces for row `row` of `rows` (every grid has 3 or 4).
    fn pieces(self, row: usize, rows: usize) -> (&'static str, &'static str) {
        let last = rows.saturating_sub(1);
        match (self, row) {
            (Brackets::Unicode, 0) => ("⎡", "⎤"),
            (Brackets::Unicode, r) if r == last => ("⎣", "⎦"),
            (Brackets::Unicode, _) => ("⎢", "⎥"),
            (Brackets::Ascii, 0) => ("[", "]"),
            (Brackets::Ascii, r) if r == last => ("[", "]"),
            (Brackets::Ascii, _) => ("|", "|"),
        }
    }
}

/// The style of a changed entry: bold black on yellow (it reads on dark and light
/// backgrounds alike), or (without colours) bold reversed.
pub fn highlight_style(colors: bool) -> Style {
    if colors {
        Style::new()
            .fg(Color::Black)
            .bg(Color::Yellow)
            .add_modifier(Modifier::BOLD)
    } else {
        Style::new().add_modifier(Modifier::BOLD | Modifier::REVERSED)
    }
}

/// Each entry's text length: `-0.500` is 6, `0.500` is 5.
pub fn text_widths(value: &Value) -> Vec<usize> {
    value.entries().iter().map(|e| e.text().len()).collect()
}

/// Space between the columns of a grid.
const COLUMN_GAP: &str = "  ";

/// A labelled value; `previous` is what the same panel showed before, for highlighting.
#[derive(Debug, Clone, Copy)]
pub struct MatrixView<'a> {
    pub label: &'a str,
    pub value: &'a Value,
    pub previous: Option<&'a Value>,
    pub brackets: Brackets,
    pub colors: bool,
}

impl<'a> MatrixView<'a> {
    /// `label = value` with Unicode brackets, colours, and nothing highlighted.
    pub fn new(label: &'a str, value: &'a Value) -> Self {
        MatrixView {
            label,
            value,
            previous: None,
            brackets: Brackets::Unicode,
            colors: true,
        }
    }

    /// The panel as lines, for a paragraph or for [`Widget::render`]. The label
    /// (`label = `) stands on the middle row of a grid; the other rows are indented to match.
    pub fn lines(&self) -> Vec<Line<'static>> {
        self.lines_in(&[])
    }

    /// The lines with entry `i` at least `widths[i]` cells wide (right-aligned): given the
    /// widest each entry gets as the parameters turn (see `tui::reach`), the columns keep
    /// their places while the numbers change.
    pub fn lines_in(&self, widths: &[usize]) -> Vec<Line<'static>> {
        let entries = self.value.entries();
        let changed = self.value.changed_entries(self.previous);
        let highlight = highlight_style(self.colors);
        let span = |i: usize, text: String| {
            if changed.get(i).copied().unwrap_or(false) {
                Span::styled(text, highlight)
            } else {
                Span::raw(text)
            }
        };
        let texts: Vec<String> = entries
            .iter()
            .enumerate()
            .map(|(i, e)| {
                let w = widths.get(i).copied().unwrap_or(0);
                format!("{:>w$}", e.text())
            })
            .collect();
        self.lines_of(texts, &span)
    }

    /// The lines with `texts` as the entries, each drawn by `span(index, text)`.
    fn lines_of(
        &self,
        texts: Vec<String>,
        span: &dyn Fn(usize, String) -> Span<'static>,
    ) -> Vec<Line<'static>> {
        let prefix = if self.label.is_empty() {
            String::new()
        } else {
            format!("{} = ", self.label)
        };

        match self.value.layout() {
            Shape::Single => {
                let text = texts.into_iter().next().unwrap_or_default();
                vec![Line::from(vec![Span::raw(prefix), span(0, text)])]
            }
            Shape::Quat => {
                let mut spans = vec![Span::raw(prefix), Span::raw("<")];
                for (i, text) in texts.into_iter().enumerate() {
                    if i > 0 {
                        spans.push(Span::raw(", "));
                    }
                    spans.push(span(i, text));
                }
                spans.push(Span::raw(">"));
                vec![Line::from(spans)]
            }
            Shape::Grid { rows, cols } => {
                let widths: Vec<usize> = (0..cols)
                    .map(|c| {
                        (0..rows)
                            .map(|r| texts[r * cols + c].len())
                            .max()
                            .unwrap_or(0)
                    })
                    .collect();
                let indent = " ".repeat(Span::raw(prefix.as_str()).width());
                let label_row = rows.saturating_sub(1) / 2;
                (0..rows)
                    .map(|r| {
                        let (open, close) = self.brackets.pieces(r, rows);
                        let lead = if r == label_row { &prefix } else { &indent };
                        let mut spans =
                            vec![Span::raw(lead.clone()), Span::raw(format!("{open} "))];
                        for (c, width) in widths.iter().enumerate() {
                            if c > 0 {
                                spans.push(Span::raw(COLUMN_GAP));
                            }
                            let i = r * cols + c;
                            spans.push(span(i, format!("{:>width$}", texts[i])));
                        }
                        spans.push(Span::raw(format!(" {close}")));
                        Line::from(spans)
                    })
                    .collect()
            }
        }
    }

    /// The widest the panel gets as its entries change, in cells: each entry as wide as
    /// `reached` says (the widest it was seen, see [`text_widths`]) and as the entry now
    /// with a `-` added. The layout gives the panel this much, so an entry gaining a minus
    /// sign or a digit never moves what stands beside it.
    pub fn room(&self, reached: &[usize]) -> usize {
        let widths: Vec<usize> = self
            .value
            .entries()
            .iter()
            .map(Entry::text)
            .enumerate()
            .map(|(i, t)| {
                let signed = t.len() + usize::from(!t.starts_with('-'));
                signed.max(reached.get(i).copied().unwrap_or(0))
            })
            .collect();
        self.lines_in(&widths)
            .iter()
            .map(Line::width)
            .max()
            .unwrap_or(0)
    }

    /// The width in cells the panel needs to show without truncation.
    pub fn width(&self) -> u16 {
        let widest = self.lines().iter().map(Line::width).max().unwrap_or(0);
        u16::try_from(widest).unwrap_or(u16::MAX)
    }

    /// The number of rows the panel needs.
    pub fn height(&self) -> u16 {
        match self.value.layout() {
            Shape::Single | Shape::Quat => 1,
            Shape::Grid { rows, .. } => u16::try_from(rows).unwrap_or(u16::MAX),
        }
    }
}

/// Draws the lines from the area's top-left corner, cutting what does not fit with an
/// ellipsis; the area may be any size, even partly outside the buffer.
impl Widget for &MatrixView<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let area = area.intersection(*buf.area());
        if area.is_empty() {
            return;
        }
        let glyphs = match self.brackets {
            Brackets::Unicode => Glyphs::Unicode,
            Brackets::Ascii => Glyphs::Ascii,
        };
        for (y, line) in (area.y..area.bottom()).zip(self.lines()) {
            clip::put(buf, area.x, y, &line, area.width, glyphs);
        }
    }
}

#[cfg(test)]
mod tests {
    use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};

    use super::*;
    use crate::math::{affine::translation, quat::quat, rotation::rot_z};

    fn text(lines: &[Line]) -> Vec<String> {
        lines.iter().map(|l| l.to_string()).collect()
    }

    fn render(view: &MatrixView, w: u16, h: u16) -> Buffer {
        let mut buf = Buffer::empty(Rect::new(0, 0, w, h));
        view.render(Rect::new(0, 0, w, h), &mut buf);
        buf
    }

    fn row(buf: &Buffer, y: u16) -> String {
        (0..buf.area.width).map(|x| buf[(x, y)].symbol()).collect()
    }

    #[test]
    fn a_translation_shows_dx_in_row_0_column_3() {
        let m = Value::Mat4(translation(DVec3::new(2.0, -3.0, 4.5)));
        let view = MatrixView::new("T", &m);
        assert_eq!(
            text(&view.lines()),
            [
                "    ⎡ 1.000  0.000  0.000   2.000 ⎤",
                "T = ⎢ 0.000  1.000  0.000  -3.000 ⎥",
                "    ⎢ 0.000  0.000  1.000   4.500 ⎥",
                "    ⎣ 0.000  0.000  0.000   1.000 ⎦",
            ]
        );
        assert_eq!(view.width(), 35);
        assert_eq!(view.height(), 4);
    }

    #[test]
    fn columns_align_with_negative_numbers() {
        let r = Value::Mat3(crate::math::rotation::linear(rot_z(2.0)));
        let lines = text(&MatrixView::new("R", &r).lines());
        assert_eq!(lines[0], "    ⎡ -0.416  -0.909  0.000 ⎤");
        // Every row has its decimal points in the same places.
        let points = |s: &str| {
            s.char_indices()
                .filter(|&(_, c)| c == '.')
                .map(|(i, _)| i)
                .collect::<Vec<_>>()
        };
        for line in &lines {
            assert_eq!(points(line), points(&lines[0]), "{line}");
        }
        // -0.000 is not shown.
        let tiny = Value::Vec3(DVec3::new(-1e-7, -0.0, 12.25));
        let lines = text(&MatrixView::new("", &tiny).lines());
        assert_eq!(lines, ["⎡  0.000 ⎤", "⎢  0.000 ⎥", "⎣ 12.250 ⎦"]);
    }

    #[test]
    fn inline_values_quaternions_and_ascii_brackets() {
        let q = Value::Quat(quat(0.0, -0.0, 0.5, 0.866));
        assert_eq!(
            text(&MatrixView::new("q", &q).lines()),
            ["q = <0.000, 0.000, 0.500, 0.866>"]
        );
        let s = Value::Scalar(-1.25);
        assert_eq!(text(&MatrixView::new("s", &s).lines()), ["s = -1.250"]);
        let b = Value::Bool(true);
        assert_eq!(text(&MatrixView::new("ok", &b).lines()), ["ok = true"]);

        let v = Value::Vec4(DVec4::new(1.0, 2.0, 3.0, 1.0));
        let view = MatrixView {
            brackets: Brackets::Ascii,
            ..MatrixView::new("p", &v)
        };
        let lines = text(&view.lines());
        assert_eq!(
            lines,
            [
                "    [ 1.000 ]",
                "p = | 2.000 |",
                "    | 3.000 |",
                "    [ 1.000 ]"
            ]
        );
        assert!(lines.iter().all(|l| l.is_ascii()));
    }

    #[test]
    fn non_finite_entries_read_undefined() {
        let m = Value::Mat3(DMat3::from_cols(
            DVec3::new(f64::NAN, 0.0, 1.0),
            DVec3::new(1.0, f64::INFINITY, -2.0),
            DVec3::ONE,
        ));
        let lines = text(&MatrixView::new("M", &m).lines());
        assert_eq!(lines[0], "    ⎡ undefined      1.000  1.000 ⎤");
        assert_eq!(lines[1], "M = ⎢     0.000  undefined  1.000 ⎥");
        let q = Value::Quat(DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0));
        assert!(text(&MatrixView::new("q", &q).lines())[0].contains("<undefined, "));
    }

    #[test]
    fn changed_entries_are_highlighted_in_the_buffer() {
        let before = Value::Mat4(DMat4::IDENTITY);
        let now = Value::Mat4(translation(DVec3::new(2.0, 0.0, 0.0)));
        for colors in [true, false] {
            let view = MatrixView {
                previous: Some(&before),
                colors,
                ..MatrixView::new("T", &now)
            };
            let buf = render(&view, 40, 4);
            assert_eq!(
                row(&buf, 0).trim_end(),
                "    ⎡ 1.000  0.000  0.000  2.000 ⎤"
            );
            let style_at = |x: u16, y: u16| buf[(x, y)].style();
            let changed = style_at(27, 0); // the "2" of 2.000 in row 0, column 3
            let unchanged = style_at(6, 0); // the "1" of 1.000 in row 0, column 0
            assert!(changed.add_modifier.contains(Modifier::BOLD));
            assert!(!unchanged.add_modifier.contains(Modifier::BOLD));
            if colors {
                assert_eq!(
                    (changed.fg, changed.bg),
                    (Some(Color::Black), Some(Color::Yellow))
                );
            } else {
                assert!(changed.add_modifier.contains(Modifier::REVERSED));
                assert!(buf.content().iter().all(|c| c.fg == Color::Reset));
            }
            // Only the five cells of "2.000" are highlighted.
            let bold = buf
                .content()
                .iter()
                .filter(|c| c.modifier.contains(Modifier::BOLD));
            assert_eq!(bold.count(), 5);
        }
        // Without a previous value nothing is highlighted.
        let buf = render(&MatrixView::new("T", &now), 40, 4);
        assert!(buf.content().iter().all(|c| c.modifier.is_empty()));
    }

    #[test]
    fn narrow_and_short_areas_truncate_cleanly() {
        let values = [
            Value::Scalar(f64::NAN),
            Value::Vec3(DVec3::new(-1.0, 2.0, 3.0)),
            Value::Vec4(DVec4::ONE),
            Value::Mat3(DMat3::IDENTITY),
            Value::Mat4(translation(DVec3::splat(-7.0))),
            Value::Quat(DQuat::IDENTITY),
            Value::Bool(false),
        ];
        for value in &values {
            for brackets in [Brackets::Unicode, Brackets::Ascii] {
                let view = MatrixView {
                    brackets,
                    ..MatrixView::new("label", value)
                };
                let full = view.lines();
                let glyphs = match brackets {
                    Brackets::Unicode => Glyphs::Unicode,
                    Brackets::Ascii => Glyphs::Ascii,
                };
                for w in 0..=10 {
                    for h in 0..=5 {
                        let buf = render(&view, w, h);
                        for y in 0..h {
                            let expected: String = full
                                .get(usize::from(y))
                                .map(|l| clip::fit(l, w, glyphs).to_string())
                                .unwrap_or_default();
                            assert_eq!(row(&buf, y).trim_end(), expected.trim_end());
                        }
                    }
                }
                // Beyond the buffer, or offset inside it.
                let mut buf = Buffer::empty(Rect::new(0, 0, 8, 2));
                view.render(Rect::new(6, 1, 30, 30), &mut buf);
                view.render(Rect::new(9, 9, 3, 3), &mut buf);
            }
        }
    }
}
