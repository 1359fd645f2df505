//! Live expressions (shown values, wireframes) evaluate at the params' extremes and samples.

use super::*;
use crate::check::sample::{describe_point, points};
use crate::expr::{Env, eval};
use crate::lesson::context::{all_variables, extremes, param_domain};
use crate::lesson::formula::Formula;
use crate::lesson::model::MODEL_NAMES;
use crate::lesson::schema::Step;

impl Checker<'_> {
    /// The param environments every live expression must evaluate in.
    pub(super) fn param_envs(&self) -> Vec<Env> {
        let l = self.lesson;
        let params: Vec<_> = l
            .params
            .iter()
            .map(|p| crate::check::VarSpec {
                name: p.name.clone(),
                domain: param_domain(p),
            })
            .collect();
        let mut envs = extremes(l);
        envs.extend(
            points(&Env::new(), &params, EXPRESSION_SAMPLES, SEED)
                .into_iter()
                .skip(2 * params.len()),
        );
        if self.data.is_empty() {
            return envs;
        }
        // An exercise's formulas see its data too: each sample with each drawn variant.
        envs.iter()
            .flat_map(|e| self.data.iter().map(move |d| d.env(e)))
            .collect()
    }

    /// A live expression: known names, evaluates everywhere to an accepted type.
    pub(super) fn live(&mut self, f: &Formula, what: &str, accept: &[crate::expr::Type]) -> bool {
        if !self.known_names(f, what, false) {
            return false;
        }
        if !self.evaluate {
            return true;
        }
        let Ok(e) = self.defs.formula(f) else {
            return false;
        };
        for env in self.param_envs() {
            match eval(&e, &env) {
                Ok(v) if accept.is_empty() || accept.contains(&v.ty()) => {}
                Ok(v) => {
                    let names: Vec<&str> = accept.iter().map(|t| t.name()).collect();
                    self.formula_error(
                        f,
                        what,
                        format!(
                            "must be {}, got {}",
                            names.join(" or "),
                            v.ty().with_article()
                        ),
                    );
                    return false;
                }
                Err(err) => {
                    let at = describe_point(&env, &all_variables(self.lesson));
                    self.formula_error(
                        f,
                        what,
                        format!("cannot be evaluated at {at}: {}", err.message.en()),
                    );
                    return false;
                }
            }
        }
        true
    }

    pub(super) fn step(&mut self, step: &Step) {
        use crate::expr::Type;
        let sid = step.id.clone();
        let title = self.in_step(&[Key::Name("title")]);
        self.text(
            &step.title,
            &format!("step '{sid}' title"),
            &title,
            Templates::Literal,
        );
        let data = match &step.exercise {
            Some(ex) => self.exercise_data(step, ex),
            None => Vec::new(),
        };
        let text = self.in_step(&[Key::Name("text")]);
        if let Some(ex) = &step.exercise {
            self.given = ex.given.keys().cloned().collect();
        }
        self.data = data;
        self.text(
            &step.text,
            &format!("step '{sid}' text"),
            &text,
            Templates::Literal,
        );
        self.given.clear();
        let data = std::mem::take(&mut self.data);
        if let Some(ps) = &step.params {
            for (j, p) in ps.iter().enumerate() {
                if !self.lesson.params.iter().any(|q| &q.name == p) {
                    let path = self.in_step(&[Key::Name("params"), Key::Index(j)]);
                    self.path_error(
                        &path,
                        &format!("\"{p}\""),
                        format!("step '{sid}' turns param '{p}', which the lesson does not define"),
                    );
                }
            }
        }
        for (i, s) in step.show.iter().enumerate() {
            let at = self.in_step(&[Key::Name("show"), Key::Index(i), Key::Name("label")]);
            self.text(
                &s.label,
                &format!("step '{sid}' show label"),
                &at,
                Templates::Literal,
            );
            self.live(
                &s.expr,
                &format!("step '{sid}' show '{}'", s.label.en()),
                &[],
            );
        }
        if let Some(w) = &step.wireframe {
            if !MODEL_NAMES.contains(&w.model.as_str()) {
                let path = self.in_step(&[Key::Name("wireframe"), Key::Name("model")]);
                self.path_error(
                    &path,
                    &format!("\"{}\"", w.model),
                    format!(
                        "step '{sid}': unknown model '{}' (models: {})",
                        w.model,
                        MODEL_NAMES.join(", ")
                    ),
                );
            }
            self.live(
                &w.transform,
                &format!("step '{sid}' wireframe transform"),
                &[Type::Mat4, Type::Mat3, Type::Quat],
            );
            if let Some(g) = &w.ghost_at {
                self.live(
                    g,
                    &format!("step '{sid}' wireframe ghost_at"),
                    &[Type::Mat4, Type::Mat3, Type::Quat],
                );
            }
            if let Some([a, b]) = &w.rotation_axis {
                self.live(
                    a,
                    &format!("step '{sid}' rotation axis point"),
                    &[Type::Vec3],
                );
                self.live(
                    b,
                    &format!("step '{sid}' rotation axis point"),
                    &[Type::Vec3],
                );
            }
            if let Some(p) = &w.pivot {
                self.live(p, &format!("step '{sid}' pivot"), &[Type::Vec3]);
            }
        }
        if let Some(x) = &step.explorer {
            if step.wireframe.is_some() {
                self.formula_error(
                    &x.point,
                    &format!("step '{sid}' explorer"),
                    "a step has a wireframe or an explorer, not both (the explorer draws its own object)".into(),
                );
            }
            self.explorer(&sid, x);
        }
        for (i, c) in step.claims.iter().enumerate() {
            self.claim(&c.claim, &format!("step '{sid}' claim {}", i + 1));
            if let Some(b) = &c.because {
                let at = self.in_step(&[Key::Name("claims"), Key::Index(i), Key::Name("because")]);
                self.text(
                    b,
                    &format!("step '{sid}' claim {} because", i + 1),
                    &at,
                    Templates::Literal,
                );
            }
        }
        for (j, name) in step.teaches.iter().enumerate() {
            let path = self.in_step(&[Key::Name("teaches"), Key::Index(j)]);
            self.function_name(name, &format!("step '{sid}' teaches"), &path);
        }
        if let Some(ex) = &step.exercise {
            self.exercise(step, ex, data);
        }
    }
}
