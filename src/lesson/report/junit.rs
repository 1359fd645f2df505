//! A report as JUnit XML, valid against the common Ant/Jenkins JUnit schema
//! (tests/fixtures/junit.xsd): a testsuite per lesson file with `tests`, `failures`,
//! `errors`, `skipped` and `time`; a testcase per case, with `<error>` for a problem or an
//! exercise that cannot judge and `<failure>` for a test that got the wrong verdict.
//! Each testcase has `file` and `line` (GitLab links them) and a name that stays the same
//! from run to run: `lesson/step/exercise test N variant V` for a scripted test.

use std::time::Duration;

use super::{Case, Counts, FileReport, Report, test_place};

fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            // XML 1.0 cannot carry other control characters at all, not even escaped.
            '\n' | '\t' => out.push(c),
            c if c.is_control() => out.push_str(&format!("\\u{{{:x}}}", c as u32)),
            c => out.push(c),
        }
    }
    out
}

/// Seconds, as JUnit's `time` attributes have them.
fn seconds(d: Duration) -> String {
    format!("{:.3}", d.as_secs_f64())
}

/// ` line="12"`, or nothing when the line is not known.
fn line_attribute(line: usize) -> String {
    if line == 0 {
        String::new()
    } else {
        format!(" line=\"{line}\"")
    }
}

/// One testcase element.
fn testcase(f: &FileReport, case: Case<'_>) -> String {
    let class = xml_escape(f.name());
    match case {
        Case::Checked => format!(
            "    <testcase classname=\"{class}\" name=\"check\" file=\"{}\" time=\"{}\"/>\n",
            xml_escape(&f.path),
            seconds(f.time)
        ),
        Case::Problem(p) => {
            let d = &p.diagnostic;
            // Named by what is wrong, not where: the name stays when lines move.
            format!(
                "    <testcase classname=\"{class}\" name=\"{}: {}\" file=\"{}\"{} time=\"0.000\">\n      <error type=\"{}\" message=\"{}\">{}</error>\n    </testcase>\n",
                p.stage.name(),
                xml_escape(&d.message),
                xml_escape(&d.path),
                line_attribute(d.line),
                p.stage.name(),
                xml_escape(&d.message),
                xml_escape(&d.to_string())
            )
        }
        Case::Test(o) => {
            // Named by lesson, step, exercise, the test's index and the variant: never by
            // the line (it moves) or the data drawn (they change with the class secret).
            let open = format!(
                "    <testcase classname=\"{class}\" name=\"{}\" file=\"{}\"{} time=\"{}\"",
                xml_escape(&o.name()),
                xml_escape(&o.path),
                line_attribute(o.line),
                seconds(o.time)
            );
            let input = xml_escape(&format!("input: {}\n", o.shown_input()));
            let place = xml_escape(&test_place(o));
            match o.status() {
                "pass" => format!("{open}/>\n"),
                "fail" => format!(
                    "{open}>\n      <failure type=\"verdict\" message=\"{}\">{input}expected: {}\ngot: {}\nat {place}</failure>\n    </testcase>\n",
                    xml_escape(&o.message),
                    xml_escape(&o.expected),
                    xml_escape(&o.got)
                ),
                _ => format!(
                    "{open}>\n      <error type=\"exercise\" message=\"{}\">{input}the exercise cannot judge answers: {}\nexpected: {}\nat {place}</error>\n    </testcase>\n",
                    xml_escape(&o.message),
                    xml_escape(&o.message),
                    xml_escape(&o.expected)
                ),
            }
        }
    }
}

/// The report as a JUnit XML document.
pub fn junit(report: &Report) -> String {
    let c = report.counts();
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<testsuites name=\"gimbal\" tests=\"{}\" failures=\"{}\" errors=\"{}\" time=\"{}\">\n",
        c.total(),
        c.failed,
        c.errors,
        seconds(report.time)
    ));
    for f in &report.files {
        let cases = f.cases();
        let fc = Counts::of(cases.iter().copied());
        s.push_str(&format!(
            "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"0\" time=\"{}\">\n",
            xml_escape(f.name()),
            fc.total(),
            fc.failed,
            fc.errors,
            seconds(f.total_time())
        ));
        for case in cases {
            s.push_str(&testcase(f, case));
        }
        s.push_str("  </testsuite>\n");
    }
    s.push_str("</testsuites>\n");
    s
}
