//! The explorer panel: a heading with the keys that drive it, the wireframe with every
//! method's path, and under it the plot of angular speed with its legend.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use super::clip;
use super::section::heading;
use super::theme::Theme;
use crate::text::ui;
use crate::tui::explorer::chart::SpeedChart;
use crate::tui::explorer::scene::ExplorerScene;
use crate::tui::explorer::{Explorer, style};
use crate::tui::wireframe::Mode;

/// Rows below which the plot is left out (the wireframe keeps them).
const MIN_ROWS_FOR_PLOT: u16 = 12;
/// Rows the plot takes when the panel allows: its legend, six or seven rows of lines (enough for
/// SLERP's staircase over three segments to show three steps), the axis and its labels.
const PLOT_ROWS: u16 = 10;
/// Rows the wireframe keeps above the plot.
const MIN_SCENE_ROWS: u16 = 7;

/// The legend: the plot's name, each method's glyph and name in its style, and LERP's
/// |q| — in as many lines of `width` as it needs, never cutting an entry.
fn legend(x: &Explorer, theme: &Theme, width: u16) -> Vec<Line<'static>> {
    let mut entries = vec![Span::styled(
        theme.text("dθ/ds:").into_owned(),
        theme.heading(),
    )];
    for &m in &x.methods {
        entries.push(Span::styled(
            format!("{} {}", style::glyph(m), m.name()),
            style::line(m, theme.colors),
        ));
    }
    if x.methods.contains(&crate::math::interp_path::Method::Lerp) {
        entries.push(Span::styled(
            format!("{} {}", style::NORM_GLYPH, theme.say(ui::NORM_OF_LERP)),
            style::norm(theme.colors),
        ));
    }
    let mut lines: Vec<Vec<Span<'static>>> = vec![Vec::new()];
    let mut used = 0;
    for entry in entries {
        let w = entry.width();
        let gap = if used == 0 { 0 } else { 2 };
        if used > 0 && used + gap + w > usize::from(width) {
            lines.push(Vec::new());
            used = 0;
        } else if gap > 0 {
            lines.last_mut().expect("a line").push(Span::raw("  "));
        }
        used += if used == 0 { w } else { gap + w };
        lines.last_mut().expect("a line").push(entry);
    }
    lines.into_iter().map(Line::from).collect()
}

/// How the panel takes the keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PanelFocus<'a> {
    /// It does not; the heading says which keys lead to it (`Tab: explorer`).
    None(&'a str),
    /// Playing and scrubbing.
    Clock,
    /// Orbiting the camera.
    Camera,
}

/// Draws the panel.
pub fn render(
    x: &Explorer,
    focus: PanelFocus<'_>,
    mode: Mode,
    theme: &Theme,
    area: Rect,
    buf: &mut Buffer,
) {
    if area.is_empty() {
        return;
    }
    let note = match focus {
        PanelFocus::Clock => theme.say(ui::EXPLORER_KEYS),
        PanelFocus::Camera => theme.say(ui::CAMERA_KEYS),
        PanelFocus::None(away) => away,
    };
    let focused = !matches!(focus, PanelFocus::None(_));
    let inner = heading(buf, area, theme.say(ui::EXPLORER), note, focused, theme);
    let (scene_area, plot_area) = if inner.height >= MIN_ROWS_FOR_PLOT {
        let plot = (inner.height * 2 / 5)
            .max(PLOT_ROWS.min(inner.height - MIN_SCENE_ROWS))
            .max(5);
        let scene = Rect {
            height: inner.height - plot,
            ..inner
        };
        let plot = Rect {
            y: scene.bottom(),
            height: plot,
            ..inner
        };
        (scene, Some(plot))
    } else {
        (inner, None)
    };
    let scene = ExplorerScene {
        model: &x.model,
        tracks: &x.tracks,
        s: x.clock.s,
        selected: x.selected,
        camera: &x.camera,
        mode,
        colors: theme.colors,
    };
    (&scene).render(scene_area, buf);
    if let Some(plot) = plot_area {
        // The legend's lines, leaving the chart at least four rows.
        let lines = legend(x, theme, plot.width);
        let rows = u16::try_from(lines.len())
            .unwrap_or(u16::MAX)
            .min(plot.height.saturating_sub(4).max(1));
        for (y, line) in (plot.y..plot.y + rows).zip(&lines) {
            clip::put(buf, plot.x, y, line, plot.width, theme.glyphs);
        }
        let chart = SpeedChart {
            tracks: &x.tracks,
            s: x.clock.s,
            selected: x.selected,
            colors: theme.colors,
            ascii: theme.glyphs == crate::tui::formula::Glyphs::Ascii,
        };
        let rest = Rect {
            y: plot.y + rows,
            height: plot.height - rows,
            ..plot
        };
        (&chart).render(rest, buf);
    }
}
