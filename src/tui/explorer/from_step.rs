//! A lesson step's explorer: its key formulas and marked point evaluated through the
//! lesson's defs at the current param values.

use glam::{DQuat, DVec3};

use super::state::Explorer;
use crate::expr::Value;
use crate::lesson::course::Course;
use crate::lesson::live::evaluate;
use crate::lesson::schema;
use crate::math::interp_path::Method;
use crate::text::{Said, ui};
use crate::tui::wireframe::Model;

/// The keys at `values`, or the first reason one cannot be computed.
pub fn keys(course: &Course, x: &schema::Explorer, values: &[f64]) -> Result<Vec<DQuat>, Said> {
    x.keys
        .iter()
        .enumerate()
        .map(|(i, f)| match evaluate(course, f, values) {
            Ok(Value::Quat(q)) => Ok(q),
            Ok(other) => {
                Err(ui::KEY_NOT_QUAT.with(&[("i", &(i + 1)), ("kind", &other.ty().name())]))
            }
            Err(e) => Err(ui::KEY_ERROR.with(&[("i", &(i + 1)), ("why", &e)])),
        })
        .collect()
}

/// The marked point at `values` (the origin when it cannot be computed: then no path shows
/// anything but the keys' own error).
pub fn point(course: &Course, x: &schema::Explorer, values: &[f64]) -> DVec3 {
    match evaluate(course, &x.point, values) {
        Ok(Value::Vec3(p)) => p,
        _ => DVec3::ZERO,
    }
}

/// The step's explorer at `values`, paused at the start.
pub fn open(course: &Course, x: &schema::Explorer, values: &[f64]) -> Explorer {
    let model = Model::by_name(&x.model)
        .or_else(|| Model::by_name("letter_f"))
        .unwrap_or_else(|| Model {
            name: "none",
            vertices: Vec::new(),
            edges: Vec::new(),
        });
    let methods = x.methods.iter().map(|&m| Method::from(m)).collect();
    Explorer::new(
        keys(course, x, values),
        methods,
        x.shortest,
        point(course, x, values),
        model,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::context::default_values;
    use crate::lesson::course::load;

    #[test]
    fn every_shipped_explorer_step_runs_every_method() {
        let (courses, _) = load(None);
        let mut seen = Vec::new();
        for c in &courses {
            let values = default_values(&c.lesson);
            for step in &c.lesson.steps {
                let Some(x) = &step.explorer else { continue };
                let e = open(c, x, &values);
                let id = format!("{}/{}", c.lesson.id, step.id);
                assert!(e.keys.is_ok(), "{id}: {:?}", e.keys);
                for t in &e.tracks.tracks {
                    assert!(t.sampled.is_ok(), "{id} {:?}: {:?}", t.method, t.sampled);
                }
                seen.push(id);
            }
        }
        // LERP, SLERP and SQUAD each have explorer steps.
        for lesson in ["lerp/", "slerp/", "squad/"] {
            assert!(seen.iter().any(|s| s.starts_with(lesson)), "{seen:?}");
        }
    }
}
