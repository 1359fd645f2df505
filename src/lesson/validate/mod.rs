//! `gimbal check`: everything that can be wrong with a lesson, found before a student
//! sees it — schema, names, every expression, every claim at random samples, every
//! exercise and its tests.

use std::collections::BTreeSet;

use crate::expr::parse;

mod answers;
mod claims;
mod exercises;
mod explorer;
mod hints;
mod introduces;
mod languages;
mod literals;
mod live;
mod names;
mod numbers;
mod prose;
mod readable;

use super::context::Defs;
use super::diagnostic::Diagnostic;
use super::formula::Formula;
use super::load::Loaded;
use super::locate::{Document, Key};
use super::text::{Text, formula_spans};
use crate::lesson::schema::Lesson;
use prose::Templates;

pub use languages::{lesson_names, require_language, student_texts};

/// Valid samples every claim must hold at.
pub const CLAIM_SAMPLES: usize = 32;
/// Samples tried to find them (samples where a side is undefined are skipped).
const CLAIM_ATTEMPTS: usize = 128;
/// Random parameter samples every shown expression is evaluated at, besides the extremes.
const EXPRESSION_SAMPLES: usize = 16;
const SEED: u64 = 0x636c_6169_6d73;

/// Values of s at which every explorer method is sampled, per param sample.
const EXPLORER_SAMPLES: usize = 33;

/// Check every lesson, and the set as a whole (unique ids and orders, prerequisites).
/// A prerequisite may name one of `lessons` or one of `also_known` (lessons not checked
/// now, such as the shipped ones or the other files of the directory a file is in).
pub fn check_all(lessons: &[Loaded], also_known: &[String]) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for l in lessons {
        out.extend(check_lesson(l));
    }
    out.extend(check_set(lessons, also_known));
    out
}

/// What is wrong with the lessons as a set: ids and orders used twice, prerequisites that
/// are not lessons here (nor `also_known`).
pub fn check_set(lessons: &[Loaded], also_known: &[String]) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let mut ids: std::collections::BTreeMap<&str, &str> = Default::default();
    let mut orders: std::collections::BTreeMap<u32, (&str, &str)> = Default::default();
    for l in lessons {
        let lesson = &l.lesson;
        let path = l.source.path.as_str();
        let place = |other: &str| {
            if other == path {
                "in this file".to_string()
            } else {
                format!("by {other}")
            }
        };
        if let Some(other) = ids.insert(lesson.id.as_str(), path) {
            out.push(at_path(
                l,
                &[Key::Name("id")],
                format!(
                    "lesson id '{}' is used {} too; every lesson needs its own id",
                    lesson.id,
                    place(other)
                ),
            ));
        }
        if let Some((other, id)) = orders.insert(lesson.order, (path, lesson.id.as_str())) {
            out.push(at_path(
                l,
                &[Key::Name("order")],
                format!(
                    "order {} is used by lesson '{id}' ({other}) too; the map needs one order per lesson",
                    lesson.order
                ),
            ));
        }
        for p in &lesson.prerequisites {
            if !lessons.iter().any(|o| &o.lesson.id == p) && !also_known.contains(p) {
                out.push(at_text(
                    l,
                    &format!("\"{p}\""),
                    format!("prerequisite '{p}' is not a lesson here"),
                ));
            }
        }
    }
    out.extend(introduces::check(lessons));
    out
}

/// An id of a lesson, exercise or feedback rule: lowercase letters, digits and '-'.
fn valid_id(id: &str) -> bool {
    !id.is_empty()
        && id
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
}

/// A diagnostic at the value at `path` of lesson `l`'s file (or the file itself).
fn at_path(l: &Loaded, path: &[Key<'_>], message: String) -> Diagnostic {
    match super::locate::span(&l.source.text, path) {
        Some(r) => Diagnostic::at(&l.source.path, &l.source.text, r.start, message),
        None => Diagnostic::file(&l.source.path, message),
    }
}

/// A diagnostic at the first occurrence of `needle` outside a comment (or the file itself).
fn at_text(l: &Loaded, needle: &str, message: String) -> Diagnostic {
    let text = &l.source.text;
    let in_comment = |i: usize| {
        let line_start = text[..i].rfind('\n').map_or(0, |n| n + 1);
        text[line_start..i].trim_start().starts_with('#')
    };
    match text
        .match_indices(needle)
        .map(|(i, _)| i)
        .find(|&i| !in_comment(i))
    {
        Some(i) => Diagnostic::at(&l.source.path, text, i, message),
        None => Diagnostic::file(&l.source.path, message),
    }
}

struct Checker<'a> {
    loaded: &'a Loaded,
    lesson: &'a Lesson,
    defs: Defs,
    out: Vec<Diagnostic>,
    /// False in the first pass (names and text only), true in the second.
    evaluate: bool,
    /// Exercises whose answer cannot be evaluated (their tests are not reported again).
    broken: BTreeSet<String>,
    /// Whether scripted tests that fail, or cannot be judged, are problems of the lesson
    /// (`gimbal check`), or left to the caller (`gimbal test` reports them as tests).
    report_tests: bool,
    /// While an exercise is checked: its given names, and data drawn for a few students,
    /// which its formulas are evaluated with.
    given: Vec<String>,
    data: Vec<crate::lesson::given::Instance>,
    /// The file with every span kept, for messages about values and keys.
    doc: Option<Document<'a>>,
    /// The index of the step being checked (for key paths into `doc`).
    step_index: usize,
}

/// Check one lesson.
pub fn check_lesson(loaded: &Loaded) -> Vec<Diagnostic> {
    check_lesson_with(loaded, true)
}

/// Check one lesson, all but the verdicts of its scripted tests (which `gimbal test`
/// reports as failed or erroneous tests, not again as problems of the lesson).
pub fn check_lesson_but_tests(loaded: &Loaded) -> Vec<Diagnostic> {
    check_lesson_with(loaded, false)
}

fn check_lesson_with(loaded: &Loaded, report_tests: bool) -> Vec<Diagnostic> {
    let lesson = &loaded.lesson;
    let defs = match Defs::new(&lesson.defs) {
        Ok(d) => d,
        Err((name, msg)) => {
            let f = lesson.defs.get(&name);
            let offset = f.map_or(0, |f| f.span.start);
            return vec![Diagnostic::at(
                &loaded.source.path,
                &loaded.source.text,
                offset,
                format!("def '{name}': {msg}"),
            )];
        }
    };
    // First pass: names, functions, text; then evaluation, so that one run reports every
    // problem of the lesson. A place the first pass found wrong is not reported again by
    // the second (a misspelt name is said once, not again as a formula that fails).
    let mut c = Checker {
        loaded,
        lesson,
        defs,
        out: Vec::new(),
        evaluate: false,
        broken: BTreeSet::new(),
        report_tests,
        given: Vec::new(),
        data: Vec::new(),
        doc: Document::parse(&loaded.source.text),
        step_index: 0,
    };
    c.walk();
    let first = c.out.len();
    c.evaluate = true;
    c.walk();
    c.tests();
    let mut seen: BTreeSet<(usize, usize)> =
        c.out[..first].iter().map(|d| (d.line, d.col)).collect();
    // What the first pass found, without where ("unknown function 'rotx' — …"): a formula
    // of the second that fails for that reason (it uses the def) says nothing new.
    let reasons: Vec<String> = c.out[..first]
        .iter()
        .filter_map(|d| d.message.rsplit_once(": ").map(|(_, r)| r.to_string()))
        .collect();
    let mut out = c.out;
    let second = out.split_off(first);
    out.extend(second.into_iter().filter(|d| {
        !reasons.iter().any(|r| d.message.ends_with(r.as_str()))
            && (d.line == 0 || seen.insert((d.line, d.col)))
    }));
    out
}

impl Checker<'_> {
    /// Every check over the lesson (evaluating only when `self.evaluate`).
    fn walk(&mut self) {
        let lesson = self.lesson;
        let c = self;
        c.metadata();
        c.names();
        if !c.evaluate {
            c.lesson_numbers();
        }
        for (name, f) in &lesson.defs {
            c.known_names(f, &format!("def '{name}'"), true);
        }
        let mut step_ids = BTreeSet::new();
        let mut exercise_ids = BTreeSet::new();
        for (si, step) in lesson.steps.iter().enumerate() {
            c.step_index = si;
            if !step_ids.insert(step.id.as_str()) {
                c.path_error(
                    &[Key::Name("steps"), Key::Index(si), Key::Name("id")],
                    &format!("\"{}\"", step.id),
                    format!("step id '{}' is used twice", step.id),
                );
            }
            if let Some(ex) = &step.exercise
                && !exercise_ids.insert(ex.id.as_str())
            {
                c.path_error(
                    &[
                        Key::Name("steps"),
                        Key::Index(si),
                        Key::Name("exercise"),
                        Key::Name("id"),
                    ],
                    &format!("\"{}\"", ex.id),
                    format!("exercise id '{}' is used twice", ex.id),
                );
            }
            c.step(step);
            c.readable(step);
        }
        if lesson.steps.is_empty() {
            c.text_error("steps", "a lesson needs at least one step".into());
        }
    }

    fn error_at(&mut self, offset: usize, message: String) {
        self.out.push(Diagnostic::at(
            &self.loaded.source.path,
            &self.loaded.source.text,
            offset,
            message,
        ));
    }

    fn text_error(&mut self, needle: &str, message: String) {
        self.out.push(at_text(self.loaded, needle, message));
    }

    /// A diagnostic at the value at `path` in the file (`params[1].min`); where the file
    /// has no such value, at the first occurrence of `needle`.
    fn path_error(&mut self, path: &[Key<'_>], needle: &str, message: String) {
        match self.doc.as_ref().and_then(|d| d.span(path)) {
            Some(r) => self.error_at(r.start, message),
            None => self.text_error(needle, message),
        }
    }

    /// A diagnostic at the key that ends `path` (`vars.t`, `defs.R`), else as [`Self::path_error`].
    fn key_error(&mut self, path: &[Key<'_>], needle: &str, message: String) {
        match self.doc.as_ref().and_then(|d| d.key_span(path)) {
            Some(r) => self.error_at(r.start, message),
            None => self.path_error(path, needle, message),
        }
    }

    /// The key path of `rest` inside the current step (`steps[i].rest…`).
    fn in_step<'k>(&self, rest: &[Key<'k>]) -> Vec<Key<'k>> {
        let mut out = vec![Key::Name("steps"), Key::Index(self.step_index)];
        out.extend_from_slice(rest);
        out
    }

    /// The key path of `rest` inside the current step's exercise.
    fn in_exercise<'k>(&self, rest: &[Key<'k>]) -> Vec<Key<'k>> {
        let mut out = self.in_step(&[Key::Name("exercise")]);
        out.extend_from_slice(rest);
        out
    }

    fn formula_error(&mut self, f: &Formula, what: &str, message: String) {
        self.error_at(f.span.start, format!("{what}: {message}"));
    }

    fn metadata(&mut self) {
        let l = self.lesson;
        for (j, name) in l.teaches.iter().enumerate() {
            self.function_name(
                name,
                "the lesson's teaches",
                &[Key::Name("teaches"), Key::Index(j)],
            );
        }
        if !valid_id(&l.id) {
            self.path_error(
                &[Key::Name("id")],
                "id",
                format!(
                    "lesson id '{}' must be lowercase letters, digits and '-'",
                    l.id
                ),
            );
        }
        let texts: Vec<(&str, &Text)> = vec![("title", &l.title), ("summary", &l.summary)];
        for (what, t) in texts {
            self.text(t, what, &[Key::Name(what)], Templates::Literal);
        }
        for (i, p) in l.params.iter().enumerate() {
            if let Some(label) = &p.label {
                self.text(
                    label,
                    &format!("param '{}' label", p.name),
                    &[Key::Name("params"), Key::Index(i), Key::Name("label")],
                    Templates::Literal,
                );
            }
        }
        if l.title.en().trim().is_empty() {
            self.path_error(&[Key::Name("title")], "title", "the title is empty".into());
        }
    }
}
