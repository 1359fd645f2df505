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
