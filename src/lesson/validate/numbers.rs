//! Numbers that defeat the variants or the units, or make right answers wrong:
//!
//! - given data that take fewer than [`MIN_DRAWS`] distinct draws (counted by drawing for
//!   many students: a joint grid under `where` can be huge) unless `few_draws` says why;
//! - an angle `given` whose range, or a degree param whose range or value, lies within
//!   ±2π (radians written where degrees are read: students would get 0.5°…2.5°), unless
//!   `small_angles = true` says it is meant;
//! - ranges and values beyond ±[`MAX_MAGNITUDE`], steps below [`MIN_STEP`], a tolerance
//!   that is not a positive number below 1, digits outside 1..=15.

use std::collections::BTreeSet;

use super::*;
use crate::lesson::exercise::{Student, instance};
use crate::lesson::given::{GivenKind, Written};
use crate::lesson::schema::{Exercise, Unit};
use crate::math::error::short;

/// Distinct draws an exercise's data must be able to take.
pub const MIN_DRAWS: usize = 8;
/// Students drawn for when counting.
const COUNT_STUDENTS: usize = 64;
/// The largest magnitude of a range or value.
pub const MAX_MAGNITUDE: f64 = 1e6;
/// The smallest step.
pub const MIN_STEP: f64 = 1e-9;

const TAU: f64 = std::f64::consts::TAU;

/// Within ±2π (with a little room for rounding, such as 6.2832).
fn within_turn(x: f64) -> bool {
    x.abs() <= TAU + 1e-3
}

/// A range lies within ±2π and is not a single point.
fn radian_range(lo: f64, hi: f64) -> bool {
    within_turn(lo) && within_turn(hi) && lo < hi
}

fn degrees(x: f64) -> String {
    short((x.to_degrees() * 10.0).round() / 10.0)
}

impl Checker<'_> {
    /// The lesson's params and vars (first pass).
    pub(super) fn lesson_numbers(&mut self) {
        let l = self.lesson;
        for (i, p) in l.params.iter().enumerate() {
            let at = |f| vec![Key::Name("params"), Key::Index(i), Key::Name(f)];
            for (f, v) in [("min", p.min), ("max", p.max), ("value", p.value)] {
                if v.abs() > MAX_MAGNITUDE {
                    self.path_error(
                        &at(f),
                        f,
                        format!(
                            "param '{}': {f} = {} is beyond ±1e6; a slider over such a range cannot be turned to a value that matters",
                            p.name,
                            short(v)
                        ),
                    );
                }
            }
            for (f, v) in [("step", Some(p.step)), ("fine_step", p.fine_step)] {
                if let Some(v) = v.filter(|v| *v < MIN_STEP) {
                    self.path_error(
                        &at(f),
                        f,
                        format!(
                            "param '{}': {f} = {} is below 1e-9; the student could never turn it",
                            p.name,
                            short(v)
                        ),
                    );
                }
            }
            if p.unit != Unit::Deg || p.small_angles {
                continue;
            }
            let fractional = p.value != p.value.round();
            if radian_range(p.min, p.max) {
                self.path_error(
                    &at("min"),
                    "min",
                    format!(
                        "param '{}': unit = \"deg\" but min..max = {}..{} lies within ±2π, as radians would; in degrees that is {}..{} (write those, or set small_angles = true if a few degrees are meant)",
                        p.name,
                        short(p.min),
                        short(p.max),
                        degrees(p.min),
                        degrees(p.max)
                    ),
                );
            } else if fractional && within_turn(p.value) && p.value != 0.0 {
                self.path_error(
                    &at("value"),
                    "value",
                    format!(
                        "param '{}': unit = \"deg\" but value = {} reads as radians; in degrees that is {} (write it, or set small_angles = true if {}° is meant)",
                        p.name,
                        short(p.value),
                        degrees(p.value),
                        short(p.value)
                    ),
                );
            }
        }
        for (name, v) in &l.vars {
            if let Some([lo, hi]) = v.range
                && (lo.abs() > MAX_MAGNITUDE || hi.abs() > MAX_MAGNITUDE)
            {
                self.path_error(
                    &[Key::Name("vars"), Key::Name(name), Key::Name("range")],
                    name,
                    format!(
                        "var '{name}': the range [{}, {}] is beyond ±1e6; samples so large hide every difference that matters",
                        short(lo),
                        short(hi)
                    ),
                );
            }
        }
    }

    /// An exercise's given definitions, tolerance and digits (first pass).
    pub(super) fn exercise_numbers(&mut self, ex: &Exercise, what: &str) {
        for (name, g) in &ex.given {
            let at = |f| {
                let mut p = vec![Key::Name("given"), Key::Name(name)];
                if let Some(f) = f {
                    p.push(Key::Name(f));
                }
                p
            };
            if let Some([lo, hi]) = g.range {
                if !(lo.is_finite() && hi.is_finite())
                    || lo.abs() > MAX_MAGNITUDE
                    || hi.abs() > MAX_MAGNITUDE
                {
                    let path = self.in_exercise(&at(Some("range")));
                    self.path_error(
                        &path,
                        name,
                        format!(
                            "{what}: given '{name}': the range [{}, {}] must be finite numbers within ±1e6",
                            short(lo),
                            short(hi)
                        ),
                    );
                } else if g.kind == GivenKind::Angle && !g.small_angles && radian_range(lo, hi) {
                    let path = self.in_exercise(&at(Some("range")));
                    self.path_error(
                        &path,
                        name,
                        format!(
                            "{what}: given '{name}' is an angle in degrees, but its range [{}, {}] lies within ±2π, as radians would: students would get {}°…{}°; in degrees that is [{}, {}] (or set small_angles = true if a few degrees are meant)",
                            short(lo),
                            short(hi),
                            short(lo),
                            short(hi),
                            degrees(lo),
                            degrees(hi)
                        ),
                    );
                }
            }
            if let Some(step) = g.step
                && !(step >= MIN_STEP && step.is_finite())
            {
                let path = self.in_exercise(&at(Some("step")));
                self.path_error(
                    &path,
                    name,
                    format!(
                        "{what}: given '{name}': step = {} must be a number of at least 1e-9",
                        short(step)
                    ),
                );
            }
        }
        if let Some(t) = ex.tolerance
            && !(t > 0.0 && t < 1.0)
        {
            let path = self.in_exercise(&[Key::Name("tolerance")]);
            self.path_error(
                &path,
                "tolerance",
                format!(
                    "{what}: tolerance = {} must be a relative tolerance above 0 and below 1 (0.01 accepts 1 %); with it right answers are marked wrong, or every answer right",
                    short(t)
                ),
            );
        }
        if let Some(d) = ex.digits
            && !(1..=15).contains(&d)
        {
            let path = self.in_exercise(&[Key::Name("digits")]);
            self.path_error(
                &path,
                "digits",
                format!("{what}: digits = {d} must be 1 to 15 (significant digits an f64 holds)"),
            );
        }
    }

    /// The given data can take at least [`MIN_DRAWS`] distinct draws (second pass).
    pub(super) fn enough_draws(&mut self, ex: &Exercise, what: &str) {
        if ex.given.is_empty() || ex.few_draws.is_some() || self.data.is_empty() {
            return;
        }
        let l = self.lesson;
        let env = crate::lesson::context::param_env(
            &l.params,
            &crate::lesson::context::default_values(l),
        );
        let mut seen = BTreeSet::new();
        for k in 0..COUNT_STUDENTS {
            let id = format!("count-{k}");
            let whom = Student {
                id: &id,
                secret: b"",
            };
            let Ok(d) = instance(l, &self.defs, ex, &env, whom, 0) else {
                return;
            };
            let key: Vec<String> = ex
                .given
                .keys()
                .map(|n| d.render(&format!("{{{n}}}"), Written::Source))
                .collect();
            seen.insert(key);
            if seen.len() >= MIN_DRAWS {
                return;
            }
        }
        let path = self.in_exercise(&[Key::Name(if ex.constraints.is_empty() {
            "given"
        } else {
            "where"
        })]);
        self.path_error(
            &path,
            "given",
            format!(
                "{what}: the given data take only {} distinct draws in {COUNT_STUDENTS} students, so students share their numbers (and their answers); widen the ranges or loosen `where` to allow at least {MIN_DRAWS}, or say why with few_draws = \"…\"",
                seen.len()
            ),
        );
    }
}
