//! An exercise's own data, drawn per student: each `given` value from its range (a number
//! or an angle on a grid, a vector of small integers, with a whole-number length if
//! asked), under the exercise's `where` constraints, from a seed made of the class secret,
//! the student id, the lesson, the exercise and the variant number (WeBWorK's per-student
//! seeds, STACK's variants). The same student gets the same numbers after a restart; two
//! students get different ones; without the class secret nobody can compute a classmate's.
//!
//! Texts are templates over the data: `{u}` is the value of `u` written by the formula
//! printer (an angle in degrees, `60°`; an integer vector `[2, 3, 6]`), `{{` and `}}` a
//! literal brace. Test inputs are templates too, written in the expression language
//! (`60deg`), so a test means the same thing in every variant.

use std::collections::BTreeMap;

use schemars::JsonSchema;
use serde::Deserialize;
use sha2::{Digest, Sha256};

use crate::expr::{Env, Expr, Value, eval};

/// How many draws `where` constraints get before a variant counts as impossible.
pub const MAX_DRAWS: u32 = 2000;

/// The kind of a given value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum GivenKind {
    /// A number on the grid `lo, lo + step, …` within `range` (default step 1).
    #[default]
    Number,
    /// An angle in degrees on the grid of `step` (default 15) within `range` (default
    /// [15, 165]); expressions see it in radians.
    Angle,
    /// A vector of three integers in `range` (default [-6, 6]), not zero.
    Vector,
}

/// One given value's definition.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GivenDef {
    #[serde(default)]
    pub kind: GivenKind,
    /// `[lo, hi]`: of the number, of the angle in degrees, of each vector component.
    #[serde(default)]
    pub range: Option<[f64; 2]>,
    /// The grid of numbers and angles (degrees for angles).
    #[serde(default)]
    pub step: Option<f64>,
    /// A vector whose length is a whole number (`(2, 3, 6)` has length 7), so its unit
    /// vector has exact components.
    #[serde(default)]
    pub whole_length: bool,
    /// For an angle: the range lies within ±2π on purpose (a few degrees), not radians
    /// written by mistake.
    #[serde(default)]
    pub small_angles: bool,
}

/// One drawn value, with how it is written.
#[derive(Debug, Clone, PartialEq)]
pub struct Drawn {
    pub value: Value,
    /// As the student reads it (`60°`, `[2, 3, 6]`, `1.5`).
    pub shown: String,
    /// In the expression language (`60deg`), for test inputs.
    pub source: String,
}

/// The data of one variant of an exercise.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Instance {
    pub values: BTreeMap<String, Drawn>,
}

/// Who the data are for: the student, the class secret, the exercise and the variant.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Seed<'a> {
    pub secret: &'a [u8],
    pub student: &'a str,
    pub lesson: &'a str,
    pub exercise: &'a str,
    pub variant: u32,
}

impl Seed<'_> {
    /// SHA-256 of the parts, each length-prefixed, as the RNG's seed: without the secret
    /// the seed of another student cannot be computed.
    fn value(&self) -> u64 {
        let mut h = Sha256::new();
        for part in [
            self.secret,
            self.student.as_bytes(),
            self.lesson.as_bytes(),
            self.exercise.as_bytes(),
            &self.variant.to_le_bytes(),
        ] {
            h.update((part.len() as u64).to_le_bytes());
            h.update(part);
        }
        let digest = h.finalize();
        u64::from_le_bytes(digest[..8].try_into().unwrap_or([0; 8]))
    }
}

/// A number as short text: whole numbers without a point, others to 6 decimals, trimmed.
pub(super) fn number_text(x: f64) -> String {
    if x == x.round() && x.abs() < 1e15 {
        format!("{}", x as i64)
    } else {
        let s = format!("{x:.6}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// The values on the grid `lo + k·step` within `[lo, hi]`.
fn grid(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    if !(step > 0.0) || !(lo <= hi) || !lo.is_finite() || !hi.is_finite() {
        return Vec::new();
    }
    let n = ((hi - lo) / step + 1e-9).floor() as i64;
    (0..=n.min(100_000)).map(|k| lo + k as f64 * step).collect()
}

/// Integer vectors with components in `[lo, hi]`, not zero, with a whole length if asked.
fn vectors(lo: f64, hi: f64, whole_length: bool) -> Vec<[i64; 3]> {
    let (lo, hi) = (lo.ceil() as i64, hi.floor() as i64);
    let mut out = Vec::new();
    if hi - lo > 40 {
        return out;
    }
    for x in lo..=hi {
        for y in lo..=hi {
            for z in lo..=hi {
                let n2 = x * x + y * y + z * z;
                let whole = {
                    let r = (n2 as f64).sqrt().round() as i64;
                    r * r == n2
                };
                if n2 > 0 && (!whole_length || whole) {
                    out.push([x, y, z]);
                }
            }
        }
    }
    out
}

impl GivenDef {
    /// Every value this definition can give (a finite list: grids and integer vectors).
    pub fn choices(&self) -> Vec<Drawn> {
        match self.kind {
            GivenKind::Number => {
                let [lo, hi] = self.range.unwrap_or([1.0, 9.0]);
                grid(lo, hi, self.step.unwrap_or(1.0))
                    .into_iter()
                    .map(|x| Drawn {
                        value: Value::Scalar(x),
                        shown: number_text(x),
                        source: number_text(x),
                    })
                    .collect()
            }
            GivenKind::Angle => {
                let [lo, hi] = self.range.unwrap_or([15.0, 165.0]);
                grid(lo, hi, self.step.unwrap_or(15.0))
                    .into_iter()
                    .map(|d| Drawn {
                        value: Value::Scalar(d.to_radians()),
                        shown: format!("{}°", number_text(d)),
                        source: format!("{}deg", number_text(d)),
                    })
                    .collect()
            }
            GivenKind::Vector => {
                let [lo, hi] = self.range.unwrap_or([-6.0, 6.0]);
                vectors(lo, hi, self.whole_length)
                    .into_iter()
                    .map(|[x, y, z]| {
                        let text = format!("[{x}, {y}, {z}]");
                        Drawn {
                            value: Value::Vec3(glam::DVec3::new(x as f64, y as f64, z as f64)),
                            shown: text.clone(),
                            source: text,
                        }
                    })
                    .collect()
            }
        }
    }
}

/// Why no data could be drawn.
#[derive(Debug, Clone, PartialEq)]
pub enum DrawError {
    /// A given value has nothing to choose from (an empty range or grid).
    Empty(String),
    /// The `where` constraints held for none of the draws.
    Unsatisfiable { draws: u32 },
    /// A constraint does not evaluate to true or false.
    Constraint(String),
}

impl std::fmt::Display for DrawError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DrawError::Empty(n) => write!(
                f,
                "given '{n}' has no values to choose from (check its range and step)"
            ),
            DrawError::Unsatisfiable { draws } => write!(
                f,
                "the `where` constraints held for none of {draws} draws: they cannot be met"
            ),
            DrawError::Constraint(m) => write!(f, "a `where` constraint: {m}"),
        }
    }
}

/// Draws the data of one variant: each value uniformly from its choices, redrawn until
/// every constraint holds (with `env` holding the lesson's fixed names).
pub fn draw(
    given: &BTreeMap<String, GivenDef>,
    constraints: &[Expr],
    env: &Env,
    seed: &Seed<'_>,
) -> Result<Instance, DrawError> {
    let choices: Vec<(&String, Vec<Drawn>)> = given.iter().map(|(n, d)| (n, d.choices())).collect();
    if let Some((n, _)) = choices.iter().find(|(_, c)| c.is_empty()) {
        return Err(DrawError::Empty((*n).clone()));
    }
    let mut rng = fastrand::Rng::with_seed(seed.value());
    for _ in 0..MAX_DRAWS {
        let instance = Instance {
            values: choices
                .iter()
                .map(|(n, c)| ((*n).clone(), c[rng.usize(..c.len())].clone()))
                .collect(),
        };
        let env = instance.env(env);
        let mut holds = true;
        for c in constraints {
            match eval(c, &env) {
                Ok(Value::Bool(true)) => {}
                Ok(Value::Bool(false)) => {
                    holds = false;
                    break;
                }
                Ok(other) => {
                    return Err(DrawError::Constraint(format!(
                        "gives {}, not true or false",
                        other.inline()
                    )));
                }
                Err(e) => return Err(DrawError::Constraint(e.message.en().to_string())),
            }
        }
        if holds {
            return Ok(instance);
        }
    }
    Err(DrawError::Unsatisfiable { draws: MAX_DRAWS })
}

/// How a template writes a value: for the student, or as an expression (test inputs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Written {
    Shown,
    Source,
}

impl Instance {
    /// `base` with the drawn values set.
    pub fn env(&self, base: &Env) -> Env {
        let mut env = base.clone();
        for (n, d) in &self.values {
            env.set(n.clone(), d.value);
        }
        env
    }

    /// `template` with each `{name}` of a drawn value written out (`{{`, `}}` are braces);
    /// `{name}` of anything else is kept as it is, so texts without data need no escaping.
    /// Shown, a Korean particle pair after a value (`{u}와(과)`) takes the value's form.
    pub fn render(&self, template: &str, how: Written) -> String {
        let mut out = String::with_capacity(template.len());
        let mut rest = template;
        while let Some(i) = rest.find(['{', '}']) {
            out.push_str(&rest[..i]);
            let tail = &rest[i..];
            if tail.starts_with("{{") || tail.starts_with("}}") {
                out.push_str(&tail[..1]);
                rest = &tail[2..];
                continue;
            }
            let replaced = tail.strip_prefix('{').and_then(|t| {
                let end = t.find('}')?;
                let d = self.values.get(&t[..end])?;
                Some((
                    match how {
                        Written::Shown => d.shown.clone(),
                        Written::Source => d.source.clone(),
                    },
                    end + 2,
                ))
            });
            match replaced {
                Some((text, used)) => {
                    // A negative number right after an operator reads as one in brackets:
                    // `60° − (−150°)`, not `60° − -150°`.
                    let after_operator = out
                        .trim_end()
                        .ends_with(['−', '-', '+', '×', '·', '*', '/', '^']);
                    if how == Written::Shown && after_operator && text.starts_with('-') {
                        out.push_str(&format!("({text})"));
                    } else {
                        out.push_str(&text);
                    }
                    rest = &tail[used..];
                }
                None => {
                    out.push_str(&tail[..1]);
                    rest = &tail[1..];
                }
            }
        }
        out.push_str(rest);
        // A Korean particle pair after a value (`{u}와(과)`) takes the value's form.
        match how {
            Written::Shown => crate::text::particle::resolve(&out),
            Written::Source => out,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;

    fn seed(student: &str, variant: u32) -> Seed<'_> {
        Seed {
            secret: b"",
            student,
            lesson: "l",
            exercise: "e",
            variant,
        }
    }

    fn given() -> BTreeMap<String, GivenDef> {
        let mut g = BTreeMap::new();
        g.insert(
            "u".into(),
            GivenDef {
                kind: GivenKind::Vector,
                range: Some([-6.0, 6.0]),
                step: None,
                whole_length: true,
                small_angles: false,
            },
        );
        g.insert(
            "theta".into(),
            GivenDef {
                kind: GivenKind::Angle,
                range: None,
                step: None,
                whole_length: false,
                small_angles: false,
            },
        );
        g
    }

    #[test]
    fn a_student_gets_the_same_numbers_and_students_differ() {
        let c = [parse("abs(u.z) < norm(u)").unwrap()];
        let a = draw(&given(), &c, &Env::new(), &seed("kim", 0)).unwrap();
        assert_eq!(a, draw(&given(), &c, &Env::new(), &seed("kim", 0)).unwrap());
        let others: std::collections::BTreeSet<String> = (0..30)
            .map(|i| {
                let s = format!("student{i}");
                let d = draw(&given(), &c, &Env::new(), &seed(&s, 0)).unwrap();
                format!("{} {}", d.values["u"].shown, d.values["theta"].shown)
            })
            .collect();
        assert!(others.len() >= 20, "{others:?}");
        // A variant is new data for the same student.
        assert_ne!(a, draw(&given(), &c, &Env::new(), &seed("kim", 1)).unwrap());
        // Every drawn vector has a whole length and is not along z.
        for i in 0..50 {
            let d = draw(&given(), &c, &Env::new(), &seed("kim", i)).unwrap();
            let Value::Vec3(u) = d.values["u"].value else {
                panic!()
            };
            assert_eq!(u.length(), u.length().round());
            assert!(u.z.abs() < u.length());
        }
    }

    #[test]
    fn the_class_secret_changes_every_number() {
        let with = Seed {
            secret: b"class of 2026",
            ..seed("kim", 0)
        };
        let differ = (0..10).any(|v| {
            let a = draw(
                &given(),
                &[],
                &Env::new(),
                &Seed {
                    variant: v,
                    ..with.clone()
                },
            );
            let b = draw(&given(), &[], &Env::new(), &seed("kim", v));
            a != b
        });
        assert!(differ);
    }

    #[test]
    fn constraints_that_cannot_hold_are_an_error() {
        let never = [parse("norm(u) < 0.5").unwrap()];
        assert_eq!(
            draw(&given(), &never, &Env::new(), &seed("kim", 0)),
            Err(DrawError::Unsatisfiable { draws: MAX_DRAWS })
        );
        let not_bool = [parse("norm(u)").unwrap()];
        assert!(matches!(
            draw(&given(), &not_bool, &Env::new(), &seed("kim", 0)),
            Err(DrawError::Constraint(_))
        ));
    }

    #[test]
    fn templates_write_the_data_for_students_and_for_tests() {
        let mut i = Instance::default();
        i.values.insert(
            "theta".into(),
            Drawn {
                value: Value::Scalar(1.0),
                shown: "60°".into(),
                source: "60deg".into(),
            },
        );
        assert_eq!(
            i.render(
                "Turn by {theta} ({{theta}} is {theta}); {unknown} stays",
                Written::Shown
            ),
            "Turn by 60° ({theta} is 60°); {unknown} stays"
        );
        assert_eq!(i.render("rot_z({theta})", Written::Source), "rot_z(60deg)");
        // A negative value after an operator is bracketed for the reader.
        i.values.insert(
            "phi".into(),
            Drawn {
                value: Value::Scalar(-1.0),
                shown: "-150°".into(),
                source: "-150deg".into(),
            },
        );
        assert_eq!(
            i.render("{theta} − {phi}, then {phi}", Written::Shown),
            "60° − (-150°), then -150°"
        );
        assert_eq!(
            i.render("{theta} - {phi}", Written::Source),
            "60deg - -150deg"
        );
    }
}
