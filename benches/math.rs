//! Hot paths of the core math library beside glam's own operation where glam has one.
//!
//! Run: `cargo bench --bench math -- --warm-up-time 1 --measurement-time 3`.
//! Every input goes through `black_box` so nothing is folded at compile time.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use glam::{DMat3, DQuat, DVec3};

use gimbal::math::axis::rodrigues;
use gimbal::math::interp::{slerp, squad, squad_tangent};
use gimbal::math::quat::{from_axis_angle, mul, to_mat3};

fn key(axis: DVec3, theta: f64) -> DQuat {
    from_axis_angle(axis, theta).expect("non-zero axis")
}

fn bench_slerp(c: &mut Criterion) {
    // 105° apart as rotations: the full SLERP path, not the near-parallel fallback.
    let q1 = key(DVec3::new(1.0, 2.0, 3.0), 0.4);
    let q2 = key(DVec3::new(-2.0, 0.5, 1.0), 1.9);
    assert!(q1.dot(q2) > 0.0, "glam and gimbal take the same arc");
    let mut g = c.benchmark_group("slerp");
    g.bench_function("gimbal", |b| {
        b.iter(|| slerp(black_box(q1), black_box(q2), black_box(0.37)))
    });
    g.bench_function("glam", |b| {
        b.iter(|| black_box(q1).slerp(black_box(q2), black_box(0.37)))
    });
    g.finish();
}

fn bench_squad(c: &mut Criterion) {
    // glam has no SQUAD; its reference is the same three SLERPs done by glam.
    let keys = [
        key(DVec3::X, 0.0),
        key(DVec3::new(1.0, 1.0, 0.0), 0.8),
        key(DVec3::new(0.0, 1.0, 1.0), 1.5),
        key(DVec3::new(1.0, 0.0, 1.0), 2.1),
    ];
    let a1 = squad_tangent(keys[0], keys[1], keys[2]).expect("unit keys");
    let a2 = squad_tangent(keys[1], keys[2], keys[3]).expect("unit keys");
    let (q1, q2) = (keys[1], keys[2]);
    let mut g = c.benchmark_group("squad");
    g.bench_function("gimbal", |b| {
        b.iter(|| {
            squad(
                black_box(q1),
                black_box(q2),
                black_box(a1),
                black_box(a2),
                black_box(0.37),
            )
        })
    });
    g.bench_function("glam_three_slerps", |b| {
        b.iter(|| {
            let t = black_box(0.37);
            let outer = black_box(q1).slerp(black_box(q2), t);
            let inner = black_box(a1).slerp(black_box(a2), t);
            outer.slerp(inner, 2.0 * t * (1.0 - t))
        })
    });
    g.bench_function("gimbal_tangent", |b| {
        b.iter(|| squad_tangent(black_box(keys[0]), black_box(q1), black_box(q2)))
    });
    g.finish();
}

fn bench_rodrigues(c: &mut Criterion) {
    // A unit axis for both; gimbal still normalises it (that work is part of its cost).
    let axis = DVec3::new(1.0, -2.0, 0.5).normalize();
    let mut g = c.benchmark_group("rodrigues");
    g.bench_function("gimbal", |b| {
        b.iter(|| rodrigues(black_box(axis), black_box(0.9)))
    });
    g.bench_function("glam_from_axis_angle", |b| {
        b.iter(|| DMat3::from_axis_angle(black_box(axis), black_box(0.9)))
    });
    // The same job as gimbal's: glam given the normalisation as well.
    g.bench_function("glam_normalize_then_from_axis_angle", |b| {
        b.iter(|| DMat3::from_axis_angle(black_box(axis).normalize(), black_box(0.9)))
    });
    g.finish();
}

fn bench_quat_to_matrix(c: &mut Criterion) {
    let q = key(DVec3::new(0.3, -1.0, 2.0), 1.2);
    let mut g = c.benchmark_group("quat_to_mat3");
    g.bench_function("gimbal", |b| b.iter(|| to_mat3(black_box(q))));
    g.bench_function("glam_from_quat", |b| {
        b.iter(|| DMat3::from_quat(black_box(q)))
    });
    g.finish();
}

fn bench_hamilton(c: &mut Criterion) {
    let q = key(DVec3::new(0.3, -1.0, 2.0), 1.2);
    let r = key(DVec3::new(-1.0, 0.2, 0.7), 2.6);
    let mut g = c.benchmark_group("hamilton_product");
    g.bench_function("gimbal", |b| b.iter(|| mul(black_box(q), black_box(r))));
    g.bench_function("glam", |b| b.iter(|| black_box(q) * black_box(r)));
    g.finish();
}

criterion_group!(
    benches,
    bench_slerp,
    bench_squad,
    bench_rodrigues,
    bench_quat_to_matrix,
    bench_hamilton
);
criterion_main!(benches);
