//! The tutor's backend (`GapFilling` over `ShortCodes`) writes fewer bytes and the same
//! screen: every draw, fed to a terminal emulator (vt100), leaves the screen exactly as
//! plain `CrosstermBackend` leaves it — the same characters, and the same colours and
//! attributes wherever they show (a blank's colour, bold, dim and italic do not).

use crate::common;

use std::cell::RefCell;
use std::io::Write;
use std::rc::Rc;

use gimbal::lesson::course::load;
use gimbal::progress::Store;
use gimbal::session::backend::gap_fill::GapFilling;
use gimbal::session::backend::short_codes::ShortCodes;
use gimbal::tui::action::Action;
use gimbal::tui::app::App;
use gimbal::tui::driver::apply;
use gimbal::tui::update::update;
use gimbal::tui::view::draw;
use proptest::prelude::*;
use proptest::sample::select;
use ratatui::backend::{Backend, CrosstermBackend};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::{Terminal, TerminalOptions, Viewport};
use unicode_width::UnicodeWidthStr;

/// A writer whose bytes the test reads.
#[derive(Clone, Default)]
struct Sink(Rc<RefCell<Vec<u8>>>);

impl Write for Sink {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.0.borrow_mut().extend_from_slice(buf);
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// A terminal of `w`x`h` over `backend`, and the emulator its bytes go to.
struct Emulated<B: Backend> {
    terminal: Terminal<B>,
    sink: Sink,
    screen: vt100::Parser,
    bytes: usize,
    last: Vec<u8>,
}

impl<B: Backend> Emulated<B> {
    fn new(make: impl FnOnce(Sink) -> B, w: u16, h: u16) -> Self {
        let sink = Sink::default();
        let options = TerminalOptions {
            viewport: Viewport::Fixed(Rect::new(0, 0, w, h)),
        };
        let terminal = Terminal::with_options(make(sink.clone()), options).expect("in memory");
        Emulated {
            terminal,
            sink,
            screen: vt100::Parser::new(nonzero(h), nonzero(w), 0),
            bytes: 0,
            last: Vec::new(),
        }
    }

    /// Draws, and returns the buffer ratatui meant to show.
    fn draw(&mut self, paint: impl FnOnce(&mut ratatui::Frame)) -> Buffer {
        let meant = self.terminal.draw(paint).expect("in memory").buffer.clone();
        let bytes = std::mem::take(&mut *self.sink.0.borrow_mut());
        self.bytes += bytes.len();
        self.screen.process(&bytes);
        self.last = bytes;
        meant
    }
}

fn nonzero(n: u16) -> std::num::NonZeroU16 {
    std::num::NonZeroU16::new(n).expect("a terminal of at least 1x1")
}

/// What a cell looks like: a blank shows only its background and underline (and, when
/// reversed, its colour).
fn look(contents: &str, fg: vt100::Color, bg: vt100::Color, attrs: [bool; 5]) -> String {
    let [bold, dim, italic, underline, inverse] = attrs;
    if contents.trim().is_empty() && !inverse {
        format!("blank bg {bg:?} u {underline}")
    } else {
        format!(
            "{contents:?} fg {fg:?} bg {bg:?} b {bold} d {dim} i {italic} u {underline} r {inverse}"
        )
    }
}

fn on_screen(cell: &vt100::Cell) -> String {
    let attrs = [
        cell.bold(),
        cell.dim(),
        cell.italic(),
        cell.underline(),
        cell.inverse(),
    ];
    look(cell.contents(), cell.fgcolor(), cell.bgcolor(), attrs)
}

/// The colours the tests draw with, as the emulator names them.
fn color(c: Color) -> vt100::Color {
    match c {
        Color::Red => vt100::Color::Idx(1),
        Color::Blue => vt100::Color::Idx(4),
        Color::Cyan => vt100::Color::Idx(6),
        Color::Indexed(n) => vt100::Color::Idx(n),
        Color::Rgb(r, g, b) => vt100::Color::Rgb(r, g, b),
        _ => vt100::Color::Default,
    }
}

fn meant(cell: &ratatui::buffer::Cell) -> String {
    let m = cell.modifier;
    let attrs = [
        Modifier::BOLD,
        Modifier::DIM,
        Modifier::ITALIC,
        Modifier::UNDERLINED,
        Modifier::REVERSED,
    ]
    .map(|a| m.contains(a));
    look(cell.symbol(), color(cell.fg), color(cell.bg), attrs)
}

/// Every cell of `filled` looks as in `plain`, or (where plain `CrosstermBackend` leaves
/// the remains of an overwritten wide character) as ratatui meant it in `buffer`.
fn same_screen(
    plain: &vt100::Screen,
    filled: &vt100::Screen,
    buffer: &Buffer,
) -> Result<(), String> {
    let (h, w) = filled.size();
    for y in 0..h.get() {
        for x in 0..w.get() {
            let cell = filled.cell(y, x).expect("on the screen");
            if cell.is_wide_continuation() {
                continue;
            }
            let (got, plain) = (
                on_screen(cell),
                on_screen(plain.cell(y, x).expect("on the screen")),
            );
            let meant = meant(&buffer[(x, y)]);
            if got != plain && got != meant {
                return Err(format!(
                    "at ({x}, {y}): {got}; plain shows {plain}; meant {meant}"
                ));
            }
        }
    }
    Ok(())
}

type Plain = Emulated<CrosstermBackend<Sink>>;
type Filled = Emulated<GapFilling<ShortCodes<Sink>>>;

/// The tutor's backend on a terminal `w` wide, as the session builds it.
fn tutor_backend(sink: Sink, w: u16) -> GapFilling<ShortCodes<Sink>> {
    let mut codes = ShortCodes::new(sink);
    codes.set_columns(w);
    GapFilling::new(codes)
}

fn pair(w: u16, h: u16) -> (Plain, Filled) {
    (
        Emulated::new(CrosstermBackend::new, w, h),
        Emulated::new(|sink| tutor_backend(sink, w), w, h),
    )
}

/// One token of a generated row: a symbol (narrow, Braille, blank or wide) and a style.
fn token() -> impl Strategy<Value = (&'static str, Style)> {
    let symbol = select(vec![" ", " ", " ", "a", "0", ".", "⣿", "⠁", "界", "θ"]);
    let fg = select(vec![
        Color::Reset,
        Color::Red,
        Color::Cyan,
        Color::Indexed(3),
    ]);
    let bg = select(vec![Color::Reset, Color::Reset, Color::Blue]);
    let modifier = select(vec![
        Modifier::empty(),
        Modifier::empty(),
        Modifier::BOLD,
        Modifier::DIM,
        Modifier::ITALIC,
        Modifier::UNDERLINED,
        Modifier::REVERSED,
        Modifier::BOLD | Modifier::UNDERLINED,
    ]);
    (symbol, fg, bg, modifier)
        .prop_map(|(s, fg, bg, m)| (s, Style::new().fg(fg).bg(bg).add_modifier(m)))
}

const W: u16 = 14;
const H: u16 = 5;

/// A screen's content: rows of tokens, each written where the previous one ended.
type Frame = Vec<Vec<(&'static str, Style)>>;

fn frame() -> impl Strategy<Value = Frame> {
    proptest::collection::vec(
        proptest::collection::vec(token(), 0..W as usize),
        H as usize,
    )
}

// A test paints arbitrary frames cell by cell; no text is clipped here.
#[allow(clippy::disallowed_methods)]
fn paint(frame: &Frame, buf: &mut Buffer) {
    for (y, row) in frame.iter().enumerate() {
        let mut x = 0u16;
        for &(symbol, style) in row {
            let width = symbol.width() as u16;
            if x + width > W {
                break;
            }
            buf.set_stringn(x, y as u16, symbol, usize::from(W - x), style);
            x += width;
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: None, ..ProptestConfig::default() })]

    /// Any sequence of screens, drawn one after the other: the emulated screens agree
    /// after every draw.
    #[test]
    fn any_sequence_of_frames_leaves_the_same_screen(frames in proptest::collection::vec(frame(), 1..6)) {
        let (mut plain, mut filled) = pair(W, H);
        for f in &frames {
            plain.draw(|fr| paint(f, fr.buffer_mut()));
            let meant = filled.draw(|fr| paint(f, fr.buffer_mut()));
            same_screen(plain.screen.screen(), filled.screen.screen(), &meant).map_err(|e| {
                TestCaseError::fail(format!(
                    "{e}\nplain:  {:?}\nfilled: {:?}",
                    String::from_utf8_lossy(&plain.last),
                    String::from_utf8_lossy(&filled.last)
                ))
            })?;
        }
    }
}

/// The explorer playing for two seconds, and then the lesson map and a lesson step: the
/// same screen after every frame, in fewer bytes; in Unicode with colours at two sizes,
/// and in ASCII without colours (`--ascii`, `NO_COLOR`).
#[test]
fn the_tutor_draws_the_same_screens_in_fewer_bytes() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/explorer.toml");
    let ascii_no_colour = gimbal::tui::app::Config {
        glyphs: gimbal::tui::formula::Glyphs::Ascii,
        wireframe: gimbal::tui::wireframe::Mode::Ascii,
        colors: false,
        ..common::config()
    };
    let runs = [
        ((80, 24), common::config()),
        ((120, 40), common::config()),
        ((80, 24), ascii_no_colour),
    ];
    for (i, ((w, h), config)) in runs.into_iter().enumerate() {
        let (store, _) = Store::open(dir.path().join(format!("p{i}.toml"))).expect("opens");
        let mut app = App::new(load(Some(&path)).0, Vec::new(), store, None, config);
        let (mut plain, mut filled) = pair(w, h);
        let mut actions = vec![Action::Open, Action::Play];
        actions.extend(std::iter::repeat_n(Action::Tick, 60));
        actions.extend([Action::Back, Action::FreeExplorer]);
        for action in actions {
            let fx = update(&mut app, action);
            apply(&mut app, &fx);
            plain.draw(|f| draw(&app, f));
            let meant = filled.draw(|f| draw(&app, f));
            same_screen(plain.screen.screen(), filled.screen.screen(), &meant).unwrap();
        }
        assert!(
            filled.bytes * 10 < plain.bytes * 9,
            "{w}x{h}: {} bytes with gaps filled, {} plain",
            filled.bytes,
            plain.bytes
        );
    }
}

/// A θ keystroke on the reference lesson's first step (the plane turning, with its ghost,
/// the axes, the pivot and the rotation axis) writes a small part of a full repaint of the
/// same screen (issues 6 and 26): the mean of twelve 15° turns against the first screen
/// drawn on a cleared terminal, both through the tutor's backend. Byte counts are
/// deterministic, so the ratio is held here; `cargo bench --bench tui -- zzz` prints it with
/// the largest keystroke and the plain backend's (see BENCHMARKS.md). At 200x60 the goal
/// of 25 % is not met with the wireframe filling its panel: the symbols that change are
/// 24.4 % of the repaint's symbols before any escape sequence (BENCHMARKS.md); the bound
/// there (31.1 % today) keeps it from growing further.
#[test]
fn a_parameter_keystroke_writes_a_fraction_of_a_repaint() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    for (i, ((w, h), most)) in [((80, 24), 0.25), ((200, 60), 0.315)]
        .into_iter()
        .enumerate()
    {
        let (store, _) = Store::open(dir.path().join(format!("p{i}.toml"))).expect("opens");
        let mut app = App::new(common::courses(), Vec::new(), store, None, common::config());
        let fx = update(&mut app, Action::Open);
        apply(&mut app, &fx);
        let mut t = Emulated::new(|sink| tutor_backend(sink, w), w, h);
        t.draw(|f| draw(&app, f));
        let repaint = t.last.len();
        let turns = 12;
        let mut sent = 0;
        for _ in 0..turns {
            let turn = Action::Turn {
                dir: 1,
                fine: false,
            };
            let fx = update(&mut app, turn);
            apply(&mut app, &fx);
            t.draw(|f| draw(&app, f));
            sent += t.last.len();
        }
        let ratio = sent as f64 / f64::from(turns) / repaint as f64;
        assert!(
            ratio <= most,
            "{w}x{h}: a keystroke writes {:.1} % of a repaint ({} of {repaint} B), over {:.0} %",
            100.0 * ratio,
            sent / turns as usize,
            100.0 * most
        );
    }
}
