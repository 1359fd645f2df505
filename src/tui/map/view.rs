//! The lesson map: every lesson with its status and score on the left; the selected
//! lesson's summary and steps (done, where it resumes) on the right.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};

use crate::progress::{ExerciseRecord, ExerciseStatus, LessonStatus};
use crate::text::{open, ui};
use crate::tui::app::App;
use crate::tui::prereqs;
use crate::tui::view::clip;
use crate::tui::view::section::heading;
use crate::tui::view::theme::Theme;
use crate::tui::view::wrap::wrap_plain;

/// The mark and the word of a status.
fn status(s: LessonStatus, theme: &Theme) -> (&'static str, &'static str, Style) {
    match s {
        LessonStatus::Done => (theme.check(), theme.say(ui::STATUS_DONE), theme.good()),
        LessonStatus::InProgress => (
            theme.pick("◐", "~"),
            theme.say(ui::STATUS_IN_PROGRESS),
            theme.caution(),
        ),
        LessonStatus::NotStarted => (
            theme.pick("○", "."),
            theme.say(ui::STATUS_NOT_STARTED),
            theme.plain(),
        ),
    }
}

/// Draws the map in `area`.
pub fn render(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer) {
    if area.is_empty() {
        return;
    }
    let (list, detail) = if area.width >= 70 {
        // At 80 columns the list gets 40, so its longest names show whole.
        let w = (area.width * 9 / 20).max(40);
        (
            Rect { width: w, ..area },
            Some(Rect {
                x: area.x + w + 1,
                width: area.width - w - 1,
                ..area
            }),
        )
    } else {
        (area, None)
    };
    lessons(app, theme, list, buf);
    if let Some(d) = detail {
        details(app, theme, d, buf);
    }
}

fn lessons(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let inner = heading(
        buf,
        area,
        theme.say(ui::MAP_LESSONS),
        theme.say(ui::MAP_SOLVED),
        !app.map.in_steps,
        theme,
    );
    let progress = app.store.progress();
    let mut y = inner.y;
    let mut notes: Vec<Line> = Vec::new();
    if let Some(w) = &app.startup_warning {
        notes.extend(wrap_plain(
            &format!("{} {}", theme.warning(), theme.text(w)),
            theme.caution(),
            usize::from(inner.width),
        ));
    }
    if !app.load_errors.is_empty() {
        let count = ui::MAP_LOAD_ERRORS.fill(theme.lang, app.load_errors.len(), &[]);
        let msg = format!("{} {count}", theme.warning());
        notes.extend(wrap_plain(&msg, theme.caution(), usize::from(inner.width)));
        // The first few, each with its error; the rest are counted.
        const SHOWN: usize = 3;
        for e in app.load_errors.iter().take(SHOWN) {
            let text = theme.text(e);
            notes.extend(wrap_plain(&text, theme.plain(), usize::from(inner.width)));
        }
        if app.load_errors.len() > SHOWN {
            let more =
                ui::MAP_AND_MORE.fill(theme.lang, &[("n", &(app.load_errors.len() - SHOWN))]);
            notes.extend(wrap_plain(&more, theme.plain(), usize::from(inner.width)));
        }
    }
    if app.courses.is_empty() {
        notes.extend(wrap_plain(
            theme.say(ui::MAP_NO_LESSONS),
            theme.plain(),
            usize::from(inner.width),
        ));
    }
    // Scroll so the selection shows, leaving room for the notes below, and for a sign
    // "↓ 3 more" when lessons are below the last row shown.
    let mut rows = usize::from(inner.height).saturating_sub(notes.len()).max(1);
    let mut first = app.map.selected.saturating_sub(rows - 1);
    let mut below = app.courses.len().saturating_sub(first + rows);
    if below > 0 && rows > 1 {
        rows -= 1;
        first = app.map.selected.saturating_sub(rows - 1);
        below = app.courses.len().saturating_sub(first + rows);
    }
    for (i, c) in app.courses.iter().enumerate().skip(first).take(rows) {
        if y >= inner.bottom() {
            break;
        }
        let id = &c.lesson.id;
        let step_ids: Vec<&str> = c.lesson.steps.iter().map(|s| s.id.as_str()).collect();
        let (mark, _, style) = if prereqs::blocking(app, i).is_empty() {
            status(progress.status(id, &step_ids), theme)
        } else {
            // Closed until its prerequisites are done (`--require-prereqs`).
            (theme.pick("⊘", "x"), "", theme.dim())
        };
        let score = match (c.exercises(), progress.lesson(id)) {
            (0, _) => String::new(),
            (n, Some(r)) => format!("{}", r.score(n)),
            (n, None) => format!("0/{n}"),
        };
        let title = theme.text(c.title(&app.config.lang)).into_owned();
        let selected = i == app.map.selected;
        let pointer = if selected { theme.pointer() } else { " " };
        let right = format!(" {score:>3}");
        // The pointer and the mark take two cells each before the name.
        let room = usize::from(inner.width).saturating_sub(right.len() + 4);
        let title = clip::fit(
            &Line::raw(title),
            u16::try_from(room).unwrap_or(u16::MAX),
            theme.glyphs,
        )
        .to_string();
        let pad = room.saturating_sub(Span::raw(title.as_str()).width());
        let line = Line::from(vec![
            Span::raw(format!("{pointer} ")),
            Span::styled(format!("{mark} "), style),
            Span::styled(
                format!("{title}{}", " ".repeat(pad)),
                if selected {
                    theme.heading()
                } else {
                    theme.plain()
                },
            ),
            Span::styled(right, theme.dim()),
        ]);
        let line = if selected && !app.map.in_steps {
            line.style(theme.selected())
        } else {
            line
        };
        clip::put(buf, inner.x, y, &line, inner.width, theme.glyphs);
        y += 1;
    }
    if below > 0 && y < inner.bottom() {
        let more = ui::MAP_MORE_BELOW.fill(
            theme.lang,
            &[("arrow", &theme.pick("↓", "v")), ("n", &below)],
        );
        let line = Line::styled(format!("  {more}"), theme.dim());
        clip::put(buf, inner.x, y, &line, inner.width, theme.glyphs);
        y += 1;
    }
    let y = inner
        .bottom()
        .saturating_sub(u16::try_from(notes.len()).unwrap_or(0))
        .max(y);
    for (y, line) in (y..inner.bottom()).zip(notes) {
        clip::put(buf, inner.x, y, &line, inner.width, theme.glyphs);
    }
}

fn details(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let Some(c) = app.courses.get(app.map.selected) else {
        return;
    };
    let lang = &app.config.lang;
    let progress = app.store.progress();
    let id = &c.lesson.id;
    let inner = heading(
        buf,
        area,
        &theme.text(c.title(lang)),
        "",
        app.map.in_steps,
        theme,
    );
    let w = usize::from(inner.width);
    let mut lines: Vec<Line> =
        wrap_plain(&theme.text(c.lesson.summary.get(lang)), theme.plain(), w);
    let resume = progress.resume_step(id) as usize;
    let record = progress.lesson(id);
    let step_ids: Vec<&str> = c.lesson.steps.iter().map(|s| s.id.as_str()).collect();
    let (_, word, style) = status(progress.status(id, &step_ids), theme);
    let mut state = vec![Span::styled(word.to_string(), style)];
    if c.exercises() > 0 {
        let score = record.map_or_else(
            || format!("0/{}", c.exercises()),
            |r| r.score(c.exercises()).to_string(),
        );
        let score = ui::MAP_SCORE.fill(theme.lang, &[("score", &score)]);
        state.push(Span::raw(format!(" {} {score}", theme.pick("·", "-"))));
    }
    if let Some(r) = record.filter(|r| r.after_solution() > 0) {
        let after = open::MAP_AFTER_SOLUTION.fill(theme.lang, r.after_solution() as usize, &[]);
        state.push(Span::raw(format!(" {} {after}", theme.pick("·", "-"))));
    }
    if let Some(r) = record.filter(|r| r.revealed() > 0) {
        let shown = ui::MAP_REVEALED.fill(theme.lang, r.revealed() as usize, &[]);
        state.push(Span::raw(format!(" {} {shown}", theme.pick("·", "-"))));
    }
    lines.push(Line::from(""));
    // Wrapped: the counts of solved, solved after the solution and solutions shown read
    // whole at 80 columns.
    lines.extend(crate::tui::view::wrap::wrap(&state, w));
    lines.extend(before_this(app, theme, w));
    lines.push(Line::from(""));
    let steps_top = lines.len();
    for (i, s) in c.lesson.steps.iter().enumerate() {
        let done = record.is_some_and(|r| r.steps_done.contains(&s.id));
        // An exercise's step says how it stands: solved, solved after the solution, open.
        let status = s.exercise.as_ref().map(|e| {
            record
                .and_then(|r| r.exercises.get(&e.id))
                .map_or(ExerciseStatus::Open, ExerciseRecord::status)
        });
        let after = status == Some(ExerciseStatus::SolvedAfterSolution);
        let mark = if after {
            theme.pick("◑", "~")
        } else if done {
            theme.check()
        } else {
            theme.pick("·", ".")
        };
        let here = if record.is_some() && i == resume {
            format!(" {} {}", theme.pick("←", "<-"), theme.say(ui::MAP_RESUME))
        } else {
            String::new()
        };
        let ex = match status {
            Some(ExerciseStatus::Solved) => format!(" {}", theme.say(open::MAP_EXERCISE_SOLVED)),
            Some(ExerciseStatus::SolvedAfterSolution) => {
                format!(" {}", theme.say(open::MAP_EXERCISE_AFTER))
            }
            Some(ExerciseStatus::Open) => format!(" {}", theme.say(open::MAP_EXERCISE_OPEN)),
            None => String::new(),
        };
        let chosen = app.map.in_steps && i == app.map.step;
        let pointer = if chosen { theme.pointer() } else { " " };
        let line = Line::from(vec![
            Span::raw(format!("{pointer} ")),
            Span::styled(
                format!("{mark} "),
                if after {
                    theme.caution()
                } else if done {
                    theme.good()
                } else {
                    theme.dim()
                },
            ),
            Span::raw(format!("{}. {}", i + 1, theme.text(s.title.get(lang)))),
            Span::styled(format!("{ex}{here}"), theme.dim()),
        ]);
        lines.push(if chosen {
            line.style(theme.selected())
        } else {
            line
        });
    }
    // Keep the chosen step in view.
    let rows = usize::from(inner.height);
    let chosen_row = steps_top
        + if app.map.in_steps {
            app.map.step
        } else {
            resume
        };
    let first = (chosen_row + 1).saturating_sub(rows);
    for (y, line) in (inner.y..inner.bottom()).zip(lines.iter().skip(first)) {
        clip::put(buf, inner.x, y, line, inner.width, theme.glyphs);
    }
}

/// "First: Translation ✓, Scale ○": the lesson's prerequisites, each marked done or not,
/// and, when the class takes lessons in order, that it opens once they are done.
fn before_this(app: &App, theme: &Theme, width: usize) -> Vec<Line<'static>> {
    let index = app.map.selected;
    let list = prereqs::of(app, index);
    if list.is_empty() {
        return Vec::new();
    }
    let lang = &app.config.lang;
    let names: Vec<String> = list
        .iter()
        .filter_map(|(i, done)| {
            let c = app.courses.get(*i)?;
            let (mark, _, _) = status(
                if *done {
                    LessonStatus::Done
                } else {
                    LessonStatus::NotStarted
                },
                theme,
            );
            Some(format!("{} {mark}", theme.text(c.title(lang))))
        })
        .collect();
    let mut text = ui::MAP_FIRST.fill(theme.lang, &[("names", &names.join(", "))]);
    if !prereqs::blocking(app, index).is_empty() {
        text.push_str(theme.say(ui::MAP_OPENS_LATER));
    }
    wrap_plain(&text, theme.dim(), width)
}
