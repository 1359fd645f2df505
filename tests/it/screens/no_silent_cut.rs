//! Nothing on the screen is cut without `…`: every step of every shipped lesson (the step,
//! its symbolic form, the prose and values scrolled, the help, the scratchpad, each panel
//! focused, the explorer, the answer box, each hint, the verdict on each scripted answer,
//! the solution), the map, its steps and the free explorer, drawn at 60x18, 80x24 and
//! 200x60, in Unicode with colours, in ASCII without, and in Korean (where no screen may
//! show an English word beyond formulas, code and key names). Every text goes through
//! `tui::view::clip::put` (clippy refuses the other ways);
//! its audit lists what each widget wanted to write and what it showed. A write passes
//! when the screen shows it whole, or a cut of it that ends in `…`, and nothing drawn
//! later (other than a window over it) hides part of it.

use crate::common;

use std::collections::BTreeSet;

use common::english::english_words;
use gimbal::expr::functions::all_names;
use gimbal::lesson::validate::{lesson_names, student_texts};

use std::path::Path;

use gimbal::lesson::course::{Course, load};
use gimbal::lesson::schema::Expect;
use gimbal::tui::app::{App, Config};
use gimbal::tui::formula::Glyphs;
use gimbal::tui::lesson::Focus;
use gimbal::tui::view::clip::{Mark, audit, ellipsis};
use gimbal::tui::view::render;
use gimbal::tui::wireframe::Mode;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::Span;

/// The sizes every screen is drawn at: the smallest the tutor takes, the one it is laid
/// out for, and a large one.
const SIZES: [(u16, u16); 3] = [(60, 18), (80, 24), (200, 60)];

/// The most times a scroll key is pressed, past any shipped step's text.
const MAX_SCROLL: usize = 60;

/// The problems of one frame: writes the buffer does not show as they were shown, and
/// cuts without the ellipsis.
fn problems(marks: &[Mark], buf: &Buffer, glyphs: Glyphs) -> (Vec<String>, usize) {
    let mut out = Vec::new();
    let mut cuts = 0;
    for (i, m) in marks.iter().enumerate() {
        let Mark::Text {
            x,
            y,
            wanted,
            shown,
        } = m
        else {
            continue;
        };
        if shown != wanted {
            cuts += 1;
            if !shown.ends_with(ellipsis(glyphs)) {
                out.push(format!("{wanted:?} was cut to {shown:?} without …"));
            }
        }
        let width = u16::try_from(Span::raw(shown.as_str()).width()).unwrap_or(u16::MAX);
        let row = Rect::new(*x, *y, width, 1);
        let covered = marks[i + 1..]
            .iter()
            .any(|later| matches!(later, Mark::Cover(r) if r.intersects(row)));
        if covered {
            continue;
        }
        let mut cx = *x;
        let span = Span::raw(shown.as_str());
        for g in span.styled_graphemes(Style::default()).map(|g| g.symbol) {
            let Some(cell) = buf.cell((cx, *y)) else {
                out.push(format!("{shown:?} at ({x}, {y}) runs off the screen"));
                break;
            };
            if cell.symbol() != g {
                out.push(format!(
                    "{shown:?} at ({x}, {y}) is hidden from column {cx} by {:?}",
                    cell.symbol()
                ));
                break;
            }
            cx += u16::try_from(Span::raw(g).width()).unwrap_or(1);
        }
    }
    (out, cuts)
}

/// The buffer's rows as text, a row a line.
fn text_of(buf: &Buffer) -> String {
    let area = buf.area;
    (area.top()..area.bottom())
        .map(|y| {
            (area.left()..area.right())
                .filter_map(|x| buf.cell((x, y)).map(|c| c.symbol().to_string()))
                .collect::<String>()
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The app, where it is, and every problem seen so far.
struct Walk {
    app: App,
    place: String,
    problems: Vec<String>,
    screens: usize,
    cuts: usize,
    /// Words a Korean screen may show besides the interface's kept names: the functions
    /// of the expression language, the lessons' own names, and the ASCII words of the
    /// lessons' Korean texts (which `gimbal check --require-lang ko` holds to its rules).
    kept: BTreeSet<String>,
}

/// The words of [`Walk::kept`] for `courses`.
fn kept_words(courses: &[Course]) -> BTreeSet<String> {
    let mut kept: BTreeSet<String> = all_names().map(str::to_string).collect();
    for c in courses {
        kept.extend(lesson_names(&c.lesson));
        for (_, text) in student_texts(&c.lesson) {
            for t in text.all() {
                kept.extend(english_words(t));
            }
        }
    }
    // Greek letters as typed in ASCII answers and echoes.
    kept.extend(["theta", "phi", "alpha", "beta", "gamma", "delta", "omega"].map(String::from));
    kept
}

impl Walk {
    fn new(courses: Vec<Course>, progress: &Path, config: Config) -> Self {
        let kept = kept_words(&courses);
        Walk {
            kept,
            app: common::app_with(courses, progress, config),
            place: String::new(),
            problems: Vec::new(),
            screens: 0,
            cuts: 0,
        }
    }

    fn keys(&mut self, script: &str) {
        common::keys(&mut self.app, script);
    }

    /// Draws the app at every size and notes every write cut silently.
    fn look(&mut self, what: &str) {
        for (w, h) in SIZES {
            let area = Rect::new(0, 0, w, h);
            let mut buf = Buffer::empty(area);
            let (_, marks) = audit(|| render(&self.app, area, &mut buf));
            assert!(
                marks.iter().any(|m| matches!(m, Mark::Text { .. })),
                "{}: nothing written at {w}x{h}",
                self.place
            );
            self.screens += 1;
            for p in half_covered(&buf) {
                self.problems
                    .push(format!("{} ({what}) at {w}x{h}: {p}", self.place));
            }
            // In Korean, no English word is left on any screen (formulas, code and key
            // names aside).
            if self.app.config.lang == "ko" {
                let shown = english_words(&text_of(&buf));
                // A kept word cut at a panel's edge (`translat…`) is that word.
                let cut_kept = |w: &str| self.kept.iter().any(|k| k.contains(w));
                for word in shown.iter().filter(|w| !cut_kept(w)) {
                    self.problems.push(format!(
                        "{} ({what}) at {w}x{h}: the English word {word:?} on a Korean screen",
                        self.place
                    ));
                }
            }
            let (found, cuts) = problems(&marks, &buf, self.app.config.glyphs);
            self.cuts += cuts;
            for p in found {
                self.problems
                    .push(format!("{} ({what}) at {w}x{h}: {p}", self.place));
            }
        }
    }

    fn scroll(&mut self, key: &str, what: &str, at: impl Fn(&App) -> usize) {
        for _ in 0..MAX_SCROLL {
            let before = at(&self.app);
            self.keys(key);
            if at(&self.app) == before {
                return;
            }
            self.look(what);
        }
    }

    fn submit(&mut self, text: &str) {
        if self.focus() != Some(Focus::Answer) {
            self.keys("Enter");
        }
        self.keys(&format!("<C-u> {} Enter", quoted(text)));
    }

    fn focus(&self) -> Option<Focus> {
        self.app.lesson().map(|v| v.focus)
    }
}

/// Wide characters (Hangul: two cells) whose right half something else was drawn over: a
/// terminal shows one or the other, never both (a window's border lost on a Korean row).
fn half_covered(buf: &Buffer) -> Vec<String> {
    let a = buf.area;
    let mut out = Vec::new();
    for y in a.top()..a.bottom() {
        for x in a.left()..a.right().saturating_sub(1) {
            let here = buf[(x, y)].symbol();
            let next = buf[(x + 1, y)].symbol();
            if ratatui::text::Span::raw(here).width() > 1 && !next.trim().is_empty() {
                out.push(format!(
                    "'{next}' drawn over the right half of '{here}' at ({x}, {y})"
                ));
            }
        }
    }
    out
}

fn quoted(text: &str) -> String {
    format!("\"{}\"", text.replace('\\', "\\\\").replace('"', "\\\""))
}

fn answer(app: &App) -> Option<&gimbal::tui::answer::Answer> {
    app.lesson()?.answer.as_ref()
}

/// Walks one step: everything it shows, and its exercise up to the solution.
fn walk_step(walk: &mut Walk, course: &Course, step: usize) {
    let lesson = &course.lesson;
    let s = &lesson.steps[step];
    let open = format!("<open {}/{}>", lesson.id, s.id);
    walk.place = format!("{}/{}", lesson.id, s.id);
    walk.keys(&open);
    walk.look("the step");
    if s.show.iter().any(|v| v.symbolic.is_some()) {
        walk.keys("s");
        walk.look("the symbolic form");
        walk.keys("s");
    }
    walk.scroll("}", "the prose scrolled", |a| {
        a.lesson().map_or(0, |v| v.prose_scroll)
    });
    walk.scroll("]", "the values scrolled", |a| {
        a.lesson().map_or(0, |v| v.values_scroll)
    });
    walk.keys("?");
    walk.look("the help");
    walk.keys("Esc : \"[1, 0, 0]\" Enter \"nope(\" Enter");
    walk.look("the scratchpad");
    walk.keys("Esc");
    for _ in 0..4 {
        if walk.focus() == Some(Focus::Answer) {
            break;
        }
        walk.keys("Tab");
        walk.look("a panel focused");
    }
    if s.explorer.is_some() {
        walk.keys(&open);
        for _ in 0..4 {
            if walk.focus() == Some(Focus::Explorer) {
                break;
            }
            walk.keys("Tab");
        }
        walk.keys("Space <tick 20>");
        walk.look("the explorer playing");
        for _ in 0..3 {
            walk.keys("m");
            walk.look("the explorer's next method");
        }
        walk.keys("f Space End");
        walk.look("the explorer at its last key");
    }
    let Some(ex) = &s.exercise else { return };
    walk.keys(&open);
    walk.keys("Enter");
    walk.look("the answer box");
    if answer(&walk.app).is_some_and(|a| a.use_grid) {
        walk.keys("\"1\" Tab \"x\" Tab");
        walk.look("the grid typed in");
        walk.keys("<C-g>");
        walk.look("the grid on one line");
    }
    for _ in &ex.hints {
        walk.keys("<C-t>");
        walk.look("a hint");
    }
    walk.keys("Esc <C-u> \"sqrt(θ·\" ");
    walk.look("an answer being typed");
    let tests = common::scripted(&lesson.id, &ex.id);
    for t in &tests {
        walk.submit(&t.input);
        walk.look(&format!("the verdict on {:?}", t.input));
    }
    let wrong: Vec<&str> = tests
        .iter()
        .filter(|t| t.expect == Expect::Incorrect)
        .map(|t| t.input.as_str())
        .collect();
    for w in wrong.iter().cycle().take(10) {
        if walk.focus() != Some(Focus::Answer) {
            walk.keys("Enter");
        }
        walk.keys("<C-s>");
        if answer(&walk.app).is_some_and(|a| a.solution_shown) {
            break;
        }
        walk.submit(w);
    }
    walk.look("the solution");
}

fn walk_lesson(courses: Vec<Course>, course: &Course, progress: &Path, config: Config) -> Walk {
    let mut walk = Walk::new(courses, progress, config);
    for step in 0..course.lesson.steps.len() {
        walk_step(&mut walk, course, step);
    }
    walk.keys("Esc Esc");
    walk.place = format!("the map after {}", course.lesson.id);
    walk.look("the map");
    walk.keys("l");
    walk.look("the map's steps");
    walk
}

/// Unicode with colours, as most terminals show it.
#[test]
fn no_text_of_any_screen_is_cut_without_an_ellipsis() {
    walk_everything(common::config());
}

/// ASCII mode without colours (`--ascii`, `NO_COLOR`): the cuts end in `...`.
#[test]
fn no_text_is_cut_silently_in_ascii_without_colours() {
    walk_everything(Config {
        glyphs: Glyphs::Ascii,
        wireframe: Mode::Ascii,
        colors: false,
        ..common::config()
    });
}

/// In Korean: lessons' texts are Hangul, two cells a character.
#[test]
fn no_korean_screen_is_cut_silently_or_drawn_over_half_a_character() {
    walk_everything(Config {
        lang: "ko".into(),
        ..common::config()
    });
}

fn walk_everything(config: Config) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    assert!(courses.len() >= 18, "only {} lessons", courses.len());
    let mut walk = Walk::new(
        courses.clone(),
        &dir.path().join("map.toml"),
        config.clone(),
    );
    walk.place = "the map".into();
    walk.look("the map");
    walk.keys("?");
    walk.look("the map's help");
    walk.keys("Esc l");
    walk.look("the map's steps");
    walk.keys("h r");
    walk.look("the reset question");
    walk.keys("n x");
    walk.place = "the free explorer".into();
    walk.look("the free explorer");
    walk.keys("Right Tab Space <tick 30>");
    walk.look("the free explorer playing");
    walk.keys("Tab Enter \"quat_euler(0, 0, 90deg)\" ");
    walk.look("a key being typed");
    walk.keys("Enter");
    walk.look("a typed key");
    walk.keys("Enter \"nope(1\" Enter");
    walk.look("a key typed wrong");
    let lessons: Vec<Walk> = std::thread::scope(|scope| {
        let walks: Vec<_> = courses
            .iter()
            .map(|c| {
                let progress = dir.path().join(format!("{}.toml", c.lesson.id));
                let all = courses.clone();
                let config = config.clone();
                scope.spawn(move || walk_lesson(all, c, &progress, config))
            })
            .collect();
        walks
            .into_iter()
            .map(|w| w.join().expect("a lesson's walk ends"))
            .collect()
    });
    for w in lessons {
        walk.screens += w.screens;
        walk.cuts += w.cuts;
        walk.problems.extend(w.problems);
    }
    let steps: usize = courses.iter().map(|c| c.lesson.steps.len()).sum();
    assert!(
        walk.screens > steps * 4 * SIZES.len(),
        "{} screens for {steps} steps",
        walk.screens
    );
    // The walk must see cuts (the small sizes do cut), or it shows nothing about them.
    assert!(
        walk.cuts > 0,
        "no write was cut in {} screens",
        walk.screens
    );
    walk.problems.sort();
    walk.problems.dedup();
    assert!(
        walk.problems.is_empty(),
        "{} texts cut without …:\n{}",
        walk.problems.len(),
        walk.problems.join("\n")
    );
}
