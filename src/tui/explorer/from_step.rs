//! A lesson step's explorer: its key formulas and marked point evaluated through the
//! lesson's defs at the current param values.

use glam::{DQuat, DVec3};

use super::state::Explorer;
use crate::expr::Value;
use crate::lesson::schema;
use crate::math::interp_path::Method;
use crate::tui::course::Course;
use crate::tui::live::evaluate;
use crate::tui::wireframe::Model;

/// The keys at `values`, or the first reason one cannot be computed.
pub fn keys(course: &Course, x: &schema::Explorer, values: &[f64]) -> Result<Vec<DQuat>, String> {
    x.keys
        .iter()
        .enumerate()
        .map(|(i, f)| match evaluate(course, f, values) {
            Ok(Value::Quat(q)) => Ok(q),
            Ok(other) => Err(format!(
                "key {i} is {}, not a quaternion",
                other.ty().with_article()
            )),
            Err(e) => Err(format!("key {i}: {e}")),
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
