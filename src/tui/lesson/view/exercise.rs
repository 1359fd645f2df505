//! The exercise panel: the prompt, the answer being typed (a line or a grid of cells),
//! its live interpretation, the verdict, the hints shown and, once allowed, the solution.

use ratatui::buffer::Buffer;
use ratatui::layout::{Position, Rect};
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use unicode_width::UnicodeWidthStr;

use crate::check::{Status, Verdict};
use crate::expr::parse;
use crate::lesson::course::Course;
use crate::lesson::given::{Instance, Written};
use crate::lesson::schema::{Exercise, Step};
use crate::progress::{ExerciseRecord, ExerciseStatus};
use crate::text::answer as t;
use crate::tui::action::Action;
use crate::tui::answer::{Answer, Grid, Interpretation};
use crate::tui::editor::Editor;
use crate::tui::formula::{Glyphs, bracket_pieces, inline};
use crate::tui::keys::{Context, key_for};
use crate::tui::lesson::{Focus, LessonView, reveal_after};
use crate::tui::view::clip;
use crate::tui::view::section::heading;
use crate::tui::view::theme::Theme;
use crate::tui::view::wrap::wrap_plain;

/// The panel's lines for a width, and where the text cursor goes (column, line).
pub struct Panel {
    /// Lines below the heading.
    pub lines: Vec<Line<'static>>,
    /// The text cursor, when typing.
    pub cursor: Option<(u16, usize)>,
    /// The heading's note: attempts, hints, solved.
    pub note: String,
    /// Where each part after the answer line begins (the reading of the answer, the
    /// verdict, each hint, the solution): a panel too tall leaves out whole parts.
    pub starts: Vec<usize>,
}

/// Everything the panel draws from.
pub struct Input<'a> {
    /// The exercise.
    pub exercise: &'a Exercise,
    /// Its answer entry.
    pub answer: &'a Answer,
    /// What the progress file says of it.
    pub record: Option<&'a ExerciseRecord>,
    /// The answer entry takes the keys.
    pub focused: bool,
    /// The language of the lesson's texts.
    pub lang: &'a str,
    /// The exercise's own data and the params' current values, which its texts are
    /// templates over.
    pub data: Instance,
    /// Where it is, for the solution: the course, the step and the params' values.
    pub course: &'a Course,
    pub step: &'a Step,
    pub values: &'a [f64],
}

/// The exercise of the open step, if any, with what the panel needs.
pub fn input<'a>(
    view: &'a LessonView,
    course: &'a Course,
    record: Option<&'a ExerciseRecord>,
    lang: &'a str,
) -> Option<Input<'a>> {
    let step = view.step_of(course)?;
    let exercise = step.exercise.as_ref()?;
    let data = view.data.with_params(&course.lesson.params, &view.values);
    Some(Input {
        exercise,
        answer: view.answer.as_ref()?,
        record,
        focused: view.focus == Focus::Answer,
        lang,
        data,
        course,
        step,
        values: &view.values,
    })
}

/// Lays the panel out for `width` cells.
pub fn panel(inp: &Input<'_>, theme: &Theme, width: u16) -> Panel {
    let w = usize::from(width.max(1));
    let a = inp.answer;
    let mut lines = wrap_plain(
        &theme.text(
            &inp.data
                .render(inp.exercise.prompt.get(inp.lang), Written::Shown),
        ),
        theme.plain(),
        w,
    );
    let mut cursor = None;
    let typed = match (&a.grid, a.use_grid) {
        (Some(g), true) => g.cells.iter().any(|c| !c.value().is_empty()),
        _ => !a.line.value().is_empty(),
    };
    match (&a.grid, a.use_grid) {
        (Some(g), true) if inp.focused || typed => {
            let wrong = wrong_cells(a.verdict.as_ref());
            let (grid_lines, at) = grid(g, &a.cell_errors, &wrong, inp.focused, theme, w);
            if let Some((x, row)) = at {
                cursor = Some((x, lines.len() + row));
            }
            lines.extend(grid_lines);
        }
        _ if inp.focused || typed => {
            let (line, x) = editor_line(&a.line, theme, w);
            if inp.focused {
                cursor = Some((x, lines.len()));
            }
            lines.push(line);
        }
        _ => {}
    }
    let mut starts = Vec::new();
    if inp.focused || typed {
        starts.push(lines.len());
        lines.extend(interpretation(a, theme, w));
    } else if a.verdict.is_none() {
        lines.push(Line::styled(
            t::START.fill(theme.lang, &[("dot", &theme.dot())]),
            theme.dim(),
        ));
    }
    if let Some(v) = &a.verdict {
        // The key that moves on where the keys are: `PgDn` while typing (a letter would be
        // typed into the box), `n` once the keys are commands.
        let ctx = match (inp.focused, a.use_grid && a.grid.is_some()) {
            (true, true) => Context::Grid,
            (true, false) => Context::Answer,
            (false, _) => Context::Params,
        };
        let next = key_for(ctx, &Action::Step(1), theme.glyphs).unwrap_or_default();
        starts.push(lines.len());
        lines.extend(verdict(v, &next, theme, w));
    }
    for (i, hint) in inp.exercise.hints.iter().take(a.hints_shown).enumerate() {
        let text = t::HINT.fill(
            theme.lang,
            &[
                ("i", &(i + 1)),
                ("n", &inp.exercise.hints.len()),
                (
                    "text",
                    &theme.text(&inp.data.render(hint.get(inp.lang), Written::Shown)),
                ),
            ],
        );
        starts.push(lines.len());
        lines.extend(wrap_plain(&text, theme.hint(), w));
    }
    if a.solution_shown {
        starts.push(lines.len());
        lines.extend(solution(inp, theme, w));
    }
    Panel {
        lines,
        cursor,
        note: note(inp, theme),
        starts,
    }
}

fn note(inp: &Input<'_>, theme: &Theme) -> String {
    let attempts = inp.record.map_or(0, |r| r.attempts);
    let mut parts = Vec::new();
    let lang = theme.lang;
    match inp.record.map(ExerciseRecord::status) {
        Some(ExerciseStatus::Solved) => {
            parts.push(t::SOLVED.fill(lang, &[("mark", &theme.check())]));
        }
        Some(ExerciseStatus::SolvedAfterSolution) => parts
            .push(crate::text::open::SOLVED_AFTER.fill(lang, &[("mark", &theme.pick("◑", "~"))])),
        Some(ExerciseStatus::Open) | None => {}
    }
    parts.push(t::TRIES.fill(lang, count(attempts), &[]));
    if !inp.exercise.hints.is_empty() {
        parts.push(t::HINTS_SHOWN.fill(
            lang,
            &[
                ("shown", &inp.answer.hints_shown),
                ("all", &inp.exercise.hints.len()),
            ],
        ));
    }
    let needed = reveal_after(inp.exercise);
    if !inp.answer.solution_shown && attempts < needed && !inp.record.is_some_and(|r| r.solved) {
        parts.push(t::SOLUTION_AFTER.fill(lang, count(needed), &[]));
    } else if !inp.answer.solution_shown {
        parts.push(theme.say(t::SOLUTION_KEY).to_string());
    }
    parts.join(&format!(" {} ", theme.dot()))
}

/// A count of tries as a plural's count.
fn count(n: u32) -> usize {
    usize::try_from(n).unwrap_or(usize::MAX)
}

/// The text of an editor in `width` cells after a `> ` prompt, and the cursor column.
fn editor_line(e: &Editor, theme: &Theme, width: usize) -> (Line<'static>, u16) {
    let (shown, at) = e.window(width.saturating_sub(3).max(1));
    let (shown, at) = theme.typed(&shown, at);
    let x = 2 + at.min(width.saturating_sub(3));
    let line = Line::from(vec![
        Span::styled(format!("{} ", theme.pick("›", ">")), theme.key()),
        Span::raw(shown),
    ]);
    (line, u16::try_from(x).unwrap_or(u16::MAX))
}

/// The cells a verdict marks wrong, as (row, column).
fn wrong_cells(v: Option<&Verdict>) -> Vec<(usize, usize)> {
    v.filter(|v| v.status == Status::Incorrect)
        .map_or_else(Vec::new, |v| v.wrong_entries.clone())
}

/// The grid as lines in brackets, each cell marked: `✗` wrong, `!` does not parse.
fn grid(
    g: &Grid,
    errors: &[bool],
    wrong: &[(usize, usize)],
    focused: bool,
    theme: &Theme,
    width: usize,
) -> (Vec<Line<'static>>, Option<(u16, usize)>) {
    let cols = g.cols.max(1);
    // "⎡ " + cells (mark + text) joined by two spaces + " ⎤"
    let cell_w = (width.saturating_sub(4 + 2 * (cols - 1)) / cols)
        .saturating_sub(1)
        .clamp(3, 16);
    let mut out = Vec::new();
    let mut cursor = None;
    for r in 0..g.rows {
        let (open, close) = bracket_pieces(r, g.rows.saturating_sub(1), theme.glyphs);
        let mut spans = vec![Span::raw(format!("{open} "))];
        let mut x = 2;
        for c in 0..cols {
            let i = r * cols + c;
            let Some(cell) = g.cells.get(i) else { continue };
            if c > 0 {
                spans.push(Span::raw("  "));
                x += 2;
            }
            let is_current = focused && i == g.current;
            let (mark, style) = if errors.get(i).copied().unwrap_or(false) {
                (theme.pick("⚠", "!"), theme.caution())
            } else if wrong.contains(&(r, c)) {
                (theme.cross(), theme.bad())
            } else if is_current {
                (theme.pick("▸", ">"), theme.key())
            } else {
                (" ", theme.plain())
            };
            spans.push(Span::styled(mark.to_string(), style));
            x += 1;
            let (text, at) = cell.window(cell_w);
            let (text, at) = theme.typed(&text, at);
            let body = if text.is_empty() && !is_current {
                Span::styled(format!("{:<cell_w$}", theme.pick("·", ".")), theme.dim())
            } else {
                let pad = cell_w.saturating_sub(text.width());
                let s = if is_current {
                    style.add_modifier(Modifier::UNDERLINED)
                } else {
                    style.remove_modifier(Modifier::BOLD)
                };
                Span::styled(format!("{text}{}", " ".repeat(pad)), s)
            };
            if is_current {
                cursor = Some((u16::try_from(x + at.min(cell_w)).unwrap_or(u16::MAX), r));
            }
            spans.push(body);
            x += cell_w;
        }
        spans.push(Span::raw(format!(" {close}")));
        out.push(Line::from(spans));
    }
    (out, cursor)
}

/// "interpreted as …" or why it does not parse; for a grid, how the current cell reads.
fn interpretation(a: &Answer, theme: &Theme, width: usize) -> Vec<Line<'static>> {
    let label = theme.say(t::INTERPRETED_AS);
    let ok = |s: String| {
        Line::from(vec![
            Span::styled(label, theme.dim()),
            Span::styled(s, theme.formula()),
        ])
    };
    match (&a.interpretation, &a.grid, a.use_grid) {
        (Interpretation::Error(m), ..) => wrap_plain(
            &t::NOT_COUNTED.fill(
                theme.lang,
                &[
                    ("mark", &theme.warning()),
                    ("message", &theme.text(m.get(theme.lang))),
                ],
            ),
            theme.caution(),
            width,
        ),
        (Interpretation::Empty, ..) => {
            vec![Line::styled(theme.say(t::TYPE_AN_EXPRESSION), theme.dim())]
        }
        (Interpretation::Parsed(_), Some(g), true) => {
            let cols = g.cols.max(1);
            let cell = g.cells.get(g.current).map_or("", Editor::value);
            match parse(cell) {
                Ok(e) => vec![Line::from(vec![
                    Span::styled(
                        t::CELL_READS_AS.fill(
                            theme.lang,
                            &[
                                ("row", &(g.current / cols + 1)),
                                ("col", &(g.current % cols + 1)),
                            ],
                        ),
                        theme.dim(),
                    ),
                    Span::styled(inline(&e, theme.glyphs), theme.formula()),
                ])],
                Err(_) => vec![Line::styled(
                    t::CELL_KEYS.fill(theme.lang, &[("dot", &theme.dot())]),
                    theme.dim(),
                )],
            }
        }
        (Interpretation::Parsed(rows), ..) => {
            let mut out = Vec::new();
            for (i, r) in rows.iter().enumerate() {
                if i == 0 {
                    out.push(ok(r.clone()));
                } else {
                    out.push(Line::from(vec![
                        Span::raw(" ".repeat(label.width())),
                        Span::styled(r.clone(), theme.formula()),
                    ]));
                }
            }
            for read in &a.read_as {
                out.extend(wrap_plain(
                    &theme.text(read.get(theme.lang)),
                    theme.dim(),
                    width,
                ));
            }
            out
        }
    }
}

fn verdict(v: &Verdict, next: &str, theme: &Theme, width: usize) -> Vec<Line<'static>> {
    let mut out = Vec::new();
    let message = v.message.get(theme.lang);
    match v.status {
        Status::Correct => {
            let text = t::CORRECT_NEXT.fill(
                theme.lang,
                &[
                    ("mark", &theme.correct()),
                    ("message", &theme.text(message)),
                    ("key", &next),
                ],
            );
            out.extend(wrap_plain(&text, theme.good(), width));
        }
        Status::Incorrect => {
            let text = format!("{} {}", theme.cross(), theme.text(message));
            out.extend(wrap_plain(&text, theme.bad(), width));
            // The message names the wrong entries in words fitted to the answer's
            // shape (components of a vector, entries of a matrix; none for a number).
        }
        Status::Invalid => {
            out.push(Line::styled(
                t::NOT_GRADED_HEADING.fill(theme.lang, &[("mark", &theme.warning())]),
                theme.caution(),
            ));
            // A parse error's message is a caret display: its lines are kept as they are
            // where they fit; a line wider than the panel (a forbidden name's reason, the
            // caret's explanation) wraps under its own indent, so the caret stays put.
            let style = theme.caution().remove_modifier(Modifier::BOLD);
            // `Not graded: …` under the heading `⚠ Not graded, not counted:` said it twice.
            let opening = theme.say(t::NOT_GRADED_OPENING);
            let message = message
                .strip_prefix(opening)
                .map_or(message, str::trim_start);
            for line in message.lines() {
                let text = format!("  {}", theme.text(line));
                if text.width() <= width {
                    out.push(Line::styled(text, style));
                    continue;
                }
                let indent = text.len() - text.trim_start().len();
                let room = width.saturating_sub(indent).max(width / 2).max(1);
                let pad = " ".repeat(width.saturating_sub(room).min(indent));
                for mut piece in wrap_plain(text.trim_start(), style, room) {
                    piece.spans.insert(0, Span::raw(pad.clone()));
                    out.push(piece);
                }
            }
        }
    }
    for n in &v.notes {
        out.extend(wrap_plain(
            &format!("{} {}", theme.pick("•", "*"), theme.text(n.get(theme.lang))),
            theme.dim(),
            width,
        ));
    }
    out
}

/// The answer as the student may write it: its value at the current data and parameters
/// for a value or rotation (the expected formula may use the very function the exercise
/// asks to build, or internal grading expressions), the formula for a formula exercise that
/// may use it. Computed only once the solution is shown, not on every frame.
fn answer_shown(inp: &Input<'_>, theme: &Theme) -> String {
    let Some(e) = inp
        .course
        .defs
        .as_ref()
        .ok()
        .and_then(|d| d.formula(&inp.exercise.answer).ok())
    else {
        return inp.exercise.answer.text.clone();
    };
    let banned = crate::lesson::exercise::forbidden(&inp.course.lesson, inp.step, inp.exercise);
    let env = inp.data.env(&crate::lesson::context::param_env(
        &inp.course.lesson.params,
        inp.values,
    ));
    match (inp.exercise.kind, crate::expr::eval(&e, &env)) {
        (crate::lesson::schema::Kind::Formula, _) | (_, Err(_))
            if crate::check::forbid::forbidden_uses(&e, &banned, &env).is_empty() =>
        {
            inline(&e, Glyphs::Unicode)
        }
        (_, Ok(v)) => v.inline(),
        (_, Err(_)) => theme.say(t::SEE_DERIVATION).to_string(),
    }
}

fn solution(inp: &Input<'_>, theme: &Theme, width: usize) -> Vec<Line<'static>> {
    let shown = answer_shown(inp, theme);
    let mut text = t::SOLUTION.fill(theme.lang, &[("answer", &shown)]);
    if let Some(s) = &inp.exercise.solution {
        text.push_str(&format!(
            " — {}",
            inp.data.render(s.get(inp.lang), Written::Shown)
        ));
    }
    let mut lines = wrap_plain(
        &theme.text(&text),
        theme.hint().add_modifier(Modifier::BOLD),
        width,
    );
    // Shown, it counts once fresh numbers are solved: say so while it is open.
    let open = inp
        .record
        .is_none_or(|r| r.status() == ExerciseStatus::Open);
    if open && !inp.exercise.given.is_empty() {
        lines.extend(wrap_plain(
            theme.say(crate::text::open::FRESH_OFFER),
            theme.caution(),
            width,
        ));
    }
    lines
}

/// Draws the panel in `area`; returns the cursor position when typing.
pub fn render(inp: &Input<'_>, theme: &Theme, area: Rect, buf: &mut Buffer) -> Option<Position> {
    if area.is_empty() {
        return None;
    }
    let p = panel(inp, theme, area.width);
    let inner = heading(
        buf,
        area,
        theme.say(t::EXERCISE),
        &p.note,
        inp.focused,
        theme,
    );
    // When the panel does not fit, the prompt's first lines give way to the answer; where
    // even that would scroll the answer line away (a verdict and hints at 60x18), the
    // answer line stays on the first row, the latest lines fill the last ones, and a row
    // between says how many lines were left out.
    let rows = usize::from(inner.height);
    let mut overflow = p.lines.len().saturating_sub(rows);
    let mut shown: Vec<Line<'static>> = Vec::new();
    let mut cursor_row = p.cursor.map(|(_, r)| r);
    match cursor_row {
        Some(row) if row < overflow && rows >= 4 => {
            // The latest whole parts that fit, else the last part's end.
            let room = rows - 2;
            let from = p
                .starts
                .iter()
                .copied()
                .find(|&b| b > row && p.lines.len() - b <= room)
                .unwrap_or(p.lines.len() - room);
            let left_out = from - (row + 1);
            let text = t::EARLIER_LEFT_OUT.fill(
                theme.lang,
                &[("arrow", &theme.pick("↑", "^")), ("n", &left_out)],
            );
            shown.push(p.lines[row].clone());
            shown.push(Line::styled(text, theme.dim()));
            shown.extend(p.lines[from..].iter().cloned());
            overflow = 0;
            cursor_row = Some(0);
        }
        _ => shown.extend(p.lines.iter().skip(overflow).cloned()),
    }
    for (y, line) in (inner.y..inner.bottom()).zip(&shown) {
        clip::put(buf, inner.x, y, line, inner.width, theme.glyphs);
    }
    let x = p.cursor?.0;
    let row = cursor_row?;
    let y = inner.y + u16::try_from(row.checked_sub(overflow)?).ok()?;
    let x = inner
        .x
        .saturating_add(x)
        .min(inner.right().saturating_sub(1));
    (y < inner.bottom()).then_some(Position::new(x, y))
}
