//! What a wireframe shows, and how it is drawn onto a [`Canvas`].
//!
//! Everything in a [`Scene`] is in world space except the model, which is in model space
//! and placed by `transform` (column vectors, `p' = M p` with `p = [x, y, z, 1]`, divided by
//! `w` if the matrix is projective). The ghost is the model at its own transform (the
//! identity unless the lesson places it).
//!
//! The picture is framed to fill its canvas (see [`Scene::frame`]), and the object's
//! edges are drawn by their depth (see [`Depth`]), so its orientation reads without colour.

use glam::{DMat4, DVec2, DVec3};

use super::{
    camera::{FOV, OrbitCamera, Viewport},
    model::Model,
    palette::{Axis, Depth, Part},
    raster::{Canvas, Mode},
};
use crate::math::axis::unit;

/// Length of each drawn world axis, from the origin to its labelled tip.
pub const AXIS_LENGTH: f64 = 1.5;
/// A rotation axis is drawn this far beyond each of its two points.
pub const ROTATION_AXIS_OVERHANG: f64 = 3.0;
/// The camera distance a scene is framed at (the lesson camera's starting distance):
/// zooming in or out from there still makes the picture larger or smaller.
pub const FRAME_DISTANCE: f64 = 4.0;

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
    /// A pivot point in world space, drawn as a marker glyph.
    pub pivot: Option<DVec3>,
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
        }
    }

    /// The rectangle `(lo, hi)` of the normalised plane the picture is framed by, as the
    /// camera turned as `camera` at [`FRAME_DISTANCE`] sees it: the origin, the axes, the
    /// ghost, the object, and the sphere about the object's own origin through its
    /// farthest vertex — so that turning the object about the origin, or a parameter that
    /// does, barely moves the frame, while a scaled or moved object stays in view.
    /// `None` if there is nothing.
    pub fn frame(&self, camera: &OrbitCamera) -> Option<(DVec2, DVec2)> {
        let framer = OrbitCamera::new(camera.yaw(), camera.pitch(), FRAME_DISTANCE);
        let mut points: Vec<DVec3> = Vec::new();
        if self.axes {
            points.extend(Axis::ALL.map(|a| a.unit() * AXIS_LENGTH));
        }
        if self.ghost {
            points.extend(
                self.model
                    .vertices
                    .iter()
                    .filter_map(|&v| apply(&self.ghost_transform, v)),
            );
        }
        // The object: its vertices, and the sphere about its own origin through its
        // farthest vertex, which turning it about that origin never changes.
        let placed: Vec<DVec3> = self
            .model
            .vertices
            .iter()
            .filter_map(|&v| apply(&self.transform, v))
            .collect();
        let centre = apply(&self.transform, DVec3::ZERO).filter(|_| !placed.is_empty());
        points.extend(&placed);
        if points.is_empty() {
            return None;
        }
        let (mut lo, mut hi) = (DVec2::ZERO, DVec2::ZERO);
        for uv in points.into_iter().filter_map(|p| framer.project(p)) {
            (lo, hi) = (lo.min(uv), hi.max(uv));
        }
        if let Some(c) = centre {
            let radius = placed.iter().map(|p| (*p - c).length()).fold(0.0, f64::max);
            let depth = -framer.view().transform_point3(c).z;
            // The sphere's outline, seen from the eye: only when the eye is outside it.
            if let Some(uv) = framer.project(c)
                && depth > 1.05 * radius
            {
                let r = radius / (depth * depth - radius * radius).sqrt() / (FOV / 2.0).tan();
                lo = lo.min(uv - r);
                hi = hi.max(uv + r);
            }
        }
        Some((lo, hi))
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

        if self.axes {
            for axis in Axis::ALL {
                let tip = axis.unit() * AXIS_LENGTH;
                if let Some((_, end)) = segment(canvas, DVec3::ZERO, tip, Part::Axis(axis)) {
                    // The clipped end lies on the canvas edge at worst: keep it inside.
                    let inside = DVec2::new(f64::from(w) - 0.5, f64::from(h) - 0.5);
                    let at = end.clamp(DVec2::ZERO, inside.max(DVec2::ZERO));
                    canvas.glyph(at, axis.label(), Part::AxisLabel(axis).pen(colors));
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
        for (a, b) in self.model.segments() {
            if let (Some(a), Some(b)) = (apply(&self.transform, a), apply(&self.transform, b)) {
                let band = Depth::of(depth((a + b) / 2.0), nearest, farthest);
                segment(canvas, a, b, Part::Object(band));
            }
        }
        if let Some(uv) = self.pivot.and_then(|p| camera.project(p)) {
            let glyph = pivot_glyph(canvas.mode());
            canvas.glyph(viewport.to_samples(uv), glyph, Part::Pivot.pen(colors));
        }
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

    #[test]
    fn a_new_scene_is_the_bare_untransformed_model() {
        let scene = Scene::new(Model::by_name("cube").unwrap());
        assert_eq!(scene.transform, DMat4::IDENTITY);
        assert!(!scene.axes && !scene.ghost);
        assert!(scene.rotation_axis.is_none() && scene.pivot.is_none());
    }
}
