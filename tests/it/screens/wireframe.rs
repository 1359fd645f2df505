//! Snapshots of the wireframe widget, without colours: the letter F turned about two axes,
//! with the world axes and the ghost of the unturned F, in ASCII and in Braille, 40x20
//! cells; and a sheared cube with its ghost (near edges doubled, far ones dashed, the
//! ghost dotted) and the plane turned, at 36x20 cells (the panel at 80x24).

use gimbal::math::rotation::euler;
use gimbal::tui::wireframe::{Mode, Model, OrbitCamera, Scene, Wireframe};
use glam::{DMat4, DVec3, DVec4};
use ratatui::{buffer::Buffer, layout::Rect, widgets::Widget};

fn rendered_lines(mode: Mode) -> String {
    let scene = Scene {
        transform: euler(DVec3::new(0.0, 40f64.to_radians(), 25f64.to_radians())),
        axes: true,
        ghost: true,
        ..Scene::new(Model::by_name("letter_f").expect("letter_f is a model"))
    };
    let camera = OrbitCamera::new(30f64.to_radians(), 20f64.to_radians(), 3.5);
    draw(&scene, &camera, mode, (40, 20))
}

/// The cube sheared along x by y·cot 60°, and the plane turned, with axes and ghosts.
fn model_lines(name: &str, mode: Mode) -> String {
    let transform = match name {
        "cube" => DMat4::from_cols(
            DVec4::X,
            DVec4::new(1.0 / 3f64.sqrt(), 1.0, 0.0, 0.0),
            DVec4::Z,
            DVec4::W,
        ),
        _ => euler(DVec3::new(0.3, 0.6, 0.4)),
    };
    let scene = Scene {
        transform,
        axes: true,
        ghost: true,
        ..Scene::new(Model::by_name(name).expect("a model"))
    };
    let camera = OrbitCamera::new(30f64.to_radians(), 20f64.to_radians(), 4.0);
    draw(&scene, &camera, mode, (36, 20))
}

fn draw(scene: &Scene, camera: &OrbitCamera, mode: Mode, (w, h): (u16, u16)) -> String {
    let area = Rect::new(0, 0, w, h);
    let mut buf = Buffer::empty(area);
    let widget = Wireframe {
        scene,
        camera,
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

#[test]
fn sheared_cube_braille() {
    insta::assert_snapshot!(model_lines("cube", Mode::Braille));
}

#[test]
fn sheared_cube_ascii() {
    insta::assert_snapshot!(model_lines("cube", Mode::Ascii));
}

#[test]
fn plane_turned_braille() {
    insta::assert_snapshot!(model_lines("plane", Mode::Braille));
}

#[test]
fn letter_f_turned_braille_at_80x24() {
    insta::assert_snapshot!(model_lines("letter_f", Mode::Braille));
}

#[test]
fn plane_turned_ascii() {
    insta::assert_snapshot!(model_lines("plane", Mode::Ascii));
}
