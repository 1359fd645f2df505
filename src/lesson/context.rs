//! What a lesson's expressions can see: parameters (at chosen values or sampled), sampled
//! variables, and `defs` expanded in place.

use std::collections::BTreeMap;

use crate::check::{Domain, VarSpec};
use crate::expr::{Env, Expr, ExprError, ExprKind, Value};

use super::formula::Formula;
use super::given::{Drawn, Instance, number_text};
use super::schema::{Lesson, Param, Unit, VarDef, VarKind};

/// Longest chain of defs referring to defs.
const MAX_DEF_DEPTH: usize = 16;

/// The seed formula answers are sampled with: fixed, so a verdict never depends on luck.
pub const JUDGE_SEED: u64 = 0x6a6d_6261_6c21;

/// Most syntax-tree nodes the expanded defs may have together, and any one expression
/// after expansion. Each use of a def copies its expansion, so defs that use other defs
/// many times over multiply (16 defs, each using the one before 8 times, would be 8^16
/// nodes); past this a lesson is refused instead of filling memory (about 10 MB of tree).
/// The shipped lessons' defs expand to at most 260 nodes together, 80 for one def.
pub const MAX_EXPANDED_NODES: usize = 50_000;

/// The lesson's defs, each expanded so that it refers only to params, vars and constants.
#[derive(Debug, Clone, Default)]
pub struct Defs {
    expanded: BTreeMap<String, Expr>,
    /// Nodes of each expansion.
    sizes: BTreeMap<String, usize>,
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
            .map_err(|e| (name.to_string(), e.message.en().to_string()))?;
        stack.push(name.to_string());
        for (dep, _) in parsed.variables() {
            if defs.contains_key(&dep) {
                self.visit(&dep, defs, stack)?;
            }
        }
        stack.pop();
        let size = self.expanded_size(parsed);
        let total = self.sizes.values().fold(size, |t, s| t.saturating_add(*s));
        if total > MAX_EXPANDED_NODES {
            return Err((
                name.to_string(),
                format!(
                    "the defs would expand to {} syntax-tree nodes, more than the {MAX_EXPANDED_NODES} allowed (each use of a def copies it: use defs that use other defs fewer times)",
                    count(total)
                ),
            ));
        }
        let e = substitute(parsed, &|name| self.expanded.get(name).cloned());
        self.expanded.insert(name.to_string(), e);
        self.sizes.insert(name.to_string(), size);
        Ok(())
    }

    /// Nodes of `e` once every def in it is expanded (saturating; counted, not built).
    fn expanded_size(&self, e: &Expr) -> usize {
        let mut n = 0usize;
        e.walk(&mut |node| {
            let add = match &node.kind {
                ExprKind::Var(name) => self.sizes.get(name).copied().unwrap_or(1),
                _ => 1,
            };
            n = n.saturating_add(add);
        });
        n
    }

    /// `e` with every def name replaced by its expansion; an error, not the expansion,
    /// when that would have more than [`MAX_EXPANDED_NODES`] nodes.
    pub fn expand(&self, e: &Expr) -> Result<Expr, ExprError> {
        let size = self.expanded_size(e);
        if size > MAX_EXPANDED_NODES {
            return Err(ExprError::new(
                crate::text::Said::same(format!(
                    "with its defs expanded the expression has {} syntax-tree nodes, more than the {MAX_EXPANDED_NODES} allowed",
                    count(size)
                )),
                e.span,
            ));
        }
        Ok(substitute(e, &|name| self.expanded.get(name).cloned()))
    }

    /// A formula's parse, expanded.
    pub fn formula(&self, f: &Formula) -> Result<Expr, ExprError> {
        f.parsed
            .as_ref()
            .map_err(Clone::clone)
            .and_then(|e| self.expand(e))
    }

    pub fn contains(&self, name: &str) -> bool {
        self.expanded.contains_key(name)
    }

    /// The defs' names.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.expanded.keys().map(String::as_str)
    }
}

/// A node count for a message: exact up to a million, then like `2.8e14`.
fn count(n: usize) -> String {
    if n < 1_000_000 {
        n.to_string()
    } else if n == usize::MAX {
        format!("more than {:.1e}", n as f64)
    } else {
        format!("{:.1e}", n as f64)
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

/// Every name a lesson's expressions may read, with a value of its type: the params at
/// their starting values, each var sampled once (with the judge's seed) and the exercise's
/// data `data`. `forbid`'s operations read operand types here (see
/// `check::options::type_env`, which the judge calls with its own names).
pub fn sample_env(lesson: &Lesson, data: &super::given::Instance) -> Env {
    let params = param_env(&lesson.params, &default_values(lesson));
    let vars: Vec<VarSpec> = all_variables(lesson)
        .into_iter()
        .filter(|v| !lesson.params.iter().any(|p| p.name == v.name))
        .collect();
    data.env(&crate::check::options::type_env(&params, &vars, JUDGE_SEED))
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

/// The params' values as drawn data (the lesson's params beside an exercise's own).
impl Instance {
    /// These data and the lesson's params at the values `shown` (in the params' units), so
    /// that a text about the live parameters writes their current values (`{theta}` is
    /// `60°`); a drawn value of the same name wins.
    pub fn with_params(&self, params: &[Param], shown: &[f64]) -> Instance {
        let mut values: BTreeMap<String, Drawn> = params
            .iter()
            .zip(shown)
            .map(|(p, &v)| {
                let deg = p.unit == Unit::Deg;
                let text = number_text((v * 1e6).round() / 1e6);
                (
                    p.name.clone(),
                    Drawn {
                        value: Value::Scalar(p.to_expr_value(v)),
                        shown: if deg {
                            format!("{text}°")
                        } else {
                            text.clone()
                        },
                        source: if deg { format!("{text}deg") } else { text },
                    },
                )
            })
            .collect();
        values.extend(self.values.clone());
        Instance { values }
    }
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
    fn defs_that_multiply_are_refused_by_size_not_built() {
        // 16 defs, each using the one before 8 times: 8^16 nodes if expanded by copying.
        let mut pairs = vec![("d0".to_string(), "theta".to_string())];
        for i in 1..16 {
            let uses = vec![format!("d{}", i - 1); 8].join(" + ");
            pairs.push((format!("d{i}"), uses));
        }
        let pairs: Vec<(&str, &str)> = pairs
            .iter()
            .map(|(n, t)| (n.as_str(), t.as_str()))
            .collect();
        let (name, msg) = Defs::new(&defs(&pairs)).unwrap_err();
        assert_eq!(name, "d5");
        assert!(msg.starts_with("the defs would expand to "), "{msg}");
        assert!(msg.contains("more than the 50000 allowed"), "{msg}");
        // Under the budget together, but an expression using a large def many times is refused.
        let d = Defs::new(&defs(&pairs[..5])).unwrap();
        let many = vec!["d4"; 40].join(", ");
        let err = d.formula(&Formula::new(&format!("[{many}]"))).unwrap_err();
        assert!(
            err.message.en().contains("more than the 50000 allowed"),
            "{}",
            err.message.en()
        );
        assert!(d.formula(&Formula::new("d4 + 1")).is_ok());
    }

    #[test]
    fn cycles_are_reported() {
        let err = Defs::new(&defs(&[("a", "b + 1"), ("b", "a * 2")])).unwrap_err();
        assert!(err.1.contains("cycle"), "{}", err.1);
        let err = Defs::new(&defs(&[("a", "a")])).unwrap_err();
        assert!(err.1.contains("a → a"), "{}", err.1);
    }
}
