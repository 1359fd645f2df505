//! Built-in diagnoses: common mistakes recognised from the expected answer alone, with no
//! lesson text. Each has a stable code.

use crate::expr::functions::lookup;
use crate::expr::{BinOp, Env, Expr, ExprKind, Value, eval};
use crate::math::{MathError, matrix, quat};

use super::args_angle::is_angle_param;
use crate::text::Msg;
use crate::text::check as t;

/// A recognised mistake.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Diagnosis {
    ScalarFirst,
    /// A point (w = 1) where a direction (w = 0) is asked.
    PointForDirection,
    /// A direction (w = 0) where a point (w = 1) is asked.
    DirectionForPoint,
    /// The conjugate q* where the inverse q⁻¹ = q*/|q|² of a non-unit quaternion is asked.
    ConjugateForInverse,
    /// The transpose Rᵀ = R⁻¹ of a rotation matrix: the turn the other way.
    RotationTransposed,
    /// −v for a vector: a difference or a cross product the wrong way round.
    ReversedVector,
    Negated,
    Conjugate,
    Sign,
    Inverse,
    Transpose,
    ReversedOrder,
    HalfAngle,
    DegreesAsRadians,
    RadiansAsDegrees,
    ScalarMultiple,
    /// A negative multiple (other than −1): the opposite direction.
    OppositeMultiple,
}

/// The order diagnoses are tried in: the more specific first.
/// A product in the wrong order comes before the conjugate (for pure quaternions q p is
/// (p q)*) and the transpose of a rotation before a sign and the inverse (the same value:
/// its message says both).
pub const ALL: &[Diagnosis] = &[
    Diagnosis::ScalarFirst,
    Diagnosis::PointForDirection,
    Diagnosis::DirectionForPoint,
    Diagnosis::ReversedOrder,
    Diagnosis::ConjugateForInverse,
    Diagnosis::ReversedVector,
    Diagnosis::Negated,
    Diagnosis::Conjugate,
    Diagnosis::RotationTransposed,
    Diagnosis::Sign,
    Diagnosis::Inverse,
    Diagnosis::Transpose,
    Diagnosis::HalfAngle,
    Diagnosis::DegreesAsRadians,
    Diagnosis::RadiansAsDegrees,
    Diagnosis::ScalarMultiple,
    Diagnosis::OppositeMultiple,
];

impl Diagnosis {
    /// The stable code (JSON, lesson tests).
    pub fn code(self) -> &'static str {
        match self {
            Diagnosis::ScalarFirst => "scalar_first",
            Diagnosis::PointForDirection => "point_for_direction",
            Diagnosis::DirectionForPoint => "direction_for_point",
            Diagnosis::ConjugateForInverse => "conjugate_for_inverse",
            Diagnosis::RotationTransposed => "rotation_transposed",
            Diagnosis::ReversedVector => "reversed_vector",
            Diagnosis::Negated => "negated",
            Diagnosis::Conjugate => "conjugate",
            Diagnosis::Sign => "sign",
            Diagnosis::Inverse => "inverse",
            Diagnosis::Transpose => "transpose",
            Diagnosis::ReversedOrder => "reversed_order",
            Diagnosis::HalfAngle => "half_angle",
            Diagnosis::DegreesAsRadians => "degrees_as_radians",
            Diagnosis::RadiansAsDegrees => "radians_as_degrees",
            Diagnosis::ScalarMultiple => "scalar_multiple",
            Diagnosis::OppositeMultiple => "opposite_multiple",
        }
    }

    pub fn from_code(code: &str) -> Option<Self> {
        ALL.iter().copied().find(|d| d.code() == code)
    }

    /// What the student is told, from the catalogue `text::check`.
    pub fn message(self) -> Msg {
        match self {
            Diagnosis::ScalarFirst => t::SCALAR_FIRST,
            Diagnosis::PointForDirection => t::POINT_FOR_DIRECTION,
            Diagnosis::DirectionForPoint => t::DIRECTION_FOR_POINT,
            Diagnosis::ConjugateForInverse => t::CONJUGATE_FOR_INVERSE,
            Diagnosis::RotationTransposed => t::ROTATION_TRANSPOSED,
            Diagnosis::ReversedVector => t::REVERSED_VECTOR,
            Diagnosis::Negated => t::NEGATED,
            Diagnosis::Conjugate => t::CONJUGATE,
            Diagnosis::Sign => t::SIGN,
            Diagnosis::Inverse => t::INVERSE,
            Diagnosis::Transpose => t::TRANSPOSE,
            Diagnosis::ReversedOrder => t::REVERSED_ORDER,
            Diagnosis::HalfAngle => t::HALF_ANGLE,
            Diagnosis::DegreesAsRadians => t::DEGREES_AS_RADIANS,
            Diagnosis::RadiansAsDegrees => t::RADIANS_AS_DEGREES,
            Diagnosis::ScalarMultiple => t::SCALAR_MULTIPLE,
            Diagnosis::OppositeMultiple => t::OPPOSITE_MULTIPLE,
        }
    }

    /// Values the typed answer would have if it made this mistake, at one point.
    /// `typed` is the student's value there (for the scalar multiple).
    pub fn candidates(
        self,
        expected: &Expr,
        value: &Value,
        typed: &Value,
        env: &Env,
    ) -> Vec<Value> {
        let re = |e: Expr| eval(&e, env).ok().into_iter().collect::<Vec<_>>();
        match (self, value) {
            (Diagnosis::ScalarFirst, Value::Quat(q)) => {
                vec![Value::Quat(quat::quat(q.w, q.x, q.y, q.z))]
            }
            // The expected formula with its directions made points (or the other way), and
            // the value with its w set so.
            (Diagnosis::PointForDirection, Value::Vec4(v)) if v.w == 0.0 => {
                let mut c = re(renamed(expected, "vector", "point"));
                c.push(Value::Vec4(glam::DVec4::new(v.x, v.y, v.z, 1.0)));
                c
            }
            (Diagnosis::DirectionForPoint, Value::Vec4(v)) if v.w == 1.0 => {
                let mut c = re(renamed(expected, "point", "vector"));
                c.push(Value::Vec4(glam::DVec4::new(v.x, v.y, v.z, 0.0)));
                c
            }
            // inverse(n) read as conj(n): the answer times |n|² (|n| ≠ 1, or it is right).
            (Diagnosis::ConjugateForInverse, Value::Quat(_)) if has_inverse(expected) => {
                re(renamed(expected, "inverse", "conj"))
            }
            (Diagnosis::RotationTransposed, Value::Mat3(m)) if is_rotation(*m) => {
                vec![Value::Mat3(m.transpose())]
            }
            (Diagnosis::RotationTransposed, Value::Mat4(m))
                if is_rotation(glam::DMat3::from_mat4(*m))
                    && m.w_axis == glam::DVec4::W
                    && m.row(3) == glam::DVec4::W =>
            {
                vec![Value::Mat4(m.transpose())]
            }
            (Diagnosis::ReversedVector, Value::Vec3(v)) => vec![Value::Vec3(-*v)],
            (Diagnosis::ReversedVector, Value::Vec4(v)) if v.w == 0.0 => {
                vec![Value::Vec4(-*v)]
            }
            (Diagnosis::Negated, v) if v.ty() != crate::expr::Type::Bool => {
                vec![scaled(v, -1.0)].into_iter().flatten().collect()
            }
            (Diagnosis::Conjugate, Value::Quat(q)) => vec![Value::Quat(quat::conj(*q))],
            (Diagnosis::Sign, _) => re(map_angles(expected, &|a| neg(a))),
            (Diagnosis::Inverse, Value::Mat3(m)) => {
                matrix::inverse3(*m).map(Value::Mat3).into_iter().collect()
            }
            (Diagnosis::Inverse, Value::Mat4(m)) => {
                matrix::inverse4(*m).map(Value::Mat4).into_iter().collect()
            }
            (Diagnosis::Inverse, Value::Quat(q)) => {
                quat::inverse(*q).map(Value::Quat).into_iter().collect()
            }
            (Diagnosis::Transpose, Value::Mat3(m)) => vec![Value::Mat3(m.transpose())],
            (Diagnosis::Transpose, Value::Mat4(m)) => vec![Value::Mat4(m.transpose())],
            (Diagnosis::ReversedOrder, _) => reversed_product(expected).map(re).unwrap_or_default(),
            (Diagnosis::HalfAngle, Value::Quat(q)) => match quat::to_axis_angle(*q) {
                Ok((axis, angle)) => [2.0, 0.5]
                    .iter()
                    .filter_map(|k| quat::from_axis_angle(axis, angle * k).ok())
                    .map(|c| Value::Quat(quat::scale(c, quat::norm(*q))))
                    .collect(),
                // The identity (angle 0, or 2π for w < 0) doubled is the identity <0, 0, 0, |q|>:
                // a formula with the wrong angle still agrees with the answer at θ = 0.
                Err(MathError::IdentityHasNoAxis) => {
                    vec![Value::Quat(quat::quat(0.0, 0.0, 0.0, q.w.abs()))]
                }
                Err(_) => vec![],
            },
            (Diagnosis::DegreesAsRadians, v) => {
                let mut c = re(map_angles(expected, &|a| {
                    times(a, 180.0 / std::f64::consts::PI)
                }));
                if let Value::Scalar(x) = v {
                    c.push(Value::Scalar(x.to_degrees()));
                }
                c
            }
            (Diagnosis::RadiansAsDegrees, v) => {
                let mut c = re(map_angles(expected, &|a| {
                    times(a, std::f64::consts::PI / 180.0)
                }));
                if let Value::Scalar(x) = v {
                    c.push(Value::Scalar(x.to_radians()));
                }
                c
            }
            (Diagnosis::ScalarMultiple | Diagnosis::OppositeMultiple, v)
                if v.ty() == typed.ty() && !matches!(v, Value::Scalar(_) | Value::Bool(_)) =>
            {
                let (e, t) = (v.components(), typed.components());
                let ee: f64 = e.iter().map(|x| x * x).sum();
                let k = e.iter().zip(&t).map(|(a, b)| a * b).sum::<f64>() / ee;
                let side = if self == Diagnosis::ScalarMultiple {
                    k > 0.0
                } else {
                    k < 0.0
                };
                if ee > 0.0
                    && k.is_finite()
                    && side
                    && (k - 1.0).abs() > 1e-6
                    && (k + 1.0).abs() > 1e-6
                    && k.abs() > 1e-9
                {
                    scaled(v, k).into_iter().collect()
                } else {
                    vec![]
                }
            }
            _ => vec![],
        }
    }
}

/// `e` with every call of `from` made a call of `to` (`x^-1` counts as `inverse(x)`).
fn renamed(e: &Expr, from: &str, to: &str) -> Expr {
    e.rewrite(&mut |n| {
        let (args, span) = match &n.kind {
            ExprKind::Call { name, args, .. } if name == from => (args.clone(), n.span),
            ExprKind::Binary(BinOp::Pow, base, exp) if from == "inverse" && is_minus_one(exp) => {
                (vec![(**base).clone()], n.span)
            }
            _ => return None,
        };
        Some(Expr {
            kind: ExprKind::Call {
                name: to.into(),
                name_span: span,
                args: args.iter().map(|a| renamed(a, from, to)).collect(),
            },
            span,
        })
    })
}

fn is_minus_one(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Neg(inner) => {
            matches!(inner.kind, ExprKind::Number { value, .. } if value == 1.0)
        }
        ExprKind::Number { value, .. } => *value == -1.0,
        _ => false,
    }
}

/// Whether `e` takes an inverse anywhere.
fn has_inverse(e: &Expr) -> bool {
    let mut found = false;
    e.walk(&mut |n| {
        found |= match &n.kind {
            ExprKind::Call { name, .. } => lookup(name).is_some_and(|f| f.name == "inverse"),
            ExprKind::Binary(BinOp::Pow, _, exp) => is_minus_one(exp),
            _ => false,
        };
    });
    found
}

/// Whether `m` is a rotation: orthonormal columns, determinant 1.
fn is_rotation(m: glam::DMat3) -> bool {
    let gap = m.transpose() * m - glam::DMat3::IDENTITY;
    gap.to_cols_array().iter().all(|x| x.abs() < 1e-9) && (m.determinant() - 1.0).abs() < 1e-9
}

fn scaled(v: &Value, k: f64) -> Option<Value> {
    Some(match v {
        Value::Scalar(x) => Value::Scalar(x * k),
        Value::Vec3(x) => Value::Vec3(*x * k),
        Value::Vec4(x) => Value::Vec4(*x * k),
        Value::Mat3(x) => Value::Mat3(*x * k),
        Value::Mat4(x) => Value::Mat4(*x * k),
        Value::Quat(q) => Value::Quat(quat::scale(*q, k)),
        Value::Bool(_) => return None,
    })
}

fn neg(e: &Expr) -> Expr {
    Expr {
        kind: ExprKind::Neg(Box::new(e.clone())),
        span: e.span,
    }
}

fn times(e: &Expr, k: f64) -> Expr {
    let n = Expr {
        kind: ExprKind::Number {
            value: k,
            text: k.to_string(),
            degrees: false,
        },
        span: e.span,
    };
    Expr {
        kind: ExprKind::Binary(BinOp::Mul, Box::new(e.clone()), Box::new(n)),
        span: e.span,
    }
}

/// A copy of `e` with `f` applied to every argument that a function takes as an angle.
fn map_angles(e: &Expr, f: &dyn Fn(&Expr) -> Expr) -> Expr {
    e.rewrite(&mut |n| {
        let ExprKind::Call {
            name,
            name_span,
            args,
        } = &n.kind
        else {
            return None;
        };
        let func = lookup(name);
        let args = args
            .iter()
            .enumerate()
            .map(|(i, a)| {
                let inner = map_angles(a, f);
                match func {
                    Some(func) if is_angle_param(func, args.len(), i) => f(&inner),
                    _ => inner,
                }
            })
            .collect();
        Some(Expr {
            kind: ExprKind::Call {
                name: name.clone(),
                name_span: *name_span,
                args,
            },
            span: n.span,
        })
    })
}

/// The factors of a top-level product `a * b * c`, in order; a function that is itself a
/// product is opened: `euler(x, y, z)` is `rot_z(z) · rot_y(y) · rot_x(x)` and
/// `quat_euler(x, y, z)` is `q_z · q_y · q_x` (so their reversed order is recognised too).
fn factors(e: &Expr, out: &mut Vec<Expr>) {
    match &e.kind {
        ExprKind::Binary(BinOp::Mul, a, b) => {
            factors(a, out);
            factors(b, out);
        }
        ExprKind::Call { name, args, .. }
            if args.len() == 3 && (name == "euler" || name == "quat_euler") =>
        {
            let call = |f: &str, args: Vec<Expr>| Expr {
                kind: ExprKind::Call {
                    name: f.into(),
                    name_span: e.span,
                    args,
                },
                span: e.span,
            };
            let axis = |v: [f64; 3]| Expr {
                kind: ExprKind::List(
                    v.iter()
                        .map(|c| Expr {
                            kind: ExprKind::Number {
                                value: *c,
                                text: c.to_string(),
                                degrees: false,
                            },
                            span: e.span,
                        })
                        .collect(),
                ),
                span: e.span,
            };
            for (i, (rot, unit)) in [
                ("rot_z", [0.0, 0.0, 1.0]),
                ("rot_y", [0.0, 1.0, 0.0]),
                ("rot_x", [1.0, 0.0, 0.0]),
            ]
            .into_iter()
            .enumerate()
            {
                let angle = args[2 - i].clone();
                out.push(if name == "euler" {
                    call(rot, vec![angle])
                } else {
                    call("quat_axis_angle", vec![axis(unit), angle])
                });
            }
        }
        _ => out.push(e.clone()),
    }
}

/// `c * b * a` for an expected `a * b * c`; None when it is not a product.
fn reversed_product(e: &Expr) -> Option<Expr> {
    let mut fs = Vec::new();
    factors(e, &mut fs);
    if fs.len() < 2 {
        return None;
    }
    fs.reverse();
    let mut it = fs.into_iter();
    let first = it.next()?;
    Some(it.fold(first, |acc, f| Expr {
        span: acc.span.to(f.span),
        kind: ExprKind::Binary(BinOp::Mul, Box::new(acc), Box::new(f)),
    }))
}
