//! The screens issue 27 is about, as a student meets them over the shipped lessons: a
//! wireframe for each lesson's point, a derivation read with the exercise open, a reason
//! a refused answer is refused, and the explorer — each at 60x18, 80x24 and 120x40, in
//! English, in Korean and in ASCII (tests/tui_snapshots.rs, tests/korean_screens.rs).

use gimbal::lesson::course::load;
use gimbal::tui::app::{App, Config};

/// Each screen: a name and the keys that lead to it from the start.
pub const SCREENS: &[(&str, &str)] = &[
    // The shear at the lowest θ of the triangle's step (40°): the slid top and the marked
    // point on the panel beside the ghost, at the scale of every other θ.
    (
        "shear_at_lowest",
        "<open shear/angle> Esc h h h h h h h h h h h h h h h h h h h h h h h h h h h h h h",
    ),
    // Towards 0°, at its lowest θ (20°): the slab slid 2.7 heights, still beside the ghost
    // (at 60x18 the key bar offers the picture's own page).
    ("shear_flat_lowest", "<open shear/flat> h h h h h h h h h h"),
    (
        "shear_flat_picture_page",
        "<open shear/flat> h h h h h h h h h h <F2>",
    ),
    // A turn about y: the rotation axis is drawn where the y axis would hide it.
    ("rodrigues_axis_on_y", "<open rodrigues/special-cases> Esc"),
    // Follow the fin: the plane turned by a quaternion about its drawn axis.
    (
        "quaternion_plane",
        "<open quaternion-rotations/rotating> Esc",
    ),
    // The derivation with the exercise open, then F2: the text alone.
    ("derivation_open", "<open rodrigues/closed-form>"),
    ("derivation_text_page", "<open rodrigues/closed-form> <F2>"),
    // The picture on its own page (F2 where it cannot sit beside the text).
    (
        "quaternion_matrix_picture_page",
        "<open quaternion-matrix/entry-11> <F2>",
    ),
    // Why an answer is refused, wrapped whole.
    (
        "refusal_reason",
        r#"<open axis-rotations/matrix> "rot_z(-60deg)" Enter"#,
    ),
    // The explorer: the selected path on top, the legend and the formula whole.
    ("explorer_squad_formula", "<open squad/explore> Esc m m m"),
];

/// The sizes each screen is taken at.
pub const SIZES: [(u16, u16); 3] = [(60, 18), (80, 24), (120, 40)];

/// The app over the shipped lessons with `config` and its progress in `dir`.
pub fn app(dir: &std::path::Path, config: Config) -> App {
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    super::app_with(courses, &dir.join("progress.toml"), config)
}
