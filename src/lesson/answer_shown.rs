//! Where a step would show its exercise's answer: a live value (or a `$…$` formula of its
//! text) whose expression equals the expected answer as a formula over the lesson's
//! parameters — proved at sampled parameter values, so a coincidence at the current ones
//! (θ = 0 makes many things equal) does not count. The tutor hides such values until the
//! exercise is solved or its solution shown; `gimbal check` refuses such a formula in the
//! text (where nothing can hide it), unless it uses a function the answer may not.

use crate::check::forbid::forbidden_uses;
use crate::check::{AnswerKind, JudgeOptions, Status, judge};
use crate::expr::{Env, Expr, ExprKind, Value, eval, print};

use super::context::JUDGE_SEED;
use super::context::{Defs, all_variables, sample_env};
use super::exercise::forbidden;
use super::schema::{Kind, Lesson, Step};

/// Whether `shown` equals the answer of `step`'s exercise as a formula over every param
/// and every variable of the exercise (for a rotation, as the same rotation: q or −q, a
/// quaternion or its matrix).
pub fn equals_answer(lesson: &Lesson, defs: &Defs, step: &Step, shown: &Expr) -> bool {
    relation_to_answer(lesson, defs, step, shown, &Env::new(), &[Relation::Answer]).is_some()
}

/// How a formula shown beside an exercise gives its answer away: it is the answer, or the
/// answer one obvious move away (−a, aᵀ, a⁻¹, a*).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    Answer,
    Negative,
    Transpose,
    Inverse,
    Conjugate,
}

impl Relation {
    /// Every relation, the answer itself first.
    pub const ALL: [Relation; 5] = [
        Relation::Answer,
        Relation::Negative,
        Relation::Transpose,
        Relation::Inverse,
        Relation::Conjugate,
    ];

    /// For an author: "the answer", "the answer's negative", ….
    pub fn describe(self) -> &'static str {
        match self {
            Relation::Answer => "the answer",
            Relation::Negative => "the answer's negative",
            Relation::Transpose => "the answer's transpose",
            Relation::Inverse => "the answer's inverse",
            Relation::Conjugate => "the answer's conjugate",
        }
    }

    /// `e` related so: `e`, `−e`, `transpose(e)`, `inverse(e)`, `conj(e)`.
    fn apply(self, e: &Expr) -> Expr {
        let call = |name: &str| Expr {
            kind: ExprKind::Call {
                name: name.into(),
                name_span: e.span,
                args: vec![e.clone()],
            },
            span: e.span,
        };
        match self {
            Relation::Answer => e.clone(),
            Relation::Negative => Expr {
                kind: ExprKind::Neg(Box::new(e.clone())),
                span: e.span,
            },
            Relation::Transpose => call("transpose"),
            Relation::Inverse => call("inverse"),
            Relation::Conjugate => call("conj"),
        }
    }
}

/// The first of `relations` in which `shown` stands to the answer of `step`'s exercise, as
/// a formula over every param and every variable of the exercise, with the exercise's own
/// data fixed as in `data` (empty without `given`). The answer's period counts (2π − θ is
/// −θ); a relation that does not apply to the answer's type (the transpose of a number) is
/// never met.
pub fn relation_to_answer(
    lesson: &Lesson,
    defs: &Defs,
    step: &Step,
    shown: &Expr,
    data: &Env,
    relations: &[Relation],
) -> Option<Relation> {
    let ex = step.exercise.as_ref()?;
    let expected = defs.formula(&ex.answer).ok()?;
    let vars = all_variables(lesson)
        .into_iter()
        .filter(|v| {
            lesson.params.iter().any(|p| p.name == v.name) || ex.variables.contains(&v.name)
        })
        .collect();
    let period = ex.period.as_ref().and_then(|p| {
        let e = defs.formula(p).ok()?;
        match eval(&e, data) {
            Ok(Value::Scalar(x)) if x > 0.0 => Some(x),
            _ => None,
        }
    });
    let options = JudgeOptions {
        kind: match ex.kind {
            Kind::Rotation => AnswerKind::Rotation,
            Kind::Value | Kind::Formula => AnswerKind::Formula,
        },
        env: data.clone(),
        vars,
        period,
        points: 16,
        seed: JUDGE_SEED,
        ..JudgeOptions::default()
    };
    // One random point first: a formula that differs from the relation there is not it;
    // only the ones that agree are judged at every sample.
    // A formula undefined at four random points (a type error) is no value at all.
    let mut rng = fastrand::Rng::with_seed(JUDGE_SEED);
    let (probe, here) = (0..4)
        .map(|_| {
            let mut probe = data.clone();
            for v in &options.vars {
                probe.set(v.name.clone(), v.domain.sample(&mut rng));
            }
            let here = eval(shown, &probe);
            (probe, here)
        })
        .find(|(_, h)| h.is_ok())?;
    // The printed tree reads back as the same tree (see tests/it/expr/notation.rs).
    let typed = print(shown);
    relations.iter().copied().find(|r| {
        let related = r.apply(&expected);
        // The relation undefined at the point (the transpose of a number) does not apply.
        let (Ok(a), Ok(b)) = (&here, eval(&related, &probe)) else {
            return false;
        };
        may_agree(a, &b, options.kind, period)
            && judge(&typed, &related, &options).is_ok_and(|v| v.status == Status::Correct)
    })
}

/// Whether `a` may be judged equal to `b` (loosely: the judge decides).
fn may_agree(a: &Value, b: &Value, kind: AnswerKind, period: Option<f64>) -> bool {
    let close = |a: &Value, b: &Value| a.approx_eq(b, 1e-4, 1e-6);
    match (a, b, period) {
        (Value::Scalar(x), Value::Scalar(y), Some(p)) => {
            let d = (x - y).rem_euclid(p);
            d.min(p - d) < 1e-4 * p
        }
        (Value::Quat(q), _, _) if kind == AnswerKind::Rotation => {
            close(a, b) || close(&Value::Quat(-*q), b) || b.ty() != a.ty()
        }
        _ if a.ty() == b.ty() => close(a, b),
        // A rotation in another form, or a vec4 for a quaternion: the judge reconciles.
        _ => kind == AnswerKind::Rotation || matches!((a, b), (Value::Vec4(_), Value::Quat(_))),
    }
}

/// The indices of `step`'s live values that show its exercise's answer, and those the
/// lesson marks `until_solved`.
pub fn answer_shows(lesson: &Lesson, defs: &Defs, step: &Step) -> Vec<usize> {
    step.show
        .iter()
        .enumerate()
        .filter(|(_, s)| {
            (s.until_solved && step.exercise.is_some())
                || defs
                    .formula(&s.expr)
                    .is_ok_and(|e| equals_answer(lesson, defs, step, &e))
        })
        .map(|(i, _)| i)
        .collect()
}

/// A `$…$` formula of `step`'s text or prompt that gives its exercise's answer away: equal
/// to it, and written without the functions the answer may not use.
pub fn answer_in_text<'a>(lesson: &Lesson, defs: &Defs, step: &'a Step) -> Option<&'a str> {
    let ex = step.exercise.as_ref()?;
    let banned = forbidden(lesson, step, ex);
    let env = sample_env(lesson, &Default::default());
    let texts = step.text.all().into_iter().chain(ex.prompt.all());
    texts
        .flat_map(|t| super::text::formula_spans(t).unwrap_or_default())
        .map(|(_, src)| src)
        .find(|src| {
            let Ok(parsed) = crate::expr::parse(src) else {
                return false;
            };
            forbidden_uses(&parsed, &banned, &env).is_empty()
                && defs
                    .expand(&parsed)
                    .is_ok_and(|e| equals_answer(lesson, defs, step, &e))
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;

    /// A lesson with one param θ and one exercise whose answer is `answer` (of `kind`).
    fn lesson(answer: &str, kind: &str, period: &str) -> Lesson {
        toml::from_str(&format!(
            r#"
format_version = 1
id = "l"
title = "L"
order = 1
[[params]]
name = "theta"
value = 30
min = -180
max = 180
step = 15
unit = "deg"
[[steps]]
id = "s"
title = "S"
text = "T"
[steps.exercise]
id = "e"
prompt = "P"
kind = "{kind}"
answer = "{answer}"
{period}
"#
        ))
        .unwrap()
    }

    fn relation(l: &Lesson, shown: &str) -> Option<Relation> {
        let defs = Defs::new(&l.defs).unwrap();
        let e = parse(shown).unwrap();
        relation_to_answer(l, &defs, &l.steps[0], &e, &Env::new(), &Relation::ALL)
    }

    #[test]
    fn a_formula_one_move_from_the_answer_is_named_by_its_move() {
        let m = lesson("rot_z(theta) * scale(1, 2, 3)", "value", "");
        assert_eq!(
            relation(&m, "rot_z(theta) * scale(1, 2, 3)"),
            Some(Relation::Answer)
        );
        assert_eq!(
            relation(&m, "-(rot_z(theta) * scale(1, 2, 3))"),
            Some(Relation::Negative)
        );
        assert_eq!(
            relation(&m, "scale(1, 2, 3) * rot_z(-theta)"),
            Some(Relation::Transpose)
        );
        assert_eq!(
            relation(&m, "scale(1, 1/2, 1/3) * rot_z(-theta)"),
            Some(Relation::Inverse)
        );
        assert_eq!(
            relation(&m, "rot_z(theta)"),
            None,
            "a factor is not the answer"
        );
        let q = lesson("quat(sin(theta), 0, 0, 2)", "value", "");
        assert_eq!(
            relation(&q, "quat(-sin(theta), 0, 0, 2)"),
            Some(Relation::Conjugate)
        );
        // Equal only at θ = 0 is a coincidence, not the answer.
        assert_eq!(relation(&q, "quat(0, 0, 0, 2)"), None);
    }

    #[test]
    fn the_period_counts_and_a_rotation_is_the_same_in_any_form() {
        let angle = lesson("2*pi - theta", "value", "period = \"2*pi\"");
        assert_eq!(relation(&angle, "-theta"), Some(Relation::Answer));
        let turn = lesson("rot_x(theta)", "rotation", "");
        assert_eq!(
            relation(&turn, "quat_axis_angle([1, 0, 0], theta)"),
            Some(Relation::Answer)
        );
        assert_eq!(relation(&turn, "rot_x(-theta)"), Some(Relation::Transpose));
        // A type error is no value at all.
        assert_eq!(relation(&turn, "[1, 2] + 3"), None);
    }
}
