//! Drawing the app: a title bar, the sheet (the map, a lesson or the explorer, each drawn by
//! its component's `view`), any window over it (the help, the scratchpad, the map's
//! question), and the status bar. Views only read the state. The files below are what every
//! screen draws with, one widget or helper per file.

pub mod clip;
pub mod room;
pub mod section;
mod status;
pub mod theme;
mod too_small;
pub mod window;
pub mod wrap;

pub use theme::Theme;

use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::{Position, Rect};
use ratatui::text::{Line, Span};

use super::app::{App, Overlay, Sheet};
use super::explorer::view as free;
use super::help::Help;
use super::help::view as help;
use super::keys::context;
use super::lesson::view as lesson;
use super::map::confirm;
use super::map::view as map;
use super::scratch::view as scratch;
use crate::session::caps::Background;
use crate::text::ui;

/// The smallest terminal the tutor draws in; below it a message says so.
pub const MIN_SIZE: (u16, u16) = (60, 18);

/// Draws the whole app into the frame, placing the cursor when typing.
pub fn draw(app: &App, frame: &mut Frame<'_>) {
    let area = frame.area();
    if let Some(p) = render(app, area, frame.buffer_mut()) {
        frame.set_cursor_position(p);
    }
}

/// Draws the app into `buf` over `area`; returns where the text cursor goes, if anywhere.
/// The palette is chosen for a dark background; on a light one, each colour is replaced
/// by one that reads there (see `theme::on_light`).
pub fn render(app: &App, area: Rect, buf: &mut Buffer) -> Option<Position> {
    let theme = Theme {
        colors: app.config.colors,
        glyphs: app.config.glyphs,
        lang: app.lang(),
    };
    let cursor = render_screen(app, &theme, area, buf);
    if theme.colors && app.config.background == Background::Light {
        for p in area.positions() {
            if let Some(cell) = buf.cell_mut(p) {
                cell.fg = theme::on_light(cell.fg);
            }
        }
    }
    cursor
}

fn render_screen(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer) -> Option<Position> {
    let theme = *theme;
    if area.width < MIN_SIZE.0 || area.height < MIN_SIZE.1 {
        too_small::render(MIN_SIZE, &theme, area, buf);
        return None;
    }
    let title_area = Rect { height: 1, ..area };
    // A notice wider than the screen takes the rows it needs above the last one.
    let notice = status::Notice::wrap(app, &theme, area.width);
    let status_rows = notice.rows();
    let body = Rect {
        y: area.y + 1,
        height: area.height - 1 - status_rows,
        ..area
    };
    let status_area = Rect {
        y: area.bottom() - status_rows,
        height: status_rows,
        ..area
    };
    let (title, mut cursor) = match &app.sheet {
        Sheet::Map => {
            map::render(app, &theme, body, buf);
            if app.map.confirm_reset
                && let Some(c) = app.courses.get(app.map.selected)
            {
                confirm::render(c.title(&app.config.lang), &theme, body, buf);
            }
            ((theme.say(ui::TITLE_MAP).to_string(), String::new()), None)
        }
        Sheet::Explorer(f) => {
            let cursor = free::render(f, app.config.wireframe, &theme, body, buf);
            (
                (theme.say(ui::TITLE_EXPLORER).to_string(), String::new()),
                cursor,
            )
        }
        Sheet::Lesson(view) => {
            let cursor = lesson::render(app, view, &theme, body, buf);
            let title = app
                .courses
                .get(view.course)
                .map_or_else(Default::default, |c| lesson::title(view, c, app, &theme));
            (title, cursor)
        }
    };
    title_bar(&title.0, &title.1, &theme, title_area, buf);
    match &app.overlay {
        Some(Overlay::Help(Help { context, scroll })) => {
            help::render(*context, *scroll, &theme, body, buf);
            cursor = None;
        }
        Some(Overlay::Scratch(s)) => {
            cursor = scratch::render(s, matches!(app.sheet, Sheet::Lesson(_)), &theme, body, buf);
        }
        None => {}
    }
    status::render(notice, context(app), &theme, status_area, buf);
    cursor
}

/// The title bar: `gimbal`, then `name` and `rest`; when they do not fit, `name` is
/// shortened first (down to a few letters), then the whole.
fn title_bar(name: &str, rest: &str, theme: &Theme, area: Rect, buf: &mut Buffer) {
    /// The least of the name kept while the rest is shown.
    const MIN_NAME: u16 = 12;
    let right = format!(" {} ", theme.say(ui::TITLE_HELP));
    let prefix = format!(" gimbal {} ", theme.pick("│", "|"));
    let width = |s: &str| u16::try_from(Span::raw(s).width()).unwrap_or(u16::MAX);
    let room = area.width.saturating_sub(width(&right));
    let name_room = room
        .saturating_sub(width(&prefix))
        .saturating_sub(width(rest))
        .max(MIN_NAME);
    let name = clip::fit(&Line::raw(name), name_room, theme.glyphs).to_string();
    let bold = theme.bar().add_modifier(ratatui::style::Modifier::BOLD);
    let left = Line::from(Span::styled(format!("{prefix}{name}{rest}"), bold));
    let left = clip::fit(&left, room, theme.glyphs);
    let pad = usize::from(room).saturating_sub(left.width());
    let mut spans = left.spans;
    spans.push(Span::styled(" ".repeat(pad), theme.bar()));
    spans.push(Span::styled(right, theme.bar()));
    clip::put(
        buf,
        area.x,
        area.y,
        &Line::from(spans),
        area.width,
        theme.glyphs,
    );
}
