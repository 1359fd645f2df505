//! The orbit camera, its perspective projection and the mapping onto terminal cells.
//!
//! Conventions:
//! - World: right-handed, `y` up. The camera orbits the origin (its target) at
//!   `distance`; `yaw` turns it about the world `y` axis and `pitch` raises it above
//!   the `xz` plane. At `yaw = pitch = 0` it sits on `+z` looking down `-z`, with
//!   world `x` to the right and `y` up on screen.
//! - Camera space: `x` right, `y` up, looking down `-z` (`view = T(0,0,-d) Rx(pitch) Ry(-yaw)`).
//! - Projection: a camera-space point with depth `-z ≥ NEAR` goes to the normalised
//!   plane `(u, v) = (x, y) / (-z · tan(fov / 2))`, so `|u|, |v| ≤ 1` is the field of view
//!   and the camera axis lands on `(0, 0)`. `v` points up.
//! - Cells: a terminal cell is [`CELL_ASPECT`] times as tall as it is wide. The
//!   [`Viewport`] maps the normalised square `[-1, 1]²` onto the largest centred square
//!   (in physical units) that fits the cell rectangle, so circles stay round.

use glam::{DMat4, DVec2, DVec3};

use crate::math::{affine::translation, rotation};

/// How many times taller than wide a terminal cell is.
pub const CELL_ASPECT: f64 = 2.0;
/// Depth of the near plane in camera space; segments are clipped against it.
pub const NEAR: f64 = 0.05;
/// The pitch is kept within `±PITCH_LIMIT` so the view never flips over the pole.
pub const PITCH_LIMIT: f64 = 89.0 * std::f64::consts::PI / 180.0;
/// The closest the camera may come to its target.
pub const MIN_DISTANCE: f64 = 0.2;
/// The farthest the camera may go from its target.
pub const MAX_DISTANCE: f64 = 100.0;
/// The field of view (radians) across the shorter side of the area, in physical units:
/// the [`Viewport`] puts `|u|, |v| ≤ 1` in the largest centred square.
pub const FOV: f64 = 45.0 * std::f64::consts::PI / 180.0;

/// An orbit camera looking at the origin from `distance`, turned by `yaw` and `pitch` (radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitCamera {
    yaw: f64,
    pitch: f64,
    distance: f64,
}

impl Default for OrbitCamera {
    /// A three-quarter view of the origin: yaw 30°, pitch 20°, distance 5.
    fn default() -> Self {
        OrbitCamera::new(30f64.to_radians(), 20f64.to_radians(), 5.0)
    }
}

impl OrbitCamera {
    /// A camera looking at the origin; pitch and distance are clamped, non-finite values become 0 / 5.
    pub fn new(yaw: f64, pitch: f64, distance: f64) -> Self {
        let finite_or = |x: f64, d: f64| if x.is_finite() { x } else { d };
        OrbitCamera {
            yaw: finite_or(yaw, 0.0).rem_euclid(std::f64::consts::TAU),
            pitch: finite_or(pitch, 0.0).clamp(-PITCH_LIMIT, PITCH_LIMIT),
            distance: finite_or(distance, 5.0).clamp(MIN_DISTANCE, MAX_DISTANCE),
        }
    }

    /// Yaw in `[0, 2π)`.
    pub fn yaw(&self) -> f64 {
        self.yaw
    }

    /// Pitch in `[-PITCH_LIMIT, PITCH_LIMIT]`.
    pub fn pitch(&self) -> f64 {
        self.pitch
    }

    /// Distance to the target in `[MIN_DISTANCE, MAX_DISTANCE]`.
    pub fn distance(&self) -> f64 {
        self.distance
    }

    /// Turns the camera about the target; non-finite steps are ignored, pitch is clamped.
    pub fn orbit(&mut self, dyaw: f64, dpitch: f64) {
        if dyaw.is_finite() && dpitch.is_finite() {
            *self = OrbitCamera::new(self.yaw + dyaw, self.pitch + dpitch, self.distance);
        }
    }

    /// Divides the distance by `factor`: `factor > 1` moves closer (the picture grows).
    /// A factor that is not finite and positive is ignored; the distance is clamped.
    pub fn zoom(&mut self, factor: f64) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance / factor).clamp(MIN_DISTANCE, MAX_DISTANCE);
        }
    }

    /// The camera's position in world space.
    pub fn eye(&self) -> DVec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        self.distance * DVec3::new(cp * sy, sp, cp * cy)
    }

    /// The world-to-camera matrix `T(0,0,-d) Rx(pitch) Ry(-yaw)`.
    pub fn view(&self) -> DMat4 {
        translation(DVec3::new(0.0, 0.0, -self.distance))
            * rotation::rot_x(self.pitch)
            * rotation::rot_y(-self.yaw)
    }

    /// A world point on the normalised plane, or `None` if it is closer than [`NEAR`],
    /// behind the camera, or not finite.
    pub fn project(&self, world: DVec3) -> Option<DVec2> {
        project_camera(self.view().transform_point3(world))
    }

    /// A world segment on the normalised plane, clipped against the near plane first
    /// (the part behind the camera is cut off, the rest is kept); `None` if nothing is in front.
    pub fn project_segment(&self, a: DVec3, b: DVec3) -> Option<(DVec2, DVec2)> {
        let view = self.view();
        let (a, b) = clip_near(view.transform_point3(a), view.transform_point3(b))?;
        Some((project_camera(a)?, project_camera(b)?))
    }
}

/// Perspective division of a camera-space point with depth `-z ≥ NEAR`.
fn project_camera(p: DVec3) -> Option<DVec2> {
    let depth = -p.z;
    if depth.is_nan() || depth < NEAR {
        return None;
    }
    let uv = p.truncate() / (depth * (FOV / 2.0).tan());
    uv.is_finite().then_some(uv)
}

/// Clips a camera-space segment to the half-space in front of the near plane (`-z ≥ NEAR`).
/// Returns `None` if the segment lies entirely behind it or is not finite.
pub fn clip_near(a: DVec3, b: DVec3) -> Option<(DVec3, DVec3)> {
    if !(a.is_finite() && b.is_finite()) {
        return None;
    }
    let (da, db) = (-a.z - NEAR, -b.z - NEAR);
    match (da >= 0.0, db >= 0.0) {
        (true, true) => Some((a, b)),
        (false, false) => None,
        (true, false) => Some((a, on_near_plane(a, b, da, db))),
        (false, true) => Some((on_near_plane(a, b, da, db), b)),
    }
}

/// Where `a b` crosses the near plane, given the signed distances `da`, `db` of its ends
/// (of opposite signs, so `da != db`). The depth is set exactly, against rounding.
fn on_near_plane(a: DVec3, b: DVec3, da: f64, db: f64) -> DVec3 {
    a.lerp(b, da / (da - db)).truncate().extend(-NEAR)
}

/// Maps the normalised plane onto a grid of samples covering `cols x rows` cells with
/// `per_cell = (sx, sy)` samples in each cell. Sample coordinates are continuous:
/// sample `(i, j)` covers `[i, i+1) x [j, j+1)`, `x` to the right, `y` down.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viewport {
    centre: DVec2,
    scale: DVec2,
}

impl Viewport {
    /// The viewport for `cols x rows` cells of `per_cell` samples each (see [`CELL_ASPECT`]).
    pub fn new(cols: u16, rows: u16, per_cell: (u16, u16)) -> Self {
        let (cols, rows) = (f64::from(cols), f64::from(rows));
        let (sx, sy) = (f64::from(per_cell.0), f64::from(per_cell.1));
        // Physical units: a cell is 1 wide and CELL_ASPECT tall.
        let half = cols.min(rows * CELL_ASPECT) / 2.0;
        Viewport {
            centre: DVec2::new(cols * sx, rows * sy) / 2.0,
            scale: DVec2::new(half * sx, -half * sy / CELL_ASPECT),
        }
    }

    /// The viewport that shows the rectangle `lo..hi` of the normalised plane as large as
    /// it fits in `cols x rows` cells less a one-cell margin, centred, at one scale across
    /// and down (in physical units, so circles stay round). A rectangle without area or
    /// not finite gives [`Viewport::new`].
    pub fn fit(cols: u16, rows: u16, per_cell: (u16, u16), lo: DVec2, hi: DVec2) -> Self {
        let span = hi - lo;
        if !(span.is_finite() && lo.is_finite() && span.x > 1e-9 && span.y > 1e-9) {
            return Viewport::new(cols, rows, per_cell);
        }
        let (sx, sy) = (f64::from(per_cell.0), f64::from(per_cell.1));
        let room_x = (f64::from(cols) - 2.0).max(1.0);
        let room_y = ((f64::from(rows) - 1.0) * CELL_ASPECT).max(1.0);
        // Physical units per unit of the normalised plane.
        let k = (room_x / span.x).min(room_y / span.y);
        let scale = DVec2::new(k * sx, -k * sy / CELL_ASPECT);
        let middle = (lo + hi) / 2.0;
        let centre = DVec2::new(f64::from(cols) * sx, f64::from(rows) * sy) / 2.0;
        Viewport {
            centre: centre - middle * scale,
            scale,
        }
    }

    /// A point of the normalised plane in sample coordinates.
    pub fn to_samples(&self, uv: DVec2) -> DVec2 {
        self.centre + uv * self.scale
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec2, b: DVec2) -> bool {
        (a - b).length() < 1e-9
    }

    #[test]
    fn the_target_and_points_on_the_camera_axis_project_to_the_centre() {
        let cam = OrbitCamera::new(0.7, -0.4, 3.0);
        assert!(close(cam.project(DVec3::ZERO).unwrap(), DVec2::ZERO));
        let toward_eye = cam.eye() * 0.5;
        assert!(close(cam.project(toward_eye).unwrap(), DVec2::ZERO));
        let beyond = -cam.eye();
        assert!(close(cam.project(beyond).unwrap(), DVec2::ZERO));
    }

    #[test]
    fn front_view_has_x_right_and_y_up() {
        let cam = OrbitCamera::new(0.0, 0.0, 4.0);
        assert!((cam.eye() - DVec3::new(0.0, 0.0, 4.0)).length() < 1e-12);
        let t = (FOV / 2.0).tan();
        let x = cam.project(DVec3::X).unwrap();
        assert!(close(x, DVec2::new(1.0 / (4.0 * t), 0.0)));
        let y = cam.project(DVec3::Y).unwrap();
        assert!(close(y, DVec2::new(0.0, 1.0 / (4.0 * t))));
        // Nearer points look bigger: perspective, not orthographic.
        let near_x = cam.project(DVec3::new(1.0, 0.0, 2.0)).unwrap();
        assert!(near_x.x > x.x);
    }

    #[test]
    fn yaw_moves_the_camera_toward_plus_x() {
        let cam = OrbitCamera::new(std::f64::consts::FRAC_PI_2, 0.0, 4.0);
        assert!((cam.eye() - DVec3::new(4.0, 0.0, 0.0)).length() < 1e-12);
        // Seen from +x, the +z axis points to the left.
        assert!(cam.project(DVec3::Z).unwrap().x < 0.0);
    }

    #[test]
    fn points_behind_or_too_close_are_not_projected() {
        let cam = OrbitCamera::new(0.0, 0.0, 4.0);
        assert!(cam.project(DVec3::new(0.0, 0.0, 5.0)).is_none());
        assert!(cam.project(DVec3::new(0.0, 0.0, 4.0)).is_none());
        assert!(cam.project(DVec3::new(f64::NAN, 0.0, 0.0)).is_none());
        assert!(cam.project(DVec3::new(f64::INFINITY, 0.0, 0.0)).is_none());
    }

    #[test]
    fn a_segment_through_the_camera_is_clipped_not_dropped() {
        let a = DVec3::new(1.0, 0.0, -2.0);
        let b = DVec3::new(1.0, 0.0, 2.0);
        let (p, q) = clip_near(a, b).unwrap();
        assert_eq!(p, a);
        assert!((q - DVec3::new(1.0, 0.0, -NEAR)).length() < 1e-12);
        let (p, q) = clip_near(b, a).unwrap();
        assert!((p - DVec3::new(1.0, 0.0, -NEAR)).length() < 1e-12);
        assert_eq!(q, a);
        assert!(clip_near(DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, 0.0, 3.0)).is_none());
        assert!(clip_near(DVec3::NAN, a).is_none());

        let cam = OrbitCamera::new(0.0, 0.0, 4.0);
        let (p, q) = cam
            .project_segment(DVec3::new(1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 10.0))
            .unwrap();
        assert!(p.is_finite() && q.is_finite());
        assert!(
            q.x > p.x,
            "the clipped end is near the camera, so far off to the right"
        );
    }

    #[test]
    fn orbit_clamps_pitch_and_ignores_nan() {
        let mut cam = OrbitCamera::new(0.0, 0.0, 4.0);
        cam.orbit(0.0, 10.0);
        assert_eq!(cam.pitch(), PITCH_LIMIT);
        cam.orbit(0.0, -20.0);
        assert_eq!(cam.pitch(), -PITCH_LIMIT);
        cam.orbit(std::f64::consts::TAU + 0.5, 0.0);
        assert!((cam.yaw() - 0.5).abs() < 1e-12);
        let before = cam;
        cam.orbit(f64::NAN, 0.0);
        assert_eq!(cam, before);
        // Even at the pitch limit the view is a proper rotation: the target is still centred.
        assert!(close(cam.project(DVec3::ZERO).unwrap(), DVec2::ZERO));
    }

    #[test]
    fn zoom_divides_the_distance_and_clamps() {
        let mut cam = OrbitCamera::new(0.0, 0.0, 4.0);
        cam.zoom(2.0);
        assert_eq!(cam.distance(), 2.0);
        cam.zoom(1e9);
        assert_eq!(cam.distance(), MIN_DISTANCE);
        cam.zoom(1e-9);
        assert_eq!(cam.distance(), MAX_DISTANCE);
        cam.zoom(0.0);
        cam.zoom(-1.0);
        cam.zoom(f64::NAN);
        assert_eq!(cam.distance(), MAX_DISTANCE);
        assert_eq!(
            OrbitCamera::new(f64::NAN, f64::NAN, f64::NAN).distance(),
            5.0
        );
        assert_eq!(OrbitCamera::default().distance(), 5.0);
    }

    #[test]
    fn viewport_centres_and_corrects_the_cell_aspect() {
        // 40x20 cells are 40x40 physical units: the normalised square fills them.
        let vp = Viewport::new(40, 20, (1, 1));
        assert!(close(vp.to_samples(DVec2::ZERO), DVec2::new(20.0, 10.0)));
        assert!(close(
            vp.to_samples(DVec2::new(1.0, 1.0)),
            DVec2::new(40.0, 0.0)
        ));
        // Equal steps in u and v cover twice as many columns as rows.
        let d = vp.to_samples(DVec2::new(0.5, -0.5)) - vp.to_samples(DVec2::ZERO);
        assert!(close(d, DVec2::new(10.0, 5.0)));

        // Braille samples are square: 2 per cell across, 4 down.
        let vp = Viewport::new(40, 20, (2, 4));
        let d = vp.to_samples(DVec2::new(0.5, 0.5)) - vp.to_samples(DVec2::ZERO);
        assert!(close(d, DVec2::new(20.0, -20.0)));

        // A wide area is limited by its height: the square stays square.
        let vp = Viewport::new(100, 10, (1, 1));
        let d = vp.to_samples(DVec2::new(1.0, 1.0)) - vp.to_samples(DVec2::ZERO);
        assert!(close(d, DVec2::new(10.0, -5.0)));

        // An empty area maps everything to its single corner, finitely.
        let vp = Viewport::new(0, 0, (2, 4));
        assert!(vp.to_samples(DVec2::new(3.0, -7.0)).is_finite());
    }
}
