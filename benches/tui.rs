//! Benchmarks of the terminal tutor (issue 6): a full frame of the lesson view (values
//! and wireframe) at 80x24 and 200x60, start-up to the first frame, a parameter
//! keystroke with its redraw; and, printed before them, the bytes a parameter keystroke
//! writes through the real crossterm backend compared with a full repaint, and the
//! process's peak memory.
//!
//! Run: `cargo bench --bench tui`.

use std::hint::black_box;

#[path = "support/bytes.rs"]
mod bytes;
#[path = "../tests/it/common/mod.rs"]
mod common;

use bytes::{Measured, byte_terminal, draw_bytes, plain_byte_terminal};
use common::{config, numbered};
use criterion::{Criterion, criterion_group, criterion_main};
use gimbal::lesson::course::{Course, load};
use gimbal::progress::Store;
use gimbal::tui::action::Action;
use gimbal::tui::app::App;
use gimbal::tui::driver::apply;
use gimbal::tui::update::update;
use gimbal::tui::view::render;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;

const SIZES: [(u16, u16); 2] = [(80, 24), (200, 60)];

fn reference() -> Vec<Course> {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/rotation-z.toml");
    load(Some(&path)).0
}

/// The app open at `step` of the reference lesson (0: the plane with ghost, pivot and
/// rotation axis and two vectors; 1: the matrix Rz(θ) with an exercise).
fn lesson_app(dir: &std::path::Path, step: i32) -> App {
    let (store, _) = Store::open(dir.join("progress.toml")).expect("progress opens");
    let mut app = App::new(reference(), Vec::new(), store, None, config());
    for a in [Action::Open]
        .into_iter()
        .chain((0..step).map(|_| Action::Step(1)))
    {
        let fx = update(&mut app, a);
        apply(&mut app, &fx);
    }
    app
}

fn peak_rss_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Prints bytes per parameter keystroke against a full repaint, per step and size, as
/// the tutor draws (`GapFilling`) and through plain `CrosstermBackend`.
fn bytes_per_keystroke() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    println!(
        "bytes written per θ keystroke (+15°, twelve, through the tutor's backend into a Vec<u8>):"
    );
    let turn = Action::Turn {
        dir: 1,
        fine: false,
    };
    let keys = vec![turn; 12];
    for step in [0, 1] {
        for size in SIZES {
            let (w, h) = size;
            // Each app on its own progress file: the first one's saves must not move the second.
            let fresh = || lesson_app(&numbered(dir.path()), step);
            let tutor = Measured::run(byte_terminal, size, fresh, &[], &keys);
            let plain = Measured::run(plain_byte_terminal, size, fresh, &[], &keys);
            println!(
                "  step {} at {w}x{h}: {}",
                step + 1,
                tutor.describe("keystroke")
            );
            println!(
                "    plain CrosstermBackend: {}",
                plain.describe("keystroke")
            );
        }
    }
    if let Some(kib) = peak_rss_kib() {
        println!("peak RSS of this benchmark process so far: {kib} KiB");
    }
}

fn frames(c: &mut Criterion) {
    bytes_per_keystroke();
    let dir = tempfile::tempdir().expect("a temporary directory");
    for step in [0, 1] {
        let app = lesson_app(dir.path(), step);
        for (w, h) in SIZES {
            let area = Rect::new(0, 0, w, h);
            let mut buf = Buffer::empty(area);
            c.bench_function(&format!("frame/step{}/{w}x{h}", step + 1), |b| {
                b.iter(|| {
                    buf.reset();
                    black_box(render(&app, area, &mut buf));
                })
            });
        }
    }
}

fn keystroke(c: &mut Criterion) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    for (w, h) in SIZES {
        let mut app = lesson_app(dir.path(), 0);
        let mut t = byte_terminal(w, h);
        let mut dir_sign = 1;
        c.bench_function(&format!("keystroke_and_draw/step1/{w}x{h}"), |b| {
            b.iter(|| {
                // Back and forth inside the range, so every key changes the picture.
                dir_sign = -dir_sign;
                let fx = update(
                    &mut app,
                    Action::Turn {
                        dir: dir_sign,
                        fine: false,
                    },
                );
                apply(&mut app, &fx);
                black_box(draw_bytes(&mut t, &app));
            })
        });
    }
}

/// Moving between steps 4 and 5 of the shipped quaternion lesson (step 4 turns four
/// parameters): entering a step evaluates its values over the parameters' ranges to size
/// the layout (`tui::reach`), saves the position, and draws.
fn step_change(c: &mut Criterion) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (store, _) = Store::open(dir.path().join("progress.toml")).expect("progress opens");
    let courses: Vec<Course> = load(None)
        .0
        .into_iter()
        .filter(|c| c.lesson.id == "quaternions")
        .collect();
    let mut app = App::new(courses, Vec::new(), store, None, config());
    for a in [
        Action::Open,
        Action::Step(1),
        Action::Step(1),
        Action::Step(1),
    ] {
        let fx = update(&mut app, a);
        apply(&mut app, &fx);
    }
    let mut t = byte_terminal(80, 24);
    let mut by = -1;
    c.bench_function("step_change_and_draw/quaternions/80x24", |b| {
        b.iter(|| {
            by = -by;
            let fx = update(&mut app, Action::Step(by));
            apply(&mut app, &fx);
            black_box(draw_bytes(&mut t, &app));
        })
    });
}

fn startup(c: &mut Criterion) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("progress.toml");
    c.bench_function("startup_to_first_frame/80x24", |b| {
        b.iter(|| {
            let (courses, _) = load(None);
            let (store, warning) = Store::open(&path).expect("progress opens");
            let app = App::new(courses, Vec::new(), store, warning, config());
            let mut t = byte_terminal(80, 24);
            black_box(draw_bytes(&mut t, &app));
        })
    });
}

criterion_group!(benches, frames, keystroke, step_change, startup);
criterion_main!(benches);
