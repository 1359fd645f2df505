//! Functions and operations an exercise does not take in its answer: the ones it asks the
//! student to build (STACK's "forbidden words"). A name is matched after resolution, so an
//! alias (`H_xy` for `shear_xy`) and the notation that stands for a function (`M⁻¹` and
//! `M^-1` for `inverse`, `Mᵀ` for `transpose`, `√x` for `sqrt`, `|v|` for `abs`, and `abs`
//! of a vector or quaternion for `norm`) count as it; an operation (`"quat * quat"`, see [`super::operation`]) is matched on the parsed
//! operator and the types its operands have, however the product is written.
//!
//! [`forbidden_uses`] is the one question every tool of the student asks (the answer box,
//! the grid, the scratchpad): "does this expression use what the exercise refuses?".

use super::operation::{self, OPERATIONS};
use crate::expr::functions::lookup;
use crate::expr::{BinOp, Env, Expr, ExprKind, Type, eval};
use crate::text::Said;

/// The canonical name of a function of the table, for one named by an alias or itself.
pub fn canonical(name: &str) -> Option<&'static str> {
    lookup(name).map(|f| f.name)
}

/// What a `forbid`, `allow` or `teaches` entry names, canonically: a function (by its
/// canonical name) or the operations it names (`"mat * mat"` is both matrix products);
/// `None` when it names nothing the language has.
pub fn entry_names(entry: &str) -> Option<Vec<&'static str>> {
    canonical(entry)
        .map(|f| vec![f])
        .or_else(|| operation::named(entry))
}

/// The forbidden functions and operations `e` uses, by canonical name, each once, outer
/// ones first (in the order of [`Expr::walk`]). `forbidden` holds canonical names (see [`entry_names`]); `env` gives every
/// name `e` may read a value of its type (the exercise's fixed names and one sample of its
/// variables), from which a product's operand types are read. Without an operation among
/// `forbidden` nothing is evaluated.
pub fn forbidden_uses(e: &Expr, forbidden: &[String], env: &Env) -> Vec<&'static str> {
    // Operations, and `norm` (which `abs` of a vector computes), need the operand types.
    let typed = forbidden
        .iter()
        .any(|f| operation::by_name(f).is_some() || f == "norm");
    let mut found: Vec<&'static str> = Vec::new();
    for name in uses_in(e, typed.then_some(env)) {
        if forbidden.iter().any(|f| f == name) {
            found.push(name);
        }
    }
    found
}

/// Every function (by canonical name) and operation (see [`OPERATIONS`]) `e` uses, each once,
/// outer ones first, with operand types read in `env`.
pub fn uses(e: &Expr, env: &Env) -> Vec<&'static str> {
    uses_in(e, Some(env))
}

/// [`uses`]; without an environment, functions only.
fn uses_in(e: &Expr, env: Option<&Env>) -> Vec<&'static str> {
    let mut found: Vec<&'static str> = Vec::new();
    let mut add = |name: &'static str| {
        if !found.contains(&name) {
            found.push(name);
        }
    };
    e.walk(&mut |node| {
        match &node.kind {
            ExprKind::Call { name, args, .. } => {
                if let Some(f) = canonical(name) {
                    add(f);
                }
                // `abs` of a vector or quaternion (`|v|`) is its length: `norm` however written.
                if canonical(name) == Some("abs")
                    && let (Some(env), [arg]) = (env, args.as_slice())
                    && eval(arg, env).is_ok_and(|v| v.ty() != Type::Scalar)
                {
                    add("norm");
                }
            }
            // `x^-1` is the inverse too.
            ExprKind::Binary(BinOp::Pow, _, exponent) if is_minus_one(exponent) => {
                add("inverse");
            }
            _ => {}
        }
        if let Some(op) = env.and_then(|env| operation::of_node(node, env)) {
            add(op.name);
        }
    });
    found
}

fn is_minus_one(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Neg(inner) => {
            matches!(inner.kind, ExprKind::Number { value, degrees: false, .. } if value == 1.0)
        }
        ExprKind::Number { value, .. } => *value == -1.0,
        _ => false,
    }
}

/// Why an answer that uses `names` is not graded, naming what each computes so that the
/// student knows what to write out instead.
pub fn not_graded(names: &[&str]) -> Said {
    let each = Said::from_fn(|lang| {
        names
            .iter()
            .map(
                |n| match (lookup(n), OPERATIONS.iter().find(|o| o.name == *n)) {
                    (Some(f), _) => format!("{n} ({})", f.doc.get(lang)),
                    (None, Some(o)) => format!("{n} ({})", o.doc.get(lang)),
                    (None, None) => (*n).to_string(),
                },
            )
            .collect::<Vec<_>>()
            .join(", ")
    });
    crate::expr::say::say(crate::text::check::NOT_GRADED, &[], &[("names", &each)])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;

    fn uses(s: &str, forbidden: &[&str]) -> Vec<&'static str> {
        let f: Vec<String> = forbidden.iter().map(|s| s.to_string()).collect();
        forbidden_uses(&parse(s).unwrap(), &f, &Env::new())
    }

    #[test]
    fn operations_are_matched_by_operand_types_however_written() {
        use crate::expr::Value;
        use glam::{DMat4, DQuat, DVec3};
        let env = Env::new()
            .with("p", Value::Quat(DQuat::IDENTITY))
            .with("q", Value::Quat(DQuat::from_xyzw(0.0, 0.0, 0.6, 0.8)))
            .with("m", Value::Vec3(DVec3::new(1.0, 2.0, 3.0)))
            .with("A", Value::Mat4(DMat4::IDENTITY));
        let forbid = |s: &str, f: &[&str]| {
            let f: Vec<String> = f
                .iter()
                .flat_map(|e| entry_names(e).unwrap())
                .map(str::to_string)
                .collect();
            forbidden_uses(&parse(s).unwrap(), &f, &env)
        };
        for product in [
            "p * q",
            "2i * 3j",
            "quat(m, 0) * quat(m, 0)",
            "(2i)*j",
            "q^2",
            "2 * (p * q)",
        ] {
            assert_eq!(
                forbid(product, &["quat * quat"]),
                ["quat * quat"],
                "{product}"
            );
        }
        for fine in ["2 * q", "q / 2", "p + q", "-q", "q.w * q.x", "cross(m, m)"] {
            assert!(forbid(fine, &["quat * quat"]).is_empty(), "{fine}");
        }
        assert_eq!(forbid("A * rot_x(1)", &["mat * mat"]), ["mat4 * mat4"]);
        assert_eq!(
            forbid("A * point(1, 2, 3)", &["mat4 * vec4"]),
            ["mat4 * vec4"]
        );
        assert!(forbid("A * point(1, 2, 3)", &["mat * mat"]).is_empty());
        // The length of a vector or quaternion is `norm`, also written as `abs` or |…|.
        for length in ["abs(q)", "abs(p + q) / 2", "|m|", "norm(m)"] {
            assert_eq!(forbid(length, &["norm"]), ["norm"], "{length}");
        }
        assert!(
            forbid("abs(q.w)", &["norm"]).is_empty(),
            "|x| of a number is fine"
        );
        // Functions still by name, beside operations.
        assert_eq!(
            forbid("conj(p) * q", &["conj", "quat * quat"]),
            ["quat * quat", "conj"]
        );
        assert!(entry_names("quaternion product").is_none());
    }

    #[test]
    fn names_aliases_and_notation_count_as_the_function() {
        assert_eq!(uses("shear_xy(60deg)", &["shear_xy"]), ["shear_xy"]);
        assert_eq!(uses("H_xy(60deg) * Hxy(1)", &["shear_xy"]), ["shear_xy"]);
        for inverse in ["inverse(M)", "inv(M)", "M⁻¹", "M^-1", "M^(-1)"] {
            assert_eq!(uses(inverse, &["inverse"]), ["inverse"], "{inverse}");
        }
        assert_eq!(uses("Mᵀ * M^T", &["transpose"]), ["transpose"]);
        assert_eq!(uses("√2 + |v|", &["sqrt", "abs"]), ["sqrt", "abs"]);
        // Other functions and other powers are fine.
        assert!(uses("rot_z(theta) * M^2 * M^-2", &["inverse", "shear_xy"]).is_empty());
        assert!(uses("[[1, cot(theta)], [0, 1]]", &["shear_xy"]).is_empty());
    }

    #[test]
    fn the_message_says_what_to_write_out() {
        let said = not_graded(&["shear_xy"]);
        let m = said.en();
        assert!(m.starts_with("Not graded"), "{m}");
        let ko = said.get(crate::text::Lang::Ko);
        assert!(
            ko.starts_with("채점하지 않음") && ko.contains("shear_xy"),
            "{ko}"
        );
        assert!(m.contains("shear_xy (H_xy(θ): x' = x + y·cot θ)"), "{m}");
        let product = not_graded(&["quat * quat"]);
        assert!(
            product
                .en()
                .contains("quat * quat (the Hamilton product of two quaternions)"),
            "{}",
            product.en()
        );
        assert!(product.get(crate::text::Lang::Ko).contains("해밀턴 곱"));
        let inverse = not_graded(&["inverse"]);
        let ko = inverse.get(crate::text::Lang::Ko);
        assert!(ko.contains("inverse (행렬의 역행렬 M⁻¹"), "{ko}");
    }
}
