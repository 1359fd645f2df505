//! What a step shows at the current parameter values: its `show` values (see
//! `lesson::live`) and its wireframe scene, placed from the lesson's formulas.

use std::sync::Arc;

use glam::{DMat4, DVec3};

use super::wireframe::scene::rotation_axis_of;
use super::wireframe::{Model, Scene};
use crate::lesson::course::Course;
use crate::lesson::live::{LiveValue, evaluate, point, transform_matrix, values as shown};
use crate::lesson::schema::{Step, Wireframe};

/// Everything live on a step.
#[derive(Debug, Clone, PartialEq)]
pub struct Live {
    /// The step's `show` values, in order.
    pub values: Vec<LiveValue>,
    /// The wireframe, if the step has one, or why it cannot be drawn.
    pub scene: Option<Result<Scene, String>>,
}

/// The step's live values and scene at `values` (one per lesson param, as shown).
pub fn compute(course: &Course, step: &Step, values: &[f64]) -> Live {
    Live {
        values: shown(course, step, values),
        scene: step.wireframe.as_ref().map(|w| {
            // A step that narrows its ranges does so to be framed whole at one scale.
            scene(course, w, values).map(|s| Scene {
                whole_reach: !step.ranges.is_empty(),
                ..s
            })
        }),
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
    use crate::lesson::course::load;

    #[test]
    fn every_shipped_scene_computes() {
        let (courses, _) = load(None);
        for c in &courses {
            let values = crate::lesson::context::default_values(&c.lesson);
            for step in &c.lesson.steps {
                if let Some(s) = &compute(c, step, &values).scene {
                    assert!(s.is_ok(), "{:?}", (&c.lesson.id, &step.id));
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
}
