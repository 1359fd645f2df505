//! The operations of the language on their operand types, as `forbid`, `allow` and the
//! shortcut search name them: `"quat * quat"` is the Hamilton product however it is written
//! (`p * q`, `p q`, `q^2`), matched on the parsed operator and the types of its operands,
//! never on the characters typed. A notation that parses to another operator (issue 23's
//! `·` and `×` between vectors) is one more row of [`OPERATIONS`], named as the function it
//! computes (`"dot"`, `"cross"`), so that forbidding the function forbids its glyph too.

use crate::expr::{BinOp, Env, Expr, ExprKind, Type, eval};
use crate::text::Msg;

/// One operation: an operator on two operand types, its name and what it computes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Operation {
    /// How `forbid`, `allow` and reports write it: `"quat * quat"`.
    pub name: &'static str,
    pub op: BinOp,
    pub left: Type,
    pub right: Type,
    /// What it computes, for the message that refuses it.
    pub doc: Msg,
}

const fn row(
    name: &'static str,
    op: BinOp,
    left: Type,
    right: Type,
    en: &'static str,
    ko: &'static str,
) -> Operation {
    Operation {
        name,
        op,
        left,
        right,
        doc: Msg { en, ko },
    }
}

/// Every operation that is not arithmetic on numbers (nor a number times something).
pub const OPERATIONS: &[Operation] = &[
    row(
        "quat * quat",
        BinOp::Mul,
        Type::Quat,
        Type::Quat,
        "the Hamilton product of two quaternions",
        "두 사원수의 해밀턴 곱",
    ),
    row(
        "mat3 * mat3",
        BinOp::Mul,
        Type::Mat3,
        Type::Mat3,
        "the product of two 3x3 matrices",
        "두 3x3 행렬의 곱",
    ),
    row(
        "mat4 * mat4",
        BinOp::Mul,
        Type::Mat4,
        Type::Mat4,
        "the product of two 4x4 matrices",
        "두 4x4 행렬의 곱",
    ),
    row(
        "mat3 * vec3",
        BinOp::Mul,
        Type::Mat3,
        Type::Vec3,
        "a 3x3 matrix applied to a vector",
        "3x3 행렬을 벡터에 적용",
    ),
    row(
        "mat4 * vec4",
        BinOp::Mul,
        Type::Mat4,
        Type::Vec4,
        "a 4x4 matrix applied to a point or direction",
        "4x4 행렬을 점이나 방향에 적용",
    ),
];

/// The operation called `name`, by its exact name.
pub fn by_name(name: &str) -> Option<&'static Operation> {
    OPERATIONS.iter().find(|o| o.name == name)
}

/// The operations a `forbid` or `allow` entry names, or `None` when it names none: `"quat
/// * quat"` (spaces optional), with `mat` for mat3 or mat4 and `vec` for vec3 or vec4
/// (`"mat * mat"` names both matrix products).
pub fn named(entry: &str) -> Option<Vec<&'static str>> {
    let (left, right) = entry.split_once('*')?;
    let types = |s: &str| -> Option<Vec<Type>> {
        Some(match s.trim() {
            "quat" => vec![Type::Quat],
            "mat3" => vec![Type::Mat3],
            "mat4" => vec![Type::Mat4],
            "vec3" => vec![Type::Vec3],
            "vec4" => vec![Type::Vec4],
            "mat" => vec![Type::Mat3, Type::Mat4],
            "vec" => vec![Type::Vec3, Type::Vec4],
            _ => return None,
        })
    };
    let (left, right) = (types(left)?, types(right)?);
    let found: Vec<&'static str> = OPERATIONS
        .iter()
        .filter(|o| o.op == BinOp::Mul && left.contains(&o.left) && right.contains(&o.right))
        .map(|o| o.name)
        .collect();
    (!found.is_empty()).then_some(found)
}

/// The type of `e`'s value in `env`, when it has one there.
fn type_in(e: &Expr, env: &Env) -> Option<Type> {
    eval(e, env).ok().map(|v| v.ty())
}

/// The operation node `e` performs, with the types its operands have in `env`: a product
/// by its operand types, and a power of a quaternion or matrix beyond ±1 (`q^2` is `q q`)
/// as the product of its type (`M^-1` is the inverse: see `forbid`). `None` for anything
/// else, and for operands that have no value in `env`.
pub fn of_node(e: &Expr, env: &Env) -> Option<&'static Operation> {
    let ExprKind::Binary(op, a, b) = &e.kind else {
        return None;
    };
    match op {
        BinOp::Pow => {
            let n = match eval(b, env) {
                Ok(crate::expr::Value::Scalar(n)) => n,
                _ => return None,
            };
            if n.abs() <= 1.0 {
                return None;
            }
            let t = type_in(a, env)?;
            OPERATIONS
                .iter()
                .find(|o| o.op == BinOp::Mul && o.left == t && o.right == t)
        }
        op => {
            let left = type_in(a, env)?;
            let right = type_in(b, env)?;
            OPERATIONS
                .iter()
                .find(|o| o.op == *op && o.left == left && o.right == right)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::{Value, parse};
    use glam::DQuat;

    #[test]
    fn entries_name_operations_by_operand_types() {
        assert_eq!(named("quat * quat"), Some(vec!["quat * quat"]));
        assert_eq!(named("quat*quat"), Some(vec!["quat * quat"]));
        assert_eq!(named("mat * mat"), Some(vec!["mat3 * mat3", "mat4 * mat4"]));
        assert_eq!(named("mat4 * vec"), Some(vec!["mat4 * vec4"]));
        assert_eq!(named("vec3 * vec3"), None, "no such product");
        assert_eq!(named("quat"), None);
        assert_eq!(named("quaternion * quat"), None);
        for o in OPERATIONS {
            assert_eq!(by_name(o.name), Some(o));
            assert_eq!(named(o.name), Some(vec![o.name]), "{}", o.name);
        }
    }

    #[test]
    fn a_node_is_matched_by_the_types_of_its_operands() {
        let env = Env::new().with("q", Value::Quat(DQuat::IDENTITY));
        let op = |s: &str| of_node(&parse(s).unwrap(), &env).map(|o| o.name);
        assert_eq!(op("q * i"), Some("quat * quat"));
        assert_eq!(op("q^2"), Some("quat * quat"));
        assert_eq!(op("q^-1"), None, "the inverse, not a product");
        assert_eq!(op("2 * q"), None);
        assert_eq!(op("rot_x(1) * rot_y(2)"), Some("mat4 * mat4"));
        assert_eq!(op("rot_x(1) * point(1, 2, 3)"), Some("mat4 * vec4"));
        assert_eq!(op("2 * 3"), None);
        assert_eq!(op("nothing * q"), None, "no value, no type");
    }
}
