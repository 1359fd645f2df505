//! Hints and feedback stop before the answer, and nothing on the step's screen gives it:
//! a formula written in a hint or a feedback message (in `$…$` or in the prose, after its
//! templates, for every variant drawn) must not be the answer, nor its negative,
//! transpose, inverse or conjugate — one move the student would not have to make; a
//! Values label, a `symbolic` text or a formula of the step's text or prompt must not be
//! the answer (an entry of a shown matrix counts). A formula that uses a function the
//! answer may not use only restates the question.

use super::*;
use crate::check::forbid::forbidden_uses;
use crate::expr::Env;
use crate::expr::env::CONSTANTS;
use crate::lesson::answer_shown::{Relation, relation_to_answer};
use crate::lesson::exercise::forbidden;
use crate::lesson::given::{Instance, Written};
use crate::lesson::prose_formulas::{Known, formulas_in};
use crate::lesson::schema::{Exercise, Step};

impl Checker<'_> {
    /// Every text the student reads beside `step`'s exercise, checked for its answer.
    pub(super) fn hints_stop_short(&mut self, step: &Step, ex: &Exercise) {
        if !self.evaluate {
            return;
        }
        let what = format!("step '{}' exercise '{}'", step.id, ex.id);
        let mut texts: Vec<(String, &Text, &[Relation])> = Vec::new();
        for (i, h) in ex.hints.iter().enumerate() {
            texts.push((format!("hint {}", i + 1), h, &Relation::ALL));
        }
        for (i, r) in ex.feedback.iter().enumerate() {
            texts.push((
                format!("feedback rule {} message", i + 1),
                &r.message,
                &Relation::ALL,
            ));
        }
        let answer_only: &[Relation] = &[Relation::Answer];
        for s in &step.show {
            texts.push((
                format!("the Values label '{}'", s.label.en()),
                &s.label,
                answer_only,
            ));
        }
        let symbolic: Vec<(String, Text)> = step
            .show
            .iter()
            .filter_map(|s| {
                let t = s.symbolic.as_ref()?;
                Some((
                    format!("the symbolic text of '{}'", s.label.en()),
                    Text::Plain(t.clone()),
                ))
            })
            .collect();
        for (w, t) in &symbolic {
            texts.push((w.clone(), t, answer_only));
        }
        // The `$…$` formulas of the step's text and prompt, with the exercise's data (without
        // data, `answer_shown::answer_in_text` has read them).
        let spans_only = |t: &Text| -> Text {
            Text::ByLanguage(
                t.all()
                    .iter()
                    .enumerate()
                    .map(|(i, s)| {
                        let spans = formula_spans(s).unwrap_or_default();
                        let f: Vec<String> = spans.iter().map(|(_, f)| format!("${f}$")).collect();
                        (i.to_string(), f.join(" ; "))
                    })
                    .collect(),
            )
        };
        let formulas = [spans_only(&step.text), spans_only(&ex.prompt)];
        if !self.data.is_empty() {
            texts.push(("the step's text".into(), &formulas[0], answer_only));
            texts.push(("the prompt".into(), &formulas[1], answer_only));
        }
        for (which, text, relations) in texts {
            if let Some((src, r)) = self.gives_answer(step, ex, text, relations) {
                let advice = if relations.len() > 1 {
                    "leave the last move to the student: say what to do, or why, not the result"
                } else {
                    "say it in words the student must still work out, or show it only in a live value (hidden until solved)"
                };
                // The text itself where the file has it as written, else the formula.
                let raw = text.all().first().map_or("", |s| s).to_string();
                let needle = if self.loaded.source.text.contains(&raw) {
                    raw
                } else {
                    src.clone()
                };
                self.text_error(
                    &needle,
                    format!(
                        "{what}: {which} writes {src}, which is {}; {advice}",
                        r.describe()
                    ),
                );
            }
        }
    }

    /// The first formula of `text` (any language, any variant) that stands to the answer
    /// in one of `relations`, with the source the student would read.
    fn gives_answer(
        &self,
        step: &Step,
        ex: &Exercise,
        text: &Text,
        relations: &[Relation],
    ) -> Option<(String, Relation)> {
        let l = self.lesson;
        let banned = forbidden(l, step, ex);
        let names = |n: &str| {
            l.params.iter().any(|p| p.name == n)
                || l.vars.contains_key(n)
                || self.defs.contains(n)
                || ex.given.contains_key(n)
                || CONSTANTS.contains(&n)
        };
        let known = Known { names: &names };
        let none = [Instance::default()];
        let variants: &[Instance] = if self.data.is_empty() {
            &none
        } else {
            &self.data
        };
        for t in text.all() {
            // What each variant's text writes, and how it relates to that variant's answer.
            // (Texts without templates are read once.)
            let mut cache: Vec<(String, Vec<(String, crate::expr::Expr)>)> = Vec::new();
            let read: Vec<Vec<(String, Option<Relation>)>> = variants
                .iter()
                .map(|data| {
                    let rendered = data.render(t, Written::Source);
                    let env = data.env(&Env::new());
                    let formulas = match cache.iter().find(|(r, _)| *r == rendered) {
                        Some((_, f)) => f.clone(),
                        None => {
                            let f = formulas_in(&rendered, &known);
                            cache.push((rendered, f.clone()));
                            f
                        }
                    };
                    formulas
                        .into_iter()
                        .map(|(src, e)| {
                            let r = if forbidden_uses(
                                &e,
                                &banned,
                                &crate::lesson::context::sample_env(l, data),
                            )
                            .is_empty()
                            {
                                self.defs.expand(&e).ok().and_then(|e| {
                                    relation_to_answer(l, &self.defs, step, &e, &env, relations)
                                })
                            } else {
                                None
                            };
                            (src, r)
                        })
                        .collect()
                })
                .collect();
            // A formula every student reads the same gives the answer away when it does in
            // every variant (a constant equal to one student's answer is a coincidence); one
            // written from the data, when it does in any.
            for (src, r) in read.iter().flatten() {
                let Some(r) = r else { continue };
                let everywhere = read.iter().all(|v| v.iter().any(|(s, _)| s == src));
                let always = read
                    .iter()
                    .all(|v| v.iter().any(|(s, q)| s == src && q.is_some()));
                if !everywhere || always {
                    return Some((src.clone(), *r));
                }
            }
        }
        None
    }
}
