//! The expression language shared by lessons and answers: a lexer and parser with byte
//! spans, values (scalar, vec3, vec4, mat3, mat4, quat, bool), and an evaluator whose
//! function table calls the core math library.

pub mod args;
pub mod ast;
pub mod env;
pub mod error;
pub mod eval;
pub mod functions;
pub mod lexer;
mod math_words;
pub mod names;
pub mod notes;
pub mod parser;
pub mod print;
pub mod product;
pub mod say;
pub mod suggest;
pub mod value;

pub use ast::{BinOp, Expr, ExprKind};
pub use env::Env;
pub use error::{ExprError, Span};
pub use eval::eval;
pub use parser::parse;
pub use print::print;
pub use value::{Type, Value};

/// Parse and evaluate `src` in one step.
pub fn evaluate(src: &str, env: &Env) -> Result<Value, ExprError> {
    eval(&parse(src)?, env)
}
