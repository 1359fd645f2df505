//! Where a step would show its exercise's answer: a live value (or a `$…$` formula of its
//! text) whose expression equals the expected answer as a formula over the lesson's
//! parameters — proved at sampled parameter values, so a coincidence at the current ones
//! (θ = 0 makes many things equal) does not count. The tutor hides such values until the
//! exercise is solved or its solution shown; `gimbal check` refuses such a formula in the
//! text (where nothing can hide it), unless it uses a function the answer may not.

use crate::check::forbid::forbidden_uses;
use crate::check::{AnswerKind, JudgeOptions, Status, judge};
use crate::expr::{Expr, print};

use super::context::{Defs, all_variables, sample_env};
use super::exercise::{JUDGE_SEED, forbidden};
use super::schema::{Kind, Lesson, Step};

/// Whether `shown` equals the answer of `step`'s exercise as a formula over every param
/// and every variable of the exercise (for a rotation, as the same rotation: q or −q, a
/// quaternion or its matrix).
pub fn equals_answer(lesson: &Lesson, defs: &Defs, step: &Step, shown: &Expr) -> bool {
    let Some(ex) = &step.exercise else {
        return false;
    };
    let Ok(expected) = defs.formula(&ex.answer) else {
        return false;
    };
    let vars = all_variables(lesson)
        .into_iter()
        .filter(|v| {
            lesson.params.iter().any(|p| p.name == v.name) || ex.variables.contains(&v.name)
        })
        .collect();
    let options = JudgeOptions {
        kind: match ex.kind {
            Kind::Rotation => AnswerKind::Rotation,
            Kind::Value | Kind::Formula => AnswerKind::Formula,
        },
        vars,
        points: 16,
        seed: JUDGE_SEED,
        ..JudgeOptions::default()
    };
    // The printed tree reads back as the same tree (see tests/notation_roundtrip.rs).
    judge(&print(shown), &expected, &options).is_ok_and(|v| v.status == Status::Correct)
}

/// The indices of `step`'s live values that show its exercise's answer.
pub fn answer_shows(lesson: &Lesson, defs: &Defs, step: &Step) -> Vec<usize> {
    step.show
        .iter()
        .enumerate()
        .filter(|(_, s)| {
            defs.formula(&s.expr)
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
