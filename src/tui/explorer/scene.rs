//! The explorer's wireframe: the object turned by the selected method at the current s,
//! the world axes, each method's path of the marked point (its glyph at equal steps of s,
//! so crowded glyphs mean slow and sparse ones fast), the keys' numbers where the marked
//! point is at each key, and each method's letter where its point is now. The selected
//! method's path is drawn on top (where paths share cells it has two in three, the others
//! the third in turn, so that a path running under it still shows); in a small panel it
//! is the only path drawn (`m` shows the next), so that `~ o *` never overwrite each
//! other into noise.

use glam::{DMat4, DVec3};
use ratatui::{buffer::Buffer, layout::Rect, style::Style, widgets::Widget};

use super::style;
use super::tracks::Tracks;
use crate::math::interp_path::Method;
use crate::math::quat::{rotate, to_mat3};
use crate::math::rotation::homogeneous;
use crate::tui::wireframe::raster::canvas_area;
use crate::tui::wireframe::{Canvas, Layer, Mode, Model, OrbitCamera, Pen, Scene, Stroke};

/// Below this many columns or rows only the selected method's path is drawn.
pub const ALL_PATHS_FROM: (u16, u16) = (40, 12);

/// The explorer's wireframe at one s.
#[derive(Debug, Clone, Copy)]
pub struct ExplorerScene<'a> {
    pub model: &'a Model,
    pub tracks: &'a Tracks,
    /// The current s.
    pub s: f64,
    /// The method that turns the object.
    pub selected: Method,
    pub camera: &'a OrbitCamera,
    pub mode: Mode,
    pub colors: bool,
}

fn marker(style: Style) -> Pen {
    Pen {
        layer: Layer::Marker,
        stroke: Stroke::Solid,
        style,
    }
}

impl ExplorerScene<'_> {
    /// The object's transform: the selected method's orientation at s, if it has one.
    fn transform(&self) -> Option<DMat4> {
        let sampled = self.tracks.get(self.selected)?.sampled.as_ref().ok()?;
        let q = sampled.spline.orientation(self.s).ok()?;
        Some(homogeneous(to_mat3(q).ok()?))
    }

    /// Every method's marked point at s.
    fn current_points(&self) -> Vec<(Method, DVec3)> {
        self.tracks
            .tracks
            .iter()
            .filter_map(|t| {
                let sampled = t.sampled.as_ref().ok()?;
                let q = sampled.spline.orientation(self.s).ok()?;
                Some((t.method, rotate(q, self.tracks.point).ok()?))
            })
            .collect()
    }
}

impl Widget for &ExplorerScene<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let area = canvas_area(area.intersection(*buf.area()));
        if area.is_empty() {
            return;
        }
        let mut canvas = Canvas::new(area.width, area.height, self.mode);
        let mut scene = Scene::new(self.model.clone());
        scene.axes = true;
        match self.transform() {
            Some(m) => scene.transform = m,
            None => scene.model.edges.clear(),
        }
        // Framed as the lessons' wireframes are: the picture fitted to the panel's shape,
        // the same whatever way the object turns (see `Scene::viewport`).
        let viewport = scene.viewport(self.camera, &canvas);
        scene.draw_in(self.camera, viewport, &mut canvas, self.colors);
        let put = |canvas: &mut Canvas, p: DVec3, ch: char, style: Style| {
            if let Some(uv) = self.camera.project(p) {
                canvas.glyph(viewport.to_samples(uv), ch, marker(style));
            }
        };
        // The selected method's path last, on top of the others'; in a small panel alone.
        let all = area.width >= ALL_PATHS_FROM.0 && area.height >= ALL_PATHS_FROM.1;
        let mut tracks: Vec<_> = self
            .tracks
            .tracks
            .iter()
            .filter(|t| all || t.method == self.selected)
            .collect();
        tracks.sort_by_key(|t| t.method == self.selected);
        // Where paths share a cell (LERP and SLERP draw the same arcs) the selected one
        // has it two times in three along the path, the others take the third in turn,
        // so that the selected path reads on top and no other is wiped out under it.
        let (sx, sy) = self.mode.samples_per_cell();
        let cell_of = |p: DVec3| {
            let at = viewport.to_samples(self.camera.project(p)?);
            at.is_finite().then(|| {
                (
                    (at.x / f64::from(sx)).floor() as i64,
                    (at.y / f64::from(sy)).floor() as i64,
                )
            })
        };
        let mut cells: std::collections::BTreeMap<(i64, i64), Vec<(Method, DVec3)>> =
            std::collections::BTreeMap::new();
        for track in &tracks {
            let Ok(sampled) = &track.sampled else {
                continue;
            };
            for &(_, p) in &sampled.path {
                if let Some(cell) = cell_of(p) {
                    let here = cells.entry(cell).or_default();
                    if here.iter().all(|(m, _)| *m != track.method) {
                        here.push((track.method, p));
                    }
                }
            }
        }
        for ((cx, cy), here) in &cells {
            let turn = (cx + cy).rem_euclid(3 * here.len() as i64) as usize;
            let (selected, others): (Vec<_>, Vec<_>) =
                here.iter().partition(|(m, _)| *m == self.selected);
            let (m, p) = match (selected.first(), others.is_empty()) {
                (Some(&&s), true) => s,
                (Some(&&s), false) if !turn.is_multiple_of(3) => s,
                _ => *others[turn / 3 % others.len().max(1)],
            };
            put(&mut canvas, p, style::glyph(m), style::line(m, self.colors));
        }
        for (i, p) in self.tracks.key_points.iter().enumerate() {
            if let Some(p) = p {
                put(&mut canvas, *p, style::key_mark(i), style::key(self.colors));
            }
        }
        // The selected method last, so that its letter is on top.
        let mut now = self.current_points();
        now.sort_by_key(|(m, _)| *m == self.selected);
        for (m, p) in now {
            let st = style::current(m, m == self.selected, self.colors);
            put(&mut canvas, p, style::letter(m), st);
        }
        canvas.render(area, buf);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::quat::from_axis_angle;
    use glam::DQuat;

    fn text(buf: &Buffer) -> String {
        buf.content().iter().map(|c| c.symbol()).collect()
    }

    fn render(tracks: &Tracks, s: f64, selected: Method, mode: Mode, (w, h): (u16, u16)) -> Buffer {
        let model = Model::by_name("letter_f").unwrap();
        let camera = OrbitCamera::new(0.5, 0.4, 4.0);
        let area = Rect::new(0, 0, w, h);
        let mut buf = Buffer::empty(area);
        let scene = ExplorerScene {
            model: &model,
            tracks,
            s,
            selected,
            camera: &camera,
            mode,
            colors: false,
        };
        (&scene).render(area, &mut buf);
        buf
    }

    /// Four keys that do not lie about one axis, so that SQUAD leaves SLERP's arcs.
    fn keys() -> Vec<DQuat> {
        let y = |a: f64| from_axis_angle(DVec3::Y, a).unwrap();
        let x = |a: f64| from_axis_angle(DVec3::X, a).unwrap();
        vec![y(0.0), y(0.9), x(0.9) * y(1.8), y(2.7)]
    }

    #[test]
    fn paths_keys_and_current_points_are_all_marked() {
        let tracks = Tracks::compute(&keys(), &Method::ALL, true, DVec3::new(1.0, 0.2, 0.0));
        for mode in [Mode::Ascii, Mode::Braille] {
            for selected in Method::ALL {
                let t = text(&render(&tracks, 1.2, selected, mode, (60, 24)));
                // The method turning the object has its letter on top of the others'.
                let letter = style::letter(selected);
                for c in ['~', 'o', '*', '1', '2', '3', '4', letter] {
                    assert!(t.contains(c), "{mode:?}: no {c:?} in {t}");
                }
            }
        }
    }

    #[test]
    fn a_small_panel_draws_the_selected_path_alone_on_top() {
        let tracks = Tracks::compute(&keys(), &Method::ALL, true, DVec3::new(1.0, 0.2, 0.0));
        for selected in Method::ALL {
            let t = text(&render(&tracks, 1.2, selected, Mode::Braille, (30, 10)));
            for m in Method::ALL {
                let glyph = style::glyph(m);
                assert_eq!(
                    t.contains(glyph),
                    m == selected,
                    "{selected:?}: {glyph} in {t}"
                );
            }
        }
    }

    #[test]
    fn any_size_and_broken_keys_draw_without_panicking() {
        let zero = DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);
        let broken = Tracks::compute(&[zero, zero], &Method::ALL, false, DVec3::X);
        let good = Tracks::compute(&keys(), &Method::ALL, true, DVec3::X);
        for tracks in [&broken, &good] {
            for (w, h) in [(0, 0), (1, 1), (3, 2), (200, 80)] {
                for s in [f64::NAN, -1.0, 0.0, 2.5, 99.0] {
                    render(tracks, s, Method::Lerp, Mode::Braille, (w, h));
                }
            }
        }
    }
}
