//! An exercise's answer against what the lesson says about it, and its feedback rules
//! against the answer and each other:
//!
//! - a formula answer reads only the params it names in `variables`: any other is frozen at
//!   its slider value while grading, so an answer with that number in the param's place
//!   would be marked correct (`(1 - sy) * 0.5` for `(1 - sy) * cy`);
//! - the answer equals the last `$…$` formula of the solution (its right-hand side, for
//!   `$X = …$`), for every drawn variant, and the other side of a step's claim whose one
//!   side is the answer or a formula of the prompt;
//! - a feedback rule whose `when` equals the answer never fires (a right answer is never
//!   given feedback), nor does one equal to an earlier rule (the first match wins).
//!
//! "Equal" is equal at the params' extremes and samples, each with the drawn variants, and
//! for a formula answer at samples of its variables; a rotation equals its negation.

use super::*;
use crate::check::sample::{describe_point, points};
use crate::expr::ast::BinOp;
use crate::expr::value::{ABS_TOL, REL_TOL};
use crate::expr::{Env, Expr, ExprKind, Value, eval};
use crate::lesson::context::{all_variables, variables_named};
use crate::lesson::schema::{Exercise, Kind, Step};

/// Samples of a formula answer's variables per param sample.
const VARIABLE_SAMPLES: usize = 6;

/// Where two expressions differ: the point, and both values there.
struct Differ {
    at: String,
    left: Value,
    right: Value,
}

impl Checker<'_> {
    /// The environments an exercise's formulas are compared in: every param sample with
    /// every drawn variant (only variant `k`, when given), and for a formula answer samples
    /// of its variables at each.
    fn compare_envs(&self, ex: &Exercise, variant: Option<usize>) -> Vec<Env> {
        let mut base = self.param_envs();
        if let Some(k) = variant
            && !self.data.is_empty()
        {
            // param_envs holds each sample with each variant in turn.
            base = base.into_iter().skip(k).step_by(self.data.len()).collect();
        }
        if ex.variables.is_empty() {
            return base;
        }
        let vars = variables_named(self.lesson, &ex.variables);
        base.iter()
            .take(8)
            .flat_map(|e| points(e, &vars, VARIABLE_SAMPLES, SEED))
            .collect()
    }

    /// Where `a` and `b` differ (a rotation equals its negation); `None` when they agree
    /// wherever both evaluate.
    fn differ(&self, ex: &Exercise, a: &Expr, b: &Expr, variant: Option<usize>) -> Option<Differ> {
        for env in self.compare_envs(ex, variant) {
            let (Ok(l), Ok(r)) = (eval(a, &env), eval(b, &env)) else {
                continue;
            };
            let same = |r: &Value| l.ty() == r.ty() && l.approx_eq(r, REL_TOL * 1e3, ABS_TOL * 1e3);
            let negated = match r {
                Value::Quat(q) if ex.kind == Kind::Rotation => Some(Value::Quat(-q)),
                _ => None,
            };
            if same(&r) || negated.as_ref().is_some_and(same) {
                continue;
            }
            return Some(Differ {
                at: describe_point(&env, &all_variables(self.lesson)),
                left: l,
                right: r,
            });
        }
        None
    }

    /// Every check of this module on `ex` (second pass only: it evaluates).
    pub(super) fn answer_agrees(&mut self, step: &Step, ex: &Exercise, what: &str) {
        if !self.evaluate {
            return;
        }
        self.frozen_params(ex, what);
        let Ok(answer) = self.defs.formula(&ex.answer) else {
            return;
        };
        self.solution_agrees(ex, &answer, what);
        self.claims_agree(step, ex, &answer, what);
        self.rules_can_fire(ex, &answer, what);
    }

    /// A formula answer that depends on a param outside `variables` (turning the param
    /// changes it), unless the prompt writes that param as a template (`{a1}`): then the
    /// student reads its number and the freeze is the question.
    fn frozen_params(&mut self, ex: &Exercise, what: &str) {
        if ex.variables.is_empty() || !self.evaluate {
            return;
        }
        let Ok(answer) = self.defs.formula(&ex.answer) else {
            return;
        };
        let prompt = ex.prompt.en();
        let l = self.lesson;
        let base: Vec<Env> = self.compare_envs(ex, None).into_iter().take(8).collect();
        for (name, _) in answer.variables() {
            let Some(p) = l.params.iter().find(|p| p.name == name) else {
                continue;
            };
            if ex.variables.contains(&name)
                || super::prose::templates(prompt).contains(&name.as_str())
            {
                continue;
            }
            let turned =
                [0.0, 0.25, 0.5, 0.75, 1.0].map(|f| p.to_expr_value(p.min + f * (p.max - p.min)));
            let depends = base.iter().any(|env| {
                let values: Vec<Value> = turned
                    .iter()
                    .filter_map(|&x| {
                        let mut e = env.clone();
                        e.set(name.clone(), Value::Scalar(x));
                        eval(&answer, &e).ok()
                    })
                    .collect();
                values.windows(2).any(|w| {
                    w[0].ty() != w[1].ty() || !w[0].approx_eq(&w[1], REL_TOL * 1e3, ABS_TOL * 1e3)
                })
            });
            if !depends {
                continue;
            }
            let path = self.in_exercise(&[Key::Name("variables")]);
            self.path_error(
                &path,
                "variables",
                format!(
                    "{what}: the answer depends on param '{name}', which is not in `variables`: grading would freeze it at its slider value ({}), so an answer with that number in its place is marked correct; add \"{name}\" to variables (or write {{{name}}} in the prompt, if the question is about its current value)",
                    crate::math::error::short(p.value)
                ),
            );
        }
    }

    /// The answer equals the solution's last formula, in every variant.
    fn solution_agrees(&mut self, ex: &Exercise, answer: &Expr, what: &str) {
        let Some(solution) = &ex.solution else { return };
        let Some((_, last)) = formula_spans(solution.en())
            .ok()
            .and_then(|f| f.last().cloned())
        else {
            return;
        };
        let variants: Vec<Option<crate::lesson::given::Instance>> = if self.data.is_empty() {
            vec![None]
        } else {
            self.data.iter().cloned().map(Some).collect()
        };
        for (k, d) in variants.iter().enumerate() {
            let written = d.as_ref().map_or_else(
                || last.to_string(),
                |d| d.render(last, crate::lesson::given::Written::Source),
            );
            let Ok(parsed) = parse(&written) else { return };
            let said = match &parsed.kind {
                ExprKind::Binary(BinOp::Eq, _, rhs) => (**rhs).clone(),
                _ => parsed,
            };
            let Ok(said) = self.defs.expand(&said) else {
                return;
            };
            let Some(x) = self.differ(ex, answer, &said, d.as_ref().map(|_| k)) else {
                continue;
            };
            let path = self.in_exercise(&[Key::Name("solution")]);
            let needle = format!("${last}$");
            let at = self.offset_in_or(&path, &needle);
            let variant = if d.is_some() {
                format!(", variant {k}")
            } else {
                String::new()
            };
            let message = format!(
                "{what}: the answer `{}` and the solution's last formula ${last}$ disagree{}{variant}: answer = {}, solution = {}; correct whichever is wrong (every right student would be marked wrong, or the solution teaches a mistake)",
                ex.answer.text,
                at_point(&x.at),
                x.left.inline(),
                x.right.inline()
            );
            match at {
                Some(o) => self.error_at(o, message),
                None => self.formula_error(&ex.answer, what, message),
            }
            return;
        }
    }

    /// A claim of the step whose one side is the answer, or a formula of the prompt, says
    /// what the answer is: its other side must equal the answer.
    fn claims_agree(&mut self, step: &Step, ex: &Exercise, answer: &Expr, what: &str) {
        let squash = |s: &str| s.chars().filter(|c| !c.is_whitespace()).collect::<String>();
        let mut asked: Vec<String> = vec![squash(&ex.answer.text)];
        for (_, f) in formula_spans(ex.prompt.en()).unwrap_or_default() {
            asked.push(squash(f));
        }
        for (i, c) in step.claims.iter().enumerate() {
            let Ok(e) = &c.claim.parsed else { continue };
            let ExprKind::Binary(BinOp::Eq, l, r) = &e.kind else {
                continue;
            };
            let side = |x: &Expr| squash(c.claim.text.get(x.span.start..x.span.end).unwrap_or(""));
            let other = if asked.contains(&side(l)) {
                r
            } else if asked.contains(&side(r)) {
                l
            } else {
                continue;
            };
            let Ok(other) = self.defs.expand(other) else {
                continue;
            };
            if let Some(x) = self.differ(ex, answer, &other, None) {
                self.formula_error(
                    &ex.answer,
                    what,
                    format!(
                        "the answer `{}` contradicts claim {} of the step, `{}`{}: answer = {}, claim = {}; correct whichever is wrong",
                        ex.answer.text,
                        i + 1,
                        c.claim.text,
                        at_point(&x.at),
                        x.left.inline(),
                        x.right.inline()
                    ),
                );
                return;
            }
        }
    }

    /// A rule equal to the answer, or to an earlier rule, can never fire.
    fn rules_can_fire(&mut self, ex: &Exercise, answer: &Expr, what: &str) {
        let whens: Vec<Option<Expr>> = ex
            .feedback
            .iter()
            .map(|r| self.defs.formula(&r.when).ok())
            .collect();
        for (i, r) in ex.feedback.iter().enumerate() {
            let Some(w) = &whens[i] else { continue };
            let rule = format!("{what} feedback rule {}", rule_name(ex, i));
            if self.differ(ex, answer, w, None).is_none() && self.evaluates(ex, w) {
                self.formula_error(
                    &r.when,
                    &rule,
                    "`when` equals the answer, so the rule can never fire (a right answer gets no feedback); write the mistake's formula".into(),
                );
                continue;
            }
            let earlier = (0..i).find(|&j| {
                whens[j]
                    .as_ref()
                    .is_some_and(|e| self.differ(ex, e, w, None).is_none() && self.evaluates(ex, w))
            });
            if let Some(j) = earlier {
                self.formula_error(
                    &r.when,
                    &rule,
                    format!(
                        "`when` equals that of rule {}, which is tried first, so this rule can never fire; merge the two or tell the mistakes apart",
                        rule_name(ex, j)
                    ),
                );
            }
        }
    }

    /// Whether `e` evaluates somewhere (an expression that never does is equal to nothing).
    fn evaluates(&self, ex: &Exercise, e: &Expr) -> bool {
        self.compare_envs(ex, None)
            .iter()
            .any(|env| eval(e, env).is_ok())
    }

    fn offset_in_or(&self, path: &[Key<'_>], needle: &str) -> Option<usize> {
        let span = self.doc.as_ref()?.span(path)?;
        let raw = self.loaded.source.text.get(span.clone())?;
        raw.find(needle).map(|i| span.start + i)
    }
}

/// ` at θ = 0.5` (nothing when the point has no names).
fn at_point(at: &str) -> String {
    if at.is_empty() {
        String::new()
    } else {
        format!(" at {at}")
    }
}

/// How messages name feedback rule `i` of `ex`: `'id'` when it has one, else its number.
pub(super) fn rule_name(ex: &Exercise, i: usize) -> String {
    match ex.feedback.get(i).and_then(|r| r.id.as_deref()) {
        Some(id) => format!("'{id}'"),
        None => (i + 1).to_string(),
    }
}
