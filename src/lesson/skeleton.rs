//! `gimbal new ID`: a commented lesson skeleton that passes `gimbal check` as written.

/// The skeleton text for a lesson with this id.
pub fn lesson(id: &str) -> String {
    SKELETON.replace("{id}", id)
}

const SKELETON: &str = r#"# A gimbal lesson. Every formula here is checked by `gimbal check` against the core
# math library; `gimbal test` runs the exercise tests. Text fields may be a string or a
# table by language: title = { en = "…", ko = "…" } (English is required).
format_version = 1
id = "{id}"
title = "A new lesson"
order = 1000                 # position in the lesson map; unique across lessons
summary = "One sentence on what the student learns."
prerequisites = []           # ids of lessons to do first

# Live values the student turns with the keys. With unit = "deg" the value is shown in
# degrees and expressions see radians.
[[params]]
name = "theta"
label = "θ"
value = 45
min = -180
max = 180
step = 15
fine_step = 1
unit = "deg"

# Symbols sampled at random for claims and formula answers:
# { range = [lo, hi] } (scalar), { kind = "vec3", range = [lo, hi] }, { kind = "unit_vec3" }, { kind = "unit_quat" }.
[vars]
t = { range = [-3.1, 3.1] }

# Named expressions over params, vars and other defs.
[defs]
R = "rot_x(theta)"

[[steps]]
id = "first"
title = "A first step"
# Prose; $…$ marks a formula in the expression language, rendered in Unicode.
text = "The matrix $rot_x(theta)$ turns about the x axis."
show = [{ label = "Rx(θ)", expr = "R" }]
# Each claim is `lhs == rhs` and must hold at 32 random samples of the params and vars.
claims = [{ claim = "rot_x(t) * vector(1, 0, 0) == vector(1, 0, 0)", because = "the axis does not move" }]
# Models: cube, plane, letter_f, axes_only. `ghost_at = "…"` places the ghost (default: the
# untransformed model).
wireframe = { model = "plane", transform = "R", axes = true, ghost = true }
# Instead of a wireframe, a step may show the interpolation explorer: key quaternions over
# params (at least 2, at least 4 with squad), a marked point whose path is drawn, the methods
# shown side by side (default all three), whether the shortest path starts enforced:
# explorer = { keys = ["quat(0, 0, 0, 1)", "quat_euler(0, 0, theta)"], point = "[1, 0.2, 0]", methods = ["lerp", "slerp"], shortest = true }

[steps.exercise]
id = "first-exercise"
prompt = "Where does Rx(θ) take the direction (1, 0, 0)?"
kind = "value"               # value | formula | rotation
answer = "R * vector(1, 0, 0)"
hints = ["The x axis is the axis of the turn.", "What does a turn do to the directions along its own axis?"]
feedback = [{ when = "vector(0, 1, 0)", message = "That is where a turn about z would take it." }]
tests = [
  { input = "vector(1, 0, 0)", expect = "correct" },
  { input = "vector(0, 1, 0)", expect = "incorrect", message = "turn about z" },
  { input = "1", expect = "invalid" },
]
"#;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::load::{Source, parse_all};
    use crate::lesson::validate::check_all;

    #[test]
    fn the_skeleton_passes_check() {
        let src = Source {
            path: "new.toml".into(),
            text: lesson("my-lesson"),
        };
        let (loaded, errors) = parse_all(vec![src]);
        assert_eq!(errors, vec![]);
        assert_eq!(loaded[0].lesson.id, "my-lesson");
        assert_eq!(check_all(&loaded, &[]), vec![]);
    }
}
