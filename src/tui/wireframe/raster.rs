//! A canvas of sub-pixel samples over a cell rectangle, with line drawing and layers.
//!
//! - [`Mode::Braille`]: 2x4 samples per cell, drawn as the dots of U+2800..U+28FF.
//! - [`Mode::Ascii`]: one sample per cell, drawn as `-`, `|`, `/` or `\` by the slope of
//!   the line on screen (corrected for [`CELL_ASPECT`]), `+` where two lines of the same
//!   layer cross in the middle of both (`-` over `|`, `/` over `\`), `.` for dotted lines
//!   and `*` for long-dashed ones.
//!
//! A [`Stroke`] says how a line is inked along its length (solid, doubled, dashed,
//! dotted), so that the parts of a scene differ in shape, not only in colour.
//!
//! Layering: every cell remembers the [`Pen`] of the most important [`Layer`] that inked
//! it, and that pen's style is the cell's style. In Braille mode a cell shows the dots of
//! the most important part that inked it (the object's three depths merged), so that an
//! edge crossing the axes or the ghost stays a clean line rather than a knot of dots; in
//! ASCII mode the character of the winning layer is kept. Glyphs (labels,
//! markers) replace a cell's dots or character when their layer is at least as important.

use glam::DVec2;
use ratatui::{buffer::Buffer, layout::Rect, style::Style};

use super::camera::{CELL_ASPECT, Viewport};

/// How samples become characters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// 2x4 Braille dots per cell.
    Braille,
    /// One sample per cell, pure ASCII.
    Ascii,
}

impl Mode {
    /// Samples per cell `(across, down)`.
    pub fn samples_per_cell(self) -> (u16, u16) {
        match self {
            Mode::Braille => (2, 4),
            Mode::Ascii => (1, 1),
        }
    }
}

/// What a stroke belongs to, least important first: the most important layer wins a cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Layer {
    /// The world axes.
    Axes,
    /// The untransformed model.
    Ghost,
    /// A rotation axis.
    RotationAxis,
    /// The transformed model's edges in the far part of its depth.
    ObjectFar,
    /// The transformed model's edges in the middle of its depth.
    Object,
    /// The transformed model's edges in the near part of its depth.
    ObjectNear,
    /// Labels and markers: single glyphs on top of everything.
    Marker,
}

impl Layer {
    /// Which part of the picture the layer draws, least important first: the dots of a
    /// less important part are hidden under a more important one's in a Braille cell.
    /// The three depths of the object are one part (its edges meet at its corners), and
    /// the axes and the ghost are one (the ghost's dots lie along the axes wherever the
    /// untransformed model does; hidden, they would break the axis into a dotted line).
    fn part(self) -> u8 {
        match self {
            Layer::Axes | Layer::Ghost => 0,
            Layer::RotationAxis => 1,
            Layer::ObjectFar | Layer::Object | Layer::ObjectNear => 2,
            Layer::Marker => 3,
        }
    }
}

/// How a line is inked along its length.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    /// Every sample.
    Solid,
    /// Every sample, doubled beside the line in Braille (two dots thick); solid in ASCII.
    Thick,
    /// Thin: every sample (single dots beside the doubled near edges in Braille), never
    /// broken, so that only the ghost is dotted: in ASCII a far edge broken into every
    /// other cell read as `-.-.` where it crossed the ghost, a mix of edges and dots.
    Thin,
    /// Long dashes: five samples on, three off in Braille; three cells on, one off in
    /// ASCII, drawn `*` whatever the slope, so that it never reads as an edge.
    LongDash,
    /// Single dots, one sample in three in Braille; `.` in every other cell in ASCII, so
    /// that a row of them reads as dotted rather than as a line of its own.
    Dotted,
}

impl Stroke {
    /// Whether step `k` along a line of this stroke is inked.
    fn keeps(self, k: u64, mode: Mode) -> bool {
        match (self, mode) {
            (Stroke::Solid | Stroke::Thick | Stroke::Thin, _) => true,
            (Stroke::Dotted, Mode::Ascii) => k.is_multiple_of(2),
            (Stroke::LongDash, Mode::Braille) => k % 8 < 5,
            (Stroke::LongDash, Mode::Ascii) => k % 4 < 3,
            (Stroke::Dotted, Mode::Braille) => k.is_multiple_of(3),
        }
    }
}

/// A layer, the stroke its lines are drawn with and the style its cells get.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Pen {
    pub layer: Layer,
    pub stroke: Stroke,
    pub style: Style,
}

#[derive(Debug, Clone, Copy, Default)]
struct Ink {
    /// Braille dot bits (Unicode dot numbering).
    dots: u8,
    /// The ASCII line character.
    ch: Option<char>,
    /// `ch` was drawn by a line's first or last sample: a corner or a line ending on
    /// another, where a second line is no crossing (see [`Canvas::plot`]).
    end: bool,
    /// A label or marker shown instead of dots or `ch`.
    glyph: Option<char>,
    /// The pen of the most important layer so far.
    pen: Option<Pen>,
}

/// Samples over `cols x rows` cells. Nothing is drawn outside; non-finite input is ignored.
#[derive(Debug, Clone)]
pub struct Canvas {
    cols: u16,
    rows: u16,
    mode: Mode,
    cells: Vec<Ink>,
}

/// The bit of the Braille dot in column `cx` (0..2) and row `cy` (0..4) of a cell.
fn braille_bit(cx: u16, cy: u16) -> u8 {
    match (cx, cy) {
        (0, 0) => 0x01,
        (0, 1) => 0x02,
        (0, 2) => 0x04,
        (1, 0) => 0x08,
        (1, 1) => 0x10,
        (1, 2) => 0x20,
        (0, _) => 0x40,
        _ => 0x80,
    }
}

/// Whether two lines drawn `a` and `b` in one cell cross there (`-` and `|`, `/` and
/// `\`): only those become `+`. Lines of neighbouring slopes (`-` and `/`) meeting or
/// running together keep the first one's character, so that two edges leaving a
/// corner, or nearly parallel edges, do not read as a run of `+++`.
fn crosses(a: char, b: char) -> bool {
    matches!((a, b), ('-', '|') | ('|', '-') | ('/', '\\') | ('\\', '/'))
}

/// The ASCII character for a line whose direction on screen is `d` in samples of `mode`.
fn slope_char(d: DVec2, mode: Mode) -> char {
    let (sx, sy) = mode.samples_per_cell();
    // Physical units, y up: a cell is 1 wide and CELL_ASPECT tall.
    let dx = d.x / f64::from(sx);
    let dy = -d.y / f64::from(sy) * CELL_ASPECT;
    if dx == 0.0 && dy == 0.0 {
        return '+';
    }
    let deg = dy.atan2(dx).to_degrees().rem_euclid(180.0);
    match deg {
        a if !(22.5..157.5).contains(&a) => '-',
        a if a < 67.5 => '/',
        a if a < 112.5 => '|',
        _ => '\\',
    }
}

/// Liang–Barsky: the part of segment `a b` inside `[0, w] x [0, h]`, or `None`.
fn clip_box(a: DVec2, b: DVec2, w: f64, h: f64) -> Option<(DVec2, DVec2)> {
    let d = b - a;
    if !(a.is_finite() && d.is_finite()) || w <= 0.0 || h <= 0.0 {
        return None;
    }
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-d.x, a.x), (d.x, w - a.x), (-d.y, a.y), (d.y, h - a.y)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1).then(|| (a + d * t0, a + d * t1))
}

impl Canvas {
    /// An empty canvas of `cols x rows` cells.
    pub fn new(cols: u16, rows: u16, mode: Mode) -> Self {
        Canvas {
            cols,
            rows,
            mode,
            cells: vec![Ink::default(); usize::from(cols) * usize::from(rows)],
        }
    }

    /// How samples become characters.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The mapping of the normalised plane onto this canvas's samples.
    pub fn viewport(&self) -> Viewport {
        Viewport::new(self.cols, self.rows, self.mode.samples_per_cell())
    }

    /// The mapping that shows the rectangle `lo..hi` of the normalised plane as large as
    /// this canvas allows (see [`Viewport::fit`]).
    pub fn viewport_fitting(&self, lo: DVec2, hi: DVec2) -> Viewport {
        Viewport::fit(self.cols, self.rows, self.mode.samples_per_cell(), lo, hi)
    }

    /// The canvas size in samples `(width, height)`.
    pub fn samples(&self) -> (u32, u32) {
        let (sx, sy) = self.mode.samples_per_cell();
        (
            u32::from(self.cols) * u32::from(sx),
            u32::from(self.rows) * u32::from(sy),
        )
    }

    /// The integer sample containing `p` (which must already be inside the canvas), clamped.
    fn sample_of(&self, p: DVec2) -> (i64, i64) {
        let (w, h) = self.samples();
        let clamp = |v: f64, n: u32| (v.floor() as i64).clamp(0, i64::from(n) - 1);
        (clamp(p.x, w), clamp(p.y, h))
    }

    fn ink(&mut self, x: i64, y: i64) -> Option<&mut Ink> {
        let (sx, sy) = self.mode.samples_per_cell();
        let col = usize::try_from(x).ok()? / usize::from(sx);
        let row = usize::try_from(y).ok()? / usize::from(sy);
        if col >= usize::from(self.cols) || row >= usize::from(self.rows) {
            return None;
        }
        self.cells.get_mut(row * usize::from(self.cols) + col)
    }

    /// Inks sample `(x, y)` with `pen`; `end` says it is a line's first or last sample.
    /// In ASCII, `+` marks only where two lines of one layer cross in the middle of both:
    /// where one ends (a corner of the F turned about a diagonal, an edge meeting another)
    /// the first line's character stays, so that a turned outline reads as its edges'
    /// slopes rather than as a row of `+`.
    fn plot(&mut self, x: i64, y: i64, ch: char, pen: Pen, end: bool) {
        let mode = self.mode;
        let (sx, sy) = mode.samples_per_cell();
        let Some(ink) = self.ink(x, y) else { return };
        let above = ink.pen.is_none_or(|p| pen.layer > p.layer);
        match mode {
            Mode::Braille => {
                // Both coordinates are non-negative here, so the remainders fit.
                let bit = braille_bit((x % i64::from(sx)) as u16, (y % i64::from(sy)) as u16);
                let (new, old) = (pen.layer.part(), ink.pen.map(|p| p.layer.part()));
                match old.map(|old| new.cmp(&old)) {
                    // A more important part hides the dots of the parts under it in the
                    // cell, so that its line stays a clean line where it crosses them.
                    None | Some(std::cmp::Ordering::Greater) => ink.dots = bit,
                    Some(std::cmp::Ordering::Equal) => ink.dots |= bit,
                    Some(std::cmp::Ordering::Less) => {}
                }
            }
            Mode::Ascii => {
                // The ghost's `.` never replaces an axis's line, nor the other way round
                // (an axis with ghost dots on every other cell read as `-.-.-`).
                let ghost_on_axis = ch == '.'
                    && pen.layer == Layer::Ghost
                    && ink.pen.is_some_and(|p| p.layer == Layer::Axes);
                if ghost_on_axis {
                    return;
                }
                let axis_on_ghost = pen.layer == Layer::Axes
                    && ink.pen.is_some_and(|p| p.layer == Layer::Ghost)
                    && ink.ch == Some('.');
                if axis_on_ghost {
                    ink.ch = Some(ch);
                    ink.pen = Some(pen);
                    return;
                }
                if above {
                    ink.ch = Some(ch);
                    ink.end = end;
                } else if ink.pen.is_some_and(|p| p.layer == pen.layer)
                    && ink.ch.is_some_and(|old| crosses(old, ch))
                    && !(end || ink.end)
                {
                    ink.ch = Some('+');
                }
            }
        }
        if above {
            ink.pen = Some(pen);
        }
    }

    /// Draws the segment `a b` (sample coordinates) with `pen`, broken up as its layer
    /// asks. Returns the part that was inside the canvas, or `None` if none was.
    pub fn line(&mut self, a: DVec2, b: DVec2, pen: Pen) -> Option<(DVec2, DVec2)> {
        let (w, h) = self.samples();
        let (p, q) = clip_box(a, b, f64::from(w), f64::from(h))?;
        let ch = match pen.stroke {
            Stroke::Dotted => '.',
            // A dashed slope character read as one more edge of the object beside it.
            Stroke::LongDash => '*',
            _ => slope_char(b - a, self.mode),
        };
        let ((mut x, mut y), (x1, y1)) = (self.sample_of(p), self.sample_of(q));
        // Bresenham over the integer samples; the clip bounds the step count by w + h.
        let (dx, dy) = ((x1 - x).abs(), -(y1 - y).abs());
        let (step_x, step_y) = ((x1 - x).signum(), (y1 - y).signum());
        let mut err = dx + dy;
        // A doubled stroke inks the sample beside each one, across the line's main direction.
        let beside = match (pen.stroke, self.mode) {
            (Stroke::Thick, Mode::Braille) if dx >= -dy => Some((0, 1)),
            (Stroke::Thick, Mode::Braille) => Some((1, 0)),
            _ => None,
        };
        for k in 0.. {
            if pen.stroke.keeps(k, self.mode) {
                let end = k == 0 || (x == x1 && y == y1);
                self.plot(x, y, ch, pen, end);
                if let Some((bx, by)) = beside {
                    self.plot(x + bx, y + by, ch, pen, end);
                }
            }
            if x == x1 && y == y1 {
                break;
            }
            let e2 = 2 * err;
            if e2 >= dy {
                err += dy;
                x += step_x;
            }
            if e2 <= dx {
                err += dx;
                y += step_y;
            }
        }
        Some((p, q))
    }

    /// Puts `ch` in the cell containing sample point `at`, if it is inside the canvas and
    /// `pen`'s layer is at least as important as the cell's.
    pub fn glyph(&mut self, at: DVec2, ch: char, pen: Pen) {
        let (w, h) = self.samples();
        if !(at.is_finite() && at.x >= 0.0 && at.y >= 0.0)
            || at.x >= f64::from(w)
            || at.y >= f64::from(h)
        {
            return;
        }
        let (x, y) = self.sample_of(at);
        let Some(ink) = self.ink(x, y) else { return };
        if ink.pen.is_none_or(|p| pen.layer >= p.layer) {
            ink.glyph = Some(ch);
            ink.pen = Some(pen);
        }
    }

    /// Whether cell `(col, row)` is inked by the object (any depth).
    fn object_at(&self, col: i32, row: i32) -> bool {
        let (Ok(c), Ok(r)) = (u16::try_from(col), u16::try_from(row)) else {
            return false;
        };
        c < self.cols
            && r < self.rows
            && self.cells[usize::from(r) * usize::from(self.cols) + usize::from(c)]
                .pen
                .is_some_and(|p| (Layer::ObjectFar..=Layer::ObjectNear).contains(&p.layer))
    }

    /// In ASCII, a ghost's `.` right beside the object's line (left or right of it) is
    /// left out: there it read as a `.` fill along the edge (`/.` `\.`), and the
    /// ghost's outline still shows where it stands apart from the object.
    fn hidden_ghost_dot(&self, ink: &Ink, col: u16, row: u16) -> bool {
        let (c, r) = (i32::from(col), i32::from(row));
        self.mode == Mode::Ascii
            && ink.glyph.is_none()
            && ink.ch == Some('.')
            && ink.pen.is_some_and(|p| p.layer == Layer::Ghost)
            && (self.object_at(c - 1, r) || self.object_at(c + 1, r))
    }

    fn symbol(&self, ink: &Ink) -> Option<char> {
        ink.glyph.or(match self.mode {
            Mode::Braille => (ink.dots != 0)
                .then(|| char::from_u32(0x2800 + u32::from(ink.dots)))
                .flatten(),
            Mode::Ascii => ink.ch,
        })
    }

    /// Writes the inked cells into `buf` with `area`'s top-left corner as cell `(0, 0)`.
    /// Cells without ink are left as they are; nothing outside `area` or `buf` is touched.
    pub fn render(&self, area: Rect, buf: &mut Buffer) {
        let cols = self.cols.min(area.width);
        for row in 0..self.rows.min(area.height) {
            for col in 0..cols {
                let ink = &self.cells[usize::from(row) * usize::from(self.cols) + usize::from(col)];
                let (Some(ch), Some(pen)) = (self.symbol(ink), ink.pen) else {
                    continue;
                };
                if self.hidden_ghost_dot(ink, col, row) {
                    continue;
                }
                let (Some(x), Some(y)) = (area.x.checked_add(col), area.y.checked_add(row)) else {
                    continue;
                };
                if let Some(cell) = buf.cell_mut((x, y)) {
                    cell.set_char(ch).set_style(pen.style);
                }
            }
        }
    }
}

/// The largest canvas, in cells (a square in Braille dots: 2 dots per column, 4 per row),
/// enough for the panel of a 200x60 terminal. A larger one shows no more detail, and on a big terminal every parameter keystroke or
/// animation frame would rewrite more of it — bytes a slow SSH link has to carry.
pub const MAX_CANVAS: (u16, u16) = (128, 64);

/// The part of `area` a canvas is drawn in: at most [`MAX_CANVAS`], centred.
pub fn canvas_area(area: Rect) -> Rect {
    let (w, h) = (area.width.min(MAX_CANVAS.0), area.height.min(MAX_CANVAS.1));
    Rect {
        x: area.x + (area.width - w) / 2,
        y: area.y + (area.height - h) / 2,
        width: w,
        height: h,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::style::{Color, Modifier};

    fn pen(layer: Layer) -> Pen {
        let stroke = match layer {
            Layer::Ghost => Stroke::Dotted,
            _ => Stroke::Solid,
        };
        Pen {
            layer,
            stroke,
            style: Style::new(),
        }
    }

    fn text(canvas: &Canvas) -> Vec<String> {
        let area = Rect::new(0, 0, canvas.cols, canvas.rows);
        let mut buf = Buffer::empty(area);
        canvas.render(area, &mut buf);
        (0..area.height)
            .map(|y| (0..area.width).map(|x| buf[(x, y)].symbol()).collect())
            .collect()
    }

    #[test]
    fn ascii_lines_pick_their_character_by_slope() {
        let mut c = Canvas::new(5, 5, Mode::Ascii);
        c.line(
            DVec2::new(0.5, 0.5),
            DVec2::new(4.5, 0.5),
            pen(Layer::Object),
        );
        c.line(
            DVec2::new(0.5, 1.5),
            DVec2::new(0.5, 4.5),
            pen(Layer::Object),
        );
        assert_eq!(text(&c), ["-----", "|    ", "|    ", "|    ", "|    "]);

        // Up-right and down-right diagonals; one row is two units tall, one column one unit,
        // so a slope of one row per two columns is 45° on screen.
        let mut c = Canvas::new(5, 3, Mode::Ascii);
        c.line(
            DVec2::new(0.5, 2.5),
            DVec2::new(4.5, 0.5),
            pen(Layer::Object),
        );
        assert_eq!(text(&c), ["   //", " //  ", "/    "]);
        let mut c = Canvas::new(5, 3, Mode::Ascii);
        c.line(
            DVec2::new(0.5, 0.5),
            DVec2::new(4.5, 2.5),
            pen(Layer::Object),
        );
        assert_eq!(text(&c), ["\\    ", " \\\\  ", "   \\\\"]);
        // One row per column is steep (63°): still a diagonal; three rows per column is a bar.
        assert_eq!(slope_char(DVec2::new(1.0, -1.0), Mode::Ascii), '/');
        assert_eq!(slope_char(DVec2::new(1.0, 3.0), Mode::Ascii), '|');
        assert_eq!(slope_char(DVec2::new(4.0, 1.0), Mode::Ascii), '\\');
        assert_eq!(slope_char(DVec2::new(5.0, 1.0), Mode::Ascii), '-');
        assert_eq!(slope_char(DVec2::ZERO, Mode::Ascii), '+');
    }

    #[test]
    fn ascii_crossings_of_one_layer_become_plus() {
        let mut c = Canvas::new(3, 3, Mode::Ascii);
        c.line(
            DVec2::new(0.5, 1.5),
            DVec2::new(2.5, 1.5),
            pen(Layer::Object),
        );
        c.line(
            DVec2::new(1.5, 0.5),
            DVec2::new(1.5, 2.5),
            pen(Layer::Object),
        );
        assert_eq!(text(&c), [" | ", "-+-", " | "]);
    }

    #[test]
    fn the_most_important_layer_wins_the_cell_whatever_the_order() {
        let object = Pen {
            style: Style::new().fg(Color::Yellow),
            ..pen(Layer::Object)
        };
        let ghost = Pen {
            style: Style::new().add_modifier(Modifier::DIM),
            ..pen(Layer::Ghost)
        };
        for mode in [Mode::Ascii, Mode::Braille] {
            let h = DVec2::new(0.0, 0.5);
            let v = DVec2::new(0.5, 0.0);
            let mut first = Canvas::new(1, 1, mode);
            first.line(h, h + DVec2::X, ghost);
            first.line(v, v + DVec2::Y, object);
            let mut second = Canvas::new(1, 1, mode);
            second.line(v, v + DVec2::Y, object);
            second.line(h, h + DVec2::X, ghost);
            for c in [&first, &second] {
                assert_eq!(c.cells[0].pen, Some(object));
            }
            if mode == Mode::Ascii {
                assert_eq!(text(&first), ["|"]);
                assert_eq!(text(&second), ["|"]);
            }
        }
    }

    #[test]
    fn ascii_edges_meeting_at_a_corner_make_no_plus() {
        // Two edges leaving one corner at neighbouring slopes (`-` and `/`).
        let mut c = Canvas::new(6, 3, Mode::Ascii);
        let corner = DVec2::new(0.5, 2.5);
        c.line(corner, DVec2::new(5.5, 2.5), pen(Layer::Object));
        c.line(corner, DVec2::new(2.5, 0.5), pen(Layer::Object));
        assert!(
            text(&c).iter().all(|row| !row.contains('+')),
            "{:?}",
            text(&c)
        );
    }

    #[test]
    fn ascii_diagonals_meeting_at_a_corner_keep_their_slopes() {
        // `/` and `\` meeting at their ends (a turned F's corner) make no `+`; two that
        // cross in the middle of both still do.
        let mut c = Canvas::new(5, 3, Mode::Ascii);
        c.line(
            DVec2::new(0.5, 2.5),
            DVec2::new(2.5, 0.5),
            pen(Layer::Object),
        );
        c.line(
            DVec2::new(2.5, 0.5),
            DVec2::new(4.5, 2.5),
            pen(Layer::Object),
        );
        assert!(text(&c).iter().all(|r| !r.contains('+')), "{:?}", text(&c));
        let mut c = Canvas::new(5, 5, Mode::Ascii);
        c.line(
            DVec2::new(0.5, 4.5),
            DVec2::new(4.5, 0.5),
            pen(Layer::Object),
        );
        c.line(
            DVec2::new(0.5, 0.5),
            DVec2::new(4.5, 4.5),
            pen(Layer::Object),
        );
        assert_eq!(text(&c)[2], "  +  ");
    }

    #[test]
    fn in_ascii_the_rotation_axis_is_starred_and_the_ghost_keeps_off_the_object() {
        let dashed = Pen {
            stroke: Stroke::LongDash,
            ..pen(Layer::RotationAxis)
        };
        let mut c = Canvas::new(8, 1, Mode::Ascii);
        c.line(DVec2::new(0.5, 0.5), DVec2::new(7.5, 0.5), dashed);
        assert_eq!(text(&c), ["*** *** "]);
        // A ghost running one cell beside the object's edge loses the dots next to it.
        let mut c = Canvas::new(7, 2, Mode::Ascii);
        c.line(
            DVec2::new(0.5, 0.5),
            DVec2::new(6.5, 0.5),
            pen(Layer::Ghost),
        );
        c.line(
            DVec2::new(3.5, 0.5),
            DVec2::new(3.5, 1.5),
            pen(Layer::Object),
        );
        assert_eq!(text(&c), [".  |  .", "   |   "]);
    }

    #[test]
    fn in_ascii_the_ghost_dots_never_break_an_axis() {
        let (a, b) = (DVec2::new(0.5, 0.5), DVec2::new(7.5, 0.5));
        for ghost_first in [false, true] {
            let mut c = Canvas::new(8, 1, Mode::Ascii);
            if ghost_first {
                c.line(a, b, pen(Layer::Ghost));
            }
            c.line(a, b, pen(Layer::Axes));
            if !ghost_first {
                c.line(a, b, pen(Layer::Ghost));
            }
            assert_eq!(text(&c), ["--------"], "ghost first: {ghost_first}");
        }
    }

    #[test]
    fn in_braille_a_part_hides_the_dots_of_the_parts_under_it() {
        let h = DVec2::new(0.0, 0.5);
        let v = DVec2::new(0.5, 0.0);
        for order in [false, true] {
            let mut c = Canvas::new(1, 1, Mode::Braille);
            let draw = |c: &mut Canvas, first: bool| {
                if first {
                    c.line(h, h + DVec2::new(1.9, 0.0), pen(Layer::Axes));
                } else {
                    c.line(v, v + DVec2::new(0.0, 3.9), pen(Layer::Object));
                }
            };
            draw(&mut c, order);
            draw(&mut c, !order);
            // The object's column of dots (1, 2, 3, 7) alone, not the axis's row.
            assert_eq!(text(&c), ["⡇"], "axis drawn first: {order}");
        }
        // The object's depths are one part: a near and a far edge meeting merge.
        let mut c = Canvas::new(1, 1, Mode::Braille);
        c.line(h, h + DVec2::new(1.9, 0.0), pen(Layer::ObjectFar));
        c.line(v, v + DVec2::new(0.0, 3.9), pen(Layer::ObjectNear));
        assert_eq!(text(&c), ["⡏"]);
    }

    #[test]
    fn braille_lines_set_the_expected_dots() {
        // The top row of dots across one cell: dots 1 and 4.
        let mut c = Canvas::new(2, 1, Mode::Braille);
        c.line(
            DVec2::new(0.0, 0.5),
            DVec2::new(1.9, 0.5),
            pen(Layer::Object),
        );
        assert_eq!(text(&c), ["\u{2809} "]);
        // The left column of dots, all four: dots 1, 2, 3 and 7.
        let mut c = Canvas::new(1, 1, Mode::Braille);
        c.line(
            DVec2::new(0.5, 0.0),
            DVec2::new(0.5, 3.9),
            pen(Layer::Object),
        );
        assert_eq!(text(&c), ["\u{2847}"]);
        // The diagonal from the top-left to the bottom-right sample of two cells.
        let mut c = Canvas::new(2, 1, Mode::Braille);
        c.line(
            DVec2::new(0.5, 0.5),
            DVec2::new(3.5, 3.5),
            pen(Layer::Object),
        );
        // dots 1 and 5 (0x01 | 0x10), then 3 and 8 (0x04 | 0x80)
        assert_eq!(text(&c), ["\u{2811}\u{2884}"]);
        // Dotted lines: one sample in three (samples 0 and 3: dot 1, then dot 4).
        let mut c = Canvas::new(3, 1, Mode::Braille);
        c.line(
            DVec2::new(0.0, 0.5),
            DVec2::new(5.9, 0.5),
            pen(Layer::Ghost),
        );
        assert_eq!(text(&c), ["\u{2801}\u{2808} "]);
        // A doubled stroke: the top row and the row below it (dots 1, 2, 4, 5).
        let mut c = Canvas::new(1, 1, Mode::Braille);
        let thick = Pen {
            stroke: Stroke::Thick,
            ..pen(Layer::ObjectNear)
        };
        c.line(DVec2::new(0.0, 0.5), DVec2::new(1.9, 0.5), thick);
        assert_eq!(text(&c), ["\u{281B}"]);
        // Thin lines are unbroken in Braille: only the ghost is dotted.
        let mut c = Canvas::new(4, 1, Mode::Braille);
        let thin = Pen {
            stroke: Stroke::Thin,
            ..pen(Layer::ObjectFar)
        };
        c.line(DVec2::new(0.0, 0.5), DVec2::new(7.9, 0.5), thin);
        assert_eq!(text(&c), ["\u{2809}\u{2809}\u{2809}\u{2809}"]);
    }

    #[test]
    fn lines_far_outside_or_not_finite_are_clipped_quickly() {
        let mut c = Canvas::new(4, 2, Mode::Ascii);
        let drawn = c.line(
            DVec2::new(-1e12, 0.5),
            DVec2::new(1e12, 0.5),
            pen(Layer::Axes),
        );
        let (p, q) = drawn.unwrap();
        assert!(p.x.abs() < 1e-3 && (q.x - 4.0).abs() < 1e-3);
        assert_eq!(text(&c), ["----", "    "]);
        // Absurd coordinates lose precision but never hang or panic.
        c.line(
            DVec2::new(-1e300, 1.5),
            DVec2::new(1e300, -1e300),
            pen(Layer::Axes),
        );
        c.line(
            DVec2::new(f64::MAX, 0.0),
            DVec2::new(-f64::MAX, 1.0),
            pen(Layer::Axes),
        );
        let mut c = Canvas::new(4, 2, Mode::Ascii);
        assert!(
            c.line(
                DVec2::new(-5.0, -5.0),
                DVec2::new(-1.0, -9.0),
                pen(Layer::Axes)
            )
            .is_none()
        );
        assert!(c.line(DVec2::NAN, DVec2::ONE, pen(Layer::Axes)).is_none());
        assert!(
            c.line(DVec2::INFINITY, DVec2::ONE, pen(Layer::Axes))
                .is_none()
        );
        c.glyph(DVec2::NAN, 'x', pen(Layer::Marker));
        c.glyph(DVec2::new(4.0, 0.0), 'x', pen(Layer::Marker));
        c.glyph(DVec2::new(-0.1, 0.0), 'x', pen(Layer::Marker));
        assert_eq!(text(&c), ["    ", "    "]);
        let mut empty = Canvas::new(0, 0, Mode::Braille);
        assert!(
            empty
                .line(DVec2::ZERO, DVec2::ONE, pen(Layer::Object))
                .is_none()
        );
        empty.glyph(DVec2::ZERO, 'x', pen(Layer::Marker));
    }

    #[test]
    fn glyphs_replace_lines_below_them() {
        let mut c = Canvas::new(3, 1, Mode::Braille);
        c.line(
            DVec2::new(0.0, 1.0),
            DVec2::new(5.9, 1.0),
            pen(Layer::Object),
        );
        c.glyph(DVec2::new(2.5, 1.0), 'x', pen(Layer::Marker));
        c.glyph(DVec2::new(4.5, 1.0), 'y', pen(Layer::Ghost));
        assert_eq!(text(&c), ["\u{2812}x\u{2812}"]);
    }

    #[test]
    fn render_stays_inside_a_smaller_area_and_buffer() {
        let mut c = Canvas::new(4, 4, Mode::Ascii);
        c.line(
            DVec2::new(0.5, 0.5),
            DVec2::new(3.5, 0.5),
            pen(Layer::Object),
        );
        let mut buf = Buffer::empty(Rect::new(0, 0, 2, 1));
        c.render(Rect::new(1, 0, 4, 4), &mut buf);
        assert_eq!(buf[(0, 0)].symbol(), " ");
        assert_eq!(buf[(1, 0)].symbol(), "-");
        c.render(Rect::new(u16::MAX, u16::MAX, 4, 4), &mut buf);
    }
}
