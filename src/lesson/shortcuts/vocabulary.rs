//! What counts as a shortcut: the language split into an elementary vocabulary — numbers,
//! arithmetic on scalars, `sqrt`, the trigonometric functions and their inverses, `atan2`,
//! `exp`/`ln` and `inverse` (1/x) of numbers, `deg`/`rad`, and literals (`point`, `vector`, `quat(…)`, matrices,
//! `identity`, reading an `entry`) built from them — and everything else: every transform
//! builder and library function, and the products of vectors, matrices and quaternions
//! (see `check::operation`). A candidate the grader accepts is a shortcut when it uses
//! something of the second kind that the exercise does not declare.

use crate::check::forbid::uses;
use crate::expr::{Env, Expr, ExprKind, Type, eval};

/// The functions (canonical names) of the elementary vocabulary.
pub const ELEMENTARY: &[&str] = &[
    "sin", "cos", "tan", "cot", "asin", "acos", "atan", "atan2", "sqrt", "abs", "deg", "rad",
    "point", "vector", "vec3", "quat", "identity", "entry", "exp", "log", "inverse",
];

/// Functions elementary only on numbers: `exp`, `log` and `inverse` of a quaternion or a
/// matrix are library work (and `x^-1` of a matrix is its inverse).
const ON_NUMBERS_ONLY: &[&str] = &["exp", "log", "inverse"];

/// The non-elementary functions and operations `e` uses (operand types read in `env`),
/// each once, outer ones first.
pub fn non_elementary(e: &Expr, env: &Env) -> Vec<&'static str> {
    let mut out: Vec<&'static str> = uses(e, env)
        .into_iter()
        .filter(|n| !ELEMENTARY.contains(n))
        .collect();
    e.walk(&mut |node| {
        if let ExprKind::Call { name, args, .. } = &node.kind
            && let Some(f) = crate::check::forbid::canonical(name)
            && ON_NUMBERS_ONLY.contains(&f)
            && args
                .iter()
                .any(|a| eval(a, env).is_ok_and(|v| v.ty() != Type::Scalar))
            && !out.contains(&f)
        {
            out.push(f);
        }
        if let ExprKind::Binary(crate::expr::BinOp::Pow, base, _) = &node.kind
            && eval(base, env).is_ok_and(|v| v.ty() != Type::Scalar)
            && !out.contains(&"inverse")
            && uses(node, env).contains(&"inverse")
        {
            out.push("inverse");
        }
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::{Value, parse};
    use glam::DQuat;

    #[test]
    fn elementary_is_numbers_trigonometry_and_literals() {
        let env = Env::new()
            .with("q", Value::Quat(DQuat::IDENTITY))
            .with("x", Value::Scalar(0.5));
        let ne = |s: &str| non_elementary(&parse(s).unwrap(), &env);
        for fine in [
            "sqrt(2) * cos(x) + atan2(1, x)",
            "point(cos(x), sin(x), 0)",
            "quat(1, 2, 3, 4) / 2 - q",
            "[[1, 0, 0], [0, cos(x), -sin(x)], [0, sin(x), cos(x)]]",
            "exp(x) + ln(2) + deg(x)",
            "2 * q + q.w",
        ] {
            assert!(ne(fine).is_empty(), "{fine}: {:?}", ne(fine));
        }
        assert_eq!(ne("rot_x(x) * rot_y(x)"), ["mat4 * mat4", "rot_x", "rot_y"]);
        assert_eq!(ne("quat(0, 0, 1, 0) * q"), ["quat * quat"]);
        assert_eq!(ne("exp(q)"), ["exp"]);
        assert!(ne("inverse(x) + x^-1").is_empty(), "1/x is arithmetic");
        assert_eq!(ne("inverse(q)"), ["inverse"]);
        assert_eq!(ne("q^-1"), ["inverse"]);
        assert_eq!(ne("cross([1, 0, 0], [0, 1, 0])"), ["cross"]);
    }
}
