//! `judge`: one typed answer against the expected expression.

use crate::expr::names::resolve;
use crate::expr::say::{say, say_n};
use crate::expr::value::{ABS_TOL, REL_TOL};
use crate::expr::{Env, Expr, ExprError, Value, eval, parse, print};
use crate::math::{quat, rotation};
use crate::text::Said;
use crate::text::check as t;

use super::compare::{Comparison, compare, describe_entries, more_exactly};
use super::diagnose::ALL;
use super::forbid::not_graded;
use super::options::{AnswerKind, JudgeOptions, MIN_POINTS, Tolerance};
use super::precision::{Literal, propagated, typed_literals};
use super::sample::{beside, describe_point, describe_point_in, points};
use super::verdict::{Status, Verdict};

/// One evaluation point: its environment, the expected value and the typed one.
struct Pair {
    env: Env,
    expected: Value,
    typed: Value,
}

/// Judge `typed` against `expected`. `Err` means the *expected* answer could not be
/// evaluated — a fault of the exercise, not of the student.
/// A name the step does not define but reads as one of its names (`θx` as `θ_x`, `xz` as
/// `x·z`, see `expr::names`) is judged so, with a note that says so.
pub fn judge(typed: &str, expected: &Expr, opts: &JudgeOptions) -> Result<Verdict, ExprError> {
    let ast = match parse(typed) {
        Ok(a) => a,
        Err(e) => return Ok(Verdict::new(Status::Invalid, None, e.render(typed))),
    };
    let known: Vec<&str> = opts
        .env
        .names()
        .chain(opts.vars.iter().map(|v| v.name.as_str()))
        .collect();
    let (ast, read) = resolve(typed, &ast, &known);
    let mut verdict = judge_tree(typed, ast, expected, opts)?;
    verdict.notes.splice(0..0, read);
    Ok(verdict)
}

/// [`judge`] of the tree `ast` read from `typed`.
fn judge_tree(
    typed: &str,
    ast: Expr,
    expected: &Expr,
    opts: &JudgeOptions,
) -> Result<Verdict, ExprError> {
    let shown = Some(print(&ast));
    let invalid = |msg: Said| Ok(Verdict::new(Status::Invalid, shown.clone(), msg));
    let banned = opts.refused(&ast);
    if !banned.is_empty() {
        return invalid(not_graded(&banned));
    }
    if opts.kind == AnswerKind::Formula {
        let known: Vec<&str> = opts.vars.iter().map(|v| v.name.as_str()).collect();
        for (name, _) in ast.variables() {
            if !known.contains(&name.as_str()) && opts.env.get(&name).is_none() {
                let list: Vec<String> = known
                    .iter()
                    .map(|n| crate::expr::print::display_name(n))
                    .collect();
                let shown_name = crate::expr::print::display_name(&name);
                return invalid(if list.is_empty() {
                    t::NOT_A_VARIABLE_CONSTANT.with(&[("name", &shown_name)])
                } else {
                    t::NOT_A_VARIABLE.with(&[("name", &shown_name), ("names", &list.join(", "))])
                });
            }
        }
    }
    let literals = if opts.kind == AnswerKind::Formula {
        Vec::new()
    } else {
        typed_literals(&ast)
    };
    let sampled = opts.kind == AnswerKind::Formula || !opts.vars.is_empty();
    let mut pairs: Vec<Pair> = Vec::new();
    let envs = candidate_points(opts, sampled);
    // Points where the typed formula alone is undefined but defined on both sides (a
    // removable or isolated singularity, as `atan(t/(1 − t))` at t = 1): not counted
    // against it; the points beside them are compared instead.
    let mut isolated: Vec<String> = Vec::new();
    let mut queue: Vec<Env> = envs.clone();
    queue.reverse();
    while let Some(env) = queue.pop() {
        if sampled && pairs.len() >= opts.points.max(MIN_POINTS) {
            break;
        }
        let expected_value = match eval(expected, &env) {
            Ok(v) => v,
            Err(_) if sampled => continue,
            Err(e) => return Err(e),
        };
        let typed_value = match eval(&ast, &env) {
            Ok(v) => v,
            // Undefined everywhere (e.g. a product of two vectors) is a malformed answer,
            // not a wrong one; undefined only somewhere is wrong there.
            Err(e) if sampled && envs.iter().all(|other| eval(&ast, other).is_err()) => {
                return invalid(e.render(typed));
            }
            Err(_)
                if sampled
                    && isolated.len() < 2
                    && beside(&env, &opts.vars)
                        .is_some_and(|near| near.iter().all(|n| eval(&ast, n).is_ok())) =>
            {
                isolated.push(describe_point(&env, &opts.vars));
                queue.extend(beside(&env, &opts.vars).unwrap_or_default());
                continue;
            }
            Err(e) if sampled => {
                let mut v = Verdict::new(
                    Status::Incorrect,
                    shown.clone(),
                    say(
                        t::FORMULA_UNDEFINED,
                        &[("point", &describe_point(&env, &opts.vars))],
                        &[("why", &e.message)],
                    ),
                );
                v.wrong_entries = vec![(0, 0)];
                return Ok(v);
            }
            Err(e) => return invalid(e.render(typed)),
        };
        match reconcile(typed_value, expected_value, opts.kind, &literals) {
            Ok((typed, expected)) => pairs.push(Pair {
                env,
                expected,
                typed,
            }),
            Err(msg) => return invalid(msg),
        }
    }
    if sampled && pairs.len() < MIN_POINTS / 2 {
        return Err(ExprError::new(
            t::EXPECTED_UNDEFINED.with(&[("n", &pairs.len())]),
            expected.span,
        ));
    }
    let Some(first) = pairs.first() else {
        return Err(ExprError::new(
            t::EXPECTED_NOT_EVALUABLE.said(),
            expected.span,
        ));
    };
    let first_expected = first.expected;
    let first_typed = first.typed;
    // A decimal typed inside an expression is judged to its digits too: where a component
    // is not a literal, the precision the decimals carry through the expression applies.
    let literals = match (sampled, pairs.as_slice()) {
        (false, [p]) => match eval(&ast, &p.env) {
            Ok(v) if v.ty() == p.typed.ty() => {
                let carried = propagated(&ast, &p.env, &v);
                (0..v.components().len())
                    .map(|c| {
                        literals
                            .get(c)
                            .copied()
                            .flatten()
                            .or(carried.get(c).copied().flatten())
                    })
                    .collect()
            }
            _ => literals,
        },
        _ => literals,
    };

    let mut rounded = false;
    let mut negated = false;
    let mut failure: Option<(&Pair, Vec<(usize, usize)>)> = None;
    for p in &pairs {
        match compare_rotation_aware(&p.typed, &p.expected, &literals, opts) {
            (Comparison::Equal { rounded: r }, neg) => {
                rounded |= r;
                negated |= neg;
            }
            (Comparison::MoreDigits { min_significant }, _) => {
                return invalid(t::MORE_DIGITS.with(&[("n", &min_significant)]));
            }
            (Comparison::Wrong { entries }, _) => {
                failure = Some((p, entries));
                break;
            }
        }
    }
    let Some((at, entries)) = failure else {
        let mut v = Verdict::new(Status::Correct, shown, t::CORRECT.said());
        if negated {
            v.notes.push(t::NEGATED_QUATERNION.said());
        }
        // "More exactly" only when the more exact value shows more than was typed.
        if rounded && more_exactly(&first_expected) != more_exactly(&first_typed) {
            v.notes.push(more_exactly(&first_expected));
        }
        if let Some((last, init)) = isolated.split_last() {
            let points = if init.is_empty() {
                Said::same(last.clone())
            } else {
                say(t::AND, &[("a", &init.join(", ")), ("b", last)], &[])
            };
            v.notes.push(say_n(
                t::UNDEFINED_AT_POINTS,
                isolated.len(),
                &[],
                &[("points", &points)],
            ));
        }
        return Ok(v);
    };

    let which = describe_entries(&entries, &at.expected);
    let mut message = if sampled {
        // The entries are named in words (none for a number), never as bare cells.
        let point = describe_point_in(&at.env, &opts.vars, &opts.degrees);
        let value = at.typed.inline();
        let args: [(&str, &dyn std::fmt::Display); 2] = [("point", &point), ("value", &value)];
        match &which {
            Some(w) => w.say(
                t::FORMULA_DIFFERS_COMPONENTS,
                t::FORMULA_DIFFERS_ENTRIES,
                &args,
            ),
            None => t::FORMULA_DIFFERS.with(&args),
        }
    } else {
        match &which {
            Some(w) => w.say(t::WRONG_COMPONENTS, t::WRONG_ENTRIES, &[]),
            None => t::NOT_RIGHT.said(),
        }
    };
    let mut verdict = Verdict::new(Status::Incorrect, shown, Said::default());
    verdict.wrong_entries = entries;
    let matches = |typed: &Value, candidate: &Value| same_as(typed, candidate, &literals, opts);
    let rule = opts.feedback.iter().position(|r| {
        pairs
            .iter()
            .all(|p| eval(&r.when, &p.env).is_ok_and(|c| matches(&p.typed, &c)))
    });
    if let Some(i) = rule {
        verdict.rule = Some(i);
        message = message.then(" ", &opts.feedback[i].message);
    } else if let Some(d) = ALL.iter().copied().find(|d| {
        // The mistake explains the answer at every point, and differs from the right
        // answer at one point at least (a formula may agree with it at θ = 0).
        let mut differs = false;
        let explains = pairs.iter().all(|p| {
            d.candidates(expected, &p.expected, &p.typed, &p.env)
                .iter()
                .any(|c| {
                    differs |= !c.approx_eq(&p.expected, REL_TOL, ABS_TOL);
                    matches(&p.typed, c)
                })
        });
        explains && differs
    }) {
        verdict.diagnosis = Some(d);
        message = message.then(" ", &d.message().said());
    }
    verdict.message = message;
    Ok(verdict)
}

/// The environments to evaluate at: the fixed one, or (a formula, or any answer over
/// variables) sample points, three times as many as needed so undefined ones can be skipped.
fn candidate_points(opts: &JudgeOptions, sampled: bool) -> Vec<Env> {
    if sampled {
        points(
            &opts.env,
            &opts.vars,
            3 * opts.points.max(MIN_POINTS),
            opts.seed,
        )
    } else {
        vec![opts.env.clone()]
    }
}

/// Compare; for a rotation answer a quaternion's negative also counts (the bool says so).
fn compare_rotation_aware(
    typed: &Value,
    expected: &Value,
    literals: &[Option<Literal>],
    opts: &JudgeOptions,
) -> (Comparison, bool) {
    let tolerance = match (opts.kind, opts.tolerance) {
        (AnswerKind::Formula, Tolerance::Digits { .. }) => Tolerance::Relative {
            rel: REL_TOL,
            abs: ABS_TOL,
        },
        (_, t) => t,
    };
    let direct = compare(typed, expected, literals, tolerance, opts.period);
    if let (AnswerKind::Rotation, Comparison::Wrong { .. }, Value::Quat(q)) =
        (opts.kind, &direct, typed)
    {
        let flipped: Vec<Option<Literal>> = literals
            .iter()
            .map(|l| {
                l.map(|l| Literal {
                    value: -l.value,
                    ..l
                })
            })
            .collect();
        let other = compare(
            &Value::Quat(quat::neg(*q)),
            expected,
            &flipped,
            tolerance,
            opts.period,
        );
        if !matches!(other, Comparison::Wrong { .. }) {
            return (other, true);
        }
    }
    (direct, false)
}

/// Bring the typed and expected values to one type, or say why they cannot be compared.
/// The typed value keeps its own form wherever it can, so that its typed digits line up.
fn reconcile(
    typed: Value,
    expected: Value,
    kind: AnswerKind,
    literals: &[Option<Literal>],
) -> Result<(Value, Value), Said> {
    use Value::*;
    if typed.ty() == expected.ty() {
        return Ok((typed, expected));
    }
    let rotation_matrix = |q| quat::to_mat3(q).map_err(Said::from);
    match (typed, expected) {
        (Vec4(v), Quat(_)) => Ok((Quat(glam::DQuat::from_vec4(v)), expected)),
        (Mat3(_), Quat(q)) if kind == AnswerKind::Rotation => {
            Ok((typed, Mat3(rotation_matrix(q)?)))
        }
        (Mat4(_), Quat(q)) if kind == AnswerKind::Rotation => {
            Ok((typed, Mat4(rotation::homogeneous(rotation_matrix(q)?))))
        }
        // A typed quaternion is compared as a quaternion with the expected matrix's one
        // (up to sign, and scaled to the typed length: every non-zero multiple of q is the
        // same rotation), so its typed decimals are judged to their digits.
        (Quat(t), Mat3(m)) if kind == AnswerKind::Rotation && quat::from_mat3(m).is_ok() => {
            let q = quat::from_mat3(m).map_err(Said::from)?;
            Ok((typed, Quat(to_length_of(q, t))))
        }
        (Quat(t), Mat4(full))
            if kind == AnswerKind::Rotation
                && is_linear(full)
                && quat::from_mat3(rotation::linear(full)).is_ok() =>
        {
            let q = quat::from_mat3(rotation::linear(full)).map_err(Said::from)?;
            Ok((typed, Quat(to_length_of(q, t))))
        }
        (Quat(q), Mat3(_)) if kind == AnswerKind::Rotation => {
            Ok((Mat3(rotation_matrix(q)?), expected))
        }
        (Quat(q), Mat4(_)) if kind == AnswerKind::Rotation => {
            Ok((Mat4(rotation::homogeneous(rotation_matrix(q)?)), expected))
        }
        // A rotation may be typed as a 3x3 or a 4x4 matrix when the expected one is a pure
        // rotation (no translation): compare in the typed size, so typed digits line up.
        (Mat3(_), Mat4(full)) if kind == AnswerKind::Rotation && is_linear(full) => {
            Ok((typed, Mat3(rotation::linear(full))))
        }
        (Mat4(_), Mat3(m)) if kind == AnswerKind::Rotation => {
            Ok((typed, Mat4(rotation::homogeneous(m))))
        }
        (Mat3(m), Mat4(full)) => {
            let block = Mat3(rotation::linear(full));
            Err(
                match compare(&Mat3(m), &block, literals, Tolerance::default(), None) {
                    Comparison::Wrong { entries } => {
                        let named = describe_entries(&entries, &block)
                            .map_or_else(Said::default, |w| w.say(t::ENTRIES, t::ENTRIES, &[]));
                        say(t::WANT_4X4_BLOCK_WRONG, &[], &[("entries", &named)])
                    }
                    _ if is_linear(full) => t::WANT_4X4_LINEAR.said(),
                    _ => t::WANT_4X4_AFFINE.said(),
                },
            )
        }
        (t, e) => {
            let msg = match t {
                Scalar(_) => t::WRONG_TYPE_NUMBER,
                Bool(_) => t::WRONG_TYPE_COMPARISON,
                _ => t::WRONG_TYPE,
            };
            Err(say(
                msg,
                &[],
                &[("want", &e.ty().said()), ("got", &t.ty().said())],
            ))
        }
    }
}

/// Whether `typed` is `candidate` as the grader of `opts` takes it (`literals`: the decimals
/// typed, if any): the same value within the tolerance, and for a rotation the same
/// rotation in any form (a quaternion or a matrix of either size, q or −q).
fn same_as(
    typed: &Value,
    candidate: &Value,
    literals: &[Option<Literal>],
    opts: &JudgeOptions,
) -> bool {
    // A rotation may be written as a quaternion or a matrix of either size.
    let converted;
    let candidate = match opts.kind {
        AnswerKind::Rotation => {
            converted = as_rotation_like(candidate, typed);
            converted.as_ref().unwrap_or(candidate)
        }
        _ => candidate,
    };
    typed.ty() == candidate.ty()
        && matches!(
            compare_rotation_aware(typed, candidate, literals, opts).0,
            Comparison::Equal { .. } | Comparison::MoreDigits { .. }
        )
}

/// Whether a value shown on screen would be graded as the answer `expected` if typed in
/// full: the tutor hides such a value while the exercise is open.
pub fn shows_answer(shown: &Value, expected: &Value, opts: &JudgeOptions) -> bool {
    same_as(shown, expected, &[], opts)
}

/// True when a 4x4 matrix has no translation and the last row [0, 0, 0, 1].
fn is_linear(m: glam::DMat4) -> bool {
    m.col(3) == glam::DVec4::W && m.row(3) == glam::DVec4::W
}

/// A rotation `v` in the form of `like` (quaternion, 3x3 or 4x4 matrix), when it converts.
fn as_rotation_like(v: &Value, like: &Value) -> Option<Value> {
    use Value::*;
    match (v, like) {
        (Quat(q), Mat3(_)) => quat::to_mat3(*q).ok().map(Mat3),
        (Quat(q), Mat4(_)) => quat::to_mat3(*q)
            .ok()
            .map(|m| Mat4(rotation::homogeneous(m))),
        (Mat3(m), Mat4(_)) => Some(Mat4(rotation::homogeneous(*m))),
        (Mat4(m), Mat3(_)) if is_linear(*m) => Some(Mat3(rotation::linear(*m))),
        (Mat3(m), Quat(_)) => quat::from_mat3(*m).ok().map(Quat),
        (Mat4(m), Quat(_)) if is_linear(*m) => quat::from_mat3(rotation::linear(*m)).ok().map(Quat),
        _ => None,
    }
}

/// The unit quaternion `q` scaled to the length of `typed` — unless `typed` is a unit
/// quaternion typed to a few digits (length within 1%), which is compared as unit.
fn to_length_of(q: glam::DQuat, typed: glam::DQuat) -> glam::DQuat {
    let n = quat::norm(typed);
    if (n - 1.0).abs() <= 1e-2 {
        q
    } else {
        quat::scale(q, n)
    }
}
