//! What a lesson's expressions can see: parameters (at chosen values or sampled), sampled
//! variables, and `defs` expanded in place.

use std::collections::BTreeMap;

use crate::check::{Domain, VarSpec};
use crate::expr::{Env, Expr, ExprError, ExprKind, Value};

use super::formula::Formula;
use super::schema::{Lesson, Param, VarDef, VarKind};

/// Longest chain of defs referring to defs.
const MAX_DEF_DEPTH: usize = 16;

/// The lesson's defs, each expanded so that it refers only to params, vars and constants.
#[derive(Debug, Clone, Default)]
pub struct Defs {
    expanded: BTreeMap<String, Expr>,
}

impl Defs {
    /// Expand every def; an error names the def and what is wrong (a parse error, a cycle).
    pub fn new(defs: &BTreeMap<String, Formula>) -> Result<Defs, (String, String)> {
        let mut out = Defs::default();
        for name in defs.keys() {
            out.visit(name, defs, &mut Vec::new())?;
        }
        Ok(out)
    }

    /// Expand `name` after the defs it refers to (depth first), detecting cycles.
    fn visit(
        &mut self,
        name: &str,
        defs: &BTreeMap<String, Formula>,
        stack: &mut Vec<String>,
    ) -> Result<(), (String, String)> {
        if self.expanded.contains_key(name) {
            return Ok(());
        }
        if stack.iter().any(|s| s == name) {
            stack.push(name.to_string());
            let cycle = stack.join(" → ");
            return Err((
                stack[0].clone(),
                format!("defs refer to each other in a cycle: {cycle}"),
            ));
        }
        if stack.len() >= MAX_DEF_DEPTH {
            return Err((
                name.to_string(),
                format!("defs are nested more than {MAX_DEF_DEPTH} deep"),
            ));
        }
        let Some(parsed) = defs.get(name).map(|f| &f.parsed) else {
            return Ok(());
        };
        let parsed = parsed
            .as_ref()
            .map_err(|e| (name.to_string(), e.message.clone()))?;
        stack.push(name.to_string());
        for (dep, _) in parsed.variables() {
            if defs.contains_key(&dep) {
                self.visit(&dep, defs, stack)?;
            }
        }
        stack.pop();
        let e = self.expand(parsed);
        self.expanded.insert(name.to_string(), e);
        Ok(())
    }

    /// `e` with every def name replaced by its expansion.
    pub fn expand(&self, e: &Expr) -> Expr {
        substitute(e, &|name| self.expanded.get(name).cloned())
    }

    /// A formula's parse, expanded.
    pub fn formula(&self, f: &Formula) -> Result<Expr, ExprError> {
        f.parsed
            .as_ref()
            .map(|e| self.expand(e))
            .map_err(Clone::clone)
    }

    pub fn contains(&self, name: &str) -> bool {
        self.expanded.contains_key(name)
    }
}

/// A copy of `e` where each variable that `f` maps is replaced by what it returns.
fn substitute(e: &Expr, f: &dyn Fn(&str) -> Option<Expr>) -> Expr {
    e.rewrite(&mut |n| match &n.kind {
        ExprKind::Var(name) => f(name),
        _ => None,
    })
}

/// The params at their starting values, as shown (degrees for `unit = "deg"`).
pub fn default_values(lesson: &Lesson) -> Vec<f64> {
    lesson.params.iter().map(|p| p.value).collect()
}

/// An environment with every param at `shown[i]` (converted to radians where the unit is deg).
pub fn param_env(params: &[Param], shown: &[f64]) -> Env {
    let mut env = Env::new();
    for (p, v) in params.iter().zip(shown) {
        env.set(p.name.clone(), Value::Scalar(p.to_expr_value(*v)));
    }
    env
}

/// The sampling domain of a param (in the units expressions see).
pub fn param_domain(p: &Param) -> Domain {
    Domain::Scalar {
        lo: p.to_expr_value(p.min),
        hi: p.to_expr_value(p.max),
    }
}

/// The sampling domain of a var; scalars without a range use [-π, π].
pub fn var_domain(v: &VarDef) -> Domain {
    let [lo, hi] = v
        .range
        .unwrap_or([-std::f64::consts::PI, std::f64::consts::PI]);
    match v.kind {
        VarKind::Scalar => Domain::Scalar { lo, hi },
        VarKind::Vec3 => Domain::Vec3 { lo, hi },
        VarKind::UnitVec3 => Domain::UnitVec3,
        VarKind::UnitQuat => Domain::UnitQuat,
    }
}

/// Every param and var as a sampled variable.
pub fn all_variables(lesson: &Lesson) -> Vec<VarSpec> {
    let params = lesson.params.iter().map(|p| VarSpec {
        name: p.name.clone(),
        domain: param_domain(p),
    });
    let vars = lesson.vars.iter().map(|(n, v)| VarSpec {
        name: n.clone(),
        domain: var_domain(v),
    });
    params.chain(vars).collect()
}

/// The sampled variables named (params or vars), for a formula exercise.
pub fn variables_named(lesson: &Lesson, names: &[String]) -> Vec<VarSpec> {
    all_variables(lesson)
        .into_iter()
        .filter(|v| names.contains(&v.name))
        .collect()
}

/// Environments with each param at its min and at its max in turn (others at their start).
pub fn extremes(lesson: &Lesson) -> Vec<Env> {
    let base = default_values(lesson);
    let mut out = vec![param_env(&lesson.params, &base)];
    for (i, p) in lesson.params.iter().enumerate() {
        for v in [p.min, p.max] {
            let mut shown = base.clone();
            shown[i] = v;
            out.push(param_env(&lesson.params, &shown));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn defs(pairs: &[(&str, &str)]) -> BTreeMap<String, Formula> {
        pairs
            .iter()
            .map(|(n, t)| (n.to_string(), Formula::new(t)))
            .collect()
    }

    #[test]
    fn defs_expand_in_place() {
        let d = Defs::new(&defs(&[("R", "rot_z(theta)"), ("P", "R * point(1, 0, 0)")])).unwrap();
        let e = d.formula(&Formula::new("P")).unwrap();
        assert_eq!(crate::expr::print(&e), "rot_z(θ) * point(1, 0, 0)");
    }

    #[test]
    fn cycles_are_reported() {
        let err = Defs::new(&defs(&[("a", "b + 1"), ("b", "a * 2")])).unwrap_err();
        assert!(err.1.contains("cycle"), "{}", err.1);
        let err = Defs::new(&defs(&[("a", "a")])).unwrap_err();
        assert!(err.1.contains("a → a"), "{}", err.1);
    }
}
