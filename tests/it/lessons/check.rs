//! `gimbal check` on deliberately broken lessons: each gets exactly its diagnostic.
//! And the shipped lessons survive being cut short or corrupted: an error, never a panic,
//! in `check` and in the tutor that opens whatever loaded.

use crate::common;

use std::path::PathBuf;

use gimbal::lesson::course::load;
use gimbal::lesson::load::{Source, embedded, from_paths, parse_all};
use gimbal::lesson::validate::check_all;
use proptest::prelude::*;

fn diagnostics(file: &str) -> Vec<String> {
    let path = PathBuf::from("tests/broken_lessons").join(file);
    let (sources, mut problems) = from_paths(&[path]);
    let (loaded, parsed) = parse_all(sources);
    problems.extend(parsed);
    problems.extend(check_all(&loaded, &[]));
    problems.iter().map(ToString::to_string).collect()
}

#[test]
fn every_broken_lesson_gets_its_diagnostic() {
    let cases = [
        (
            "bad_toml.toml",
            "tests/broken_lessons/bad_toml.toml:7:14: unexpected key or value, expected newline, `#`",
        ),
        (
            "unknown_key.toml",
            "tests/broken_lessons/unknown_key.toml:8:1: unknown key `sumary` — did you mean `summary`? (expected one of format_version, id, title, order, summary, prerequisites, params, vars, defs, teaches, introduces, steps)",
        ),
        (
            "wrong_type.toml",
            "tests/broken_lessons/wrong_type.toml:16:9: `value`: invalid type: string \"forty-five\", expected f64",
        ),
        (
            "unknown_function.toml",
            "tests/broken_lessons/unknown_function.toml:30:6: def 'R': unknown function 'rotx' — did you mean rot_x?",
        ),
        (
            "false_claim.toml",
            "tests/broken_lessons/false_claim.toml:39:21: step 'first' claim 1: claim does not hold at θ = -3.141593, t = 1.719466: left = [0, -0.148123, 0.988969, 0], right = [0, 1, 0, 0]",
        ),
        (
            "undefined_answer.toml",
            "tests/broken_lessons/undefined_answer.toml:47:10: step 'first' exercise 'first-exercise' answer: cannot be evaluated at θ = 0.785398: division by zero",
        ),
        (
            "explorer_keys.toml",
            "tests/broken_lessons/explorer_keys.toml:41:79: step 'first' explorer: SQUAD needs at least 4 keys, there are 3",
        ),
        (
            "explorer_zero_key.toml",
            "tests/broken_lessons/explorer_zero_key.toml:41:116: step 'first' explorer key 4: at θ = 0.785398: the zero quaternion <0, 0, 0, 0> has no orientation",
        ),
        (
            "answer_in_text.toml",
            "tests/broken_lessons/answer_in_text.toml:21:38: step 'first' exercise 'x-of-turn': the step's text shows the answer, $cos(theta)$; say it in words the student must still work out, or ask another question",
        ),
        (
            "wrong_verdict.toml",
            "tests/broken_lessons/wrong_verdict.toml:53:13: step 'first' exercise 'first-exercise': test `vector(1, 0, 0)`: expected incorrect, got correct (message: Correct.)",
        ),
    ];
    for (file, expected) in cases {
        assert_eq!(diagnostics(file), vec![expected.to_string()], "{file}");
    }
    // A lesson with several problems gets all of them in one run.
    let several = [
        (
            "forbidden_in_solution.toml",
            vec![
                "tests/broken_lessons/forbidden_in_solution.toml:27:11: step 'first' exercise 'build-rz' forbid: 'rotz_by_hand' is not a function of the expression language (an operation is written by its operand types, as \"quat * quat\" or \"mat * mat\")",
                "tests/broken_lessons/forbidden_in_solution.toml:31:13: step 'first' exercise 'build-rz' solution: $rot_z(theta)$ uses rot_z, which the exercise does not take in an answer; write the solution without it",
                "tests/broken_lessons/forbidden_in_solution.toml:30:10: step 'first' exercise 'build-rz': forbids rot_z, rotz_by_hand but no test shows it: add a test that uses one and expects invalid (\"Not graded\")",
            ],
        ),
        (
            // Problems of the text and of evaluation, all in one run.
            "literal_data.toml",
            vec![
                "tests/broken_lessons/literal_data.toml:19:11: step 'first' exercise 'turn' prompt: writes 60°, one student's value of the given 'phi'; write {phi} so that each student reads their own",
                "tests/broken_lessons/literal_data.toml:22:11: step 'first' exercise 'turn' hint 1: writes (2, 3, 6), one student's value of the given 'u'; write {u} so that each student reads their own",
                "tests/broken_lessons/literal_data.toml:23:13: step 'first' exercise 'turn' solution: writes 3, one student's value of the given 'w'; write {w} so that each student reads their own",
                "tests/broken_lessons/literal_data.toml:14:21: step 'first' claim 1: claim does not hold: left = 0.5, right = 0.866025",
            ],
        ),
        (
            // Item 3: a false equation in the prose, and a prose formula with a name the lesson lacks.
            "prose_formula.toml",
            vec![
                "tests/broken_lessons/prose_formula.toml:39:67: step 'first' text: $(1 - sy) * cz$: 'cz' is not a param, var or def of this lesson",
                "tests/broken_lessons/prose_formula.toml:39:21: step 'first' text: $det(Sc) == sx + sy$: claim does not hold at sx = 0.5, sy = 2.443333, cy = -1.235402, t = -2.541649: left = 1.221667, right = 2.943333",
            ],
        ),
        (
            // Item 4: Korean with another formula, and a number where the English has a template.
            "korean_differs.toml",
            vec![
                "tests/broken_lessons/korean_differs.toml:38:54: step 'first' text: the Korean text's formulas differ from the English text's (missing in Korean: $det(Sc)$; only in Korean: $det(Sc)*2$); a translation keeps every $…$ formula as it is",
                "tests/broken_lessons/korean_differs.toml:44:67: step 'first' exercise 'corner' prompt: the Korean text's templates differ from the English text's (missing in Korean: {cy}; only in Korean: none); write each datum as its template, never as one student's number",
            ],
        ),
        (
            // Item 5: templates that name no datum, in a prompt and in a test input.
            "unknown_template.toml",
            vec![
                "tests/broken_lessons/unknown_template.toml:44:43: step 'first' exercise 'corner' prompt: {cc} is no given datum or param of this exercise, so the student would read it as written (templates: sx, sy, cy)",
                "tests/broken_lessons/unknown_template.toml:49:13: step 'first' exercise 'corner': test `point(1, {cyy}, 0)`: {cyy} in its input is no given datum or param of this exercise; name one of them, or write {{ for a brace",
            ],
        ),
        (
            // Item 1: a formula answer that depends on a param left out of variables.
            "frozen_param.toml",
            vec![
                "tests/broken_lessons/frozen_param.toml:47:13: step 'first' exercise 'corner-x': the answer depends on param 'cy', which is not in `variables`: grading would freeze it at its slider value (0.5), so an answer with that number in its place is marked correct; add \"cy\" to variables (or write {cy} in the prompt, if the question is about its current value)",
            ],
        ),
        (
            // Item 2: a wrong answer that its tests agree with, against the solution and a claim.
            "wrong_answer.toml",
            vec![
                "tests/broken_lessons/wrong_answer.toml:46:58: step 'first' exercise 'corner': the answer `point(sx, 1, 0)` and the solution's last formula $Sc * point(1, 1, 0) = point(sx, sy, 0)$ disagree at sx = 2, sy = 0.5, cy = 0.5: answer = [2, 1, 0, 1], solution = [2, 0.5, 0, 1]; correct whichever is wrong (every right student would be marked wrong, or the solution teaches a mistake)",
                "tests/broken_lessons/wrong_answer.toml:45:10: step 'first' exercise 'corner': the answer `point(sx, 1, 0)` contradicts claim 1 of the step, `Sc * point(1, 1, 0) == point(sx, sy, 0)` at sx = 2, sy = 0.5, cy = 0.5: answer = [2, 1, 0, 1], claim = [2, 0.5, 0, 1]; correct whichever is wrong",
            ],
        ),
        (
            // Item 7: rules that can never fire, and a rule id that is not one.
            "dead_rules.toml",
            vec![
                "tests/broken_lessons/dead_rules.toml:49:10: step 'first' exercise 'corner' feedback rule 3: id 'Unscaled again' must be lowercase letters, digits and '-' (reports name the rule by it)",
                "tests/broken_lessons/dead_rules.toml:47:35: step 'first' exercise 'corner' feedback rule 'same-as-answer': `when` equals the answer, so the rule can never fire (a right answer gets no feedback); write the mistake's formula",
                "tests/broken_lessons/dead_rules.toml:49:35: step 'first' exercise 'corner' feedback rule 'Unscaled again': `when` equals that of rule 'unscaled', which is tried first, so this rule can never fire; merge the two or tell the mistakes apart",
            ],
        ),
        (
            // Item 6: radian slips, absurd numbers, data with few draws.
            "bad_numbers.toml",
            vec![
                "tests/broken_lessons/bad_numbers.toml:26:7: param 'cy': max = 1.00e300 is beyond ±1e6; a slider over such a range cannot be turned to a value that matters",
                "tests/broken_lessons/bad_numbers.toml:27:8: param 'cy': step = 1.00e-300 is below 1e-9; the student could never turn it",
                "tests/broken_lessons/bad_numbers.toml:31:9: param 'turn': unit = \"deg\" but value = 1.5708 reads as radians; in degrees that is 90 (write it, or set small_angles = true if 1.5708° is meant)",
                "tests/broken_lessons/bad_numbers.toml:52:43: step 'first' exercise 'turned': given 'phi' is an angle in degrees, but its range [0.5, 2.5] lies within ±2π, as radians would: students would get 0.5°…2.5°; in degrees that is [28.6, 143.2] (or set small_angles = true if a few degrees are meant)",
                "tests/broken_lessons/bad_numbers.toml:55:13: step 'first' exercise 'turned': tolerance = -0.1 must be a relative tolerance above 0 and below 1 (0.01 accepts 1 %); with it right answers are marked wrong, or every answer right",
                "tests/broken_lessons/bad_numbers.toml:52:9: step 'first' exercise 'turned': the given data take only 6 distinct draws in 64 students, so students share their numbers (and their answers); widen the ranges or loosen `where` to allow at least 8, or say why with few_draws = \"…\"",
                "tests/broken_lessons/bad_numbers.toml:57:13: step 'first' exercise 'turned': test `point(1 * cos(1.5deg), 1 * sin(1.5deg), 0) (variant 0)`: expected correct, got incorrect (message: Not right: components 1, 2, 3 and 4 are wrong.)",
            ],
        ),
        (
            // Item 8: ids and languages; a folder of two lessons with the same order.
            "same_order",
            vec![
                "tests/broken_lessons/same_order/a.toml:43:6: step 'first' exercise 'the corner': the exercise id 'the corner' must be lowercase letters, digits and '-' (it names the exercise in progress files, `<open lesson/id>` and `gimbal exercise`)",
                "tests/broken_lessons/same_order/a.toml:44:67: step 'first' exercise 'the corner' prompt: unknown language `kr` — did you mean `ko`? (texts are written in en and ko)",
                "tests/broken_lessons/same_order/b.toml:5:9: order 1000 is used by lesson 'first-of-two' (tests/broken_lessons/same_order/a.toml) too; the map needs one order per lesson",
            ],
        ),
        (
            // Item 9: errors at the place that is wrong (a name shadowing a built-in, a given range, a forbid entry), not where the text first appears.
            "locations.toml",
            vec![
                "tests/broken_lessons/locations.toml:15:1: 'k' is already a function or constant of the expression language (`gimbal functions` lists them); choose another name",
                "tests/broken_lessons/locations.toml:18:1: 'S' is already a function or constant of the expression language (`gimbal functions` lists them); choose another name",
                "tests/broken_lessons/locations.toml:30:11: step 'first' exercise 'turned' forbid: 'rot_zz' is not a function of the expression language — did you mean rot_z? (an operation is written by its operand types, as \"quat * quat\" or \"mat * mat\")",
                "tests/broken_lessons/locations.toml:29:88: step 'first' exercise 'turned': given 'psi' is an angle in degrees, but its range [0.5, 2.5] lies within ±2π, as radians would: students would get 0.5°…2.5°; in degrees that is [28.6, 143.2] (or set small_angles = true if a few degrees are meant)",
                "tests/broken_lessons/locations.toml:32:10: step 'first' exercise 'turned': forbids rot_zz but no test shows it: add a test that uses one and expects invalid (\"Not graded\")",
            ],
        ),
        (
            // A hint, a feedback message and a Values label that hand over the answer (the
            // feedback its negative), and a hint whose template writes one student's answer.
            "hint_gives_answer.toml",
            vec![
                "tests/broken_lessons/hint_gives_answer.toml:32:11: step 'first' exercise 'x-of-turn': hint 2 writes sin(θ), which is the answer; leave the last move to the student: say what to do, or why, not the result",
                "tests/broken_lessons/hint_gives_answer.toml:35:45: step 'first' exercise 'x-of-turn': feedback rule 1 message writes −sin(θ), which is the answer's negative; leave the last move to the student: say what to do, or why, not the result",
                "tests/broken_lessons/hint_gives_answer.toml:23:20: step 'first' exercise 'x-of-turn': the Values label 'sin θ, cos θ' writes sin(θ), which is the answer; say it in words the student must still work out, or show it only in a live value (hidden until solved)",
                "tests/broken_lessons/hint_gives_answer.toml:54:18: step 'second' exercise 'sum': hint 1 writes 105deg + 75deg, which is the answer; leave the last move to the student: say what to do, or why, not the result",
            ],
        ),
        (
            // Issue 27: labels the answer box reads as something else, or not at all.
            "label_reads_otherwise.toml",
            vec![
                "tests/broken_lessons/label_reads_otherwise.toml:28:29: step 'first' show label 'q1·q2': the answer box reads the label as 0.933013, but the value shown is <0.25, 0.066987, 0.25, 0.933013>: write the label as the box reads it (· is the dot product of two vectors or quaternions, * their product)",
                "tests/broken_lessons/label_reads_otherwise.toml:29:31: step 'first' show label 'q1 × q2': the answer box does not read the label: '×' is the cross product of two 3-vectors (or a product with a number), not of a quat and a quat; for another product write *; write it as the box reads it",
            ],
        ),
    ];
    for (file, expected) in &several {
        assert_eq!(diagnostics(file), *expected, "{file}");
    }
    // Good but for its Korean, which only `check --require-lang ko` asks for (tests/cli.rs).
    assert_eq!(diagnostics("not_in_korean.toml"), Vec::<String>::new());
    let on_disk = std::fs::read_dir("tests/broken_lessons").unwrap().count();
    assert_eq!(
        on_disk,
        cases.len() + several.len() + 1,
        "every broken lesson has a pinned diagnostic"
    );
}

#[test]
fn the_shipped_lessons_pass_check() {
    let (loaded, problems) = parse_all(embedded());
    assert_eq!(problems, vec![]);
    let found: Vec<String> = check_all(&loaded, &[])
        .iter()
        .map(ToString::to_string)
        .collect();
    assert_eq!(found, Vec::<String>::new());
}

/// What is done to a shipped lesson before it is loaded.
#[derive(Debug, Clone)]
enum Damage {
    /// The file ends at this byte (a copy cut short).
    Cut(usize),
    /// This byte is XOR-ed with a non-zero mask (a corrupted copy; invalid UTF-8 is
    /// replaced by U+FFFD, as a reader of the file would see it).
    Flip(usize, u8),
    /// This text is inserted at the character boundary at or before this byte: TOML
    /// punctuation, and the non-ASCII characters lessons use, next to keys and values.
    Insert(usize, &'static str),
}

const INSERTS: [&str; 16] = [
    "=", "\"", "'", "[", "]", "{", "}", ",", "\n", "#", "θ", "⁻¹", "·", "°", "π = 3", "= \"θ\"",
];

fn damage() -> impl Strategy<Value = (usize, Damage)> {
    let at = any::<usize>();
    (
        0..embedded().len(),
        prop_oneof![
            at.prop_map(Damage::Cut),
            (at, 1..=u8::MAX).prop_map(|(at, mask)| Damage::Flip(at, mask)),
            (at, proptest::sample::select(&INSERTS[..])).prop_map(|(at, s)| Damage::Insert(at, s)),
        ],
    )
}

fn damaged(text: &str, damage: &Damage) -> String {
    let len = text.len().max(1);
    match *damage {
        Damage::Cut(at) => String::from_utf8_lossy(&text.as_bytes()[..at % len]).into_owned(),
        Damage::Flip(at, mask) => {
            let mut bytes = text.as_bytes().to_vec();
            if let Some(b) = bytes.get_mut(at % len) {
                *b ^= mask;
            }
            String::from_utf8_lossy(&bytes).into_owned()
        }
        Damage::Insert(at, inserted) => {
            let mut at = at % len;
            while !text.is_char_boundary(at) {
                at -= 1;
            }
            format!("{}{inserted}{}", &text[..at], &text[at..])
        }
    }
}

/// Cases per run; `GIMBAL_FUZZ_CASES` runs a longer campaign (each case checks a whole lesson).
fn fuzz_cases() -> u32 {
    std::env::var("GIMBAL_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(160)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: fuzz_cases(), failure_persistence: None, ..ProptestConfig::default() })]

    /// Cut a shipped lesson short, flip one byte or insert text: loading and checking give
    /// errors, never a panic; and a lesson that loads opens in the tutor, at every step,
    /// without a panic (whether `check` accepts it or not). (A failure found here is pinned
    /// as a unit test where it was fixed.)
    #[test]
    fn damaged_lessons_are_errors_not_panics((which, damage) in damage()) {
        let original = &embedded()[which];
        let text = damaged(&original.text, &damage);
        let (loaded, problems) = parse_all(vec![Source { path: original.path.clone(), text }]);
        let diagnostics = check_all(&loaded, &[]);
        for d in problems.iter().chain(&diagnostics) {
            prop_assert!(!d.message.is_empty());
            prop_assert!(d.to_string().starts_with(&original.path));
        }
        if !loaded.is_empty() {
            walk_in_the_tutor(&loaded[0].source.text);
        }
    }
}

/// Loads the lesson as the tutor does (from a file), opens it on a test terminal and goes
/// through every step, turning its parameters both ways and drawing the screen at each.
fn walk_in_the_tutor(text: &str) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let file = dir.path().join("lesson.toml");
    std::fs::write(&file, text).expect("the lesson is written");
    let (courses, _) = load(Some(&file));
    let Some(steps) = courses.first().map(|c| c.lesson.steps.len()) else {
        return;
    };
    let mut app = common::app_with(courses, &dir.path().join("p.toml"), common::config());
    common::keys(&mut app, "Enter");
    for _ in 0..steps {
        common::screen(&app, 80, 24);
        common::keys(&mut app, "l l h h h H L");
        common::screen(&app, 80, 24);
        common::keys(&mut app, "n");
    }
}

#[test]
fn a_claim_must_be_a_comparison_and_may_be_an_inequality() {
    let check = |claim: &str| -> Vec<String> {
        let text = gimbal::lesson::skeleton::lesson("claims").replace(
            "claim = \"rot_x(t) * vector(1, 0, 0) == vector(1, 0, 0)\"",
            &format!("claim = {claim:?}"),
        );
        let (loaded, errors) = parse_all(vec![Source {
            path: "c.toml".into(),
            text,
        }]);
        assert_eq!(errors, vec![]);
        check_all(&loaded, &[])
            .iter()
            .map(|d| d.message.clone())
            .collect()
    };
    assert_eq!(
        check("norm(vec3(rot_x(t) * vector(1, 2, 3))) <= 4"),
        Vec::<String>::new()
    );
    assert_eq!(
        check("1 + 1"),
        vec!["step 'first' claim 1: a claim is an equation `lhs == rhs` or an inequality (`!=`, `<`, `<=`, `>`, `>=`)".to_string()]
    );
    let wrong = check("cos(t) > 1");
    assert_eq!(wrong.len(), 1);
    assert!(
        wrong[0].starts_with("step 'first' claim 1: claim does not hold at "),
        "{}",
        wrong[0]
    );
}

/// Found by the property test: SQUAD's explorer with a key that does not evaluate (here
/// an unknown function) asked the layout for more rows than the readout has.
#[test]
fn an_explorer_whose_keys_do_not_evaluate_opens_in_the_tutor() {
    let squad = embedded()
        .into_iter()
        .find(|s| s.path.ends_with("17-squad.toml"))
        .expect("the SQUAD lesson ships");
    let text = squad.text.replacen("K1 = \"quat(", "K1 = \"puat(", 1);
    assert_ne!(text, squad.text);
    walk_in_the_tutor(&text);
}

/// The reproduction: `min = 200 > max = 180` (or `max = nan`) panicked the tutor
/// when the lesson was opened. The loader refuses it at its place; the tutor lists it as a
/// file that could not be loaded, and the other lessons still open.
#[test]
fn a_param_the_tutor_could_not_turn_is_a_load_error() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let base = gimbal::lesson::skeleton::lesson("bad-range");
    for (broken, message) in [
        (
            base.replace("min = -180", "min = 200"),
            "bad.toml:17:7: param 'theta': min = 200 is above max = 180",
        ),
        (
            base.replace("max = 180", "max = nan"),
            "bad.toml:18:7: param 'theta': max must be a finite number, not NaN",
        ),
    ] {
        let file = dir.path().join("bad.toml");
        std::fs::write(&file, &broken).expect("written");
        let (courses, errors) = load(Some(&file));
        assert!(courses.is_empty());
        assert_eq!(errors.len(), 1);
        assert!(
            errors[0].ends_with(message),
            "{} ends with {message}",
            errors[0]
        );
        walk_in_the_tutor(&broken);
    }
}
