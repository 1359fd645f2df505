//! Exercises and their scripted tests.

use super::*;
use crate::check::{Diagnosis, Status};
use crate::lesson::runner;
use crate::lesson::schema::Exercise;

impl Checker<'_> {
    pub(super) fn exercise(&mut self, sid: &str, ex: &Exercise) {
        let what = format!("step '{sid}' exercise '{}'", ex.id);
        self.text(&ex.prompt, &format!("{what} prompt"));
        for (i, h) in ex.hints.iter().enumerate() {
            self.text(h, &format!("{what} hint {}", i + 1));
        }
        if let Some(s) = &ex.solution {
            self.text(s, &format!("{what} solution"));
        }
        for v in &ex.variables {
            let l = self.lesson;
            if !l.params.iter().any(|p| &p.name == v) && !l.vars.contains_key(v) {
                self.text_error(
                    &format!("\"{v}\""),
                    format!("{what}: variable '{v}' is not a param or var of this lesson"),
                );
            }
        }
        if ex.kind == crate::lesson::schema::Kind::Formula && ex.variables.is_empty() {
            self.formula_error(
                &ex.answer,
                &what,
                "a formula answer needs `variables` to sample".into(),
            );
        }
        let vars_allowed = !ex.variables.is_empty();
        if !self.known_names(&ex.answer, &format!("{what} answer"), vars_allowed) {
            return;
        }
        for (i, r) in ex.feedback.iter().enumerate() {
            self.known_names(
                &r.when,
                &format!("{what} feedback rule {}", i + 1),
                vars_allowed,
            );
            self.text(
                &r.message,
                &format!("{what} feedback rule {} message", i + 1),
            );
        }
        if !vars_allowed && !self.live(&ex.answer, &format!("{what} answer"), &[]) {
            self.broken.insert(ex.id.clone());
        }
        let has = |s: crate::lesson::schema::Expect| ex.tests.iter().any(|t| t.expect == s);
        if !has(crate::lesson::schema::Expect::Correct)
            || !has(crate::lesson::schema::Expect::Incorrect)
        {
            self.formula_error(
                &ex.answer,
                &what,
                "needs at least one test expecting correct and one expecting incorrect".into(),
            );
        }
        for t in &ex.tests {
            if let Some(d) = &t.diagnosis
                && Diagnosis::from_code(d).is_none()
            {
                self.text_error(
                    &format!("\"{d}\""),
                    format!("{what}: unknown diagnosis code '{d}'"),
                );
            }
        }
    }

    /// Run the scripted tests: each must pass, and every feedback rule must be triggered.
    pub(super) fn tests(&mut self) {
        let outcomes = runner::run(self.loaded);
        for o in outcomes.iter().filter(|o| !o.passed) {
            if o.verdict.is_none() {
                // The exercise itself cannot judge: say so once.
                if self.broken.insert(o.exercise.clone()) && self.report_tests {
                    self.text_error(
                        &format!("{:?}", o.input),
                        format!(
                            "step '{}' exercise '{}': cannot judge answers: {}",
                            o.step, o.exercise, o.message
                        ),
                    );
                }
                continue;
            }
            if !self.report_tests {
                continue;
            }
            let message = format!(
                "step '{}' exercise '{}': test `{}`: {}",
                o.step, o.exercise, o.input, o.message
            );
            if o.line == 0 {
                self.text_error(&format!("{:?}", o.input), message);
            } else {
                self.out.push(Diagnostic {
                    path: o.path.clone(),
                    line: o.line,
                    col: o.col,
                    message,
                });
            }
        }
        for step in &self.lesson.steps {
            let Some(ex) = step
                .exercise
                .as_ref()
                .filter(|ex| !self.broken.contains(&ex.id))
            else {
                continue;
            };
            for (i, r) in ex.feedback.iter().enumerate() {
                let triggered = outcomes.iter().any(|o| {
                    o.exercise == ex.id
                        && o.verdict
                            .as_ref()
                            .is_some_and(|v| v.rule == Some(i) && v.status == Status::Incorrect)
                });
                if !triggered {
                    self.formula_error(
                        &r.when,
                        &format!(
                            "step '{}' exercise '{}' feedback rule {}",
                            step.id,
                            ex.id,
                            i + 1
                        ),
                        "no test triggers this rule; add a test whose input makes this mistake"
                            .into(),
                    );
                }
            }
        }
    }
}
