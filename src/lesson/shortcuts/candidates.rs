//! The answers a student could type without the understanding, built by type over the
//! exercise's data and valued at one variant: every function of the language applied to
//! the data, compositions two deep of the functions the exercise names, the inverse,
//! transpose or conjugate of a function of the data, the step's formulas and the answer's
//! own sub-expressions. Values are deduplicated (one candidate per value goes on to be an
//! argument), and every candidate whose value equals the answer there is kept as a hit.

use std::collections::HashSet;

use crate::check::operation::OPERATIONS;
use crate::expr::functions::FUNCTIONS;
use crate::expr::{Env, Expr, ExprKind, Span, Type, Value, eval};

/// Where a candidate came from, as the report says it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Origin {
    /// A name the student can type: a given value, a param, a variable, a shown def.
    Data,
    /// A function of the language applied to the data.
    Function,
    /// A derivation step skipped: the inverse, transpose or conjugate of a function of the data.
    Skipped,
    /// A composition two deep of the functions the prompt, title and answer name.
    Composition,
    /// A value, label or formula the step shows (its text, hints, feedback).
    Screen,
    /// One component or entry read off a function of the data, or off its product with a
    /// point, direction or quaternion of the data: `(shear_xy(θ) * point(0, py, 0)).x`.
    Component,
    /// The answer formula or one of its sub-expressions.
    Answer,
}

impl Origin {
    pub fn said(self) -> &'static str {
        match self {
            Origin::Data => "the exercise's data",
            Origin::Function => "a function of the data",
            Origin::Skipped => "a derivation step skipped",
            Origin::Composition => "a composition of the functions the exercise names",
            Origin::Screen => "shown on the step",
            Origin::Component => "a component read off a function of the data",
            Origin::Answer => "the answer formula",
        }
    }
}

/// One candidate with its value at the first variant.
#[derive(Debug, Clone)]
pub struct Candidate {
    pub expr: Expr,
    pub value: Value,
    pub origin: Origin,
    /// The function (canonical name) or operation at its root, if any.
    pub head: Option<&'static str>,
}

/// Most argument tuples tried for one overload (sampled beyond this, with a fixed seed).
pub const TUPLES_PER_OVERLOAD: usize = 1000;

/// Candidates deduplicated by value, and the ones equal to the answer.
pub struct Pool<'a> {
    env: &'a Env,
    matches: &'a dyn Fn(&Value) -> bool,
    seen: HashSet<Vec<i64>>,
    pub items: Vec<Candidate>,
    /// Every candidate equal to the answer, before deduplication.
    pub hits: Vec<Candidate>,
    /// Candidates built (valued or not).
    pub built: usize,
    rng: fastrand::Rng,
}

/// A value's key for deduplication: its type and components to 1e-9.
fn key(v: &Value) -> Vec<i64> {
    let mut k = vec![v.ty() as i64];
    k.extend(v.components().iter().map(|c| (c * 1e9).round() as i64));
    k
}

pub fn span() -> Span {
    Span::new(0, 0)
}

pub fn call(name: &str, args: Vec<Expr>) -> Expr {
    Expr {
        kind: ExprKind::Call {
            name: name.to_string(),
            name_span: span(),
            args,
        },
        span: span(),
    }
}

pub fn var(name: &str) -> Expr {
    Expr {
        kind: ExprKind::Var(name.to_string()),
        span: span(),
    }
}

pub fn number(x: f64) -> Expr {
    Expr {
        kind: ExprKind::Number {
            value: x,
            text: crate::expr::value::fmt_num(x),
            degrees: false,
        },
        span: span(),
    }
}

impl<'a> Pool<'a> {
    pub fn new(env: &'a Env, matches: &'a dyn Fn(&Value) -> bool) -> Self {
        Pool {
            env,
            matches,
            seen: HashSet::new(),
            items: Vec::new(),
            hits: Vec::new(),
            built: 0,
            rng: fastrand::Rng::with_seed(0x05c0_ffee),
        }
    }

    /// Value `e`; keep it as a hit when it equals the answer, and as an item when its value
    /// is new. Returns whether it became an item.
    pub fn offer(&mut self, expr: Expr, origin: Origin, head: Option<&'static str>) -> bool {
        self.built += 1;
        let Ok(value) = eval(&expr, self.env) else {
            return false;
        };
        let c = Candidate {
            expr,
            value,
            origin,
            head,
        };
        if (self.matches)(&value) {
            self.hits.push(c.clone());
        }
        if self.seen.insert(key(&value)) {
            self.items.push(c);
            true
        } else {
            false
        }
    }

    /// Every function of the language and every product applied to the candidates
    /// `args` (indices into the items) by arity and type; only those `keep` lets through,
    /// and (when `fresh` is given) only tuples holding at least one of `fresh`.
    pub fn apply_all(
        &mut self,
        args: &[usize],
        keep: &dyn Fn(&'static str) -> bool,
        fresh: Option<&HashSet<usize>>,
        origin: Origin,
    ) {
        let by_type = |pool: &Pool<'_>, ty: Type| -> Vec<usize> {
            args.iter()
                .copied()
                .filter(|i| pool.items[*i].value.ty() == ty)
                .collect()
        };
        for f in FUNCTIONS.iter().filter(|f| keep(f.name)) {
            for o in f.overloads {
                let lists: Vec<Vec<usize>> = o.params.iter().map(|p| by_type(self, p.ty)).collect();
                for tuple in self.tuples(&lists, fresh) {
                    let a = tuple.iter().map(|i| self.items[*i].expr.clone()).collect();
                    self.offer(call(f.name, a), origin, Some(f.name));
                }
            }
        }
        for op in OPERATIONS.iter().filter(|o| keep(o.name)) {
            let lists = vec![by_type(self, op.left), by_type(self, op.right)];
            for tuple in self.tuples(&lists, fresh) {
                let (a, b) = (
                    self.items[tuple[0]].expr.clone(),
                    self.items[tuple[1]].expr.clone(),
                );
                let e = Expr {
                    kind: ExprKind::Binary(op.op, Box::new(a), Box::new(b)),
                    span: span(),
                };
                self.offer(e, origin, Some(op.name));
            }
        }
    }

    /// Component and entry access three deep, for a number asked: every component
    /// (`.x` … `.w`) or entry (`entry(M, i, j)`) of each item of `of`, and of each product
    /// `B * v` of an item `B` of `of` with a point, direction or quaternion `v` of `with`.
    /// Products are computed on the two values alone (see [`product`]); only a component
    /// equal to the answer is built as an expression, valued again and kept as a hit.
    pub fn read_parts(&mut self, of: &[usize], with: &[usize], origin: Origin) {
        for &i in of {
            let left = self.items[i].value;
            let head = self.items[i].head;
            let e = self.items[i].expr.clone();
            self.read_off(&e, left, origin, head);
            for &j in with {
                let Some((op, value)) = product(left, self.items[j].value) else {
                    continue;
                };
                self.built += 1;
                let (parts, n) = parts(&value);
                if !parts[..n]
                    .iter()
                    .any(|c| (self.matches)(&Value::Scalar(*c)))
                {
                    continue;
                }
                let e = Expr {
                    kind: ExprKind::Binary(
                        op.op,
                        Box::new(self.items[i].expr.clone()),
                        Box::new(self.items[j].expr.clone()),
                    ),
                    span: span(),
                };
                self.read_off(&e, value, origin, Some(op.name));
            }
        }
    }

    /// Offer each component of `value` (the value of `e`) that equals the answer, as
    /// `e.x` … `e.w` or `entry(e, i, j)` (counted from 1).
    fn read_off(&mut self, e: &Expr, value: Value, origin: Origin, head: Option<&'static str>) {
        let parts = value.components();
        let cols = value.shape().1;
        for (n, c) in parts.iter().enumerate() {
            self.built += 1;
            if !(self.matches)(&Value::Scalar(*c)) {
                continue;
            }
            let read = match value {
                Value::Vec3(_) | Value::Vec4(_) | Value::Quat(_) => Expr {
                    kind: ExprKind::Field(Box::new(e.clone()), ["x", "y", "z", "w"][n].into()),
                    span: span(),
                },
                Value::Mat3(_) | Value::Mat4(_) if cols > 1 => call(
                    "entry",
                    vec![
                        e.clone(),
                        number((n / cols + 1) as f64),
                        number((n % cols + 1) as f64),
                    ],
                ),
                _ => continue,
            };
            self.offer(read, origin, head);
        }
    }

    /// The argument tuples over `lists` (one list per parameter): all of them for one
    /// parameter or up to [`TUPLES_PER_OVERLOAD`], else that many drawn; with `fresh`, only
    /// tuples using one.
    fn tuples(&mut self, lists: &[Vec<usize>], fresh: Option<&HashSet<usize>>) -> Vec<Vec<usize>> {
        if lists.iter().any(Vec::is_empty) {
            return Vec::new();
        }
        let total = lists
            .iter()
            .try_fold(1usize, |n, l| n.checked_mul(l.len()))
            .unwrap_or(usize::MAX);
        let has_fresh = |t: &[usize]| fresh.is_none_or(|f| t.iter().any(|i| f.contains(i)));
        let mut out = Vec::new();
        if total <= TUPLES_PER_OVERLOAD || lists.len() == 1 {
            let mut idx = vec![0usize; lists.len()];
            loop {
                let t: Vec<usize> = idx.iter().zip(lists).map(|(i, l)| l[*i]).collect();
                if has_fresh(&t) {
                    out.push(t);
                }
                // The odometer: the last position turns fastest.
                let mut pos = lists.len();
                loop {
                    if pos == 0 {
                        return out;
                    }
                    pos -= 1;
                    idx[pos] += 1;
                    if idx[pos] < lists[pos].len() {
                        break;
                    }
                    idx[pos] = 0;
                }
            }
        }
        for _ in 0..TUPLES_PER_OVERLOAD {
            let t: Vec<usize> = lists.iter().map(|l| l[self.rng.usize(..l.len())]).collect();
            if has_fresh(&t) {
                out.push(t);
            }
        }
        out
    }
}

/// `l * r` for the products whose result has components to read (a matrix applied to a
/// vector, the Hamilton product), with the operation it is; as the language computes them.
fn product(l: Value, r: Value) -> Option<(&'static crate::check::operation::Operation, Value)> {
    let value = match (l, r) {
        (Value::Quat(a), Value::Quat(b)) => Value::Quat(a * b),
        (Value::Mat3(m), Value::Vec3(v)) => Value::Vec3(m * v),
        (Value::Mat4(m), Value::Vec4(v)) => Value::Vec4(m * v),
        _ => return None,
    };
    let op = OPERATIONS
        .iter()
        .find(|o| o.left == l.ty() && o.right == r.ty())?;
    value.is_finite().then_some((op, value))
}

/// A value's components without allocating: the array and how many are used.
fn parts(v: &Value) -> ([f64; 16], usize) {
    let mut out = [0.0; 16];
    let n = match v {
        Value::Vec3(x) => {
            out[..3].copy_from_slice(&x.to_array());
            3
        }
        Value::Vec4(x) => {
            out[..4].copy_from_slice(&x.to_array());
            4
        }
        Value::Quat(q) => {
            out[..4].copy_from_slice(&q.to_array());
            4
        }
        _ => {
            let c = v.components();
            out[..c.len().min(16)].copy_from_slice(&c[..c.len().min(16)]);
            c.len().min(16)
        }
    };
    (out, n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn functions_apply_by_type_and_values_are_kept_once() {
        let env = Env::new().with("u", Value::Vec3(DVec3::new(2.0, 3.0, 6.0)));
        let target = Value::Scalar(7.0);
        let matches = |v: &Value| v.approx_eq(&target, 1e-9, 1e-12);
        let mut pool = Pool::new(&env, &matches);
        pool.offer(var("u"), Origin::Data, None);
        pool.apply_all(&[0], &|_| true, None, Origin::Function);
        let texts: Vec<String> = pool
            .hits
            .iter()
            .map(|c| crate::expr::print(&c.expr))
            .collect();
        // |u| = 7 three ways; kept as hits each, as an item once.
        assert!(texts.contains(&"norm(u)".to_string()), "{texts:?}");
        assert!(texts.contains(&"abs(u)".to_string()), "{texts:?}");
        let sevens = pool.items.iter().filter(|c| matches(&c.value)).count();
        assert_eq!(sevens, 1);
        assert!(pool.items.iter().any(|c| c.head == Some("normalize")));
    }

    #[test]
    fn components_are_read_off_a_builder_applied_to_a_literal() {
        // x' − x of H_xy(θ) applied to a point at height py is py·cot θ.
        let (theta, py) = (0.7f64, 1.5f64);
        let env = Env::new()
            .with("theta", Value::Scalar(theta))
            .with("py", Value::Scalar(py));
        let target = Value::Scalar(py / theta.tan());
        let matches = |v: &Value| v.approx_eq(&target, 1e-9, 1e-12);
        let mut pool = Pool::new(&env, &matches);
        pool.offer(
            call("shear_xy", vec![var("theta")]),
            Origin::Function,
            Some("shear_xy"),
        );
        pool.offer(
            call("point", vec![number(0.0), var("py"), number(0.0)]),
            Origin::Function,
            Some("point"),
        );
        pool.read_parts(&[0], &[1], Origin::Component);
        let texts: Vec<String> = pool
            .hits
            .iter()
            .map(|c| crate::expr::print(&c.expr))
            .collect();
        assert_eq!(texts, ["(shear_xy(θ) * point(0, py, 0)).x"]);
        assert_eq!(pool.hits[0].head, Some("mat4 * vec4"));
        // The entry itself is cot θ, not the answer: nothing read off the matrix alone.
        assert!(!texts.iter().any(|t| t.starts_with("entry")));
    }
}
