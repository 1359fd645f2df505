//! `gimbal check --shortcuts`: the search for every answer a student could type without the
//! understanding an exercise asks for. For each exercise the candidates (see
//! [`candidates`]) are valued at the first variant `gimbal test` runs; the ones equal to
//! the answer there that use something non-elementary the exercise does not declare (see
//! [`vocabulary`]) are graded with the exercise's own grader in every variant, and each one
//! it accepts in every variant is a shortcut (one accepted in only some equals the answer by
//! a coincidence of those numbers): its text (a template over the data, as a test's input),
//! the variants, and the exercise's place in the lesson file.
//!
//! Declared is what the exercise `allow`s, each `shortcut_ok` input (with its reason), and
//! for a formula exercise every function and operation of its own answer.

pub mod candidates;
pub mod vocabulary;

use std::collections::HashSet;

use crate::check::Status;
use crate::check::forbid::{entry_names, uses};
use crate::expr::{Env, Expr, ExprKind, Type, Value, eval, parse, print};
use crate::math::{quat, rotation};

use super::answer_shown::answer_shows;
use super::context::{Defs, default_values, param_env};
use super::diagnostic::Diagnostic;
use super::exercise::{Prepared, SCRIPT_STUDENT, Student, instance, prepare};
use super::load::Loaded;
use super::locate::{Document, Key};
use super::runner::VARIANTS_TESTED;
use super::schema::{Exercise, Kind, Lesson, Step};
use super::text::formula_spans;
use candidates::{Candidate, Origin, Pool, number, var};
use vocabulary::{ELEMENTARY, non_elementary};

/// The wrappers that skip a step of a derivation: undoing what a function of the data did.
const SKIPPING: &[&str] = &["inverse", "transpose", "conj"];

/// What the search found in one lesson, and how much it tried.
#[derive(Debug, Clone, Default)]
pub struct Found {
    /// Each shortcut (and each `shortcut_ok` the grader no longer accepts), at its exercise.
    pub problems: Vec<Diagnostic>,
    /// Exercises searched.
    pub exercises: usize,
    /// Candidates built.
    pub candidates: usize,
    /// Candidates graded with the exercise's grader (in every variant).
    pub graded: usize,
}

impl Found {
    pub fn add(&mut self, other: Found) {
        self.problems.extend(other.problems);
        self.exercises += other.exercises;
        self.candidates += other.candidates;
        self.graded += other.graded;
    }
}

/// Search every exercise of `loaded` (only `exercise`, by id, when given).
pub fn search(loaded: &Loaded, exercise: Option<&str>) -> Found {
    let lesson = &loaded.lesson;
    let mut found = Found::default();
    let Ok(defs) = Defs::new(&lesson.defs) else {
        // `gimbal check` reports broken defs; nothing can be graded.
        return found;
    };
    let doc = Document::parse(&loaded.source.text);
    for (si, step) in lesson.steps.iter().enumerate() {
        let Some(ex) = &step.exercise else { continue };
        if exercise.is_some_and(|id| id != ex.id) {
            continue;
        }
        let at = [
            Key::Name("steps"),
            Key::Index(si),
            Key::Name("exercise"),
            Key::Name("id"),
        ];
        let offset = doc
            .as_ref()
            .and_then(|d| d.span(&at))
            .map_or(0, |r| r.start);
        let place = |message: String| {
            Diagnostic::at(&loaded.source.path, &loaded.source.text, offset, message)
        };
        let mut one = search_exercise(lesson, &defs, step, ex);
        found.exercises += 1;
        found.candidates += one.candidates;
        found.graded += one.graded;
        found.problems.extend(
            one.messages
                .drain(..)
                .map(|m| place(format!("step '{}' exercise '{}': {m}", step.id, ex.id))),
        );
    }
    found
}

/// One exercise's results: messages (without the place), and counts.
struct Searched {
    messages: Vec<String>,
    candidates: usize,
    graded: usize,
}

/// The exercise prepared in every variant `gimbal test` runs, with the defs the step shows
/// by name bound to their values (a student reads them off the screen and may type them).
fn variants(
    lesson: &Lesson,
    defs: &Defs,
    step: &Step,
    ex: &Exercise,
    shown: &[&str],
) -> Vec<Prepared> {
    let env = param_env(&lesson.params, &default_values(lesson));
    let count = if ex.given.is_empty() {
        1
    } else {
        VARIANTS_TESTED
    };
    let whom = Student {
        id: SCRIPT_STUDENT,
        secret: b"",
    };
    let mut out = Vec::new();
    for v in 0..count {
        let Ok(data) = instance(lesson, defs, ex, &env, whom, v) else {
            break;
        };
        let data = data.with_params(&lesson.params, &default_values(lesson));
        let Ok(mut p) = prepare(lesson, step, defs, ex, &env, &data) else {
            break;
        };
        for name in shown {
            if let Some(value) = lesson
                .defs
                .get(*name)
                .and_then(|f| defs.formula(f).ok())
                .and_then(|e| eval(&e, &p.options.env).ok())
            {
                p.options.env.set(*name, value);
            }
        }
        out.push(p);
    }
    out
}

/// The defs the step shows by name (`show = [{ expr = "M" }]`), except the ones the tutor
/// hides because they show the answer.
fn shown_defs<'a>(lesson: &Lesson, defs: &Defs, step: &'a Step) -> Vec<&'a str> {
    let hidden = answer_shows(lesson, defs, step);
    step.show
        .iter()
        .enumerate()
        .filter(|(i, s)| !hidden.contains(i) && defs.contains(s.expr.text.trim()))
        .map(|(_, s)| s.expr.text.trim())
        .collect()
}

/// Whether `v` is the answer `expected` at one variant, as the grader would compare it
/// (loosely: the grader decides): the same type, a point typed for a quaternion, the
/// same rotation for a rotation, a number modulo the period.
fn close(v: &Value, expected: &Value, kind: Kind, period: Option<f64>) -> bool {
    let near = |a: &[f64], b: &[f64]| {
        let scale = a.iter().chain(b).fold(0.0f64, |m, x| m.max(x.abs()));
        a.len() == b.len()
            && a.iter()
                .zip(b)
                .all(|(x, y)| (x - y).abs() <= 1e-6 * scale + 1e-9)
    };
    match (v, expected) {
        (Value::Scalar(a), Value::Scalar(b)) if period.is_none() => {
            (a - b).abs() <= 1e-6 * a.abs().max(b.abs()) + 1e-9
        }
        (Value::Scalar(a), Value::Scalar(b)) if period.is_some() => {
            let p = period.unwrap_or(1.0);
            let d = (a - b).rem_euclid(p);
            d <= 1e-6 * p || p - d <= 1e-6 * p
        }
        (Value::Vec4(_), Value::Quat(_)) => near(&v.components(), &expected.components()),
        _ if v.ty() == expected.ty() && kind != Kind::Rotation => {
            near(&v.components(), &expected.components())
        }
        _ if kind == Kind::Rotation => match (rotation_of(v), rotation_of(expected)) {
            (Some(a), Some(b)) => near(&a.to_cols_array(), &b.to_cols_array()),
            _ => false,
        },
        _ => false,
    }
}

/// The rotation matrix a rotation answer stands for.
fn rotation_of(v: &Value) -> Option<glam::DMat3> {
    match v {
        Value::Quat(q) => quat::to_mat3(*q).ok(),
        Value::Mat3(m) => Some(*m),
        Value::Mat4(m) => Some(rotation::linear(*m)),
        _ => None,
    }
}

/// The builders whose entries are their arguments (or their negatives), and the
/// operations that only move entries: a component read off them is the data's arithmetic.
const ARITHMETIC: &[&str] = &[
    "translate",
    "scale",
    "shear",
    "conj",
    "transpose",
    "mat3",
    "mat4",
];

/// Whether every function `e` calls is elementary or only arranges its arguments.
fn arithmetic(e: &Expr) -> bool {
    let mut only = true;
    e.walk(&mut |n| {
        if let ExprKind::Call { name, .. } = &n.kind {
            let f = crate::check::forbid::canonical(name);
            only &= f.is_some_and(|f| ELEMENTARY.contains(&f) || ARITHMETIC.contains(&f));
        }
    });
    only
}

/// The function names a text mentions (its English words that are functions of the language).
fn named_in(text: &str) -> Vec<&'static str> {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .filter_map(crate::check::forbid::canonical)
        .collect()
}

/// `template` with each `{name}` of a given value written as the name itself, so that a
/// text over the data reads as an expression over its names.
fn with_names(template: &str, given: &[&String]) -> String {
    let mut s = template.to_string();
    for n in given {
        s = s.replace(&format!("{{{n}}}"), n);
    }
    s
}

/// The candidate as the report writes it: a template over the data (`inverse(align({u}))`).
fn template(e: &Expr, given: &[&String]) -> String {
    print(&e.rewrite(&mut |n| match &n.kind {
        ExprKind::Var(name) if given.contains(&name) => Some(var(&format!("{{{name}}}"))),
        _ => None,
    }))
}

fn search_exercise(lesson: &Lesson, defs: &Defs, step: &Step, ex: &Exercise) -> Searched {
    let mut out = Searched {
        messages: Vec::new(),
        candidates: 0,
        graded: 0,
    };
    let shown = shown_defs(lesson, defs, step);
    let prepared = variants(lesson, defs, step, ex, &shown);
    let Some(first) = prepared.first() else {
        // An exercise that cannot be prepared is `gimbal check`'s to report.
        return out;
    };
    let o = &first.options;
    let env = crate::check::options::type_env(&o.env, &o.vars, o.seed);
    let Ok(expected) = eval(&first.expected, &env) else {
        return out;
    };
    let matches = |v: &Value| close(v, &expected, ex.kind, first.options.period);
    let given: Vec<&String> = ex.given.keys().collect();
    let mut pool = Pool::new(&env, &matches);
    let number_asked = expected.ty() == Type::Scalar;
    build(
        &mut pool,
        lesson,
        defs,
        step,
        ex,
        &shown,
        &given,
        &env,
        number_asked,
    );
    out.candidates = pool.built;

    // What the exercise declares: `allow`, and a formula's own vocabulary.
    let mut declared: Vec<&'static str> = ex
        .allow
        .iter()
        .filter_map(|a| entry_names(a))
        .flatten()
        .collect();
    if ex.kind == Kind::Formula {
        declared.extend(uses(&first.expected, &env));
    }
    let ok: Vec<String> = ex
        .shortcut_ok
        .iter()
        .filter_map(|s| parse(&with_names(&s.input, &given)).ok())
        .map(|e| print(&e))
        .collect();
    let mut seen: HashSet<String> = HashSet::new();
    for c in &pool.hits {
        let text = print(&c.expr);
        if !seen.insert(text.clone()) {
            continue;
        }
        let undeclared: Vec<&str> = non_elementary(&c.expr, &env)
            .into_iter()
            .filter(|n| !declared.contains(n))
            .collect();
        if undeclared.is_empty() || !first.options.refused(&c.expr).is_empty() || ok.contains(&text)
        {
            continue;
        }
        out.graded += 1;
        let accepted: Vec<String> = prepared
            .iter()
            .enumerate()
            .filter(|(_, p)| p.judge(&text).is_ok_and(|v| v.status == Status::Correct))
            .map(|(i, _)| i.to_string())
            .collect();
        // Accepted in only some variants, it equals the answer by a coincidence of those
        // numbers, which no student can count on.
        if accepted.len() < prepared.len() {
            continue;
        }
        out.messages.push(format!(
            "shortcut `{}` ({}) is accepted in {}: it uses {}, which the exercise neither forbids nor declares; forbid it, ask a question the library does not answer in one call, or declare it in `shortcut_ok` with why",
            template(&c.expr, &given),
            c.origin.said(),
            if prepared.len() == 1 {
                "its one variant".to_string()
            } else {
                format!("every variant (0 to {})", prepared.len() - 1)
            },
            undeclared.join(", "),
        ));
    }
    // A declaration the grader no longer accepts is stale.
    for s in &ex.shortcut_ok {
        let text = with_names(&s.input, &given);
        if !first
            .judge(&text)
            .is_ok_and(|v| v.status == Status::Correct)
        {
            out.messages.push(format!(
                "shortcut_ok `{}` is not accepted by the grader (any more): remove it",
                s.input
            ));
        }
    }
    out
}

/// Every candidate of the exercise, into `pool`.
#[allow(clippy::too_many_arguments)]
fn build(
    pool: &mut Pool<'_>,
    lesson: &Lesson,
    defs: &Defs,
    step: &Step,
    ex: &Exercise,
    shown: &[&str],
    given: &[&String],
    env: &Env,
    number_asked: bool,
) {
    // The data: given values, the step's params, the formula's variables, shown defs, 0, 1
    // and the coordinate axes.
    let params: Vec<&str> = match &step.params {
        Some(names) => names.iter().map(String::as_str).collect(),
        None => lesson.params.iter().map(|p| p.name.as_str()).collect(),
    };
    let mut names: Vec<&str> = given.iter().map(|s| s.as_str()).collect();
    names.extend(params);
    names.extend(ex.variables.iter().map(String::as_str));
    names.extend(shown.iter().copied());
    let mut seen_name: HashSet<&str> = HashSet::new();
    for n in names {
        if seen_name.insert(n) {
            pool.offer(var(n), Origin::Data, None);
        }
    }
    pool.offer(number(0.0), Origin::Data, None);
    pool.offer(number(1.0), Origin::Data, None);
    // The coordinate axes, which every prompt of a turn "about z" lets a student type.
    for axis in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
        let e = Expr {
            kind: ExprKind::List(axis.iter().map(|x| number(*x)).collect()),
            span: candidates::span(),
        };
        pool.offer(e, Origin::Data, None);
    }
    let atoms: Vec<usize> = (0..pool.items.len()).collect();

    // Every function of the language (and every product) applied to the data.
    pool.apply_all(&atoms, &|_| true, None, Origin::Function);
    let functions: Vec<usize> = (atoms.len()..pool.items.len()).collect();
    // A step of the derivation skipped: the inverse, transpose or conjugate of one of them.
    pool.apply_all(
        &functions,
        &|n| SKIPPING.contains(&n),
        None,
        Origin::Skipped,
    );

    // Compositions two deep of what the prompt, the title and the answer name.
    let mut named: Vec<&'static str> = named_in(ex.prompt.en());
    named.extend(named_in(step.title.en()));
    if let Ok(answer) = defs.formula(&ex.answer) {
        named.extend(uses(&answer, env));
    }
    named.extend(SKIPPING);
    named.extend(crate::check::operation::OPERATIONS.iter().map(|o| o.name));
    let named: HashSet<&'static str> = named.into_iter().collect();
    let inner: Vec<usize> = (0..pool.items.len())
        .filter(|i| {
            let c: &Candidate = &pool.items[*i];
            c.origin == Origin::Data || c.head.is_some_and(|h| named.contains(h))
        })
        .collect();
    let fresh: HashSet<usize> = inner
        .iter()
        .copied()
        .filter(|i| !atoms.contains(i))
        .collect();
    pool.apply_all(
        &inner,
        &|n| named.contains(n),
        Some(&fresh),
        Origin::Composition,
    );

    // A number asked: a component or entry read off a function of the data, or off its
    // product with a point, direction or quaternion built from the data, three deep
    // (`(shear_xy(θ) * point(0, py, 0)).x`).
    // Only where a coincidence can be ruled out (drawn data in several variants, or a
    // formula graded at random points), and only off builders that compute something: the
    // entries of `translate(a, b, c)` or of a Hamilton product of literals are the data's own
    // sums and products, which a student has to know to write.
    let read_components = number_asked && (!ex.given.is_empty() || ex.kind == Kind::Formula);
    if read_components {
        let library = |c: &Candidate| c.head.is_some_and(|h| !ELEMENTARY.contains(&h));
        let of: Vec<usize> = (0..pool.items.len())
            .filter(|i| {
                let c = &pool.items[*i];
                matches!(c.origin, Origin::Function | Origin::Skipped)
                    && library(c)
                    && c.value.ty() != Type::Scalar
                    && !arithmetic(&c.expr)
            })
            .collect();
        let with: Vec<usize> = (0..pool.items.len())
            .filter(|i| {
                let c = &pool.items[*i];
                matches!(c.value.ty(), Type::Vec3 | Type::Vec4 | Type::Quat)
                    && (c.origin == Origin::Data || (c.origin == Origin::Function && !library(c)))
            })
            .collect();
        pool.read_parts(&of, &with, Origin::Component);
    }

    // What the step shows: its values, labels and symbolic forms, the formulas of its text,
    // the prompt, the hints and the feedback.
    let hidden = answer_shows(lesson, defs, step);
    let mut texts: Vec<String> = Vec::new();
    for (i, s) in step.show.iter().enumerate() {
        if hidden.contains(&i) {
            continue;
        }
        texts.push(s.expr.text.clone());
        texts.extend(s.label.all().iter().map(|t| t.to_string()));
        texts.extend(s.symbolic.clone());
    }
    let mut prose: Vec<&str> = step.text.all();
    prose.extend(ex.prompt.all());
    for h in &ex.hints {
        prose.extend(h.all());
    }
    for f in &ex.feedback {
        prose.extend(f.message.all());
    }
    for t in prose {
        for (_, f) in formula_spans(t).unwrap_or_default() {
            texts.push(f.to_string());
        }
    }
    let before = pool.items.len();
    for t in texts {
        if let Some(e) = parse(&with_names(&t, given))
            .ok()
            .and_then(|e| defs.expand(&e).ok())
        {
            pool.offer(e, Origin::Screen, None);
        }
    }
    // A number asked: a component of a vector or matrix the step shows, such as the x of
    // the text's `p − Rz(θ) p` where entry (1, 4) is asked.
    if read_components {
        let shown: Vec<usize> = (before..pool.items.len())
            .filter(|i| {
                let c = &pool.items[*i];
                c.value.ty() != Type::Scalar && !arithmetic(&c.expr)
            })
            .collect();
        pool.read_parts(&shown, &[], Origin::Screen);
    }

    // The answer formula and its sub-expressions, as written and with its defs expanded.
    let written = ex.answer.parsed.as_ref().ok().cloned();
    let expanded = defs.formula(&ex.answer).ok();
    for e in written.into_iter().chain(expanded) {
        let mut parts: Vec<Expr> = Vec::new();
        e.walk(&mut |n| parts.push(n.clone()));
        for p in parts {
            pool.offer(p, Origin::Answer, None);
        }
    }
}
