//! The names an expression can read: lesson parameters and variables, the answer's
//! variables, and the built-in constants.

use std::collections::BTreeMap;

use glam::DQuat;

use super::value::Value;

/// Variables by name. Built-in constants (`pi`, `tau`, `e`, and the quaternion units `i`,
/// `j`, `k`) are seen when no variable of that name is set.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Env {
    vars: BTreeMap<String, Value>,
}

/// The constants every expression can use.
pub const CONSTANTS: &[&str] = &["pi", "tau", "e", "i", "j", "k"];

/// Constants a lesson may also take as a name of its own (then its name wins): Euler's
/// number `e` is as likely to be a lesson's unit vector. The others are reserved.
pub const SHADOWABLE: &[&str] = &["e"];

/// A constant no lesson may redefine.
pub fn is_reserved(name: &str) -> bool {
    CONSTANTS.contains(&name) && !SHADOWABLE.contains(&name)
}

fn constant(name: &str) -> Option<Value> {
    Some(match name {
        "pi" => Value::Scalar(std::f64::consts::PI),
        "e" => Value::Scalar(std::f64::consts::E),
        "tau" => Value::Scalar(std::f64::consts::TAU),
        "i" => Value::Quat(DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0)),
        "j" => Value::Quat(DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0)),
        "k" => Value::Quat(DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0)),
        _ => return None,
    })
}

impl Env {
    pub fn new() -> Self {
        Env::default()
    }

    /// Set `name` (Greek letters already spelled out: `theta`, not `θ`).
    pub fn set(&mut self, name: impl Into<String>, value: Value) {
        self.vars.insert(name.into(), value);
    }

    /// A copy with one more variable.
    pub fn with(mut self, name: impl Into<String>, value: Value) -> Self {
        self.set(name, value);
        self
    }

    pub fn get(&self, name: &str) -> Option<Value> {
        self.vars.get(name).copied().or_else(|| constant(name))
    }

    /// The variables set (not the constants).
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.vars.keys().map(String::as_str)
    }
}
