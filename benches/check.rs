//! The checker (issue 3): judging a typed matrix answer, and a formula at 16 points.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use gimbal::check::{AnswerKind, Domain, JudgeOptions, VarSpec, judge};
use gimbal::expr::{Env, Value, parse};

fn checker(c: &mut Criterion) {
    let value = JudgeOptions {
        env: Env::new().with("theta", Value::Scalar(30f64.to_radians())),
        ..JudgeOptions::default()
    };
    let expected = parse("rot_z(theta)").unwrap();
    let typed = "[[0.866, -0.5, 0, 0], [0.5, 0.866, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]";
    c.bench_function("judge a typed 4x4 matrix answer", |b| {
        b.iter(|| judge(black_box(typed), &expected, &value))
    });
    let wrong = "[[0.866, 0.5, 0, 0], [-0.5, 0.866, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]";
    c.bench_function("judge a wrong 4x4 answer (with diagnoses)", |b| {
        b.iter(|| judge(black_box(wrong), &expected, &value))
    });
    let formula = JudgeOptions {
        kind: AnswerKind::Formula,
        vars: vec![VarSpec {
            name: "theta".into(),
            domain: Domain::Scalar { lo: -3.0, hi: 3.0 },
        }],
        points: 16,
        seed: 7,
        ..JudgeOptions::default()
    };
    let expected = parse("mat3(rot_z(theta))").unwrap();
    let typed = "[[cos(theta), -sin(theta), 0], [sin(theta), cos(theta), 0], [0, 0, 1]]";
    c.bench_function("judge a formula at 16 points", |b| {
        b.iter(|| judge(black_box(typed), &expected, &formula))
    });
}

criterion_group!(benches, checker);
criterion_main!(benches);
