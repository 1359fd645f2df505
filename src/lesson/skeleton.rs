//! `gimbal new ID`: a commented lesson skeleton that passes `gimbal check`, its shortcut
//! search and `gimbal test` as written.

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
# Live values beside the text. None may show the exercise's answer (`gimbal check` refuses one
# that does): here the turned z axis, not the turned y axis the exercise asks for.
show = [{ label = "Rx(θ) (0, 0, 1)", expr = "R * vector(0, 0, 1)" }]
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
prompt = "Where does Rx(θ) take the direction (0, 1, 0)? Write it as a formula in θ."
kind = "formula"             # value | formula | rotation
answer = "vector(0, cos(theta), sin(theta))"
variables = ["theta"]        # what a formula answer is sampled over
# The exercise asks the student to work the turn out, so every builder of it is refused, in
# the answer box and the scratchpad alike; `gimbal check --shortcuts` searches for any other
# function of the library that would answer it in one call.
forbid = ["rot_x", "rot_axis", "rodrigues", "euler", "quat_axis_angle", "quat_euler", "rotate", "to_matrix", "to_matrix4", "mat4 * vec4"]
# Hints stop before the answer: `gimbal check` refuses one whose formula is the answer.
hints = ["A turn about x keeps x and turns the yz-plane: (0, 1, 0) stays in that plane.", "Which point of the unit circle in the yz-plane is at angle θ from the y axis?"]
feedback = [{ when = "vector(0, cos(theta), -sin(theta))", message = "That turns the other way: a positive θ about x takes y towards z." }]
tests = [
  { input = "vector(0, cos(theta), sin(theta))", expect = "correct" },
  { input = "vector(0, cos(theta), -sin(theta))", expect = "incorrect", message = "the other way" },
  { input = "rot_x(theta) * vector(0, 1, 0)", expect = "invalid" },
  { input = "1", expect = "invalid" },
]
"#;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::load::{Source, parse_all};
    use crate::lesson::validate::check_all;

    #[test]
    fn the_skeleton_passes_check_and_its_shortcut_search() {
        let src = Source {
            path: "new.toml".into(),
            text: lesson("my-lesson"),
        };
        let (loaded, errors) = parse_all(vec![src]);
        assert_eq!(errors, vec![]);
        assert_eq!(loaded[0].lesson.id, "my-lesson");
        assert_eq!(check_all(&loaded, &[]), vec![]);
        let found = crate::lesson::shortcuts::search(&loaded[0], None);
        assert_eq!(found.exercises, 1);
        assert!(found.problems.is_empty(), "{:?}", found.problems);
    }
}
