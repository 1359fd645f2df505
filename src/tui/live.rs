//! What a step shows at the current parameter values: its `show` values and its
//! wireframe scene, computed through the lesson's defs and the expression language.

use std::sync::Arc;

use glam::{DMat4, DVec3};

use super::course::Course;
use super::wireframe::scene::rotation_axis_of;
use super::wireframe::{Model, Scene};
use crate::expr::{Value, eval};
use crate::lesson::context::param_env;
use crate::lesson::formula::Formula;
use crate::lesson::schema::{Step, Wireframe};
use crate::lesson::text::Text;
use crate::math::{quat, rotation};
use crate::text::Lang;

/// One `show` entry, evaluated.
#[derive(Debug, Clone, PartialEq)]
pub struct LiveValue {
    /// The label the lesson gives it, in every language it is written in.
    pub label: Text,
    /// The value, or why it cannot be computed here.
    pub value: Result<Value, String>,
    /// The lesson's symbolic form, if it gives one.
    pub symbolic: Option<String>,
}

impl LiveValue {
    /// The label in `lang` (English where the lesson gives none in `lang`).
    pub fn label(&self, lang: Lang) -> &str {
        self.label.get(lang.code())
    }
}

/// Everything live on a step.
#[derive(Debug, Clone, PartialEq)]
pub struct Live {
    /// The step's `show` values, in order.
    pub values: Vec<LiveValue>,
    /// The wireframe, if the step has one, or why it cannot be drawn.
    pub scene: Option<Result<Scene, String>>,
}

/// Evaluates `f` with the course's defs at the shown param values.
pub fn evaluate(course: &Course, f: &Formula, values: &[f64]) -> Result<Value, String> {
    let defs = course.defs.as_ref().map_err(Clone::clone)?;
    let e = defs.formula(f).map_err(|e| e.message.en().to_string())?;
    let env = param_env(&course.lesson.params, values);
    eval(&e, &env).map_err(|e| e.message.en().to_string())
}

/// The step's live values and scene at `values` (one per lesson param, as shown).
pub fn compute(course: &Course, step: &Step, values: &[f64]) -> Live {
    let values_shown = step
        .show
        .iter()
        .map(|s| LiveValue {
            label: s.label.clone(),
            value: evaluate(course, &s.expr, values),
            symbolic: s.symbolic.clone(),
        })
        .collect();
    Live {
        values: values_shown,
        scene: step.wireframe.as_ref().map(|w| scene(course, w, values)),
    }
}

/// A transform value as a 4x4 matrix: mat4 as is, mat3 and quaternions as rotations.
pub fn transform_matrix(v: Value) -> Result<DMat4, String> {
    match v {
        Value::Mat4(m) => Ok(m),
        Value::Mat3(m) => Ok(rotation::homogeneous(m)),
        Value::Quat(q) => quat::to_mat3(q)
            .map(rotation::homogeneous)
            .map_err(|e| e.to_string()),
        other => Err(format!(
            "the transform is {}, not a mat4, mat3 or quat",
            other.ty().with_article()
        )),
    }
}

fn point(course: &Course, f: &Formula, values: &[f64], what: &str) -> Result<glam::DVec3, String> {
    match evaluate(course, f, values)? {
        Value::Vec3(p) => Ok(p),
        other => Err(format!(
            "the {what} is {}, not a vec3",
            other.ty().with_article()
        )),
    }
}

fn scene(course: &Course, w: &Wireframe, values: &[f64]) -> Result<Scene, String> {
    let model =
        Model::by_name(&w.model).ok_or_else(|| format!("there is no model '{}'", w.model))?;
    let transform = transform_matrix(evaluate(course, &w.transform, values)?)?;
    // Without one given, a rotation from where the ghost stands shows its own axis.
    let rotation_axis = match &w.rotation_axis {
        Some([a, b]) => Some((
            point(course, a, values, "rotation axis point")?,
            point(course, b, values, "rotation axis point")?,
        )),
        None if w.ghost_at.is_none() => rotation_axis_of(&transform),
        None => None,
    };
    let pivot = match &w.pivot {
        Some(p) => Some(point(course, p, values, "pivot")?),
        None => None,
    };
    let ghost_transform = match &w.ghost_at {
        Some(g) => transform_matrix(evaluate(course, g, values)?)?,
        None => glam::DMat4::IDENTITY,
    };
    Ok(Scene {
        transform,
        axes: w.axes,
        ghost: w.ghost || w.ghost_at.is_some(),
        ghost_transform,
        rotation_axis,
        pivot,
        ..Scene::new(model)
    })
}

/// The world points the step's scene reaches at each of `points` (values of every lesson
/// param): the placed model's vertices, the ghost's and the pivot. The step's frame is
/// fitted to them once (see `Scene::reach`), so that it does not zoom as a slider moves.
pub fn reach(course: &Course, step: &Step, points: &[Vec<f64>]) -> Arc<[DVec3]> {
    let Some(w) = &step.wireframe else {
        return Arc::new([]);
    };
    let mut out = Vec::new();
    for values in points {
        let Ok(s) = scene(course, w, values) else {
            continue;
        };
        let placed = |m: &DMat4| {
            s.model
                .vertices
                .iter()
                .map(|&v| m.project_point3(v))
                .collect::<Vec<_>>()
        };
        out.extend(placed(&s.transform));
        if s.ghost {
            out.extend(placed(&s.ghost_transform));
        }
        out.extend(s.pivot);
    }
    out.retain(|p| p.is_finite());
    out.into()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::course::load;

    #[test]
    fn every_shipped_step_computes() {
        let (courses, _) = load(None);
        for c in &courses {
            let values = crate::lesson::context::default_values(&c.lesson);
            for step in &c.lesson.steps {
                let live = compute(c, step, &values);
                let id = (&c.lesson.id, &step.id);
                assert!(live.values.iter().all(|v| v.value.is_ok()), "{id:?}");
                if let Some(s) = &live.scene {
                    assert!(s.is_ok(), "{id:?}");
                }
            }
        }
    }

    #[test]
    fn the_reference_lesson_marks_pivot_axis_and_ghost() {
        let fixtures = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures");
        let (courses, _) = load(Some(&fixtures));
        let c = &courses[0];
        let values = crate::lesson::context::default_values(&c.lesson);
        let first = compute(c, &c.lesson.steps[0], &values);
        let Some(Ok(scene)) = &first.scene else {
            panic!("a scene")
        };
        assert!(scene.pivot.is_some() && scene.rotation_axis.is_some() && scene.ghost);
    }

    #[test]
    fn transforms_of_every_kind_become_matrices() {
        assert!(transform_matrix(Value::Quat(glam::DQuat::IDENTITY)).is_ok());
        assert!(transform_matrix(Value::Quat(glam::DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0))).is_err());
        assert!(transform_matrix(Value::Mat3(glam::DMat3::IDENTITY)).is_ok());
        assert!(transform_matrix(Value::Scalar(1.0)).is_err());
    }
}
