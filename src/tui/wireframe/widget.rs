//! The [`Wireframe`] widget: a [`Scene`] seen through an [`OrbitCamera`], in any area.

use ratatui::{buffer::Buffer, layout::Rect, widgets::Widget};

use super::{
    camera::OrbitCamera,
    raster::{Canvas, Mode, canvas_area},
    scene::Scene,
};

/// Renders `scene` as `camera` sees it. `colors: false` is for NO_COLOR: layers are then
/// told apart by glyphs and modifiers only (see the palette). Cells nothing is drawn in
/// are left untouched. Any area works, including an empty one or one partly outside the buffer.
#[derive(Debug, Clone, Copy)]
pub struct Wireframe<'a> {
    pub scene: &'a Scene,
    pub camera: &'a OrbitCamera,
    pub mode: Mode,
    pub colors: bool,
}

impl Widget for &Wireframe<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let area = canvas_area(area.intersection(*buf.area()));
        if area.is_empty() {
            return;
        }
        let mut canvas = Canvas::new(area.width, area.height, self.mode);
        let viewport = self.scene.viewport(self.camera, &canvas);
        self.scene
            .draw_in(self.camera, viewport, &mut canvas, self.colors);
        canvas.render(area, buf);
    }
}

#[cfg(test)]
mod tests {
    use glam::{DMat4, DVec3};
    use ratatui::style::{Color, Modifier};

    use super::*;
    use crate::lesson::model::{MODEL_NAMES, Model};
    use crate::math::rotation::{euler, rot_y};

    fn full_scene(name: &str, transform: DMat4) -> Scene {
        Scene {
            transform,
            axes: true,
            ghost: true,
            rotation_axis: Some((DVec3::ZERO, DVec3::new(1.0, 1.0, 0.0))),
            pivot: Some(DVec3::new(0.5, 0.0, 0.0)),
            ..Scene::new(Model::by_name(name).unwrap())
        }
    }

    fn render(
        scene: &Scene,
        camera: &OrbitCamera,
        mode: Mode,
        colors: bool,
        w: u16,
        h: u16,
    ) -> Buffer {
        let area = Rect::new(0, 0, w, h);
        let mut buf = Buffer::empty(area);
        let widget = Wireframe {
            scene,
            camera,
            mode,
            colors,
        };
        (&widget).render(area, &mut buf);
        buf
    }

    fn symbols(buf: &Buffer) -> String {
        buf.content().iter().map(|c| c.symbol()).collect()
    }

    const MODES: [Mode; 2] = [Mode::Ascii, Mode::Braille];

    #[test]
    fn any_size_renders_without_panicking() {
        let rotated = euler(DVec3::new(0.3, 0.8, -0.2));
        let cameras = [
            OrbitCamera::default(),
            OrbitCamera::new(0.0, 0.0, 0.2), // inside the model: everything near-clipped
            OrbitCamera::new(1.0, 1.55, 100.0),
        ];
        for name in MODEL_NAMES {
            let scene = full_scene(name, rotated);
            for camera in &cameras {
                for mode in MODES {
                    for colors in [true, false] {
                        for w in 0..=3 {
                            for h in 0..=3 {
                                render(&scene, camera, mode, colors, w, h);
                            }
                        }
                        render(&scene, camera, mode, colors, 300, 100);
                    }
                }
            }
        }
    }

    #[test]
    fn non_finite_transforms_and_points_draw_nothing_of_them() {
        let camera = OrbitCamera::default();
        for transform in [
            DMat4::NAN,
            DMat4::ZERO,
            DMat4::from_scale(DVec3::splat(f64::INFINITY)),
        ] {
            let mut scene = full_scene("cube", transform);
            scene.rotation_axis = Some((DVec3::NAN, DVec3::ONE));
            scene.pivot = Some(DVec3::INFINITY);
            for mode in MODES {
                render(&scene, &camera, mode, false, 40, 20);
            }
        }
        let mut scene = full_scene("cube", DMat4::IDENTITY);
        scene.rotation_axis = Some((DVec3::ONE, DVec3::ONE)); // no direction: not drawn
        scene.axes = false;
        scene.ghost = false;
        scene.pivot = None;
        let with = render(&scene, &camera, Mode::Ascii, false, 40, 20);
        scene.rotation_axis = None;
        let without = render(&scene, &camera, Mode::Ascii, false, 40, 20);
        assert_eq!(with, without);
    }

    #[test]
    fn ascii_mode_writes_only_ascii() {
        let scene = full_scene("letter_f", euler(DVec3::new(0.4, -0.7, 0.2)));
        for colors in [true, false] {
            let buf = render(&scene, &OrbitCamera::default(), Mode::Ascii, colors, 80, 24);
            let text = symbols(&buf);
            assert!(text.is_ascii(), "{text}");
            assert!(text.contains('@') && text.contains('.'));
        }
    }

    #[test]
    fn braille_mode_writes_only_braille_labels_and_markers() {
        let scene = full_scene("plane", euler(DVec3::new(0.4, -0.7, 0.2)));
        let buf = render(&scene, &OrbitCamera::default(), Mode::Braille, true, 80, 24);
        let text = symbols(&buf);
        for c in text.chars() {
            let braille = ('\u{2800}'..='\u{28FF}').contains(&c);
            assert!(braille || " xyz●".contains(c), "unexpected {c:?}");
        }
        assert!(text.chars().any(|c| c != ' ' && c > '\u{2800}'));
    }

    #[test]
    fn the_axes_are_labelled_at_their_tips() {
        let mut scene = Scene::new(Model::by_name("axes_only").unwrap());
        scene.axes = true;
        for mode in MODES {
            let buf = render(&scene, &OrbitCamera::default(), mode, false, 40, 20);
            let text = symbols(&buf);
            for label in ['x', 'y', 'z'] {
                assert_eq!(text.matches(label).count(), 1, "{mode:?}: {text}");
            }
        }
        // Seen from the front, x points right and y up from the origin (z points at the
        // camera): the frame puts the origin at the bottom left, x along the bottom row.
        let buf = render(
            &scene,
            &OrbitCamera::new(0.0, 0.0, 5.0),
            Mode::Ascii,
            false,
            40,
            20,
        );
        let find = |c: &str| {
            buf.content()
                .iter()
                .position(|cell| cell.symbol() == c)
                .unwrap()
        };
        let (x, y) = (find("x"), find("y"));
        assert!(x % 40 > 30 && x / 40 >= 17, "x at {x}");
        assert!(y % 40 < 10 && y / 40 < 10, "y at {y}");
    }

    #[test]
    fn a_rotated_asymmetric_model_looks_different() {
        let camera = OrbitCamera::default();
        for name in ["plane", "letter_f"] {
            for angle in [0.5, std::f64::consts::FRAC_PI_2, std::f64::consts::PI] {
                let a = render(
                    &Scene::new(Model::by_name(name).unwrap()),
                    &camera,
                    Mode::Braille,
                    true,
                    60,
                    30,
                );
                let rotated = Scene {
                    transform: rot_y(angle),
                    ..Scene::new(Model::by_name(name).unwrap())
                };
                let b = render(&rotated, &camera, Mode::Braille, true, 60, 30);
                assert_ne!(symbols(&a), symbols(&b), "{name} turned by {angle}");
            }
        }
    }

    #[test]
    fn styles_follow_the_layers_with_and_without_colours() {
        let scene = full_scene("cube", DMat4::from_translation(DVec3::new(0.8, 0.0, 0.0)));
        let camera = OrbitCamera::default();
        let plain = render(&scene, &camera, Mode::Ascii, false, 60, 30);
        assert!(plain.content().iter().all(|c| c.fg == Color::Reset));
        let has = |buf: &Buffer, sym: &str, m: Modifier| {
            buf.content()
                .iter()
                .any(|c| c.symbol() == sym && c.modifier.contains(m))
        };
        assert!(
            has(&plain, ".", Modifier::DIM),
            "the ghost is dotted and dim"
        );
        assert!(has(&plain, "x", Modifier::BOLD));
        assert!(
            plain
                .content()
                .iter()
                .all(|c| c.symbol() != "." || c.modifier.contains(Modifier::DIM))
        );

        let coloured = render(&scene, &camera, Mode::Ascii, true, 60, 30);
        let fgs: Vec<Color> = coloured.content().iter().map(|c| c.fg).collect();
        for color in [
            Color::Red,
            Color::Green,
            Color::LightBlue,
            Color::DarkGray,
            Color::Magenta,
            Color::Yellow,
        ] {
            assert!(fgs.contains(&color), "{color:?}");
        }
    }

    #[test]
    fn only_the_given_area_is_touched() {
        let scene = full_scene("cube", DMat4::IDENTITY);
        let mut buf = Buffer::empty(Rect::new(0, 0, 30, 12));
        let area = Rect::new(5, 3, 10, 5);
        let widget = Wireframe {
            scene: &scene,
            camera: &OrbitCamera::default(),
            mode: Mode::Ascii,
            colors: true,
        };
        (&widget).render(area, &mut buf);
        for y in 0..12 {
            for x in 0..30 {
                if !area.contains((x, y).into()) {
                    assert_eq!(buf[(x, y)].symbol(), " ", "({x}, {y})");
                }
            }
        }
        assert!(symbols(&buf).trim() != "");
        // An area partly or wholly outside the buffer is cut to the buffer.
        (&widget).render(Rect::new(25, 10, 50, 50), &mut buf);
        (&widget).render(Rect::new(100, 100, 5, 5), &mut buf);
    }
}
