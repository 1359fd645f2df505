//! Speed of the expression language on what students type.
//!
//! `cargo bench --bench expr -- --warm-up-time 1 --measurement-time 3`
//! Targets: a typed 4x4 matrix answer parsed and evaluated in ≤ 20 µs; a formula
//! evaluated at 16 values of its variable in ≤ 200 µs.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use gimbal::expr::{Env, Value, eval, evaluate, parse};

const MATRIX_ANSWER: &str =
    "[[cos(30deg), -sin(30deg), 0, 0], [sin(30deg), cos(30deg), 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]";
const FORMULA: &str = "rot_z(theta) * rot_x(2*theta)";
const QUAT_FORMULA: &str =
    "slerp(quat_axis_angle([0, 0, 1], theta), quat_axis_angle([1, 1, 0], 2*theta), 0.25) * q";

fn env() -> Env {
    Env::new()
        .with("theta", Value::Scalar(0.3))
        .with("q", Value::Quat(glam::DQuat::from_rotation_y(0.7)))
}

fn matrix_answer(c: &mut Criterion) {
    let env = Env::new();
    assert!(matches!(evaluate(MATRIX_ANSWER, &env), Ok(Value::Mat4(_))));
    c.bench_function("matrix answer: parse + eval", |b| {
        b.iter(|| evaluate(black_box(MATRIX_ANSWER), &env))
    });
    c.bench_function("matrix answer: parse only", |b| {
        b.iter(|| parse(black_box(MATRIX_ANSWER)))
    });
}

fn formulas(c: &mut Criterion) {
    let env = env();
    assert!(matches!(evaluate(FORMULA, &env), Ok(Value::Mat4(_))));
    assert!(matches!(evaluate(QUAT_FORMULA, &env), Ok(Value::Quat(_))));
    c.bench_function("formula with a variable: parse + eval", |b| {
        b.iter(|| evaluate(black_box(FORMULA), &env))
    });
    c.bench_function("quaternion formula: parse + eval", |b| {
        b.iter(|| evaluate(black_box(QUAT_FORMULA), &env))
    });
    let ast = parse(FORMULA).unwrap();
    let thetas: Vec<f64> = (0..16)
        .map(|k| k as f64 * std::f64::consts::TAU / 16.0)
        .collect();
    c.bench_function("pre-parsed formula at 16 values of theta", |b| {
        let mut env = env.clone();
        b.iter(|| {
            for &t in &thetas {
                env.set("theta", Value::Scalar(t));
                black_box(eval(black_box(&ast), &env).unwrap());
            }
        })
    });
}

criterion_group!(benches, matrix_answer, formulas);
criterion_main!(benches);
