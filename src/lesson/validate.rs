//! `gimbal check`: everything that can be wrong with a lesson, found before a student
//! sees it — schema, names, every expression, every claim at random samples, every
//! exercise and its tests.

use std::collections::BTreeSet;

use crate::check::sample::{describe_point, points};
use crate::check::{Diagnosis, Status};
use crate::expr::env::CONSTANTS;
use crate::expr::functions::{all_names, lookup};
use crate::expr::suggest::closest;
use crate::expr::{BinOp, Env, ExprKind, Value, eval, parse};

use super::context::{Defs, all_variables, extremes, param_domain};
use super::diagnostic::Diagnostic;
use super::formula::Formula;
use super::load::Loaded;
use super::runner;
use super::schema::{Exercise, Explorer, Lesson, Step};
use super::text::{Text, formula_spans};
use crate::math::interp_path::{Method, Spline, unit_key};
use crate::math::interp_sample::parameters;

/// Valid samples every claim must hold at.
pub const CLAIM_SAMPLES: usize = 32;
/// Samples tried to find them (samples where a side is undefined are skipped).
const CLAIM_ATTEMPTS: usize = 128;
/// Random parameter samples every shown expression is evaluated at, besides the extremes.
const EXPRESSION_SAMPLES: usize = 16;
const SEED: u64 = 0x636c_6169_6d73;

/// Values of s at which every explorer method is sampled, per param sample.
const EXPLORER_SAMPLES: usize = 33;

/// The models a wireframe may name (the tutor draws exactly these).
pub const MODELS: &[&str] = &["cube", "plane", "letter_f", "axes_only"];

/// Check every lesson, and the set as a whole (unique ids and orders, prerequisites).
/// A prerequisite may name one of `lessons` or one of `also_known` (lessons not checked
/// now, such as the shipped ones or the other files of the directory a file is in).
pub fn check_all(lessons: &[Loaded], also_known: &[String]) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for l in lessons {
        out.extend(check_lesson(l));
    }
    let mut ids = BTreeSet::new();
    let mut orders = BTreeSet::new();
    for l in lessons {
        let lesson = &l.lesson;
        if !ids.insert(lesson.id.as_str()) {
            out.push(at_text(
                l,
                &format!("\"{}\"", lesson.id),
                format!("lesson id '{}' is used by another lesson", lesson.id),
            ));
        }
        if !orders.insert(lesson.order) {
            out.push(at_text(
                l,
                "order",
                format!("order {} is used by another lesson", lesson.order),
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
    out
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
}

/// Check one lesson.
pub fn check_lesson(loaded: &Loaded) -> Vec<Diagnostic> {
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
    // First pass: names, functions, text; evaluation only when those are all right, so one
    // misspelt name is reported once, not again at every use.
    let mut c = Checker {
        loaded,
        lesson,
        defs,
        out: Vec::new(),
        evaluate: false,
        broken: BTreeSet::new(),
    };
    c.walk();
    if c.out.is_empty() {
        c.evaluate = true;
        c.walk();
        c.tests();
    }
    c.out
}

impl Checker<'_> {
    /// Every check over the lesson (evaluating only when `self.evaluate`).
    fn walk(&mut self) {
        let lesson = self.lesson;
        let c = self;
        c.metadata();
        c.names();
        for (name, f) in &lesson.defs {
            c.known_names(f, &format!("def '{name}'"), true);
        }
        let mut step_ids = BTreeSet::new();
        let mut exercise_ids = BTreeSet::new();
        for step in &lesson.steps {
            if !step_ids.insert(step.id.as_str()) {
                c.text_error(
                    &format!("\"{}\"", step.id),
                    format!("step id '{}' is used twice", step.id),
                );
            }
            if let Some(ex) = &step.exercise
                && !exercise_ids.insert(ex.id.as_str())
            {
                c.text_error(
                    &format!("\"{}\"", ex.id),
                    format!("exercise id '{}' is used twice", ex.id),
                );
            }
            c.step(step);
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

    fn formula_error(&mut self, f: &Formula, what: &str, message: String) {
        self.error_at(f.span.start, format!("{what}: {message}"));
    }

    fn metadata(&mut self) {
        let l = self.lesson;
        if l.id.is_empty()
            || !l
                .id
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
        {
            self.text_error(
                "id",
                format!(
                    "lesson id '{}' must be lowercase letters, digits and '-'",
                    l.id
                ),
            );
        }
        let texts: Vec<(&str, &Text)> = vec![("title", &l.title), ("summary", &l.summary)];
        for (what, t) in texts {
            self.text(t, what);
        }
        if l.title.en().trim().is_empty() {
            self.text_error("title", "the title is empty".into());
        }
    }

    /// Every language present, English required, and every `$formula$` parses.
    fn text(&mut self, t: &Text, what: &str) {
        if !t.has_english() {
            self.text_error(what, format!("{what} has no English text (add en = \"…\")"));
        }
        for s in t.all() {
            match formula_spans(s) {
                Err(at) => self.text_error(
                    s,
                    format!(
                        "{what}: unclosed '$' at character {}",
                        s[..at].chars().count() + 1
                    ),
                ),
                Ok(spans) => {
                    for (_, f) in spans {
                        if let Err(e) = parse(f) {
                            self.text_error(
                                s,
                                format!("{what}: the formula ${f}$ does not parse: {}", e.message),
                            );
                        }
                    }
                }
            }
        }
    }

    fn names(&mut self) {
        let l = self.lesson;
        let mut seen = BTreeSet::new();
        for p in &l.params {
            if !seen.insert(p.name.as_str()) {
                self.text_error(
                    &format!("\"{}\"", p.name),
                    format!("param '{}' is defined twice", p.name),
                );
            }
            let ordered = p.min <= p.value && p.value <= p.max && p.step > 0.0;
            if !ordered || p.fine_step.is_some_and(|f| !(f > 0.0)) {
                self.text_error(
                    &format!("\"{}\"", p.name),
                    format!(
                        "param '{}' needs min ≤ value ≤ max and a positive step",
                        p.name
                    ),
                );
            }
        }
        for (name, v) in &l.vars {
            if !seen.insert(name.as_str()) {
                self.text_error(name, format!("'{name}' is both a param and a var"));
            }
            if let Some([lo, hi]) = v.range
                && !(lo < hi)
            {
                self.text_error(
                    name,
                    format!("var '{name}' needs a range [lo, hi] with lo < hi"),
                );
            }
        }
        for name in seen
            .iter()
            .copied()
            .chain(l.defs.keys().map(String::as_str))
            .collect::<Vec<_>>()
        {
            let valid =
                parse(name).is_ok_and(|e| matches!(e.kind, ExprKind::Var(ref n) if n == name));
            if !valid {
                self.text_error(
                    name,
                    format!("'{name}' is not a valid name (letters, digits, '_')"),
                );
            } else if lookup(name).is_some() || CONSTANTS.contains(&name) {
                self.text_error(
                    name,
                    format!(
                        "'{name}' is already a function or constant of the expression language"
                    ),
                );
            }
        }
        for name in l.defs.keys() {
            if seen.contains(name.as_str()) {
                self.text_error(name, format!("'{name}' is both a def and a param or var"));
            }
        }
    }

    /// Names a formula reads must be params, vars (when allowed), defs or constants.
    fn known_names(&mut self, f: &Formula, what: &str, vars_allowed: bool) -> bool {
        let Ok(e) = &f.parsed else {
            if let Err(err) = &f.parsed {
                let offset = f.file_offset(err.span.start);
                self.error_at(offset, format!("{what} does not parse: {}", err.message));
            }
            return false;
        };
        let mut unknown = None;
        e.walk(&mut |node| {
            if let ExprKind::Call {
                name, name_span, ..
            } = &node.kind
                && unknown.is_none()
                && lookup(name).is_none()
            {
                unknown = Some((name.clone(), *name_span));
            }
        });
        if let Some((name, span)) = unknown {
            let hint = closest(&name, all_names())
                .map(|c| format!(" — did you mean {c}?"))
                .unwrap_or_default();
            self.error_at(
                f.file_offset(span.start),
                format!("{what}: unknown function '{name}'{hint}"),
            );
            return false;
        }
        let l = self.lesson;
        for (name, _) in e.variables() {
            let is_param = l.params.iter().any(|p| p.name == name);
            let is_var = l.vars.contains_key(&name);
            if is_param
                || self.defs.contains(&name)
                || CONSTANTS.contains(&name.as_str())
                || (vars_allowed && is_var)
            {
                continue;
            }
            let why = if is_var {
                " (a var is sampled for claims and formulas; live panels use params)"
            } else {
                ""
            };
            self.formula_error(
                f,
                what,
                format!(
                    "'{name}' is not a param{} or def of this lesson{why}",
                    if vars_allowed { ", var" } else { "" }
                ),
            );
            return false;
        }
        true
    }

    /// The param environments every live expression must evaluate in.
    fn param_envs(&self) -> Vec<Env> {
        let l = self.lesson;
        let params: Vec<_> = l
            .params
            .iter()
            .map(|p| crate::check::VarSpec {
                name: p.name.clone(),
                domain: param_domain(p),
            })
            .collect();
        let mut envs = extremes(l);
        envs.extend(
            points(&Env::new(), &params, EXPRESSION_SAMPLES, SEED)
                .into_iter()
                .skip(2 * params.len()),
        );
        envs
    }

    /// A live expression: known names, evaluates everywhere to an accepted type.
    fn live(&mut self, f: &Formula, what: &str, accept: &[crate::expr::Type]) -> bool {
        if !self.known_names(f, what, false) {
            return false;
        }
        if !self.evaluate {
            return true;
        }
        let Ok(e) = self.defs.formula(f) else {
            return false;
        };
        for env in self.param_envs() {
            match eval(&e, &env) {
                Ok(v) if accept.is_empty() || accept.contains(&v.ty()) => {}
                Ok(v) => {
                    let names: Vec<&str> = accept.iter().map(|t| t.name()).collect();
                    self.formula_error(
                        f,
                        what,
                        format!(
                            "must be {}, got {}",
                            names.join(" or "),
                            v.ty().with_article()
                        ),
                    );
                    return false;
                }
                Err(err) => {
                    let at = describe_point(&env, &all_variables(self.lesson));
                    self.formula_error(
                        f,
                        what,
                        format!("cannot be evaluated at {at}: {}", err.message),
                    );
                    return false;
                }
            }
        }
        true
    }

    fn step(&mut self, step: &Step) {
        use crate::expr::Type;
        let sid = step.id.clone();
        self.text(&step.title, &format!("step '{sid}' title"));
        self.text(&step.text, &format!("step '{sid}' text"));
        if let Some(ps) = &step.params {
            for p in ps {
                if !self.lesson.params.iter().any(|q| &q.name == p) {
                    self.text_error(
                        &format!("\"{p}\""),
                        format!("step '{sid}' turns param '{p}', which the lesson does not define"),
                    );
                }
            }
        }
        for s in &step.show {
            self.live(&s.expr, &format!("step '{sid}' show '{}'", s.label), &[]);
        }
        if let Some(w) = &step.wireframe {
            if !MODELS.contains(&w.model.as_str()) {
                self.text_error(
                    &format!("\"{}\"", w.model),
                    format!(
                        "step '{sid}': unknown model '{}' (models: {})",
                        w.model,
                        MODELS.join(", ")
                    ),
                );
            }
            self.live(
                &w.transform,
                &format!("step '{sid}' wireframe transform"),
                &[Type::Mat4, Type::Mat3, Type::Quat],
            );
            if let Some([a, b]) = &w.rotation_axis {
                self.live(
                    a,
                    &format!("step '{sid}' rotation axis point"),
                    &[Type::Vec3],
                );
                self.live(
                    b,
                    &format!("step '{sid}' rotation axis point"),
                    &[Type::Vec3],
                );
            }
            if let Some(p) = &w.pivot {
                self.live(p, &format!("step '{sid}' pivot"), &[Type::Vec3]);
            }
        }
        if let Some(x) = &step.explorer {
            if step.wireframe.is_some() {
                self.formula_error(
                    &x.point,
                    &format!("step '{sid}' explorer"),
                    "a step has a wireframe or an explorer, not both (the explorer draws its own object)".into(),
                );
            }
            self.explorer(&sid, x);
        }
        for (i, c) in step.claims.iter().enumerate() {
            self.claim(&c.claim, &format!("step '{sid}' claim {}", i + 1));
            if let Some(b) = &c.because {
                self.text(b, &format!("step '{sid}' claim {} because", i + 1));
            }
        }
        if let Some(ex) = &step.exercise {
            self.exercise(&sid, ex);
        }
    }

    /// The explorer: a known model, distinct methods, enough keys for every method, keys
    /// that evaluate to quaternions and a point to a vec3 everywhere, and keys every method
    /// can interpolate with the shortest path enforced (without it, antipodal keys are an
    /// error the explorer shows on purpose).
    fn explorer(&mut self, sid: &str, x: &Explorer) {
        use crate::expr::Type;
        let what = format!("step '{sid}' explorer");
        if !MODELS.contains(&x.model.as_str()) {
            self.text_error(
                &format!("\"{}\"", x.model),
                format!(
                    "{what}: unknown model '{}' (models: {})",
                    x.model,
                    MODELS.join(", ")
                ),
            );
        }
        let mut methods = BTreeSet::new();
        if x.methods.is_empty() || !x.methods.iter().all(|m| methods.insert(*m)) {
            self.formula_error(
                &x.point,
                &what,
                "methods must name lerp, slerp or squad, each at most once".into(),
            );
        }
        let needed = x
            .methods
            .iter()
            .map(|&m| Method::from(m))
            .max_by_key(|m| m.min_keys());
        let needed = needed.map_or(2, Method::min_keys).max(2);
        if x.keys.len() < needed {
            let name = x
                .methods
                .iter()
                .map(|&m| Method::from(m))
                .find(|m| m.min_keys() == needed)
                .map_or("an interpolation", Method::name);
            self.formula_error(
                x.keys.last().unwrap_or(&x.point),
                &what,
                format!(
                    "{name} needs at least {needed} keys, there are {}",
                    x.keys.len()
                ),
            );
            return;
        }
        let mut valid = true;
        for (i, k) in x.keys.iter().enumerate() {
            valid &= self.live(k, &format!("{what} key {}", i + 1), &[Type::Quat]);
        }
        valid &= self.live(&x.point, &format!("{what} point"), &[Type::Vec3]);
        if !valid || !self.evaluate {
            return;
        }
        let Ok(keys) = x
            .keys
            .iter()
            .map(|k| self.defs.formula(k))
            .collect::<Result<Vec<_>, _>>()
        else {
            return;
        };
        for env in self.param_envs() {
            let quats: Vec<_> = keys
                .iter()
                .filter_map(|k| match eval(k, &env) {
                    Ok(Value::Quat(q)) => Some(q),
                    _ => None,
                })
                .collect();
            let at = || describe_point(&env, &all_variables(self.lesson));
            if let Some((i, err)) = quats
                .iter()
                .enumerate()
                .find_map(|(i, &q)| unit_key(q).err().map(|e| (i, e)))
            {
                let at = at();
                self.formula_error(
                    &x.keys[i],
                    &format!("{what} key {}", i + 1),
                    format!("at {at}: {err}"),
                );
                return;
            }
            for &m in &methods {
                let m = Method::from(m);
                let sampled = Spline::new(&quats, m, true).and_then(|spline| {
                    parameters(spline.end(), EXPLORER_SAMPLES)
                        .into_iter()
                        .try_for_each(|s| spline.orientation(s).map(|_| ()))
                });
                if let Err(err) = sampled {
                    let at = at();
                    self.formula_error(
                        &x.keys[0],
                        &what,
                        format!("{} cannot interpolate the keys at {at}: {err}", m.name()),
                    );
                    return;
                }
            }
        }
    }

    /// A claim is `lhs == rhs` and holds at every one of ≥ 32 samples of params and vars.
    fn claim(&mut self, f: &Formula, what: &str) {
        if !self.known_names(f, what, true) || !self.evaluate {
            return;
        }
        let Ok(e) = self.defs.formula(f) else { return };
        let ExprKind::Binary(BinOp::Eq, lhs, rhs) = &e.kind else {
            self.formula_error(f, what, "a claim is an equation `lhs == rhs`".into());
            return;
        };
        let vars = all_variables(self.lesson);
        let mut valid = 0;
        let mut last_error = None;
        for env in points(&Env::new(), &vars, CLAIM_ATTEMPTS, SEED) {
            if valid >= CLAIM_SAMPLES {
                break;
            }
            let (l, r) = match (eval(lhs, &env), eval(rhs, &env)) {
                (Ok(l), Ok(r)) => (l, r),
                (Err(err), _) | (_, Err(err)) => {
                    last_error = Some(err.message);
                    continue;
                }
            };
            if l.ty() != r.ty() {
                self.formula_error(
                    f,
                    what,
                    format!(
                        "compares {} with {}",
                        l.ty().with_article(),
                        r.ty().with_article()
                    ),
                );
                return;
            }
            valid += 1;
            if eval(&e, &env) != Ok(Value::Bool(true)) {
                let at = describe_point(&env, &vars);
                let at = if at.is_empty() {
                    String::new()
                } else {
                    format!(" at {at}")
                };
                self.formula_error(
                    f,
                    what,
                    format!(
                        "claim does not hold{at}: left = {}, right = {}",
                        l.inline(),
                        r.inline()
                    ),
                );
                return;
            }
        }
        if valid < CLAIM_SAMPLES {
            let why = last_error
                .map(|m| format!(" (last: {m})"))
                .unwrap_or_default();
            self.formula_error(
                f,
                what,
                format!("could be evaluated at only {valid} of {CLAIM_ATTEMPTS} samples; it needs {CLAIM_SAMPLES}{why}"),
            );
        }
    }

    fn exercise(&mut self, sid: &str, ex: &Exercise) {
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
        if ex.kind == super::schema::Kind::Formula && ex.variables.is_empty() {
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
        let has = |s: super::schema::Expect| ex.tests.iter().any(|t| t.expect == s);
        if !has(super::schema::Expect::Correct) || !has(super::schema::Expect::Incorrect) {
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
    fn tests(&mut self) {
        let outcomes = runner::run(self.loaded);
        for o in outcomes.iter().filter(|o| !o.passed) {
            if o.verdict.is_none() {
                // The exercise itself cannot judge: say so once.
                if self.broken.insert(o.exercise.clone()) {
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
            self.text_error(
                &format!("{:?}", o.input),
                format!(
                    "step '{}' exercise '{}': test `{}`: {}",
                    o.step, o.exercise, o.input, o.message
                ),
            );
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
