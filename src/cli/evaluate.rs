//! `gimbal eval EXPR [--let NAME=VALUE]... [--json]`, and `gimbal eval -` for one expression per line.

use super::output::{say, warn};
use std::io::BufRead;
use std::process::ExitCode;

use serde_json::json;

use crate::expr::names::resolve;
use crate::expr::notes::radian_notes;
use crate::expr::{Env, ExprError, evaluate};

/// Parse `NAME=EXPR` bindings into an environment (each may use the earlier ones).
pub fn bindings(lets: &[String]) -> Result<Env, String> {
    let mut env = Env::new();
    for l in lets {
        let Some((name, src)) = l.split_once('=') else {
            return Err(format!("--let {l}: expected NAME=VALUE"));
        };
        let name = name.trim();
        let value =
            evaluate(src, &env).map_err(|e| format!("--let {name}:\n{}", e.render(src).en()))?;
        let canonical = match crate::expr::parse(name).map(|e| e.kind) {
            Ok(crate::expr::ExprKind::Var(n)) => n,
            _ => return Err(format!("--let {name}: '{name}' is not a variable name")),
        };
        env.set(canonical, value);
    }
    Ok(env)
}

/// `src` evaluated, its names read against the `--let` names (`thetax` as `theta_x`).
fn read(src: &str, env: &Env) -> Result<crate::expr::Value, ExprError> {
    let parsed = crate::expr::parse(src)?;
    let (parsed, _) = resolve(src, &parsed, &env.names().collect::<Vec<_>>());
    crate::expr::eval(&parsed, env)
}

fn error_json(e: &ExprError) -> serde_json::Value {
    json!({ "error": e.message.en(), "span": [e.span.start, e.span.end] })
}

pub fn run(expr: &str, lets: &[String], as_json: bool) -> ExitCode {
    let env = match bindings(lets) {
        Ok(env) => env,
        Err(m) => {
            warn(format!("gimbal eval: {m}"));
            return ExitCode::from(2);
        }
    };
    if expr == "-" {
        return run_lines(&env, as_json);
    }
    if let Ok(parsed) = crate::expr::parse(expr) {
        let (parsed, read) = resolve(expr, &parsed, &env.names().collect::<Vec<_>>());
        for note in read.iter().chain(&radian_notes(&parsed)) {
            warn(format!("note: {}", note.en()));
        }
    }
    match read(expr, &env) {
        Ok(v) if as_json => {
            say(v.to_json());
            ExitCode::SUCCESS
        }
        Ok(v) => {
            say(v.pretty());
            ExitCode::SUCCESS
        }
        Err(e) if as_json => {
            say(error_json(&e));
            ExitCode::FAILURE
        }
        Err(e) => {
            warn(e.render(expr).en());
            ExitCode::FAILURE
        }
    }
}

/// One expression per stdin line, one result per line, continuing past errors.
fn run_lines(env: &Env, as_json: bool) -> ExitCode {
    let mut failed = false;
    for line in std::io::stdin().lock().lines() {
        let line = match line {
            Ok(l) => l,
            Err(e) => {
                warn(format!("gimbal eval: cannot read stdin: {e}"));
                return ExitCode::FAILURE;
            }
        };
        let result = read(&line, env);
        failed |= result.is_err();
        match (result, as_json) {
            (Ok(v), true) => say(v.to_json()),
            (Ok(v), false) => say(v.inline()),
            (Err(e), true) => say(error_json(&e)),
            (Err(e), false) => say(format!(
                "error: {}",
                e.render(&line).en().replace('\n', "\n       ")
            )),
        }
    }
    if failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}
