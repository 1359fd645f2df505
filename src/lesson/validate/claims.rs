//! Claims hold at 32 samples of the params and vars.

use super::*;
use crate::check::sample::{describe_point, points};
use crate::expr::{Env, ExprKind, Value, eval};
use crate::lesson::context::all_variables;
use crate::lesson::formula::Formula;

/// What a claim must look like.
const CLAIM_SHAPE: &str =
    "a claim is an equation `lhs == rhs` or an inequality (`!=`, `<`, `<=`, `>`, `>=`)";

impl Checker<'_> {
    /// A claim is `lhs == rhs` and holds at every one of ≥ 32 samples of params and vars.
    pub(super) fn claim(&mut self, f: &Formula, what: &str) {
        if !self.known_names(f, what, true) || !self.evaluate {
            return;
        }
        let Ok(e) = self.defs.formula(f) else { return };
        let ExprKind::Binary(op, lhs, rhs) = &e.kind else {
            self.formula_error(f, what, CLAIM_SHAPE.into());
            return;
        };
        if !op.is_comparison() {
            self.formula_error(f, what, CLAIM_SHAPE.into());
            return;
        }
        let vars = all_variables(self.lesson);
        let mut valid = 0;
        let mut last_error = None;
        for (k, env) in points(&Env::new(), &vars, CLAIM_ATTEMPTS, SEED)
            .into_iter()
            .enumerate()
        {
            if valid >= CLAIM_SAMPLES {
                break;
            }
            // In an exercise's texts a formula may read its data: each sample with a variant.
            let env = match self.data.get(k % self.data.len().max(1)) {
                Some(d) => d.env(&env),
                None => env,
            };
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
                .map(|m| format!(" (last: {})", m.en()))
                .unwrap_or_default();
            self.formula_error(
                f,
                what,
                format!("could be evaluated at only {valid} of {CLAIM_ATTEMPTS} samples; it needs {CLAIM_SAMPLES}{why}"),
            );
        }
    }
}
