//! Exercises and their scripted tests.

use super::*;
use crate::check::forbid::{entry_names, forbidden_uses};
use crate::check::{Diagnosis, Status};
use crate::expr::functions::all_names;
use crate::expr::suggest::closest;
use crate::lesson::exercise::forbidden;
use crate::lesson::given::Instance;
use crate::lesson::runner;
use crate::lesson::schema::{Exercise, Step};
use crate::lesson::text::formula_spans;
use crate::text::Lang;

impl Checker<'_> {
    /// A name in `teaches`, `forbid` or `allow` must be a function of the language or an
    /// operation on operand types (`"quat * quat"`, `"mat * mat"`).
    pub(super) fn function_name(&mut self, name: &str, what: &str, path: &[Key<'_>]) {
        if entry_names(name).is_none() {
            let hint = closest(name, all_names())
                .map(|c| format!(" — did you mean {c}?"))
                .unwrap_or_default();
            self.path_error(
                path,
                &format!("\"{name}\""),
                format!("{what}: '{name}' is not a function of the expression language{hint} (an operation is written by its operand types, as \"quat * quat\" or \"mat * mat\")"),
            );
        }
    }

    /// The exercise's checks, with its data drawn by [`Self::exercise_data`].
    pub(super) fn exercise(&mut self, step: &Step, ex: &Exercise, data: Vec<Instance>) {
        self.given = ex.given.keys().cloned().collect();
        self.data = data;
        self.exercise_checks(step, ex);
        self.hints_stop_short(step, ex);
        self.given.clear();
        self.data.clear();
    }

    /// The exercise's given names and drawn data (the step's text may write formulas
    /// over them too: it is about that exercise).
    pub(super) fn exercise_data(&mut self, step: &Step, ex: &Exercise) -> Vec<Instance> {
        self.given = ex.given.keys().cloned().collect();
        let data = self.draw_data(step, ex);
        self.given.clear();
        data
    }

    /// The exercise's data for a few students and variants (checked to be drawable: a
    /// given that clashes with a lesson name, or constraints that cannot be met, are errors).
    fn draw_data(&mut self, step: &Step, ex: &Exercise) -> Vec<Instance> {
        if ex.given.is_empty() {
            return Vec::new();
        }
        let what = format!("step '{}' exercise '{}'", step.id, ex.id);
        let l = self.lesson;
        for name in ex.given.keys() {
            if l.params.iter().any(|p| &p.name == name)
                || l.vars.contains_key(name)
                || self.defs.contains(name)
            {
                let path = self.in_exercise(&[Key::Name("given"), Key::Name(name)]);
                self.key_error(
                    &path,
                    name,
                    format!("{what}: given '{name}' is also a param, var or def of the lesson"),
                );
            }
        }
        for c in &ex.constraints {
            self.known_names(c, &format!("{what} where"), false);
        }
        let env = crate::lesson::context::param_env(
            &l.params,
            &crate::lesson::context::default_values(l),
        );
        let mut out = Vec::new();
        for (i, student) in ["check-a", "check-b", "check-c", "check-d", "check-e"]
            .iter()
            .enumerate()
        {
            let whom = crate::lesson::exercise::Student {
                id: student,
                secret: b"",
            };
            match crate::lesson::exercise::instance(l, &self.defs, ex, &env, whom, i as u32) {
                Ok(d) => out.push(d),
                Err(e) => {
                    let message = format!("{what}: {e}");
                    match (&e, ex.constraints.first()) {
                        (crate::lesson::given::DrawError::Empty(n), _) => {
                            let path = self.in_exercise(&[Key::Name("given"), Key::Name(n)]);
                            self.path_error(&path, n, message);
                        }
                        (_, Some(c)) => self.error_at(c.span.start, message),
                        (_, None) => {
                            let path = self.in_exercise(&[Key::Name("given")]);
                            self.path_error(&path, "given", message);
                        }
                    }
                    return Vec::new();
                }
            }
        }
        out
    }

    fn exercise_checks(&mut self, step: &Step, ex: &Exercise) {
        let sid = &step.id;
        let what = format!("step '{sid}' exercise '{}'", ex.id);
        if !valid_id(&ex.id) {
            let path = self.in_exercise(&[Key::Name("id")]);
            self.path_error(
                &path,
                &ex.id,
                format!(
                    "{what}: the exercise id '{}' must be lowercase letters, digits and '-' (it names the exercise in progress files, `<open lesson/id>` and `gimbal exercise`)",
                    ex.id
                ),
            );
        }
        // The step's own text must not give the answer away (live values that do are
        // hidden by the tutor; a formula in the prose cannot be).
        if self.evaluate
            && let Some(f) =
                crate::lesson::answer_shown::answer_in_text(self.lesson, &self.defs, step)
        {
            let f = f.to_string();
            self.text_error(
                &format!("${f}$"),
                format!("{what}: the step's text shows the answer, ${f}$; say it in words the student must still work out, or ask another question"),
            );
        }
        let at = self.in_exercise(&[Key::Name("prompt")]);
        self.text(
            &ex.prompt,
            &format!("{what} prompt"),
            &at,
            Templates::Filled,
        );
        self.literal_data(step, ex);
        for (i, h) in ex.hints.iter().enumerate() {
            let at = self.in_exercise(&[Key::Name("hints"), Key::Index(i)]);
            self.text(h, &format!("{what} hint {}", i + 1), &at, Templates::Filled);
        }
        for (j, name, list) in ex
            .forbid
            .iter()
            .enumerate()
            .map(|(j, n)| (j, n, "forbid"))
            .chain(ex.allow.iter().enumerate().map(|(j, n)| (j, n, "allow")))
        {
            let path = self.in_exercise(&[Key::Name(list), Key::Index(j)]);
            self.function_name(name, &format!("{what} {list}"), &path);
        }
        if let Some(s) = &ex.solution {
            let at = self.in_exercise(&[Key::Name("solution")]);
            self.text(s, &format!("{what} solution"), &at, Templates::Filled);
            // The solution is written in the language the answer may use.
            let banned = forbidden(self.lesson, step, ex);
            let env = crate::lesson::context::sample_env(
                self.lesson,
                &self.data.first().cloned().unwrap_or_default(),
            );
            for text in s.all() {
                for (_, f) in formula_spans(text).unwrap_or_default() {
                    let Ok(e) = crate::expr::parse(f) else {
                        continue;
                    };
                    let uses = forbidden_uses(&e, &banned, &env);
                    if !uses.is_empty() {
                        self.text_error(
                            text,
                            format!(
                                "{what} solution: ${f}$ uses {}, which the exercise does not take in an answer; write the solution without it",
                                uses.join(", ")
                            ),
                        );
                    }
                }
            }
        }
        for (j, v) in ex.variables.iter().enumerate() {
            let l = self.lesson;
            if !l.params.iter().any(|p| &p.name == v) && !l.vars.contains_key(v) {
                let path = self.in_exercise(&[Key::Name("variables"), Key::Index(j)]);
                self.path_error(
                    &path,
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
            let at =
                self.in_exercise(&[Key::Name("feedback"), Key::Index(i), Key::Name("message")]);
            self.text(
                &r.message,
                &format!("{what} feedback rule {} message", i + 1),
                &at,
                Templates::Filled,
            );
        }
        if !vars_allowed && !self.live(&ex.answer, &format!("{what} answer"), &[]) {
            self.broken.insert(ex.id.clone());
        } else {
            self.answer_agrees(step, ex, &what);
        }
        self.rule_ids(ex, &what);
        if self.evaluate {
            self.enough_draws(ex, &what);
        } else {
            self.exercise_numbers(ex, &what);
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
        // What an exercise refuses, a test shows refused: one input that uses a forbidden
        // function and expects "not graded" (invalid).
        let banned = forbidden(self.lesson, step, ex);
        let data = self.data.first().cloned().unwrap_or_default();
        let env = crate::lesson::context::sample_env(self.lesson, &data);
        let shows_refusal = ex.tests.iter().any(|t| {
            let input = data.render(&t.input, crate::lesson::given::Written::Source);
            t.expect == crate::lesson::schema::Expect::Invalid
                && crate::expr::parse(&input)
                    .is_ok_and(|e| !forbidden_uses(&e, &banned, &env).is_empty())
        });
        // A declared shortcut is an answer written like a test's input, with its reason.
        for ok in &ex.shortcut_ok {
            let input = data.render(&ok.input, crate::lesson::given::Written::Source);
            let anchor = format!("{:?}", ok.input);
            if let Err(e) = crate::expr::parse(&input) {
                self.text_error(
                    &anchor,
                    format!("{what} shortcut_ok `{}`: {}", ok.input, e.message.en()),
                );
            }
            if ok.why.trim().is_empty() {
                self.text_error(
                    &anchor,
                    format!(
                        "{what} shortcut_ok `{}`: say why using it is the point (`why`)",
                        ok.input
                    ),
                );
            }
        }
        if !banned.is_empty() && !shows_refusal {
            self.formula_error(
                &ex.answer,
                &what,
                format!(
                    "forbids {} but no test shows it: add a test that uses one and expects invalid (\"Not graded\")",
                    banned.join(", ")
                ),
            );
        }
        for (j, t) in ex.tests.iter().enumerate() {
            self.test_templates(ex, j, &what);
            if let Some(d) = &t.diagnosis
                && Diagnosis::from_code(d).is_none()
            {
                let path =
                    self.in_exercise(&[Key::Name("tests"), Key::Index(j), Key::Name("diagnosis")]);
                self.path_error(
                    &path,
                    &format!("\"{d}\""),
                    format!(
                        "{what}: unknown diagnosis code '{d}' (codes: {})",
                        crate::check::diagnose::ALL
                            .iter()
                            .map(|d| d.code())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                );
            }
        }
    }

    /// Feedback rule ids are well formed and unique in the exercise.
    fn rule_ids(&mut self, ex: &Exercise, what: &str) {
        let mut seen = BTreeSet::new();
        for (i, r) in ex.feedback.iter().enumerate() {
            let Some(id) = &r.id else { continue };
            let path = self.in_exercise(&[Key::Name("feedback"), Key::Index(i), Key::Name("id")]);
            if !valid_id(id) {
                self.path_error(
                    &path,
                    id,
                    format!(
                        "{what} feedback rule {}: id '{id}' must be lowercase letters, digits and '-' (reports name the rule by it)",
                        i + 1
                    ),
                );
            } else if !seen.insert(id.as_str()) {
                self.path_error(
                    &path,
                    id,
                    format!("{what}: feedback rule id '{id}' is used twice"),
                );
            }
        }
    }

    /// A test's input and message name only given data and params in their templates (an
    /// unknown one is left as written: the test would then test nothing it means to).
    fn test_templates(&mut self, ex: &Exercise, j: usize, what: &str) {
        let t = &ex.tests[j];
        let fields = [("input", Some(&t.input)), ("message", t.message.as_ref())];
        for (field, text) in fields {
            let Some(text) = text else { continue };
            for name in super::prose::templates(text) {
                let known = ex.given.contains_key(name)
                    || self.lesson.params.iter().any(|p| p.name == name);
                if known {
                    continue;
                }
                let path = self.in_exercise(&[Key::Name("tests"), Key::Index(j), Key::Name(field)]);
                self.path_error(
                    &path,
                    &format!("{{{name}}}"),
                    format!(
                        "{what}: test `{}`: {{{name}}} in its {field} is no given datum or param of this exercise; name one of them, or write {{{{ for a brace",
                        t.input
                    ),
                );
            }
        }
    }

    /// Run the scripted tests: each must pass, and every feedback rule must be triggered.
    pub(super) fn tests(&mut self) {
        let outcomes = runner::run(self.loaded, Lang::En);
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
                o.step,
                o.exercise,
                o.shown_input(),
                o.message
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
