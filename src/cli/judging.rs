//! `gimbal judge --expect EXPR [--kind …] [--var NAME=LO..HI]... [--let NAME=VALUE]... [--json] ANSWER`.

use super::output::{say, warn};
use std::process::ExitCode;

use super::KindArg;
use super::evaluate::bindings;
use crate::check::{AnswerKind, Domain, JudgeOptions, Status, VarSpec, judge};
use crate::expr::{evaluate, parse};

fn var_spec(s: &str) -> Result<VarSpec, String> {
    let (name, range) = s
        .split_once('=')
        .ok_or_else(|| format!("--var {s}: expected NAME=LO..HI"))?;
    let (lo, hi) = range
        .split_once("..")
        .ok_or_else(|| format!("--var {s}: expected a range LO..HI"))?;
    let num = |t: &str| match evaluate(t, &crate::expr::Env::new()) {
        Ok(crate::expr::Value::Scalar(x)) => Ok(x),
        _ => Err(format!("--var {s}: '{t}' is not a number")),
    };
    let (lo, hi) = (num(lo)?, num(hi)?);
    if !(lo < hi) {
        return Err(format!("--var {s}: the range needs LO < HI"));
    }
    let name = match parse(name.trim()).map(|e| e.kind) {
        Ok(crate::expr::ExprKind::Var(n)) => n,
        _ => return Err(format!("--var {s}: '{name}' is not a variable name")),
    };
    Ok(VarSpec {
        name,
        domain: Domain::Scalar { lo, hi },
    })
}

pub fn run(
    answer: &str,
    expect: &str,
    kind: KindArg,
    vars: &[String],
    lets: &[String],
    as_json: bool,
) -> ExitCode {
    let setup = || -> Result<_, String> {
        let env = bindings(lets)?;
        let vars = vars
            .iter()
            .map(|v| var_spec(v))
            .collect::<Result<Vec<_>, _>>()?;
        if kind == KindArg::Formula && vars.is_empty() {
            return Err(
                "--kind formula needs the formula's variables: --var NAME=LO..HI (repeatable)"
                    .into(),
            );
        }
        // The rendered error starts on its own line, so that its caret stands under it.
        let expected = parse(expect)
            .map_err(|e| format!("--expect does not parse:\n{}", e.render(expect).en()))?;
        let kind = match kind {
            KindArg::Value => AnswerKind::Value,
            KindArg::Formula => AnswerKind::Formula,
            KindArg::Rotation => AnswerKind::Rotation,
        };
        Ok((
            expected,
            JudgeOptions {
                kind,
                env,
                vars,
                points: 16,
                seed: 1,
                ..JudgeOptions::default()
            },
        ))
    };
    let (expected, options) = match setup() {
        Ok(s) => s,
        Err(m) => {
            warn(format!("gimbal judge: {m}"));
            return ExitCode::from(2);
        }
    };
    let verdict = match judge(answer, &expected, &options) {
        Ok(v) => v,
        Err(e) => {
            warn(format!(
                "gimbal judge: the expected answer cannot be evaluated:\n{}",
                e.render(expect).en()
            ));
            return ExitCode::from(2);
        }
    };
    if as_json {
        say(verdict.to_json());
    } else {
        say(verdict.status.name());
        if let Some(i) = &verdict.interpreted {
            say(format!("interpreted as: {i}"));
        }
        say(verdict.message.en());
        for n in &verdict.notes {
            say(format!("note: {}", n.en()));
        }
        if let Some(d) = verdict.diagnosis {
            say(format!("diagnosis: {}", d.code()));
        }
    }
    // The exit code tells a script the verdict: 0 correct, 1 incorrect or invalid.
    if verdict.status == Status::Correct {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
