//! Benchmarks of the interpolation explorer (issue 7): one animation frame (a tick and the
//! draw through the real crossterm backend) and the explorer's screen rendered into a
//! buffer, at 80x24, 120x40 and 200x60; and, printed before them, the bytes an animation
//! frame writes through `CrosstermBackend` into a `Vec<u8>` against a full repaint.
//!
//! Run: `cargo bench --bench explorer`.

use std::hint::black_box;

#[path = "support/bytes.rs"]
mod bytes;
#[path = "../tests/it/common/mod.rs"]
mod common;

use bytes::{Measured, byte_terminal, draw_bytes, plain_byte_terminal};
use common::{config, numbered};
use criterion::{Criterion, criterion_group, criterion_main};
use gimbal::lesson::course::load;
use gimbal::progress::Store;
use gimbal::tui::action::Action;
use gimbal::tui::app::App;
use gimbal::tui::driver::apply;
use gimbal::tui::update::update;
use gimbal::tui::view::render;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;

const SIZES: [(u16, u16); 3] = [(80, 24), (120, 40), (200, 60)];
/// Frames averaged for the bytes: two seconds at 30 fps, s from 0 to 1.
const FRAMES: usize = 60;

/// Where the explorer is: the fixture lesson's four-key step, or the free explorer.
#[derive(Clone, Copy)]
enum Place {
    Step,
    Free,
}

impl Place {
    fn name(self) -> &'static str {
        match self {
            Place::Step => "step",
            Place::Free => "free",
        }
    }
}

/// The app with the explorer on screen, paused at s = 0.
fn explorer_app(dir: &std::path::Path, place: Place) -> App {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/explorer.toml");
    let (store, _) = Store::open(dir.join("progress.toml")).expect("progress opens");
    let mut app = App::new(load(Some(&path)).0, Vec::new(), store, None, config());
    let open = match place {
        Place::Step => Action::Open,
        Place::Free => Action::FreeExplorer,
    };
    let fx = update(&mut app, open);
    apply(&mut app, &fx);
    app
}

/// Play (again, from the start, once the end is reached).
fn keep_playing(app: &mut App) {
    if !app.playing() {
        let fx = update(app, Action::Play);
        apply(app, &fx);
    }
}

/// Prints bytes per animation frame against full repaints, per place and size, as the
/// tutor draws (`GapFilling`) and through plain `CrosstermBackend`.
fn bytes_per_frame() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    println!(
        "bytes written per animation frame (tick + draw through the tutor's backend into a Vec<u8>, {FRAMES} frames at 30 fps, 0.5 keys/s):"
    );
    let ticks = vec![Action::Tick; FRAMES];
    for place in [Place::Step, Place::Free] {
        for size in SIZES {
            let (w, h) = size;
            // Each app on its own progress file: the first one's saves must not move the second.
            let fresh = || explorer_app(&numbered(dir.path()), place);
            let start = [Action::Play];
            let tutor = Measured::run(byte_terminal, size, fresh, &start, &ticks);
            let plain = Measured::run(plain_byte_terminal, size, fresh, &start, &ticks);
            println!("  {} at {w}x{h}: {}", place.name(), tutor.describe("frame"));
            println!("    plain CrosstermBackend: {}", plain.describe("frame"));
        }
    }
}

fn frames(c: &mut Criterion) {
    bytes_per_frame();
    let dir = tempfile::tempdir().expect("a temporary directory");
    for place in [Place::Step, Place::Free] {
        for (w, h) in SIZES {
            let mut app = explorer_app(dir.path(), place);
            let mut t = byte_terminal(w, h);
            c.bench_function(
                &format!("explorer_tick_and_draw/{}/{w}x{h}", place.name()),
                |b| {
                    b.iter(|| {
                        keep_playing(&mut app);
                        let fx = update(&mut app, Action::Tick);
                        apply(&mut app, &fx);
                        black_box(draw_bytes(&mut t, &app));
                    })
                },
            );
            let area = Rect::new(0, 0, w, h);
            let mut buf = Buffer::empty(area);
            c.bench_function(&format!("explorer_frame/{}/{w}x{h}", place.name()), |b| {
                b.iter(|| {
                    buf.reset();
                    black_box(render(&app, area, &mut buf));
                })
            });
        }
    }
}

/// Changing a key resamples every method (paths, speed and |q| curves).
fn resample(c: &mut Criterion) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut app = explorer_app(dir.path(), Place::Free);
    let fx = update(&mut app, Action::Focus(true));
    apply(&mut app, &fx);
    let mut sign = 1;
    c.bench_function("explorer_turn_a_key/free", |b| {
        b.iter(|| {
            sign = -sign;
            let fx = update(
                &mut app,
                Action::Turn {
                    dir: sign,
                    fine: false,
                },
            );
            apply(&mut app, &fx);
            black_box(app.playing());
        })
    });
}

criterion_group!(benches, frames, resample);
criterion_main!(benches);
