//! `gimbal test` output: one line per failure and a summary, JSON (like Exercism's
//! results.json), or JUnit XML for CI dashboards.

use serde_json::json;

use super::runner::Outcome;

/// `lessons/x.toml: lesson/step/exercise: input `…`: why` per failure, then `N passed, N failed`.
pub fn text(outcomes: &[Outcome]) -> String {
    let mut s = String::new();
    for o in outcomes.iter().filter(|o| !o.passed) {
        s.push_str(&format!(
            "{}: {}/{}/{}: input `{}`: {}\n",
            o.path, o.lesson, o.step, o.exercise, o.input, o.message
        ));
    }
    s.push_str(&summary(outcomes));
    s.push('\n');
    s
}

/// `N passed, N failed`.
pub fn summary(outcomes: &[Outcome]) -> String {
    let passed = outcomes.iter().filter(|o| o.passed).count();
    format!("{passed} passed, {} failed", outcomes.len() - passed)
}

/// `{"status": "pass"|"fail", "passed", "failed", "tests": [{lesson, step, exercise, input,
/// expected, got, status, message}]}`.
pub fn json(outcomes: &[Outcome]) -> String {
    let passed = outcomes.iter().filter(|o| o.passed).count();
    let tests: Vec<_> = outcomes
        .iter()
        .map(|o| {
            json!({
                "lesson": o.lesson,
                "step": o.step,
                "exercise": o.exercise,
                "input": o.input,
                "expected": o.expected,
                "got": o.got,
                "status": if o.passed { "pass" } else { "fail" },
                "message": o.message,
            })
        })
        .collect();
    let doc = json!({
        "status": if passed == outcomes.len() { "pass" } else { "fail" },
        "passed": passed,
        "failed": outcomes.len() - passed,
        "tests": tests,
    });
    serde_json::to_string_pretty(&doc).unwrap_or_else(|_| "{}".into())
}

fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if (c as u32) < 0x20 && c != '\n' && c != '\t' => {
                out.push_str(&format!("&#x{:X};", c as u32))
            }
            c => out.push(c),
        }
    }
    out
}

/// JUnit XML: one testsuite per lesson, one testcase per scripted test.
pub fn junit(outcomes: &[Outcome]) -> String {
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let failed = outcomes.iter().filter(|o| !o.passed).count();
    s.push_str(&format!(
        "<testsuites name=\"gimbal\" tests=\"{}\" failures=\"{failed}\">\n",
        outcomes.len()
    ));
    let mut lessons: Vec<&str> = outcomes.iter().map(|o| o.lesson.as_str()).collect();
    lessons.dedup();
    for lesson in lessons {
        let cases: Vec<&Outcome> = outcomes.iter().filter(|o| o.lesson == lesson).collect();
        let f = cases.iter().filter(|o| !o.passed).count();
        s.push_str(&format!(
            "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{f}\">\n",
            xml_escape(lesson),
            cases.len()
        ));
        for o in cases {
            let name = format!("{}/{}: {}", o.step, o.exercise, o.input);
            s.push_str(&format!(
                "    <testcase classname=\"{}\" name=\"{}\"",
                xml_escape(lesson),
                xml_escape(&name)
            ));
            if o.passed {
                s.push_str("/>\n");
            } else {
                s.push_str(&format!(
                    ">\n      <failure message=\"{}\">expected {}, got {}</failure>\n    </testcase>\n",
                    xml_escape(&o.message),
                    xml_escape(&o.expected),
                    xml_escape(&o.got)
                ));
            }
        }
        s.push_str("  </testsuite>\n");
    }
    s.push_str("</testsuites>\n");
    s
}
