//! Judging what a student typed against the expected answer: tolerances (digits typed,
//! relative 1e-9), random test points for formulas, q/−q equivalence for rotations,
//! which entries are wrong, and built-in diagnoses of common mistakes.

pub mod args_angle;
pub mod compare;
pub mod diagnose;
pub mod forbid;
pub mod judge;
pub mod operation;
pub mod options;
pub mod precision;
pub mod sample;
pub mod verdict;

pub use diagnose::Diagnosis;
pub use judge::judge;
pub use options::{AnswerKind, FeedbackRule, JudgeOptions, MIN_POINTS, Tolerance};
pub use sample::{Domain, VarSpec};
pub use verdict::{Status, Verdict};
