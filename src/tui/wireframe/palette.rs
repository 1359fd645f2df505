//! The pens of each part of a scene, with and without colours.
//!
//! The parts differ by shape first, so that they read without colour: the ghost is
//! dotted (the only part broken into single dots), the rotation axis long-dashed, and the
//! object's edges unbroken lines that show their depth — the near ones doubled (Braille)
//! and BOLD, the middle ones solid, the far ones thin and DIM (unbroken in ASCII too, so that only the ghost is dotted).
//! With colours: x red, y green, z blue, ghost dark gray, rotation axis
//! magenta, pivot yellow, the object in the terminal's own foreground. Without colours
//! (NO_COLOR) no foreground is set; the ghost is DIM, labels BOLD, and the axes carry
//! their letters `x y z` at the tips.

use glam::DVec3;
use ratatui::style::{Color, Modifier, Style};

use super::raster::{Layer, Pen, Stroke};

/// A world axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    /// The three axes in order.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// The unit vector along the axis.
    pub fn unit(self) -> DVec3 {
        match self {
            Axis::X => DVec3::X,
            Axis::Y => DVec3::Y,
            Axis::Z => DVec3::Z,
        }
    }

    /// The label drawn at the axis's tip.
    pub fn label(self) -> char {
        match self {
            Axis::X => 'x',
            Axis::Y => 'y',
            Axis::Z => 'z',
        }
    }

    fn color(self) -> Color {
        match self {
            Axis::X => Color::Red,
            Axis::Y => Color::Green,
            Axis::Z => Color::LightBlue,
        }
    }
}

/// Where an edge of the object lies in the object's own depth, seen from the camera.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Depth {
    /// In the third nearest the camera.
    Near,
    /// In the middle third.
    Middle,
    /// In the third farthest from the camera.
    Far,
}

impl Depth {
    /// The depth band of a point at `depth` in an object spanning `nearest..=farthest`
    /// (camera distances); an object without depth is all [`Depth::Middle`].
    pub fn of(depth: f64, nearest: f64, farthest: f64) -> Depth {
        let span = farthest - nearest;
        if !(span > 1e-9 && depth.is_finite()) {
            return Depth::Middle;
        }
        match (depth - nearest) / span {
            t if t < 1.0 / 3.0 => Depth::Near,
            t if t > 2.0 / 3.0 => Depth::Far,
            _ => Depth::Middle,
        }
    }
}

/// A part of a scene, which decides its layer, stroke and style.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    Axis(Axis),
    AxisLabel(Axis),
    Ghost,
    RotationAxis,
    Object(Depth),
    Pivot,
}

impl Part {
    /// The layer this part is drawn on (see [`Layer`] for which one wins a cell).
    pub fn layer(self) -> Layer {
        match self {
            Part::Axis(_) => Layer::Axes,
            Part::Ghost => Layer::Ghost,
            Part::RotationAxis => Layer::RotationAxis,
            Part::Object(Depth::Far) => Layer::ObjectFar,
            Part::Object(Depth::Middle) => Layer::Object,
            Part::Object(Depth::Near) => Layer::ObjectNear,
            Part::AxisLabel(_) | Part::Pivot => Layer::Marker,
        }
    }

    /// How this part's lines are inked.
    pub fn stroke(self) -> Stroke {
        match self {
            Part::Ghost => Stroke::Dotted,
            Part::RotationAxis => Stroke::LongDash,
            Part::Object(Depth::Near) => Stroke::Thick,
            Part::Object(Depth::Far) => Stroke::Thin,
            Part::Axis(_) | Part::AxisLabel(_) | Part::Object(Depth::Middle) | Part::Pivot => {
                Stroke::Solid
            }
        }
    }

    /// The pen for this part, with colours or (for NO_COLOR) with modifiers only.
    pub fn pen(self, colors: bool) -> Pen {
        let bold = Style::new().add_modifier(Modifier::BOLD);
        let dim = Style::new().add_modifier(Modifier::DIM);
        let style = match (self, colors) {
            (Part::Axis(a), true) => Style::new().fg(a.color()),
            (Part::AxisLabel(a), true) => bold.fg(a.color()),
            (Part::Ghost, true) => Style::new().fg(Color::DarkGray),
            (Part::Ghost, false) | (Part::Object(Depth::Far), _) => dim,
            (Part::RotationAxis, true) => Style::new().fg(Color::Magenta),
            (Part::Pivot, true) => bold.fg(Color::Yellow),
            (Part::Object(Depth::Near) | Part::AxisLabel(_) | Part::Pivot, _) => bold,
            (Part::Axis(_) | Part::RotationAxis, false) | (Part::Object(Depth::Middle), _) => {
                Style::new()
            }
        };
        Pen {
            layer: self.layer(),
            stroke: self.stroke(),
            style,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PARTS: [Part; 10] = [
        Part::Axis(Axis::X),
        Part::Axis(Axis::Y),
        Part::Axis(Axis::Z),
        Part::AxisLabel(Axis::X),
        Part::Ghost,
        Part::RotationAxis,
        Part::Object(Depth::Near),
        Part::Object(Depth::Middle),
        Part::Object(Depth::Far),
        Part::Pivot,
    ];

    #[test]
    fn depth_bands_are_thirds_of_the_object_depth() {
        assert_eq!(Depth::of(4.0, 4.0, 7.0), Depth::Near);
        assert_eq!(Depth::of(5.5, 4.0, 7.0), Depth::Middle);
        assert_eq!(Depth::of(7.0, 4.0, 7.0), Depth::Far);
        assert_eq!(Depth::of(3.0, 3.0, 3.0), Depth::Middle);
        assert_eq!(Depth::of(f64::NAN, 3.0, 4.0), Depth::Middle);
    }

    #[test]
    fn without_colours_no_part_sets_a_colour() {
        for part in PARTS {
            let style = part.pen(false).style;
            assert_eq!((style.fg, style.bg), (None, None), "{part:?}");
        }
    }

    #[test]
    fn with_colours_the_axes_are_red_green_blue() {
        let fg = |a| Part::Axis(a).pen(true).style.fg;
        assert_eq!(fg(Axis::X), Some(Color::Red));
        assert_eq!(fg(Axis::Y), Some(Color::Green));
        assert_eq!(fg(Axis::Z), Some(Color::LightBlue));
        let labels: String = Axis::ALL.iter().map(|a| a.label()).collect();
        assert_eq!(labels, "xyz");
        assert_eq!(Axis::ALL.map(Axis::unit), [DVec3::X, DVec3::Y, DVec3::Z]);
    }

    #[test]
    fn the_object_outranks_the_ghost_which_outranks_the_axes() {
        assert!(Part::Object(Depth::Near).layer() > Part::Object(Depth::Middle).layer());
        assert!(Part::Object(Depth::Middle).layer() > Part::Object(Depth::Far).layer());
        assert!(Part::Object(Depth::Far).layer() > Part::RotationAxis.layer());
        assert!(Part::RotationAxis.layer() > Part::Ghost.layer());
        assert!(Part::Ghost.layer() > Part::Axis(Axis::X).layer());
        assert!(Part::Pivot.layer() > Part::Object(Depth::Near).layer());
        for colors in [true, false] {
            assert_ne!(
                Part::Ghost.pen(colors).style,
                Part::Object(Depth::Middle).pen(colors).style
            );
            for depth in [Depth::Near, Depth::Middle, Depth::Far] {
                assert_ne!(Part::Ghost.stroke(), Part::Object(depth).stroke());
            }
        }
    }
}
