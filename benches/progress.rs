//! Reading and saving a progress file at the size cap (issue 13): how long the largest
//! file gimbal accepts takes to load (`gimbal list`, the tutor's start) and to save
//! (after every change in the tutor).

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use gimbal::progress::{MAX_PROGRESS_BYTES, Store, read};

/// Writes progress for `lessons` lessons of 6 exercises and 8 steps each to `path`,
/// every exercise tried, hinted and solved; returns the file's size.
fn write_progress(path: &Path, lessons: usize) -> u64 {
    let _ = std::fs::remove_file(path);
    let (mut store, _) = Store::open(path).expect("a new progress file");
    for l in 0..lessons {
        let lesson = format!("lesson-number-{l}");
        for s in 0..8 {
            store.mark_step_done(&lesson, &format!("step-{s}"), 1_767_225_600);
        }
        for e in 0..6 {
            let exercise = format!("exercise-{e}");
            store.record_attempt(&lesson, &exercise, false, 1_767_225_600);
            store.record_hint(&lesson, &exercise, 1_767_225_660);
            store.record_attempt(&lesson, &exercise, true, 1_767_225_720);
        }
        store.set_position(&lesson, 3, 1_767_225_780);
    }
    store.save().expect("saved");
    std::fs::metadata(path).expect("written").len()
}

fn progress(c: &mut Criterion) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("progress.toml");
    // The most lessons that still fit under the cap.
    let per_lesson = write_progress(&path, 10) / 10;
    let mut lessons = usize::try_from(MAX_PROGRESS_BYTES / per_lesson).expect("fits");
    while write_progress(&path, lessons) > MAX_PROGRESS_BYTES {
        lessons -= 1;
    }
    let size = std::fs::metadata(&path).expect("written").len();
    println!("progress file at the cap: {size} bytes, {lessons} lessons");

    c.bench_function("read a progress file at the cap (gimbal list)", |b| {
        b.iter(|| read(black_box(&path)).expect("readable"))
    });
    c.bench_function("open a progress file at the cap (the tutor)", |b| {
        b.iter(|| Store::open(black_box(&path)).expect("readable"))
    });
    let (mut store, _) = Store::open(&path).expect("readable");
    c.bench_function("save a progress file at the cap", |b| {
        b.iter(|| {
            store.record_attempt("lesson-number-0", "exercise-0", true, 1_767_225_900);
            store.save().expect("saved")
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = progress
}
criterion_main!(benches);
