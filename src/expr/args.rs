//! Typed access to a function's arguments after the table has checked their types.

use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};

use super::value::{Type, Value};

/// What one parameter of a function accepts, and how a message names it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Param {
    pub ty: Type,
    /// "an angle", "an axis", "a point": how the parameter reads in a message.
    pub what: &'static str,
}

impl Param {
    pub const fn new(ty: Type, what: &'static str) -> Self {
        Param { ty, what }
    }
}

/// Shorthands for the table.
pub const ANGLE: Param = Param::new(Type::Scalar, "an angle");
pub const NUM: Param = Param::new(Type::Scalar, "a number");
pub const VEC3: Param = Param::new(Type::Vec3, "a vec3");
pub const VEC4: Param = Param::new(Type::Vec4, "a vec4");
pub const AXIS: Param = Param::new(Type::Vec3, "an axis (vec3)");
pub const POINT3: Param = Param::new(Type::Vec3, "a point (vec3)");
pub const POINT4: Param = Param::new(Type::Vec4, "a point (vec4)");
pub const QUAT: Param = Param::new(Type::Quat, "a quat");
pub const MAT3: Param = Param::new(Type::Mat3, "a mat3");
pub const MAT4: Param = Param::new(Type::Mat4, "a mat4");

/// The arguments of one call, already checked against the chosen overload.
/// The accessors cannot fail for a checked call; they return an error instead of panicking.
pub struct Args<'a>(pub &'a [Value]);

fn mismatch(i: usize, want: &str) -> String {
    format!("internal error: argument {} is not {want}", i + 1)
}

impl Args<'_> {
    pub fn num(&self, i: usize) -> Result<f64, String> {
        match self.0.get(i) {
            Some(Value::Scalar(v)) => Ok(*v),
            _ => Err(mismatch(i, "a scalar")),
        }
    }

    pub fn v3(&self, i: usize) -> Result<DVec3, String> {
        match self.0.get(i) {
            Some(Value::Vec3(v)) => Ok(*v),
            _ => Err(mismatch(i, "a vec3")),
        }
    }

    pub fn v4(&self, i: usize) -> Result<DVec4, String> {
        match self.0.get(i) {
            Some(Value::Vec4(v)) => Ok(*v),
            _ => Err(mismatch(i, "a vec4")),
        }
    }

    pub fn q(&self, i: usize) -> Result<DQuat, String> {
        match self.0.get(i) {
            Some(Value::Quat(v)) => Ok(*v),
            _ => Err(mismatch(i, "a quat")),
        }
    }

    pub fn m3(&self, i: usize) -> Result<DMat3, String> {
        match self.0.get(i) {
            Some(Value::Mat3(v)) => Ok(*v),
            _ => Err(mismatch(i, "a mat3")),
        }
    }

    pub fn m4(&self, i: usize) -> Result<DMat4, String> {
        match self.0.get(i) {
            Some(Value::Mat4(v)) => Ok(*v),
            _ => Err(mismatch(i, "a mat4")),
        }
    }
}
