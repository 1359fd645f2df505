//! What a step shows at the current parameter values, computed through the lesson's defs
//! and the expression language: its `show` values, and the transforms and points its
//! wireframe places (the screen draws the scene from them).

use glam::DMat4;

use super::course::Course;
use crate::expr::{Value, eval};
use crate::lesson::context::param_env;
use crate::lesson::formula::Formula;
use crate::lesson::schema::Step;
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

/// Evaluates `f` with the course's defs at the shown param values.
pub fn evaluate(course: &Course, f: &Formula, values: &[f64]) -> Result<Value, String> {
    let defs = course.defs.as_ref().map_err(Clone::clone)?;
    let e = defs.formula(f).map_err(|e| e.message.en().to_string())?;
    let env = param_env(&course.lesson.params, values);
    eval(&e, &env).map_err(|e| e.message.en().to_string())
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

/// The step's `show` values at `values` (one per lesson param, as shown).
pub fn values(course: &Course, step: &Step, values: &[f64]) -> Vec<LiveValue> {
    step.show
        .iter()
        .map(|s| LiveValue {
            label: s.label.clone(),
            value: evaluate(course, &s.expr, values),
            symbolic: s.symbolic.clone(),
        })
        .collect()
}

/// The point `f` names (`what`, for the message when it is no vec3).
pub fn point(
    course: &Course,
    f: &Formula,
    values: &[f64],
    what: &str,
) -> Result<glam::DVec3, String> {
    match evaluate(course, f, values)? {
        Value::Vec3(p) => Ok(p),
        other => Err(format!(
            "the {what} is {}, not a vec3",
            other.ty().with_article()
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::super::course::load;
    use super::*;

    #[test]
    fn every_shipped_step_computes() {
        let (courses, _) = load(None);
        for c in &courses {
            let values = crate::lesson::context::default_values(&c.lesson);
            for step in &c.lesson.steps {
                let shown = self::values(c, step, &values);
                let id = (&c.lesson.id, &step.id);
                assert!(shown.iter().all(|v| v.value.is_ok()), "{id:?}");
            }
        }
    }

    #[test]
    fn transforms_of_every_kind_become_matrices() {
        assert!(transform_matrix(Value::Quat(glam::DQuat::IDENTITY)).is_ok());
        assert!(transform_matrix(Value::Quat(glam::DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0))).is_err());
        assert!(transform_matrix(Value::Mat3(glam::DMat3::IDENTITY)).is_ok());
        assert!(transform_matrix(Value::Scalar(1.0)).is_err());
    }
}
