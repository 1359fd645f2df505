//! The expression language: evaluation, hostile and generated input, and the notation
//! the formula printer writes read back.

mod eval;
mod fuzz;
mod hostile;
mod notation;
