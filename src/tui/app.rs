//! The tutor's whole state. `update` changes it, the views only read it. The state of each
//! sheet and window is its component's (`map::MapState`, `lesson::LessonView`,
//! `explorer::free::FreeView`, `help::Help`, `scratch::Scratch`); here is what holds them.

use std::collections::VecDeque;
use std::sync::Arc;

use super::explorer::Explorer;
use super::explorer::free::FreeView;
use super::formula::Glyphs;
use super::help::Help;
use super::history::{Answers, History};
use super::lesson::{LessonView, Opening};
use super::map::MapState;
use super::memory::Memory;
use super::scratch::Scratch;
use super::wireframe::Mode;
use crate::expr::suggest::closest;
use crate::lab::Graded;
use crate::lesson::course::Course;
use crate::lesson::exercise::Student;
use crate::progress::{Store, Timestamp, Warning};
use crate::session::caps::Background;
use crate::text::Lang;

/// How the tutor draws and what it counts time with.
#[derive(Debug, Clone)]
pub struct Config {
    /// Unicode or plain ASCII text, brackets and borders.
    pub glyphs: Glyphs,
    /// Braille or ASCII wireframes.
    pub wireframe: Mode,
    /// Colours on (off for `NO_COLOR`): meaning is also carried by symbols and bold.
    pub colors: bool,
    /// The language of lesson texts (English when a text has no such language).
    pub lang: String,
    /// The clock progress events are stamped with.
    pub clock: fn() -> Timestamp,
    /// Frames per second of the explorer's animation (`--fps`).
    pub fps: u32,
    /// The terminal's background: colours are chosen to read on it.
    pub background: Background,
    /// The student the exercises' data are drawn for (`--student`, else the login name).
    pub student: String,
    /// The class secret mixed into those draws (empty when none is configured).
    pub secret: Vec<u8>,
    /// A lesson opens only once its prerequisites are done (`--require-prereqs`).
    pub require_prereqs: bool,
}

/// Which sheet of the tutor is up, under any overlay: the map, a lesson, the explorer. (The
/// whole tutor is one [`Screen`](crate::session::Screen) of the session layer.)
#[derive(Debug, Clone)]
pub enum Sheet {
    /// The list of lessons.
    Map,
    /// A lesson, at one step.
    Lesson(Box<LessonView>),
    /// The free interpolation explorer.
    Explorer(Box<FreeView>),
}

/// A window over the current screen.
#[derive(Debug, Clone)]
pub enum Overlay {
    /// The keys of the context it was opened from.
    Help(Help),
    /// The calculator.
    Scratch(Scratch),
}

// Beside `Config`, which `tui::lesson` does not import (the app imports the lesson).
impl<'a> Opening<'a> {
    /// What a step opens with in an app of these parts (the app's screen is borrowed
    /// apart from them, to be opened on).
    pub fn of(store: &'a Store, config: &'a Config, memory: &'a Memory) -> Self {
        Opening {
            store,
            student: Student {
                id: &config.student,
                secret: &config.secret,
            },
            glyphs: config.glyphs,
            memory,
        }
    }
}

/// A line for the status bar.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Notice {
    /// What to say.
    pub text: String,
    /// A problem (shown with a warning mark) rather than information.
    pub warning: bool,
}

/// The most graded attempts an app keeps for an adapter that does not take them (the
/// oldest go first), so that a tutor no adapter reads from stays small.
pub const GRADED_KEPT: usize = 16;

/// Everything the tutor knows.
#[derive(Debug)]
pub struct App {
    /// Drawing and clock settings.
    pub config: Config,
    /// The lessons, in order (shared by every session of a server: loaded once).
    pub courses: Arc<[Course]>,
    /// Lesson files that could not be loaded.
    pub load_errors: Vec<String>,
    /// The student's progress and its file.
    pub store: Store,
    /// The sheet on screen.
    pub sheet: Sheet,
    /// The map's selection (kept while a lesson is open).
    pub map: MapState,
    /// A window over the screen.
    pub overlay: Option<Overlay>,
    /// The status line's message, cleared by the next key.
    pub notice: Option<Notice>,
    /// A warning from opening the progress file, shown on the map until a lesson opens.
    pub startup_warning: Option<String>,
    /// Submitted answers, per exercise.
    pub answers: Answers,
    /// Calculator lines.
    pub calculations: History,
    /// The screens left this session, as they were left.
    pub memory: Memory,
    /// The tutor should end.
    pub quit: bool,
    /// The next draw should clear the terminal and write the whole screen (Ctrl-L).
    pub full_redraw: bool,
    /// The graded attempts since an adapter last took them (at most `GRADED_KEPT`).
    pub graded: VecDeque<Graded>,
}

impl App {
    /// The language of the interface: the lessons' language (English in ASCII mode, which
    /// [`Caps`](crate::session::caps::Caps) and the map's language key already hold to).
    pub fn lang(&self) -> Lang {
        Lang::of(&self.config.lang)
    }

    /// The language the student last switched to on the map (kept in the progress file)
    /// instead of the locale's; ASCII mode stays English.
    pub fn use_saved_language(&mut self) {
        if let (Some(lang), Glyphs::Unicode) = (&self.store.progress().lang, self.config.glyphs) {
            self.config.lang = lang.clone();
        }
    }

    /// The tutor on the map, the lesson to resume selected.
    pub fn new(
        courses: impl Into<Arc<[Course]>>,
        load_errors: Vec<String>,
        store: Store,
        warning: Option<Warning>,
        config: Config,
    ) -> Self {
        let courses = courses.into();
        let last = store.progress().last_lesson.clone();
        let selected = last
            .and_then(|id| courses.iter().position(|c| c.lesson.id == id))
            .unwrap_or(0);
        App {
            config,
            courses,
            load_errors,
            store,
            sheet: Sheet::Map,
            map: MapState {
                selected,
                ..MapState::default()
            },
            overlay: None,
            notice: None,
            startup_warning: warning.map(|w| w.to_string()),
            answers: Answers::default(),
            calculations: History::default(),
            memory: Memory::default(),
            quit: false,
            full_redraw: false,
            graded: VecDeque::new(),
        }
    }

    /// The current time, from the configured clock.
    pub fn now(&self) -> Timestamp {
        (self.config.clock)()
    }

    /// The open lesson, if one is open.
    pub fn lesson(&self) -> Option<&LessonView> {
        match &self.sheet {
            Sheet::Lesson(l) => Some(l),
            Sheet::Map | Sheet::Explorer(_) => None,
        }
    }

    /// The explorer on screen, a lesson step's or the free one.
    pub fn explorer(&self) -> Option<&Explorer> {
        match &self.sheet {
            Sheet::Lesson(l) => l.explorer.as_ref(),
            Sheet::Explorer(f) => Some(&f.explorer),
            Sheet::Map => None,
        }
    }

    /// The course with id `lesson` and, when `step` is given, the index of its step with
    /// that id (or of the step whose exercise has that id). Unknown ids are an error that
    /// names the closest ones.
    pub fn locate(
        &self,
        lesson: &str,
        step: Option<&str>,
    ) -> Result<(usize, Option<usize>), String> {
        let ids = || self.courses.iter().map(|c| c.lesson.id.as_str());
        let Some(index) = ids().position(|id| id == lesson) else {
            return Err(match closest(lesson, ids()) {
                Some(c) => format!("no lesson '{lesson}' (did you mean {c}?)"),
                None => format!(
                    "no lesson '{lesson}'; the lessons are {}",
                    ids().collect::<Vec<_>>().join(", ")
                ),
            });
        };
        let Some(step) = step else {
            return Ok((index, None));
        };
        let steps = &self.courses[index].lesson.steps;
        let found = steps.iter().position(|s| s.id == step).or_else(|| {
            steps
                .iter()
                .position(|s| s.exercise.as_ref().is_some_and(|e| e.id == step))
        });
        match found {
            Some(i) => Ok((index, Some(i))),
            None => {
                let names = steps.iter().flat_map(|s| {
                    std::iter::once(s.id.as_str()).chain(s.exercise.as_ref().map(|e| e.id.as_str()))
                });
                Err(match closest(step, names) {
                    Some(c) => format!(
                        "lesson '{lesson}' has no step or exercise '{step}' (did you mean {c}?)"
                    ),
                    None => format!("lesson '{lesson}' has no step or exercise '{step}'"),
                })
            }
        }
    }

    /// An explorer is playing: the runtime sends a tick each frame until it stops.
    pub fn playing(&self) -> bool {
        self.explorer().is_some_and(Explorer::playing)
    }
}
