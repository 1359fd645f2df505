//! What a wireframe shows, and how it is drawn onto a [`Canvas`].
//!
//! Everything in a [`Scene`] is in world space except the model, which is in model space
//! and placed by `transform` (column vectors, `p' = M p` with `p = [x, y, z, 1]`, divided by
//! `w` if the matrix is projective). The ghost is the model at its own transform (the
//! identity unless the lesson places it).
//!
//! The picture is framed once for the step (see [`Scene::frame`]): over everything the
//! scene reaches as its parameters turn, so that it does not zoom while a slider moves,
//! within a limit set by the axes and the ghost, so that the object never shrinks to a
//! smear. The object's edges are drawn by their depth (see [`Depth`]), so its orientation
//! reads without colour.

use std::sync::Arc;

use glam::{DMat3, DMat4, DQuat, DVec2, DVec3};

use super::{
    camera::{FOV, OrbitCamera, Viewport},
    palette::{Axis, Depth, Part},
    raster::{Canvas, Mode, Stroke},
};
use crate::lesson::model::Model;
use crate::math::axis::unit;

/// Length of each drawn world axis, from the origin to its labelled tip.
pub const AXIS_LENGTH: f64 = 1.5;
/// A rotation axis is drawn this far beyond each of its two points.
pub const ROTATION_AXIS_OVERHANG: f64 = 3.0;
/// The camera distance a scene is framed at (the lesson camera's starting distance):
/// zooming in or out from there still makes the picture larger or smaller.
pub const FRAME_DISTANCE: f64 = 4.0;
/// How much wider and taller than its core (the axes and the ghost) a step's frame may
/// grow to take in what the scene reaches: beyond, the picture is cut at the panel's
/// edge (a pivot out there is marked by an arrow on the edge), and the ghost keeps
/// about a third of the panel whatever the parameters do.
pub const FRAME_GROWTH: f64 = 1.75;
/// The near edges are doubled only when the object covers at least this many samples
/// across and down (a Braille cell is 2x4): smaller, two-dot lines merge into a blob
/// and the object's shape is lost, so all its edges are single lines.
pub const MIN_THICK_SPAN: f64 = 40.0;
/// The rows a step's frame should get across its height at the least: a panel too
/// narrow to give them (a frame far wider than tall, as a shear's slide towards 0°) is
/// no place for the picture, which then gets a page of its own (see [`Scene::min_width`]).
pub const MIN_FRAME_ROWS: f64 = 6.0;
/// A rotation whose angle is below this (radians) has no axis worth drawing.
const MIN_AXIS_ANGLE: f64 = 1e-3;

/// The contents of a wireframe view.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The model, in model space.
    pub model: Model,
    /// Model to world: `p' = M p`.
    pub transform: DMat4,
    /// Draw the world axes `x y z` (positive halves, labelled at the tips).
    pub axes: bool,
    /// Draw the model faintly at `ghost_transform`, to compare.
    pub ghost: bool,
    /// Where the ghost stands: the identity (the untransformed model) unless a lesson says.
    pub ghost_transform: DMat4,
    /// A rotation axis through two world points, drawn long and dashed.
    pub rotation_axis: Option<(DVec3, DVec3)>,
    /// A pivot point in world space, drawn as a marker glyph (an arrow on the panel's
    /// edge when it lies outside the frame).
    pub pivot: Option<DVec3>,
    /// The world points the scene reaches over its parameters' ranges (the placed model,
    /// the ghost and the pivot at sampled values, see `tui::frame`): the frame covers them
    /// all, up to [`FRAME_GROWTH`], and so stays put while a parameter turns. Empty: the
    /// frame follows the scene as it is.
    pub reach: Arc<[DVec3]>,
    /// The frame covers all of `reach`, not cut at [`FRAME_GROWTH`]: for a step whose
    /// ranges were narrowed so that everything it reaches reads at one scale (a shear's
    /// slid top and marked point stay on the panel beside the ghost at every θ).
    pub whole_reach: bool,
}

/// The smallest rectangle of the normalised plane holding some points.
#[derive(Debug, Clone, Copy)]
struct Bounds {
    lo: DVec2,
    hi: DVec2,
}

impl Bounds {
    const EMPTY: Bounds = Bounds {
        lo: DVec2::INFINITY,
        hi: DVec2::NEG_INFINITY,
    };

    fn add(&mut self, uv: DVec2) {
        (self.lo, self.hi) = (self.lo.min(uv), self.hi.max(uv));
    }

    fn is_empty(&self) -> bool {
        !(self.lo.x <= self.hi.x && self.lo.y <= self.hi.y)
    }

    /// The rectangle grown about its centre by `factor` in each direction.
    fn grown(self, factor: f64) -> Bounds {
        let (mid, half) = (
            (self.lo + self.hi) / 2.0,
            (self.hi - self.lo) / 2.0 * factor,
        );
        Bounds {
            lo: mid - half,
            hi: mid + half,
        }
    }

    fn intersect(self, other: Bounds) -> Bounds {
        Bounds {
            lo: self.lo.max(other.lo),
            hi: self.hi.min(other.hi),
        }
    }

    /// Adds the outline of the sphere about `centre` through the farthest of `points`, as
    /// `framer` sees it (only when the eye is outside it).
    fn add_sphere(&mut self, framer: &OrbitCamera, centre: DVec3, points: &[DVec3]) {
        let radius = points
            .iter()
            .map(|p| (*p - centre).length())
            .fold(0.0, f64::max);
        let depth = -framer.view().transform_point3(centre).z;
        if let Some(uv) = framer.project(centre)
            && depth > 1.05 * radius
        {
            let r = radius / (depth * depth - radius * radius).sqrt() / (FOV / 2.0).tan();
            self.add(uv - r);
            self.add(uv + r);
        }
    }
}

/// The axis of a rigid rotation `m` (no scale, shear or slide along the axis) as two
/// points on it, a unit apart; `None` for anything else or a turn too small to have one.
/// The point is the one nearest the origin: with `m p = R p + t`, it solves
/// `(I − R) p = t` with `p ⟂ n`, i.e. `(I − R + n nᵀ) p = t`.
pub fn rotation_axis_of(m: &DMat4) -> Option<(DVec3, DVec3)> {
    let r = DMat3::from_mat4(*m);
    let t = m.w_axis.truncate();
    let rigid = m.row(3).abs_diff_eq(glam::DVec4::W, 1e-9)
        && (r.transpose() * r).abs_diff_eq(DMat3::IDENTITY, 1e-6)
        && (r.determinant() - 1.0).abs() < 1e-6;
    if !rigid || !t.is_finite() {
        return None;
    }
    let (n, angle) = DQuat::from_mat3(&r).normalize().to_axis_angle();
    let turn = angle.rem_euclid(std::f64::consts::TAU);
    let turns = turn > MIN_AXIS_ANGLE && turn < std::f64::consts::TAU - MIN_AXIS_ANGLE;
    if !(turns && n.is_finite()) || t.dot(n).abs() > 1e-6 {
        return None;
    }
    let a = DMat3::IDENTITY - r + DMat3::from_cols(n * n.x, n * n.y, n * n.z);
    let p = a.inverse() * t;
    p.is_finite().then_some((p, p + n))
}

/// The arrow that points from the edge of the panel toward a point beyond it, `d` being
/// the way to it in samples (`y` down).
fn arrow(d: DVec2, mode: Mode) -> char {
    let deg = (-d.y).atan2(d.x).to_degrees().rem_euclid(360.0);
    let quadrant = ((deg + 45.0) / 90.0) as usize % 4;
    match mode {
        Mode::Braille => ['→', '↑', '←', '↓'][quadrant],
        Mode::Ascii => ['>', '^', '<', 'v'][quadrant],
    }
}

/// `M p` for a point, divided by `w`; `None` if that is not a finite point.
fn apply(m: &DMat4, p: DVec3) -> Option<DVec3> {
    let h = *m * p.extend(1.0);
    let q = h.truncate() / h.w;
    (h.w != 0.0 && q.is_finite()).then_some(q)
}

/// The glyph marking the pivot.
fn pivot_glyph(mode: Mode) -> char {
    match mode {
        Mode::Braille => '●',
        Mode::Ascii => '@',
    }
}

impl Scene {
    /// `model` with the identity transform and nothing else shown.
    pub fn new(model: Model) -> Self {
        Scene {
            model,
            transform: DMat4::IDENTITY,
            axes: false,
            ghost: false,
            ghost_transform: DMat4::IDENTITY,
            rotation_axis: None,
            pivot: None,
            reach: Arc::new([]),
            whole_reach: false,
        }
    }

    /// The rectangle `(lo, hi)` of the normalised plane the picture is framed by, as the
    /// camera turned as `camera` at [`FRAME_DISTANCE`] sees it. Its core: the origin, the
    /// axes, the ghost (or the model where it starts) and the sphere about its origin
    /// through its farthest vertex. With a [`Scene::reach`], the core and every point
    /// reached, cut to the core grown by [`FRAME_GROWTH`] (uncut with
    /// [`Scene::whole_reach`]): the same rectangle whatever the parameters. Without one, the core and the object as it is, with its own
    /// sphere — so that turning the object about its origin barely moves the frame.
    /// `None` if there is nothing.
    pub fn frame(&self, camera: &OrbitCamera) -> Option<(DVec2, DVec2)> {
        let framer = OrbitCamera::new(camera.yaw(), camera.pitch(), FRAME_DISTANCE);
        let mut core = Bounds::EMPTY;
        core.add(DVec2::ZERO);
        let add = |b: &mut Bounds, p: DVec3| {
            if let Some(uv) = framer.project(p) {
                b.add(uv);
            }
        };
        if self.axes {
            add(&mut core, DVec3::ZERO);
            for a in Axis::ALL {
                add(&mut core, a.unit() * AXIS_LENGTH);
            }
        }
        let placed = |m: &DMat4| -> Vec<DVec3> {
            self.model
                .vertices
                .iter()
                .filter_map(|&v| apply(m, v))
                .collect()
        };
        if self.reach.is_empty() {
            if self.ghost {
                for p in placed(&self.ghost_transform) {
                    add(&mut core, p);
                }
            }
            let object = placed(&self.transform);
            for &p in &object {
                add(&mut core, p);
            }
            if let Some(c) = apply(&self.transform, DVec3::ZERO).filter(|_| !object.is_empty()) {
                core.add_sphere(&framer, c, &object);
            }
            return (!core.is_empty()).then_some((core.lo, core.hi));
        }
        let start = if self.ghost {
            self.ghost_transform
        } else {
            DMat4::IDENTITY
        };
        for p in placed(&start) {
            add(&mut core, p);
        }
        let mut all = core;
        for &p in self.reach.iter() {
            add(&mut all, p);
        }
        let shown = if core.is_empty() || self.whole_reach {
            all
        } else {
            all.intersect(core.grown(FRAME_GROWTH))
        };
        (!shown.is_empty()).then_some((shown.lo, shown.hi))
    }

    /// The narrowest panel (in cells) in which [`Scene::frame`] gets [`MIN_FRAME_ROWS`]
    /// rows across its height, as `camera` sees it: `2 + a · MIN_FRAME_ROWS ·
    /// CELL_ASPECT` for a frame `a` times as wide as tall (the viewport keeps a cell of
    /// margin on each side and one scale across and down). 0 without a frame.
    pub fn min_width(&self, camera: &OrbitCamera) -> u16 {
        let Some((lo, hi)) = self.frame(camera) else {
            return 0;
        };
        let span = hi - lo;
        let cols = 2.0 + span.x / span.y * MIN_FRAME_ROWS * super::camera::CELL_ASPECT;
        if cols.is_finite() && span.y > 1e-9 {
            cols.ceil().min(f64::from(u16::MAX)) as u16
        } else {
            0
        }
    }

    /// The mapping onto `canvas` that shows [`Scene::frame`] as large as it fits.
    pub fn viewport(&self, camera: &OrbitCamera, canvas: &Canvas) -> Viewport {
        self.frame(camera).map_or(canvas.viewport(), |(lo, hi)| {
            canvas.viewport_fitting(lo, hi)
        })
    }

    /// Draws every part of the scene as `camera` sees it, the normalised plane mapped as
    /// the canvas's own [`Canvas::viewport`] does.
    pub fn draw(&self, camera: &OrbitCamera, canvas: &mut Canvas, colors: bool) {
        self.draw_in(camera, canvas.viewport(), canvas, colors);
    }

    /// Draws every part of the scene as `camera` sees it through `viewport`; the canvas's
    /// layers decide which part shows where they overlap, whatever the order here.
    pub fn draw_in(
        &self,
        camera: &OrbitCamera,
        viewport: Viewport,
        canvas: &mut Canvas,
        colors: bool,
    ) {
        let (w, h) = canvas.samples();
        let segment = |canvas: &mut Canvas, a: DVec3, b: DVec3, part: Part| {
            let (p, q) = camera.project_segment(a, b)?;
            let pen = part.pen(colors);
            canvas.line(viewport.to_samples(p), viewport.to_samples(q), pen)
        };

        let inside = DVec2::new(f64::from(w) - 0.5, f64::from(h) - 0.5).max(DVec2::ZERO);
        if self.axes {
            for axis in Axis::ALL {
                let tip = axis.unit() * AXIS_LENGTH;
                let label = Part::AxisLabel(axis).pen(colors);
                // An axis the rotation axis runs along is left to it (its label stays), so
                // that the rotation axis is never hidden under it.
                if self.rotation_axis_along(axis) {
                    if let Some((_, end)) = camera.project_segment(DVec3::ZERO, tip) {
                        canvas.glyph(viewport.to_samples(end), axis.label(), label);
                    }
                } else if let Some((_, end)) = segment(canvas, DVec3::ZERO, tip, Part::Axis(axis)) {
                    // The clipped end lies on the canvas edge at worst: keep it inside.
                    canvas.glyph(end.clamp(DVec2::ZERO, inside), axis.label(), label);
                }
            }
        }
        if self.ghost {
            for (a, b) in self.model.segments() {
                let g = &self.ghost_transform;
                if let (Some(a), Some(b)) = (apply(g, a), apply(g, b)) {
                    segment(canvas, a, b, Part::Ghost);
                }
            }
        }
        if let Some((p0, p1)) = self.rotation_axis
            && let Ok(dir) = unit(p1 - p0, "rotation axis")
        {
            let (a, b) = (
                p0 - dir * ROTATION_AXIS_OVERHANG,
                p1 + dir * ROTATION_AXIS_OVERHANG,
            );
            segment(canvas, a, b, Part::RotationAxis);
        }
        // Depth along the camera's axis, and the span of the object's depths.
        let view = camera.view();
        let depth = |p: DVec3| -view.transform_point3(p).z;
        let depths = self
            .model
            .vertices
            .iter()
            .filter_map(|&v| apply(&self.transform, v))
            .map(depth)
            .filter(|z| z.is_finite());
        let (nearest, farthest) = depths.fold((f64::INFINITY, f64::NEG_INFINITY), |(n, f), z| {
            (n.min(z), f.max(z))
        });
        // Doubled near edges only where the object is drawn large enough for two dots of
        // thickness to read as a nearer edge, not as a blob (see [`MIN_THICK_SPAN`]).
        let thick = self.drawn_span(camera, &viewport) >= MIN_THICK_SPAN;
        for (a, b) in self.model.segments() {
            if let (Some(a), Some(b)) = (apply(&self.transform, a), apply(&self.transform, b)) {
                let part = Part::Object(Depth::of(depth((a + b) / 2.0), nearest, farthest));
                let mut pen = part.pen(colors);
                if !thick && pen.stroke == Stroke::Thick {
                    pen.stroke = Stroke::Solid;
                }
                if let Some((p, q)) = camera.project_segment(a, b) {
                    canvas.line(viewport.to_samples(p), viewport.to_samples(q), pen);
                }
            }
        }
        if let Some(uv) = self.pivot.and_then(|p| camera.project(p)) {
            let at = viewport.to_samples(uv);
            let edge = at.clamp(DVec2::ZERO, inside);
            let glyph = if at.is_finite() && (at - edge).length() > 0.5 {
                arrow(at - edge, canvas.mode())
            } else {
                pivot_glyph(canvas.mode())
            };
            canvas.glyph(edge, glyph, Part::Pivot.pen(colors));
        }
    }

    /// The smaller side, in samples, of the rectangle the placed object covers through
    /// `viewport` (0 if nothing of it projects).
    fn drawn_span(&self, camera: &OrbitCamera, viewport: &Viewport) -> f64 {
        let mut b = Bounds::EMPTY;
        for v in &self.model.vertices {
            if let Some(uv) = apply(&self.transform, *v).and_then(|p| camera.project(p)) {
                b.add(viewport.to_samples(uv));
            }
        }
        if b.is_empty() {
            return 0.0;
        }
        let span = b.hi - b.lo;
        span.x.min(span.y)
    }

    /// Whether the rotation axis runs along the world axis `axis` (through the origin).
    fn rotation_axis_along(&self, axis: Axis) -> bool {
        self.rotation_axis.is_some_and(|(p0, p1)| {
            let d = (p1 - p0).normalize_or_zero();
            d.cross(axis.unit()).length() < 1e-6 && p0.cross(d).length() < 1e-6
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ghost_stands_where_the_lesson_places_it() {
        let model = Model::by_name("plane").expect("a model");
        let draw = |ghost_transform: DMat4| {
            let scene = Scene {
                ghost: true,
                ghost_transform,
                ..Scene::new(model.clone())
            };
            let mut canvas = Canvas::new(40, 20, Mode::Ascii);
            scene.draw(&OrbitCamera::default(), &mut canvas, false);
            let mut buf = ratatui::buffer::Buffer::empty(ratatui::layout::Rect::new(0, 0, 40, 20));
            canvas.render(buf.area, &mut buf);
            buf
        };
        assert_ne!(draw(DMat4::IDENTITY), draw(DMat4::from_rotation_z(1.0)));
    }

    #[test]
    fn apply_divides_by_w_and_rejects_points_at_infinity() {
        let m = DMat4::from_translation(DVec3::new(1.0, 2.0, 3.0));
        assert_eq!(apply(&m, DVec3::ONE), Some(DVec3::new(2.0, 3.0, 4.0)));
        let mut projective = DMat4::IDENTITY;
        projective.w_axis.w = 2.0;
        assert_eq!(apply(&projective, DVec3::ONE), Some(DVec3::splat(0.5)));
        projective.w_axis.w = 0.0;
        assert_eq!(apply(&projective, DVec3::ONE), None);
        assert_eq!(apply(&DMat4::NAN, DVec3::ONE), None);
    }

    fn sheared(cot: f64) -> DMat4 {
        let mut m = DMat4::IDENTITY;
        m.y_axis.x = cot;
        m
    }

    #[test]
    fn with_a_reach_the_frame_stays_put_and_the_ghost_keeps_its_size() {
        let cube = Model::by_name("cube").unwrap();
        // The cube sheared over θ ∈ [10°, 170°]: the top slides up to cot 10° ≈ 5.7.
        let reach: Vec<DVec3> = [-5.67, -2.0, 0.0, 2.0, 5.67]
            .iter()
            .flat_map(|&c| {
                cube.vertices
                    .iter()
                    .map(move |&v| sheared(c).transform_point3(v))
            })
            .collect();
        let scene = |cot: f64| Scene {
            transform: sheared(cot),
            axes: true,
            ghost: true,
            reach: reach.clone().into(),
            ..Scene::new(cube.clone())
        };
        let camera = OrbitCamera::default();
        let frames: Vec<_> = [0.58, 5.67, -1.0]
            .map(|c| scene(c).frame(&camera).unwrap())
            .into();
        assert!(frames.iter().all(|f| *f == frames[0]), "{frames:?}");
        // Without a reach the frame follows the slide and grows far wider.
        let loose = Scene {
            reach: Arc::new([]),
            ..scene(5.67)
        };
        let (lo, hi) = loose.frame(&camera).unwrap();
        let (flo, fhi) = frames[0];
        assert!((hi - lo).x > 1.5 * (fhi - flo).x);
    }

    #[test]
    fn a_whole_reach_is_framed_uncut() {
        // The cube on the floor sheared down to 10°, its top and marked point 5.7 along.
        let cube = Model::by_name("cube").unwrap();
        let floor = DMat4::from_translation(DVec3::new(0.0, 0.5, 0.0));
        let reach: Vec<DVec3> = [0.0, 2.0, 5.67]
            .iter()
            .flat_map(|&c| {
                let m = sheared(c) * floor;
                cube.vertices.iter().map(move |&v| m.transform_point3(v))
            })
            .chain([DVec3::new(5.67, 1.0, 0.0)])
            .collect();
        let scene = |whole_reach| Scene {
            transform: sheared(5.67) * floor,
            axes: true,
            ghost: true,
            ghost_transform: floor,
            reach: reach.clone().into(),
            whole_reach,
            ..Scene::new(cube.clone())
        };
        let camera = OrbitCamera::new(0.1, 0.1, 4.0);
        let far = camera.project(DVec3::new(5.67, 1.0, 0.0)).unwrap();
        let (_, capped) = scene(false).frame(&camera).unwrap();
        assert!(
            capped.x < far.x,
            "capped at FRAME_GROWTH: the point lies beyond"
        );
        let (lo, hi) = scene(true).frame(&camera).unwrap();
        assert!(lo.x <= far.x && far.x <= hi.x && lo.y <= far.y && far.y <= hi.y);
        let ghost = camera.project(DVec3::new(-0.5, 0.0, 0.5)).unwrap();
        assert!(lo.x <= ghost.x, "the ghost stays in the frame");
    }

    #[test]
    fn a_frame_wider_than_tall_asks_for_a_wider_panel() {
        let cube = Model::by_name("cube").unwrap();
        let camera = OrbitCamera::new(0.1, 0.1, 4.0);
        let scene = |reach: Vec<DVec3>| Scene {
            axes: true,
            ghost: true,
            reach: reach.into(),
            whole_reach: true,
            ..Scene::new(cube.clone())
        };
        let square = scene(vec![DVec3::ZERO]).min_width(&camera);
        let wide = scene(vec![DVec3::new(6.0, 0.0, 0.0)]).min_width(&camera);
        assert!(square > 2 && square < 28, "{square}");
        assert!(wide > 2 * square, "{wide} against {square}");
        assert_eq!(
            Scene::new(Model::by_name("axes_only").unwrap()).min_width(&camera),
            0
        );
    }

    #[test]
    fn a_pivot_beyond_the_frame_is_an_arrow_on_its_edge() {
        let scene = Scene {
            axes: true,
            pivot: Some(DVec3::new(40.0, 0.0, 0.0)),
            reach: Arc::new([DVec3::ZERO]),
            ..Scene::new(Model::by_name("cube").unwrap())
        };
        let camera = OrbitCamera::new(0.0, 0.0, 4.0);
        for (mode, arrow) in [(Mode::Braille, "→"), (Mode::Ascii, ">")] {
            let mut canvas = Canvas::new(40, 12, mode);
            let viewport = scene.viewport(&camera, &canvas);
            scene.draw_in(&camera, viewport, &mut canvas, false);
            let mut buf = ratatui::buffer::Buffer::empty(ratatui::layout::Rect::new(0, 0, 40, 12));
            canvas.render(buf.area, &mut buf);
            let at = buf.content().iter().position(|c| c.symbol() == arrow);
            assert_eq!(at.map(|i| i % 40), Some(39), "{mode:?}");
        }
    }

    #[test]
    fn the_axis_of_a_rigid_rotation_is_found_and_nothing_else_has_one() {
        let (p, q) = rotation_axis_of(&DMat4::from_rotation_y(0.7)).unwrap();
        assert!(p.length() < 1e-9 && ((q - p) - DVec3::Y).length() < 1e-9);
        // A turn about z through (1, 0, 0): m = T(1,0,0) Rz T(-1,0,0).
        let about = DMat4::from_translation(DVec3::X)
            * DMat4::from_rotation_z(1.0)
            * DMat4::from_translation(-DVec3::X);
        let (p, q) = rotation_axis_of(&about).unwrap();
        assert!((p - DVec3::X).length() < 1e-9 && ((q - p).cross(DVec3::Z)).length() < 1e-9);
        for m in [
            DMat4::IDENTITY,
            DMat4::from_scale(DVec3::new(1.0, 2.0, 1.0)),
            sheared(0.5),
            DMat4::from_translation(DVec3::Z) * DMat4::from_rotation_z(1.0),
            DMat4::NAN,
        ] {
            assert!(rotation_axis_of(&m).is_none(), "{m:?}");
        }
    }

    #[test]
    fn a_world_axis_under_the_rotation_axis_gives_way_to_it() {
        let draw = |rotation_axis| {
            let scene = Scene {
                axes: true,
                rotation_axis,
                ..Scene::new(Model::by_name("axes_only").unwrap())
            };
            let mut canvas = Canvas::new(40, 20, Mode::Ascii);
            scene.draw(&OrbitCamera::default(), &mut canvas, true);
            let mut buf = ratatui::buffer::Buffer::empty(ratatui::layout::Rect::new(0, 0, 40, 20));
            canvas.render(buf.area, &mut buf);
            buf
        };
        let along_y = draw(Some((DVec3::ZERO, DVec3::Y)));
        let magenta = |buf: &ratatui::buffer::Buffer| {
            buf.content()
                .iter()
                .filter(|c| c.fg == ratatui::style::Color::Magenta)
                .count()
        };
        let green_line = along_y
            .content()
            .iter()
            .any(|c| c.fg == ratatui::style::Color::Green && c.symbol() != "y");
        assert!(
            !green_line,
            "the y axis is not drawn under the rotation axis"
        );
        assert!(along_y.content().iter().any(|c| c.symbol() == "y"));
        assert!(magenta(&along_y) > 5);
    }

    #[test]
    fn a_new_scene_is_the_bare_untransformed_model() {
        let scene = Scene::new(Model::by_name("cube").unwrap());
        assert_eq!(scene.transform, DMat4::IDENTITY);
        assert!(!scene.axes && !scene.ghost);
        assert!(scene.rotation_axis.is_none() && scene.pivot.is_none());
    }
}
