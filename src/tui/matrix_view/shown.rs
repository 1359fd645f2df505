//! The values a matrix panel shows, as entries in display order (row-major).

use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};

use super::number::{format_number, number_changed};

/// A value to show. The app converts its own value type into this.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shown {
    Scalar(f64),
    Vec3(DVec3),
    Vec4(DVec4),
    Mat3(DMat3),
    Mat4(DMat4),
    /// Written `<x, y, z, w>`, scalar last.
    Quat(DQuat),
    Bool(bool),
}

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

impl Shown {
    /// The layout of this value.
    pub fn shape(&self) -> Shape {
        match self {
            Shown::Scalar(_) | Shown::Bool(_) => Shape::Single,
            Shown::Quat(_) => Shape::Quat,
            Shown::Vec3(_) => Shape::Grid { rows: 3, cols: 1 },
            Shown::Vec4(_) => Shape::Grid { rows: 4, cols: 1 },
            Shown::Mat3(_) => Shape::Grid { rows: 3, cols: 3 },
            Shown::Mat4(_) => Shape::Grid { rows: 4, cols: 4 },
        }
    }

    /// The entries in display order: row by row for matrices (glam stores columns, so
    /// entry `r * cols + c` is `m.col(c)[r]`), top to bottom for vectors, `x y z w` for quaternions.
    pub fn entries(&self) -> Vec<Entry> {
        let numbers: Vec<f64> = match *self {
            Shown::Scalar(x) => vec![x],
            Shown::Bool(b) => return vec![Entry::Flag(b)],
            Shown::Vec3(v) => v.to_array().to_vec(),
            Shown::Vec4(v) => v.to_array().to_vec(),
            Shown::Quat(q) => vec![q.x, q.y, q.z, q.w],
            Shown::Mat3(m) => (0..3).flat_map(|r| m.row(r).to_array()).collect(),
            Shown::Mat4(m) => (0..4).flat_map(|r| m.row(r).to_array()).collect(),
        };
        numbers.into_iter().map(Entry::Number).collect()
    }

    /// For each entry, whether it changed since `previous` (the same panel's last value).
    /// Nothing is highlighted without a previous value; everything is if its shape differs.
    pub fn changed_entries(&self, previous: Option<&Shown>) -> Vec<bool> {
        let now = self.entries();
        match previous {
            None => vec![false; now.len()],
            Some(before) if before.shape() != self.shape() => vec![true; now.len()],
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

    fn numbers(shown: Shown) -> Vec<f64> {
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
        let t = numbers(Shown::Mat4(translation(DVec3::new(2.0, -3.0, 4.0))));
        assert_eq!(&t[0..4], &[1.0, 0.0, 0.0, 2.0], "dx is row 0, column 3");
        assert_eq!(t[7], -3.0);
        assert_eq!(t[11], 4.0);
        assert_eq!(&t[12..16], &[0.0, 0.0, 0.0, 1.0]);

        // Rz(90°) has -1 in row 0, column 1 (x' = -y).
        let r = numbers(Shown::Mat3(crate::math::rotation::linear(rot_z(
            std::f64::consts::FRAC_PI_2,
        ))));
        assert!((r[1] + 1.0).abs() < 1e-12 && (r[3] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn shapes_and_quaternion_order() {
        assert_eq!(
            Shown::Vec3(DVec3::ZERO).shape(),
            Shape::Grid { rows: 3, cols: 1 }
        );
        assert_eq!(
            Shown::Vec4(DVec4::ZERO).shape(),
            Shape::Grid { rows: 4, cols: 1 }
        );
        assert_eq!(
            Shown::Mat3(DMat3::ZERO).shape(),
            Shape::Grid { rows: 3, cols: 3 }
        );
        assert_eq!(Shown::Scalar(1.0).shape(), Shape::Single);
        assert_eq!(Shown::Bool(true).entries(), vec![Entry::Flag(true)]);
        let q = Shown::Quat(DQuat::from_xyzw(1.0, 2.0, 3.0, 4.0));
        assert_eq!(q.shape(), Shape::Quat);
        assert_eq!(numbers(q), vec![1.0, 2.0, 3.0, 4.0]);
        assert_eq!(Entry::Flag(false).text(), "false");
        assert_eq!(Entry::Number(-0.0).text(), "0.000");
    }

    #[test]
    fn changed_entries_compare_with_the_previous_value() {
        let before = Shown::Vec3(DVec3::new(1.0, 2.0, 3.0));
        let now = Shown::Vec3(DVec3::new(1.0, 2.5, 3.0 + 1e-12));
        assert_eq!(now.changed_entries(Some(&before)), vec![false, true, false]);
        assert_eq!(now.changed_entries(None), vec![false; 3]);
        let other_shape = Shown::Vec4(DVec4::ONE);
        assert_eq!(now.changed_entries(Some(&other_shape)), vec![true; 3]);
        assert_eq!(
            Shown::Bool(true).changed_entries(Some(&Shown::Scalar(1.0))),
            vec![true]
        );
        assert_eq!(
            Shown::Bool(true).changed_entries(Some(&Shown::Bool(false))),
            vec![true]
        );
    }
}
