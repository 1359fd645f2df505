//! The instructor's dashboard, a second screen beside the tutor on the session layer's
//! host: the live board of the lab instead of the tutor, for a key the roster marks
//! `instructor = true`. Read-only: it draws the hub's [`Board`] and has no key that
//! changes anything (↑↓ select a student, Enter shows their recent attempts, Esc goes
//! back, q leaves, Ctrl-L redraws).
//!
//! [`Desk`] is the screen, given boards and the time by its adapter (the server's seat,
//! which wakes it when the hub says the lab changed, when a stuck mark runs out and when
//! the durations shown move on). One screen in one folder, as the tutor's are: its state
//! (here), its keys and what they do (`update`), and how it is drawn (`view`).

pub mod update;
pub mod view;

use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use ratatui::Frame;

use crate::lab::Board;
use crate::lesson::course::Course;
use crate::session::Screen;
use crate::session::caps::{Background, Caps};
use crate::session::keysyntax::Input;
use crate::text::Lang;
use crate::tui::assemble::glyphs;
use crate::tui::view::theme::{Theme, on_light};
use view::View;

/// The dashboard's selection over the last board it was given.
pub struct Desk {
    theme: Theme,
    light: bool,
    lang: String,
    courses: Arc<[Course]>,
    board: Board,
    /// The time the durations shown are counted to.
    now: Instant,
    /// The selected student's session (kept when rows come and go).
    chosen: Option<u64>,
    detail: bool,
    quit: bool,
    clear: bool,
}

impl Desk {
    /// A dashboard over `courses` drawn with what `caps` allow (colours, glyphs, a light
    /// background), titles in its language.
    pub fn new(courses: Arc<[Course]>, caps: &Caps) -> Self {
        Desk {
            theme: Theme {
                colors: caps.colors,
                glyphs: glyphs(caps),
                lang: Lang::of(&caps.lang),
            },
            light: caps.background == Background::Light,
            lang: caps.lang.clone(),
            courses,
            board: Board::default(),
            now: Instant::now(),
            chosen: None,
            detail: false,
            quit: false,
            clear: false,
        }
    }

    /// The lab's state is now `board`, as of `now`.
    pub fn show(&mut self, board: Board, now: Instant) {
        let index = self.selected();
        self.board = board;
        self.now = now;
        if !self.board.rows.iter().any(|r| Some(r.seat) == self.chosen) {
            // The student left: the row now at that place, or the last one, and the
            // list (not another student's attempts under the first one's title).
            self.detail = false;
            let i = index.min(self.board.rows.len().saturating_sub(1));
            self.chosen = self.board.rows.get(i).map(|r| r.seat);
        }
    }

    /// The durations shown are counted to `now`.
    pub fn at(&mut self, now: Instant) {
        self.now = now;
    }

    /// When the board changes with no event (a stuck mark ends).
    pub fn expires(&self) -> Option<Instant> {
        self.board.expires
    }

    /// The index of the selected row.
    fn selected(&self) -> usize {
        self.board
            .rows
            .iter()
            .position(|r| Some(r.seat) == self.chosen)
            .unwrap_or(0)
    }
}

/// The dashboard on a session's terminal: keys only (a paste is typed keys, as before
/// the tutor took pastes), nothing to save.
impl Screen for Desk {
    const PASTE: bool = false;

    fn input(&mut self, input: Input) -> Result<bool, String> {
        if let Input::Event(event) = input {
            self.event(event);
        }
        Ok(true)
    }

    fn draw(&self, f: &mut Frame) {
        let view = View {
            board: &self.board,
            courses: &self.courses,
            lang: &self.lang,
            theme: self.theme,
            selected: self.selected(),
            detail: self.detail,
            now: self.now,
        };
        let area = f.area();
        view.render(area, f.buffer_mut());
        if self.theme.colors && self.light {
            for p in area.positions() {
                if let Some(cell) = f.buffer_mut().cell_mut(p) {
                    cell.fg = on_light(cell.fg);
                }
            }
        }
    }

    fn clock(&self) -> Option<Duration> {
        None
    }

    fn ended(&self) -> bool {
        self.quit
    }

    fn take_redraw(&mut self) -> bool {
        std::mem::take(&mut self.clear)
    }

    /// The dashboard has no status line: an adapter's notice is not shown.
    fn notify(&mut self, _text: String, _warning: bool) {}

    fn lang(&self) -> Lang {
        self.theme.lang
    }

    fn save(&mut self) -> Option<PathBuf> {
        None
    }

    fn is_saved(&self) -> bool {
        true
    }
}
