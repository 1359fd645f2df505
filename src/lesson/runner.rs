//! `gimbal test`: every exercise's scripted tests through the same checker the tutor uses,
//! with the params at their starting values.

use std::time::{Duration, Instant};

use crate::check::{Status, Verdict};
use crate::text::Lang;

use super::context::{Defs, default_values, param_env};
use super::diagnostic::line_col;
use super::exercise::{SCRIPT_STUDENT, Student, instance, prepare};
use super::given::Written;
use super::load::Loaded;
use super::locate::{Document, Key};
use super::schema::{Expect, TestCase};

/// How many variants `gimbal test` runs an exercise with its own data in.
pub const VARIANTS_TESTED: u32 = 4;

/// The result of one scripted test.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub path: String,
    /// The line and column of the test's `input` in the file (0 when unknown).
    pub line: usize,
    pub col: usize,
    pub lesson: String,
    pub step: String,
    pub exercise: String,
    /// The test's place in its exercise's `tests` (from 0).
    pub index: usize,
    /// The variant of the exercise's data it ran with (`None` for an exercise without
    /// data, which runs once).
    pub variant: Option<u32>,
    /// The input as judged (templates filled with the variant's data).
    pub input: String,
    /// What the test expects: "correct", "incorrect" or "invalid", with the diagnosis and
    /// the text of the message when the test names them.
    pub expected: String,
    /// What it got, in the same terms (the verdict's diagnosis and message when the test
    /// names them), or "error" when the exercise itself failed.
    pub got: String,
    pub passed: bool,
    /// The verdict's message, or why the test failed.
    pub message: String,
    /// The verdict, when judging worked (the validator reads which rule matched).
    pub verdict: Option<Verdict>,
    /// How long judging took.
    pub time: Duration,
}

impl Outcome {
    /// The test's name, the same in every run whatever the data drawn or the lines:
    /// `lesson/step/exercise test 2` (`… test 2 variant 1` for an exercise with data).
    pub fn name(&self) -> String {
        let mut s = format!(
            "{}/{}/{} test {}",
            self.lesson,
            self.step,
            self.exercise,
            self.index + 1
        );
        if let Some(v) = self.variant {
            s.push_str(&format!(" variant {v}"));
        }
        s
    }

    /// The input with its variant, for a line a person reads: `rot_z(60deg) (variant 1)`.
    pub fn shown_input(&self) -> String {
        match self.variant {
            Some(v) => format!("{} (variant {v})", self.input),
            None => self.input.clone(),
        }
    }

    /// `"pass"`, `"fail"`, or `"error"` when the exercise could not judge at all.
    pub fn status(&self) -> &'static str {
        match (self.passed, &self.verdict) {
            (true, _) => "pass",
            (false, Some(_)) => "fail",
            (false, None) => "error",
        }
    }
}

/// What a test expects, in the words of [`Outcome::expected`].
fn expectation(t: &TestCase) -> String {
    let mut s = status_of(t.expect).name().to_string();
    if let Some(d) = &t.diagnosis {
        s.push_str(&format!(" (diagnosis {d})"));
    }
    if let Some(m) = &t.message {
        s.push_str(&format!(", a message containing {m:?}"));
    }
    s
}

/// What a verdict got, in the terms of the test's expectation.
fn described(t: &TestCase, v: &Verdict) -> String {
    let mut s = v.status.name().to_string();
    match (v.diagnosis, &t.diagnosis) {
        (Some(d), _) => s.push_str(&format!(" (diagnosis {})", d.code())),
        (None, Some(_)) => s.push_str(" (no diagnosis)"),
        (None, None) => {}
    }
    if t.message.is_some() {
        s.push_str(&format!(", the message {:?}", v.message.en()));
    }
    s
}

fn status_of(e: Expect) -> Status {
    match e {
        Expect::Correct => Status::Correct,
        Expect::Incorrect => Status::Incorrect,
        Expect::Invalid => Status::Invalid,
    }
}

/// Run every test of every exercise in one lesson; each outcome's message is in `lang`
/// (a test's expected `message` may be found in any language).
pub fn run(loaded: &Loaded, lang: Lang) -> Vec<Outcome> {
    let lesson = &loaded.lesson;
    let text = &loaded.source.text;
    let doc = Document::parse(text);
    let env = param_env(&lesson.params, &default_values(lesson));
    let defs = Defs::new(&lesson.defs);
    let mut out = Vec::new();
    for (si, step) in lesson.steps.iter().enumerate() {
        let Some(ex) = &step.exercise else { continue };
        // An exercise with its own data is tested in several variants: its tests are
        // templates over the data, so each must hold in every one.
        let variants = if ex.given.is_empty() {
            1
        } else {
            VARIANTS_TESTED
        };
        for variant in 0..variants {
            let data = match &defs {
                Ok(d) => instance(
                    lesson,
                    d,
                    ex,
                    &env,
                    Student {
                        id: SCRIPT_STUDENT,
                        secret: b"",
                    },
                    variant,
                )
                .map_err(|e| e.to_string()),
                Err((name, msg)) => Err(format!("def '{name}': {msg}")),
            };
            let prepared = match (&defs, &data) {
                (Ok(d), Ok(data)) => {
                    let data = data.with_params(&lesson.params, &default_values(lesson));
                    prepare(lesson, step, d, ex, &env, &data).map_err(|e| e.to_string())
                }
                (Err((name, msg)), _) => Err(format!("def '{name}': {msg}")),
                (_, Err(e)) => Err(e.clone()),
            };
            let data = data
                .unwrap_or_default()
                .with_params(&lesson.params, &default_values(lesson));
            for (ti, t) in ex.tests.iter().enumerate() {
                let t = &TestCase {
                    input: data.render(&t.input, Written::Source),
                    message: t.message.as_ref().map(|m| data.render(m, Written::Shown)),
                    ..t.clone()
                };
                let at = [
                    Key::Name("steps"),
                    Key::Index(si),
                    Key::Name("exercise"),
                    Key::Name("tests"),
                    Key::Index(ti),
                    Key::Name("input"),
                ];
                let (line, col) = doc
                    .as_ref()
                    .and_then(|d| d.span(&at))
                    .map_or((0, 0), |r| line_col(text, r.start));
                let mut o = Outcome {
                    path: loaded.source.path.clone(),
                    line,
                    col,
                    lesson: lesson.id.clone(),
                    step: step.id.clone(),
                    exercise: ex.id.clone(),
                    index: ti,
                    variant: (variants > 1).then_some(variant),
                    input: t.input.clone(),
                    expected: expectation(t),
                    got: "error".into(),
                    passed: false,
                    message: String::new(),
                    verdict: None,
                    time: Duration::ZERO,
                };
                let start = Instant::now();
                let judged = prepared.as_ref().map(|p| p.judge(&t.input));
                o.time = start.elapsed();
                match judged {
                    Err(e) => o.message = e.clone(),
                    Ok(Err(e)) => o.message = e.to_string(),
                    Ok(Ok(v)) => {
                        o.got = described(t, &v);
                        let mut problems = Vec::new();
                        if v.status != status_of(t.expect) {
                            problems.push(format!(
                                "expected {}, got {}",
                                status_of(t.expect).name(),
                                v.status.name()
                            ));
                        }
                        if let Some(d) = &t.diagnosis {
                            let got = v.diagnosis.map(|d| d.code());
                            if got != Some(d.as_str()) {
                                problems.push(format!(
                                    "expected diagnosis {d}, got {}",
                                    got.unwrap_or("none")
                                ));
                            }
                        }
                        if let Some(m) = &t.message
                            && !Lang::ALL
                                .iter()
                                .any(|l| v.message.get(*l).contains(m.as_str()))
                        {
                            problems.push(format!("expected the message to contain {m:?}"));
                        }
                        o.passed = problems.is_empty();
                        o.message = if o.passed {
                            v.message.get(lang).to_string()
                        } else {
                            format!("{} (message: {})", problems.join("; "), v.message.get(lang))
                        };
                        o.verdict = Some(v);
                    }
                }
                out.push(o);
            }
        }
    }
    out
}
