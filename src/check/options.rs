//! What an exercise asks for and how strictly an answer is compared.

use crate::expr::{Env, Expr};
use crate::text::Said;

use super::sample::VarSpec;

/// What kind of answer an exercise asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AnswerKind {
    /// A value at the current parameters (a number, vector, matrix, quaternion).
    #[default]
    Value,
    /// A formula in the exercise's variables, compared at random points.
    Formula,
    /// A rotation: `q` and `−q` are both right, and a quaternion and its matrix are the same answer.
    Rotation,
}

/// How close a number must be to the expected one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tolerance {
    /// The default: a number typed with decimals is judged to the digits typed (rounded or
    /// truncated), and needs at least `min_significant` significant digits unless it is exact;
    /// everything else is compared at relative 1e-9 with an absolute floor of 1e-12.
    Digits { min_significant: u32 },
    /// `|typed − expected| ≤ rel · scale + abs` for every entry.
    Relative { rel: f64, abs: f64 },
}

impl Default for Tolerance {
    fn default() -> Self {
        Tolerance::Digits { min_significant: 3 }
    }
}

/// A lesson's own feedback rule: when the typed answer equals `when`, say `message`
/// (the lesson's text in each language).
#[derive(Debug, Clone, PartialEq)]
pub struct FeedbackRule {
    pub when: Expr,
    pub message: Said,
}

/// Everything `judge` needs besides the two answers.
#[derive(Debug, Clone, Default)]
pub struct JudgeOptions {
    pub kind: AnswerKind,
    /// The fixed names (lesson parameters at their current values, `let`s).
    pub env: Env,
    /// The formula variables and the ranges they are sampled from (formula answers).
    pub vars: Vec<VarSpec>,
    pub tolerance: Tolerance,
    /// Compare scalars modulo this period (e.g. 2π for angles).
    pub period: Option<f64>,
    /// Random points a formula is compared at (at least 12 are used).
    pub points: usize,
    pub seed: u64,
    /// Tried before the built-in diagnoses; the first match wins.
    pub feedback: Vec<FeedbackRule>,
    /// Functions (canonical names) the answer may not use: an answer that does is not
    /// graded (see `forbid`).
    pub forbidden: Vec<String>,
    /// Variables the student sees in degrees: a counterexample names them so (`θ = 10°`),
    /// though they are radians inside.
    pub degrees: Vec<String>,
}

/// Fewest random points a formula is compared at.
pub const MIN_POINTS: usize = 12;

/// Every name an answer may read, with a value of its type, from which `forbid` reads
/// the operand types of an operation: `fixed` as they are, then each of `vars` sampled
/// once (in order, from one generator seeded with `seed`). The one type environment of
/// every tool: the judge passes its fixed names and its formula variables (`type_env(&o.env,
/// &o.vars, o.seed)`); the tools that see a whole lesson (the scratchpad, through
/// `lesson::context::sample_env`) pass the params at their starting values and every var
/// of the lesson, which the judge's environment lacks when the exercise does not ask for
/// a formula in them.
pub fn type_env(fixed: &Env, vars: &[VarSpec], seed: u64) -> Env {
    let mut rng = fastrand::Rng::with_seed(seed);
    let mut env = fixed.clone();
    for v in vars {
        env.set(v.name.clone(), v.domain.sample(&mut rng));
    }
    env
}

impl JudgeOptions {
    /// The forbidden functions and operations `e` uses (see [`super::forbid`]): what every
    /// tool that evaluates a student's input asks before it computes anything.
    pub fn refused(&self, e: &Expr) -> Vec<&'static str> {
        if self.forbidden.is_empty() {
            return Vec::new();
        }
        let env = type_env(&self.env, &self.vars, self.seed);
        super::forbid::forbidden_uses(e, &self.forbidden, &env)
    }
}
