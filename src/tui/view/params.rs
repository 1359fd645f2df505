//! The parameter panel: each parameter the step lets the student turn, its value with
//! its unit, and where it stands in its range.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};

use super::section::heading;
use super::theme::Theme;
use crate::lesson::schema::Param;
use crate::tui::app::{Focus, LessonView, param_text};
use crate::tui::course::Course;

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

/// Draws the panel.
pub fn render(view: &LessonView, course: &Course, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let indices = view.step_params(course);
    if indices.is_empty() || area.is_empty() {
        return;
    }
    let focused = view.focus == Focus::Params;
    let note = if focused {
        "←→ turn, ↑↓ choose"
    } else {
        "Tab: turn them"
    };
    let inner = heading(buf, area, "Parameters", &theme.text(note), focused, theme);
    let labels: Vec<String> = indices
        .iter()
        .filter_map(|&i| course.lesson.params.get(i))
        .map(|p| theme.text(p.label()).into_owned())
        .collect();
    let label_width = labels
        .iter()
        .map(|l| Span::raw(l.as_str()).width())
        .max()
        .unwrap_or(0);
    let value_width = indices
        .iter()
        .filter_map(|&i| {
            Some(param_text(
                course.lesson.params.get(i)?,
                *view.values.get(i)?,
            ))
        })
        .map(|t| Span::raw(t).width())
        .max()
        .unwrap_or(0);
    for (row, (&i, label)) in indices.iter().zip(&labels).enumerate() {
        let y = inner.y + u16::try_from(row).unwrap_or(u16::MAX);
        if y >= inner.bottom() {
            break;
        }
        let (Some(p), Some(&v)) = (course.lesson.params.get(i), view.values.get(i)) else {
            continue;
        };
        let chosen = row == view.param;
        let mark = if chosen { theme.pointer() } else { " " };
        let style = if chosen {
            theme.heading()
        } else {
            theme.plain()
        };
        let pad = " ".repeat(label_width.saturating_sub(Span::raw(label.as_str()).width()));
        let value = theme.text(&param_text(p, v)).into_owned();
        let range = theme
            .text(&format!(
                "{} … {}",
                param_text(p, p.min),
                param_text(p, p.max)
            ))
            .into_owned();
        let line = Line::from(vec![
            Span::styled(format!("{mark} {label}{pad} = "), style),
            Span::styled(format!("{value:>value_width$}"), style),
            Span::raw("  "),
            Span::styled(slider(p, v, theme), theme.dim()),
            Span::styled(format!("  {range}"), theme.dim()),
        ]);
        buf.set_line(inner.x, y, &line, inner.width);
    }
}
