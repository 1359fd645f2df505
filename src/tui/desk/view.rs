//! The dashboard's screen, drawn from a [`Board`] with the tutor's look (its theme,
//! section headings and `clip::put`, so no text is cut silently): a title bar, the
//! connected students (id, name, address, for how long, where), who is stuck with
//! their last answer and what was said of it, and the keys; or one student's recent
//! attempts.

use crate::text::{Lang, Msg, board};
use std::time::{Duration, Instant};

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};

use crate::lab::{Board, Place, Row, STUCK_TRIES, STUCK_WINDOW, Try};
use crate::lesson::course::Course;
use crate::tui::view::clip;
use crate::tui::view::section::heading;
use crate::tui::view::theme::Theme;

/// What the screen shows.
pub struct View<'a> {
    /// The lab's state.
    pub board: &'a Board,
    /// The server's lessons (for the titles).
    pub courses: &'a [Course],
    /// The instructor's language.
    pub lang: &'a str,
    /// The look.
    pub theme: Theme,
    /// The selected row's index.
    pub selected: usize,
    /// The selected student's attempts are shown instead of the list.
    pub detail: bool,
    /// The time the durations are counted to.
    pub now: Instant,
}

/// The columns of the list: their titles and widths (the last takes the rest).
const COLUMNS: [(Msg, u16); 4] = [
    (board::STUDENT, 12),
    (board::NAME, 14),
    (board::FROM, 16),
    (board::FOR, 8),
];

/// Writes `text` in `style` at `x`, `y`, within `width`; the columns written. What a
/// student typed or the roster says is shown with its control characters as `?`.
fn text(buf: &mut Buffer, x: u16, y: u16, text: &str, width: u16, style: Style, t: &Theme) -> u16 {
    let shown = crate::printable::line(text);
    let line = Line::from(Span::styled(t.text(&shown).into_owned(), style));
    clip::put(buf, x, y, &line, width, t.glyphs)
}

/// `text` in lines of at most `width` columns, broken between words (a word longer
/// than a line is left to the line's ellipsis).
fn wrap(text: &str, width: u16) -> Vec<String> {
    use unicode_width::UnicodeWidthStr;
    let width = usize::from(width.max(1));
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.width() + 1 + word.width() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// `d` in words, in `lang`: `45 s`, `12 min`, `2 h 05`.
pub fn span(d: Duration, lang: Lang) -> String {
    let s = d.as_secs();
    match s {
        0..60 => board::SECONDS.fill(lang, &[("n", &s)]),
        60..3600 => board::MINUTES.fill(lang, &[("n", &(s / 60))]),
        _ => board::HOURS.fill(
            lang,
            &[
                ("h", &(s / 3600)),
                ("m", &format!("{:02}", (s % 3600) / 60)),
            ],
        ),
    }
}

impl View<'_> {
    /// The language of the dashboard's words.
    fn ui(&self) -> Lang {
        Lang::of(self.lang)
    }

    /// The lesson and step of `place`, by their titles.
    fn place(&self, place: Option<&Place>) -> String {
        let Some(p) = place else {
            return board::ON_THE_MAP.get(self.ui()).into();
        };
        let Some(course) = self.courses.get(p.course) else {
            return "?".into();
        };
        let lesson = &course.lesson;
        let step = lesson
            .steps
            .get(p.step)
            .map_or("?", |s| s.title.get(self.lang));
        board::PLACE.fill(
            self.ui(),
            &[
                ("lesson", &lesson.title.get(self.lang)),
                ("dot", &self.theme.dot()),
                ("step", &(p.step + 1)),
                ("steps", &lesson.steps.len()),
                ("title", &step),
            ],
        )
    }

    /// The last answer of a try and what was said of it.
    fn answer(&self, t: &Try) -> String {
        let said = t
            .said
            .as_ref()
            .map_or(board::NO_DIAGNOSIS.get(self.ui()), |s| s.get(self.ui()));
        format!("“{}” {} {said}", t.typed, self.theme.dot())
    }

    /// Draws the screen over `area`.
    pub fn render(&self, area: Rect, buf: &mut Buffer) {
        if area.is_empty() {
            return;
        }
        let t = &self.theme;
        let stuck = self.board.rows.iter().filter(|r| r.stuck.is_some()).count();
        let title = board::TITLE.fill(
            self.ui(),
            &[
                ("dot", &t.dot()),
                ("n", &self.board.rows.len()),
                ("stuck", &stuck),
            ],
        );
        buf.set_style(Rect { height: 1, ..area }, t.bar());
        text(buf, area.x, area.y, &title, area.width, t.bar(), t);
        let body = Rect {
            y: area.y + 1,
            height: area.height.saturating_sub(2),
            ..area
        };
        if self.detail {
            self.attempts(body, buf);
        } else {
            self.list(body, buf);
        }
        let keys = if self.detail {
            board::KEYS_DETAIL
        } else {
            board::KEYS_LIST
        }
        .get(self.ui());
        if area.height > 1 {
            text(buf, area.x, area.bottom() - 1, keys, area.width, t.dim(), t);
        }
    }

    /// The students, then who is stuck.
    fn list(&self, area: Rect, buf: &mut Buffer) {
        let t = &self.theme;
        let mut rest = heading(buf, area, board::CONNECTED.get(self.ui()), "", true, t);
        if rest.is_empty() {
            return;
        }
        let mut x = rest.x + 2;
        for (name, w) in COLUMNS {
            text(buf, x, rest.y, name.get(self.ui()), w, t.heading(), t);
            x += w;
        }
        let left = rest.right().saturating_sub(x);
        text(
            buf,
            x,
            rest.y,
            board::WHERE.get(self.ui()),
            left,
            t.heading(),
            t,
        );
        rest.y += 1;
        rest.height -= 1;
        if self.board.rows.is_empty() {
            if !rest.is_empty() {
                text(
                    buf,
                    rest.x + 2,
                    rest.y,
                    board::NOBODY.get(self.ui()),
                    rest.width,
                    t.dim(),
                    t,
                );
            }
            return;
        }
        // Half of what is left for the list, at least, when students are stuck.
        let stuck: Vec<&Row> = self
            .board
            .rows
            .iter()
            .filter(|r| r.stuck.is_some())
            .collect();
        let room = if stuck.is_empty() {
            rest.height
        } else {
            rest.height
                .saturating_sub(u16::try_from(stuck.len() + 1).unwrap_or(u16::MAX))
                .max(rest.height / 2)
        };
        let shown = usize::from(room);
        let first = self.selected.saturating_sub(shown.saturating_sub(1));
        for (i, (y, row)) in (rest.y..rest.y + room)
            .zip(self.board.rows.iter().skip(first))
            .enumerate()
        {
            self.row(
                buf,
                Rect {
                    y,
                    height: 1,
                    ..rest
                },
                row,
                first + i == self.selected,
            );
        }
        let below = Rect {
            y: rest.y + room,
            height: rest.height - room,
            ..rest
        };
        if !stuck.is_empty() {
            self.stuck(below, buf, &stuck);
        }
    }

    /// One student's row.
    fn row(&self, buf: &mut Buffer, area: Rect, row: &Row, selected: bool) {
        let t = &self.theme;
        let style = if selected { t.selected() } else { t.plain() };
        if selected {
            buf.set_style(area, style);
        }
        let mark = match (&row.stuck, selected) {
            (Some(_), _) => t.warning(),
            (None, true) => t.pointer(),
            (None, false) => " ",
        };
        let mark_style = if row.stuck.is_some() { t.bad() } else { style };
        text(buf, area.x, area.y, mark, 2, mark_style.patch(style), t);
        let since = span(self.now.saturating_duration_since(row.since), self.ui());
        let cells = [
            row.id.as_str(),
            row.name.as_deref().unwrap_or(""),
            &row.peer.ip().to_string(),
            &since,
        ];
        let mut x = area.x + 2;
        for ((_, w), cell) in COLUMNS.iter().zip(cells) {
            text(buf, x, area.y, cell, w - 1, style, t);
            x += w;
        }
        let place = self.place(row.place.as_ref());
        text(
            buf,
            x,
            area.y,
            &place,
            area.right().saturating_sub(x),
            style,
            t,
        );
    }

    /// Who is stuck, and on what.
    fn stuck(&self, area: Rect, buf: &mut Buffer, stuck: &[&Row]) {
        let t = &self.theme;
        let note = board::STUCK_NOTE.fill(
            self.ui(),
            &[
                ("tries", &STUCK_TRIES),
                ("minutes", &(STUCK_WINDOW.as_secs() / 60)),
            ],
        );
        let rest = heading(buf, area, board::STUCK.get(self.ui()), &note, false, t);
        for (y, row) in (rest.y..rest.bottom()).zip(stuck) {
            let Some(s) = &row.stuck else { continue };
            let line = board::STUCK_LINE.fill(
                self.ui(),
                &[
                    ("id", &row.id),
                    ("dot", &t.dot()),
                    ("place", &self.place(Some(&s.last.place))),
                    ("wrong", &s.wrong),
                    ("answer", &self.answer(&s.last)),
                ],
            );
            let w = text(buf, rest.x + 2, y, t.warning(), 2, t.bad(), t);
            text(
                buf,
                rest.x + 2 + w + 1,
                y,
                &line,
                rest.width.saturating_sub(w + 3),
                t.plain(),
                t,
            );
        }
    }

    /// The selected student's recent attempts, newest first.
    fn attempts(&self, area: Rect, buf: &mut Buffer) {
        let t = &self.theme;
        let Some(row) = self.board.rows.get(self.selected) else {
            heading(
                buf,
                area,
                board::ATTEMPTS.get(self.ui()),
                board::LEFT.get(self.ui()),
                true,
                t,
            );
            return;
        };
        let who = match &row.name {
            Some(name) => format!("{} ({name})", row.id),
            None => row.id.clone(),
        };
        let rest = heading(
            buf,
            area,
            &board::ATTEMPTS_OF.fill(self.ui(), &[("who", &who)]),
            board::NEWEST_FIRST.get(self.ui()),
            true,
            t,
        );
        let mut rest = rest;
        if let Some(s) = &row.stuck {
            // The mistake in full, wrapped: the list shortens it to one line.
            let mut lines = vec![
                board::STUCK_ON.fill(
                    self.ui(),
                    &[
                        ("wrong", &s.wrong),
                        ("place", &self.place(Some(&s.last.place))),
                    ],
                ),
                board::LAST_ANSWER.fill(self.ui(), &[("answer", &format!("“{}”", s.last.typed))]),
            ];
            if let Some(said) = &s.last.said {
                lines.extend(wrap(said.get(self.ui()), rest.width.saturating_sub(4)));
            }
            for line in lines {
                if rest.is_empty() {
                    return;
                }
                text(
                    buf,
                    rest.x + 2,
                    rest.y,
                    &line,
                    rest.width.saturating_sub(2),
                    t.plain(),
                    t,
                );
                rest.y += 1;
                rest.height -= 1;
            }
            if !rest.is_empty() {
                rest.y += 1;
                rest.height -= 1;
            }
        }
        let tries = self.board.tries.get(&row.id).map_or(&[][..], Vec::as_slice);
        if tries.is_empty() && !rest.is_empty() {
            text(
                buf,
                rest.x + 2,
                rest.y,
                board::NO_ATTEMPT.get(self.ui()),
                rest.width,
                t.dim(),
                t,
            );
        }
        for (y, a) in (rest.y..rest.bottom()).zip(tries.iter().rev()) {
            let (mark, style) = if a.correct {
                (t.check(), t.good())
            } else {
                (t.cross(), t.bad())
            };
            let ago = span(self.now.saturating_duration_since(a.at), self.ui());
            let line = board::ATTEMPT.fill(
                self.ui(),
                &[
                    ("ago", &ago),
                    ("dot", &t.dot()),
                    ("place", &self.place(Some(&a.place))),
                    ("answer", &self.answer(a)),
                ],
            );
            text(buf, rest.x + 2, y, mark, 2, style, t);
            text(
                buf,
                rest.x + 4,
                y,
                &line,
                rest.width.saturating_sub(4),
                t.plain(),
                t,
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_wrap_within_the_width() {
        assert_eq!(wrap("aa bb cc", 5), ["aa bb", "cc"]);
        assert_eq!(wrap("", 5), Vec::<String>::new());
        assert!(wrap("답의 전치 행렬입니다: 행과 열이 바뀌었습니다.", 12).len() > 2);
    }

    #[test]
    fn spans_read_as_words() {
        assert_eq!(span(Duration::from_secs(45), Lang::En), "45 s");
        assert_eq!(span(Duration::from_secs(750), Lang::En), "12 min");
        assert_eq!(span(Duration::from_secs(7500), Lang::En), "2 h 05");
        assert_eq!(span(Duration::from_secs(7500), Lang::Ko), "2시간 05분");
    }
}
