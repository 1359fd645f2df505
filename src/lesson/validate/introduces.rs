//! `introduces`: no lesson uses what a later lesson proves. A lesson names what it defines
//! and justifies first (`introduces = ["conj", "inverse", "quat * quat"]`); a lesson whose
//! step formulas (`$…$` in titles and prose, shown values, claims, wireframes, explorers)
//! use what only a lesson outside its transitive prerequisites introduces is refused,
//! unless the step, claim or shown value says why with `forward = "…"`. A function that
//! also takes other values is named with its quaternion argument: `inverse(quat)` is the
//! inverse of a quaternion, not of a matrix (lessons before the quaternions invert matrices).

use std::collections::BTreeSet;

use super::*;
use crate::check::sample::points;
use crate::expr::functions::lookup;
use crate::expr::{BinOp, Env, Expr, ExprKind, Value, eval};
use crate::lesson::context::all_variables;
use crate::lesson::schema::Step;

/// The feature name of the product of two quaternions (a `*` whose sides are both quats).
pub const QUAT_PRODUCT: &str = "quat * quat";
/// What a function name is followed by to mean its calls with a quaternion argument.
const WITH_QUAT: &str = "(quat)";

/// What every lesson of `lessons` uses before a lesson it depends on introduces it, and
/// `introduces` entries that are neither a function nor [`QUAT_PRODUCT`].
pub fn check(lessons: &[Loaded]) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for l in lessons {
        for name in &l.lesson.introduces {
            let function = name.strip_suffix(WITH_QUAT).unwrap_or(name);
            if name != QUAT_PRODUCT && lookup(function).is_none() {
                out.push(at_text(
                    l,
                    &format!("\"{name}\""),
                    format!(
                        "introduces '{name}': neither a function (`conj`, or `inverse{WITH_QUAT}` \
                         for its calls on a quaternion) nor \"{QUAT_PRODUCT}\""
                    ),
                ));
            }
        }
    }
    for l in lessons {
        let known = known_to(l, lessons);
        // What another lesson introduces and this one may not use: feature → lesson id.
        let later: Vec<(String, &str)> = lessons
            .iter()
            .flat_map(|o| {
                o.lesson
                    .introduces
                    .iter()
                    .map(|f| (canonical(f), o.lesson.id.as_str()))
            })
            .filter(|(f, _)| !known.contains(f))
            .collect();
        if later.is_empty() {
            continue;
        }
        let env = sample_env(&l.lesson);
        let defs = Defs::new(&l.lesson.defs).ok();
        for step in &l.lesson.steps {
            if step.forward.is_some() {
                continue;
            }
            for (what, expr, at) in step_formulas(step, defs.as_ref()) {
                let mut used = BTreeSet::new();
                uses(&expr, env.as_ref(), &mut used);
                let found: Vec<String> = later
                    .iter()
                    .filter(|(feature, _)| used.contains(feature))
                    .map(|(feature, by)| format!("'{feature}' (introduced by '{by}')"))
                    .collect();
                if !found.is_empty() {
                    out.push(at_text(
                        l,
                        &at,
                        format!(
                            "step '{}', {what}: uses {}, which no lesson among this lesson's \
                             prerequisites introduces (move the derivation earlier, add the \
                             prerequisite, or mark the use with forward = \"why\")",
                            step.id,
                            found.join(", ")
                        ),
                    ));
                }
            }
        }
    }
    out
}

/// The canonical name of a feature (a function's own name for an alias).
fn canonical(feature: &str) -> String {
    let (function, suffix) = match feature.strip_suffix(WITH_QUAT) {
        Some(f) => (f, WITH_QUAT),
        None => (feature, ""),
    };
    lookup(function).map_or_else(|| feature.to_string(), |f| format!("{}{suffix}", f.name))
}

/// What `l` may use: its own introduces and those of its transitive prerequisites.
fn known_to(l: &Loaded, lessons: &[Loaded]) -> BTreeSet<String> {
    let mut seen = BTreeSet::from([l.lesson.id.clone()]);
    let mut todo = l.lesson.prerequisites.clone();
    while let Some(id) = todo.pop() {
        if seen.insert(id.clone())
            && let Some(p) = lessons.iter().find(|o| o.lesson.id == id)
        {
            todo.extend(p.lesson.prerequisites.iter().cloned());
        }
    }
    lessons
        .iter()
        .filter(|o| seen.contains(&o.lesson.id))
        .flat_map(|o| o.lesson.introduces.iter().map(|f| canonical(f)))
        .collect()
}

/// One sample of the lesson's params and vars, to tell a quaternion product from others.
fn sample_env(lesson: &Lesson) -> Option<Env> {
    points(&Env::new(), &all_variables(lesson), 1, SEED)
        .into_iter()
        .next()
}

/// A step's formulas, with defs expanded: (what it is, the expression, text to point at).
fn step_formulas(step: &Step, defs: Option<&Defs>) -> Vec<(String, Expr, String)> {
    let expand = |e: &Expr| defs.map_or(Some(e.clone()), |d| d.expand(e).ok());
    let mut out = Vec::new();
    let mut formula = |what: String, f: &Formula| {
        if let Ok(e) = &f.parsed
            && let Some(e) = expand(e)
        {
            out.push((what, e, f.text.clone()));
        }
    };
    for s in &step.show {
        if s.forward.is_none() {
            formula("a shown value".into(), &s.expr);
        }
    }
    for c in &step.claims {
        if c.forward.is_none() {
            formula("a claim".into(), &c.claim);
        }
    }
    if let Some(w) = &step.wireframe {
        formula("the wireframe".into(), &w.transform);
        for f in w
            .ghost_at
            .iter()
            .chain(w.rotation_axis.iter().flatten())
            .chain(&w.pivot)
        {
            formula("the wireframe".into(), f);
        }
    }
    if let Some(x) = &step.explorer {
        for f in x.keys.iter().chain(std::iter::once(&x.point)) {
            formula("the explorer".into(), f);
        }
    }
    for t in [&step.title, &step.text] {
        for s in t.all() {
            for (_, src) in formula_spans(s).unwrap_or_default() {
                if let Ok(e) = parse(src)
                    && let Some(e) = expand(&e)
                {
                    out.push(("the text".into(), e, src.to_string()));
                }
            }
        }
    }
    out
}

/// The functions `e` calls (canonical names) and, when `env` tells, the calls with a
/// quaternion argument (`inverse(quat)`) and the product of two quaternions.
fn uses(e: &Expr, env: Option<&Env>, out: &mut BTreeSet<String>) {
    let is_quat = |x: &Expr| env.is_some_and(|env| matches!(eval(x, env), Ok(Value::Quat(_))));
    match &e.kind {
        ExprKind::Call { name, args, .. } => {
            out.insert(canonical(name));
            if args.iter().any(is_quat) {
                out.insert(canonical(&format!("{name}{WITH_QUAT}")));
            }
            args.iter().for_each(|a| uses(a, env, out));
        }
        ExprKind::Binary(op, l, r) => {
            if *op == BinOp::Mul && is_quat(l) && is_quat(r) {
                out.insert(QUAT_PRODUCT.into());
            }
            uses(l, env, out);
            uses(r, env, out);
        }
        ExprKind::Neg(x) | ExprKind::Field(x, _) => uses(x, env, out),
        ExprKind::List(items) => items.iter().for_each(|a| uses(a, env, out)),
        ExprKind::Number { .. } | ExprKind::Var(_) => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::load::{Source, parse as parse_lesson};

    fn lesson(id: &str, order: u32, head: &str, step: &str) -> Loaded {
        let text = format!(
            "format_version = 1\nid = \"{id}\"\ntitle = \"{id}\"\norder = {order}\n{head}\n\
             [vars]\nq = {{ kind = \"unit_quat\" }}\n\n[[steps]]\nid = \"s\"\ntitle = \"s\"\n{step}\n"
        );
        let source = Source {
            path: format!("{id}.toml"),
            text,
        };
        let lesson = parse_lesson(&source).expect("a lesson");
        Loaded { source, lesson }
    }

    fn base() -> Loaded {
        lesson(
            "base",
            1,
            "introduces = [\"conj\", \"quat * quat\"]",
            "text = \"The conjugate $conj(q)$.\"",
        )
    }

    #[test]
    fn a_lesson_may_use_what_its_prerequisites_introduce() {
        let later = lesson(
            "later",
            2,
            "prerequisites = [\"base\"]",
            "text = \"$q * conj(q)$\"\nclaims = [{ claim = \"q * conj(q) == quat(0, 0, 0, 1)\" }]",
        );
        assert_eq!(check(&[base(), later]), vec![]);
    }

    #[test]
    fn a_lesson_is_refused_when_it_uses_what_a_lesson_it_does_not_depend_on_introduces() {
        let early = lesson(
            "early",
            0,
            "",
            "text = \"Turn by $q * q$.\"\nclaims = [{ claim = \"conj(conj(q)) == q\" }]",
        );
        let found = check(&[base(), early]);
        let messages: Vec<&str> = found.iter().map(|d| d.message.as_str()).collect();
        assert_eq!(found.len(), 2, "{messages:?}");
        assert!(messages.iter().any(|m| m.contains("uses 'quat * quat'")));
        assert!(
            messages
                .iter()
                .any(|m| m.contains("uses 'conj' (introduced by 'base')"))
        );
    }

    #[test]
    fn a_product_of_numbers_or_a_scaled_quaternion_is_no_quaternion_product() {
        let early = lesson("early", 0, "", "text = \"$2 * q$ and $2 * 3$\"");
        assert_eq!(check(&[base(), early]), vec![]);
    }

    #[test]
    fn a_function_named_with_quat_counts_only_its_calls_on_a_quaternion() {
        let base = lesson(
            "base",
            1,
            "introduces = [\"inverse(quat)\"]",
            "text = \"$inverse(q)$\"",
        );
        let matrices = lesson("matrices", 0, "", "text = \"$inverse(identity(3))$\"");
        assert_eq!(check(&[base.clone(), matrices]), vec![]);
        let quats = lesson("quats", 0, "", "text = \"$inverse(q)$\"");
        let found = check(&[base, quats]);
        assert_eq!(found.len(), 1);
        assert!(found[0].message.contains("'inverse(quat)'"));
    }

    #[test]
    fn a_use_marked_forward_is_accepted() {
        let early = lesson(
            "early",
            0,
            "",
            "text = \"x\"\nclaims = [{ claim = \"conj(conj(q)) == q\", forward = \"previewed\" }]",
        );
        assert_eq!(check(&[base(), early.clone()]), vec![]);
        let whole_step = lesson(
            "early",
            0,
            "",
            "forward = \"a preview\"\ntext = \"$conj(q)$\"",
        );
        assert_eq!(check(&[base(), whole_step]), vec![]);
    }

    #[test]
    fn an_introduced_name_must_be_a_function_or_the_quaternion_product() {
        let odd = lesson("odd", 3, "introduces = [\"conjj\"]", "text = \"x\"");
        let found = check(&[odd]);
        assert_eq!(found.len(), 1);
        assert!(found[0].message.contains("neither a function"));
    }
}
