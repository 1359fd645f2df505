//! Typed access to a function's arguments after the table has checked their types.

use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};

use super::value::{Type, Value};
use crate::text::expr as t;
use crate::text::{Msg, Said};

/// What one parameter of a function accepts, and how a message names it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Param {
    pub ty: Type,
    /// "an angle", "an axis", "a point": how the parameter reads in a message.
    pub what: Msg,
}

impl Param {
    pub const fn new(ty: Type, what: Msg) -> Self {
        Param { ty, what }
    }
}

/// Shorthands for the table.
pub const ANGLE: Param = Param::new(Type::Scalar, t::PARAM_ANGLE);
pub const NUM: Param = Param::new(Type::Scalar, t::PARAM_NUMBER);
pub const VEC3: Param = Param::new(Type::Vec3, t::TYPE_VEC3);
pub const VEC4: Param = Param::new(Type::Vec4, t::TYPE_VEC4);
pub const AXIS: Param = Param::new(Type::Vec3, t::PARAM_AXIS);
pub const POINT3: Param = Param::new(Type::Vec3, t::PARAM_POINT3);
pub const POINT4: Param = Param::new(Type::Vec4, t::PARAM_POINT4);
pub const QUAT: Param = Param::new(Type::Quat, t::TYPE_QUAT);
pub const MAT3: Param = Param::new(Type::Mat3, t::TYPE_MAT3);
pub const MAT4: Param = Param::new(Type::Mat4, t::TYPE_MAT4);

/// The arguments of one call, already checked against the chosen overload.
/// The accessors cannot fail for a checked call; they return an error instead of panicking.
pub struct Args<'a>(pub &'a [Value]);

/// A call whose checked types disagree with an accessor: a fault of the function table,
/// named for its author (never shown to a student: the table is tested).
fn mismatch(i: usize, want: &str) -> Said {
    Said::same(format!("internal error: argument {} is not {want}", i + 1))
}

impl Args<'_> {
    pub fn num(&self, i: usize) -> Result<f64, Said> {
        match self.0.get(i) {
            Some(Value::Scalar(v)) => Ok(*v),
            _ => Err(mismatch(i, "a scalar")),
        }
    }

    pub fn v3(&self, i: usize) -> Result<DVec3, Said> {
        match self.0.get(i) {
            Some(Value::Vec3(v)) => Ok(*v),
            _ => Err(mismatch(i, "a vec3")),
        }
    }

    pub fn v4(&self, i: usize) -> Result<DVec4, Said> {
        match self.0.get(i) {
            Some(Value::Vec4(v)) => Ok(*v),
            _ => Err(mismatch(i, "a vec4")),
        }
    }

    pub fn q(&self, i: usize) -> Result<DQuat, Said> {
        match self.0.get(i) {
            Some(Value::Quat(v)) => Ok(*v),
            _ => Err(mismatch(i, "a quat")),
        }
    }

    pub fn m3(&self, i: usize) -> Result<DMat3, Said> {
        match self.0.get(i) {
            Some(Value::Mat3(v)) => Ok(*v),
            _ => Err(mismatch(i, "a mat3")),
        }
    }

    pub fn m4(&self, i: usize) -> Result<DMat4, Said> {
        match self.0.get(i) {
            Some(Value::Mat4(v)) => Ok(*v),
            _ => Err(mismatch(i, "a mat4")),
        }
    }
}
