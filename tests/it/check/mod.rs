//! The checker (`gimbal::check`): verdicts, diagnoses, and their Korean texts.

mod judge;
mod korean;
