//! The curriculum: every topic of the lecture has its lesson, in order, and the bold
//! derivations are walked in enough steps, with enough exercises, including a formula.

use gimbal::lesson::load::{embedded, parse_all};
use gimbal::lesson::schema::Kind;

/// (order, id) of every lesson the curriculum promises.
const TOPICS: &[(u32, &str)] = &[
    (1, "homogeneous"),
    (2, "translation"),
    (3, "scale"),
    (4, "shear"),
    (5, "axis-rotations"),
    (6, "euler"),
    (7, "pivot"),
    (8, "arbitrary-axis"),
    (9, "rodrigues"),
    (10, "quaternions"),
    (11, "quaternion-rotations"),
    (12, "quaternion-matrix"),
    (13, "quaternion-axis-angle"),
    (14, "quaternion-operations"),
    (15, "lerp"),
    (16, "slerp"),
    (17, "squad"),
    (18, "mixed"),
];

/// The derivations the curriculum marks in bold.
const BOLD: &[&str] = &["shear", "rodrigues", "quaternion-matrix", "squad"];

#[test]
fn every_topic_has_its_lesson_in_order() {
    let (loaded, errors) = parse_all(embedded());
    assert_eq!(errors, vec![]);
    let shipped: Vec<(u32, &str)> = loaded
        .iter()
        .map(|l| (l.lesson.order, l.lesson.id.as_str()))
        .collect();
    assert_eq!(shipped, TOPICS.to_vec());
}

#[test]
fn every_lesson_meets_the_curriculum_bar() {
    let (loaded, _) = parse_all(embedded());
    for l in &loaded {
        let lesson = &l.lesson;
        let exercises: Vec<_> = lesson
            .steps
            .iter()
            .filter_map(|s| s.exercise.as_ref())
            .collect();
        let id = lesson.id.as_str();
        assert!(exercises.len() >= 3, "{id}: {} exercises", exercises.len());
        assert!(
            lesson.steps.iter().all(|s| !s.claims.is_empty()),
            "{id}: a step without a claim"
        );
        let kinds: std::collections::BTreeSet<_> = exercises.iter().map(|e| e.kind as u8).collect();
        assert!(kinds.len() >= 2, "{id}: exercises of one kind only");
        for e in &exercises {
            assert!(e.hints.len() >= 2, "{id}/{}: {} hints", e.id, e.hints.len());
            assert!(
                e.tests
                    .iter()
                    .any(|t| t.expect == gimbal::lesson::schema::Expect::Invalid),
                "{id}/{}: no invalid test",
                e.id
            );
        }
        assert!(
            exercises.iter().any(|e| !e.feedback.is_empty()),
            "{id}: no feedback rules"
        );
        if BOLD.contains(&id) {
            assert!(
                lesson.steps.len() >= 6,
                "{id}: {} steps",
                lesson.steps.len()
            );
            assert!(exercises.len() >= 4, "{id}: {} exercises", exercises.len());
            assert!(
                exercises.iter().any(|e| e.kind == Kind::Formula),
                "{id}: no formula exercise"
            );
        }
    }
}

/// Two values are shown as two values: a shown 3-vector written `[a, b, 0]` is two
/// numbers padded with a `0.000` that means nothing (issue 27), and reads as a third
/// component of something. A 3-vector whose last entry is 0 is written as a vector
/// (`vec3(…)`, a product, a name), never as a literal list ending in `0`.
#[test]
fn no_shown_value_pads_two_numbers_with_a_zero() {
    let (loaded, errors) = parse_all(embedded());
    assert_eq!(errors, vec![]);
    let mut padded = Vec::new();
    for l in &loaded {
        for step in &l.lesson.steps {
            for show in &step.show {
                let text = show.expr.text.replace(' ', "");
                let top_level_commas = text
                    .strip_prefix('[')
                    .and_then(|t| t.strip_suffix(']'))
                    .map(|inner| {
                        let mut depth = 0i32;
                        inner
                            .chars()
                            .filter(|&c| {
                                match c {
                                    '(' | '[' => depth += 1,
                                    ')' | ']' => depth -= 1,
                                    _ => {}
                                }
                                c == ',' && depth == 0
                            })
                            .count()
                    });
                if top_level_commas == Some(2) && text.ends_with(",0]") {
                    padded.push(format!("{}/{}: {}", l.lesson.id, step.id, show.expr.text));
                }
            }
        }
    }
    assert!(padded.is_empty(), "{padded:#?}");
}
