//! `gimbal test`: every exercise's scripted tests through the same checker the tutor uses,
//! with the params at their starting values.

use crate::check::{Status, Verdict};

use super::context::{Defs, default_values, param_env};
use super::exercise::prepare;
use super::load::Loaded;
use super::schema::Expect;

/// The result of one scripted test.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub path: String,
    pub lesson: String,
    pub step: String,
    pub exercise: String,
    pub input: String,
    /// What the test expects: "correct", "incorrect" or "invalid" (and a diagnosis / text).
    pub expected: String,
    /// What it got: the verdict's status, or "error" when the exercise itself failed.
    pub got: String,
    pub passed: bool,
    /// The verdict's message, or why the test failed.
    pub message: String,
    /// The verdict, when judging worked (the validator reads which rule matched).
    pub verdict: Option<Verdict>,
}

fn status_of(e: Expect) -> Status {
    match e {
        Expect::Correct => Status::Correct,
        Expect::Incorrect => Status::Incorrect,
        Expect::Invalid => Status::Invalid,
    }
}

/// Run every test of every exercise in one lesson.
pub fn run(loaded: &Loaded) -> Vec<Outcome> {
    let lesson = &loaded.lesson;
    let env = param_env(&lesson.params, &default_values(lesson));
    let defs = Defs::new(&lesson.defs);
    let mut out = Vec::new();
    for step in &lesson.steps {
        let Some(ex) = &step.exercise else { continue };
        let prepared = match &defs {
            Ok(d) => prepare(lesson, d, ex, &env, "en").map_err(|e| e.to_string()),
            Err((name, msg)) => Err(format!("def '{name}': {msg}")),
        };
        for t in &ex.tests {
            let mut expected = status_of(t.expect).name().to_string();
            if let Some(d) = &t.diagnosis {
                expected.push_str(&format!(" ({d})"));
            }
            let mut o = Outcome {
                path: loaded.source.path.clone(),
                lesson: lesson.id.clone(),
                step: step.id.clone(),
                exercise: ex.id.clone(),
                input: t.input.clone(),
                expected,
                got: "error".into(),
                passed: false,
                message: String::new(),
                verdict: None,
            };
            match prepared.as_ref().map(|p| p.judge(&t.input)) {
                Err(e) => o.message = e.clone(),
                Ok(Err(e)) => o.message = e.to_string(),
                Ok(Ok(v)) => {
                    o.got = v.status.name().to_string();
                    if let Some(d) = v.diagnosis {
                        o.got.push_str(&format!(" ({})", d.code()));
                    }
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
                        && !v.message.contains(m.as_str())
                    {
                        problems.push(format!("expected the message to contain {m:?}"));
                    }
                    o.passed = problems.is_empty();
                    o.message = if o.passed {
                        v.message.clone()
                    } else {
                        format!("{} (message: {})", problems.join("; "), v.message)
                    };
                    o.verdict = Some(v);
                }
            }
            out.push(o);
        }
    }
    out
}
