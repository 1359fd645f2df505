//! A lesson open at one step, one screen in one folder: the step's text, values, parameters,
//! wireframe and exercise with its answer box. Its state (`LessonView`, here), its keys
//! (`keys`), what its actions do (`update`, the answer's in `update/answer.rs`) and how it
//! is drawn (`view`, one panel per file under `view/`).

pub mod keys;
pub mod update;
pub mod view;

use std::sync::Arc;

use super::answer::Answer;
use super::explorer::{Explorer, from_step};
use super::formula::Glyphs;
use super::memory::Memory;
use super::reach;
use super::stage::{Live, compute};
use super::wireframe::OrbitCamera;
use crate::check::judge::shows_answer;
use crate::expr::Value;
use crate::lesson::answer_shown::answer_shows;
use crate::lesson::context::default_values;
use crate::lesson::course::Course;
use crate::lesson::exercise::{Prepared, Student, instance, prepare};
use crate::lesson::given::Instance;
use crate::lesson::schema::{DEFAULT_REVEAL_AFTER, Exercise, Param, Step};
use crate::progress::Store;

/// Which panel of the lesson view takes the arrow keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Focus {
    /// Choose and turn parameters.
    Params,
    /// Play, pause and scrub the explorer.
    Explorer,
    /// Orbit the wireframe camera.
    Camera,
    /// Type the answer.
    Answer,
}

/// What opening a step needs besides its course: the progress (the exercise's record),
/// the student its data are drawn for, the glyphs the answer is echoed in, and what the
/// session remembers of the screens left.
#[derive(Clone, Copy)]
pub struct Opening<'a> {
    pub store: &'a Store,
    pub student: Student<'a>,
    pub glyphs: Glyphs,
    pub memory: &'a Memory,
}

/// A lesson open at one step.
#[derive(Debug, Clone)]
pub struct LessonView {
    /// Index of the course.
    pub course: usize,
    /// Index of the step.
    pub step: usize,
    /// Every lesson param's value as shown (degrees for `unit = "deg"`).
    pub values: Vec<f64>,
    /// Index into the step's params of the one the keys turn.
    pub param: usize,
    /// The panel taking the keys.
    pub focus: Focus,
    /// The wireframe camera.
    pub camera: OrbitCamera,
    /// Symbolic forms instead of numbers.
    pub symbolic: bool,
    /// The step's values and scene at `values`.
    pub live: Live,
    /// For each `show` value, the widest each entry gets over the parameters' ranges,
    /// sampled when the step opened (see `reach`): the layout is sized for it.
    pub reach: Vec<Vec<usize>>,
    /// The step's interpolation explorer, if it has one.
    pub explorer: Option<Explorer>,
    /// The values shown before the last keystroke, to highlight what changed.
    pub previous: Vec<Option<Value>>,
    /// The exercise's answer entry, when the step has an exercise.
    pub answer: Option<Answer>,
    /// The exercise's own data for this student (empty without `given`).
    pub data: Instance,
    /// Why the data could not be drawn, if they could not.
    pub data_error: Option<String>,
    /// The live values (indices into the step's `show`) that equal the exercise's answer
    /// as a formula: hidden while it is open (see `lesson::answer_shown`).
    pub answer_shows: Vec<usize>,
    /// The live values that, at the current parameters, are the answer of the exercise's
    /// own data (a student who turns the sliders to the given numbers would read it off):
    /// hidden too while it is open. Only for exercises with `given` data, whose answer is
    /// fixed; a coincidence with an answer over the parameters (θ = 0) does not count.
    pub equal_to_answer: Vec<usize>,
    /// The open exercise prepared (its formulas expanded) for the drawn `data`, once when
    /// the step opens or its data are drawn anew (Ctrl-N), never on a slider turn: what
    /// `equal_to_answer` and the answer's names are read from. `None` without an exercise
    /// or when it cannot be prepared.
    pub prepared: Option<Arc<Prepared>>,
    /// First value shown in the value panel.
    pub values_scroll: usize,
    /// Pages of prose scrolled (a page is the text panel's height less one line).
    pub prose_scroll: usize,
    /// The world points the step's wireframe reaches over the parameters' ranges, sampled
    /// when the step opened (see `live::reach`): its frame is fitted to them.
    pub scene_reach: std::sync::Arc<[glam::DVec3]>,
    /// The lesson's params with the ranges this step turns them in (see `Step::within`),
    /// taken when the step opened: what the sliders show and the keys turn within.
    pub ranged: Vec<crate::lesson::schema::Param>,
    /// F2 presses, modulo [`PAGE_CYCLE`]: the page shown is this modulo the number of
    /// pages the step has at the screen's size (see `view::lesson::Page`): where text and
    /// picture fit side by side, both and the text alone; where they do not, the text with
    /// its values, the picture alone and the text alone; in an explorer step, both, the
    /// explorer's own page and the text alone. Kept from step to step.
    pub page: usize,
}

/// A multiple of every step's number of pages (2 or 3), so that F2 counted modulo it
/// cycles each step's pages in turn.
pub const PAGE_CYCLE: usize = 6;

impl LessonView {
    /// `course` open at `step` with the params where this session left them, else at
    /// their starting values.
    pub fn open(course_index: usize, course: &Course, step: usize, at: Opening<'_>) -> Self {
        let step = step.min(course.lesson.steps.len().saturating_sub(1));
        let values = at
            .memory
            .values(course)
            .map_or_else(|| default_values(&course.lesson), <[f64]>::to_vec);
        let mut view = LessonView {
            course: course_index,
            step,
            values,
            param: 0,
            focus: Focus::Params,
            camera: step_camera(course.lesson.steps.get(step)),
            symbolic: false,
            live: Live {
                values: Vec::new(),
                scene: None,
            },
            reach: Vec::new(),
            explorer: None,
            previous: Vec::new(),
            answer: None,
            answer_shows: Vec::new(),
            equal_to_answer: Vec::new(),
            prepared: None,
            data: Instance::default(),
            data_error: None,
            values_scroll: 0,
            prose_scroll: 0,
            scene_reach: std::sync::Arc::new([]),
            ranged: Vec::new(),
            page: 0,
        };
        view.enter_step(course, step, at);
        view
    }

    /// Moves to `step`: recomputes what it shows, takes its explorer as the session left
    /// it (or a fresh one), and opens its answer with the last logged attempt and its
    /// feedback (or empty).
    pub fn enter_step(&mut self, course: &Course, step: usize, at: Opening<'_>) {
        let Opening {
            store,
            student,
            glyphs,
            memory,
        } = at;
        // A step with another starting view than the last one starts with its camera;
        // within steps of one view the camera stays where the student turned it.
        let steps = &course.lesson.steps;
        if step_view(steps.get(self.step)) != step_view(steps.get(step)) {
            self.camera = step_camera(steps.get(step));
        }
        self.step = step;
        self.param = 0;
        self.focus = Focus::Params;
        self.values_scroll = 0;
        self.prose_scroll = 0;
        // The previous step's data do not apply here; this step's are drawn below, and its
        // exercise is prepared for them.
        self.data = Instance::default();
        self.prepared = None;
        // A value outside this step's narrower range comes back to its nearest end.
        self.ranged = self.step_ranges(course);
        for (v, p) in self.values.iter_mut().zip(&self.ranged) {
            *v = v.clamp(p.min, p.max);
        }
        let turned = self.step_params(course);
        let points = reach::points(&self.ranged, &self.values, &turned);
        self.scene_reach = self.step_of(course).map_or_else(
            || std::sync::Arc::new([]) as _,
            |s| super::stage::reach(course, s, &points),
        );
        self.recompute(course);
        self.reach = self
            .step_of(course)
            .map(|s| reach::widths(course, s, &points))
            .unwrap_or_default();
        self.explorer =
            self.step_of(course)
                .and_then(|s| s.explorer.as_ref())
                .map(|x| match memory.explorer(course, step) {
                    Some(kept) => {
                        let mut kept = kept.clone();
                        kept.set_inputs(
                            from_step::keys(course, x, &self.values),
                            from_step::point(course, x, &self.values),
                        );
                        kept
                    }
                    None => from_step::open(course, x, &self.values),
                });
        if self.explorer.is_some() {
            self.focus = Focus::Explorer;
        }
        self.previous = self.current_shown();
        let mut unsolved = false;
        self.answer = self
            .step_of(course)
            .and_then(|s| s.exercise.as_ref())
            .map(|ex| {
                // The grid's shape is read once the data are drawn (below).
                let mut answer = Answer::new(None);
                let record = store.progress().exercise(&course.lesson.id, &ex.id);
                let hints = record.map_or(0, |r| r.hints as usize);
                answer.hints_shown = hints.min(ex.hints.len());
                // The solution shown for the numbers on screen (a fresh variant's is not).
                answer.solution_shown = record.is_some_and(|r| r.solution_shown_for(r.variant));
                answer.solved =
                    record.is_some_and(|r| r.status() != crate::progress::ExerciseStatus::Open);
                unsolved = !answer.solved;
                answer
            });
        let drawn = match (
            &course.defs,
            self.step_of(course).and_then(|s| s.exercise.as_ref()),
        ) {
            (Ok(defs), Some(ex)) => {
                let env = crate::lesson::context::param_env(&course.lesson.params, &self.values);
                let variant = store.progress().variant(&course.lesson.id, &ex.id);
                instance(&course.lesson, defs, ex, &env, student, variant)
                    .map_err(|e| e.to_string())
            }
            _ => Ok(Instance::default()),
        };
        (self.data, self.data_error) = match drawn {
            Ok(d) => (d, None),
            Err(e) => (Instance::default(), Some(e)),
        };
        let exercise = course
            .lesson
            .steps
            .get(self.step)
            .and_then(|s| s.exercise.as_ref());
        if let (Some(answer), Some(ex)) = (&mut self.answer, exercise) {
            let shape = grid_shape(course, ex, &self.values, &self.data);
            answer.grid = shape.map(|(r, c)| super::answer::Grid::new(r, c));
            answer.use_grid = shape.is_some();
        }
        self.prepared = self.prepare(course).map(Arc::new);
        let names = self.answer_names();
        if let Some(answer) = &mut self.answer {
            answer.names = names;
        }
        self.answer_shows = match (&course.defs, self.step_of(course)) {
            (Ok(defs), Some(s)) => answer_shows(&course.lesson, defs, s),
            _ => Vec::new(),
        };
        self.equal_to_answer = self.values_equal_to_answer(course);
        let last = self.step_of(course).and_then(|s| {
            let ex = s.exercise.as_ref()?;
            let record = store.progress().exercise(&course.lesson.id, &ex.id)?;
            Some((s, ex, record.log.last()?, record.variant))
        });
        if let (Some((s, ex, attempt, variant)), Some(answer)) = (last, &mut self.answer) {
            super::resume::restore(
                answer,
                attempt,
                variant,
                course,
                s,
                ex,
                &self.data,
                &self.values,
                glyphs,
            );
        }
        // An unsolved exercise opens with the answer box taking the keys, so that what a
        // student types is the answer, never a hint, a step or a turn.
        if unsolved {
            self.focus = Focus::Answer;
        }
    }

    /// The open exercise prepared at the current params for the drawn data.
    fn prepare(&self, course: &Course) -> Option<Prepared> {
        let (Some(step), Ok(defs)) = (self.step_of(course), &course.defs) else {
            return None;
        };
        let ex = step.exercise.as_ref()?;
        let env = crate::lesson::context::param_env(&course.lesson.params, &self.values);
        let data = self.data.with_params(&course.lesson.params, &self.values);
        prepare(&course.lesson, step, defs, ex, &env, &data).ok()
    }

    /// The names the open exercise's answer may read (its judge's fixed names and
    /// variables), for the echo's reading of `θx` and `xz`.
    fn answer_names(&self) -> Vec<String> {
        let Some(prepared) = &self.prepared else {
            return Vec::new();
        };
        let o = &prepared.options;
        o.env
            .names()
            .map(str::to_string)
            .chain(o.vars.iter().map(|v| v.name.clone()))
            .collect()
    }

    /// The live values that are, at the current parameters, the answer of the exercise's
    /// drawn data (see `equal_to_answer`): its prepared answer evaluated at them.
    fn values_equal_to_answer(&self, course: &Course) -> Vec<usize> {
        let Some(prepared) = &self.prepared else {
            return Vec::new();
        };
        if self.data.values.is_empty() {
            return Vec::new();
        }
        let params = &course.lesson.params;
        let env = prepared.env_at(
            &crate::lesson::context::param_env(params, &self.values),
            &self.data.with_params(params, &self.values),
        );
        let Ok(expected) = crate::expr::eval(&prepared.expected, &env) else {
            return Vec::new();
        };
        self.live
            .values
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                v.value
                    .as_ref()
                    .is_ok_and(|v| shows_answer(v, &expected, &prepared.options))
            })
            .map(|(i, _)| i)
            .collect()
    }

    /// Whether live value `i` is hidden: it shows the answer of an exercise that is neither
    /// solved nor revealed.
    pub fn hides(&self, i: usize) -> bool {
        (self.answer_shows.contains(&i) || self.equal_to_answer.contains(&i))
            && self
                .answer
                .as_ref()
                .is_some_and(|a| !a.solved && !a.solution_shown)
    }

    /// The panels Tab takes the keys to, in its order: the answer, the parameters, the
    /// explorer, the camera (each when the step has it).
    pub fn focus_order(&self) -> Vec<Focus> {
        let mut order = Vec::new();
        if self.answer.is_some() {
            order.push(Focus::Answer);
        }
        order.push(Focus::Params);
        if self.explorer.is_some() {
            order.push(Focus::Explorer);
        }
        if self.live.scene.is_some() || self.explorer.is_some() {
            order.push(Focus::Camera);
        }
        order
    }

    /// The panel that takes the keys when typing stops: the explorer on an explorer step,
    /// else the parameters.
    pub fn command_focus(&self) -> Focus {
        if self.explorer.is_some() {
            Focus::Explorer
        } else {
            Focus::Params
        }
    }

    /// The step definition.
    pub fn step_of<'a>(&self, course: &'a Course) -> Option<&'a Step> {
        course.lesson.steps.get(self.step)
    }

    /// Recomputes the live values, scene and explorer keys at the current param values.
    pub fn recompute(&mut self, course: &Course) {
        if let Some(step) = course.lesson.steps.get(self.step) {
            self.live = compute(course, step, &self.values);
            if let Some(Ok(scene)) = &mut self.live.scene {
                scene.reach = self.scene_reach.clone();
            }
            self.equal_to_answer = self.values_equal_to_answer(course);
            if let (Some(x), Some(ex)) = (&step.explorer, &mut self.explorer) {
                ex.set_inputs(
                    from_step::keys(course, x, &self.values),
                    from_step::point(course, x, &self.values),
                );
            }
        }
    }

    /// The values now shown, for highlighting changes after the next keystroke.
    pub fn current_shown(&self) -> Vec<Option<Value>> {
        self.live
            .values
            .iter()
            .map(|v| v.value.clone().ok())
            .collect()
    }

    /// The camera the arrow keys orbit: the explorer's on an explorer step.
    pub fn camera_mut(&mut self) -> &mut OrbitCamera {
        match &mut self.explorer {
            Some(x) => &mut x.camera,
            None => &mut self.camera,
        }
    }

    /// The lesson's params with the ranges this step turns them in (see `Step::within`).
    fn step_ranges(&self, course: &Course) -> Vec<crate::lesson::schema::Param> {
        let all = &course.lesson.params;
        self.step_of(course)
            .map_or_else(|| all.clone(), |s| s.within(all))
    }

    /// The indices into the lesson's params of those this step lets the student turn.
    pub fn step_params(&self, course: &Course) -> Vec<usize> {
        let all = &course.lesson.params;
        match self.step_of(course).and_then(|s| s.params.as_ref()) {
            Some(names) => names
                .iter()
                .filter_map(|n| all.iter().position(|p| &p.name == n))
                .collect(),
            None => (0..all.len()).collect(),
        }
    }
}

/// The lesson view's starting camera: a three-quarter view close enough for the
/// unit-sized models and the axes to fill the panel.
pub fn default_camera() -> OrbitCamera {
    OrbitCamera::new(30f64.to_radians(), 20f64.to_radians(), 4.0)
}

/// The camera a step's wireframe starts with: [`default_camera`], or for a front view a
/// slight turn off −z, so that the xy plane reads undistorted and the depth still shows.
pub fn step_camera(step: Option<&crate::lesson::schema::Step>) -> OrbitCamera {
    use crate::lesson::schema::View;
    match step.and_then(|s| s.wireframe.as_ref()).map(|w| w.view) {
        Some(View::Front) => OrbitCamera::new(6f64.to_radians(), 4f64.to_radians(), 4.0),
        _ => default_camera(),
    }
}

/// A step's wireframe view, [`View::ThreeQuarter`](crate::lesson::schema::View) without one.
fn step_view(step: Option<&crate::lesson::schema::Step>) -> crate::lesson::schema::View {
    step.and_then(|s| s.wireframe.as_ref())
        .map(|w| w.view)
        .unwrap_or_default()
}

/// The grid shape of an exercise's expected answer at `values` and the student's drawn
/// `data` (an answer may be built from them): 4x4 or 3x3 for a matrix.
fn grid_shape(
    course: &Course,
    ex: &Exercise,
    values: &[f64],
    data: &Instance,
) -> Option<(usize, usize)> {
    let defs = course.defs.as_ref().ok()?;
    let e = defs.formula(&ex.answer).ok()?;
    let env = data.env(&crate::lesson::context::param_env(
        &course.lesson.params,
        values,
    ));
    match crate::expr::eval(&e, &env) {
        Ok(Value::Mat4(_)) => Some((4, 4)),
        Ok(Value::Mat3(_)) => Some((3, 3)),
        _ => None,
    }
}

/// Wrong attempts after which an exercise's solution may be shown.
pub fn reveal_after(ex: &Exercise) -> u32 {
    ex.reveal_after.unwrap_or(DEFAULT_REVEAL_AFTER)
}

/// A param's value as shown, with its unit: `30°`, `0.5 rad`, `1.5`.
pub fn param_text(p: &Param, value: f64) -> String {
    let n = crate::expr::value::fmt_num(value);
    match p.unit {
        crate::lesson::schema::Unit::Deg => format!("{n}°"),
        crate::lesson::schema::Unit::Rad => format!("{n} rad"),
        crate::lesson::schema::Unit::None => n,
    }
}
