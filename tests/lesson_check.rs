//! `gimbal check` on deliberately broken lessons: each gets exactly its diagnostic.
//! And the shipped lessons survive being cut short or corrupted: an error, never a panic,
//! in `check` and in the tutor that opens whatever loaded.

mod common;

use std::path::PathBuf;

use gimbal::lesson::load::{Source, embedded, from_paths, parse_all};
use gimbal::lesson::validate::check_all;
use gimbal::tui::course::load;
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
                "tests/broken_lessons/forbidden_in_solution.toml:27:11: step 'first' exercise 'build-rz' forbid: 'rotz_by_hand' is not a function of the expression language",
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
