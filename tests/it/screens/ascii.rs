//! ASCII mode (`--ascii`, or a locale that is not UTF-8) over every shipped lesson and the
//! interface: every text of every lesson, and every character in the program's string
//! literals (the interface's and the messages of every layer), has an ASCII spelling; and
//! every screen of every step — the step, its symbolic form, the prose and values scrolled,
//! the help, the scratchpad, the explorer, the answer box, each hint, the feedback to each
//! scripted answer, the solution — holds nothing but ASCII at 80x24 and 120x40, with no
//! character written as a code point for want of a spelling. (A character without a
//! spelling is written `<U+XXXX>`, never `?`: so every `?` on these screens is one the text
//! itself has.)

use crate::common;

use std::path::Path;

use gimbal::lesson::course::{Course, load};
use gimbal::lesson::load::{embedded, parse_all};
use gimbal::lesson::schema::{Expect, Lesson};
use gimbal::session::caps::Caps;
use gimbal::tui::app::{App, Config};
use gimbal::tui::ascii::spell;
use gimbal::tui::assemble;
use gimbal::tui::formula::Glyphs;
use gimbal::tui::lesson::Focus;

/// The sizes every screen is drawn at.
const SIZES: [(u16, u16); 2] = [(80, 24), (120, 40)];

/// The most times a scroll key is pressed, past any shipped step's text.
const MAX_SCROLL: usize = 60;

/// The shipped lessons, checked to be all of `lessons/`.
fn shipped() -> Vec<Course> {
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("lessons");
    let files = std::fs::read_dir(dir)
        .expect("lessons/ is there")
        .filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.path().extension().is_some_and(|x| x == "toml"))
        })
        .count();
    assert!(files >= 18, "only {files} lesson files");
    assert_eq!(courses.len(), files, "every file in lessons/ is shipped");
    courses
}

/// ASCII mode as the tutor decides it with `--ascii` in a Korean UTF-8 locale (so the
/// walk also shows that ASCII mode takes the English texts), on the fixed clock.
fn ascii_config() -> Config {
    let caps = Caps::decide(true, None, Some("ko_KR.UTF-8"));
    let config = Config {
        clock: common::clock,
        ..assemble::config(&caps, 30)
    };
    assert_eq!(config.glyphs, Glyphs::Ascii);
    assert_eq!(config.lang, "en", "ASCII mode shows the English texts");
    config
}

/// Every English text of a lesson that the tutor can show, with where it is.
fn texts(l: &Lesson) -> Vec<(String, String)> {
    let mut out = vec![
        ("title".to_string(), l.title.en().to_string()),
        ("summary".to_string(), l.summary.en().to_string()),
    ];
    for p in &l.params {
        out.push((
            format!("param {}", p.name),
            p.label(gimbal::text::Lang::En).to_string(),
        ));
    }
    for s in &l.steps {
        let at = |what: &str| format!("step {}: {what}", s.id);
        out.push((at("title"), s.title.en().to_string()));
        out.push((at("text"), s.text.en().to_string()));
        for v in &s.show {
            out.push((at("show label"), v.label.en().to_string()));
            if let Some(sym) = &v.symbolic {
                out.push((at("show symbolic"), sym.clone()));
            }
        }
        for c in &s.claims {
            if let Some(b) = &c.because {
                out.push((at("claim because"), b.en().to_string()));
            }
        }
        let Some(ex) = &s.exercise else { continue };
        out.push((at("prompt"), ex.prompt.en().to_string()));
        for (i, h) in ex.hints.iter().enumerate() {
            out.push((at(&format!("hint {}", i + 1)), h.en().to_string()));
        }
        if let Some(sol) = &ex.solution {
            out.push((at("solution"), sol.en().to_string()));
        }
        for f in &ex.feedback {
            out.push((at("feedback"), f.message.en().to_string()));
        }
        for t in &ex.tests {
            out.push((at("test input"), t.input.clone()));
        }
    }
    out
}

#[test]
fn every_text_of_every_shipped_lesson_has_an_ascii_spelling() {
    let mut missing = Vec::new();
    let mut spelled = 0;
    // The lessons as their files have them: claims and scripted tests included.
    assert_eq!(shipped().len(), parse_all(embedded()).0.len());
    for l in parse_all(embedded()).0 {
        for (at, text) in texts(&l.lesson) {
            let s = spell(&text);
            assert!(s.text.is_ascii(), "{}: {at}: {:?}", l.lesson.id, s.text);
            if !s.unknown.is_empty() {
                missing.push(format!("{} {at}: {:?} in {text:?}", l.lesson.id, s.unknown));
            }
            spelled += usize::from(!text.is_ascii());
        }
    }
    assert!(
        spelled > 100,
        "only {spelled} texts needed spelling: the walk saw too little"
    );
    assert!(
        missing.is_empty(),
        "characters without an ASCII spelling:\n{}",
        missing.join("\n")
    );
}

/// The app in ASCII mode, and every screen problem seen so far.
struct Walk {
    app: App,
    place: String,
    problems: Vec<String>,
    screens: usize,
}

impl Walk {
    /// The app over `courses` in ASCII mode with its progress in `progress`.
    fn new(courses: Vec<Course>, progress: &Path) -> Self {
        Walk {
            app: common::app_with(courses, progress, ascii_config()),
            place: String::new(),
            problems: Vec::new(),
            screens: 0,
        }
    }

    fn keys(&mut self, script: &str) {
        common::keys(&mut self.app, script);
    }

    /// Draws the app at every size and notes any cell that is not ASCII or any character
    /// written as a code point.
    fn look(&mut self, what: &str) {
        for (w, h) in SIZES {
            let screen = common::screen(&self.app, w, h);
            self.screens += 1;
            for (row, line) in screen.lines().enumerate() {
                if !line.is_ascii() || line.contains("<U+") {
                    self.problems.push(format!(
                        "{} ({what}) at {w}x{h}, row {row}: {line}",
                        self.place
                    ));
                }
            }
        }
    }

    /// Presses `key` until `at` stops changing, looking after each press.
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

    /// Types `text` as the answer and submits it (opening the answer box again when a
    /// right answer closed it).
    /// Types `text` (a test input: a template over the exercise's data) and submits it.
    fn submit(&mut self, text: &str) {
        if self.focus() != Some(Focus::Answer) {
            self.keys("Enter");
        }
        let text = match self.app.lesson() {
            Some(v) => v.data.render(text, gimbal::lesson::given::Written::Source),
            None => text.to_string(),
        };
        self.keys(&format!("<C-u> {} Enter", quoted(&text)));
    }

    fn focus(&self) -> Option<Focus> {
        self.app.lesson().map(|v| v.focus)
    }
}

/// A typed text in the key syntax's quotes.
fn quoted(text: &str) -> String {
    format!("\"{}\"", text.replace('\\', "\\\\").replace('"', "\\\""))
}

/// Walks one step: everything it shows, and its exercise from the first key to the
/// solution.
fn walk_step(walk: &mut Walk, course: &Course, step: usize) {
    let lesson = &course.lesson;
    let s = &lesson.steps[step];
    let open = format!("<open {}/{}>", lesson.id, s.id);
    walk.place = format!("{}/{}", lesson.id, s.id);
    walk.keys(&open);
    assert_eq!(walk.app.lesson().map(|v| v.step), Some(step), "{open}");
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
    walk.keys(
        "Esc : \"½ + √2·π\" Enter \"1/2 + sqrt(2)*pi\" Enter \"[1, 0, 0]\" Enter \"nope(\" Enter",
    );
    walk.look("the scratchpad");
    walk.keys("Esc");
    // Every panel Tab leads to (parameters, explorer, camera), up to the answer.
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
        assert_eq!(
            walk.focus(),
            Some(Focus::Explorer),
            "{open}: Tab leads to the explorer"
        );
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
    assert_eq!(walk.focus(), Some(Focus::Answer), "{open} Enter answers");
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
    walk.keys("F1");
    walk.look("the help while typing");
    walk.keys("Esc");
    walk.keys("<C-u> \"sqrt(θ·\" ");
    walk.look("an answer being typed, with Unicode in it");
    let tests = common::scripted(&lesson.id, &ex.id);
    for t in &tests {
        walk.submit(&t.input);
        walk.look(&format!("the verdict on {:?}", t.input));
    }
    // Wrong answers until the solution may be shown.
    let wrong: Vec<&str> = tests
        .iter()
        .filter(|t| t.expect == Expect::Incorrect)
        .map(|t| t.input.as_str())
        .collect();
    assert!(!wrong.is_empty(), "{open}: no scripted wrong answer");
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
    assert!(
        answer(&walk.app).is_some_and(|a| a.solution_shown),
        "{open}: the solution was never shown"
    );
    walk.look("the solution");
    walk.scroll("}", "the solution scrolled", |a| {
        a.lesson().map_or(0, |v| v.prose_scroll)
    });
}

fn answer(app: &App) -> Option<&gimbal::tui::answer::Answer> {
    app.lesson()?.answer.as_ref()
}

/// Walks every step of `course` in an app over `courses` with its progress in `progress`.
fn walk_lesson(courses: Vec<Course>, course: &Course, progress: &Path) -> Walk {
    let mut walk = Walk::new(courses, progress);
    for step in 0..course.lesson.steps.len() {
        walk_step(&mut walk, course, step);
    }
    let last = course.lesson.steps.last().map_or("", |s| s.id.as_str());
    walk.keys(&format!("<open {}/{last}> n", course.lesson.id));
    walk.look("past the last step");
    walk
}

#[test]
fn every_screen_of_every_shipped_lesson_is_plain_ascii() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let courses = shipped();
    let mut walk = Walk::new(courses.clone(), &dir.path().join("map.toml"));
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
    walk.keys("?");
    walk.look("the free explorer's help");
    walk.keys("Esc");
    walk.keys("Right Tab Space <tick 30>");
    walk.look("the free explorer playing");
    walk.keys("Tab Enter \"quat_euler(0, 0, 90deg)\" ");
    walk.look("a key being typed");
    walk.keys("Enter");
    walk.look("a typed key");
    // Each lesson in an app of its own, on a thread of its own.
    let lessons: Vec<Walk> = std::thread::scope(|scope| {
        let walks: Vec<_> = courses
            .iter()
            .map(|c| {
                let progress = dir.path().join(format!("{}.toml", c.lesson.id));
                let all = courses.clone();
                scope.spawn(move || walk_lesson(all, c, &progress))
            })
            .collect();
        walks
            .into_iter()
            .map(|w| w.join().expect("a lesson's walk ends"))
            .collect()
    });
    for w in lessons {
        walk.screens += w.screens;
        walk.problems.extend(w.problems);
    }
    let steps: usize = courses.iter().map(|c| c.lesson.steps.len()).sum();
    assert!(
        walk.screens > steps * 4 * SIZES.len(),
        "{} screens for {steps} steps",
        walk.screens
    );
    assert!(
        walk.problems.is_empty(),
        "{} rows not in plain ASCII:\n{}",
        walk.problems.len(),
        walk.problems.join("\n")
    );
}

/// The non-ASCII characters in a Rust file's code (string and character literals), outside
/// comments and the `#[cfg(test)]` module.
fn literal_characters(src: &str) -> Vec<char> {
    let code = src.split("#[cfg(test)]").next().unwrap_or("");
    let mut out = Vec::new();
    let mut in_string = false;
    for line in code.lines() {
        if !in_string && line.trim_start().starts_with("//") {
            continue;
        }
        let mut chars = line.chars().peekable();
        while let Some(c) = chars.next() {
            match c {
                '\\' if in_string => {
                    chars.next();
                }
                '"' => in_string = !in_string,
                '/' if !in_string && chars.peek() == Some(&'/') => break,
                _ if !c.is_ascii() => out.push(c),
                _ => {}
            }
        }
    }
    out
}

/// Hangul syllables, jamo and compatibility jamo.
fn is_hangul(c: char) -> bool {
    matches!(c, '\u{AC00}'..='\u{D7A3}' | '\u{1100}'..='\u{11FF}' | '\u{3130}'..='\u{318F}')
}

/// The Rust files under `dir`, recursively.
fn rust_files(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir)
        .expect("a source directory")
        .flatten()
    {
        let p = e.path();
        if p.is_dir() {
            out.extend(rust_files(&p));
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
    out
}

#[test]
fn every_character_in_the_programs_strings_has_an_ascii_spelling() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut missing = Vec::new();
    let mut seen = 0;
    for file in rust_files(&root.join("src")) {
        let src = std::fs::read_to_string(&file).expect("a readable source file");
        // Korean texts (the catalogues' `ko`, Korean test inputs) are never drawn in ASCII:
        // ASCII mode is English (held by `caps` and by the walk above, which finds no
        // Hangul on an ASCII screen), so Hangul needs no ASCII spelling.
        for c in literal_characters(&src)
            .into_iter()
            .filter(|c| !is_hangul(*c))
        {
            seen += 1;
            if !spell(&c.to_string()).unknown.is_empty() {
                missing.push(format!("{}: {c:?}", file.display()));
            }
        }
    }
    assert!(seen > 50, "only {seen} non-ASCII characters in the code");
    assert!(
        missing.is_empty(),
        "characters without an ASCII spelling:\n{}",
        missing.join("\n")
    );
}
