//! Judging a number to the digits the student typed (WeBWorK's "digits" tolerance).
//!
//! `0.866` for cos 30° = 0.8660254… is right (rounded to three decimals), so is the
//! truncated `0.8660`; `0.867` is not. Integers and exact forms (`sqrt(3)/2`) are compared
//! at relative 1e-9 instead. A decimal inside an expression (`2 * 0.866`, `0.707 * [1, 1, 0]`)
//! carries its precision through it: see [`propagated`].

use crate::expr::{Env, Expr, ExprKind, Value, eval};

/// What a decimal literal says about its own precision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Literal {
    /// The value as typed (sign included).
    pub value: f64,
    /// One unit in the last typed place: `0.866` → 0.001, `1.5e-3` → 0.0001.
    pub quantum: f64,
    /// Significant digits typed: `0.0500` → 3.
    pub significant: u32,
    /// A typed number may be the expected one truncated as well as rounded; a precision
    /// carried through an expression is a rounding interval only.
    pub truncation: bool,
}

/// The precision of a number typed as `text`, when it has a decimal point
/// (integers are exact and have none).
pub fn literal(text: &str, value: f64) -> Option<Literal> {
    let (mantissa, exponent) = match text.find(['e', 'E']) {
        Some(i) => (&text[..i], text[i + 1..].parse::<i32>().ok()?),
        None => (text, 0),
    };
    let dot = mantissa.find('.')?;
    let decimals = (mantissa.len() - dot - 1) as i32 - exponent;
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    let significant = digits.trim_start_matches('0').len().max(1) as u32;
    Some(Literal {
        value,
        quantum: 10f64.powi(-decimals),
        significant,
        truncation: true,
    })
}

/// True when `lit` is `expected` rounded or truncated to the typed digits.
pub fn digits_match(lit: &Literal, expected: f64) -> bool {
    let slack = 1e-9 * lit.quantum;
    let rounded = (lit.value - expected).abs() <= 0.5 * lit.quantum + slack;
    let truncated = lit.truncation
        && lit.value * expected >= 0.0
        && expected.abs() >= lit.value.abs() - slack
        && expected.abs() - lit.value.abs() < lit.quantum + slack;
    rounded || truncated
}

/// The literal typed for each component of the answer (reading order: vectors as written,
/// matrices row by row, `quat(x, y, z, w)` in its argument order), or `None` where the
/// component is an expression. Empty when the answer is not a literal at all.
pub fn typed_literals(e: &Expr) -> Vec<Option<Literal>> {
    let leaf = |e: &Expr| -> Option<Literal> {
        match &e.kind {
            ExprKind::Number {
                value,
                text,
                degrees: false,
            } => literal(text, *value),
            ExprKind::Neg(inner) => match &inner.kind {
                ExprKind::Number {
                    value,
                    text,
                    degrees: false,
                } => literal(text, -*value),
                _ => None,
            },
            _ => None,
        }
    };
    match &e.kind {
        ExprKind::Number { .. } | ExprKind::Neg(_) => vec![leaf(e)],
        ExprKind::List(items) => {
            let mut out = Vec::new();
            for item in items {
                match &item.kind {
                    ExprKind::List(row) => out.extend(row.iter().map(leaf)),
                    _ => out.push(leaf(item)),
                }
            }
            out
        }
        // `point(x, y, z)` and `vector(x, y, z)` start with their arguments (w has no
        // literal); `quat(v, s)` and `vec3([x, y, z, w])` take the entries of a vector argument.
        ExprKind::Call { name, args, .. }
            if matches!(name.as_str(), "quat" | "vec3" | "point" | "vector") =>
        {
            let mut out = Vec::new();
            for a in args {
                match &a.kind {
                    ExprKind::List(items) => out.extend(items.iter().map(leaf)),
                    _ => out.push(leaf(a)),
                }
            }
            out
        }
        _ => Vec::new(),
    }
}

/// The decimal literals of `e` (not degree literals), in walk order.
fn decimals(e: &Expr) -> Vec<Literal> {
    let mut out = Vec::new();
    e.walk(&mut |n| {
        if let ExprKind::Number {
            value,
            text,
            degrees: false,
        } = &n.kind
            && let Some(l) = literal(text, *value)
        {
            out.push(l);
        }
    });
    out
}

/// `e` with its `target`-th decimal literal (walk order) moved by `delta`.
fn nudged(e: &Expr, target: usize, delta: f64) -> Expr {
    let mut seen = 0;
    e.rewrite(&mut |n| match &n.kind {
        ExprKind::Number {
            value,
            text,
            degrees: false,
        } if literal(text, *value).is_some() => {
            seen += 1;
            (seen - 1 == target).then(|| Expr {
                kind: ExprKind::Number {
                    value: value + delta,
                    text: text.clone(),
                    degrees: false,
                },
                span: n.span,
            })
        }
        _ => None,
    })
}

/// The precision the typed decimals give each component of `value` (the typed answer's
/// value in `env`), by first-order error propagation: each decimal literal is moved by half
/// a unit in its last place in turn, and a component may be off by the sum of how far it
/// moves. `None` where no decimal reaches a component. Empty when `e` has no decimals.
/// The significant digits are those of the least precise decimal.
pub fn propagated(e: &Expr, env: &Env, value: &Value) -> Vec<Option<Literal>> {
    let lits = decimals(e);
    let Some(significant) = lits.iter().map(|l| l.significant).min() else {
        return Vec::new();
    };
    let base = value.components();
    let mut slack = vec![0.0f64; base.len()];
    for (i, l) in lits.iter().enumerate() {
        let Ok(moved) = eval(&nudged(e, i, l.quantum / 2.0), env) else {
            continue;
        };
        if moved.ty() != value.ty() {
            continue;
        }
        for (s, (m, b)) in slack.iter_mut().zip(moved.components().iter().zip(&base)) {
            *s += (m - b).abs();
        }
    }
    base.iter()
        .zip(&slack)
        .map(|(b, s)| {
            (*s > 0.0 && s.is_finite()).then_some(Literal {
                value: *b,
                quantum: 2.0 * s,
                significant,
                truncation: false,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;

    #[test]
    fn literal_precision() {
        let l = literal("0.866", 0.866).unwrap();
        assert_eq!(l.significant, 3);
        assert!((l.quantum - 1e-3).abs() < 1e-18);
        assert_eq!(literal("0.0500", 0.05).unwrap().significant, 3);
        let e = literal("1.5e-3", 1.5e-3).unwrap();
        assert!((e.quantum - 1e-4).abs() < 1e-19);
        assert_eq!(e.significant, 2);
        assert_eq!(literal("12", 12.0), None);
    }

    #[test]
    fn rounded_or_truncated_digits_are_right() {
        let c = 30f64.to_radians().cos();
        let ok = |t: &str| digits_match(&literal(t, t.parse().unwrap()).unwrap(), c);
        assert!(ok("0.866"));
        assert!(ok("0.8660"));
        assert!(ok("0.86602"));
        assert!(ok("0.86603"));
        assert!(!ok("0.867"));
        assert!(!ok("0.865"));
        let neg = literal("-0.707", -0.707).unwrap();
        assert!(digits_match(&neg, -(0.5f64.sqrt())));
        assert!(!digits_match(&neg, 0.5f64.sqrt()));
    }

    #[test]
    fn literals_per_component() {
        let l = typed_literals(&parse("[[0.866, -0.5], [0.5, sqrt(3)/2]]").unwrap());
        assert_eq!(l.len(), 4);
        assert!(l[0].is_some() && l[1].is_some_and(|x| x.value == -0.5) && l[3].is_none());
        assert!(typed_literals(&parse("cos(30deg)").unwrap()).is_empty());
        assert_eq!(
            typed_literals(&parse("quat(0, 0, 0.707, 0.707)").unwrap()).len(),
            4
        );
        let p = typed_literals(&parse("point(1.049, -0.317, 0)").unwrap());
        assert!(p.len() == 3 && p[1].is_some_and(|x| x.value == -0.317));
        let q = typed_literals(&parse("quat([0.5, 0.25, 0.125], 0.866)").unwrap());
        assert!(q.len() == 4 && q[3].is_some_and(|x| x.value == 0.866));
    }
}
