//! From an exercise in a lesson to the checker's options, and judging one typed answer —
//! the one path used by the tutor, `gimbal test` and `gimbal check`.

use crate::check::{AnswerKind, FeedbackRule, JudgeOptions, Tolerance, VarSpec, Verdict, judge};
use crate::expr::{Env, Expr, ExprError, Value, eval};

use super::context::{Defs, JUDGE_SEED, variables_named};
use super::given::{DrawError, Instance, Seed, Written, draw};
use super::schema::{Exercise, Kind, Lesson, Step};
use crate::check::forbid::entry_names;
use crate::text::Said;
use crate::text::check as t;

/// An exercise ready to judge answers: its expected expression (defs expanded) and options.
#[derive(Debug, Clone)]
pub struct Prepared {
    pub expected: Expr,
    pub options: JudgeOptions,
}

/// What can be wrong with an exercise itself (not with an answer).
#[derive(Debug, Clone, PartialEq)]
pub enum ExerciseError {
    /// A formula (answer, period, rule) does not parse or evaluate; `what` names it.
    Formula { what: Said, error: ExprError },
}

impl std::fmt::Display for ExerciseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ExerciseError::Formula { what, error } => write!(f, "{}: {error}", what.en()),
        }
    }
}

impl ExerciseError {
    /// The fault in every language, for the student who meets it.
    pub fn said(&self) -> Said {
        match self {
            ExerciseError::Formula { what, error } => what.then(": ", &error.message),
        }
    }
}

fn kind(k: Kind) -> AnswerKind {
    match k {
        Kind::Value => AnswerKind::Value,
        Kind::Formula => AnswerKind::Formula,
        Kind::Rotation => AnswerKind::Rotation,
    }
}

/// The functions and operations `ex` (of `step`) does not take in an answer, by canonical
/// name: what the lesson and the step teach and what the exercise forbids, less what it
/// allows (`"mat * mat"` stands for both matrix products).
pub fn forbidden(lesson: &Lesson, step: &Step, ex: &Exercise) -> Vec<String> {
    let canon = |n: &String| -> Vec<String> {
        entry_names(n).map_or_else(
            || vec![n.clone()],
            |names| names.into_iter().map(str::to_string).collect(),
        )
    };
    let allowed: Vec<String> = ex.allow.iter().flat_map(canon).collect();
    let mut out: Vec<String> = Vec::new();
    for name in lesson
        .teaches
        .iter()
        .chain(&step.teaches)
        .chain(&ex.forbid)
        .flat_map(canon)
    {
        if !allowed.contains(&name) && !out.contains(&name) {
            out.push(name);
        }
    }
    out
}

/// Whom an exercise's data are drawn for: the student id and the class secret (empty
/// when none is configured).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Student<'a> {
    pub id: &'a str,
    pub secret: &'a [u8],
}

/// The student every script uses (`gimbal replay`, `gimbal test`), so runs repeat.
pub const SCRIPT_STUDENT: &str = "replay";

/// The data of variant `variant` of `ex` for `student`, with `env` holding the lesson's
/// names (constraints may read them). An exercise without `given` has empty data.
pub fn instance(
    lesson: &Lesson,
    defs: &Defs,
    ex: &Exercise,
    env: &Env,
    student: Student<'_>,
    variant: u32,
) -> Result<Instance, DrawError> {
    if ex.given.is_empty() {
        return Ok(Instance::default());
    }
    let constraints = ex
        .constraints
        .iter()
        .map(|c| {
            defs.formula(c)
                .map_err(|e| DrawError::Constraint(e.message.en().to_string()))
        })
        .collect::<Result<Vec<_>, _>>()?;
    draw(
        &ex.given,
        &constraints,
        env,
        &Seed {
            secret: student.secret,
            student: student.id,
            lesson: &lesson.id,
            exercise: &ex.id,
            variant,
        },
    )
}

/// Prepare `ex` (the exercise of `step`) with the params as in `env` (the values the
/// student sees) and the exercise's own data `data`.
pub fn prepare(
    lesson: &Lesson,
    step: &Step,
    defs: &Defs,
    ex: &Exercise,
    env: &Env,
    data: &Instance,
) -> Result<Prepared, ExerciseError> {
    let env = &data.env(env);
    let formula = |what: Said, f: &super::formula::Formula| {
        defs.formula(f)
            .map_err(|error| ExerciseError::Formula { what, error })
    };
    let expected = formula(t::THE_ANSWER.said(), &ex.answer)?;
    let period = match &ex.period {
        Some(p) => {
            let e = formula(t::THE_PERIOD.said(), p)?;
            match eval(&e, env) {
                Ok(Value::Scalar(x)) if x > 0.0 => Some(x),
                Ok(other) => {
                    return Err(ExerciseError::Formula {
                        what: t::THE_PERIOD.said(),
                        error: ExprError::new(
                            t::PERIOD_NOT_POSITIVE.with(&[("value", &other.inline())]),
                            e.span,
                        ),
                    });
                }
                Err(error) => {
                    return Err(ExerciseError::Formula {
                        what: t::THE_PERIOD.said(),
                        error,
                    });
                }
            }
        }
        None => None,
    };
    let feedback = ex
        .feedback
        .iter()
        .enumerate()
        .map(|(i, r)| {
            Ok(FeedbackRule {
                when: formula(t::FEEDBACK_RULE.with(&[("n", &(i + 1))]), &r.when)?,
                // The lesson's feedback in each language, joined to the verdict per language.
                message: Said::from_fn(|lang| {
                    data.render(r.message.get(lang.code()), Written::Shown)
                }),
            })
        })
        .collect::<Result<Vec<_>, ExerciseError>>()?;
    let tolerance = match (ex.tolerance, ex.digits) {
        (Some(rel), _) => Tolerance::Relative {
            rel,
            abs: rel * 1e-3,
        },
        (None, Some(d)) => Tolerance::Digits { min_significant: d },
        (None, None) => Tolerance::default(),
    };
    let vars = variables_named(lesson, &ex.variables);
    let env = fixed_names(env, &vars);
    Ok(Prepared {
        expected,
        options: JudgeOptions {
            kind: kind(ex.kind),
            env,
            vars,
            tolerance,
            period,
            points: 16,
            seed: JUDGE_SEED,
            feedback,
            forbidden: forbidden(lesson, step, ex),
            degrees: lesson
                .params
                .iter()
                .filter(|p| p.unit == crate::lesson::schema::Unit::Deg)
                .map(|p| p.name.clone())
                .collect(),
        },
    })
}

/// The names of `env` an answer is judged with: all but the formula's variables `vars`,
/// which are sampled and must not also be fixed.
fn fixed_names(env: &Env, vars: &[VarSpec]) -> Env {
    let mut fixed = Env::new();
    for name in env.names() {
        if !vars.iter().any(|v| v.name == name)
            && let Some(v) = env.get(name)
        {
            fixed.set(name, v);
        }
    }
    fixed
}

impl Prepared {
    /// The fixed names [`prepare`] would have given `options.env` with the params as in
    /// `env` and the data `data`: what `expected` is evaluated in after a slider turn,
    /// without preparing (expanding the formulas of) the exercise again.
    pub fn env_at(&self, env: &Env, data: &Instance) -> Env {
        fixed_names(&data.env(env), &self.options.vars)
    }

    /// Judge one typed answer. `Err` is a fault of the exercise (its answer is undefined here).
    pub fn judge(&self, typed: &str) -> Result<Verdict, ExerciseError> {
        judge(typed, &self.expected, &self.options).map_err(|error| ExerciseError::Formula {
            what: t::THE_ANSWER.said(),
            error,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::Span;
    use crate::text::Lang;

    #[test]
    fn a_fault_of_the_exercise_is_said_in_each_language_and_displayed_in_english() {
        let e = ExerciseError::Formula {
            what: t::THE_PERIOD.said(),
            error: ExprError::new(
                t::PERIOD_NOT_POSITIVE.with(&[("value", &"-1")]),
                Span::new(0, 1),
            ),
        };
        assert_eq!(
            e.to_string(),
            "the period: must be a positive number, got -1"
        );
        assert_eq!(e.said().get(Lang::Ko), "주기: 양수여야 하는데 -1입니다");
    }
}
