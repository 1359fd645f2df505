//! Named line models in model space: vertices plus edges (pairs of vertex indices).
//!
//! Model space is the world's frame before the scene's transform: right-handed,
//! `y` up, every model about one unit across and centred near the origin.

use glam::DVec3;

/// A wireframe: points in model space and the edges joining them.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// The name [`Model::by_name`] finds it under.
    pub name: &'static str,
    /// The vertices in model space.
    pub vertices: Vec<DVec3>,
    /// The edges as pairs of indices into `vertices`; an index out of range is skipped when drawn.
    pub edges: Vec<(usize, usize)>,
}

/// The names [`Model::by_name`] knows, in the order an error message should list them.
pub const MODEL_NAMES: [&str; 4] = ["cube", "plane", "letter_f", "axes_only"];

/// The unit cube `[-0.5, 0.5]³`: vertex `i` has `x` from bit 0, `y` from bit 1, `z` from bit 2.
const CUBE_VERTICES: [[f64; 3]; 8] = [
    [-0.5, -0.5, -0.5],
    [0.5, -0.5, -0.5],
    [-0.5, 0.5, -0.5],
    [0.5, 0.5, -0.5],
    [-0.5, -0.5, 0.5],
    [0.5, -0.5, 0.5],
    [-0.5, 0.5, 0.5],
    [0.5, 0.5, 0.5],
];
const CUBE_EDGES: [(usize, usize); 12] = [
    (0, 1),
    (2, 3),
    (4, 5),
    (6, 7),
    (0, 2),
    (1, 3),
    (4, 6),
    (5, 7),
    (0, 4),
    (1, 5),
    (2, 6),
    (3, 7),
];

/// A glider, about as long as the axes are drawn: a body along `x` to the nose at `+x`,
/// a delta wing flat in the `xz` plane ahead of the middle, and a tall fin up `+y` at the
/// tail, its trailing edge upright. Six edges and no two alike: at 80x24 the body is the
/// line the nose ends, the wing the arrowhead that says which way is ahead, the fin the
/// right triangle that says which way is up (the explorer's lessons follow the point
/// `[-0.7, 0.45, 0]` halfway up its leading edge), and no proper rotation but the identity
/// maps it onto itself. The wing and fin meet only at the body, so that turned about any
/// axis they do not fold into one knot of dots.
const PLANE_VERTICES: [[f64; 3]; 7] = [
    [1.3, 0.0, 0.0],    // 0 nose
    [-1.0, 0.0, 0.0],   // 1 tail
    [0.45, 0.0, 0.0],   // 2 wing root, on the body
    [-0.4, 0.0, -0.85], // 3 wing tip, -z side
    [-0.4, 0.0, 0.85],  // 4 wing tip, +z side
    [-1.0, 1.0, 0.0],   // 5 fin top, above the tail
    [-0.45, 0.0, 0.0],  // 6 fin's leading foot, on the body
];
const PLANE_EDGES: [(usize, usize); 6] = [
    (1, 0), // the body, tail to nose
    (2, 3), // the wing's leading edges
    (2, 4),
    (3, 4), // the wing's trailing edge, across the body
    (1, 5), // the fin's trailing edge, upright
    (5, 6), // the fin's leading edge
];

/// The outline of a capital F in the `xy` plane (counter-clockwise), on a grid of
/// quarter units; [`letter_f`] centres it.
const F_OUTLINE: [[f64; 2]; 10] = [
    [0.0, 0.0],
    [1.0, 0.0],
    [1.0, 2.0],
    [2.0, 2.0],
    [2.0, 3.0],
    [1.0, 3.0],
    [1.0, 4.0],
    [3.0, 4.0],
    [3.0, 5.0],
    [0.0, 5.0],
];
/// Grid step of [`F_OUTLINE`] and the centre it is moved to the origin from: the F is
/// 1.05 wide and 1.75 tall, with strokes a third of its width, so that it reads as an F
/// beside the axes in a small Braille drawing.
const F_STEP: f64 = 0.35;
const F_CENTRE: [f64; 2] = [1.5, 2.5];
fn from_table(name: &'static str, vertices: &[[f64; 3]], edges: &[(usize, usize)]) -> Model {
    Model {
        name,
        vertices: vertices.iter().map(|&v| DVec3::from_array(v)).collect(),
        edges: edges.to_vec(),
    }
}

/// The F: its outline alone, flat in the `xy` plane at `z = 0`. Not extruded: a front
/// and a back outline with edges between them drew two offset Fs and ten short strokes,
/// a knot at 80x24; one outline reads as a letter, and seen from behind it reads as a
/// mirrored F, which says which side is facing.
fn letter_f() -> Model {
    let n = F_OUTLINE.len();
    let at =
        |[x, y]: [f64; 2]| DVec3::new((x - F_CENTRE[0]) * F_STEP, (y - F_CENTRE[1]) * F_STEP, 0.0);
    Model {
        name: "letter_f",
        vertices: F_OUTLINE.iter().map(|&p| at(p)).collect(),
        edges: (0..n).map(|i| (i, (i + 1) % n)).collect(),
    }
}

impl Model {
    /// The model called `name` (one of [`MODEL_NAMES`]), or `None`.
    pub fn by_name(name: &str) -> Option<Model> {
        match name {
            "cube" => Some(from_table("cube", &CUBE_VERTICES, &CUBE_EDGES)),
            "plane" => Some(from_table("plane", &PLANE_VERTICES, &PLANE_EDGES)),
            "letter_f" => Some(letter_f()),
            "axes_only" => Some(from_table("axes_only", &[], &[])),
            _ => None,
        }
    }

    /// The edges whose both indices are in range, as pairs of model-space points.
    pub fn segments(&self) -> impl Iterator<Item = (DVec3, DVec3)> + '_ {
        self.edges
            .iter()
            .filter_map(|&(a, b)| Some((*self.vertices.get(a)?, *self.vertices.get(b)?)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_name_is_found_and_edges_are_in_range() {
        for name in MODEL_NAMES {
            let model = Model::by_name(name).expect(name);
            assert_eq!(model.name, name);
            for &(a, b) in &model.edges {
                assert!(
                    a < model.vertices.len() && b < model.vertices.len(),
                    "{name}"
                );
                assert_ne!(a, b, "{name}: degenerate edge");
            }
            assert_eq!(model.segments().count(), model.edges.len());
        }
        assert!(Model::by_name("box").is_none());
    }

    #[test]
    fn cube_is_the_unit_cube_centred_at_the_origin() {
        let cube = Model::by_name("cube").unwrap();
        assert_eq!(cube.vertices.len(), 8);
        assert_eq!(cube.edges.len(), 12);
        let centre = cube.vertices.iter().sum::<DVec3>() / 8.0;
        assert!(centre.length() < 1e-12);
        for (a, b) in cube.segments() {
            assert!(((a - b).length() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn letter_f_is_one_flat_outline_and_not_mirror_symmetric() {
        let f = Model::by_name("letter_f").unwrap();
        assert_eq!(f.vertices.len(), 10);
        assert_eq!(f.edges.len(), 10);
        assert!(f.vertices.iter().all(|v| v.z == 0.0));
        // The arms point to +x: mirroring x would not map the vertex set onto itself.
        let mirrored_has_all = f.vertices.iter().all(|v| {
            let m = DVec3::new(-v.x, v.y, v.z);
            f.vertices.iter().any(|w| (*w - m).length() < 1e-12)
        });
        assert!(!mirrored_has_all);
    }

    #[test]
    fn plane_has_its_nose_ahead_its_fin_up_and_no_mirror() {
        let plane = Model::by_name("plane").unwrap();
        let top = plane
            .vertices
            .iter()
            .copied()
            .fold(DVec3::NEG_INFINITY, DVec3::max);
        assert_eq!(top.x, 1.3, "the nose is the farthest point along +x");
        assert_eq!(top.y, 1.0, "the fin stands up +y");
        assert!(plane.vertices.iter().all(|v| v.y >= 0.0));
        let fin_top = DVec3::new(-1.0, 1.0, 0.0);
        assert!(plane.vertices.contains(&fin_top));
        // The explorer's marked point lies on the fin's leading edge (top to foot).
        let (foot, marked) = (DVec3::new(-0.45, 0.0, 0.0), DVec3::new(-0.7, 0.45, 0.0));
        let along = (marked - fin_top).dot(foot - fin_top) / (foot - fin_top).length_squared();
        let off = (fin_top + (foot - fin_top) * along - marked).length();
        assert!((0.0..=1.0).contains(&along) && off < 0.01, "{along} {off}");
        // Mirroring x or y would not map it onto itself (z is the wing's own mirror).
        for m in [DVec3::new(-1.0, 1.0, 1.0), DVec3::new(1.0, -1.0, 1.0)] {
            let all = plane.vertices.iter().all(|v| {
                plane
                    .vertices
                    .iter()
                    .any(|w| (*w - *v * m).length() < 1e-12)
            });
            assert!(!all, "{m}");
        }
    }

    #[test]
    fn axes_only_is_empty() {
        let empty = Model::by_name("axes_only").unwrap();
        assert!(empty.vertices.is_empty() && empty.edges.is_empty());
        assert_eq!(empty.segments().count(), 0);
    }

    #[test]
    fn removed_vertices_make_edges_skipped_not_panic() {
        let mut cube = Model::by_name("cube").unwrap();
        cube.vertices.truncate(4);
        assert_eq!(cube.segments().count(), 4);
    }
}
