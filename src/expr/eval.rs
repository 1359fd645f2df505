//! Evaluating a syntax tree to a value. Every operation that could produce NaN or
//! infinity is caught and named; nothing panics.

use glam::{DMat3, DMat4, DQuat};

use super::args::Args;
use super::ast::{BinOp, Expr, ExprKind};
use super::env::{CONSTANTS, Env};
use super::error::{ExprError, Span, quote};
use super::functions::{Function, all_names, lookup};
use super::say::{or_list, say, say_n};
use super::suggest::{closest, closest_fitting, split_names};
use super::value::{ABS_TOL, REL_TOL, Type, Value};
use crate::math::{matrix, quat};
use crate::text::Said;
use crate::text::expr as t;

/// Evaluate `e` with the variables of `env`.
pub fn eval(e: &Expr, env: &Env) -> Result<Value, ExprError> {
    let v = match &e.kind {
        ExprKind::Number { value, .. } => Value::Scalar(*value),
        ExprKind::Var(name) => variable(name, e.span, env)?,
        ExprKind::Neg(inner) => negate(eval(inner, env)?).map_err(|m| ExprError::new(m, e.span))?,
        ExprKind::Binary(op, a, b) => {
            let x = eval(a, env)?;
            let y = eval(b, env).map_err(|err| split_product(*op, a, b, env).unwrap_or(err))?;
            binary(*op, x, y).map_err(|m| ExprError::new(m, e.span))?
        }
        ExprKind::Call {
            name,
            name_span,
            args,
        } => {
            let f = function(name, *name_span, env, args)?;
            let values = args
                .iter()
                .map(|a| eval(a, env))
                .collect::<Result<Vec<_>, _>>()?;
            call(f, &values, args, e.span)?
        }
        ExprKind::List(items) => list(items, env, e.span)?,
        ExprKind::Field(inner, field) => {
            component(eval(inner, env)?, field).map_err(|m| ExprError::new(m, e.span))?
        }
    };
    if !v.is_finite() {
        return Err(ExprError::new(overflow_message(e), e.span));
    }
    Ok(v)
}

fn overflow_message(e: &Expr) -> Said {
    match &e.kind {
        ExprKind::Binary(op, ..) => t::OVERFLOW_OPERATOR.with(&[("op", &op.symbol())]),
        ExprKind::Call { name, .. } => t::OVERFLOW_FUNCTION.with(&[("name", name)]),
        _ => t::OVERFLOW.said(),
    }
}

fn variable(name: &str, span: Span, env: &Env) -> Result<Value, ExprError> {
    if let Some(v) = env.get(name) {
        return Ok(v);
    }
    if lookup(name).is_some() {
        return Err(ExprError::new(
            t::IS_A_FUNCTION.with(&[("name", &name)]),
            span,
        ));
    }
    let known: Vec<&str> = env.names().chain(CONSTANTS.iter().copied()).collect();
    let quoted = quote(name);
    let message = match (
        split_names(name, &known),
        closest(name, known.iter().copied()),
    ) {
        (Some(parts), _) => {
            t::UNDEFINED_VARIABLE_SPLIT.with(&[("name", &quoted), ("parts", &parts.join("*"))])
        }
        (None, Some(c)) => t::UNDEFINED_VARIABLE_NEAR.with(&[("name", &quoted), ("near", &c)]),
        (None, None) => {
            let names: Vec<&str> = env.names().collect();
            if names.is_empty() {
                t::UNDEFINED_VARIABLE.with(&[("name", &quoted)])
            } else {
                t::UNDEFINED_VARIABLE_LIST.with(&[("name", &quoted), ("names", &names.join(", "))])
            }
        }
    };
    Err(ExprError::new(message, span))
}

/// `2xz` where `xz` is not defined but `x` and `z` are: the error of the product, naming
/// the whole `2*x*z`.
fn split_product(op: BinOp, a: &Expr, b: &Expr, env: &Env) -> Option<ExprError> {
    let (
        BinOp::Mul,
        ExprKind::Number {
            text,
            degrees: false,
            ..
        },
        ExprKind::Var(name),
    ) = (op, &a.kind, &b.kind)
    else {
        return None;
    };
    if env.get(name).is_some() {
        return None;
    }
    let known: Vec<&str> = env.names().chain(CONSTANTS.iter().copied()).collect();
    let parts = split_names(name, &known)?;
    Some(ExprError::new(
        t::UNDEFINED_VARIABLE_SPLIT.with(&[
            ("name", &quote(name)),
            ("parts", &format!("{text}*{}", parts.join("*"))),
        ]),
        b.span,
    ))
}

fn function(
    name: &str,
    span: Span,
    env: &Env,
    args: &[Expr],
) -> Result<&'static Function, ExprError> {
    if let Some(f) = lookup(name) {
        return Ok(f);
    }
    if env.get(name).is_some() {
        return Err(ExprError::new(
            t::NOT_A_FUNCTION.with(&[("name", &name)]),
            span,
        ));
    }
    // The names that would take these arguments, when they evaluate.
    let types: Option<Vec<Type>> = args
        .iter()
        .map(|a| eval(a, env).ok().map(|v| v.ty()))
        .collect();
    let fitting = types.map(|types| {
        all_names().filter(move |n| {
            lookup(n).is_some_and(|f| {
                f.overloads.iter().any(|o| {
                    o.params.len() == types.len()
                        && o.params.iter().zip(&types).all(|(p, t)| p.ty == *t)
                })
            })
        })
    });
    let quoted = quote(name);
    let message = match fitting
        .and_then(|names| closest_fitting(name, names))
        .or_else(|| closest(name, all_names()))
    {
        Some(c) => t::UNKNOWN_FUNCTION_NEAR.with(&[("name", &quoted), ("near", &c)]),
        None => t::UNKNOWN_FUNCTION.with(&[("name", &quoted)]),
    };
    Err(ExprError::new(message, span))
}

fn call(f: &Function, values: &[Value], args: &[Expr], span: Span) -> Result<Value, ExprError> {
    let types: Vec<Type> = values.iter().map(Value::ty).collect();
    if let Some(o) = f.overloads.iter().find(|o| {
        o.params.len() == types.len() && o.params.iter().zip(&types).all(|(p, t)| p.ty == *t)
    }) {
        return (o.call)(&Args(values))
            .map_err(|m| ExprError::new(Said::same(f.name).then(": ", &m), span));
    }
    let same_arity: Vec<_> = f
        .overloads
        .iter()
        .filter(|o| o.params.len() == types.len())
        .collect();
    if same_arity.is_empty() {
        let mut arities: Vec<usize> = f.overloads.iter().map(|o| o.params.len()).collect();
        arities.sort_unstable();
        arities.dedup();
        let counts: Vec<Said> = arities.iter().map(|n| Said::same(n.to_string())).collect();
        let last = arities.last().copied().unwrap_or(0);
        return Err(ExprError::new(
            say_n(
                t::ARGUMENT_COUNT,
                last,
                &[
                    ("name", &f.name),
                    ("got", &values.len()),
                    ("signature", &f.signature()),
                ],
                &[("takes", &either(&counts))],
            ),
            span,
        ));
    }
    // The first argument position where no overload that accepts the arguments before it
    // accepts this one: dot([1, 2, 3], [1, 2, 3, 4]) wants a vec3 as argument 2.
    let mut fitting = same_arity;
    let mut pos = 0;
    for (i, t) in types.iter().enumerate() {
        let next: Vec<_> = fitting
            .iter()
            .copied()
            .filter(|o| o.params[i].ty == *t)
            .collect();
        if next.is_empty() {
            pos = i;
            break;
        }
        fitting = next;
    }
    let mut wanted: Vec<Said> = Vec::new();
    for o in &fitting {
        let what = o.params[pos].what.said();
        if !wanted.contains(&what) {
            wanted.push(what);
        }
    }
    let wanted = if wanted.is_empty() {
        t::SOMETHING_ELSE.said()
    } else {
        or_list(&wanted)
    };
    let got = types.get(pos).map_or_else(Said::default, |ty| ty.said());
    let said = [("wanted", &wanted), ("got", &got)];
    let message = if types.len() > 1 {
        say(
            t::ARGUMENT_TYPE_AT,
            &[("name", &f.name), ("pos", &(pos + 1))],
            &said,
        )
    } else {
        say(t::ARGUMENT_TYPE, &[("name", &f.name)], &said)
    };
    let arg_span = args.get(pos).map_or(span, |a| a.span);
    Err(ExprError::new(message, arg_span))
}

/// `1 or 2 or 3`: each alternative joined by [`t::OR`].
fn either(items: &[Said]) -> Said {
    items.iter().fold(Said::default(), |acc, item| {
        if acc.is_empty() {
            item.clone()
        } else {
            say(t::OR, &[], &[("a", &acc), ("b", item)])
        }
    })
}

fn list(items: &[Expr], env: &Env, span: Span) -> Result<Value, ExprError> {
    let rows: Vec<&Vec<Expr>> = items
        .iter()
        .filter_map(|i| match &i.kind {
            ExprKind::List(r) => Some(r),
            _ => None,
        })
        .collect();
    if rows.len() == items.len() {
        // A matrix literal: check the shape before the entries.
        let n = rows[0].len();
        if let Some((k, r)) = rows.iter().enumerate().find(|(_, r)| r.len() != n) {
            return Err(ExprError::new(
                t::ROWS_DIFFER.with(&[("n", &n), ("k", &(k + 1)), ("m", &r.len())]),
                items[k].span,
            ));
        }
        if !(n == 3 || n == 4) || rows.len() != n {
            return Err(ExprError::new(
                t::MATRIX_SIZE.with(&[("rows", &rows.len()), ("cols", &n)]),
                span,
            ));
        }
    }
    let values = items
        .iter()
        .map(|i| eval(i, env))
        .collect::<Result<Vec<_>, _>>()?;
    let nums: Option<Vec<f64>> = values
        .iter()
        .map(|v| {
            if let Value::Scalar(x) = v {
                Some(*x)
            } else {
                None
            }
        })
        .collect();
    if let Some(n) = nums {
        return match n.as_slice() {
            [x, y, z] => Ok(Value::Vec3(glam::DVec3::new(*x, *y, *z))),
            [x, y, z, w] => Ok(Value::Vec4(glam::DVec4::new(*x, *y, *z, *w))),
            _ => Err(ExprError::new(
                t::VECTOR_SIZE.with(&[("n", &n.len())]),
                span,
            )),
        };
    }
    let rows3: Option<Vec<glam::DVec3>> = values
        .iter()
        .map(|v| {
            if let Value::Vec3(r) = v {
                Some(*r)
            } else {
                None
            }
        })
        .collect();
    if let Some(r) = rows3.filter(|r| r.len() == 3) {
        return Ok(Value::Mat3(DMat3::from_cols(r[0], r[1], r[2]).transpose()));
    }
    let rows4: Option<Vec<glam::DVec4>> = values
        .iter()
        .map(|v| {
            if let Value::Vec4(r) = v {
                Some(*r)
            } else {
                None
            }
        })
        .collect();
    if let Some(r) = rows4.filter(|r| r.len() == 4) {
        return Ok(Value::Mat4(
            DMat4::from_cols(r[0], r[1], r[2], r[3]).transpose(),
        ));
    }
    if let Some(ty) = values.first().map(Value::ty)
        && matches!(ty, Type::Vec3 | Type::Vec4)
        && values.iter().all(|v| v.ty() == ty)
    {
        // Rows of one length, but not as many rows as columns: `[v, v]`.
        return Err(ExprError::new(
            t::MATRIX_SIZE.with(&[("rows", &values.len()), ("cols", &values[0].shape().0)]),
            span,
        ));
    }
    // The entry that does not fit: among numbers, the first that is not a number; among
    // rows, the first that is not a vector, or not of the length most rows have.
    let scalars = values.iter().any(|v| v.ty() == Type::Scalar);
    let not_row = values
        .iter()
        .position(|v| !matches!(v.ty(), Type::Vec3 | Type::Vec4));
    let k = if scalars {
        values.iter().position(|v| v.ty() != Type::Scalar)
    } else if not_row.is_some() {
        not_row
    } else {
        let threes = values.iter().filter(|v| v.ty() == Type::Vec3).count();
        let usual = if 2 * threes > values.len()
            || (2 * threes == values.len() && values[0].ty() == Type::Vec3)
        {
            Type::Vec3
        } else {
            Type::Vec4
        };
        values.iter().position(|v| v.ty() != usual)
    }
    .unwrap_or(0);
    let bad = &values[k];
    Err(ExprError::new(
        say(
            t::ENTRY_TYPE,
            &[("k", &(k + 1))],
            &[("ty", &bad.ty().said())],
        ),
        items.get(k).map_or(span, |i| i.span),
    ))
}

fn component(v: Value, field: &str) -> Result<Value, Said> {
    let idx = match field {
        "x" => 0,
        "y" => 1,
        "z" => 2,
        "w" => 3,
        _ => {
            return Err(t::UNKNOWN_COMPONENT.with(&[("name", &quote(&format!(".{field}")))]));
        }
    };
    let c = match v {
        Value::Vec3(_) if idx < 3 => v.components()[idx],
        Value::Vec4(_) | Value::Quat(_) => v.components()[idx],
        other => {
            return Err(say(
                t::NO_SUCH_COMPONENT,
                &[("field", &field)],
                &[("ty", &other.ty().said())],
            ));
        }
    };
    Ok(Value::Scalar(c))
}

fn negate(v: Value) -> Result<Value, Said> {
    Ok(match v {
        Value::Scalar(x) => Value::Scalar(-x),
        Value::Vec3(x) => Value::Vec3(-x),
        Value::Vec4(x) => Value::Vec4(-x),
        Value::Mat3(x) => Value::Mat3(-x),
        Value::Mat4(x) => Value::Mat4(-x),
        Value::Quat(q) => Value::Quat(quat::neg(q)),
        Value::Bool(_) => return Err(t::NEGATE_BOOL.said()),
    })
}

fn scale(v: Value, k: f64) -> Option<Value> {
    Some(match v {
        Value::Scalar(x) => Value::Scalar(x * k),
        Value::Vec3(x) => Value::Vec3(x * k),
        Value::Vec4(x) => Value::Vec4(x * k),
        Value::Mat3(x) => Value::Mat3(x * k),
        Value::Mat4(x) => Value::Mat4(x * k),
        Value::Quat(q) => Value::Quat(quat::scale(q, k)),
        Value::Bool(_) => return None,
    })
}

/// `v / k`, dividing each component (not multiplying by `1 / k`, which overflows for
/// a tiny k: `1e-300 / 1e-310` is 1e10, but `1 / 1e-310` is infinite).
fn divide(v: Value, k: f64) -> Option<Value> {
    Some(match v {
        Value::Scalar(x) => Value::Scalar(x / k),
        Value::Vec3(x) => Value::Vec3(x / k),
        Value::Vec4(x) => Value::Vec4(x / k),
        Value::Mat3(x) => Value::Mat3(x / k),
        Value::Mat4(x) => Value::Mat4(x / k),
        Value::Quat(q) => Value::Quat(DQuat::from_vec4(glam::DVec4::from(q) / k)),
        Value::Bool(_) => return None,
    })
}

fn binary(op: BinOp, a: Value, b: Value) -> Result<Value, Said> {
    use Value::*;
    let (ta, tb) = (a.ty().said(), b.ty().said());
    let two = |msg| say(msg, &[], &[("a", &ta), ("b", &tb)]);
    match op {
        BinOp::Add => Ok(match (a, b) {
            (Scalar(x), Scalar(y)) => Scalar(x + y),
            (Vec3(x), Vec3(y)) => Vec3(x + y),
            (Vec4(x), Vec4(y)) => Vec4(x + y),
            (Mat3(x), Mat3(y)) => Mat3(x + y),
            (Mat4(x), Mat4(y)) => Mat4(x + y),
            (Quat(x), Quat(y)) => Quat(quat::add(x, y)),
            // A number is the real quaternion <0, 0, 0, s>: `1 + 2*i + 3*j + 4*k`.
            (Scalar(s), Quat(q)) | (Quat(q), Scalar(s)) => {
                Quat(quat::add(q, quat::quat(0.0, 0.0, 0.0, s)))
            }
            _ => return Err(two(t::CANNOT_ADD)),
        }),
        BinOp::Sub => Ok(match (a, b) {
            (Scalar(x), Scalar(y)) => Scalar(x - y),
            (Vec3(x), Vec3(y)) => Vec3(x - y),
            (Vec4(x), Vec4(y)) => Vec4(x - y),
            (Mat3(x), Mat3(y)) => Mat3(x - y),
            (Mat4(x), Mat4(y)) => Mat4(x - y),
            (Quat(x), Quat(y)) => Quat(quat::add(x, quat::neg(y))),
            (Quat(q), Scalar(s)) => Quat(quat::add(q, quat::quat(0.0, 0.0, 0.0, -s))),
            (Scalar(s), Quat(q)) => Quat(quat::add(quat::neg(q), quat::quat(0.0, 0.0, 0.0, s))),
            _ => return Err(two(t::CANNOT_SUBTRACT)),
        }),
        BinOp::Mul => match (a, b) {
            (Scalar(k), v) | (v, Scalar(k)) if v.ty() != Type::Bool => {
                scale(v, k).ok_or_else(|| t::MULTIPLY_BOOL.said())
            }
            (Mat3(x), Mat3(y)) => Ok(Mat3(x * y)),
            (Mat4(x), Mat4(y)) => Ok(Mat4(x * y)),
            (Mat3(m), Vec3(v)) => Ok(Vec3(m * v)),
            (Mat4(m), Vec4(v)) => Ok(Vec4(m * v)),
            (Quat(p), Quat(q)) => Ok(Quat(quat::mul(p, q))),
            (Mat4(_), Vec3(_)) => Err(t::MAT4_TIMES_VEC3.said()),
            (Mat3(_), Vec4(_)) => Err(t::MAT3_TIMES_VEC4.said()),
            (Mat3(_), Mat4(_)) | (Mat4(_), Mat3(_)) => Err(two(t::SIZES_DIFFER)),
            (Vec3(_) | Vec4(_), Vec3(_) | Vec4(_)) => Err(t::TWO_VECTORS.said()),
            (Quat(_), Vec3(_)) => Err(t::QUAT_TIMES_VECTOR.said()),
            _ => Err(two(t::CANNOT_MULTIPLY)),
        },
        BinOp::Dot => match (a, b) {
            (Vec3(x), Vec3(y)) => Ok(Scalar(x.dot(y))),
            (Vec4(x), Vec4(y)) => Ok(Scalar(x.dot(y))),
            (Quat(p), Quat(q)) => Ok(Scalar(quat::dot(p, q))),
            (Scalar(_), _) | (_, Scalar(_)) => binary(BinOp::Mul, a, b),
            _ => Err(two(t::DOT_OPERANDS)),
        },
        BinOp::Cross => match (a, b) {
            (Vec3(x), Vec3(y)) => Ok(Vec3(x.cross(y))),
            (Scalar(_), _) | (_, Scalar(_)) => binary(BinOp::Mul, a, b),
            _ => Err(two(t::CROSS_OPERANDS)),
        },
        BinOp::Div => match b {
            Scalar(0.0) => Err(t::DIVISION_BY_ZERO.said()),
            Scalar(k) => divide(a, k).ok_or_else(|| t::DIVIDE_BOOL.said()),
            _ => Err(two(t::CANNOT_DIVIDE)),
        },
        BinOp::Pow => power(a, b),
        BinOp::Eq | BinOp::NotEq => {
            if a.ty() != b.ty() {
                return Err(two(t::CANNOT_COMPARE));
            }
            let equal = a.approx_eq(&b, REL_TOL, ABS_TOL);
            Ok(Bool(if op == BinOp::Eq { equal } else { !equal }))
        }
        BinOp::Less | BinOp::LessEq | BinOp::Greater | BinOp::GreaterEq => {
            let (Scalar(x), Scalar(y)) = (a, b) else {
                return Err(say(
                    t::COMPARES_NUMBERS,
                    &[("op", &op.symbol())],
                    &[("a", &ta), ("b", &tb)],
                ));
            };
            // Rounding may put equal values either way: `<=` forgives it, `<` demands more.
            let tol = REL_TOL * x.abs().max(y.abs()) + ABS_TOL;
            Ok(Bool(match op {
                BinOp::Less => x < y - tol,
                BinOp::LessEq => x <= y + tol,
                BinOp::Greater => x > y + tol,
                _ => x >= y - tol,
            }))
        }
    }
}

/// Largest integer power of a matrix or quaternion.
const MAX_POWER: f64 = 64.0;

/// How many units in the last place an exponent may be off a whole number and still be
/// read as it: `det(R)^-1` of a rotation is 1 ± 1 ulp, and `(-1)^(1 + 1 ulp)` must be −1
/// (not "a negative number to a fractional power"), in every form of the same formula.
const WHOLE_ULPS: f64 = 4.0;

/// The whole number `n` is, up to [`WHOLE_ULPS`] of rounding.
pub fn whole_up_to_rounding(n: f64) -> Option<f64> {
    let r = n.round();
    (n.is_finite() && (n - r).abs() <= WHOLE_ULPS * f64::EPSILON * n.abs().max(1.0)).then_some(r)
}

fn power(a: Value, b: Value) -> Result<Value, Said> {
    let Value::Scalar(n) = b else {
        return Err(say(t::EXPONENT_TYPE, &[], &[("ty", &b.ty().said())]));
    };
    // A negative base, a matrix or a quaternion takes whole powers only: an exponent a few
    // ulps off a whole number is that number.
    let n = match a {
        Value::Scalar(x) if x >= 0.0 => n,
        _ => whole_up_to_rounding(n).unwrap_or(n),
    };
    if let Value::Scalar(x) = a {
        let r = x.powf(n);
        if r.is_nan() {
            return Err(t::NEGATIVE_FRACTIONAL_POWER.said());
        }
        if x == 0.0 && n < 0.0 {
            return Err(t::ZERO_NEGATIVE_POWER.said());
        }
        return Ok(Value::Scalar(r));
    }
    if !matches!(a, Value::Mat3(_) | Value::Mat4(_) | Value::Quat(_)) {
        return Err(say(t::CANNOT_RAISE, &[], &[("ty", &a.ty().said())]));
    }
    if n.fract() != 0.0 || n.abs() > MAX_POWER {
        return Err(say(
            t::WHOLE_POWER_ONLY,
            &[("max", &MAX_POWER)],
            &[("ty", &a.ty().said())],
        ));
    }
    let k = n.abs() as u32;
    match a {
        Value::Mat3(m) => {
            let base = if n < 0.0 { matrix::inverse3(m)? } else { m };
            Ok(Value::Mat3(
                (0..k).fold(DMat3::IDENTITY, |acc, _| acc * base),
            ))
        }
        Value::Mat4(m) => {
            let base = if n < 0.0 { matrix::inverse4(m)? } else { m };
            Ok(Value::Mat4(
                (0..k).fold(DMat4::IDENTITY, |acc, _| acc * base),
            ))
        }
        Value::Quat(q) => {
            let base = if n < 0.0 { quat::inverse(q)? } else { q };
            Ok(Value::Quat(
                (0..k).fold(DQuat::IDENTITY, |acc, _| quat::mul(acc, base)),
            ))
        }
        other => Err(say(t::CANNOT_RAISE, &[], &[("ty", &other.ty().said())])),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;

    fn value(s: &str) -> Result<Value, String> {
        eval(&parse(s).unwrap(), &Env::new()).map_err(|e| e.message.en().to_string())
    }

    #[test]
    fn an_exponent_whole_up_to_rounding_is_whole() {
        let one_up = 1.0 + f64::EPSILON;
        assert_eq!(whole_up_to_rounding(one_up), Some(1.0));
        assert_eq!(whole_up_to_rounding(1.0 - f64::EPSILON / 2.0), Some(1.0));
        assert_eq!(whole_up_to_rounding(1.0 + 1e-9), None);
        assert_eq!(whole_up_to_rounding(f64::NAN), None);
        // The seed-35 case: det(rot_x(5)ᵀ)⁻¹ is 1 ± 1 ulp, and both forms agree.
        let a = value("((-1)^5)^(det(rot_x(5)^T)^-1)");
        let b = value("((-1)^5)^(inverse(det(rot_x(5)^T)))");
        assert_eq!(a, Ok(Value::Scalar(-1.0)));
        assert_eq!(a, b);
        assert_eq!(
            power(Value::Scalar(-2.0), Value::Scalar(3.0 - 2.0 * f64::EPSILON)),
            Ok(Value::Scalar(-8.0))
        );
        assert!(value("(-1)^0.5").unwrap_err().contains("fractional"));
        let q = power(
            Value::Quat(DQuat::from_rotation_z(0.3)),
            Value::Scalar(2.0 + 4.0 * f64::EPSILON),
        );
        assert!(q.is_ok(), "{q:?}");
    }
}
