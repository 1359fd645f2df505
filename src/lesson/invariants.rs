//! What the tutor relies on in a lesson, refused when the lesson loads (so that every
//! command sees the same lessons, and the tutor lists a refused one with its error
//! instead of opening it): params with finite numbers, `min ≤ value ≤ max` and positive
//! steps; var ranges `[lo, hi]` of finite numbers with `lo < hi`; a step's `ranges` of
//! finite numbers with `min < max`, inside the range of a param the step turns; defs that parse, have
//! no cycle and expand within [`MAX_EXPANDED_NODES`](super::context::MAX_EXPANDED_NODES).

use super::context::Defs;
use super::diagnostic::Diagnostic;
use super::locate::{Key, span};
use super::schema::Lesson;
use super::source::Source;
use crate::math::error::short;

/// The first thing the tutor could not rely on, at its place in the file.
pub fn check(source: &Source, lesson: &Lesson) -> Result<(), Diagnostic> {
    let at = |path: &[Key<'_>], message: String| {
        let offset = span(&source.text, path).map_or(0, |r| r.start);
        Diagnostic::at(&source.path, &source.text, offset, message)
    };
    for (i, p) in lesson.params.iter().enumerate() {
        let field = |name| [Key::Name("params"), Key::Index(i), Key::Name(name)];
        let numbers = [
            ("value", Some(p.value)),
            ("min", Some(p.min)),
            ("max", Some(p.max)),
            ("step", Some(p.step)),
            ("fine_step", p.fine_step),
        ];
        for (name, v) in numbers {
            if let Some(v) = v.filter(|v| !v.is_finite()) {
                return Err(at(
                    &field(name),
                    format!(
                        "param '{}': {name} must be a finite number, not {v}",
                        p.name
                    ),
                ));
            }
        }
        if p.min > p.max {
            return Err(at(
                &field("min"),
                format!(
                    "param '{}': min = {} is above max = {}",
                    p.name,
                    short(p.min),
                    short(p.max)
                ),
            ));
        }
        if !(p.min <= p.value && p.value <= p.max) {
            return Err(at(
                &field("value"),
                format!(
                    "param '{}': value = {} is outside min..max = {}..{}",
                    p.name,
                    short(p.value),
                    short(p.min),
                    short(p.max)
                ),
            ));
        }
        for (name, v) in [("step", Some(p.step)), ("fine_step", p.fine_step)] {
            if let Some(v) = v.filter(|v| *v <= 0.0) {
                return Err(at(
                    &field(name),
                    format!(
                        "param '{}': {name} must be positive, not {}",
                        p.name,
                        short(v)
                    ),
                ));
            }
        }
    }
    for (name, v) in &lesson.vars {
        if let Some([lo, hi]) = v.range
            && !(lo.is_finite() && hi.is_finite() && lo < hi)
        {
            return Err(at(
                &[Key::Name("vars"), Key::Name(name), Key::Name("range")],
                format!(
                    "var '{name}': the range [{}, {}] needs finite lo < hi",
                    short(lo),
                    short(hi)
                ),
            ));
        }
    }
    for (i, step) in lesson.steps.iter().enumerate() {
        for (name, &[lo, hi]) in &step.ranges {
            let path = [
                Key::Name("steps"),
                Key::Index(i),
                Key::Name("ranges"),
                Key::Name(name),
            ];
            let turned = step.params.as_ref().is_none_or(|ps| ps.contains(name));
            let message = match lesson.params.iter().find(|p| &p.name == name) {
                None => Some(format!("the lesson has no param '{name}'")),
                Some(_) if !turned => Some(format!("the step does not turn '{name}'")),
                Some(_) if !(lo.is_finite() && hi.is_finite() && lo < hi) => Some(format!(
                    "the range [{}, {}] needs finite min < max",
                    short(lo),
                    short(hi)
                )),
                Some(p) if lo < p.min || hi > p.max => Some(format!(
                    "the range [{}, {}] leaves the param's {}..{}",
                    short(lo),
                    short(hi),
                    short(p.min),
                    short(p.max)
                )),
                Some(_) => None,
            };
            if let Some(m) = message {
                return Err(at(&path, format!("step '{}': ranges.{name}: {m}", step.id)));
            }
        }
    }
    if let Err((name, message)) = Defs::new(&lesson.defs) {
        return Err(at(
            &[Key::Name("defs"), Key::Name(&name)],
            format!("def '{name}': {message}"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::load::parse;
    use crate::lesson::skeleton;

    /// The skeleton with `from` replaced by `to`, loaded: the error as `line:col: message`.
    fn refused(from: &str, to: &str) -> String {
        let text = skeleton::lesson("x").replacen(from, to, 1);
        assert_ne!(text, skeleton::lesson("x"), "{from} is in the skeleton");
        let d = parse(&Source {
            path: "x.toml".into(),
            text,
        })
        .expect_err("refused");
        format!("{}:{}: {}", d.line, d.col, d.message)
    }

    #[test]
    fn params_the_tutor_could_not_turn_are_refused_where_they_are_written() {
        assert_eq!(
            refused("min = -180", "min = 200"),
            "17:7: param 'theta': min = 200 is above max = 180"
        );
        assert_eq!(
            refused("max = 180", "max = nan"),
            "18:7: param 'theta': max must be a finite number, not NaN"
        );
        assert_eq!(
            refused("value = 45", "value = -inf"),
            "16:9: param 'theta': value must be a finite number, not -inf"
        );
        assert_eq!(
            refused("value = 45", "value = 400"),
            "16:9: param 'theta': value = 400 is outside min..max = -180..180"
        );
        assert_eq!(
            refused("step = 15", "step = 0"),
            "19:8: param 'theta': step must be positive, not 0"
        );
        assert_eq!(
            refused("fine_step = 1", "fine_step = -1"),
            "20:13: param 'theta': fine_step must be positive, not -1"
        );
    }

    #[test]
    fn step_ranges_outside_their_params_are_refused_where_they_are_written() {
        let step = "title = \"A first step\"";
        let with = |r: &str| refused(step, &format!("{step}\nranges = {{ {r} }}"));
        assert_eq!(
            with("theta = [-90, 200]"),
            "35:20: step 'first': ranges.theta: the range [-90, 200] leaves the param's -180..180"
        );
        assert_eq!(
            with("theta = [30, 30]"),
            "35:20: step 'first': ranges.theta: the range [30, 30] needs finite min < max"
        );
        assert_eq!(
            with("phi = [0, 1]"),
            "35:18: step 'first': ranges.phi: the lesson has no param 'phi'"
        );
        let quiet = refused(
            step,
            &format!("{step}\nparams = []\nranges = {{ theta = [0, 90] }}"),
        );
        assert!(quiet.ends_with("the step does not turn 'theta'"), "{quiet}");
        // A range inside the param's loads, and the step turns the param within it.
        let text = skeleton::lesson("x").replacen(
            step,
            &format!("{step}\nranges = {{ theta = [0, 90] }}"),
            1,
        );
        let lesson = parse(&Source {
            path: "x.toml".into(),
            text,
        })
        .expect("loads");
        let within = lesson.steps[0].within(&lesson.params);
        assert_eq!(
            (within[0].min, within[0].max, within[0].value),
            (0.0, 90.0, 45.0)
        );
    }

    #[test]
    fn var_ranges_and_defs_are_refused_where_they_are_written() {
        assert_eq!(
            refused("[-3.1, 3.1]", "[3.1, -3.1]"),
            "26:15: var 't': the range [3.1, -3.1] needs finite lo < hi"
        );
        assert_eq!(
            refused("[-3.1, 3.1]", "[0, nan]"),
            "26:15: var 't': the range [0, NaN] needs finite lo < hi"
        );
        assert_eq!(
            refused("R = \"rot_x(theta)\"", "R = \"R + 1\""),
            "30:5: def 'R': defs refer to each other in a cycle: R → R"
        );
    }
}
