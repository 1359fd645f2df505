//! The lesson file format (TOML). Unknown keys are errors, so a typo never drops content.
//!
//! ```toml
//! format_version = 1
//! id = "rotation-z"
//! title = "Rotation about z"            # or { en = "…", ko = "…" }
//! order = 5
//! summary = "…"
//! prerequisites = ["scale"]
//!
//! [[params]]                            # live values the student turns
//! name = "theta"
//! label = "θ"                           # or { en = "point x", ko = "점 x" }
//! value = 30
//! min = -180
//! max = 180
//! step = 15
//! fine_step = 1
//! unit = "deg"                          # the value is in degrees; expressions see radians
//!
//! [vars]                                # sampled symbols for claims and formula answers
//! t = { range = [0, 1] }
//! a = { kind = "unit_vec3" }
//!
//! [defs]                                # named expressions over params, vars and other defs
//! R = "rot_z(theta)"
//!
//! [[steps]]
//! id = "matrix"
//! title = "The matrix"
//! text = "Prose with $inline formulas$."
//! show = [{ label = "Rz(θ)", expr = "R", symbolic = "…" }]
//! claims = [{ claim = "R * point(1, 0, 0) == point(cos(theta), sin(theta), 0)" }]
//! wireframe = { model = "plane", transform = "R", axes = true, ghost = true }
//! # or, instead of a wireframe, the interpolation explorer (keys are quaternions over params):
//! # explorer = { keys = ["quat(0, 0, 0, 1)", "quat_axis_angle([0, 0, 1], theta)"],
//! #              point = "[1, 0.2, 0]", methods = ["lerp", "slerp"], shortest = true }
//! [steps.exercise]
//! …
//! ```

use schemars::JsonSchema;
use serde::Deserialize;
use std::collections::BTreeMap;

use super::formula::Formula;
use super::given::GivenDef;
use super::text::Text;
use crate::math::interp_path::Method;
use crate::text::Lang;

/// The format version this build reads.
pub const FORMAT_VERSION: u32 = 1;

#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Lesson {
    pub format_version: u32,
    pub id: String,
    pub title: Text,
    pub order: u32,
    #[serde(default)]
    pub summary: Text,
    #[serde(default)]
    pub prerequisites: Vec<String>,
    #[serde(default)]
    pub params: Vec<Param>,
    #[serde(default)]
    pub vars: BTreeMap<String, VarDef>,
    #[serde(default)]
    pub defs: BTreeMap<String, Formula>,
    /// Functions the lesson teaches: its exercises do not take them in answers (unless an
    /// exercise `allow`s one), so that building H_xy is not answered by `shear_xy(θ)`.
    #[serde(default)]
    pub teaches: Vec<String>,
    /// What the lesson defines and justifies first: function names (`conj`; `inverse(quat)`
    /// for a function's calls on a quaternion only), or `"quat * quat"` for the product of
    /// two quaternions. It refuses nothing, unlike `teaches`: `gimbal check`
    /// refuses a lesson whose step formulas use what only a lesson outside its transitive
    /// prerequisites introduces (unless the use is marked `forward`).
    #[serde(default)]
    pub introduces: Vec<String>,
    pub steps: Vec<Step>,
}

/// The unit a parameter is shown and turned in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "lowercase")]
pub enum Unit {
    /// Plain number (also radians shown as radians).
    #[default]
    #[serde(rename = "")]
    None,
    /// Degrees on screen; expressions see radians.
    Deg,
    Rad,
}

/// A live value the student turns with keys.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Param {
    pub name: String,
    /// The label on screen, a plain string (English) or by language; the name when absent.
    #[serde(default)]
    pub label: Option<Text>,
    pub value: f64,
    pub min: f64,
    pub max: f64,
    pub step: f64,
    #[serde(default)]
    pub fine_step: Option<f64>,
    #[serde(default)]
    pub unit: Unit,
    /// With `unit = "deg"`: the range or value lies within ±2π on purpose (a slider of a
    /// few degrees), not radians written by mistake.
    #[serde(default)]
    pub small_angles: bool,
}

impl Param {
    /// The value expressions see for a shown value (degrees become radians).
    pub fn to_expr_value(&self, shown: f64) -> f64 {
        if self.unit == Unit::Deg {
            shown.to_radians()
        } else {
            shown
        }
    }

    /// The label on screen in `lang` (English when the lesson has none in `lang`; the
    /// name when no label is given).
    pub fn label(&self, lang: Lang) -> &str {
        self.label
            .as_ref()
            .map_or(&self.name, |t| t.get(lang.code()))
    }

    /// The fine step (a tenth of the step when not given).
    pub fn fine(&self) -> f64 {
        self.fine_step.unwrap_or(self.step / 10.0)
    }
}

/// What a variable is sampled from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum VarKind {
    #[default]
    Scalar,
    Vec3,
    UnitVec3,
    UnitQuat,
}

#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VarDef {
    #[serde(default)]
    pub kind: VarKind,
    /// `[lo, hi]` for scalars and vec3 coordinates.
    #[serde(default)]
    pub range: Option<[f64; 2]>,
}

#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Step {
    pub id: String,
    pub title: Text,
    pub text: Text,
    /// Params this step lets the student turn (default: all).
    #[serde(default)]
    pub params: Option<Vec<String>>,
    /// Narrower ranges `[min, max]` (in the param's unit) some of the step's params turn in,
    /// inside the lesson's: `ranges = { theta = [40, 140] }`. The step's picture is framed
    /// over everything it reaches within them (see `Step::within`), so that the slide of a
    /// shear stays on the panel at one readable scale; entering the step brings a value
    /// outside back to the nearest end.
    #[serde(default)]
    pub ranges: BTreeMap<String, [f64; 2]>,
    #[serde(default)]
    pub show: Vec<Show>,
    #[serde(default)]
    pub wireframe: Option<Wireframe>,
    #[serde(default)]
    pub explorer: Option<Explorer>,
    #[serde(default)]
    pub claims: Vec<Claim>,
    /// Functions this step teaches, forbidden in its exercise's answer like the lesson's.
    #[serde(default)]
    pub teaches: Vec<String>,
    /// Why this step's formulas may use what a later lesson introduces (see the lesson's
    /// `introduces`): a deliberate forward reference, said to the author.
    #[serde(default)]
    pub forward: Option<String>,
    #[serde(default)]
    pub exercise: Option<Exercise>,
}

impl Step {
    /// The lesson's `params` as this step turns them: each one named in [`Step::ranges`]
    /// with its `min` and `max` from there (its value brought inside), the rest as they are.
    pub fn within(&self, params: &[Param]) -> Vec<Param> {
        params
            .iter()
            .map(|p| match self.ranges.get(&p.name) {
                Some(&[lo, hi]) => Param {
                    min: lo,
                    max: hi,
                    value: p.value.clamp(lo.min(hi), hi.max(lo)),
                    ..p.clone()
                },
                None => p.clone(),
            })
            .collect()
    }
}

/// A live value shown beside the prose.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Show {
    /// The value's name on screen (a formula such as `Rz(θ)` reads the same in every
    /// language; words take a translation: `{ en = "difference", ko = "차" }`).
    pub label: Text,
    pub expr: Formula,
    /// The symbolic form, shown when the student toggles numbers off.
    #[serde(default)]
    pub symbolic: Option<String>,
    /// The value gives the step's exercise away though it is not its answer as a formula
    /// (the asked quantity for the numbers the sliders can be set to, or one move from
    /// it): shown as `?` until the exercise is solved or its solution shown.
    #[serde(default)]
    pub until_solved: bool,
    /// Why this value may use what a later lesson introduces (a deliberate forward use).
    #[serde(default)]
    pub forward: Option<String>,
}

#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Wireframe {
    pub model: String,
    pub transform: Formula,
    #[serde(default)]
    pub axes: bool,
    /// Draw a faint ghost of the model, to compare with.
    #[serde(default)]
    pub ghost: bool,
    /// Where the ghost stands (a mat4, mat3 or quat, like `transform`); without it the
    /// ghost is the untransformed model. Giving it shows the ghost.
    #[serde(default)]
    pub ghost_at: Option<Formula>,
    /// Two points (vec3) the rotation axis passes through.
    #[serde(default)]
    pub rotation_axis: Option<[Formula; 2]>,
    #[serde(default)]
    pub pivot: Option<Formula>,
    /// Where the camera starts: `three_quarter` (the default) or `front`, looking along
    /// −z with a slight turn, for a step whose point lies in the xy plane (a shear).
    #[serde(default)]
    pub view: View,
}

/// A wireframe's starting view.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum View {
    /// From the front right, above: every axis reads.
    #[default]
    ThreeQuarter,
    /// Nearly along −z: the xy plane undistorted, depth barely showing.
    Front,
}

/// The interpolation explorer: an object turned through a chain of key orientations by
/// several methods side by side, with the path of a marked point for each method and a
/// plot of angular speed (and LERP's |q|) against the global parameter s ∈ [0, n − 1].
/// It takes the place of the step's wireframe.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Explorer {
    /// The key orientations in order, each a quaternion formula over params (normalised when
    /// used): at least 2, at least 4 when the methods include squad.
    pub keys: Vec<Formula>,
    /// The marked point (a vec3) whose path is drawn for each method.
    pub point: Formula,
    /// The methods shown side by side (default: all three).
    #[serde(default = "all_methods")]
    pub methods: Vec<InterpMethod>,
    /// Whether the shortest path is enforced when the step opens (default true): each key
    /// negated where its dot with the key before is negative. The student can toggle it.
    #[serde(default = "enforced")]
    pub shortest: bool,
    /// The model that turns (default "letter_f").
    #[serde(default = "explorer_model")]
    pub model: String,
}

/// An interpolation method of the explorer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum InterpMethod {
    Lerp,
    Slerp,
    Squad,
    /// SQUAD with the lecture's printed tangent (erratum E6), to watch the mistake.
    SquadPrinted,
}

impl From<InterpMethod> for Method {
    fn from(m: InterpMethod) -> Method {
        match m {
            InterpMethod::Lerp => Method::Lerp,
            InterpMethod::Slerp => Method::Slerp,
            InterpMethod::Squad => Method::Squad,
            InterpMethod::SquadPrinted => Method::SquadPrinted,
        }
    }
}

fn all_methods() -> Vec<InterpMethod> {
    vec![InterpMethod::Lerp, InterpMethod::Slerp, InterpMethod::Squad]
}

fn enforced() -> bool {
    true
}

fn explorer_model() -> String {
    "letter_f".into()
}

/// A comparison that `gimbal check` proves at random samples: `lhs == rhs`, or `!=`, `<`,
/// `<=`, `>`, `>=` (an inequality holds up to rounding).
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Claim {
    pub claim: Formula,
    /// Why it holds, for the author and the reviewer (not shown to students).
    #[serde(default)]
    pub because: Option<Text>,
    /// Why this claim may use what a later lesson introduces (a deliberate forward use).
    #[serde(default)]
    pub forward: Option<String>,
}

/// What kind of answer is asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    #[default]
    Value,
    Formula,
    Rotation,
}

#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Exercise {
    pub id: String,
    pub prompt: Text,
    #[serde(default)]
    pub kind: Kind,
    /// The expected answer, computed by the core library.
    pub answer: Formula,
    /// For formula answers: the params and vars the formula is in (sampled when judging).
    #[serde(default)]
    pub variables: Vec<String>,
    /// The exercise's own data, drawn per student and variant (see `lesson::given`): the
    /// answer, feedback rules and tests may use these names, and the prompt, hints,
    /// feedback and solution write them as `{name}`.
    #[serde(default)]
    pub given: BTreeMap<String, GivenDef>,
    /// Conditions the given data must meet (`dot(u, [0, 0, 1]) < 0`): drawn again until
    /// every one holds.
    #[serde(default, rename = "where")]
    pub constraints: Vec<Formula>,
    /// Why the given data may take fewer than 8 distinct draws (every student then shares
    /// a few sets of numbers); without it, fewer than 8 is an error.
    #[serde(default)]
    pub few_draws: Option<String>,
    /// Functions and operations the answer may not use, besides the ones the lesson and step
    /// teach (an answer that uses one is not graded, with a message naming it). An operation
    /// is written by its operand types and matched however the student writes it:
    /// `"quat * quat"`, `"mat4 * mat4"`, `"mat * mat"` (both sizes), `"mat4 * vec4"`.
    #[serde(default)]
    pub forbid: Vec<String>,
    /// Taught functions and operations this exercise takes after all (e.g. a later step that
    /// uses them); for the shortcut search (`gimbal check --shortcuts`) also what the
    /// exercise declares fair to use (an accepted candidate using only these and the
    /// elementary vocabulary is not a shortcut).
    #[serde(default)]
    pub allow: Vec<String>,
    /// Candidates of the shortcut search this exercise accepts on purpose, each with why.
    #[serde(default)]
    pub shortcut_ok: Vec<ShortcutOk>,
    /// Significant digits a typed decimal needs (default 3).
    #[serde(default)]
    pub digits: Option<u32>,
    /// Relative tolerance instead of the digits rule.
    #[serde(default)]
    pub tolerance: Option<f64>,
    /// Compare modulo this period (e.g. `"2*pi"` for angles).
    #[serde(default)]
    pub period: Option<Formula>,
    #[serde(default)]
    pub hints: Vec<Text>,
    /// Wrong attempts after which the solution may be shown (default 3).
    #[serde(default)]
    pub reveal_after: Option<u32>,
    /// Worked solution shown on reveal (the answer expression is always shown).
    #[serde(default)]
    pub solution: Option<Text>,
    #[serde(default)]
    pub feedback: Vec<FeedbackRule>,
    #[serde(default)]
    pub tests: Vec<TestCase>,
}

/// One accepted answer that uses a library function on purpose: `input` is written like a
/// test's (a template over the exercise's data, `rot_x(-{phi})`), `why` says why knowing
/// to use it is the point (for authors; never shown to the student).
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ShortcutOk {
    pub input: String,
    pub why: String,
}

#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FeedbackRule {
    /// A name for the rule (lowercase letters, digits and '-', unique in the exercise): the
    /// dashboard, the class report and the attempt log name the rule by it (else by the
    /// first words of its message).
    #[serde(default)]
    pub id: Option<String>,
    pub when: Formula,
    pub message: Text,
}

impl FeedbackRule {
    /// How reports name the rule: its id, else the first words of its English message.
    pub fn name(&self) -> String {
        if let Some(id) = &self.id {
            return id.clone();
        }
        first_words(self.message.en(), RULE_NAME_WORDS)
    }
}

/// Words a report names a rule without an id by (see [`FeedbackRule::name`]).
pub const RULE_NAME_WORDS: usize = 5;

/// The first `n` words of `text` (with "…" when there are more), for naming a rule: in a
/// report ([`RULE_NAME_WORDS`]) or on the instructor's dashboard.
pub fn first_words(text: &str, n: usize) -> String {
    let words: Vec<&str> = text.split_whitespace().collect();
    let mut out = words[..words.len().min(n)].join(" ");
    if words.len() > n {
        out.push('…');
    }
    out
}

/// The outcome a scripted test expects.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Expect {
    Correct,
    Incorrect,
    Invalid,
}

/// A typed input and the verdict it must get.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TestCase {
    pub input: String,
    pub expect: Expect,
    /// The built-in diagnosis code it must get (e.g. "sign").
    #[serde(default)]
    pub diagnosis: Option<String>,
    /// Text the verdict's message must contain (e.g. part of a feedback rule's message).
    #[serde(default)]
    pub message: Option<String>,
}

/// Wrong attempts before the solution may be shown, when the exercise does not say.
pub const DEFAULT_REVEAL_AFTER: u32 = 3;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_words_counts_words_and_marks_the_cut() {
        assert_eq!(first_words("a b  c", 5), "a b c");
        assert_eq!(first_words("one two three", 2), "one two…");
    }

    #[test]
    fn a_rule_is_named_by_its_id_else_its_first_words_never_its_number() {
        let rule = |id: Option<&str>, message: &str| FeedbackRule {
            id: id.map(str::to_string),
            when: Formula::new("1"),
            message: Text::Plain(message.into()),
        };
        assert_eq!(rule(Some("mirror"), "That mirrors x.").name(), "mirror");
        assert_eq!(
            rule(None, "That adds B − A to every point (a translation).").name(),
            "That adds B − A…"
        );
        assert_eq!(rule(None, "Too small.").name(), "Too small.");
    }
}
