//! Which product `·` and `×` stand for, as the lecture writes them: between two vectors
//! or two quaternions `a·b` is the dot product, between two 3-vectors `a×b` the cross
//! product, and with a number on either side both are multiplication (`2·θ`, `3×3`).
//!
//! The parser reads `a·b` and `a×b` as [`BinOp::Mul`] when one side is surely a number
//! (a literal, `π`, a component `v.x`, a call such as `cos(θ)` or `dot(a, b)` that always
//! gives a number, or sums, products and powers of those); otherwise as [`BinOp::Dot`] or
//! [`BinOp::Cross`], which multiply when a side turns out to be a number as they are
//! evaluated (`t·v` with a number t). The formula printer writes `·` for a product only
//! where it reads back as one: next to a surely-number side; a product of two names
//! (`q1*q2`, a Hamilton product or a matrix product) keeps its `*`.

use super::ast::{BinOp, Expr, ExprKind};
use super::functions::lookup;

/// The functions every overload of which gives a number (by their own names; an alias
/// resolves to one of them).
const NUMBER_FUNCTIONS: &[&str] = &[
    "sin", "cos", "tan", "cot", "asin", "acos", "atan", "atan2", "sqrt", "abs", "deg", "rad",
    "dot", "norm", "det", "entry",
];

/// Whether `e` evaluates to a number whatever its variables hold (when it evaluates).
pub fn surely_number(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Number { .. } | ExprKind::Field(..) => true,
        // The constants no lesson may redefine (`e` may be a lesson's vector).
        ExprKind::Var(n) => n == "pi" || n == "tau",
        ExprKind::Neg(a) => surely_number(a),
        ExprKind::Binary(BinOp::Add | BinOp::Sub | BinOp::Mul, a, b) => {
            surely_number(a) && surely_number(b)
        }
        ExprKind::Binary(BinOp::Div | BinOp::Pow, a, _) => surely_number(a),
        ExprKind::Binary(..) | ExprKind::List(_) => false,
        // `x⁻¹` of a number is a number (and reads back as `inverse(x)`).
        ExprKind::Call { name, args, .. } if name == "inverse" && args.len() == 1 => {
            surely_number(&args[0])
        }
        ExprKind::Call { name, .. } => {
            lookup(name).is_some_and(|f| NUMBER_FUNCTIONS.contains(&f.name))
        }
    }
}

/// The operation `a·b` (`cross`: `a×b`) is read as.
pub fn product(cross: bool, a: &Expr, b: &Expr) -> BinOp {
    if surely_number(a) || surely_number(b) {
        BinOp::Mul
    } else if cross {
        BinOp::Cross
    } else {
        BinOp::Dot
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::args::Args;
    use crate::expr::functions::FUNCTIONS;
    use crate::expr::value::{Type, Value};
    use crate::expr::{Env, eval, parse};
    use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};

    fn sample(ty: Type) -> Value {
        match ty {
            Type::Scalar => Value::Scalar(0.5),
            Type::Vec3 => Value::Vec3(DVec3::new(0.3, -0.4, 0.5)),
            Type::Vec4 => Value::Vec4(DVec4::new(0.3, -0.4, 0.5, 1.0)),
            Type::Mat3 => Value::Mat3(DMat3::from_rotation_z(0.3)),
            Type::Mat4 => Value::Mat4(DMat4::from_rotation_z(0.3)),
            Type::Quat => Value::Quat(DQuat::from_rotation_z(0.3)),
            Type::Bool => Value::Bool(true),
        }
    }

    #[test]
    fn the_number_functions_give_numbers_for_every_overload() {
        for name in NUMBER_FUNCTIONS {
            let f = FUNCTIONS.iter().find(|f| f.name == *name).expect(name);
            for o in f.overloads {
                let args: Vec<Value> = o.params.iter().map(|p| sample(p.ty)).collect();
                let v = (o.call)(&Args(&args)).unwrap_or(Value::Scalar(1.0));
                assert_eq!(v.ty(), Type::Scalar, "{name}");
            }
        }
    }

    fn op(s: &str) -> BinOp {
        match parse(s).unwrap().kind {
            ExprKind::Binary(op, ..) => op,
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn the_dot_and_the_cross_read_as_the_lecture_writes_them() {
        assert_eq!(op("q1·q2"), BinOp::Dot);
        assert_eq!(op("a × x"), BinOp::Cross);
        assert_eq!(op("q1*q2"), BinOp::Mul);
        for mul in [
            "2⁻¹·θ",
            "2·θ",
            "cos(a)·v",
            "v·sin(t)",
            "3×3",
            "a.x·b",
            "(1 − 2)·q",
            "π·v",
        ] {
            assert_eq!(op(mul), BinOp::Mul, "{mul}");
        }
        let env = Env::new()
            .with("a", Value::Vec3(DVec3::new(1.0, 2.0, 3.0)))
            .with("x", Value::Vec3(DVec3::new(0.0, 1.0, 0.0)))
            .with("t", Value::Scalar(2.0))
            .with("q", Value::Quat(DQuat::from_xyzw(0.0, 0.0, 0.6, 0.8)));
        let v = |s: &str| eval(&parse(s).unwrap(), &env);
        assert_eq!(v("a·x"), Ok(Value::Scalar(2.0)));
        assert_eq!(v("a × x"), Ok(Value::Vec3(DVec3::new(-3.0, 0.0, 1.0))));
        assert_eq!(v("q·q"), v("dot(q, q)"));
        assert_eq!(v("t·a"), Ok(Value::Vec3(DVec3::new(2.0, 4.0, 6.0))));
        assert_eq!(v("a×t"), v("2*a"));
        let m = |s: &str| v(s).unwrap_err().message.en().to_string();
        assert!(m("q × q").contains("cross product"), "{}", m("q × q"));
        assert!(m("a·q").contains("dot product"), "{}", m("a·q"));
    }
}
