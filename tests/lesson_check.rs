//! `gimbal check` on deliberately broken lessons: each gets exactly its diagnostic.
//! And the shipped lessons survive being cut short or corrupted: an error, never a panic.

use std::path::PathBuf;

use gimbal::lesson::load::{Source, embedded, from_paths, parse_all};
use gimbal::lesson::validate::check_all;
use proptest::prelude::*;

fn diagnostics(file: &str) -> Vec<String> {
    let path = PathBuf::from("tests/broken_lessons").join(file);
    let sources = from_paths(&[path]).expect("readable");
    let (loaded, mut problems) = parse_all(sources);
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
            "tests/broken_lessons/unknown_key.toml:8:1: unknown key `sumary` — did you mean `summary`? (expected one of format_version, id, title, order, summary, prerequisites, params, vars, defs, steps)",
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
            "wrong_verdict.toml",
            "tests/broken_lessons/wrong_verdict.toml:51:13: step 'first' exercise 'first-exercise': test `vector(1, 0, 0)`: expected incorrect, got correct (message: Correct.)",
        ),
    ];
    for (file, expected) in cases {
        assert_eq!(diagnostics(file), vec![expected.to_string()], "{file}");
    }
    let on_disk = std::fs::read_dir("tests/broken_lessons").unwrap().count();
    assert_eq!(
        on_disk,
        cases.len(),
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

fn mutated_sources() -> impl Strategy<Value = (usize, usize, u8, bool)> {
    (
        0..embedded().len(),
        any::<usize>(),
        any::<u8>(),
        any::<bool>(),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// Cut a shipped lesson short, or flip one byte: loading and checking give errors, never a panic.
    #[test]
    fn damaged_lessons_are_errors_not_panics((which, at, byte, cut) in mutated_sources()) {
        let original = &embedded()[which];
        let mut bytes = original.text.as_bytes().to_vec();
        let at = at % bytes.len().max(1);
        if cut {
            bytes.truncate(at);
        } else if let Some(b) = bytes.get_mut(at) {
            *b ^= byte.max(1);
        }
        let text = String::from_utf8_lossy(&bytes).into_owned();
        let (loaded, problems) = parse_all(vec![Source { path: original.path.clone(), text }]);
        let diagnostics = check_all(&loaded, &[]);
        for d in problems.iter().chain(&diagnostics) {
            prop_assert!(!d.message.is_empty());
            prop_assert!(d.to_string().starts_with(&original.path));
        }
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
        vec!["step 'first' claim 1: a claim is an equation `lhs == rhs` or an inequality (`<`, `<=`, `>`, `>=`)".to_string()]
    );
    let wrong = check("cos(t) > 1");
    assert_eq!(wrong.len(), 1);
    assert!(
        wrong[0].starts_with("step 'first' claim 1: claim does not hold at "),
        "{}",
        wrong[0]
    );
}
