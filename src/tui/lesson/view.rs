//! The lesson view's layout: prose, live values and parameters on the left, the
//! wireframe on the right, the exercise across the bottom. It adapts to the size: below
//! a width the picture gets its own page (F2 swaps it with the text) rather than a
//! sliver, where both fit F2 shows the text alone, and the prose scrolls when it does
//! not fit.

mod exercise;
mod focus_keys;
mod params;
mod prose;
mod scene;
mod values;

use ratatui::buffer::Buffer;
use ratatui::layout::{Position, Rect};
use ratatui::text::{Line, Span};

use crate::lesson::course::Course;
use crate::text::ui;
use crate::tui::app::App;
use crate::tui::explorer::panel::{self, PanelFocus};
use crate::tui::explorer::readout;
use crate::tui::lesson::{Focus, LessonView};
use crate::tui::view::clip;
use crate::tui::view::theme::Theme;
use crate::tui::view::wrap::wrap;
use focus_keys::presses_to;

/// The narrowest wireframe worth drawing beside the text: narrower, a turned plane or a
/// sheared cube no longer reads, and the picture gets its own page instead (F2).
pub const MIN_WIREFRAME_WIDTH: u16 = 28;
/// The narrowest explorer worth drawing beside the text.
const MIN_EXPLORER_WIDTH: u16 = 30;
/// The narrowest text column (where the explorer's readout is, as narrow as it is laid out).
const MIN_TEXT_WIDTH: u16 = readout::NARROWEST;
/// The widest text column: longer lines are hard to read.
const MAX_TEXT_WIDTH: u16 = 80;
/// Rows always left above the exercise panel.
const MIN_TOP_ROWS: u16 = 6;
/// Rows the wireframe panel keeps (its heading included) while an exercise is open:
/// fewer, and a sheared cube or a turned F no longer reads.
pub const MIN_SCENE_ROWS: u16 = 14;
/// Rows the text keeps above an exercise placed under it.
const MIN_TEXT_ROWS: u16 = 5;

/// The title bar's text for a lesson at a step: the lesson's title, and the step after it
/// (the title bar shortens the lesson's title first, so the step's stays readable).
pub fn title(view: &LessonView, course: &Course, app: &App, theme: &Theme) -> (String, String) {
    let lang = &app.config.lang;
    let n = course.lesson.steps.len();
    let step_title = view.step_of(course).map_or("", |s| s.title.get(lang));
    let (sep, dot) = (theme.pick("│", "|"), theme.dot());
    (
        theme.text(course.title(lang)).into_owned(),
        theme
            .text(&format!(
                " {sep} {} {dot} {step_title}",
                ui::TITLE_STEP.fill(theme.lang, &[("i", &(view.step + 1)), ("n", &n)])
            ))
            .into_owned(),
    )
}

/// A lesson step's pages, which F2 turns (`LessonView::page`, counted modulo the pages
/// the step has at the screen's size).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Page {
    /// The text, values and parameters, with the picture beside them where it fits.
    Both,
    /// The step's text alone across the screen: the derivation whole with the exercise open.
    Text,
    /// The picture alone, where it does not fit beside the text.
    Picture,
    /// An explorer step's readout whole beside its panel (see `explorer_page`).
    Explorer,
}

/// The page shown: where text and picture fit side by side, both, then the text alone;
/// where they do not, the text with its values, the picture, then the text alone; in an
/// explorer step, both, the explorer's page, then the text alone.
fn page(view: &LessonView, has_scene: bool, fits: bool) -> Page {
    let pages: &[Page] = match (has_scene, view.explorer.is_some(), fits) {
        (false, _, _) => &[Page::Both],
        (true, true, _) => &[Page::Both, Page::Explorer, Page::Text],
        (true, false, true) => &[Page::Both, Page::Text],
        (true, false, false) => &[Page::Both, Page::Picture, Page::Text],
    };
    pages[view.page % pages.len()]
}

/// Draws the lesson in `area`; returns where the text cursor goes when typing.
pub fn render(
    app: &App,
    view: &LessonView,
    theme: &Theme,
    area: Rect,
    buf: &mut Buffer,
) -> Option<Position> {
    let course = app.courses.get(view.course)?;
    let step = view.step_of(course)?;
    let lang = &app.config.lang;

    let record = step
        .exercise
        .as_ref()
        .and_then(|ex| app.store.progress().exercise(&course.lesson.id, &ex.id));
    let ex = exercise::input(view, course, record, lang);
    let ex_height = |width: u16| {
        ex.as_ref().map_or(0, |inp| {
            let p = exercise::panel(inp, theme, width);
            u16::try_from(p.lines.len() + 1).unwrap_or(u16::MAX)
        })
    };

    // Left column wide enough for the values; the wireframe gets the rest, if it is enough.
    let values_width = values::width(view, theme)
        .max(params::width(view, course, theme))
        .max(
            view.explorer
                .as_ref()
                .map_or(0, |x| readout::width(x, theme)),
        )
        .saturating_add(1);
    // About half the width, but prose lines of at most MAX_TEXT_WIDTH read best.
    let half = (area.width.saturating_mul(9) / 20).min(MAX_TEXT_WIDTH);
    let wanted = values_width.max(half).max(MIN_TEXT_WIDTH);
    let has_scene = view.live.scene.is_some() || view.explorer.is_some();
    // A frame far wider than tall needs a wider panel for its height to read.
    let min_wireframe = match &view.live.scene {
        Some(Ok(scene)) => scene.min_width(&view.camera).max(MIN_WIREFRAME_WIDTH),
        _ => MIN_WIREFRAME_WIDTH,
    };
    // The explorer is the point of its step: it keeps its width, and the text is cut.
    let fits = match view.explorer {
        Some(_) => area.width >= MIN_TEXT_WIDTH + MIN_EXPLORER_WIDTH,
        None => area.width >= wanted.min(area.width).saturating_add(min_wireframe),
    };
    let min_right = if view.explorer.is_some() {
        MIN_EXPLORER_WIDTH
    } else {
        min_wireframe
    };
    // F2: the step's other pages (see `Page`).
    let shown = page(view, has_scene, fits);
    let left_w = if has_scene && fits && shown == Page::Both {
        Some(wanted.min(area.width - min_right))
    } else {
        None
    };

    // The exercise across the bottom, unless that leaves the wireframe fewer than
    // MIN_SCENE_ROWS: then the wireframe keeps the right column's full height and the
    // exercise goes under the text, which scrolls instead.
    let across = ex_height(area.width).min(
        area.height
            .saturating_sub(MIN_TOP_ROWS)
            .max(area.height / 2),
    );
    let tall_scene = view.explorer.is_none()
        && across > 0
        && area.height.saturating_sub(across) < MIN_SCENE_ROWS
        && area.height >= MIN_SCENE_ROWS;
    let (left, right, bottom) = match left_w {
        Some(left_w) if tall_scene => {
            let column = Rect {
                width: left_w,
                ..area
            };
            let under = ex_height(left_w).min(column.height.saturating_sub(MIN_TEXT_ROWS));
            let (text, exercise) = split_rows(column, column.height - under);
            (text, Some(right_of(area, left_w)), exercise)
        }
        Some(left_w) => {
            let (top, bottom) = split_rows(area, area.height - across);
            (
                Rect {
                    width: left_w,
                    ..top
                },
                Some(right_of(top, left_w)),
                bottom,
            )
        }
        None => {
            let (top, bottom) = split_rows(area, area.height - across);
            (top, None, bottom)
        }
    };

    match (shown, &view.explorer) {
        (Page::Explorer, Some(x)) => {
            explorer_page(app, view, x, theme, left, buf);
            return ex.and_then(|inp| exercise::render(&inp, theme, bottom, buf));
        }
        (Page::Picture, _) => {
            draw_picture(app, view, theme, left, buf);
            return ex.and_then(|inp| exercise::render(&inp, theme, bottom, buf));
        }
        (Page::Text, _) => {
            let width = left.width.min(MAX_TEXT_WIDTH);
            let lines = wrap(
                &prose::spans(step.text.get(lang), theme),
                usize::from(width),
            );
            draw_prose(view, &lines, theme, left, buf);
            return ex.and_then(|inp| exercise::render(&inp, theme, bottom, buf));
        }
        _ => {}
    }

    // Left column: prose, then values, then parameters.
    let prose_lines = wrap(
        &prose::spans(step.text.get(lang), theme),
        usize::from(left.width),
    );
    let params_h = params::height(view, course).min(left.height);
    let rest = left.height - params_h;
    let prose_need = u16::try_from(prose_lines.len() + 1).unwrap_or(u16::MAX);
    let values_full = match &view.explorer {
        // The explorer's formula lines only where the prose still fits whole.
        // Once asked for (m), the formula takes the rows the prose can spare down to three.
        Some(x) => {
            let (least, all) = readout::height(x, theme, left.width);
            let prose_least = if x.formula_asked {
                prose_need.min(3)
            } else {
                prose_need
            };
            rest.saturating_sub(prose_least).clamp(least, all)
        }
        None => values::height(view, theme),
    };
    let prose_h = prose_need.min(rest.saturating_sub(values_full).max(prose_need.min(3)));
    let prose_h = prose_h.min(rest);
    let values_h = rest - prose_h;
    let prose_area = Rect {
        height: prose_h,
        ..left
    };
    draw_prose(view, &prose_lines, theme, prose_area, buf);
    let values_area = Rect {
        y: left.y + prose_h,
        height: values_h.min(values_full.max(1)),
        ..left
    };
    match &view.explorer {
        Some(x) => {
            let scroll = (view.values_scroll, ui::READOUT_MORE_PAGE);
            readout::render(x, theme, scroll, values_area, buf);
        }
        None => values::render(view, theme, values_area, buf),
    }
    let params_area = Rect {
        y: values_area.bottom(),
        height: params_h,
        ..left
    };
    params::render(view, course, theme, params_area, buf);
    if let Some(r) = right {
        draw_picture(app, view, theme, r, buf);
    }
    ex.and_then(|inp| exercise::render(&inp, theme, bottom, buf))
}

/// The explorer's own page in `area` (F2 in an explorer step): its readout whole on
/// the left, as wide as its lines want (scrolled by `[` `]` where it is still too long), the
/// parameters under it where rows are left, and the panel on the right, with the speed
/// plot and its legend where it has too few rows for the wireframe as well.
fn explorer_page(
    app: &App,
    view: &LessonView,
    x: &crate::tui::explorer::Explorer,
    theme: &Theme,
    area: Rect,
    buf: &mut Buffer,
) {
    let Some(course) = app.courses.get(view.course) else {
        return;
    };
    let left_w = readout::width(x, theme)
        .saturating_add(1)
        .max(MIN_TEXT_WIDTH)
        .min(area.width.saturating_sub(MIN_EXPLORER_WIDTH + 1));
    let left = Rect {
        width: left_w,
        ..area
    };
    let (_, all) = readout::height(x, theme, left_w);
    let params_h = params::height(view, course);
    let readout_h = all.min(left.height);
    let params_h = if readout_h + params_h <= left.height {
        params_h
    } else {
        0
    };
    let (readout_area, rest) = split_rows(left, left.height - params_h);
    let scroll = (view.values_scroll, ui::READOUT_MORE_SCROLL);
    readout::render(x, theme, scroll, readout_area, buf);
    params::render(view, course, theme, rest, buf);
    let away = keys_to_explorer(view, theme);
    panel::render_page(
        x,
        panel_focus(view, &away),
        app.config.wireframe,
        theme,
        right_of(area, left_w),
        buf,
    );
}

/// The step's picture in `area`: its explorer, else its wireframe.
fn draw_picture(app: &App, view: &LessonView, theme: &Theme, area: Rect, buf: &mut Buffer) {
    match &view.explorer {
        Some(x) => {
            let away = keys_to_explorer(view, theme);
            let focus = panel_focus(view, &away);
            panel::render(x, focus, app.config.wireframe, theme, area, buf);
        }
        None => scene::render(view, app.config.wireframe, theme, area, buf),
    }
}

/// The keys that bring the focus to the explorer's panel, as its heading says them
/// (`Tab: explorer`); empty when no keys do.
fn keys_to_explorer(view: &LessonView, theme: &Theme) -> String {
    presses_to(view, Focus::Explorer, theme.glyphs)
        .map(|keys| ui::EXPLORER_TAB.fill(theme.lang, &[("keys", &keys)]))
        .unwrap_or_default()
}

/// How the explorer's panel takes the keys with the lesson's focus; `away` is what its
/// heading says when it does not ([`keys_to_explorer`]).
fn panel_focus<'a>(view: &LessonView, away: &'a str) -> PanelFocus<'a> {
    match view.focus {
        Focus::Explorer => PanelFocus::Clock,
        Focus::Camera => PanelFocus::Camera,
        Focus::Params | Focus::Answer => PanelFocus::None(away),
    }
}

/// `area` cut after `rows` rows: the part above and the part below.
fn split_rows(area: Rect, rows: u16) -> (Rect, Rect) {
    let rows = rows.min(area.height);
    (
        Rect {
            height: rows,
            ..area
        },
        Rect {
            y: area.y + rows,
            height: area.height - rows,
            ..area
        },
    )
}

/// The part of `area` right of a `left_w`-wide column and a one-cell gap.
fn right_of(area: Rect, left_w: u16) -> Rect {
    let x = (area.x + left_w + 1).min(area.right());
    Rect {
        x,
        width: area.right() - x,
        ..area
    }
}

/// The prose from the scrolled line; a notice on the last row when more follows.
fn draw_prose(
    view: &LessonView,
    lines: &[Line<'static>],
    theme: &Theme,
    area: Rect,
    buf: &mut Buffer,
) {
    if area.is_empty() {
        return;
    }
    let rows = usize::from(area.height);
    // The last row of the area stays blank as a gap, unless the text needs it.
    let usable = if lines.len() < rows {
        rows
    } else {
        rows.saturating_sub(1).max(1)
    };
    // `{` `}` turn pages; one line of the last page stays in view for context.
    let page = usable.saturating_sub(1).max(1);
    let first = view
        .prose_scroll
        .saturating_mul(page)
        .min(lines.len().saturating_sub(usable));
    let cut = lines.len() > first + usable;
    let notice = match (first > 0, cut) {
        (true, true) => Some(ui::PROSE_BOTH),
        (true, false) => Some(ui::PROSE_BACK),
        (false, true) => Some(ui::PROSE_MORE),
        (false, false) => None,
    }
    .map(|msg| {
        let text = format!("{} {}", theme.pick("…", "..."), theme.say(msg));
        Span::styled(text, theme.dim())
    });
    // The notice takes the last row; with a single row it follows the line's start.
    let text_rows = if notice.is_some() {
        usable.min(rows - 1)
    } else {
        usable
    };
    for (y, line) in (area.y..area.bottom()).zip(lines.iter().skip(first).take(text_rows)) {
        clip::put(buf, area.x, y, line, area.width, theme.glyphs);
    }
    if let Some(notice) = notice {
        let y = area.bottom() - 1;
        let line = if rows == 1 {
            let room = area
                .width
                .saturating_sub(u16::try_from(notice.width() + 1).unwrap_or(u16::MAX));
            let start = lines.get(first).cloned().unwrap_or_default();
            let mut spans = clip::fit(&start, room, theme.glyphs).spans;
            spans.push(Span::raw(" "));
            spans.push(notice);
            Line::from(spans)
        } else {
            Line::from(notice)
        };
        clip::put(buf, area.x, y, &line, area.width, theme.glyphs);
    }
}
