//! How a matrix panel lays out an expression value: its shape and its entries in display
//! order (row-major).

use super::number::{format_number, number_changed};
use crate::expr::Value;

/// How the entries are laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// One entry after the label: a scalar or a bool.
    Single,
    /// `<x, y, z, w>` on one line.
    Quat,
    /// A bracketed grid; vectors are columns (`rows x 1`), as in `p' = M p`.
    Grid { rows: usize, cols: usize },
}

/// One displayed entry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Entry {
    Number(f64),
    Flag(bool),
}

impl Entry {
    /// The entry's text (see [`format_number`]).
    pub fn text(&self) -> String {
        match *self {
            Entry::Number(x) => format_number(x),
            Entry::Flag(b) => b.to_string(),
        }
    }

    /// Whether `self` differs from `before` enough to highlight.
    pub fn changed_from(&self, before: &Entry) -> bool {
        match (*before, *self) {
            (Entry::Number(a), Entry::Number(b)) => number_changed(a, b),
            (Entry::Flag(a), Entry::Flag(b)) => a != b,
            _ => true,
        }
    }
}

/// The panel's view of a value.
pub trait Layout {
    /// The layout of this value.
    fn layout(&self) -> Shape;
    /// The entries in display order.
    fn entries(&self) -> Vec<Entry>;
    /// For each entry, whether it changed since `previous`.
    fn changed_entries(&self, previous: Option<&Value>) -> Vec<bool>;
}

impl Layout for Value {
    /// The layout of this value.
    fn layout(&self) -> Shape {
        match self {
            Value::Scalar(_) | Value::Bool(_) => Shape::Single,
            Value::Quat(_) => Shape::Quat,
            Value::Vec3(_) => Shape::Grid { rows: 3, cols: 1 },
            Value::Vec4(_) => Shape::Grid { rows: 4, cols: 1 },
            Value::Mat3(_) => Shape::Grid { rows: 3, cols: 3 },
            Value::Mat4(_) => Shape::Grid { rows: 4, cols: 4 },
        }
    }

    /// The entries in display order: row by row for matrices (glam stores columns, so
    /// entry `r * cols + c` is `m.col(c)[r]`), top to bottom for vectors, `x y z w` for quaternions.
    fn entries(&self) -> Vec<Entry> {
        let numbers: Vec<f64> = match *self {
            Value::Scalar(x) => vec![x],
            Value::Bool(b) => return vec![Entry::Flag(b)],
            Value::Vec3(v) => v.to_array().to_vec(),
            Value::Vec4(v) => v.to_array().to_vec(),
            Value::Quat(q) => vec![q.x, q.y, q.z, q.w],
            Value::Mat3(m) => (0..3).flat_map(|r| m.row(r).to_array()).collect(),
            Value::Mat4(m) => (0..4).flat_map(|r| m.row(r).to_array()).collect(),
        };
        numbers.into_iter().map(Entry::Number).collect()
    }

    /// For each entry, whether it changed since `previous` (the same panel's last value).
    /// Nothing is highlighted without a previous value; everything is if its shape differs.
    fn changed_entries(&self, previous: Option<&Value>) -> Vec<bool> {
        let now = self.entries();
        match previous {
            None => vec![false; now.len()],
            Some(before) if before.layout() != self.layout() => vec![true; now.len()],
            Some(before) => now
                .iter()
                .zip(before.entries())
                .map(|(n, b)| n.changed_from(&b))
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{affine::translation, rotation::rot_z};
    use glam::{DMat3, DQuat, DVec3, DVec4};

    fn numbers(shown: Value) -> Vec<f64> {
        shown
            .entries()
            .into_iter()
            .map(|e| match e {
                Entry::Number(x) => x,
                Entry::Flag(_) => panic!("a flag"),
            })
            .collect()
    }

    #[test]
    fn matrices_are_listed_row_major() {
        let t = numbers(Value::Mat4(translation(DVec3::new(2.0, -3.0, 4.0))));
        assert_eq!(&t[0..4], &[1.0, 0.0, 0.0, 2.0], "dx is row 0, column 3");
        assert_eq!(t[7], -3.0);
        assert_eq!(t[11], 4.0);
        assert_eq!(&t[12..16], &[0.0, 0.0, 0.0, 1.0]);

        // Rz(90°) has -1 in row 0, column 1 (x' = -y).
        let r = numbers(Value::Mat3(crate::math::rotation::linear(rot_z(
            std::f64::consts::FRAC_PI_2,
        ))));
        assert!((r[1] + 1.0).abs() < 1e-12 && (r[3] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn shapes_and_quaternion_order() {
        assert_eq!(
            Value::Vec3(DVec3::ZERO).layout(),
            Shape::Grid { rows: 3, cols: 1 }
        );
        assert_eq!(
            Value::Vec4(DVec4::ZERO).layout(),
            Shape::Grid { rows: 4, cols: 1 }
        );
        assert_eq!(
            Value::Mat3(DMat3::ZERO).layout(),
            Shape::Grid { rows: 3, cols: 3 }
        );
        assert_eq!(Value::Scalar(1.0).layout(), Shape::Single);
        assert_eq!(Value::Bool(true).entries(), vec![Entry::Flag(true)]);
        let q = Value::Quat(DQuat::from_xyzw(1.0, 2.0, 3.0, 4.0));
        assert_eq!(q.layout(), Shape::Quat);
        assert_eq!(numbers(q), vec![1.0, 2.0, 3.0, 4.0]);
        assert_eq!(Entry::Flag(false).text(), "false");
        assert_eq!(Entry::Number(-0.0).text(), "0.000");
    }

    #[test]
    fn changed_entries_compare_with_the_previous_value() {
        let before = Value::Vec3(DVec3::new(1.0, 2.0, 3.0));
        let now = Value::Vec3(DVec3::new(1.0, 2.5, 3.0 + 1e-12));
        assert_eq!(now.changed_entries(Some(&before)), vec![false, true, false]);
        assert_eq!(now.changed_entries(None), vec![false; 3]);
        let other_shape = Value::Vec4(DVec4::ONE);
        assert_eq!(now.changed_entries(Some(&other_shape)), vec![true; 3]);
        assert_eq!(
            Value::Bool(true).changed_entries(Some(&Value::Scalar(1.0))),
            vec![true]
        );
        assert_eq!(
            Value::Bool(true).changed_entries(Some(&Value::Bool(false))),
            vec![true]
        );
    }
}
