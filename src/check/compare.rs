//! Comparing a typed value with the expected one, entry by entry.

use crate::expr::Value;
use crate::expr::value::{ABS_TOL, REL_TOL, fmt_num};

use super::options::Tolerance;
use super::precision::{Literal, digits_match};
use crate::expr::say::say;
use crate::text::check as t;
use crate::text::{Plural, Said};

/// The outcome of comparing two values of the same type.
#[derive(Debug, Clone, PartialEq)]
pub enum Comparison {
    /// Equal; `rounded` when some typed decimals were right only to the digits typed.
    Equal { rounded: bool },
    /// Right to the digits typed, but too few significant digits to judge.
    MoreDigits { min_significant: u32 },
    /// These entries (row, column; 0-based) differ.
    Wrong { entries: Vec<(usize, usize)> },
}

/// `x − y`, reduced to `[−p/2, p/2]` when a period is given.
fn difference(x: f64, y: f64, period: Option<f64>) -> f64 {
    let d = x - y;
    match period {
        Some(p) if p > 0.0 => d - p * (d / p).round(),
        _ => d,
    }
}

/// Compare `typed` with `expected` (same type). `literals[i]` is the decimal literal typed
/// for component `i`, if any; under [`Tolerance::Digits`] such a component is judged to
/// its typed digits, every other at relative 1e-9 (scaled by the largest entry) plus 1e-12.
pub fn compare(
    typed: &Value,
    expected: &Value,
    literals: &[Option<Literal>],
    tolerance: Tolerance,
    period: Option<f64>,
) -> Comparison {
    let (t, e) = (typed.components(), expected.components());
    let cols = expected.shape().1;
    let scale = t.iter().chain(&e).fold(0.0f64, |m, v| m.max(v.abs()));
    let (rel, abs) = match tolerance {
        Tolerance::Relative { rel, abs } => (rel, abs),
        Tolerance::Digits { .. } => (REL_TOL, ABS_TOL),
    };
    let mut wrong = Vec::new();
    let mut rounded = false;
    let mut more_digits = None;
    for (i, (x, y)) in t.iter().zip(&e).enumerate() {
        if difference(*x, *y, period).abs() <= rel * scale + abs {
            continue;
        }
        let lit = match tolerance {
            Tolerance::Digits { min_significant } => literals
                .get(i)
                .copied()
                .flatten()
                .map(|l| (l, min_significant)),
            Tolerance::Relative { .. } => None,
        };
        match lit {
            Some((l, min)) => {
                // Judge the typed digits against the expected value shifted into the same period.
                let y_near = x - difference(*x, *y, period);
                if digits_match(&l, y_near) {
                    if l.significant < min {
                        more_digits = Some(min);
                    } else {
                        rounded = true;
                    }
                } else {
                    wrong.push((i / cols, i % cols));
                }
            }
            None => wrong.push((i / cols, i % cols)),
        }
    }
    if !wrong.is_empty() {
        Comparison::Wrong { entries: wrong }
    } else if let Some(min_significant) = more_digits {
        Comparison::MoreDigits { min_significant }
    } else {
        Comparison::Equal { rounded }
    }
}

/// Which entries of a value are wrong, as a reader names them.
#[derive(Debug, Clone, PartialEq)]
pub struct Entries {
    /// Components of a vector or quaternion, or entries of a matrix.
    pub kind: EntryKind,
    /// How many.
    pub count: usize,
    /// `2`, `x and w`, `(1, 3) and (2, 3)`: 1-based, as a reader counts.
    pub list: Said,
}

/// What a wrong part of an answer is called.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EntryKind {
    /// Of a vector or a quaternion.
    Component,
    /// Of a matrix.
    Entry,
}

impl Entries {
    /// The one of two messages (`component` and `entry` forms of a count) that fits.
    pub fn say(
        &self,
        components: Plural,
        entries: Plural,
        args: &[(&str, &dyn std::fmt::Display)],
    ) -> Said {
        let form = match self.kind {
            EntryKind::Component => components,
            EntryKind::Entry => entries,
        };
        crate::expr::say::say_n(form, self.count, args, &[("list", &self.list)])
    }
}

/// The wrong `entries` of `value` ("component 2", "entries (1, 3) and (2, 3)"); none
/// for a number, which has no entries to name.
pub fn describe_entries(entries: &[(usize, usize)], value: &Value) -> Option<Entries> {
    let (rows, cols) = value.shape();
    if rows == 1 && cols == 1 {
        return None;
    }
    let names: Vec<String> = entries
        .iter()
        .map(|(r, c)| match (value, cols) {
            (Value::Quat(_), _) => ["x", "y", "z", "w"]
                .get(*r)
                .map_or("?".into(), |s| s.to_string()),
            (_, 1) => format!("{}", r + 1),
            _ => format!("({}, {})", r + 1, c + 1),
        })
        .collect();
    let list = match names.split_last() {
        None => Said::default(),
        Some((last, [])) => Said::same(last.clone()),
        Some((last, init)) => say(t::AND, &[("a", &init.join(", ")), ("b", last)], &[]),
    };
    let kind = match (value, cols) {
        (Value::Quat(_), _) | (_, 1) => EntryKind::Component,
        _ => EntryKind::Entry,
    };
    Some(Entries {
        kind,
        count: names.len(),
        list,
    })
}

/// The note for an answer right to its digits: the value more exactly.
pub fn more_exactly(expected: &Value) -> Said {
    let value = match expected {
        Value::Scalar(x) => fmt_num(*x),
        other => other.inline(),
    };
    t::MORE_EXACTLY.with(&[("value", &value)])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::precision::literal;
    use glam::DVec3;

    #[test]
    fn entries_are_found_and_named() {
        let e = Value::Vec3(DVec3::new(1.0, 2.0, 3.0));
        let t = Value::Vec3(DVec3::new(1.0, 2.5, 3.0));
        let c = compare(&t, &e, &[], Tolerance::default(), None);
        assert_eq!(
            c,
            Comparison::Wrong {
                entries: vec![(1, 0)]
            }
        );
        let one = describe_entries(&[(1, 0)], &e).unwrap();
        assert_eq!(
            (one.kind, one.count, one.list.en()),
            (EntryKind::Component, 1, "2")
        );
        let m = Value::Mat3(glam::DMat3::IDENTITY);
        let two = describe_entries(&[(0, 2), (1, 2)], &m).unwrap();
        assert_eq!(two.kind, EntryKind::Entry);
        assert_eq!(two.list.en(), "(1, 3) and (2, 3)");
        assert_eq!(two.list.get(crate::text::Lang::Ko), "(1, 3) 및 (2, 3)");
        assert_eq!(
            two.say(t::WRONG_COMPONENTS, t::WRONG_ENTRIES, &[]).en(),
            "Not right: entries (1, 3) and (2, 3) are wrong."
        );
        assert!(describe_entries(&[(0, 0)], &Value::Scalar(1.0)).is_none());
    }

    #[test]
    fn digits_and_periods() {
        let e = Value::Scalar(30f64.to_radians().cos());
        let lit = |s: &str| vec![literal(s, s.parse().unwrap())];
        let c = |s: &str| {
            compare(
                &Value::Scalar(s.parse().unwrap()),
                &e,
                &lit(s),
                Tolerance::default(),
                None,
            )
        };
        assert_eq!(c("0.866"), Comparison::Equal { rounded: true });
        assert_eq!(c("0.87"), Comparison::MoreDigits { min_significant: 3 });
        assert_eq!(c("0.9"), Comparison::MoreDigits { min_significant: 3 });
        assert_eq!(
            c("0.5"),
            Comparison::Wrong {
                entries: vec![(0, 0)]
            }
        );
        assert_eq!(
            c("0.867"),
            Comparison::Wrong {
                entries: vec![(0, 0)]
            }
        );
        let tau = std::f64::consts::TAU;
        let a = compare(
            &Value::Scalar(1.0 + tau),
            &Value::Scalar(1.0),
            &[],
            Tolerance::default(),
            Some(tau),
        );
        assert_eq!(a, Comparison::Equal { rounded: false });
    }
}
