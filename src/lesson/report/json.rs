//! A report as JSON: `{"status": "pass"|"fail"|"error", "passed", "failed", "errors",
//! "tests": [...]}`, one entry per case.

use serde_json::{Value, json};

use super::{Case, FileReport, Report};

/// One case as a JSON object; every entry has `path`, `lesson`, `status` and `message`.
fn entry(f: &FileReport, case: Case<'_>) -> Value {
    match case {
        Case::Checked => json!({
            "path": f.path,
            "lesson": f.lesson,
            "name": "check",
            "status": "pass",
            "message": "no problems",
        }),
        Case::Problem(p) => json!({
            "path": f.path,
            "lesson": f.lesson,
            "name": p.stage.name(),
            "line": p.diagnostic.line,
            "col": p.diagnostic.col,
            "status": "error",
            "message": p.diagnostic.message,
        }),
        Case::Test(o) => json!({
            "path": o.path,
            "line": o.line,
            "lesson": o.lesson,
            "step": o.step,
            "exercise": o.exercise,
            "name": o.name(),
            "test": o.index + 1,
            "variant": o.variant,
            "input": o.input,
            "expected": o.expected,
            "got": o.got,
            "status": o.status(),
            "message": o.message,
        }),
    }
}

/// The report as pretty-printed JSON.
pub fn json(report: &Report) -> String {
    let c = report.counts();
    let tests: Vec<Value> = report
        .files
        .iter()
        .flat_map(|f| f.cases().into_iter().map(move |case| entry(f, case)))
        .collect();
    let doc = json!({
        "status": c.status(),
        "passed": c.passed,
        "failed": c.failed,
        "errors": c.errors,
        "tests": tests,
    });
    serde_json::to_string_pretty(&doc).unwrap_or_else(|_| "{}".into())
}
