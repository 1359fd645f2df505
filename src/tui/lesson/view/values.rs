//! The live value panel: each `show` value at the current parameters, changed entries
//! highlighted, or the lesson's symbolic forms.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};

use crate::expr::Value;
use crate::lesson::live::LiveValue;
use crate::text::ui;
use crate::tui::formula::Glyphs;
use crate::tui::lesson::LessonView;
use crate::tui::matrix_view::{Brackets, MatrixView};
use crate::tui::symbolic;
use crate::tui::view::clip;
use crate::tui::view::section::heading;
use crate::tui::view::theme::Theme;

/// The lines of one value: numbers (with changes since `previous` highlighted, each entry
/// as wide as it gets in `reached`), the symbolic form when asked and given, or why it
/// cannot be computed.
pub fn value_lines(
    v: &LiveValue,
    previous: Option<&Value>,
    reached: &[usize],
    symbolic_form: bool,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let label = theme.text(v.label(theme.lang)).into_owned();
    if let (true, Some(sym)) = (symbolic_form, &v.symbolic) {
        let form = symbolic::lines(&theme.text(sym), theme.glyphs);
        let prefix = format!("{label} = ");
        let width = |s: &str| Span::raw(s).width();
        let indent = " ".repeat(width(&prefix));
        let middle = form.rows.len().saturating_sub(1) / 2;
        // A factor goes left of the matrix's first row where the label leaves it room
        // (`(1 − cos θ) ⎡ ax² …`), else on a line of its own above the matrix.
        let mut first_lead = None;
        let mut above = None;
        if let Some(f) = form.factor {
            if middle > 0 && width(&f) < indent.len() {
                let pad = " ".repeat(indent.len() - 1 - width(&f));
                first_lead = Some(format!("{pad}{f} "));
            } else {
                above = Some(Line::from(vec![
                    Span::raw(indent.clone()),
                    Span::styled(f, theme.formula()),
                ]));
            }
        }
        let rows = form.rows.into_iter().enumerate().map(|(i, r)| {
            let lead = match (i, &first_lead) {
                (i, _) if i == middle => Span::raw(prefix.clone()),
                (0, Some(f)) => Span::styled(f.clone(), theme.formula()),
                _ => Span::raw(indent.clone()),
            };
            Line::from(vec![lead, Span::styled(r, theme.formula())])
        });
        return above.into_iter().chain(rows).collect();
    }
    match &v.value {
        Ok(shown) => matrix_view(&label, shown, previous, theme).lines_in(reached),
        Err(e) => vec![Line::from(vec![
            Span::raw(format!("{label} = ")),
            Span::styled(
                format!("{} {}", theme.warning(), theme.text(e)),
                theme.caution(),
            ),
        ])],
    }
}

fn matrix_view<'a>(
    label: &'a str,
    value: &'a Value,
    previous: Option<&'a Value>,
    theme: &Theme,
) -> MatrixView<'a> {
    MatrixView {
        label,
        value,
        previous,
        brackets: match theme.glyphs {
            Glyphs::Unicode => Brackets::Unicode,
            Glyphs::Ascii => Brackets::Ascii,
        },
        colors: theme.colors,
    }
}

/// The cells `v` may need as the parameters turn: a matrix's or vector's room for the
/// widest its entries get (`reached`, see `MatrixView::room`), or the width of its
/// symbolic form or message.
fn value_room(v: &LiveValue, reached: &[usize], symbolic_form: bool, theme: &Theme) -> usize {
    match (&v.value, symbolic_form && v.symbolic.is_some()) {
        (Ok(shown), false) => {
            matrix_view(&theme.text(v.label(theme.lang)), shown, None, theme).room(reached)
        }
        _ => value_lines(v, None, reached, symbolic_form, theme)
            .iter()
            .map(Line::width)
            .max()
            .unwrap_or(0),
    }
}

/// The cells the step's values need, now and anywhere its parameters can turn them (see
/// `LessonView::reach`): the layout, sized for this, does not move as they turn.
pub fn width(view: &LessonView, theme: &Theme) -> u16 {
    view.live
        .values
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let reached = view.reach.get(i).map_or(&[][..], Vec::as_slice);
            value_room(v, reached, view.symbolic, theme)
        })
        .map(|w| u16::try_from(w).unwrap_or(u16::MAX))
        .max()
        .unwrap_or(0)
}

/// A value that is the exercise's answer, while the exercise is open: its label and `?`.
fn hidden_lines(v: &LiveValue, theme: &Theme) -> Vec<Line<'static>> {
    vec![Line::from(vec![
        Span::raw(format!("{} = ", theme.text(v.label(theme.lang)))),
        Span::styled("?", theme.heading()),
        Span::styled(theme.say(ui::VALUES_HIDDEN), theme.dim()),
    ])]
}

/// Rows the panel needs to show every value: heading, values, blank lines between.
pub fn height(view: &LessonView, theme: &Theme) -> u16 {
    if view.live.values.is_empty() {
        return 0;
    }
    let rows: usize = view
        .live
        .values
        .iter()
        .map(|v| value_lines(v, None, &[], view.symbolic, theme).len())
        .sum();
    u16::try_from(1 + rows + view.live.values.len() - 1).unwrap_or(u16::MAX)
}

/// Draws the panel in `area`, from the value scrolled to; what does not fit is announced:
/// on the row under the last value drawn, or, where the values drawn fill the panel (a
/// 3x3 in a panel of three rows, at 60x18), in the heading instead of its `s` note.
pub fn render(view: &LessonView, theme: &Theme, area: Rect, buf: &mut Buffer) {
    if view.live.values.is_empty() || area.is_empty() {
        return;
    }
    let total = view.live.values.len();
    let first = view.values_scroll.min(total.saturating_sub(1));
    let blocks: Vec<Vec<Line<'static>>> = (first..total)
        .map(|i| {
            let v = &view.live.values[i];
            if view.hides(i) {
                hidden_lines(v, theme)
            } else {
                value_lines(
                    v,
                    view.previous.get(i).and_then(Option::as_ref),
                    view.reach.get(i).map_or(&[][..], Vec::as_slice),
                    view.symbolic,
                    theme,
                )
            }
        })
        .collect();
    // How many values are drawn whole: each but the last keeps a row for the notice.
    let rows = usize::from(area.height.saturating_sub(1));
    let mut y = 0;
    let mut drawn = 0;
    for (k, lines) in blocks.iter().enumerate() {
        let reserve = usize::from(first + k + 1 < total);
        if k > 0 && y + lines.len() + reserve > rows {
            break;
        }
        y += lines.len() + 1;
        drawn += 1;
    }
    // The first value cut, or the next not announced on a row of its own.
    let first_cut = blocks.first().is_some_and(|l| l.len() > rows);
    let below = total - first - drawn + usize::from(first_cut);
    // After the gap under the last value drawn, else on that gap.
    let notice_row = match y {
        _ if first_cut => None,
        y if y < rows => Some(y),
        y if y > 0 && y - 1 < rows => Some(y - 1),
        _ => None,
    };
    let below_text = (below > 0).then(|| {
        let more = ui::VALUES_BELOW.fill(theme.lang, &[("n", &below)]);
        format!("{} {more}", theme.pick("↓", "v"))
    });
    let any_symbolic = view.live.values.iter().any(|v| v.symbolic.is_some());
    let note = match (&below_text, notice_row, any_symbolic, view.symbolic) {
        (Some(text), None, _, _) => text.as_str(),
        (_, _, false, _) => "",
        (_, _, true, false) => theme.say(ui::VALUES_NUMBERS),
        (_, _, true, true) => theme.say(ui::VALUES_SYMBOLIC),
    };
    let inner = heading(buf, area, theme.say(ui::VALUES), note, false, theme);
    let mut y = inner.y;
    let bottom = inner.bottom();
    for lines in blocks.iter().take(drawn) {
        for line in lines {
            if y >= bottom {
                break;
            }
            clip::put(buf, inner.x, y, line, inner.width, theme.glyphs);
            y += 1;
        }
        y += 1;
    }
    if let (Some(text), Some(row)) = (below_text, notice_row) {
        let line = Line::styled(text, theme.dim());
        let row = inner.y + u16::try_from(row).unwrap_or(u16::MAX);
        clip::put(buf, inner.x, row, &line, inner.width, theme.glyphs);
        return;
    }
    if first > 0 && y <= bottom {
        let more = ui::VALUES_ABOVE.fill(theme.lang, &[("n", &first)]);
        let msg = format!("{} {more}", theme.pick("↑", "^"));
        clip::put(
            buf,
            inner.x,
            y.saturating_sub(1).max(inner.y),
            &Line::styled(msg, theme.dim()),
            inner.width,
            theme.glyphs,
        );
    }
}
