//! What a student copies into the answer box must read there as it reads on screen: a
//! `show` label written as a formula (`Rz(θ)`, `a · x`, `2xz`) reads as the value it labels
//! (`q1·q2` over a Hamilton product would read as the dot product, a number). A label the
//! box cannot evaluate for its words (`general (1, 1)`) is a caption; one with `·` or `×`
//! that it cannot evaluate for the operands' types is refused. (The `$…$` formulas of
//! every text must parse, see `text`; the printer writes them back as they read.)

use super::*;
use crate::expr::names::resolve;
use crate::expr::value::{ABS_TOL, REL_TOL};
use crate::expr::{ExprKind, Value, eval};
use crate::lesson::schema::Step;

impl Checker<'_> {
    /// The step's labels (in the second pass).
    pub(super) fn readable(&mut self, step: &Step) {
        if !self.evaluate {
            return;
        }
        let sid = &step.id;
        for s in &step.show {
            for label in s.label.all() {
                self.label_reads_as_its_value(sid, label, &s.expr);
            }
        }
    }

    /// A label that parses and evaluates is the value it labels at every param sample.
    fn label_reads_as_its_value(&mut self, sid: &str, label: &str, f: &Formula) {
        let Ok(parsed) = parse(label) else { return };
        if matches!(parsed.kind, ExprKind::Var(_) | ExprKind::Number { .. }) {
            return; // a name or a number: a caption, not a formula
        }
        let Ok(expr) = self.defs.formula(f) else {
            return;
        };
        let mut known: Vec<String> = self.lesson.params.iter().map(|p| p.name.clone()).collect();
        known.extend(self.defs.names().map(str::to_string));
        let known: Vec<&str> = known.iter().map(String::as_str).collect();
        let (read, _) = resolve(label, &parsed, &known);
        let Ok(read) = self.defs.expand(&read) else {
            return;
        };
        for env in self.param_envs() {
            let Ok(shown) = eval(&expr, &env) else {
                continue;
            };
            let said = match eval(&read, &env) {
                Ok(v) => v,
                // A label with names the box does not know (words) is a caption.
                Err(_) if read.variables().iter().any(|(n, _)| env.get(n).is_none()) => return,
                Err(_) if !label.contains(['·', '×']) => return,
                Err(e) => {
                    self.formula_error(
                        f,
                        &format!("step '{sid}' show label '{label}'"),
                        format!(
                            "the answer box does not read the label: {}; write it as the box reads it",
                            e.message.en()
                        ),
                    );
                    return;
                }
            };
            // `Ry(θ)` (a mat4) over the 3x3 block it is shown as reads as it.
            let said = match (said, shown) {
                (Value::Mat4(m), Value::Mat3(_)) => Value::Mat3(glam::DMat3::from_mat4(m)),
                (v, _) => v,
            };
            if said.ty() != shown.ty() || !said.approx_eq(&shown, REL_TOL, ABS_TOL) {
                self.formula_error(
                    f,
                    &format!("step '{sid}' show label '{label}'"),
                    format!(
                        "the answer box reads the label as {}, but the value shown is {}: write the label as the box reads it (· is the dot product of two vectors or quaternions, * their product)",
                        said.inline(),
                        shown.inline()
                    ),
                );
                return;
            }
        }
    }
}
