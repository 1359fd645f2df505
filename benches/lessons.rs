//! Loading and checking the shipped lessons (issue 4).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use gimbal::lesson::load::{embedded, parse_all};
use gimbal::lesson::runner;
use gimbal::lesson::validate::check_all;
use gimbal::text::Lang;

fn lessons(c: &mut Criterion) {
    c.bench_function("load all shipped lessons", |b| {
        b.iter(|| parse_all(black_box(embedded())))
    });
    let (loaded, _) = parse_all(embedded());
    c.bench_function("check all shipped lessons", |b| {
        b.iter(|| check_all(black_box(&loaded), &[]))
    });
    c.bench_function("run all lesson tests", |b| {
        b.iter(|| {
            loaded
                .iter()
                .map(|l| runner::run(black_box(l), Lang::En).len())
                .sum::<usize>()
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = lessons
}
criterion_main!(benches);
