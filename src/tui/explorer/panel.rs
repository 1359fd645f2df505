//! The explorer panel: a heading with the keys that drive it, the wireframe with every
//! method's path, and under it the plot of angular speed with its legend.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use crate::text::ui;
use crate::tui::explorer::chart::SpeedChart;
use crate::tui::explorer::scene::ExplorerScene;
use crate::tui::explorer::{Explorer, style};
use crate::tui::view::clip;
use crate::tui::view::section::heading;
use crate::tui::view::theme::Theme;
use crate::tui::wireframe::Mode;

/// Rows below which the plot is left out (the wireframe keeps them).
const MIN_ROWS_FOR_PLOT: u16 = 12;
/// Rows the plot takes when the panel allows: its legend, six or seven rows of lines (enough for
/// SLERP's staircase over three segments to show three steps), the axis and its labels.
const PLOT_ROWS: u16 = 10;
/// Rows the wireframe keeps above the plot.
const MIN_SCENE_ROWS: u16 = 7;

/// The legend: the plot's name, each method's glyph and name in its style, and LERP's
/// |q|, on one line of `width` — in a narrow panel without the name and the spaces after
/// the glyphs (`~LERP oSLERP`), and where even that does not fit in as many lines as it
/// needs, never cutting an entry.
fn legend(x: &Explorer, theme: &Theme, width: u16) -> Vec<Line<'static>> {
    let entries = |compact: bool| {
        let sep = if compact { "" } else { " " };
        let mut out = Vec::new();
        if !compact {
            out.push(Span::styled(
                theme.text("dθ/ds:").into_owned(),
                theme.heading(),
            ));
        }
        for &m in &x.methods {
            out.push(Span::styled(
                format!("{}{sep}{}", style::glyph(m), m.name()),
                style::line(m, theme.colors),
            ));
        }
        if x.methods.contains(&crate::math::interp_path::Method::Lerp) {
            let name = if compact {
                "|q|".to_string()
            } else {
                theme.say(ui::NORM_OF_LERP).to_string()
            };
            out.push(Span::styled(
                format!("{}{sep}{name}", style::NORM_GLYPH),
                style::norm(theme.colors),
            ));
        }
        out
    };
    let one_line = |entries: Vec<Span<'static>>, gap: &'static str| {
        let mut spans = Vec::new();
        for (i, e) in entries.into_iter().enumerate() {
            if i > 0 {
                spans.push(Span::raw(if i == 1 { " " } else { gap }));
            }
            spans.push(e);
        }
        Line::from(spans)
    };
    let width = usize::from(width);
    let full = one_line(entries(false), "  ");
    if full.width() <= width {
        return vec![full];
    }
    let compact = entries(true);
    let short = one_line(compact.clone(), " ");
    if short.width() <= width {
        // No name first: every gap is one space.
        return vec![Line::from(
            compact
                .into_iter()
                .enumerate()
                .flat_map(|(i, e)| (i > 0).then(|| Span::raw(" ")).into_iter().chain([e]))
                .collect::<Vec<_>>(),
        )];
    }
    let mut lines: Vec<Vec<Span<'static>>> = vec![Vec::new()];
    let mut used = 0;
    for entry in entries(false) {
        let w = entry.width();
        if used > 0 && used + 2 + w > width {
            lines.push(Vec::new());
            used = 0;
        } else if used > 0 {
            lines.last_mut().expect("a line").push(Span::raw("  "));
            used += 2;
        }
        used += w;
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
    let inner = framed(focus, theme, area, buf);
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
        draw_plot(x, theme, plot, buf);
    }
}

/// The panel's heading, naming the keys it takes (or those that lead to it), drawn over
/// `area`; the area under it.
fn framed(focus: PanelFocus<'_>, theme: &Theme, area: Rect, buf: &mut Buffer) -> Rect {
    let note = match focus {
        PanelFocus::Clock => theme.say(ui::EXPLORER_KEYS),
        PanelFocus::Camera => theme.say(ui::CAMERA_KEYS),
        PanelFocus::None(away) => away,
    };
    let focused = !matches!(focus, PanelFocus::None(_));
    heading(buf, area, theme.say(ui::EXPLORER), note, focused, theme)
}

/// Draws the panel on the explorer's own page (F2 in an explorer step): as [`render`]
/// where the panel has the rows for the wireframe and the plot, else the plot alone with
/// its legend — the curves and the glyphs' names that the step's questions read, which
/// the lesson's page leaves out at small sizes (its wireframe is there).
pub fn render_page(
    x: &Explorer,
    focus: PanelFocus<'_>,
    mode: Mode,
    theme: &Theme,
    area: Rect,
    buf: &mut Buffer,
) {
    if area.height > MIN_ROWS_FOR_PLOT || area.is_empty() {
        return render(x, focus, mode, theme, area, buf);
    }
    let inner = framed(focus, theme, area, buf);
    draw_plot(x, theme, inner, buf);
}

/// The legend and, under it, the plot of angular speed in `plot`.
fn draw_plot(x: &Explorer, theme: &Theme, plot: Rect, buf: &mut Buffer) {
    if plot.is_empty() {
        return;
    }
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
