//! A step's interpolation explorer: keys, point and methods.

use std::collections::BTreeSet;

use super::*;
use crate::check::sample::describe_point;
use crate::expr::{Value, eval};
use crate::lesson::context::all_variables;
use crate::lesson::model::MODEL_NAMES;
use crate::lesson::schema::Explorer;
use crate::math::interp_path::{Method, Spline, unit_key};
use crate::math::interp_sample::parameters;

impl Checker<'_> {
    /// The explorer: a known model, distinct methods, enough keys for every method, keys
    /// that evaluate to quaternions and a point to a vec3 everywhere, and keys every method
    /// can interpolate with the shortest path enforced (without it, antipodal keys are an
    /// error the explorer shows on purpose).
    pub(super) fn explorer(&mut self, sid: &str, x: &Explorer) {
        use crate::expr::Type;
        let what = format!("step '{sid}' explorer");
        if !MODEL_NAMES.contains(&x.model.as_str()) {
            self.text_error(
                &format!("\"{}\"", x.model),
                format!(
                    "{what}: unknown model '{}' (models: {})",
                    x.model,
                    MODEL_NAMES.join(", ")
                ),
            );
        }
        let mut methods = BTreeSet::new();
        if x.methods.is_empty() || !x.methods.iter().all(|m| methods.insert(*m)) {
            self.formula_error(
                &x.point,
                &what,
                "methods must name lerp, slerp or squad, each at most once".into(),
            );
        }
        let needed = x
            .methods
            .iter()
            .map(|&m| Method::from(m))
            .max_by_key(|m| m.min_keys());
        let needed = needed.map_or(2, Method::min_keys).max(2);
        if x.keys.len() < needed {
            let name = x
                .methods
                .iter()
                .map(|&m| Method::from(m))
                .find(|m| m.min_keys() == needed)
                .map_or("an interpolation", Method::name);
            self.formula_error(
                x.keys.last().unwrap_or(&x.point),
                &what,
                format!(
                    "{name} needs at least {needed} keys, there are {}",
                    x.keys.len()
                ),
            );
            return;
        }
        let mut valid = true;
        for (i, k) in x.keys.iter().enumerate() {
            valid &= self.live(k, &format!("{what} key {}", i + 1), &[Type::Quat]);
        }
        valid &= self.live(&x.point, &format!("{what} point"), &[Type::Vec3]);
        if !valid || !self.evaluate {
            return;
        }
        let Ok(keys) = x
            .keys
            .iter()
            .map(|k| self.defs.formula(k))
            .collect::<Result<Vec<_>, _>>()
        else {
            return;
        };
        for env in self.param_envs() {
            let quats: Vec<_> = keys
                .iter()
                .filter_map(|k| match eval(k, &env) {
                    Ok(Value::Quat(q)) => Some(q),
                    _ => None,
                })
                .collect();
            let at = || describe_point(&env, &all_variables(self.lesson));
            if let Some((i, err)) = quats
                .iter()
                .enumerate()
                .find_map(|(i, &q)| unit_key(q).err().map(|e| (i, e)))
            {
                let at = at();
                self.formula_error(
                    &x.keys[i],
                    &format!("{what} key {}", i + 1),
                    format!("at {at}: {err}"),
                );
                return;
            }
            for &m in &methods {
                let m = Method::from(m);
                let sampled = Spline::new(&quats, m, true).and_then(|spline| {
                    parameters(spline.end(), EXPLORER_SAMPLES)
                        .into_iter()
                        .try_for_each(|s| spline.orientation(s).map(|_| ()))
                });
                if let Err(err) = sampled {
                    let at = at();
                    self.formula_error(
                        &x.keys[0],
                        &what,
                        format!("{} cannot interpolate the keys at {at}: {err}", m.name()),
                    );
                    return;
                }
            }
        }
    }
}
