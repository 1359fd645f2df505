//! The values an expression evaluates to.

use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};
use serde_json::json;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Scalar(f64),
    Vec3(DVec3),
    Vec4(DVec4),
    Mat3(DMat3),
    Mat4(DMat4),
    /// `<x, y, z, w>`, scalar last.
    Quat(DQuat),
    Bool(bool),
}

/// The type of a value, as named in messages and JSON.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    Scalar,
    Vec3,
    Vec4,
    Mat3,
    Mat4,
    Quat,
    Bool,
}

impl Type {
    pub fn name(self) -> &'static str {
        match self {
            Type::Scalar => "scalar",
            Type::Vec3 => "vec3",
            Type::Vec4 => "vec4",
            Type::Mat3 => "mat3",
            Type::Mat4 => "mat4",
            Type::Quat => "quat",
            Type::Bool => "bool",
        }
    }

    /// The type as a message names it, in every language: "a mat4" / "4x4 행렬".
    pub fn said(self) -> crate::text::Said {
        use crate::text::expr as t;
        match self {
            Type::Scalar => t::TYPE_SCALAR,
            Type::Vec3 => t::TYPE_VEC3,
            Type::Vec4 => t::TYPE_VEC4,
            Type::Mat3 => t::TYPE_MAT3,
            Type::Mat4 => t::TYPE_MAT4,
            Type::Quat => t::TYPE_QUAT,
            Type::Bool => t::TYPE_BOOL,
        }
        .said()
    }

    /// The name with its article, in English, for author-facing messages: "a mat4".
    pub fn with_article(self) -> String {
        self.said().en().to_string()
    }
}

/// Relative tolerance of `==` and of claims.
pub const REL_TOL: f64 = 1e-9;
/// Absolute floor of the tolerance near zero.
pub const ABS_TOL: f64 = 1e-12;

impl Value {
    pub fn ty(&self) -> Type {
        match self {
            Value::Scalar(_) => Type::Scalar,
            Value::Vec3(_) => Type::Vec3,
            Value::Vec4(_) => Type::Vec4,
            Value::Mat3(_) => Type::Mat3,
            Value::Mat4(_) => Type::Mat4,
            Value::Quat(_) => Type::Quat,
            Value::Bool(_) => Type::Bool,
        }
    }

    /// The numbers of the value in reading order: vectors as written, matrices row by
    /// row, quaternions `x, y, z, w`; a bool is 1 or 0.
    pub fn components(&self) -> Vec<f64> {
        match self {
            Value::Scalar(v) => vec![*v],
            Value::Vec3(v) => v.to_array().to_vec(),
            Value::Vec4(v) => v.to_array().to_vec(),
            Value::Mat3(m) => m.transpose().to_cols_array().to_vec(),
            Value::Mat4(m) => m.transpose().to_cols_array().to_vec(),
            Value::Quat(q) => q.to_array().to_vec(),
            Value::Bool(b) => vec![if *b { 1.0 } else { 0.0 }],
        }
    }

    /// Rows and columns of the value's grid (a vector is one column).
    pub fn shape(&self) -> (usize, usize) {
        match self {
            Value::Scalar(_) | Value::Bool(_) => (1, 1),
            Value::Vec3(_) => (3, 1),
            Value::Vec4(_) | Value::Quat(_) => (4, 1),
            Value::Mat3(_) => (3, 3),
            Value::Mat4(_) => (4, 4),
        }
    }

    /// True when every component is finite.
    pub fn is_finite(&self) -> bool {
        self.components().iter().all(|c| c.is_finite())
    }

    /// Equal within tolerance: same type and every component within
    /// `rel · scale + abs`, where `scale` is the largest magnitude in either value
    /// (so a tiny entry of a large matrix is judged at the matrix's scale).
    pub fn approx_eq(&self, other: &Value, rel: f64, abs: f64) -> bool {
        if self.ty() != other.ty() {
            return false;
        }
        let (a, b) = (self.components(), other.components());
        let scale = a.iter().chain(&b).fold(0.0f64, |m, v| m.max(v.abs()));
        let tol = rel * scale + abs;
        a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= tol)
    }

    /// The value on one line: `0.5`, `[1, 2, 3]`, `[[1, 0], [0, 1]]`, `<0, 0, 0, 1>`, `true`.
    pub fn inline(&self) -> String {
        let c = self.components();
        let list = |xs: &[f64]| {
            xs.iter()
                .map(|x| fmt_num(*x))
                .collect::<Vec<_>>()
                .join(", ")
        };
        match self {
            Value::Scalar(v) => fmt_num(*v),
            Value::Bool(b) => b.to_string(),
            Value::Vec3(_) | Value::Vec4(_) => format!("[{}]", list(&c)),
            Value::Quat(_) => format!("<{}>", list(&c)),
            Value::Mat3(_) | Value::Mat4(_) => {
                let n = self.shape().1;
                let rows: Vec<String> = c.chunks(n).map(|r| format!("[{}]", list(r))).collect();
                format!("[{}]", rows.join(", "))
            }
        }
    }

    /// The value for a reader: matrices on several lines in aligned brackets.
    pub fn pretty(&self) -> String {
        let (rows, cols) = self.shape();
        if cols == 1 {
            return self.inline();
        }
        let cells: Vec<String> = self.components().iter().map(|x| fmt_num(*x)).collect();
        let width = cells.iter().map(|s| s.chars().count()).max().unwrap_or(1);
        (0..rows)
            .map(|r| {
                let (open, close) = match r {
                    0 => ('⎡', '⎤'),
                    r if r + 1 == rows => ('⎣', '⎦'),
                    _ => ('⎢', '⎥'),
                };
                let row: Vec<String> = cells[r * cols..(r + 1) * cols]
                    .iter()
                    .map(|s| format!("{s:>width$}"))
                    .collect();
                format!("{open} {} {close}", row.join("  "))
            })
            .collect::<Vec<_>>()
            .join("\n")
    }

    /// `{"type": ..., "value": ...}`: matrices as a list of rows, quaternions `[x, y, z, w]`,
    /// numbers with full f64 precision.
    pub fn to_json(&self) -> serde_json::Value {
        let c = self.components();
        let value = match self {
            Value::Scalar(v) => json!(v),
            Value::Bool(b) => json!(b),
            Value::Vec3(_) | Value::Vec4(_) | Value::Quat(_) => json!(c),
            Value::Mat3(_) | Value::Mat4(_) => {
                let n = self.shape().1;
                json!(c.chunks(n).map(|r| r.to_vec()).collect::<Vec<_>>())
            }
        };
        json!({ "type": self.ty().name(), "value": value })
    }
}

/// Below this magnitude a displayed number is rounding noise (cos 90° = 6e-17) and shows as 0.
pub const DISPLAY_ZERO: f64 = 1e-12;

/// A number for display: up to 6 decimals, no trailing zeros, `-0` and rounding noise as `0`.
/// (JSON output keeps the full f64.)
pub fn fmt_num(x: f64) -> String {
    if !x.is_finite() {
        return "undefined".into();
    }
    if x.abs() < DISPLAY_ZERO {
        return "0".into();
    }
    let mag = x.abs();
    if !(1e-4..1e7).contains(&mag) {
        return format!("{x:.4e}");
    }
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn components_are_row_major() {
        let m = DMat4::from_translation(DVec3::new(7.0, 8.0, 9.0));
        let c = Value::Mat4(m).components();
        assert_eq!((c[3], c[7], c[11]), (7.0, 8.0, 9.0));
    }

    #[test]
    fn approx_eq_uses_the_value_scale() {
        let a = Value::Vec3(DVec3::new(1000.0, 0.0, 0.0));
        let b = Value::Vec3(DVec3::new(1000.0, 1e-8, 0.0));
        assert!(a.approx_eq(&b, REL_TOL, ABS_TOL));
        let c = Value::Vec3(DVec3::new(1000.0, 1e-3, 0.0));
        assert!(!a.approx_eq(&c, REL_TOL, ABS_TOL));
        assert!(!a.approx_eq(&Value::Scalar(1.0), REL_TOL, ABS_TOL));
    }

    #[test]
    fn formatting() {
        assert_eq!(fmt_num(0.5), "0.5");
        assert_eq!(fmt_num(-1e-20), "0");
        assert_eq!(fmt_num(6.123e-17), "0");
        assert_eq!(fmt_num(2e-9), "2.0000e-9");
        assert_eq!(fmt_num(-0.0), "0");
        assert_eq!(fmt_num(2.0f64.sqrt()), "1.414214");
        assert_eq!(Value::Quat(DQuat::IDENTITY).inline(), "<0, 0, 0, 1>");
        assert_eq!(
            Value::Mat3(DMat3::IDENTITY).pretty(),
            "⎡ 1  0  0 ⎤\n⎢ 0  1  0 ⎥\n⎣ 0  0  1 ⎦"
        );
        let j = Value::Mat3(DMat3::from_cols(DVec3::X, DVec3::Y * 2.0, DVec3::Z)).to_json();
        assert_eq!(j["type"], "mat3");
        assert_eq!(j["value"][1][1], 2.0);
    }
}
