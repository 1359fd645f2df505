//! Which function arguments are angles (for the diagnoses that change angles).

use crate::expr::args::ANGLE;
use crate::expr::functions::Function;

/// True when every overload of `f` with `arity` parameters takes an angle at `index`.
pub fn is_angle_param(f: &Function, arity: usize, index: usize) -> bool {
    let mut same = f
        .overloads
        .iter()
        .filter(|o| o.params.len() == arity)
        .peekable();
    same.peek().is_some() && same.all(|o| o.params.get(index) == Some(&ANGLE))
}
