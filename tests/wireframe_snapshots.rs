//! Snapshots of the wireframe widget: the letter F turned about two axes, with the world
//! axes and the ghost of the unturned F, in ASCII and in Braille, 40x20 cells.

use gimbal::math::rotation::euler;
use gimbal::tui::wireframe::{Mode, Model, OrbitCamera, Scene, Wireframe};
use glam::DVec3;
use ratatui::{buffer::Buffer, layout::Rect, widgets::Widget};

fn rendered_lines(mode: Mode) -> String {
    let scene = Scene {
        transform: euler(DVec3::new(0.0, 40f64.to_radians(), 25f64.to_radians())),
        axes: true,
        ghost: true,
        ..Scene::new(Model::by_name("letter_f").expect("letter_f is a model"))
    };
    let camera = OrbitCamera::new(30f64.to_radians(), 20f64.to_radians(), 3.5);
    let area = Rect::new(0, 0, 40, 20);
    let mut buf = Buffer::empty(area);
    let widget = Wireframe {
        scene: &scene,
        camera: &camera,
        mode,
        colors: false,
    };
    (&widget).render(area, &mut buf);
    (0..area.height)
        .map(|y| {
            let line: String = (0..area.width).map(|x| buf[(x, y)].symbol()).collect();
            format!("|{line}|")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn letter_f_turned_ascii() {
    insta::assert_snapshot!(rendered_lines(Mode::Ascii));
}

#[test]
fn letter_f_turned_braille() {
    insta::assert_snapshot!(rendered_lines(Mode::Braille));
}
