//! Texts written for one student's numbers: an exercise with `given` data must write its
//! data as templates (`{theta}`, `{u}`), never as the literal numbers of one variant, or
//! the words on screen and the grader disagree for every other student.
//!
//! A literal is taken as data when it is written as data of that kind: an angle with its
//! unit (`60°`, `60 deg`) on the angle's grid; a vector `(2, 3, 6)` or `[2, 3, 6]` that the
//! vector could be drawn as (the axes `(1, 0, 0)`… are fixed notation, not data); a number
//! given a value (`= 4`) or as a quaternion's part (`4i`) that the number could be drawn as.

use super::*;
use crate::expr::Value;
use crate::lesson::given::{GivenDef, GivenKind};
use crate::lesson::schema::{Exercise, Step};

/// A number written in a text: where it ends, and its value.
struct Number {
    end: usize,
    value: f64,
}

/// The number starting at byte `i` of `s` (a minus sign, `-` or `−`, digits, a decimal
/// part), unless `i` is inside a longer word or number.
fn number_at(s: &str, i: usize) -> Option<Number> {
    let before = s[..i].chars().next_back();
    if before.is_some_and(|c| c.is_alphanumeric() || c == '.' || c == '_') {
        return None;
    }
    let rest = &s[i..];
    let (sign, body) = if let Some(r) = rest.strip_prefix('-') {
        (-1.0, r)
    } else if let Some(r) = rest.strip_prefix('−') {
        (-1.0, r)
    } else {
        (1.0, rest)
    };
    let digits = body.bytes().take_while(u8::is_ascii_digit).count();
    if digits == 0 {
        return None;
    }
    let mut len = digits;
    if body[len..].starts_with('.') {
        let frac = body[len + 1..]
            .bytes()
            .take_while(u8::is_ascii_digit)
            .count();
        if frac > 0 {
            len += 1 + frac;
        }
    }
    let value: f64 = body[..len].parse().ok()?;
    Some(Number {
        end: i + (rest.len() - body.len()) + len,
        value: sign * value,
    })
}

/// Every number of `s`, in order.
fn numbers(s: &str) -> Vec<(usize, Number)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < s.len() {
        if let Some(n) = number_at(s, i) {
            let end = n.end;
            out.push((i, n));
            i = end;
        } else {
            i += s[i..].chars().next().map_or(1, char::len_utf8);
        }
    }
    out
}

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

/// The literal of `s` that writes one of the values `def` can take, if any.
fn data_literal(s: &str, def: &GivenDef) -> Option<String> {
    let choices = def.choices();
    let found = numbers(s);
    match def.kind {
        GivenKind::Angle => found.iter().find_map(|(start, n)| {
            let after = s[n.end..].trim_start_matches(' ');
            let unit = after.starts_with('°') || after.starts_with("deg");
            let drawable = choices.iter().any(|c| match c.value {
                Value::Scalar(r) => same(r.to_degrees(), n.value),
                _ => false,
            });
            (unit && drawable).then(|| s[*start..n.end].to_string() + "°")
        }),
        GivenKind::Number => found.iter().find_map(|(start, n)| {
            let before = s[..*start].trim_end_matches(' ');
            let after = &s[n.end..];
            let as_value = before.ends_with('=')
                || (after.starts_with(['i', 'j', 'k'])
                    && !after[1..].starts_with(|c: char| c.is_alphanumeric()));
            let drawable = choices
                .iter()
                .any(|c| matches!(c.value, Value::Scalar(x) if same(x, n.value)));
            (as_value && drawable).then(|| s[*start..n.end].to_string())
        }),
        GivenKind::Vector => {
            for (k, (start, _)) in found.iter().enumerate() {
                let Some(three) = found.get(k..k + 3) else {
                    break;
                };
                let open = s[..*start].trim_end_matches(' ');
                if !open.ends_with(['(', '[']) {
                    continue;
                }
                let between = |a: &Number, b: usize| s[a.end..b].trim() == ",";
                if !between(&three[0].1, three[1].0) || !between(&three[1].1, three[2].0) {
                    continue;
                }
                if !s[three[2].1.end..].trim_start().starts_with([')', ']']) {
                    continue;
                }
                let v = [three[0].1.value, three[1].1.value, three[2].1.value];
                let axis = v.iter().filter(|x| **x != 0.0).count() == 1
                    && v.iter().all(|x| *x == 0.0 || x.abs() == 1.0);
                let drawable = choices.iter().any(|c| match c.value {
                    Value::Vec3(u) => same(u.x, v[0]) && same(u.y, v[1]) && same(u.z, v[2]),
                    _ => false,
                });
                if drawable && !axis {
                    return Some(format!("({})", &s[*start..three[2].1.end]));
                }
            }
            None
        }
    }
}

impl Checker<'_> {
    /// Each text of `ex` (prompt, hints, solution, feedback) that writes a literal one of
    /// its given values could be is an error: it is one student's number.
    pub(super) fn literal_data(&mut self, step: &Step, ex: &Exercise) {
        if ex.given.is_empty() {
            return;
        }
        let what = format!("step '{}' exercise '{}'", step.id, ex.id);
        let mut texts: Vec<(String, &str)> = Vec::new();
        texts.extend(
            ex.prompt
                .all()
                .into_iter()
                .map(|t| ("prompt".to_string(), t)),
        );
        for (i, h) in ex.hints.iter().enumerate() {
            texts.extend(h.all().into_iter().map(|t| (format!("hint {}", i + 1), t)));
        }
        if let Some(s) = &ex.solution {
            texts.extend(s.all().into_iter().map(|t| ("solution".to_string(), t)));
        }
        for (i, r) in ex.feedback.iter().enumerate() {
            texts.extend(
                r.message
                    .all()
                    .into_iter()
                    .map(|t| (format!("feedback {}", i + 1), t)),
            );
        }
        for (part, text) in texts {
            for (name, def) in &ex.given {
                if let Some(lit) = data_literal(text, def) {
                    self.text_error(
                        text,
                        format!(
                            "{what} {part}: writes {lit}, one student's value of the given '{name}'; write {{{name}}} so that each student reads their own"
                        ),
                    );
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn def(kind: GivenKind, range: [f64; 2]) -> GivenDef {
        GivenDef {
            kind,
            range: Some(range),
            step: None,
            whole_length: false,
            small_angles: false,
        }
    }

    #[test]
    fn an_angle_with_its_unit_on_the_grid_is_data() {
        let angle = def(GivenKind::Angle, [15.0, 165.0]);
        assert_eq!(
            data_literal("Shear by θ = 60°.", &angle),
            Some("60°".into())
        );
        assert_eq!(data_literal("turn 45 deg", &angle), Some("45°".into()));
        // Not on the grid, outside the range, or without a unit: not this angle's data.
        assert_eq!(data_literal("θ = 50°", &angle), None);
        assert_eq!(data_literal("a full 360° turn", &angle), None);
        assert_eq!(data_literal("θ/2 and 4x4", &angle), None);
    }

    #[test]
    fn a_drawable_vector_is_data_and_an_axis_is_notation() {
        let v = def(GivenKind::Vector, [-6.0, 6.0]);
        assert_eq!(
            data_literal("for u = (2, 3, −6) and x", &v),
            Some("(2, 3, −6)".into())
        );
        assert_eq!(data_literal("u = [2,3,6]", &v), Some("(2,3,6)".into()));
        assert_eq!(data_literal("x = (1, 0, 0)", &v), None);
        assert_eq!(data_literal("(0, −1, 0)", &v), None);
        assert_eq!(data_literal("(8, 0, 1)", &v), None, "out of range");
        assert_eq!(data_literal("entries (1, 2) and (2, 3)", &v), None);
    }

    #[test]
    fn a_number_given_a_value_or_a_quaternion_part_is_data() {
        let n = def(GivenKind::Number, [1.0, 9.0]);
        assert_eq!(data_literal("q = 6 + 2i", &n), Some("6".into()));
        assert_eq!(data_literal("q = w + 2i", &n), Some("2".into()));
        assert_eq!(data_literal("the 4x4 matrix, step 3", &n), None);
        assert_eq!(data_literal("x = 12", &n), None, "not drawable");
        assert_eq!(data_literal("component 2 is", &n), None);
    }
}
