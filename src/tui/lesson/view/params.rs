//! The parameter panel: each parameter the step lets the student turn, its value with
//! its unit, and where it stands in its range.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};

use super::focus_keys::presses_to;
use crate::lesson::course::Course;
use crate::lesson::schema::Param;
use crate::text::ui;
use crate::tui::lesson::{Focus, LessonView, param_text};
use crate::tui::view::clip;
use crate::tui::view::section::heading;
use crate::tui::view::theme::Theme;

/// Cells of the range slider.
const SLIDER: usize = 9;

/// Rows the panel needs: a heading and a row per parameter (none without parameters).
pub fn height(view: &LessonView, course: &Course) -> u16 {
    let n = view.step_params(course).len();
    if n == 0 {
        0
    } else {
        u16::try_from(n + 1).unwrap_or(u16::MAX)
    }
}

fn slider(p: &Param, value: f64, theme: &Theme) -> String {
    let span = p.max - p.min;
    let at = if span > 0.0 && value.is_finite() {
        (((value - p.min) / span) * (SLIDER - 1) as f64)
            .round()
            .clamp(0.0, (SLIDER - 1) as f64) as usize
    } else {
        0
    };
    let (track, knob) = (theme.pick("─", "-"), theme.pick("●", "o"));
    (0..SLIDER)
        .map(|i| if i == at { knob } else { track })
        .collect()
}

/// The panel's rows, one per parameter the step turns.
fn lines(view: &LessonView, course: &Course, theme: &Theme) -> Vec<Line<'static>> {
    let indices = view.step_params(course);
    let params = &view.ranged;
    let labels: Vec<String> = indices
        .iter()
        .filter_map(|&i| params.get(i))
        .map(|p| theme.text(p.label(theme.lang)).into_owned())
        .collect();
    let width = |s: &str| Span::raw(s).width();
    let label_width = labels.iter().map(|l| width(l)).max().unwrap_or(0);
    // Wide enough for the values a parameter takes as it turns (its ends and one step
    // inside them), not only the current one: turning never moves the layout.
    let value_width = indices
        .iter()
        .filter_map(|&i| Some((params.get(i)?, *view.values.get(i)?)))
        .flat_map(|(p, v)| {
            [v, p.min, p.max, p.min + p.step, p.max - p.step].map(|x| param_text(p, x))
        })
        .map(|t| width(&t))
        .max()
        .unwrap_or(0);
    let mut out = Vec::new();
    for (row, (&i, label)) in indices.iter().zip(&labels).enumerate() {
        let (Some(p), Some(&v)) = (params.get(i), view.values.get(i)) else {
            continue;
        };
        let chosen = row == view.param;
        let mark = if chosen { theme.pointer() } else { " " };
        let style = if chosen {
            theme.heading()
        } else {
            theme.plain()
        };
        let pad = " ".repeat(label_width.saturating_sub(width(label)));
        let value = theme.text(&param_text(p, v)).into_owned();
        let range = format!("{} … {}", param_text(p, p.min), param_text(p, p.max));
        let range = theme.text(&range).into_owned();
        out.push(Line::from(vec![
            Span::styled(format!("{mark} {label}{pad} = "), style),
            Span::styled(format!("{value:>value_width$}"), style),
            Span::raw("  "),
            Span::styled(slider(p, v, theme), theme.dim()),
            Span::styled(format!("  {range}"), theme.dim()),
        ]));
    }
    out
}

/// The width the panel needs, in cells.
pub fn width(view: &LessonView, course: &Course, theme: &Theme) -> u16 {
    let widest = lines(view, course, theme)
        .iter()
        .map(Line::width)
        .max()
        .unwrap_or(0);
    u16::try_from(widest).unwrap_or(u16::MAX)
}

/// Draws the panel; where its rows are fewer than the parameters, the rows around the
/// chosen one, and the heading says which are shown (`1–5 of 7`).
pub fn render(view: &LessonView, course: &Course, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let rows = lines(view, course, theme);
    if rows.is_empty() || area.is_empty() {
        return;
    }
    let focused = view.focus == Focus::Params;
    let mut note = if focused {
        theme.say(ui::PARAMS_KEYS).to_string()
    } else {
        presses_to(view, Focus::Params, theme.glyphs)
            .map(|keys| ui::PARAMS_TAB.fill(theme.lang, &[("keys", &keys)]))
            .unwrap_or_default()
    };
    let room = usize::from(area.height.saturating_sub(1)).max(1);
    let first = view
        .param
        .saturating_sub(room - 1)
        .min(rows.len().saturating_sub(room));
    if rows.len() > room {
        let shown = ui::PARAMS_SHOWN.fill(
            theme.lang,
            &[
                ("from", &(first + 1)),
                ("to", &(first + room)),
                ("n", &rows.len()),
            ],
        );
        note = format!("{shown} {} {note}", theme.dot());
    }
    let inner = heading(
        buf,
        area,
        theme.say(ui::PARAMS),
        &theme.text(&note),
        focused,
        theme,
    );
    for (y, line) in (inner.y..inner.bottom()).zip(rows.iter().skip(first)) {
        clip::put(buf, inner.x, y, line, inner.width, theme.glyphs);
    }
}
