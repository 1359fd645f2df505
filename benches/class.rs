//! `gimbal class` over a whole year (issue 15): 500 students × the 18 shipped lessons,
//! every exercise tried about three times (a wrong answer with a diagnosis, a hint, a
//! right one), read from 500 progress files and reported — the path `gimbal class DIR`
//! takes. Goal: under 1 s.

use std::hint::black_box;
use std::path::{Path, PathBuf};

use criterion::{Criterion, criterion_group, criterion_main};
use gimbal::check::Status;
use gimbal::class::report;
use gimbal::lesson::course::{Course, load};
use gimbal::progress::{Attempt, LessonOutline, Store, read, read_many};

const STUDENTS: usize = 500;

/// Writes one student's progress over every lesson of `courses` to `path`.
fn write_student(path: &Path, student: usize, courses: &[Course]) {
    let (mut store, _) = Store::open(path).expect("a new progress file");
    store.set_student(&format!("student-{student:03}"));
    let mut at = 1_767_225_600 + student as i64;
    for c in courses {
        let l = &c.lesson;
        for s in &l.steps {
            at += 40;
            store.mark_step_done(&l.id, &s.id, at);
            let Some(ex) = &s.exercise else { continue };
            for (typed, verdict, diagnosis) in [
                ("[[1, 0], [0, 1]]", Status::Incorrect, Some("transpose")),
                ("[1, 2, 3]", Status::Incorrect, None),
                ("[[0, 1], [1, 0]]", Status::Correct, None),
            ] {
                at += 30;
                if verdict == Status::Correct {
                    store.record_hint(&l.id, &ex.id, at - 10);
                }
                let attempt = Attempt {
                    at,
                    typed: typed.into(),
                    verdict,
                    diagnosis: diagnosis.map(str::to_string),
                    rule: None,
                    rule_name: None,
                    hints: 0,
                    variant: 0,
                };
                store.record_logged(&l.id, &ex.id, verdict == Status::Correct, attempt);
            }
        }
    }
    store.save().expect("saved");
}

fn class(c: &mut Criterion) {
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let dir = tempfile::tempdir().expect("a temporary directory");
    let paths: Vec<PathBuf> = (0..STUDENTS)
        .map(|i| {
            let p = dir.path().join(format!("student-{i:03}.toml"));
            write_student(&p, i, &courses);
            p
        })
        .collect();
    let bytes: u64 = paths
        .iter()
        .map(|p| std::fs::metadata(p).expect("written").len())
        .sum();
    println!(
        "{STUDENTS} progress files, {} lessons, {bytes} bytes in all",
        courses.len()
    );
    let outlines: Vec<_> = courses
        .iter()
        .map(|c| LessonOutline::of(&c.lesson, "en"))
        .collect();
    let files: Vec<(String, Result<_, String>)> = paths
        .iter()
        .map(|p| (p.display().to_string(), read(p).map_err(|e| e.to_string())))
        .collect();
    c.bench_function(
        "class report, 500 students x 18 lessons (files already read)",
        |b| b.iter(|| report(black_box(&files), &outlines, None)),
    );
    c.bench_function(
        "class: read 500 files and report (gimbal class DIR, on every core)",
        |b| {
            b.iter(|| {
                let files: Vec<(String, Result<_, String>)> = paths
                    .iter()
                    .map(|p| p.display().to_string())
                    .zip(read_many(&paths))
                    .collect();
                report(black_box(&files), &outlines, None)
            })
        },
    );
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = class
}
criterion_main!(benches);
